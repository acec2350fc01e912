// SPDX-License-Identifier: BSD-3-Clause
// Sleeping bodies (World::step): a resting body, alone or in a still group, stays exactly still
// and is not looked at until something that moves touches its group, then the group wakes
// together; the contacts found for the bodies awake only equal those of a full query, and who
// rests is who rests in a world given the same state afresh; and propagation stays exact, bit
// for bit, with bodies asleep: the same stored state and control give the same bits in a fresh
// world, in one go or split, with or without a trajectory; and cubes asleep where nothing reaches
// them change nothing, bit for bit, in what does move.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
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

// The room of the physics tests with 20-unit cubes of mass 0.5 on the x axis at the given x,
// named a, b, c, ... (scene bodies 4, 5, ..., slots 1, 2, ...). With `far`, as many more cubes
// (far0, far1, ...: the next slots) at those (x, y) outside the room's walls, in an outer room
// 500 x 500 that the state bounds follow.
pp::Scene room_with_cubes(const std::vector<double>& xs,
                          const std::vector<std::array<double, 2>>& far = {}) {
  std::string text =
      "length_unit: mm\n"
      "world: {friction: {default: 0.15, pairs: [{between: [robot, floor], mu: 0}]}}\n"
      "robot: {radius: 10, mass: 1, start: [-40, 0]}\n"
      "goal: {position: [100, 100], radius: 10}\n"
      "bodies:\n" +
      std::string(physplan::testing_support::kRoomWalls);
  for (std::size_t i = 0; i < xs.size(); ++i)
    text += "  - {name: " + std::string(1, static_cast<char>('a' + i)) +
            ", shape: box, size: [20, 20, 20], pose: [" + std::to_string(xs[i]) +
            ", 0, 0], mass: 0.5, category: free}\n";
  if (far.empty()) return pp::parse_scene(text, "room.yaml");
  for (std::size_t i = 0; i < far.size(); ++i)
    text += "  - {name: far" + std::to_string(i) + ", shape: box, size: [20, 20, 20], pose: [" +
            std::to_string(far[i][0]) + ", " + std::to_string(far[i][1]) +
            ", 0], mass: 0.5, category: free}\n";
  text +=
      "  - {name: outer_south, shape: box, size: [500, 2, 50], pose: [0, -250, 0], category: "
      "fixed}\n"
      "  - {name: outer_north, shape: box, size: [500, 2, 50], pose: [0, 250, 0], category: "
      "fixed}\n"
      "  - {name: outer_west, shape: box, size: [2, 500, 50], pose: [-250, 0, 0], category: "
      "fixed}\n"
      "  - {name: outer_east, shape: box, size: [2, 500, 50], pose: [250, 0, 0], category: "
      "fixed}\n"
      "state_bounds:\n"
      "  x: [-250, 250]\n"
      "  y: [-250, 250]\n";
  return pp::parse_scene(text, "rooms.yaml");
}

// Two cubes 5 apart: "a" at x = 0 (scene body 4, slot 1), "b" at x = 25 (scene body 5, slot 2).
pp::Scene room_with_two_cubes() { return room_with_cubes({0, 25}); }

// Every contact at the world's current configuration, by a full query of every pair (resting
// bodies included), in collide()'s order. A frozen body has no ODE body: its pose is that of a
// body of a scratch ODE world given its numbers (the rotation ODE derives from its quaternion).
std::vector<pp::Contact> full_query(const pp::World& w, const pp::ContactGenerator& all) {
  std::vector<pp::BodyPose> poses(static_cast<std::size_t>(w.slot_count()));
  std::vector<Real> x(static_cast<std::size_t>(w.state_dimension()));
  w.read_state(x);
  const dWorldID scratch = dWorldCreate();
  const dBodyID stand_in = dBodyCreate(scratch);
  for (int s = 0; s < w.slot_count(); ++s) {
    dBodyID body = w.ode_body(s);
    if (body == nullptr) {
      const Real* n = &x[static_cast<std::size_t>(s * kDim)];
      dBodySetPosition(stand_in, n[pp::kPos], n[pp::kPos + 1], n[pp::kPos + 2]);
      dBodySetQuaternion(stand_in, n + pp::kQuat);
      body = stand_in;
    }
    const dReal* p = dBodyGetPosition(body);
    const dReal* r = dBodyGetRotation(body);
    pp::BodyPose& pose = poses[static_cast<std::size_t>(s)];
    pose = pp::BodyPose::Identity();
    pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    pose.linear() << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  }
  dWorldDestroy(scratch);
  std::vector<pp::Contact> out;
  all.collide(poses, out);
  return out;
}

