// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 02: a kinodynamic RRT from scratch, in one file, against lib only.
//
// The textbook loop (LaValle and Kuffner, "Randomized kinodynamic planning", IJRR 2001):
//   1. sample x_rand (the goal region with probability 0.05),
//   2. find x_near, the tree node nearest to x_rand (a linear scan),
//   3. apply a random control u for a random number of steps from x_near,
//   4. keep the valid prefix as x_new, a child of x_near,
//   5. stop when x_new satisfies the goal.
// Then it extracts the path, checks it with physplan::replay and draws 02_rrt_from_scratch.svg.
#include <chrono>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/replay.hpp"
#include "physplan/rng.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Real;

// [tutorial:tree]
// The tree as flat arrays: node i's state is states[4 i .. 4 i + 4), its metric key (what the
// nearest-neighbour search compares) is keys[4 i .. 4 i + 4), and it was reached from node
// parents[i] by applying controls[2 i .. 2 i + 2) for steps[i] steps. The root has parent -1.
struct SimpleTree {
  int n = 0;  // numbers in a state (4)
  int m = 0;  // numbers in a control (2)
  int k = 0;  // numbers in a metric key (4)
  std::vector<Real> states, keys, controls;
  std::vector<int> steps, parents;

  int size() const { return static_cast<int>(parents.size()); }
  physplan::StateView state(int i) const {
    return {states.data() + i * n, static_cast<std::size_t>(n)};
  }
  physplan::StateView key(int i) const {
    return {keys.data() + i * k, static_cast<std::size_t>(k)};
  }
  physplan::ControlView control(int i) const {
    return {controls.data() + i * m, static_cast<std::size_t>(m)};
  }

  int add(int parent, physplan::StateView x, physplan::StateView x_key, physplan::ControlView u,
          int step_count) {
    states.insert(states.end(), x.begin(), x.end());
    keys.insert(keys.end(), x_key.begin(), x_key.end());
    controls.insert(controls.end(), u.begin(), u.end());
    steps.push_back(step_count);
    parents.push_back(parent);
    return size() - 1;
  }
};
// [/tutorial:tree]

// [tutorial:nearest]
// The node whose key is nearest to `query`: look at every node, O(n) per query.
int nearest(const SimpleTree& tree, physplan::StateView query) {
  int best = -1;
  Real best_d2 = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < tree.size(); ++i) {
    const Real d2 = physplan::squared_distance(tree.key(i), query);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}
// [/tutorial:nearest]

// [tutorial:path]
// Walk the parents from `node` back to the root, then turn the list round.
physplan::ControlPath extract_path(const SimpleTree& tree, int node, Real step_size) {
  std::vector<int> nodes;
  for (int i = node; i != -1; i = tree.parents[i]) nodes.push_back(i);
  std::vector<int> root_first(nodes.rbegin(), nodes.rend());

  physplan::ControlPath path;
  path.state_dimension = tree.n;
  path.control_dimension = tree.m;
  path.step_size = step_size;
  for (std::size_t j = 0; j < root_first.size(); ++j) {
    const int i = root_first[j];
    const physplan::StateView x = tree.state(i);
    path.states.insert(path.states.end(), x.begin(), x.end());
    if (j == 0) continue;  // the root was not reached by any control
    const physplan::ControlView u = tree.control(i);
    path.controls.insert(path.controls.end(), u.begin(), u.end());
    path.steps.push_back(tree.steps[i]);
  }
  return path;
}
// [/tutorial:path]

