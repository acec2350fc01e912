// SPDX-License-Identifier: BSD-3-Clause
// The push world's physics: contacts where they should be, a cube that rests flat and slides
// without tipping, stiff contacts, and no energy from nowhere.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "room.hpp"

#include "physplan/physics/world.hpp"

namespace pp = physplan::physics;
using physplan::Real;

namespace {

// An empty room (walls at +-150) with one free cube; `extra` adds body lines, `world` fields.
pp::Scene room_with_cube(double cube_x, double cube_y, const std::string& extra = "",
                         const std::string& world = "") {
  const std::string text =
      "length_unit: mm\n"
      "world: {" +
      world +
      "friction: {default: 0.15, pairs: [{between: [robot, floor], mu: 0}]}}\n"
      "robot: {radius: 10, mass: 1, start: [-100, -100]}\n"
      "goal: {position: [100, 100], radius: 10}\n"
      "bodies:\n" +
      std::string(physplan::testing_support::kRoomWalls) +
      "  - {name: cube, shape: box, size: [20, 20, 20], pose: [" + std::to_string(cube_x) + ", " +
      std::to_string(cube_y) + ", 0], mass: 0.5, category: free}\n" + extra;
  return pp::parse_scene(text, "room.yaml");
}

constexpr int kCube = pp::kBodyStateSize;  // the cube's 13 numbers follow the robot's

int floor_contacts(const pp::World& w, int who) {
  int n = 0;
  for (const pp::Contact& c : w.contacts())
    if (c.a == who && c.b == pp::kFloorId) ++n;
  return n;
}

}  // namespace

TEST(Contacts, NormalsPointFromTheFirstParticipantToTheSecond) {
  pp::World w(room_with_cube(0, 0));
  std::vector<Real> x = w.initial_state();
  x[0] = -19.0;  // the robot 1 unit into the cube's west face
  x[1] = 0.0;
  w.write_state(x);
  bool found = false;
  for (const pp::Contact& c : w.contacts()) {
    if (c.a != pp::kRobotId || c.b != 4) continue;  // scene body 4 is the cube
    found = true;
    EXPECT_NEAR(c.normal.x(), 1.0, 1e-9);  // from the robot towards the cube
    EXPECT_NEAR(c.depth, 1.0, 1e-9);
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(floor_contacts(w, pp::kRobotId), 1);
  EXPECT_EQ(floor_contacts(w, 4), 4);  // the cube's four bottom corners
}

TEST(Contacts, CubeRestsFlatOnTheFloor) {
  pp::World w(room_with_cube(0, 0, "", "sleep_resting_bodies: false, "));  // ODE's own rest
  for (int i = 0; i < 200; ++i) {
    w.step(0.0, 0.0);
    ASSERT_EQ(floor_contacts(w, 4), 4) << "step " << i;
  }
  std::vector<Real> x(static_cast<std::size_t>(w.state_dimension()));
  w.read_state(x);
  EXPECT_NEAR(x[kCube + 2], 10.0, 1e-3);                     // z: resting on its face
  EXPECT_NEAR(std::fabs(x[kCube + pp::kQuat]), 1.0, 1e-12);  // not turned
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(x[kCube + pp::kLinVel + k], 0.0, 1e-6);
    EXPECT_NEAR(x[kCube + pp::kAngVel + k], 0.0, 1e-6);
  }
}

TEST(Contacts, CubeSlidesWithoutTippingAndFrictionStopsIt) {
  pp::World w(room_with_cube(-60, 0));
  std::vector<Real> x = w.initial_state();
  const Real v0 = 10.0;
  x[kCube + pp::kLinVel] = v0;  // thrown along +x, sliding on the floor
  w.write_state(x);
  Real max_tilt = 0.0;
  for (int i = 0; i < 200; ++i) {
    w.step(0.0, 0.0);
    w.read_state(x);
    max_tilt = std::max(
        {max_tilt, std::fabs(x[kCube + pp::kQuat + 1]), std::fabs(x[kCube + pp::kQuat + 2])});
    // Four corners on the floor; once it rests, its floor contacts do not act (not listed).
    ASSERT_EQ(floor_contacts(w, 4), w.resting(1) ? 0 : 4) << "step " << i;
  }
  EXPECT_TRUE(w.resting(1));  // stopped, it sleeps
  EXPECT_LT(max_tilt, 1e-6);
  EXPECT_NEAR(x[kCube + pp::kLinVel], 0.0, 1e-6);  // stopped
  // Coulomb friction decelerates by mu g: it stops after v0^2 / (2 mu g) (34 units), give or
  // take the one-step discretisation.
  const Real expected = v0 * v0 / (2.0 * 0.15 * 9.8);
  EXPECT_NEAR(x[kCube] - (-60.0), expected, 1.0);
}

