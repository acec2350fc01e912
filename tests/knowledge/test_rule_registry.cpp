// SPDX-License-Identifier: BSD-3-Clause
// The rule registry: the paper's three rules by name, "paper" for the three, rules of one's own,
// and every refusal naming the list's flag and the known names.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/testing_support/refusal.hpp"

namespace physplan::knowledge {
namespace {

using testing_support::expect_refusal_naming;

std::vector<std::string> names_of(const RuleSet& set) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < set.size(); ++i) names.push_back(set.rule(i).name());
  return names;
}

TEST(RuleRegistry, PaperIsThePaperRulesInTheirOrder) {
  EXPECT_EQ(expand_rule_names({"paper"}),
            (std::vector<std::string>{"axis-only", "in-bounds", "free-push"}));
  physics::PushSystem system(
      physics::load_scene(std::string(PHYSPLAN_SCENE_DIR) + "/paper_b.yaml"));
  const AbstractKnowledge k = derive_abstract_knowledge(system);
  EXPECT_EQ(names_of(make_rule_set(k, {"paper"})), names_of(RuleSet::paper_rules(k)));
  EXPECT_EQ(names_of(make_rule_set(k, {"in-bounds"})), std::vector<std::string>{"in-bounds"});
}

TEST(RuleRegistry, AnOwnRuleJoinsThePaperRules) {
  register_rule({"test-never", "rejects every step", [](const AbstractKnowledge&) {
                   return make_rule(
                       "test-never", "rejects every step",
                       [](const InstantiatedKnowledge&) { return Verdict::fail("never"); });
                 }});
  EXPECT_TRUE(has_rule("test-never"));
  physics::PushSystem system(
      physics::load_scene(std::string(PHYSPLAN_SCENE_DIR) + "/paper_a.yaml"));
  const AbstractKnowledge k = derive_abstract_knowledge(system);
  RuleSet set = make_rule_set(k, {"paper", "test-never"});
  EXPECT_EQ(names_of(set).back(), "test-never");
  EXPECT_FALSE(set.is_state_valid(system.start(), {}));
  EXPECT_EQ(set.last_rejection().rule, "test-never");
  expect_refusal_naming("a rule named 'test-never' is already registered", [] {
    register_rule(
        {"test-never", "again", [](const AbstractKnowledge&) { return in_bounds_rule(); }});
  });
}

TEST(RuleRegistry, RefusalsNameTheFlagAndTheKnownRules) {
  expect_refusal_naming(
      "--rules: unknown rule 'nope'; known: paper, axis-only, in-bounds, "
      "free-push",
      [] {
        expand_rule_names({"paper", "nope"}, "--rules");
      });
  expect_refusal_naming("--rules: rule 'in-bounds' is given twice ('paper' holds it)", [] {
    expand_rule_names({"paper", "in-bounds"}, "--rules");
  });
  expect_refusal_naming("--rules: expected at least one rule",
                        [] { expand_rule_names({}, "--rules"); });
  expect_refusal_naming("names the paper's rules as a group", [] {
    register_rule({"paper", "", [](const AbstractKnowledge&) { return in_bounds_rule(); }});
  });
  // A factory whose rule has another name than its entry would count under the wrong name.
  register_rule({"test-misnamed", "", [](const AbstractKnowledge&) { return in_bounds_rule(); }});
  physics::PushSystem system(
      physics::load_scene(std::string(PHYSPLAN_SCENE_DIR) + "/paper_a.yaml"));
  const AbstractKnowledge k = derive_abstract_knowledge(system);
  expect_refusal_naming(
      "its factory made a rule named 'in-bounds'; expected one named 'test-misnamed'",
      [&] { make_rule_set(k, {"test-misnamed"}); });
}

}  // namespace
}  // namespace physplan::knowledge
