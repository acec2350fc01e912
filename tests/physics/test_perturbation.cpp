// SPDX-License-Identifier: BSD-3-Clause
// Perturbed worlds: the model's amplitudes bound every draw, the same seed gives the same world,
// an amplitude of zero leaves its values as they were, bit for bit, and bad models are refused
// with the field named.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physplan/physics/perturbation.hpp"
#include "physplan/testing_support/refusal.hpp"

namespace physplan::physics {
namespace {

Scene paper(const std::string& name) {
  return load_scene(std::string(PHYSPLAN_SCENES_DIR) + "/" + name + ".yaml");
}

constexpr Perturbation kNone{
    .mass = 0.0, .friction = 0.0, .pose_m = 0.0, .angle_deg = 0.0, .force = 0.0};

// The fields a perturbation may change, compared exactly.
void expect_same_world(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.robot.start, b.robot.start);
  EXPECT_EQ(a.world.default_mu, b.world.default_mu);
  ASSERT_EQ(a.world.friction.size(), b.world.friction.size());
  for (std::size_t i = 0; i < a.world.friction.size(); ++i)
    EXPECT_EQ(a.world.friction[i].mu, b.world.friction[i].mu);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].mass, b.bodies[i].mass) << a.bodies[i].name;
    EXPECT_EQ(a.bodies[i].x, b.bodies[i].x) << a.bodies[i].name;
    EXPECT_EQ(a.bodies[i].y, b.bodies[i].y) << a.bodies[i].name;
    EXPECT_EQ(a.bodies[i].yaw_deg, b.bodies[i].yaw_deg) << a.bodies[i].name;
  }
}

TEST(Perturbation, ZeroAmplitudesGiveTheNominalSceneBitForBit) {
  const Scene nominal = paper("paper_b");
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    const PerturbedScene p = perturb(nominal, kNone, seed);
    expect_same_world(p.scene, nominal);
    EXPECT_EQ(p.force_scale, 1.0);
  }
  EXPECT_TRUE(kNone.none());
  EXPECT_FALSE(Perturbation{}.none());
}

TEST(Perturbation, TheSameSeedGivesTheSameWorldAndAnotherSeedAnother) {
  const Scene nominal = paper("paper_c");
  const Perturbation model{
      .mass = 0.1, .friction = 0.2, .pose_m = 0.001, .angle_deg = 1.0, .force = 0.1};
  const PerturbedScene a = perturb(nominal, model, 5), b = perturb(nominal, model, 5);
  expect_same_world(a.scene, b.scene);
  EXPECT_EQ(a.force_scale, b.force_scale);
  const PerturbedScene c = perturb(nominal, model, 6);
  EXPECT_NE(a.scene.bodies.back().mass, c.scene.bodies.back().mass);
}

TEST(Perturbation, EveryDrawStaysWithinItsAmplitude) {
  const Scene nominal = paper("paper_a");  // millimetres: 1 mm is one unit
  const Perturbation model{
      .mass = 0.1, .friction = 0.2, .pose_m = 0.001, .angle_deg = 1.0, .force = 0.05};
  bool moved = false;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const PerturbedScene p = perturb(nominal, model, seed);
    EXPECT_GE(p.force_scale, 0.95);
    EXPECT_LE(p.force_scale, 1.05);
    EXPECT_LE((p.scene.robot.start - nominal.robot.start).norm(), 1.0 + 1e-12);
    EXPECT_GE(p.scene.world.default_mu, 0.8 * nominal.world.default_mu);
    EXPECT_LE(p.scene.world.default_mu, 1.2 * nominal.world.default_mu);
    EXPECT_EQ(p.scene.world.friction[0].mu, 0.0);  // robot-floor: 0 stays 0
    for (std::size_t i = 0; i < nominal.bodies.size(); ++i) {
      const BodySpec &b = p.scene.bodies[i], &n = nominal.bodies[i];
      if (!n.movable()) {
        EXPECT_EQ(b.x, n.x);
        EXPECT_EQ(b.mass, n.mass);
        continue;
      }
      EXPECT_GE(b.mass, 0.9 * n.mass);
      EXPECT_LE(b.mass, 1.1 * n.mass);
      EXPECT_LE(std::hypot(b.x - n.x, b.y - n.y), 1.0 + 1e-12);
      EXPECT_LE(std::fabs(b.yaw_deg - n.yaw_deg), 1.0);
      moved = moved || b.x != n.x;
    }
  }
  EXPECT_TRUE(moved);
}

TEST(Perturbation, AJitteredStartNeverOverlapsAnotherBody) {
  Perturbation model;
  model.pose_m = 0.02;  // 20 mm: often into a neighbour in paper_b, which must be redrawn
  model.angle_deg = 20.0;
  const Scene nominal = paper("paper_b");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scene s = perturb(nominal, model, seed).scene;
    EXPECT_NO_THROW(validate_scene(s)) << "seed " << seed;
  }
}

TEST(Perturbation, BadModelsAreRefusedNamingTheField) {
  Perturbation p;
  p.mass = 1.5;
  testing_support::expect_refusal_naming(
      "Perturbation.mass = 1.500000: expected a fraction in [0, 0.9]", [&] { p.validate(); });
  p = {};
  p.friction = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.angle_deg = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(Perturbation, APoseJitterNeedsAMetricLengthUnit) {
  Scene s = paper("paper_a");
  s.length_unit = "furlong";
  EXPECT_THROW(perturb(s, Perturbation{}, 1), std::invalid_argument);
  Perturbation still = Perturbation{};
  still.pose_m = 0.0;
  EXPECT_NO_THROW(perturb(s, still, 1));
  EXPECT_EQ(metres_per_length_unit("mm"), 1e-3);
  EXPECT_EQ(metres_per_length_unit("m"), 1.0);
}

}  // namespace
}  // namespace physplan::physics
