// SPDX-License-Identifier: BSD-3-Clause
// Assignment 04's given part (tutorials/coursework/04_through_the_door/push_rrt.cpp: settings,
// setup, add_node, reset, best_path, the registry entry) is written out for students next to the
// iterate() they write. These tests keep it equal to the library's RRT: with the teacher's
// iterate() (tutorials/coursework/teacher/04_through_the_door/iterate.cpp), PushRrt grows the
// same tree, node for node, and returns the same path as physplan::Rrt under the same seed.
#include <gtest/gtest.h>

#include <stdexcept>

#include <physplan/planners/registry.hpp>
#include <physplan/planners/rrt.hpp>
#include <physplan/systems/point_mass.hpp>

#include "push_rrt.hpp"

namespace {

using physplan::Index;

void expect_same_tree(const physplan::Tree& a, const physplan::Tree& b) {
  ASSERT_EQ(a.size(), b.size());
  for (Index i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.parent(i), b.parent(i)) << i;
    ASSERT_EQ(a.steps(i), b.steps(i)) << i;
    for (std::size_t c = 0; c < a.state(i).size(); ++c) ASSERT_EQ(a.state(i)[c], b.state(i)[c]);
    for (std::size_t c = 0; c < a.control(i).size(); ++c)
      ASSERT_EQ(a.control(i)[c], b.control(i)[c]);
  }
}

TEST(CourseworkRrt, GivenPartWithTheTeachersIterateIsTheLibrarysRrt) {
  for (const char* scene : {"open_field", "narrow_passage"}) {
    for (int samples : {1, 4}) {
      SCOPED_TRACE(std::string(scene) + ", control_samples " + std::to_string(samples));
      physplan::point_mass::PointMassSystem system(physplan::point_mass::scene_by_name(scene));
      physplan::Rrt library(system.problem(),
                            {.goal_bias = 0.1, .control_samples = samples, .seed = 5});
      coursework::PushRrt given(system.problem(),
                                {.goal_bias = 0.1, .control_samples = samples, .seed = 5});
      const physplan::PlannerResult a = library.solve({.max_iterations = 3000});
      const physplan::PlannerResult b = given.solve({.max_iterations = 3000});
      EXPECT_GT(library.tree().size(), 20);
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.counters.iterations, b.counters.iterations);
      expect_same_tree(library.tree(), *given.exploration_tree());
      EXPECT_EQ(a.path.states, b.path.states);
      EXPECT_EQ(a.path.controls, b.path.controls);
      EXPECT_EQ(a.path.steps, b.path.steps);
      EXPECT_EQ(a.goal_distance, b.goal_distance);

      // reset() forgets everything: a second solve from scratch grows the same tree again.
      library.clear();
      given.clear();
      library.reseed(9);
      given.reseed(9);
      library.solve({.max_iterations = 500});
      given.solve({.max_iterations = 500});
      expect_same_tree(library.tree(), *given.exploration_tree());
    }
  }
}

TEST(CourseworkRrt, GivenSettingsHaveTheLibrarysRanges) {
  physplan::point_mass::PointMassSystem system(physplan::point_mass::open_field());
  for (double bias : {-0.1, 1.1}) {
    EXPECT_THROW(physplan::Rrt(system.problem(), {.goal_bias = bias}), std::invalid_argument);
    EXPECT_THROW(coursework::PushRrt(system.problem(), {.goal_bias = bias}), std::invalid_argument);
  }
  EXPECT_THROW(physplan::Rrt(system.problem(), {.control_samples = 0}), std::invalid_argument);
  EXPECT_THROW(coursework::PushRrt(system.problem(), {.control_samples = 0}),
               std::invalid_argument);
}

TEST(CourseworkRrt, RegistersUnderItsName) {
  coursework::register_push_rrt();
  EXPECT_TRUE(physplan::has_planner(std::string(coursework::kPlannerName)));
}

}  // namespace
