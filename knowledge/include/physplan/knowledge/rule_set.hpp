// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The rule set: the rules of one scene, plugged into the push propagator's per-step hook. After
/// each propagation step that passed physics' own checks, the rules are asked in order; the first
/// that fails rejects the step, propagation ends there and the valid prefix is kept. Each rule
/// counts the steps it rejected, and explain() says why a given step would be rejected.
///
///   ```
///   physics::PushSystem system(scene);
///   knowledge::AbstractKnowledge k = knowledge::derive_abstract_knowledge(system);
///   knowledge::RuleSet rules = knowledge::RuleSet::paper_rules(k);
///   system.set_validator(&rules);   // rules must outlive the planning
///   ```
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "physplan/knowledge/rules.hpp"
#include "physplan/physics/push_system.hpp"

namespace physplan::knowledge {

/// Steps a rule rejected.
struct RuleCount {
  std::string name;           ///< the rule's name
  std::int64_t rejected = 0;  ///< steps it rejected
};

/// One rule's verdict on a step.
struct RuleExplanation {
  std::string rule;  ///< the rule's name
  Verdict verdict;   ///< its verdict
};

/// The rules of one scene, asked in order after every propagation step; the first that fails
/// rejects the step.
class RuleSet final : public physics::StepValidator {
 public:
  /// An empty set over `knowledge`, which must outlive it.
  explicit RuleSet(const AbstractKnowledge& knowledge);
  /// The paper's three rules, in the order listed in rules.hpp.
  static RuleSet paper_rules(const AbstractKnowledge& knowledge, RuleTolerances tolerances = {});

  /// Adds a rule, asked after those before it; throws std::invalid_argument if its name is taken.
  void add(std::unique_ptr<Rule> rule);
  /// Rules in the set, and rule i.
  ///@{
  std::size_t size() const { return rules_.size(); }
  const Rule& rule(std::size_t i) const { return *rules_[i]; }
  ///@}

  // physics::StepValidator
  /// Asks the rules in order: the first that fails rejects the step, and counts it.
  bool is_step_valid(StateView before, StateView after,
                     std::span<const physics::Contact> contacts) override;
  /// The rules on a state alone (no motion), asked and counted as a step.
  bool is_state_valid(StateView x, std::span<const physics::Contact> contacts) override;

  /// Every rule's verdict on a step (all rules, not only the first failing), without counting.
  std::vector<RuleExplanation> explain(StateView before, StateView after,
                                       std::span<const physics::Contact> contacts) const;
  /// The last rejection: which rule, and why.
  const RuleExplanation& last_rejection() const { return last_rejection_; }

  /// Steps checked and steps each rule rejected since construction or reset_counts(), which
  /// sets both back to zero.
  ///@{
  std::int64_t steps_checked() const { return steps_checked_; }
  std::vector<RuleCount> counts() const;
  void reset_counts();
  ///@}
  /// "axis-only rejected 31.0 % of 1200 steps; in-bounds rejected 0.0 % of 1200 steps; ..."
  std::string report() const;

 private:
  const AbstractKnowledge& knowledge_;
  std::vector<std::unique_ptr<Rule>> rules_;
  std::vector<std::int64_t> rejected_;
  std::int64_t steps_checked_ = 0;
  RuleExplanation last_rejection_;
  InstantiatedKnowledge now_;
};

}  // namespace physplan::knowledge
