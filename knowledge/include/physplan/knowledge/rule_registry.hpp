// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The rule registry: rules by name, as planners are by name (planners/registry.hpp), so that a
/// command line chooses them (physplan-bench --rules paper,my-rule) and a program or plugin adds
/// its own without recompiling physplan. The rules are in the program's one registry of rules
/// (a NamedRegistry, physplan/named_registry.hpp), as the planners are in theirs.
///
///   ```
///   knowledge::register_rule({"my-rule", "what it demands", [](const AbstractKnowledge&) {
///     return knowledge::make_rule("my-rule", "what it demands", check);
///   }});
///   knowledge::RuleSet rules = knowledge::make_rule_set(k, {"paper", "my-rule"});
///   ```
///
/// The paper's three rules are registered from the start (axis-only, in-bounds, free-push), and
/// the name "paper" stands for the three of them, in the order of rules.hpp: `{"paper"}` makes the
/// same set as RuleSet::paper_rules().
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "physplan/knowledge/rule_set.hpp"

namespace physplan::knowledge {

/// The name of the paper's three rules as a group.
inline constexpr std::string_view kPaperRules = "paper";

/// Makes a rule for a scene, from what is known about it.
using RuleFactory = std::function<std::unique_ptr<Rule>(const AbstractKnowledge&)>;

/// A registered rule: its name (the one its Rule::name() gives), a line saying what it demands,
/// and its factory.
struct RuleEntry {
  std::string name;         ///< e.g. "axis-only"
  std::string description;  ///< one line
  RuleFactory make;         ///< makes the rule for one scene
};

/// Adds a rule; throws std::invalid_argument if the name is empty, taken, or "paper".
void register_rule(RuleEntry entry);
/// The registered names, in registration order (the paper's three first).
std::vector<std::string> rule_names();
/// Whether a rule of that name is registered.
bool has_rule(std::string_view name);
/// Every name `names` stands for, in order, with "paper" expanded to the paper's three. Throws
/// std::invalid_argument, starting with `what` (e.g. "--rules"), for an empty list, an unknown
/// name (listing the known ones) or a rule named twice.
std::vector<std::string> expand_rule_names(const std::vector<std::string>& names,
                                           const std::string& what = "rules");
/// The rules `names` stand for (expand_rule_names), made for the scene `knowledge` describes,
/// which must outlive the set.
RuleSet make_rule_set(const AbstractKnowledge& knowledge, const std::vector<std::string>& names);

}  // namespace physplan::knowledge
