// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/knowledge/rule_registry.hpp"

#include <algorithm>
#include <array>
#include <set>

#include "physplan/named_registry.hpp"

namespace physplan::knowledge {

namespace {

// What "paper" stands for, in the order of rules.hpp (and of RuleSet::paper_rules).
constexpr std::array<std::string_view, 3> kPaperRuleNames{"axis-only", "in-bounds", "free-push"};

// The rules' registry: the program's one (named_registry.hpp), the paper's three first.
NamedRegistry<RuleEntry>& registry() {
  static NamedRegistry<RuleEntry> r(
      "register_rule", "rule",
      {{"axis-only",
        "a constrained body is pushed only on the faces normal to its axis, and moves only along "
        "it",
        [](const AbstractKnowledge&) { return axis_only_rule(); }},
       {"in-bounds", "every body stays within the state bounds",
        [](const AbstractKnowledge&) { return in_bounds_rule(); }},
       {"free-push", "free bodies may be pushed from anywhere",
        [](const AbstractKnowledge&) { return free_push_rule(); }}});
  return r;
}

}  // namespace

void register_rule(RuleEntry entry) {
  check(entry.name != kPaperRules,
        "register_rule: '" + entry.name + "' names the paper's rules as a group; choose another");
  registry().add(std::move(entry));  // refuses an empty name, no factory, a name taken
}

std::vector<std::string> rule_names() { return registry().names(); }

bool has_rule(std::string_view name) { return registry().contains(name); }

std::vector<std::string> expand_rule_names(const std::vector<std::string>& names,
                                           const std::string& what) {
  check(!names.empty(),
        what + ": expected at least one rule (e.g. " + std::string(kPaperRules) + ")");
  std::vector<std::string> out;
  std::set<std::string> seen;
  const auto add = [&](const std::string& name) {
    check(seen.insert(name).second, what + ": rule '" + name + "' is given twice" +
                                        (std::find(kPaperRuleNames.begin(), kPaperRuleNames.end(),
                                                   name) != kPaperRuleNames.end()
                                             ? " ('" + std::string(kPaperRules) + "' holds it)"
                                             : ""));
    out.push_back(name);
  };
  for (const std::string& name : names) {
    if (name == kPaperRules) {
      for (const std::string_view paper : kPaperRuleNames) add(std::string(paper));
      continue;
    }
    if (!has_rule(name)) {
      std::string known(kPaperRules);
      for (const std::string& n : rule_names()) known += ", " + n;
      throw std::invalid_argument(what + ": unknown rule '" + name + "'; known: " + known);
    }
    add(name);
  }
  return out;
}

RuleSet make_rule_set(const AbstractKnowledge& knowledge, const std::vector<std::string>& names) {
  RuleSet set(knowledge);
  for (const std::string& name : expand_rule_names(names)) {
    // Known (expand_rule_names checked), and it stays as it is: the factory runs without a lock.
    std::unique_ptr<Rule> rule = registry().find(name)->make(knowledge);
    check(rule != nullptr && rule->name() == name,
          "rule '" + name + "': its factory made " +
              (rule ? "a rule named '" + rule->name() + "'" : std::string("no rule")) +
              "; expected one named '" + name + "'");
    set.add(std::move(rule));
  }
  return set;
}

}  // namespace physplan::knowledge
