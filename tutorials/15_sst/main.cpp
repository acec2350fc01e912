// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 14: SST and the cost of a path.
//
// Computes the cost of an RRT path under each of the paper's criteria segment by segment, as a
// planner does (PathCost), and checks it against the metrics of the replay; then lets SST
// minimise action on the same scene, prints its improvements, checks its witness invariant, and
// draws the witnesses, the active and inactive nodes and both paths into 15_sst.svg.
// See README.md beside this file for the walk-through.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "physplan/cost.hpp"
#include "physplan/metrics/metrics.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/planners/sst.hpp"
#include "physplan/systems/point_mass.hpp"

namespace metrics = physplan::metrics;
namespace pm = physplan::point_mass;
using physplan::Index;
using physplan::Objective;
using physplan::Real;

namespace {

// [tutorial:path_cost]
// The cost of a path as a planner computes it while growing its tree: each segment is
// propagated from the state it starts at, and its cost is computed from the states the
// propagation went through and the tail of the path before it. `fresh_tails` forgets the path
// before each segment, as if every segment started from rest where it starts.
Real path_cost(const physplan::Problem& problem, const physplan::ControlPath& path,
               Objective objective, bool fresh_tails = false) {
  const int dim = problem.state_space->dimension();
  const physplan::PathCost cost(objective, {}, problem.step_size(), dim);
  physplan::PathTail tail = cost.start(path.state(0));
  std::vector<Real> trajectory, end(static_cast<std::size_t>(dim));
  Real sum = 0.0;
  for (int i = 0; i < path.segment_count(); ++i) {
    const int steps = path.steps[static_cast<std::size_t>(i)];
    trajectory.resize(static_cast<std::size_t>(steps * dim));
    problem.propagator->propagate_while_valid(path.state(i), path.control(i), steps, end,
                                              trajectory);
    if (fresh_tails) tail = cost.start(path.state(i));
    sum += cost.segment(tail, path.control(i), trajectory, steps, tail);
  }
  return sum;
}
// [/tutorial:path_cost]

}  // namespace

