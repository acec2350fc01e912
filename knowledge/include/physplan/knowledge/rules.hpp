// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Rules: the manipulation constraints, each a small class with a name, a one-line description
/// and a check that says "ok" or why not. The paper's rules:
///   1. axis-only   the robot may touch a constrained body only on the faces normal to its
///                  allowed axis, and the body may move only along that axis (off-axis drift and
///                  yaw within tolerances);
///   2. in-bounds   every body stays within the state bounds;
///   3. free-push   free bodies may be pushed from anywhere (never rejects; it states the
///                  category's meaning so that explanations list it).
/// The paper's constraint on fixed bodies (the robot never touches one) is not a rule here: fixed
/// bodies are static geometry of the physics module, which stops a propagation at the first ODE
/// step in which the robot touches one (physics::StopReason::kRobotTouchesFixed), with or without
/// rules, before any rule is asked.
/// A rule of your own is a few lines: see make_rule() and the rules tutorial.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "physplan/knowledge/instantiated_knowledge.hpp"

namespace physplan::knowledge {

/// A rule's answer: ok, or the reason it is not.
struct Verdict {
  bool ok = true;      ///< whether the step is allowed
  std::string reason;  ///< empty when ok
  /// An ok verdict, and a failing one with its reason.
  ///@{
  static Verdict pass() { return {}; }
  static Verdict fail(std::string why) { return {false, std::move(why)}; }
  ///@}
};

/// A manipulation constraint: a name, a one-line description and a check of one step.
class Rule {
 public:
  virtual ~Rule() = default;
  /// The rule's name ("axis-only"), its one-line description, and its check of the step `now`
  /// describes.
  ///@{
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual Verdict check(const InstantiatedKnowledge& now) const = 0;
  ///@}
};

/// Tolerances of the paper's rules (lengths in the scene's unit).
struct RuleTolerances {
  double face_angle_deg = 25.0;  ///< contact normal vs allowed axis, on a constrained body
  double max_drift = 3.0;        ///< off-axis offset of a constrained body from its start line
  double max_yaw_deg = 10.0;     ///< yaw of a constrained body away from its start
  void validate() const;         ///< throws std::invalid_argument naming the field
};

/// The paper's three rules (see the file comment).
///@{
std::unique_ptr<Rule> axis_only_rule(RuleTolerances tolerances = {});
std::unique_ptr<Rule> in_bounds_rule();
std::unique_ptr<Rule> free_push_rule();
///@}

/// A rule from a name, a description and a function: the few lines a student writes.
std::unique_ptr<Rule> make_rule(std::string name, std::string description,
                                std::function<Verdict(const InstantiatedKnowledge&)> check);

}  // namespace physplan::knowledge
