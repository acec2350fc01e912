// SPDX-License-Identifier: BSD-3-Clause
// The loader's checks on a finished scene: physical values outside the accepted ranges are
// refused with the range in the message, bodies that overlap at the start are refused with both
// names (touching is allowed), and the same checks run on scenes built in code.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "physplan/physics/scene.hpp"
#include "room.hpp"
#include "scene_error.hpp"

namespace pp = physplan::physics;
using physplan::physics::test_support::error_of;

namespace {

// A room of walls at +-150 with `bodies` (flow-style lines) and `more` (other sections).
std::string room(const std::string& bodies, const std::string& more = "",
                 const std::string& robot = "{radius: 10, mass: 1, start: [-100, -100]}") {
  return "length_unit: mm\n"
         "robot: " +
         robot +
         "\n"
         "goal: {position: [100, 100], radius: 10}\n" +
         more + "bodies:\n" + physplan::testing_support::kRoomWalls + bodies;
}

std::string cube(const std::string& name, double x, double y, double yaw = 0.0,
                 const std::string& rest = "mass: 0.5, category: free") {
  return "  - {name: " + name + ", shape: box, size: [20, 20, 20], pose: [" + std::to_string(x) +
         ", " + std::to_string(y) + ", " + std::to_string(yaw) + "], " + rest + "}\n";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

TEST(SceneChecks, RefusesMassesOutsideTheAcceptedRangeNamingTheRange) {
  const std::string light = error_of(room(cube("c", 0, 0, 0, "mass: 1.0e-8, category: free")));
  EXPECT_EQ(light, "t.yaml:9: bodies[c].mass: 1e-08: expected a mass in [0.001, 1000] kg");
  const std::string heavy =
      error_of(room("", "", "{radius: 10, mass: 1.0e308, start: [-100, -100]}"));
  EXPECT_EQ(heavy, "t.yaml:2: robot.mass: 1e+308: expected a mass in [0.001, 1000] kg");
  // The edges are inside.
  EXPECT_NO_THROW(pp::parse_scene(room(cube("c", 0, 0, 0, "mass: 0.001, category: free")), "t"));
}

TEST(SceneChecks, RefusesMassesTooFarApartNamingTheLightest) {
  const std::string e = error_of(room(cube("feather", 0, 0, 0, "mass: 0.01, category: free") +
                                      cube("anvil", 50, 0, 0, "mass: 20, category: free")));
  EXPECT_EQ(e,
            "t.yaml:10: bodies[anvil].mass: 20: expected at most 10 kg, 1000 times the lightest "
            "moving mass (0.01 kg, body 'feather')");
  // The robot counts: a 1 kg robot and a 0.0009 ... 1 kg pair is fine until 1000 times apart.
  EXPECT_NO_THROW(pp::parse_scene(room(cube("c", 0, 0, 0, "mass: 0.001, category: free")), "t"));
  const std::string robot = error_of(room(cube("c", 0, 0, 0, "mass: 0.5, category: free"), "",
                                          "{radius: 10, mass: 600, start: [-100, -100]}"));
  EXPECT_TRUE(starts_with(robot,
                          "t.yaml:2: robot.mass: 600: expected at most 500 kg, 1000 "
                          "times the lightest moving mass (0.5 kg, body 'c')"))
      << robot;
}

TEST(SceneChecks, RefusesLengthsOutsideTheAcceptedRange) {
  EXPECT_EQ(error_of(room("  - {name: s, shape: sphere, radius: 0.01, pose: [0, 0, 0], mass: 0.5, "
                          "category: free}\n")),
            "t.yaml:9: bodies[s].radius: 0.01: expected a length in [0.1, 10000] units");
  EXPECT_EQ(error_of(room("", "", "{radius: 20000, mass: 1, start: [-100, -100]}")),
            "t.yaml:2: robot.radius: 20000: expected a length in [0.1, 10000] units");
}

// The world's and the planning step's settings: each out of range with the loader's message,
// then the edges of the ranges, which are inside.
TEST(SceneChecks, RefusesWorldSettingsOutsideTheirRangesNamingTheRange) {
  const std::pair<const char*, const char*> refused[] = {
      {"world: {erp: 1.5}\n",
       "t.yaml:4: world.erp: 1.5: expected an error reduction parameter in [0, 1]"},
      {"world: {cfm: -1.0e-9}\n",
       "t.yaml:4: world.cfm: -1e-09: expected a constraint force mixing in [0, 1]"},
      {"world: {contact: {soft_erp: -0.1}}\n",
       "t.yaml:4: world.contact.soft_erp: -0.1: expected an error reduction parameter in [0, 1]"},
      {"world: {ode_step: 1.0e-7}\n",
       "t.yaml:4: world.ode_step: 1e-07: expected a step in [0.0001, 1] s"},
      {"world: {ode_step: 0.0001}\nplanning: {propagation_step: 0.2}\n",
       "t.yaml:5: planning.propagation_step: 0.2: expected at most 1000 steps of "
       "world.ode_step (0.0001)"},
  };
  for (const auto& [settings, error] : refused) EXPECT_EQ(error_of(room("", settings)), error);
  for (const char* settings : {"world: {erp: 0, cfm: 0, contact: {soft_erp: 1, soft_cfm: 1}}\n",
                               "world: {ode_step: 0.0001}\nplanning: {propagation_step: 0.1}\n"})
    EXPECT_NO_THROW(pp::parse_scene(room("", settings), "t")) << settings;
}

TEST(SceneChecks, RefusesABodyOverlappingAWallWithBothNames) {
  // 6 units into the east wall (its inner face is at x = 149): moving 6 west frees it.
  const std::string e = error_of(room(cube("c", 145, 0)));
  EXPECT_TRUE(starts_with(e,
                          "t.yaml:9: bodies[c].pose: (145, 0): at the start it overlaps body "
                          "'east' (line 8) by 6; expected at most 0.001"))
      << e;
}

TEST(SceneChecks, RefusesTwoMovableBodiesOverlappingAndBlamesTheLaterOne) {
  const std::string e = error_of(room(cube("a", 0, 0) + cube("b", 15, 5, 30)));
  EXPECT_TRUE(starts_with(e,
                          "t.yaml:10: bodies[b].pose: (15, 5): at the start it overlaps body "
                          "'a' (line 9) by "))
      << e;
  // A sphere and a prism, a low box under the robot's reach.
  const std::string sphere =
      error_of(room("  - {name: ball, shape: sphere, radius: 10, pose: [0, 0, 0], mass: 0.5, "
                    "category: free}\n"
                    "  - {name: tri, shape: triangular_prism, circumradius: 10, height: 5, pose: "
                    "[12, 0, 180], mass: 0.5, category: free}\n"));
  EXPECT_TRUE(starts_with(sphere,
                          "t.yaml:10: bodies[tri].pose: (12, 0): at the start it "
                          "overlaps body 'ball' (line 9)"))
      << sphere;
}

TEST(SceneChecks, AllowsTouchingAndOverlappingFixedBodies) {
  // A cube against the east wall's inner face (x = 149), another against it, and a cube 0.0005
  // deep into the north wall (inner face y = 149): all touching within the tolerance.
  EXPECT_NO_THROW(
      pp::parse_scene(room(cube("a", 139, 0) + cube("b", 119, 0) + cube("c", 0, 139.0005)), "t"));
  // 0.002 deep is an overlap.
  EXPECT_NE(error_of(room(cube("c", 0, 139.002))), "(no error)");
  // The room's walls meet at the corners, and a fixed block may sit in a wall.
  EXPECT_NO_THROW(pp::parse_scene(room(cube("block", 140, 140, 0, "category: fixed")), "t"));
  // The robot may touch a body, not sit in it.
  EXPECT_NO_THROW(pp::parse_scene(room(cube("c", -80, -100)), "t"));
  const std::string robot = error_of(room(cube("c", -81, -100)));
  EXPECT_TRUE(starts_with(robot,
                          "t.yaml:2: robot.start: (-100, -100): the robot (radius 10) "
                          "overlaps body 'c' (line 9) by 1;"))
      << robot;
}

TEST(SceneChecks, PenetrationDepthIsTheDistanceToSeparate) {
  const pp::Scene s = pp::parse_scene(
      room("  - {name: a, shape: box, size: [20, 20, 20], pose: [0, 0, 0], mass: 1, category: "
           "free}\n"
           "  - {name: ball, shape: sphere, radius: 5, pose: [40, 0, 0], mass: 1, category: "
           "free}\n"
           "  - {name: low, shape: box, size: [20, 20, 4], pose: [0, 60, 0], mass: 1, category: "
           "free}\n"),
      "t");
  pp::BodySpec a = s.bodies[4], ball = s.bodies[5], low = s.bodies[6];
  pp::BodySpec b = a;
  b.x = 17.0;  // 3 into a along x
  EXPECT_NEAR(pp::penetration_depth(a, b), 3.0, 1e-12);
  b.yaw_deg = 45.0;  // a corner 10 sqrt(2) from b's centre: 10 - (17 - 14.142) = 7.142 into a
  EXPECT_NEAR(pp::penetration_depth(a, b), 10.0 - (17.0 - 10.0 * std::sqrt(2.0)), 1e-9);
  b.x = 40.0;  // apart: at least 40 - 10 - 14.142, the gap along x
  EXPECT_LT(pp::penetration_depth(a, b), 0.0);
  EXPECT_NEAR(pp::penetration_depth(a, b), pp::penetration_depth(b, a), 1e-12);
  b.yaw_deg = 0.0;
  b.x = 25.0;  // side by side, 5 apart
  EXPECT_NEAR(pp::penetration_depth(a, b), -5.0, 1e-12);
  b.x = 5.0;  // b deep inside a: moving it 15 along x frees it
  EXPECT_NEAR(pp::penetration_depth(a, b), 15.0, 1e-12);
  ball.x = 12.0;  // its centre 2 from a's face, at height 5 < 20: 3 deep
  EXPECT_NEAR(pp::penetration_depth(a, ball), 3.0, 1e-12);
  ball.x = 0.0;  // above a low box's footprint, centre 1 above its top
  ball.y = 60.0;
  EXPECT_NEAR(pp::penetration_depth(low, ball), 4.0, 1e-12);
  pp::BodySpec other = ball;  // two spheres side by side at the same height
  other.x = 8.0;
  EXPECT_NEAR(pp::penetration_depth(ball, other), 2.0, 1e-12);
}

TEST(SceneChecks, ValidateSceneChecksScenesBuiltInCode) {
  pp::Scene s = pp::parse_scene(room(cube("c", 0, 0)), "built.yaml");
  s.bodies[4].mass = 1e-9;
  s.bodies[4].line = 0;  // as built in code
  try {
    pp::validate_scene(s);
    ADD_FAILURE() << "a 1e-9 kg body was accepted";
  } catch (const pp::SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "built.yaml:1: bodies[c].mass: 1e-09: expected a mass in [0.001, 1000] kg");
  }
  s.bodies[4].mass = 0.5;
  s.bodies[4].x = 148.0;
  EXPECT_THROW(pp::validate_scene(s), pp::SceneError);
}

// The broad phase reports exactly the overlap that a check of every pair finds first: on random
// rooms of 200 small bodies, some fixed, many overlapping.
TEST(SceneChecks, SortAndSweepFindsWhatEveryPairFinds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-140.0, 140.0), yaw(0.0, 90.0);
  int refused = 0;
  for (int trial = 0; trial < 10; ++trial) {
    pp::Scene s = pp::parse_scene(room(""), "t.yaml");
    for (int k = 0; k < 200; ++k) {
      pp::BodySpec b = s.bodies[0];  // a box; resized below
      b.name = "c" + std::to_string(k);
      const double e = 2.0 + 0.3 * trial;  // denser rooms as the trials go on
      b.size = {e, e, e};
      b.height = e;
      b.polygon = {{-e / 2, -e / 2}, {e / 2, -e / 2}, {e / 2, e / 2}, {-e / 2, e / 2}};
      b.x = at(rng);
      b.y = at(rng);
      b.yaw_deg = yaw(rng);
      b.category = k % 5 == 0 ? pp::Category::kFixed : pp::Category::kFree;
      b.mass = b.movable() ? 0.5 : 0.0;
      b.line = 10 + k;
      s.bodies.push_back(b);
    }
    // Every pair, robot first, with the loader's rule: the robot, else the movable body, else
    // the later one is blamed; the first blamed body in file order is reported.
    std::vector<pp::BodySpec> all{pp::robot_body(s.robot)};
    all.insert(all.end(), s.bodies.begin(), s.bodies.end());
    std::tuple<std::size_t, std::size_t> first{all.size(), all.size()};
    for (std::size_t i = 0; i < all.size(); ++i)
      for (std::size_t j = i + 1; j < all.size(); ++j) {
        if (!all[i].movable() && !all[j].movable()) continue;
        if (pp::penetration_depth(all[i], all[j]) <= pp::kTouchTolerance) continue;
        const bool i_blamed = i == 0 || !all[j].movable();
        first = std::min(first, i_blamed ? std::tuple{i, j} : std::tuple{j, i});
      }
    std::string e = "(no error)";
    try {
      pp::validate_scene(s);
    } catch (const pp::SceneError& error) {
      e = error.what();
      ++refused;
    }
    const auto [blamed, other] = first;
    if (blamed == all.size()) {
      EXPECT_EQ(e, "(no error)");
      continue;
    }
    const std::string field = blamed == 0 ? "robot.start" : "bodies[" + all[blamed].name + "].pose";
    EXPECT_TRUE(starts_with(
        e, "t.yaml:" + std::to_string(std::max(1, all[blamed].line)) + ": " + field + ": "))
        << e;
    EXPECT_NE(e.find("overlaps body '" + all[other].name + "'"), std::string::npos) << e;
  }
  EXPECT_GE(refused, 8);  // the test saw overlaps, not only empty rooms
}
