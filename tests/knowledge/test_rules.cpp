// SPDX-License-Identifier: BSD-3-Clause
// The rules on hand-built contact situations in the paper's scenes, and the rule set's counts
// and explanations.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "physplan/knowledge/rule_set.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/testing_support/refusal.hpp"

namespace physplan::knowledge {
namespace {

using physics::Contact;
using physics::kRobotId;

std::string scene_path(const std::string& name) {
  return std::string(PHYSPLAN_SCENE_DIR) + "/" + name + ".yaml";
}

// A contact between the robot and scene body `body`, normal pointing from the robot into it.
Contact robot_touches(int body, Eigen::Vector3d normal) {
  Contact c;
  c.a = kRobotId;
  c.b = body;
  c.normal = normal.normalized();
  c.position = Eigen::Vector3d::Zero();
  c.depth = 0.1;
  return c;
}

class SceneB : public ::testing::Test {
 protected:
  SceneB()
      : system(physics::load_scene(scene_path("paper_b"))),
        knowledge(derive_abstract_knowledge(system)),
        rules(RuleSet::paper_rules(knowledge)),
        door(system.scene().find_body("door")),
        state(system.start()) {}
  bool step_ok(const std::vector<Contact>& contacts) {
    return rules.is_step_valid(system.start(), state, contacts);
  }

  physics::PushSystem system;
  AbstractKnowledge knowledge;
  RuleSet rules;
  int door;
  std::vector<Real> state;
};

TEST_F(SceneB, AbstractKnowledgeNamesTheDoorItsAxisAndItsFaces) {
  ASSERT_GE(door, 0);
  const BodyKnowledge& b = knowledge.body(door);
  EXPECT_EQ(b.category, physics::Category::kConstrained);
  EXPECT_NEAR(b.axis_world.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.axis_world.y(), 1.0, 1e-12);
  // The cube's yaw is 90 deg: the world's y is the body's x, and the two faces facing +-y in
  // the world are the manipulation regions.
  EXPECT_NEAR(std::fabs(b.axis_body.x()), 1.0, 1e-12);
  ASSERT_EQ(b.regions.size(), 2u);
  for (const ManipulationRegion& r : b.regions)
    EXPECT_NEAR(std::fabs(r.outward_body.x()), 1.0, 1e-9);
  EXPECT_EQ(knowledge.goal_occupied_by, -1);
  EXPECT_NE(knowledge.describe().find("door: constrained"), std::string::npos);
}

TEST_F(SceneB, PushOnTheAllowedFacePasses) {
  // The robot north of the door, pushing south (-y): along the axis.
  EXPECT_TRUE(step_ok({robot_touches(door, {0, -1, 0})}));
  EXPECT_TRUE(step_ok({robot_touches(door, {0.2, 1, 0})}));  // 11 deg off: within 25
}

TEST_F(SceneB, PushOnASideFaceFailsWithTheReason) {
  EXPECT_FALSE(step_ok({robot_touches(door, {1, 0, 0})}));  // from the west, pushing east
  EXPECT_EQ(rules.last_rejection().rule, "axis-only");
  EXPECT_NE(rules.last_rejection().verdict.reason.find("side face"), std::string::npos)
      << rules.last_rejection().verdict.reason;
  EXPECT_NE(rules.last_rejection().verdict.reason.find("door"), std::string::npos);
}

TEST_F(SceneB, DoorMayMoveAlongItsAxisButNotAcrossOrTurn) {
  const int o = system.state_offset(door);
  state[static_cast<std::size_t>(o + 1)] += 15.0;  // 15 along y: allowed
  EXPECT_TRUE(step_ok({}));
  state[static_cast<std::size_t>(o + 0)] += 5.0;  // 5 across (x): more than 3
  EXPECT_FALSE(step_ok({}));
  EXPECT_NE(rules.last_rejection().verdict.reason.find("drifted"), std::string::npos);

  state = system.start();
  // Turn the door by 20 deg about z (quaternion w, x, y, z).
  const double half = 20.0 * M_PI / 360.0;
  const std::vector<Real> q0(state.begin() + o + 3, state.begin() + o + 7);
  const Eigen::Quaterniond turned = Eigen::Quaterniond(std::cos(half), 0, 0, std::sin(half)) *
                                    Eigen::Quaterniond(q0[0], q0[1], q0[2], q0[3]);
  state[static_cast<std::size_t>(o + 3)] = turned.w();
  state[static_cast<std::size_t>(o + 4)] = turned.x();
  state[static_cast<std::size_t>(o + 5)] = turned.y();
  state[static_cast<std::size_t>(o + 6)] = turned.z();
  EXPECT_FALSE(step_ok({}));
  EXPECT_NE(rules.last_rejection().verdict.reason.find("turned"), std::string::npos);
}

TEST_F(SceneB, TouchingAFixedBodyIsLeftToPhysics) {
  // No rule judges fixed bodies: the push propagator stops at the first ODE step in which the
  // robot touches one, before the rules are asked (test_planning_with_rules.cpp).
  const int wall = system.scene().find_body("wall1");
  EXPECT_TRUE(step_ok({robot_touches(wall, {0, -1, 0})}));
}

TEST_F(SceneB, FreeCubesMayBePushedFromAnywhere) {
  const int cube = system.scene().find_body("cube2");
  for (const Eigen::Vector3d& n :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, -1, 0.3)})
    EXPECT_TRUE(step_ok({robot_touches(cube, n)}));
}

