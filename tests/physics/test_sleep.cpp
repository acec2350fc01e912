// SPDX-License-Identifier: BSD-3-Clause
// Sleeping bodies (World::step): a resting body stays exactly still and is not looked at until
// something touches it, then wakes, and so does what it touches in turn; the contacts found for
// the bodies awake only equal those of a full query; and propagation stays exact, bit for bit,
// with bodies asleep: the same stored state and control give the same bits in a fresh world, in
// one go or split, with or without a trajectory.
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "room.hpp"

#include "physplan/physics/push_system.hpp"
#include "physplan/rng.hpp"

namespace pp = physplan::physics;
using physplan::Real;

namespace {

const std::string kScenes = PHYSPLAN_SCENES_DIR;
constexpr std::uint64_t kSeed = 20240611;  // fixed: the tests are reproducible
constexpr int kDim = pp::kBodyStateSize;

bool same_bits(const Real* a, const Real* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(Real)) == 0;
}

// The room of the physics tests with two 20-unit cubes on the x axis, 5 apart: "a" at x = 0
// (scene body 4, slot 1), "b" at x = 25 (scene body 5, slot 2).
pp::Scene room_with_two_cubes() {
  const std::string text =
      "length_unit: mm\n"
      "world: {friction: {default: 0.15, pairs: [{between: [robot, floor], mu: 0}]}}\n"
      "robot: {radius: 10, mass: 1, start: [-40, 0]}\n"
      "goal: {position: [100, 100], radius: 10}\n"
      "bodies:\n" +
      std::string(physplan::testing_support::kRoomWalls) +
      "  - {name: a, shape: box, size: [20, 20, 20], pose: [0, 0, 0], mass: 0.5, category: free}\n"
      "  - {name: b, shape: box, size: [20, 20, 20], pose: [25, 0, 0], mass: 0.5, "
      "category: free}\n";
  return pp::parse_scene(text, "room.yaml");
}

bool touch(const pp::World& w, int who, int other) {
  for (const pp::Contact& c : w.contacts())
    if ((c.a == who && c.b == other) || (c.a == other && c.b == who)) return true;
  return false;
}

// A chain of random controls from the start, as a planner's tree would grow it; every state
// it passes through (one per propagation end) is returned.
std::vector<std::vector<Real>> random_nodes(pp::PushSystem& system, std::uint64_t seed, int n) {
  physplan::Rng rng(seed);
  const physplan::Problem problem = system.problem();
  std::vector<std::vector<Real>> nodes = {system.start()};
  std::vector<Real> u(2), y(system.start().size());
  for (int i = 0; i < n; ++i) {
    const std::vector<Real> from = nodes[rng.uniform_int(0, nodes.size() - 1)];
    problem.control_space->sample_uniform(rng, u);
    const int steps = static_cast<int>(rng.uniform_int(10, 50));
    if (system.propagator().propagate_while_valid(from, u, steps, y) > 0) nodes.push_back(y);
  }
  return nodes;
}

}  // namespace

TEST(Sleep, ARestingCubeSleepsUntilTouchedAndWakesWhatItTouches) {
  pp::World w(room_with_two_cubes());
  const std::vector<Real> start = w.initial_state();
  w.write_state(start);
  ASSERT_TRUE(w.resting(1));
  ASSERT_TRUE(w.resting(2));
  std::vector<Real> x(start.size());
  bool a_woke = false, b_woke = false;
  for (int i = 0; i < 60 && !b_woke; ++i) {
    const bool a_touched = touch(w, pp::kRobotId, 4), b_touched = touch(w, 4, 5);
    // A body rests at a configuration exactly when nothing touches it (they are still and flat).
    EXPECT_EQ(w.resting(1), !a_touched && !a_woke) << "step " << i;
    EXPECT_EQ(w.resting(2), !b_touched) << "step " << i;
    a_woke = a_woke || a_touched;
    b_woke = b_touched;
    ASSERT_EQ(w.step(4.0, 0.0), pp::StepResult::kOk) << "step " << i;
    w.read_state(x);
    // Asleep, a body's 13 numbers are exactly those it fell asleep with.
    if (!a_woke) {
      EXPECT_TRUE(same_bits(&x[kDim], &start[kDim], kDim)) << "step " << i;
    }
    if (!b_woke) {
      EXPECT_TRUE(same_bits(&x[2 * kDim], &start[2 * kDim], kDim)) << "step " << i;
    }
    // Frozen (it sat the step out), until a contact with it appears.
    EXPECT_EQ(w.was_resting(2), !b_woke && !touch(w, 4, 5)) << "step " << i;
  }
  ASSERT_TRUE(a_woke);
  ASSERT_TRUE(b_woke);  // a, pushed by the robot, reached b
  ASSERT_EQ(w.step(4.0, 0.0), pp::StepResult::kOk);
  w.read_state(x);
  EXPECT_GT(x[2 * kDim], 25.0);  // and b moved off
}