bool touch_in(std::span<const pp::Contact> contacts, int who, int other) {
  for (const pp::Contact& c : contacts)
    if ((c.a == who && c.b == other) || (c.a == other && c.b == who)) return true;
  return false;
}

bool touch(const pp::World& w, int who, int other) { return touch_in(w.contacts(), who, other); }

// A chain of random controls from the start (or `root`), as a planner's tree would grow it;
// every state it passes through (one per propagation end) is returned.
std::vector<std::vector<Real>> random_nodes(pp::PushSystem& system, std::uint64_t seed, int n,
                                            std::vector<Real> root = {}) {
  physplan::Rng rng(seed);
  const physplan::Problem problem = system.problem();
  std::vector<std::vector<Real>> nodes = {root.empty() ? system.start() : root};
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
    // A body rests at a configuration exactly when nothing touches it: what touches it here
    // moves (the robot, or a pushed cube).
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

TEST(Sleep, TheWorldCountsTheMovableBodiesItIntegrates) {
  // The robot pushes "a" into "b": before each step, the movable slots not resting are counted
  // by hand; the world's sum over the steps equals theirs. Both cubes sleep at first, so the
  // count is below every movable body every step (the robot, always awake, is not counted).
  pp::World w(room_with_two_cubes());
  w.write_state(w.initial_state());
  const std::int64_t before = w.moving_body_steps();
  std::int64_t by_hand = 0;
  int steps = 0;
  std::vector<int> awake_at;  // per step: the movable bodies awake
  for (; steps < 60 && !touch(w, 4, 5); ++steps) {
    int awake = 0;
    for (int slot = 1; slot < w.slot_count(); ++slot) awake += w.resting(slot) ? 0 : 1;
    awake_at.push_back(awake);
    by_hand += awake;
    ASSERT_EQ(w.step(4.0, 0.0), pp::StepResult::kOk) << "step " << steps;
  }
  ASSERT_TRUE(touch(w, 4, 5));  // a reached b
  EXPECT_EQ(w.moving_body_steps() - before, by_hand);
  EXPECT_EQ(awake_at.front(), 0);  // nothing touched yet: both asleep
  EXPECT_EQ(*std::max_element(awake_at.begin(), awake_at.end()), 1);  // a alone, pushed
  EXPECT_LT(by_hand, std::int64_t{2} * steps);
  // A refused step integrates nothing and adds nothing.
  const std::vector<Real> bad(static_cast<std::size_t>(w.state_dimension()),
                              std::numeric_limits<Real>::quiet_NaN());
  w.write_state(bad);
  const std::int64_t at_refusal = w.moving_body_steps();
  EXPECT_EQ(w.step(4.0, 0.0), pp::StepResult::kRefused);
  EXPECT_EQ(w.moving_body_steps(), at_refusal);
}

TEST(Sleep, ATiltedButStillCubeSleepsAndWakesOnContact) {
  // Cubes settle tilted by 1e-5 or so (contacts are springs): "a" tilted about x by 4e-5 rad
  // (qx = 2e-5), its bottom corners 4e-4 apart in height, all of them within the floor margin,
  // sleeps; tilted ten times more about y, one bottom edge is 4e-3 above the floor, beyond the
  // margin: not flat on the floor, it stays awake.
  pp::World w(room_with_two_cubes());
  std::vector<Real> start = w.initial_state();
  auto tilt = [&](std::vector<Real> x, int k, double q) {
    x[kDim + pp::kQuat] = std::sqrt(1.0 - q * q);
    x[kDim + pp::kQuat + k] = q;
    return x;
  };
  const std::vector<Real> lifted = tilt(start, 2, 2e-4);
  w.write_state(lifted);
  EXPECT_FALSE(w.resting(1));
  EXPECT_TRUE(w.resting(2));
  const std::vector<Real> tilted = tilt(start, 1, 2e-5);
  w.write_state(tilted);
  ASSERT_TRUE(w.resting(1));
  std::vector<Real> x(start.size());
  bool woke = false;
  for (int i = 0; i < 60 && !woke; ++i) {
    woke = touch(w, pp::kRobotId, 4);
    EXPECT_EQ(w.resting(1), !woke) << "step " << i;
    ASSERT_EQ(w.step(4.0, 0.0), pp::StepResult::kOk) << "step " << i;
    w.read_state(x);
    if (!woke) {  // asleep, exactly as written, tilt included
      EXPECT_TRUE(same_bits(&x[kDim], &tilted[kDim], kDim)) << "step " << i;
    }
  }
  ASSERT_TRUE(woke);  // the robot reached it, and it woke
  for (int i = 0; i < 5; ++i) ASSERT_EQ(w.step(4.0, 0.0), pp::StepResult::kOk);
  w.read_state(x);
  EXPECT_GT(x[kDim], 0.0);  // and moved off
}

TEST(Sleep, ACubeDroppedOnACornerSettlesAndSleeps) {
  // Dropped from 0.2 above the floor, tilted by 2e-3 rad (one edge first), "a" bounces and rocks
  // on the floor's springs until it is still and flat: then it sleeps, however it ended tilted.
  pp::World w(room_with_two_cubes());
  std::vector<Real> x = w.initial_state();
  x[kDim + pp::kPos + 2] += 0.2;
  x[kDim + pp::kQuat] = std::sqrt(1.0 - 1e-6);
  x[kDim + pp::kQuat + 1] = 1e-3;
  w.write_state(x);
  int slept_at = -1;
  for (int i = 0; i < 300 && slept_at < 0; ++i) {
    ASSERT_EQ(w.step(0.0, 0.0), pp::StepResult::kOk) << "step " << i;
    if (w.resting(1)) slept_at = i;
  }
  ASSERT_GE(slept_at, 0) << "the dropped cube never slept";
  w.read_state(x);
  const dReal* v = &x[kDim + pp::kLinVel];
  EXPECT_LT(std::fabs(v[0]) + std::fabs(v[1]) + std::fabs(v[2]), 3e-3) << "step " << slept_at;
}

TEST(Sleep, AStillGroupSleepsTogetherAndWakesTogether) {
  // Three cubes in a row, each 1e-5 deep into the next (a at 0, b at 20, c at 40: slots 1-3),
  // and a fourth (d, slot 4) leaning on the west wall: every one of them is still, so all four
  // rest, although each touches something besides the floor. The robot, pushed along +x, reaches
  // a: at that configuration a, b and c wake together, c though nothing moving touches it; d,
  // alone with its wall, sleeps on.
  pp::World w(room_with_cubes({0, 25, 50, -100}));
  const pp::ContactGenerator all(w.scene());
  std::vector<Real> start = w.initial_state();
  start[2 * kDim] = 20.0 - 1e-5;
  start[3 * kDim] = 40.0 - 2e-5;
  start[4 * kDim] = -139.0 - 1e-5;  // the west wall's inner face is at x = -149
  w.write_state(start);
  const std::vector<pp::Contact> at_start = full_query(w, all);
  ASSERT_TRUE(touch_in(at_start, 4, 5));
  ASSERT_TRUE(touch_in(at_start, 5, 6));
  ASSERT_TRUE(touch_in(at_start, 7, 2));  // d and the west wall (scene body 2)
  for (int slot = 1; slot <= 4; ++slot) ASSERT_TRUE(w.resting(slot)) << "slot " << slot;
  EXPECT_TRUE(w.contacts().size() == 1 && w.contacts()[0].a == pp::kRobotId);  // the robot's floor
  std::vector<Real> x(start.size());
  bool woke = false;
  int woke_at = -1;
  for (int i = 0; i < 100 && !woke; ++i) {
    ASSERT_EQ(w.step(4.0, 0.0), pp::StepResult::kOk) << "step " << i;
    w.read_state(x);
    // Asleep, a body's 13 numbers are exactly those it fell asleep with.
    for (int slot = 1; slot <= 4; ++slot) {
      EXPECT_TRUE(same_bits(&x[slot * kDim], &start[slot * kDim], kDim))
          << "step " << i << " slot " << slot;
    }
    woke = touch_in(full_query(w, all), pp::kRobotId, 4);
    for (int slot = 1; slot <= 3; ++slot) EXPECT_EQ(w.resting(slot), !woke) << "step " << i;
    EXPECT_TRUE(w.resting(4)) << "step " << i;
    if (woke) woke_at = i;
  }
  ASSERT_TRUE(woke);
  EXPECT_TRUE(touch(w, 5, 6));    // woken, the group's contacts act again
  for (int i = 0; i < 20; ++i) {  // pushing a row of three, ODE's LCP may fail on a step
    const pp::StepResult result = w.step(4.0, 0.0);
    ASSERT_TRUE(result == pp::StepResult::kOk || result == pp::StepResult::kSolverFailed);
  }
  w.read_state(x);
  EXPECT_GT(x[3 * kDim], 40.0) << "c, pushed through b, moved off (woke at step " << woke_at << ")";
  EXPECT_TRUE(w.resting(4));
  EXPECT_TRUE(same_bits(&x[4 * kDim], &start[4 * kDim], kDim));
}

namespace {

// After every step of random pushes from every 4th of `nodes`: the contacts found for the bodies
// awake only (a few tree lookups each) equal those of a full query of every pair, less the
// contacts of the resting bodies, in the same order, bit for bit; and who rests is who rests in
// a world given the same state afresh (every body written, every pair queried). Counts what it
// saw: resting bodies, and contacts of a resting body with a wall or another body.
void expect_incremental_equals_afresh(const pp::Scene& scene,
                                      const std::vector<std::vector<Real>>& nodes,
                                      int& resting_seen, int& resting_in_groups) {
  pp::PushSystem system(scene), afresh(scene);
  pp::World& w = system.world();
  const pp::ContactGenerator full(scene);
  physplan::Rng rng(kSeed + 1);
  std::vector<Real> x(static_cast<std::size_t>(w.state_dimension()));
  auto rests = [&](int who) {
    return who != pp::kFloorId && system.state_offset(who) > 0 &&  // the robot: -1 and 0
           w.resting(system.state_offset(who) / kDim);
  };
  for (std::size_t n = 0; n < nodes.size(); n += 4) {
    w.write_state(nodes[n]);
    const Real fx = rng.uniform(-10.0, 10.0), fy = rng.uniform(-10.0, 10.0);
    for (int i = 0; i < 40; ++i) {
      if (w.step(fx, fy) != pp::StepResult::kOk) break;
      std::vector<pp::Contact> all = full_query(w, full);
      for (const pp::Contact& c : all)
        resting_in_groups += c.b != pp::kFloorId && rests(c.a) ? 1 : 0;
      std::erase_if(all, [&](const pp::Contact& c) { return rests(c.a) || rests(c.b); });
      for (int s = 1; s < w.slot_count(); ++s) resting_seen += w.resting(s) ? 1 : 0;
      ASSERT_EQ(all.size(), w.contacts().size()) << "node " << n << " step " << i;
      for (std::size_t k = 0; k < all.size(); ++k) {
        const pp::Contact &a = all[k], &b = w.contacts()[k];
        EXPECT_TRUE(a.a == b.a && a.b == b.b && a.depth == b.depth && a.position == b.position &&
                    a.normal == b.normal)
            << "node " << n << " step " << i << " contact " << k;
      }
      w.read_state(x);
      std::vector<Real> everything_moved = x;
      for (std::size_t k = 0; k < x.size(); k += kDim) everything_moved[k] += 1.0;
      afresh.world().write_state(everything_moved);
      afresh.world().write_state(x);
      for (int s = 0; s < w.slot_count(); ++s)
        EXPECT_EQ(w.resting(s), afresh.world().resting(s))
            << "node " << n << " step " << i << " slot " << s;
    }
  }
}

}  // namespace

TEST(Sleep, ContactsOfTheBodiesAwakeEqualAFullQuery) {
  // On clutter-20 from a random tree (lone bodies asleep, woken by pushes), and in a row of
  // cubes that start in resting groups (a-b-c and e-f, each 1e-5 deep into the next; d on the
  // west wall) pushed about by the robot.
  int resting_seen = 0, resting_in_groups = 0;
  const pp::Scene clutter = pp::load_scene(kScenes + "/clutter/clutter-20.yaml");
  pp::PushSystem grown(clutter);
  expect_incremental_equals_afresh(clutter, random_nodes(grown, kSeed, 40), resting_seen,
                                   resting_in_groups);
  EXPECT_GT(resting_seen, 0);

  const pp::Scene row = room_with_cubes({0, 25, 50, -100, 80, 110});
  pp::PushSystem pushed(row);
  std::vector<Real> start = pushed.start();
  start[2 * kDim] = 20.0 - 1e-5;
  start[3 * kDim] = 40.0 - 2e-5;
  start[4 * kDim] = -139.0 - 1e-5;  // the west wall's inner face is at x = -149
  start[6 * kDim] = 100.0 - 1e-5;
  resting_in_groups = 0;
  expect_incremental_equals_afresh(row, random_nodes(pushed, kSeed, 40, start), resting_seen,
                                   resting_in_groups);
  EXPECT_GT(resting_in_groups, 0);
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

TEST(Sleep, SleepingCubesFarAwayChangeNothing) {
  // The room with a and b, and the same room inside a larger one with four cubes between their
  // walls, where nothing reaches them. A random tree of pushes grown in the first, replayed step
  // by step in the second with the far cubes' start appended to every state: after each step
  // the same result, the same slots awake (the far cubes never among them), the room's slots the
  // same bits, and the far cubes' numbers those they started with; the propagations end the same.
  // What a sleeping body costs is measured on this (bench/micro/bm_clutter.cpp, same_motion).
  const pp::Scene near_scene = room_with_cubes({0, 25});
  const pp::Scene far_scene =
      room_with_cubes({0, 25}, {{200, 0}, {-200, 120}, {0, 200}, {0, -200}});
  pp::PushSystem near(near_scene), far(far_scene);
  const std::size_t dim = near.start().size(), far_dim = far.start().size();
  ASSERT_EQ(far_dim, dim + 4 * kDim);
  const std::vector<std::vector<Real>> nodes = random_nodes(near, kSeed + 5, 40);
  physplan::Rng rng(kSeed + 6);
  auto extend = [&](std::vector<Real> x) {
    x.insert(x.end(), far.start().begin() + static_cast<std::ptrdiff_t>(dim), far.start().end());
    return x;
  };
  std::vector<Real> x(dim), y(far_dim);
  std::size_t most_awake = 0;
  int steps = 0;
  for (const std::vector<Real>& node : nodes) {
    const Real fx = rng.uniform(-10.0, 10.0), fy = rng.uniform(-10.0, 10.0);
    near.world().write_state(node);
    far.world().write_state(extend(node));
    for (int i = 0; i < 30; ++i, ++steps) {
      const pp::StepResult result = near.world().step(fx, fy);
      ASSERT_EQ(far.world().step(fx, fy), result) << "step " << steps;
      const std::span<const int> a = near.world().awake_slots(), b = far.world().awake_slots();
      ASSERT_EQ(std::vector<int>(a.begin(), a.end()), std::vector<int>(b.begin(), b.end()))
          << "step " << steps;
      most_awake = std::max(most_awake, a.size());
      near.world().read_state(x);
      far.world().read_state(y);
      ASSERT_TRUE(same_bits(x.data(), y.data(), dim)) << "step " << steps;
      ASSERT_TRUE(same_bits(&y[dim], &far.start()[dim], far_dim - dim)) << "step " << steps;
      if (result != pp::StepResult::kOk) break;
    }
    const std::vector<Real> u = {fx, fy};
    const int k = near.propagator().propagate_while_valid(node, u, 30, x);
    ASSERT_EQ(far.propagator().propagate_while_valid(extend(node), u, 30, y), k);
    EXPECT_TRUE(same_bits(x.data(), y.data(), dim));
  }
  EXPECT_EQ(most_awake, 3U);  // the robot pushed a into b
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
      for (int k = 0; body != nullptr && k < 3; ++k) {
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

TEST(Sleep, TheWorldsCopyOfItsNumbersIsOdes) {
  // The world keeps a copy of every body's numbers (what read_state returns and write_state
  // compares with): after each write and each step, a live body's copy is ODE's, bit for bit;
  // a write writes exactly the slots whose numbers differed; version() counts writes and steps.
  const pp::Scene scene = pp::load_scene(kScenes + "/clutter/clutter-20.yaml");
  pp::PushSystem system(scene);
  const std::vector<std::vector<Real>> nodes = random_nodes(system, kSeed + 3, 30);
  pp::World& w = system.world();
  const std::size_t dim = system.start().size();
  std::vector<Real> held(dim), before(dim);
  auto expect_copy_is_odes = [&](int at) {
    w.read_state(held);
    for (int s = 0; s < w.slot_count(); ++s) {
      const dBodyID b = w.ode_body(s);
      if (b == nullptr) continue;
      const Real* h = &held[static_cast<std::size_t>(s * kDim)];
      EXPECT_TRUE(same_bits(h + pp::kPos, dBodyGetPosition(b), 3) &&
                  same_bits(h + pp::kQuat, dBodyGetQuaternion(b), 4) &&
                  same_bits(h + pp::kLinVel, dBodyGetLinearVel(b), 3) &&
                  same_bits(h + pp::kAngVel, dBodyGetAngularVel(b), 3))
          << "at " << at << " slot " << s;
    }
  };
  int written = 0;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    w.read_state(before);
    const std::uint64_t version = w.version();
    w.write_state(nodes[n]);
    EXPECT_EQ(w.version(), version + 1);
    std::vector<int> differed;
    for (int s = 0; s < w.slot_count(); ++s)
      if (!same_bits(&before[static_cast<std::size_t>(s * kDim)],
                     &nodes[n][static_cast<std::size_t>(s * kDim)], kDim))
        differed.push_back(s);
    const std::span<const int> wrote = w.written_slots();
    EXPECT_EQ(std::vector<int>(wrote.begin(), wrote.end()), differed) << "node " << n;
    written += static_cast<int>(differed.size());
    expect_copy_is_odes(static_cast<int>(n));
    for (int i = 0; i < 10; ++i) {
      ASSERT_EQ(w.step(3.0, -2.0), pp::StepResult::kOk);
      EXPECT_EQ(w.version(), version + 2 + static_cast<std::uint64_t>(i));
      expect_copy_is_odes(static_cast<int>(n));
    }
  }
  EXPECT_GT(written, 0);
}

TEST(Sleep, BoundsKeptPerSlotEqualAFullCheck) {
  // The push propagator keeps, per slot, whether the world's numbers are in bounds, and after a
  // write looks again only at the slots written (when nothing else touched the world since its
  // last propagation). Against a propagator whose world is written by hand before each
  // propagation (it then checks every slot): the same steps, stops and end states, for states
  // with a body out of bounds now and then, propagations with a trajectory (which check whole
  // states), and writes by hand in between.
  const pp::Scene scene = pp::load_scene(kScenes + "/clutter/clutter-20.yaml");
  pp::PushSystem kept(scene), full(scene);
  physplan::Rng rng(kSeed + 4);
  const physplan::Problem problem = kept.problem();
  const std::size_t dim = kept.start().size();
  std::vector<std::vector<Real>> nodes = {kept.start()};
  std::vector<Real> u(2), to(dim), to_full(dim);
  int out_of_bounds = 0;
  for (int i = 0; i < 80; ++i) {
    std::vector<Real> from =
        rng.uniform01() < 0.5 ? nodes.back() : nodes[rng.uniform_int(0, nodes.size() - 1)];
    if (rng.uniform01() < 0.2) {  // a movable body (not the robot) moved out of the bounds
      const std::size_t slot = rng.uniform_int(1, dim / kDim - 1);
      from[slot * kDim + pp::kPos] = scene.bounds.x[1] + 50.0;
    }
    if (rng.uniform01() < 0.1) kept.world().write_state(nodes.front());  // by hand
    problem.control_space->sample_uniform(rng, u);
    const int steps = static_cast<int>(rng.uniform_int(5, 30));
    std::vector<Real> trajectory;
    if (rng.uniform01() < 0.2) trajectory.resize(static_cast<std::size_t>(steps) * dim);
    full.world().write_state(nodes.front());  // unknown to the propagator: it checks every slot
    const int k = kept.propagator().propagate_while_valid(from, u, steps, to, trajectory);
    ASSERT_EQ(full.propagator().propagate_while_valid(from, u, steps, to_full), k) << i;
    EXPECT_EQ(kept.propagator().last_stop_reason(), full.propagator().last_stop_reason()) << i;
    EXPECT_TRUE(same_bits(to.data(), to_full.data(), dim)) << "propagation " << i;
    if (kept.propagator().last_stop_reason() == pp::StopReason::kOutOfBounds) ++out_of_bounds;
    if (k > 0 && kept.state_space().within_bounds(to)) nodes.push_back(to);
  }
  EXPECT_GT(out_of_bounds, 5);
  // A propagation stopped out of bounds, the world then written by hand to the start, then a
  // propagation from the start: no slot is written by it (the world holds the start), and none
  // is out of bounds (the by-hand write is seen: every slot is looked at again).
  std::vector<Real> out = kept.start();
  out[kDim + pp::kPos] = scene.bounds.x[1] + 50.0;
  const std::vector<Real> push = {5.0, 0.0};
  EXPECT_EQ(kept.propagator().propagate_while_valid(out, push, 10, to), 0);
  EXPECT_EQ(kept.propagator().last_stop_reason(), pp::StopReason::kOutOfBounds);
  kept.world().write_state(kept.start());
  EXPECT_EQ(kept.propagator().propagate_while_valid(kept.start(), push, 10, to), 10);
  EXPECT_TRUE(kept.world().written_slots().empty());
}

TEST(Sleep, AScratchStateKeptAcrossPropagationsLacksNothing) {
  // The push propagator keeps its two scratch states from one propagation to the next, and reads
  // into each only the slots written and those it lacked. A cube left to slide; the propagation
  // that ends in the step at which it freezes (its velocities set to zero) leaves one scratch
  // state without that step; the propagations that go on from its end (the cube neither written
  // nor moved again) must still end with the cube's zero velocities, as a propagator that copies
  // the whole state (its world written by hand before) finds.
  const pp::Scene scene = room_with_cubes({0});
  pp::PushSystem probe(scene), kept(scene), full(scene);
  const std::size_t dim = probe.start().size();
  const std::vector<Real> coast = {0.0, 0.0};
  std::vector<Real> sliding = probe.start(), left(dim), trajectory(30 * dim);
  sliding[kDim + pp::kLinVel] = 0.5;
  ASSERT_EQ(probe.propagator().propagate_while_valid(sliding, coast, 30, left, trajectory), 30);
  int frozen_at = 0;  // the first step after which the cube's velocity is exactly zero
  for (int j = 1; j <= 30 && frozen_at == 0; ++j)
    if (trajectory[(j - 1) * dim + kDim + pp::kLinVel] == 0.0) frozen_at = j;
  ASSERT_GT(frozen_at, 1);
  std::vector<Real> b(dim), to(dim), to_full(dim);
  ASSERT_EQ(kept.propagator().propagate_while_valid(sliding, coast, frozen_at, b), frozen_at);
  ASSERT_TRUE(kept.world().was_resting(1));
  for (int steps = 1; steps <= 4; ++steps) {
    full.world().write_state(probe.start());  // unknown to its propagator: it copies everything
    ASSERT_EQ(kept.propagator().propagate_while_valid(b, coast, steps, to), steps);
    ASSERT_EQ(full.propagator().propagate_while_valid(b, coast, steps, to_full), steps);
    EXPECT_TRUE(same_bits(to.data(), to_full.data(), dim)) << steps << " steps";
    EXPECT_EQ(to[kDim + pp::kLinVel], 0.0) << steps << " steps";
  }
}