TEST_F(SceneB, ABodyOutOfBoundsFails) {
  const int cube = system.scene().find_body("cube1");
  state[static_cast<std::size_t>(system.state_offset(cube) + 1)] = -160.0;
  EXPECT_FALSE(step_ok({}));
  EXPECT_EQ(rules.last_rejection().rule, "in-bounds");
}

TEST_F(SceneB, CountsGoToTheFirstFailingRuleAndExplainListsAll) {
  const int cube = system.scene().find_body("cube1");
  const std::vector<Contact> side_push{robot_touches(door, {1, 0, 0})};
  state[static_cast<std::size_t>(system.state_offset(cube) + 1)] = -160.0;  // out of bounds
  EXPECT_FALSE(step_ok(side_push));  // breaks axis-only and in-bounds: axis-only counts it
  EXPECT_FALSE(step_ok({}));         // in-bounds only
  const std::vector<Real> out_of_bounds = state;
  state = system.start();
  EXPECT_TRUE(step_ok({}));
  const std::vector<RuleCount> counts = rules.counts();
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[0].name, "axis-only");
  EXPECT_EQ(counts[0].rejected, 1);
  EXPECT_EQ(counts[1].name, "in-bounds");
  EXPECT_EQ(counts[1].rejected, 1);
  EXPECT_EQ(counts[2].rejected, 0);
  EXPECT_EQ(rules.steps_checked(), 3);
  EXPECT_NE(rules.report().find("axis-only rejected 33.3 % of 3 steps"), std::string::npos)
      << rules.report();

  const std::vector<RuleExplanation> why = rules.explain(system.start(), out_of_bounds, side_push);
  ASSERT_EQ(why.size(), 3u);
  EXPECT_FALSE(why[0].verdict.ok);
  EXPECT_FALSE(why[1].verdict.ok);
  EXPECT_TRUE(why[2].verdict.ok);
  EXPECT_EQ(rules.steps_checked(), 3);  // explaining counts nothing
}

TEST_F(SceneB, AUserRuleIsAFewLines) {
  // "Keep the free cubes out of the goal region."
  rules.add(make_rule("cubes-out-of-goal", "free cubes stay out of the goal disc",
                      [](const InstantiatedKnowledge& now) {
                        for (const BodyKnowledge& b : now.abstract().bodies) {
                          if (b.category != physics::Category::kFree) continue;
                          const double d =
                              (now.motion(b.body).position - now.abstract().goal_position).norm();
                          if (d < now.abstract().goal_radius + 10.0)
                            return Verdict::fail("'" + b.name + "' entered the goal region");
                        }
                        return Verdict::pass();
                      }));
  const int cube = system.scene().find_body("cube1");
  const int o = system.state_offset(cube);
  state[static_cast<std::size_t>(o)] = knowledge.goal_position.x();
  state[static_cast<std::size_t>(o + 1)] = knowledge.goal_position.y();
  EXPECT_FALSE(step_ok({}));
  EXPECT_EQ(rules.last_rejection().rule, "cubes-out-of-goal");
  EXPECT_THROW(rules.add(free_push_rule()), std::invalid_argument);  // names are unique
}

TEST(SceneC, TheGoalIsOccupiedByTheConstrainedCube) {
  physics::PushSystem system(physics::load_scene(scene_path("paper_c")));
  const AbstractKnowledge k = derive_abstract_knowledge(system);
  ASSERT_GE(k.goal_occupied_by, 0);
  EXPECT_EQ(k.body(k.goal_occupied_by).category, physics::Category::kConstrained);
  EXPECT_NEAR(k.body(k.goal_occupied_by).axis_world.x(), 1.0, 1e-12);
}

TEST(SceneA, NothingIsConstrainedAndTheGoalIsFree) {
  physics::PushSystem system(physics::load_scene(scene_path("paper_a")));
  const AbstractKnowledge k = derive_abstract_knowledge(system);
  EXPECT_EQ(k.goal_occupied_by, -1);
  for (const BodyKnowledge& b : k.bodies) EXPECT_NE(b.category, physics::Category::kConstrained);
}

TEST(RuleTolerances, RejectBadValuesNamingTheField) {
  testing_support::expect_refusal_naming("face_angle_deg",
                                         [] { axis_only_rule({.face_angle_deg = 95.0}); });
  EXPECT_THROW(axis_only_rule({.max_drift = -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace physplan::knowledge