TEST(Contacts, RobotPushingWithFullForceDoesNotSinkIntoABox) {
  // The robot pushes the cube against the east wall with 10 N for 3.5 s.
  pp::World w(room_with_cube(138.9, 0));
  std::vector<Real> x = w.initial_state();
  x[0] = 118.9;  // 0.1 units from the cube
  x[1] = 0.0;
  w.write_state(x);
  Real deepest = 0.0;
  for (int i = 0; i < 50; ++i) {
    ASSERT_EQ(w.step(10.0, 0.0), pp::StepResult::kOk) << "step " << i;  // the solver held
    for (const pp::Contact& c : w.contacts())
      if (c.a == pp::kRobotId && c.b == 4) deepest = std::max(deepest, c.depth);
  }
  w.read_state(x);
  EXPECT_GT(deepest, 0.0);             // it did push
  EXPECT_LT(deepest, 0.05);            // "well under one unit"
  EXPECT_NEAR(x[kCube], 139.0, 0.05);  // the cube is held by the wall
}

TEST(World, EnergyDoesNotGrowWithoutControlOrContact) {
  pp::World w(room_with_cube(100, 100));
  std::vector<Real> x = w.initial_state();
  x[pp::kLinVel] = 5.0;  // the robot glides and spins on the frictionless floor
  x[pp::kLinVel + 1] = 3.0;
  x[pp::kAngVel + 2] = 2.0;
  w.write_state(x);
  const Real e0 = w.energy();
  for (int i = 0; i < 40; ++i) {
    w.step(0.0, 0.0);
    EXPECT_LE(w.energy(), e0 * (1.0 + 1e-9)) << "step " << i;
  }
  w.read_state(x);
  EXPECT_NEAR(x[pp::kLinVel], 5.0, 1e-6);  // no friction: it keeps its speed
}

TEST(World, WritingThenReadingGivesTheStateBack) {
  pp::World w(room_with_cube(0, 0));
  std::vector<Real> x = w.initial_state(), y(x.size());
  // A state ODE produced: the robot hits the cube off-centre, so the cube turns.
  x[0] = -25.0;
  x[1] = 8.0;
  x[pp::kLinVel] = 8.0;
  w.write_state(x);
  for (int i = 0; i < 30; ++i) w.step(10.0, 0.0);
  w.read_state(x);
  ASSERT_GT(std::fabs(x[kCube + pp::kQuat + 3]), 1e-3);  // the cube did turn
  w.write_state(x);
  w.read_state(y);
  EXPECT_EQ(x, y);  // bit for bit: stored states are canonical

  // Any unit quaternion comes back within rounding (ODE normalises it).
  x[kCube + pp::kQuat] = std::cos(0.3);
  x[kCube + pp::kQuat + 3] = std::sin(0.3);
  w.write_state(x);
  w.read_state(y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-15) << i;
}

TEST(World, QuickStepIsDeterministicWhenReseeded) {
  pp::Scene scene = room_with_cube(0, 0);
  scene.world.solver = pp::Solver::kQuickStep;
  pp::World w(scene);
  std::vector<Real> x = w.initial_state(), a(x.size()), b(x.size());
  x[0] = -25.0;
  x[1] = 5.0;
  for (std::vector<Real>* out : {&a, &b}) {
    w.write_state(x);
    for (int i = 0; i < 20; ++i) w.step(10.0, 1.0);
    w.read_state(*out);
  }
  EXPECT_EQ(a, b);
}

// Rigid constraints (no constraint force mixing, ODE's "hard" setting): the robot pressing the
// cube into the wall asks ODE's LCP solver for more than it can give, and it fails on some steps.
TEST(World, StepSaysWhenTheLcpSolverFailedAndOnlyForThatStep) {
  pp::World w(room_with_cube(138.9, 0, "", "cfm: 0, contact: {soft_cfm: 0}, "));
  std::vector<Real> x = w.initial_state();
  x[0] = 118.9;  // 0.1 units from the cube, which is 0.1 units from the east wall
  x[1] = 0.0;
  w.write_state(x);
  std::vector<pp::StepResult> results;
  for (int i = 0; i < 20; ++i) results.push_back(w.step(10.0, 0.0));
  int failed = 0, ok_after_failed = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    failed += results[i] == pp::StepResult::kSolverFailed ? 1 : 0;
    if (i > 0 && results[i - 1] == pp::StepResult::kSolverFailed &&
        results[i] == pp::StepResult::kOk)
      ++ok_after_failed;
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(ok_after_failed, 0);  // a failure is the failing step's, not the next one's
}

TEST(World, AnLcpMessageOutsideAStepIsNotBlamedOnTheNextStep) {
  pp::World w(room_with_cube(0, 0));
  dMessage(d_ERR_LCP, "raised by the test, between two steps");
  EXPECT_EQ(w.step(0.0, 0.0), pp::StepResult::kOk);
}