TEST(Sleep, ContactsOfTheBodiesAwakeEqualAFullQuery) {
  // After every step, the contacts found for the bodies awake only (a few tree lookups each)
  // equal those of a full query of every pair, less the floor contacts of the resting bodies,
  // in the same order, bit for bit.
  pp::PushSystem system(pp::load_scene(kScenes + "/clutter/clutter-20.yaml"));
  const std::vector<std::vector<Real>> nodes = random_nodes(system, kSeed, 40);
  pp::World& w = system.world();
  const pp::ContactGenerator full(system.scene());
  std::vector<pp::BodyPose> poses(static_cast<std::size_t>(w.slot_count()));
  std::vector<pp::Contact> all;
  physplan::Rng rng(kSeed + 1);
  int resting_seen = 0;
  for (std::size_t n = 0; n < nodes.size(); n += 4) {
    w.write_state(nodes[n]);
    const Real fx = rng.uniform(-10.0, 10.0), fy = rng.uniform(-10.0, 10.0);
    for (int i = 0; i < 20; ++i) {
      if (w.step(fx, fy) != pp::StepResult::kOk) break;
      for (int s = 0; s < w.slot_count(); ++s) {
        const dReal* p = dBodyGetPosition(w.ode_body(s));
        const dReal* r = dBodyGetRotation(w.ode_body(s));
        pp::BodyPose& pose = poses[static_cast<std::size_t>(s)];
        pose = pp::BodyPose::Identity();
        pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
        pose.linear() << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
      }
      full.collide(poses, all);
      std::erase_if(all, [&](const pp::Contact& c) {
        const int slot = system.state_offset(c.a) / kDim;  // c.a is never fixed: a slot
        return c.b == pp::kFloorId && c.a != pp::kRobotId && w.resting(slot);
      });
      for (int s = 1; s < w.slot_count(); ++s) resting_seen += w.resting(s) ? 1 : 0;
      ASSERT_EQ(all.size(), w.contacts().size()) << "node " << n << " step " << i;
      for (std::size_t k = 0; k < all.size(); ++k) {
        const pp::Contact &a = all[k], &b = w.contacts()[k];
        EXPECT_TRUE(a.a == b.a && a.b == b.b && a.depth == b.depth && a.position == b.position &&
                    a.normal == b.normal)
            << "node " << n << " step " << i << " contact " << k;
      }
    }
  }
  EXPECT_GT(resting_seen, 0);
}

TEST(Sleep, ReplayIsExactWithSleepingBodies) {
  // A tree grown on clutter-20 (bodies asleep, woken by pushes, asleep again), then each of its
  // propagations replayed in a fresh world, with a trajectory, in one go and split at a stored
  // state: the same bits. The grown propagations read back only the slots that moved; the
  // replays read whole states: both agree.
  const pp::Scene scene = pp::load_scene(kScenes + "/clutter/clutter-20.yaml");
  pp::PushSystem grown(scene);
  physplan::Rng rng(kSeed);
  const physplan::Problem problem = grown.problem();
  const std::size_t dim = grown.start().size();
  struct Propagation {
    std::vector<Real> from, to;
    std::vector<Real> u;
    int steps;
  };
  std::vector<Propagation> tree;
  std::vector<std::vector<Real>> nodes = {grown.start()};
  for (int i = 0; i < 40; ++i) {
    Propagation p{nodes[rng.uniform_int(0, nodes.size() - 1)], std::vector<Real>(dim),
                  std::vector<Real>(2), static_cast<int>(rng.uniform_int(10, 40))};
    problem.control_space->sample_uniform(rng, p.u);
    p.steps = grown.propagator().propagate_while_valid(p.from, p.u, p.steps, p.to);
    if (p.steps < 2) continue;
    nodes.push_back(p.to);
    tree.push_back(std::move(p));
  }
  ASSERT_GT(tree.size(), 20U);

  pp::PushSystem fresh(scene);
  int woke = 0;  // slots at rest (velocity exactly zero) on one step and moving on the next
  for (const Propagation& p : tree) {
    std::vector<Real> to(dim), trajectory(static_cast<std::size_t>(p.steps) * dim);
    ASSERT_EQ(fresh.propagator().propagate_while_valid(p.from, p.u, p.steps, to, trajectory),
              p.steps);
    EXPECT_TRUE(same_bits(to.data(), p.to.data(), dim));
    const int half = p.steps / 2;
    std::vector<Real> middle(dim), rest(dim);
    ASSERT_EQ(fresh.propagator().propagate_while_valid(p.from, p.u, half, middle), half);
    EXPECT_TRUE(same_bits(middle.data(), &trajectory[(half - 1) * dim], dim));
    ASSERT_EQ(fresh.propagator().propagate_while_valid(middle, p.u, p.steps - half, rest),
              p.steps - half);
    EXPECT_TRUE(same_bits(rest.data(), p.to.data(), dim));
    for (int j = 1; j < p.steps; ++j)
      for (std::size_t s = 1; s * kDim < dim; ++s) {
        const Real* a = &trajectory[(j - 1) * dim + s * kDim + pp::kLinVel];
        const Real* b = &trajectory[j * dim + s * kDim + pp::kLinVel];
        woke += (a[0] == 0.0 && a[1] == 0.0 && (b[0] != 0.0 || b[1] != 0.0)) ? 1 : 0;
      }
  }
  EXPECT_GT(woke, 0);  // the test saw bodies wake
}