// Tree edges as straight lines from parent to child; the path as the mass really moves, every
// propagation step of every segment.
void draw(physplan::Svg& svg, const SimpleTree& tree, const physplan::ControlPath& path,
          physplan::Propagator& propagator) {
  for (int i = 1; i < tree.size(); ++i) {
    const physplan::StateView child = tree.state(i), parent = tree.state(tree.parents[i]);
    svg.line(parent[0], parent[1], child[0], child[1], R"(stroke="#8fb3d9" stroke-width="0.7")");
  }
  std::vector<std::pair<Real, Real>> points = {{path.state(0)[0], path.state(0)[1]}};
  std::vector<Real> end(4), trajectory;
  for (int s = 0; s < path.segment_count(); ++s) {
    trajectory.resize(static_cast<std::size_t>(path.steps[s]) * 4);
    const int k = propagator.propagate_while_valid(path.state(s), path.control(s), path.steps[s],
                                                   end, trajectory);
    for (int j = 0; j < k; ++j) points.emplace_back(trajectory[4 * j], trajectory[4 * j + 1]);
  }
  svg.polyline(points, R"(stroke="#d62828" stroke-width="2.5")");
}

int main() {
  // [tutorial:setup]
  pm::PointMassSystem system(pm::narrow_passage());
  const physplan::Problem problem = system.problem();
  const physplan::StateSpace& space = *problem.state_space;
  const physplan::ControlSpace& control_space = *problem.control_space;
  const physplan::Goal& goal = *problem.goal;
  physplan::Propagator& propagator = *problem.propagator;

  constexpr Real kGoalBias = 0.05;       // probability of sampling the goal region
  constexpr int kMaxIterations = 20000;  // give up after this many iterations
  physplan::Rng rng(1);                  // a fixed seed: the same tree on every run

  SimpleTree tree;
  tree.n = space.dimension();
  tree.m = control_space.dimension();
  tree.k = space.metric_dimension();
  std::vector<Real> x_rand(tree.k), x_new(tree.n), x_new_key(tree.k), u(tree.m);

  space.to_metric(problem.start, x_new_key);
  tree.add(-1, problem.start, x_new_key, u, 0);  // the root: the start state
  // [/tutorial:setup]

  // [tutorial:loop]
  const auto t0 = std::chrono::steady_clock::now();
  int goal_node = -1, iteration = 0;
  while (goal_node == -1 && iteration < kMaxIterations) {
    ++iteration;
    // 1. Sample x_rand: the goal region with probability kGoalBias, else anywhere.
    if (rng.uniform01() < kGoalBias)
      goal.sample_metric(rng, x_rand);
    else
      space.sample_metric(rng, x_rand);

    // 2. x_near: the tree node nearest to x_rand.
    const int x_near = nearest(tree, x_rand);

    // 3. A random control for a random number of steps, from x_near.
    control_space.sample_uniform(rng, u);
    const int steps =
        static_cast<int>(rng.uniform_int(problem.min_control_steps, problem.max_control_steps));
    const int valid = propagator.propagate_while_valid(tree.state(x_near), u, steps, x_new);

    // 4. Keep the valid prefix as x_new, if it lasts long enough to count as a control.
    if (valid < problem.min_control_steps) continue;
    space.to_metric(x_new, x_new_key);
    const int id = tree.add(x_near, x_new, x_new_key, u, valid);

    // 5. Stop when x_new satisfies the goal.
    if (goal.is_satisfied(x_new)) goal_node = id;
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // [/tutorial:loop]

  // [tutorial:result]
  if (goal_node == -1) {
    std::printf("not solved after %d iterations (tree of %d nodes)\n", iteration, tree.size());
    return 1;
  }
  std::printf("solved after %d iterations: a tree of %d nodes in %.1f ms\n", iteration, tree.size(),
              ms);
  const physplan::ControlPath path = extract_path(tree, goal_node, propagator.step_size());
  std::printf("path: %d segments, %.1f s\n", path.segment_count(), path.duration());

  // Replay: apply the path's controls from the start again, and compare with its states.
  const physplan::ReplayReport report = physplan::replay(problem, path);
  std::printf("replay: %s (max state error %g, final goal distance %g)\n",
              report.ok() ? "reaches the goal" : "FAILS", report.max_state_error,
              report.final_goal_distance);

  physplan::Svg svg = pm::draw_scene(system.scene());
  draw(svg, tree, path, propagator);
  svg.save("02_rrt_from_scratch.svg");
  std::printf("wrote 02_rrt_from_scratch.svg\n");
  return report.ok() ? 0 : 1;
  // [/tutorial:result]
}