int main() {
  // [tutorial:rrt_costs]
  // An RRT path on the open field, and its cost under each objective: summed segment by segment
  // (what SST does) and measured on the replayed trajectory (what the benchmark does).
  pm::PointMassSystem system(pm::open_field());
  const physplan::Problem problem = system.problem();
  physplan::Rrt rrt(problem, {.seed = 1});
  const physplan::PlannerResult first = rrt.solve({.max_iterations = 20000});
  const metrics::Trajectory replayed = metrics::record(problem, first.path);
  std::printf("rrt, seed 1: %s, %d segments\n", std::string(to_string(first.status)).c_str(),
              first.path.segment_count());
  bool costs_agree = true;
  for (Objective objective : physplan::kObjectives) {
    const Real by_segment = path_cost(problem, first.path, objective);
    const Real measured = metrics::measure(objective, replayed);
    const bool agree = std::fabs(by_segment - measured) <= 1e-12 * std::fabs(measured);
    costs_agree = costs_agree && agree;
    std::printf("  %-11s path cost %12.6f = metric %12.6f: %s\n",
                std::string(to_string(objective)).c_str(), by_segment, measured,
                agree ? "yes" : "no");
  }
  std::printf(
      "smoothness with every segment from a fresh tail: %.6f (the jerk where segments "
      "meet is lost)\n",
      path_cost(problem, first.path, Objective::kSmoothness, true));
  // [/tutorial:rrt_costs]

  // [tutorial:sst]
  // SST minimising action: after its first solution it goes on, and every time the best
  // solution gets cheaper it records the cost, the iteration and the time.
  constexpr std::int64_t kIterations = 20000;
  physplan::Sst sst(problem, {.selection_radius = 0.1,
                              .pruning_radius = 0.05,
                              .objective = Objective::kAction,
                              .seed = 1});
  while (sst.counters().iterations < kIterations) sst.step();
  const physplan::PlannerResult best = sst.result();
  const std::vector<physplan::CostImprovement>& h = best.improvements;
  std::printf("sst, action, seed 1: first solution after %lld iterations, action %.4f\n",
              static_cast<long long>(h.front().iterations), h.front().cost);
  bool falling = true;
  for (std::size_t i = 1; i < h.size(); ++i) falling = falling && h[i].cost < h[i - 1].cost;
  std::printf("improved %zu times; after %lld iterations: action %.4f (%.0f %% of the first)\n",
              h.size() - 1, static_cast<long long>(kIterations), h.back().cost,
              100.0 * h.back().cost / h.front().cost);
  std::printf("every improvement cheaper than the one before: %s\n", falling ? "yes" : "no");
  const Real sst_measured = metrics::action(metrics::record(problem, best.path));
  std::printf("its path: %s, action %.4f, re-simulated %.4f: %s; rrt's: %.4f\n",
              std::string(to_string(best.status)).c_str(), h.back().cost, sst_measured,
              h.back().cost == sst_measured ? "equal" : "DIFFERENT", metrics::action(replayed));
  // [/tutorial:sst]

  // [tutorial:witnesses]
  // Sparsity: each witness keeps one active node, the cheapest that reached its ball, or none
  // once that one was retired as a dead end; inactive nodes stay only while they have children.
  // Check it node by node.
  const physplan::Tree& tree = sst.tree();
  Index live = 0, inactive = 0, solutions = 0, invariant_broken = 0;
  std::vector<Index> children(static_cast<std::size_t>(tree.size()), 0);
  for (Index i = 1; i < tree.size(); ++i)
    if (!tree.removed(i)) ++children[static_cast<std::size_t>(tree.parent(i))];
  for (Index i = 0; i < tree.size(); ++i) {
    if (tree.removed(i)) continue;
    ++live;
    if (sst.witness_of(i) == physplan::kNoIndex) {  // a solution has no witness: the best only
      ++solutions;
      if (i != sst.best_node()) ++invariant_broken;
      continue;
    }
    if (sst.is_active(i)) continue;
    ++inactive;
    if (children[static_cast<std::size_t>(i)] == 0) ++invariant_broken;  // an inactive leaf
  }
  Index represented = 0;
  for (Index w = 0; w < sst.witness_count(); ++w)
    if (sst.representative(w) != physplan::kNoIndex) ++represented;
  std::printf("witnesses: %d (delta_s %.3f), %d with an active node; selection radius %.3f\n",
              sst.witness_count(), sst.pruning_radius(), represented, sst.selection_radius());
  const Index active = live - inactive - solutions;
  std::printf(
      "nodes: %d alive (%d active, %d inactive, %d solution), %lld pruned, %lld dead "
      "ends retired; rrt grew %d\n",
      live, active, inactive, solutions, static_cast<long long>(sst.nodes_pruned()),
      static_cast<long long>(sst.dead_ends()), rrt.tree().size());
  std::printf("witness invariant (one active node each at most, no inactive leaf): %s\n",
              invariant_broken == 0 && active == represented ? "yes" : "no");
  // [/tutorial:witnesses]

  // [tutorial:picture]
  // Inactive nodes' edges in grey, active ones' in teal, witnesses as dots (their balls are in
  // (x, y, vx / 2, vy / 2), so a circle in the plane would mislead); SST's path in red, RRT's
  // dashed.
  physplan::Svg svg = pm::draw_scene(system.scene());
  for (Index i = 1; i < tree.size(); ++i) {
    if (tree.removed(i)) continue;
    const auto x = tree.state(i), parent = tree.state(tree.parent(i));
    svg.line(parent[0], parent[1], x[0], x[1],
             sst.is_active(i) ? R"(stroke="#2a9d8f" stroke-width="1")"
                              : R"(stroke="#b0b0b0" stroke-width="0.8")");
  }
  for (Index w = 0; w < sst.witness_count(); ++w)
    svg.circle(sst.witness_key(w)[0], sst.witness_key(w)[1], 0.03, R"(fill="#1d3557")");
  const auto draw_path = [&](const physplan::ControlPath& path, const char* style) {
    std::vector<std::pair<Real, Real>> points;
    for (int i = 0; i <= path.segment_count(); ++i)
      points.emplace_back(path.state(i)[0], path.state(i)[1]);
    svg.polyline(points, style);
  };
  draw_path(first.path, R"(stroke="#f4a261" stroke-width="2" stroke-dasharray="6 4")");
  draw_path(best.path, R"(stroke="#d62828" stroke-width="2.5")");
  svg.text(0.2, 9.6, "sst (action): red; rrt: dashed; active edges teal, inactive grey");
  svg.save("15_sst.svg");
  std::printf("wrote 15_sst.svg\n");
  // [/tutorial:picture]
  return costs_agree && falling && best.solved() && h.back().cost == sst_measured &&
                 invariant_broken == 0
             ? 0
             : 1;
}