namespace {

bool same_contacts(std::span<const pp::Contact> a, std::span<const pp::Contact> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!(a[k].a == b[k].a && a[k].b == b[k].b && a[k].depth == b[k].depth &&
          a[k].position == b[k].position && a[k].normal == b[k].normal))
      return false;
  return true;
}

// What the world is, as far as the next step can tell: the state, the forces, the contacts and
// who rests.
void expect_same_world(const pp::World& a, const pp::World& b, int at) {
  std::vector<Real> xa(static_cast<std::size_t>(a.state_dimension())), xb(xa.size());
  a.read_state(xa);
  b.read_state(xb);
  EXPECT_TRUE(same_bits(xa.data(), xb.data(), xa.size())) << "propagation " << at;
  EXPECT_TRUE(same_contacts(a.contacts(), b.contacts())) << "propagation " << at;
  for (int s = 0; s < a.slot_count(); ++s) {
    EXPECT_EQ(a.resting(s), b.resting(s)) << "propagation " << at << " slot " << s;
    for (dBodyID body : {a.ode_body(s), b.ode_body(s)})
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(dBodyGetForce(body)[k], 0.0) << "propagation " << at << " slot " << s;
        EXPECT_EQ(dBodyGetTorque(body)[k], 0.0) << "propagation " << at << " slot " << s;
      }
  }
}

}  // namespace

TEST(Sleep, WritingOnlyWhatChangedEqualsWritingEverything) {
  // Planner-like sequences on clutter-20: each propagation from the state the last one ended in
  // (most bodies then hold their numbers and are not written) or from a random earlier node.
  // `skipping` writes as it always does; `reference` is first given a state that differs from
  // the next in every slot, so that the write that follows writes every body. After each write
  // both worlds are the same, and so are the propagations (every step, bit for bit).
  const pp::Scene scene = pp::load_scene(kScenes + "/clutter/clutter-20.yaml");
  pp::PushSystem skipping(scene), reference(scene);
  physplan::Rng rng(kSeed + 2);
  const physplan::Problem problem = skipping.problem();
  const std::size_t dim = skipping.start().size();
  std::vector<std::vector<Real>> nodes = {skipping.start()};
  std::vector<Real> u(2), to(dim), to_ref(dim);
  int continued = 0;
  for (int i = 0; i < 60; ++i) {
    const bool go_on = i > 0 && rng.uniform01() < 0.6;
    const std::vector<Real> from =
        go_on ? nodes.back() : nodes[rng.uniform_int(0, nodes.size() - 1)];
    continued += go_on ? 1 : 0;
    problem.control_space->sample_uniform(rng, u);
    const int steps = static_cast<int>(rng.uniform_int(5, 30));

    std::vector<Real> everything_moved = from;
    for (std::size_t k = 0; k < dim; k += kDim) everything_moved[k] += 1.0;
    reference.world().write_state(everything_moved);
    reference.world().write_state(from);
    skipping.world().write_state(from);
    expect_same_world(skipping.world(), reference.world(), i);

    std::vector<Real> trajectory(static_cast<std::size_t>(steps) * dim), trajectory_ref(trajectory);
    const int k = skipping.propagator().propagate_while_valid(from, u, steps, to, trajectory);
    ASSERT_EQ(reference.propagator().propagate_while_valid(from, u, steps, to_ref, trajectory_ref),
              k)
        << "propagation " << i;
    EXPECT_TRUE(same_bits(to.data(), to_ref.data(), dim)) << "propagation " << i;
    EXPECT_TRUE(
        same_bits(trajectory.data(), trajectory_ref.data(), static_cast<std::size_t>(k) * dim))
        << "propagation " << i;
    expect_same_world(skipping.world(), reference.world(), i);
    if (k > 0) nodes.push_back(to);
  }
  EXPECT_GT(continued, 20);
}
