// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/knowledge/rule_registry.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <set>

namespace physplan::knowledge {

namespace {

// What "paper" stands for, in the order of rules.hpp (and of RuleSet::paper_rules).
constexpr std::array<std::string_view, 3> kPaperRuleNames{"axis-only", "in-bounds", "free-push"};

struct Registry {
  std::mutex mutex;
  std::vector<RuleEntry> entries;
  Registry() {
    entries.push_back({"axis-only",
                       "a constrained body is pushed only on the faces normal to its axis, and "
                       "moves only along it",
                       [](const AbstractKnowledge&) { return axis_only_rule(); }});
    entries.push_back({"in-bounds", "every body stays within the state bounds",
                       [](const AbstractKnowledge&) { return in_bounds_rule(); }});
    entries.push_back({"free-push", "free bodies may be pushed from anywhere",
                       [](const AbstractKnowledge&) { return free_push_rule(); }});
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

// The entry of that name, or null; the caller holds the lock.
const RuleEntry* find(const Registry& r, std::string_view name) {
  for (const RuleEntry& e : r.entries)
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace

void register_rule(RuleEntry entry) {
  check(!entry.name.empty(), "register_rule: expected a non-empty name");
  check(entry.name != kPaperRules,
        "register_rule: '" + entry.name + "' names the paper's rules as a group; choose another");
  check(static_cast<bool>(entry.make), "register_rule: '" + entry.name + "' has no factory");
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  check(find(r, entry.name) == nullptr,
        "register_rule: a rule named '" + entry.name + "' is already registered");
  r.entries.push_back(std::move(entry));
}

std::vector<std::string> rule_names() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const RuleEntry& e : r.entries) names.push_back(e.name);
  return names;
}

bool has_rule(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  return find(r, name) != nullptr;
}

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
    RuleFactory make;
    {
      Registry& r = registry();
      std::lock_guard lock(r.mutex);
      make = find(r, name)->make;  // a copy: the factory runs without the lock
    }
    std::unique_ptr<Rule> rule = make(knowledge);
    check(rule != nullptr && rule->name() == name,
          "rule '" + name + "': its factory made " +
              (rule ? "a rule named '" + rule->name() + "'" : std::string("no rule")) +
              "; expected one named '" + name + "'");
    set.add(std::move(rule));
  }
  return set;
}

}  // namespace physplan::knowledge
