// SPDX-License-Identifier: BSD-3-Clause
// Degenerate steps: input on which ODE would abort the whole process ("!bSafeNormalize4Fault"
// failed in dxNormalize4()) is never given to it. The world refuses such a step and says so
// (StepResult), and the propagator stops before it, as it does when the LCP solver fails.
//
// The paper_c state below is where RRT (seed 20070, goal bias 0.05, the paper's rules) aborted
// the benchmark: cube1 leans on prism2, ODE's contact ERP pushes it out until the two touch
// exactly, and libccd's EPA then reports the contact with depth 0 and a zero normal. ODE's
// friction directions of a zero normal are NaN, and so was cube1's angular velocity.
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "physplan/physics/push_system.hpp"

namespace pp = physplan::physics;
using physplan::Real;

namespace {

const std::string kScenes = PHYSPLAN_SCENES_DIR;

// paper_c with every body simulated at every step: asleep, cube1 would rest where it leans (its
// contact with prism2 is 1.6e-8 deep, far from pressing: world.hpp) and never be pushed out.
pp::Scene paper_c_awake() {
  pp::Scene scene = pp::load_scene(kScenes + "/paper_c.yaml");
  scene.world.sleep_resting_bodies = false;
  return scene;
}

// The propagation RRT was running when ODE aborted, in hex floats (bit for bit): the robot, then
// goal_cube, cube1, cube2, cube3 (13 numbers each, see world.hpp). cube1 leans on prism2.
using BodyState = std::array<Real, pp::kBodyStateSize>;
const BodyState kRobot = {-0x1.00312cfa81a0dp+4, 0x1.322a1726850d8p+6,  0x1.3ffffe33a218fp+3,
                          0x1.4b9a542dea0b3p-1,  0x1.2792ff3fa4c9ep-24, -0x1.bcd7743394204p-25,
                          -0x1.861b6b1b9b4d9p-1, -0x1.6a7969349262p+1,  0x1.66cfa138bc50ap+2,
                          -0x1.66665e440732p-50, 0x1.9ab1cd3808863p-27, -0x1.99502a483c68dp-27,
                          -0x1.d52ffbb4183c3p-3};
const BodyState kCube1 = {0x1.3616298466114p+5,  0x1.9dc3c2b28279fp+5,   0x1.3fffffc674432p+3,
                          0x1.aa389f853443dp-3,  -0x1.7dcab4e611dap-33,  0x1.9c38dfcfdf53fp-36,
                          0x1.f4ca12915e884p-1,  -0x1.c53f38c2cad36p-23, 0x1.4ec191625ae5ap-24,
                          -0x1.ae147bf7c794p-52, 0x1.054a781dbf481p-29,  0x1.7c20efc326187p-28,
                          0x1.c39e2abdb69eap-27};
// The other cubes at rest at their scene poses (x, y, 10, unit quaternion).
BodyState at_rest(Real x, Real y) { return {x, y, 10, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0}; }

std::vector<Real> leaning_cube() {
  std::vector<Real> x;
  for (const BodyState& body :
       {kRobot, at_rest(100, -102), kCube1, at_rest(-50, -80), at_rest(120, 30)})
    x.insert(x.end(), body.begin(), body.end());
  return x;
}
const std::vector<Real> kLeaningCube = leaning_cube();
const std::vector<Real> kControl = {0x1.00f875fedd008p+1, -0x1.c3898ce90d862p+1};
constexpr int kSteps = 46;         // the control's duration in that propagation
constexpr int kDegenerateAt = 19;  // the step after which cube1 and prism2 touch exactly

bool all_finite(const std::vector<Real>& x) {
  for (const Real v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

TEST(DegenerateStep, ExactTouchWithoutANormalIsRefusedNotGivenToOde) {
  pp::World world(paper_c_awake());
  world.write_state(kLeaningCube);
  ASSERT_FALSE(world.degenerate());
  int step = 0;
  pp::StepResult result = pp::StepResult::kOk;
  while (step < kSteps && result == pp::StepResult::kOk) {
    result = world.step(kControl[0], kControl[1]);
    ++step;
  }
  // FCL 0.7 with libccd 2.1: the exact touch happens after step 19. Before the guard, step 20
  // aborted the process inside dWorldStep.
  ASSERT_EQ(step, kDegenerateAt) << "cube1 never touched prism2 exactly (another FCL?)";
  EXPECT_EQ(result, pp::StepResult::kDegenerate) << pp::to_string(result);
  EXPECT_TRUE(world.degenerate());
  for (const pp::Contact& c : world.contacts())  // what is left is sound
    EXPECT_NEAR(c.normal.squaredNorm(), 1.0, 1e-9);

  std::vector<Real> before(kLeaningCube.size()), after(kLeaningCube.size());
  world.read_state(before);
  // Refused: the world stays as it is.
  EXPECT_EQ(world.step(kControl[0], kControl[1]), pp::StepResult::kRefused);
  world.read_state(after);
  EXPECT_EQ(std::memcmp(before.data(), after.data(), before.size() * sizeof(Real)), 0);
  EXPECT_TRUE(all_finite(after));
}

TEST(DegenerateStep, PropagationStopsBeforeTheDegenerateStep) {
  pp::PushSystem system(paper_c_awake());
  pp::PushPropagator& prop = system.propagator();
  std::vector<Real> to(kLeaningCube.size());
  EXPECT_EQ(prop.propagate_while_valid(kLeaningCube, kControl, kSteps, to), kDegenerateAt - 1);
  EXPECT_EQ(prop.last_stop_reason(), pp::StopReason::kDegenerate);
  EXPECT_EQ(prop.stops()[static_cast<std::size_t>(pp::StopReason::kDegenerate)], 1);
  EXPECT_TRUE(all_finite(to));
  EXPECT_TRUE(prop.is_valid(to));  // the last valid state is a state to grow from
  // Deterministic: the same propagation gives the same bits.
  std::vector<Real> again(to.size());
  EXPECT_EQ(prop.propagate_while_valid(kLeaningCube, kControl, kSteps, again), kDegenerateAt - 1);
  EXPECT_EQ(std::memcmp(to.data(), again.data(), to.size() * sizeof(Real)), 0);
}

TEST(DegenerateStep, StateOdeCannotNormaliseIsNeitherWrittenNorStepped) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_c.yaml"));
  pp::World& world = system.world();
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  std::vector<Real> x = system.start();
  for (int k = 0; k < 4; ++k) x[pp::kBodyStateSize + pp::kQuat + k] = 0.0;  // a zero quaternion
  EXPECT_FALSE(system.propagator().is_valid(x));  // dBodySetQuaternion would have aborted
  EXPECT_TRUE(world.degenerate());
  EXPECT_EQ(world.step(1.0, 0.0), pp::StepResult::kRefused);

  x = system.start();
  x[pp::kAngVel] = nan;
  EXPECT_FALSE(system.propagator().is_valid(x));

  world.write_state(system.start());  // a sound state makes the world sound again
  EXPECT_FALSE(world.degenerate());
  // A force that is not finite is refused too, and the world stays sound.
  EXPECT_EQ(world.step(nan, 0.0), pp::StepResult::kRefused);
  EXPECT_EQ(world.step(1.0, 0.0), pp::StepResult::kOk);
}
