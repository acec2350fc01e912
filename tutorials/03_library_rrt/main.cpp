// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 03: the same problem as tutorial 02, solved with the library's RRT.
//
// Drives physplan::Rrt one step() at a time to watch the tree grow, reads its counters, checks
// the path by replay, makes the same planner by name with make_planner("rrt", ...), and draws
// the tree coloured by when each node was added into 03_library_rrt.svg.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Real;

namespace {

bool same_path(const physplan::ControlPath& a, const physplan::ControlPath& b) {
  return a.states == b.states && a.controls == b.controls && a.steps == b.steps;
}

}  // namespace

int main() {
  // [tutorial:setup]
  pm::PointMassSystem system(pm::narrow_passage());
  const physplan::Problem problem = system.problem();
  physplan::RrtSettings settings;  // goal_bias 0.05, one control per iteration, a k-d tree
  settings.seed = 1;               // the seed of tutorial 02
  physplan::Rrt rrt(problem, settings);
  // [/tutorial:setup]

  // [tutorial:grow]
  // step() is one iteration: sample, nearest, propagate, add. Note the tree's size after 100 and
  // 1000 iterations: the picture colours each node by when it was added.
  constexpr std::int64_t kMaxIterations = 20000;
  std::vector<physplan::Index> sizes;  // nodes 0 .. sizes[0] - 1 came first, and so on
  while (rrt.counters().iterations < kMaxIterations &&
         rrt.step() == physplan::StepOutcome::kContinue) {
    const std::int64_t i = rrt.counters().iterations;
    if (i == 100 || i == 1000) {
      sizes.push_back(rrt.tree().size());
      std::printf("after %5lld iterations: %5d nodes\n", static_cast<long long>(i),
                  rrt.tree().size());
    }
  }
  sizes.push_back(rrt.tree().size());
  const physplan::PlannerResult result = rrt.result();
  // [/tutorial:grow]

  // [tutorial:counters]
  const physplan::Counters& c = result.counters;
  std::printf("status: %s after %lld iterations\n", std::string(to_string(result.status)).c_str(),
              static_cast<long long>(c.iterations));
  std::printf("tree: %lld nodes, %zu bytes each in flat arrays\n",
              static_cast<long long>(c.tree_size), rrt.tree().bytes_per_node());
  std::printf("propagations: %lld (%lld steps accepted, %lld stopped early)\n",
              static_cast<long long>(c.propagations), static_cast<long long>(c.valid_steps),
              static_cast<long long>(c.invalid_steps));
  std::printf("time: %.2f ms, %.0f %% of it propagating\n", 1e3 * c.total_seconds,
              100.0 * c.propagate_seconds / c.total_seconds);
  std::printf("path: %d segments, %.1f s\n", result.path.segment_count(), result.path.duration());
  const physplan::ReplayReport report = physplan::replay(problem, result.path);
  std::printf("replay: %s (max state error %g)\n", report.ok() ? "reaches the goal" : "FAILS",
              report.max_state_error);
  // [/tutorial:counters]

  // [tutorial:registry]
  // The same planner by name, with its settings as text: what command lines and scene files use.
  auto by_name = physplan::make_planner("rrt", problem, {{"seed", "1"}});
  const physplan::PlannerResult again = by_name->solve({.max_iterations = kMaxIterations});
  std::printf("make_planner(\"rrt\") finds the same path: %s\n",
              same_path(again.path, result.path) ? "yes" : "no");

  // The linear scan of tutorial 02 instead of the k-d tree: the same answers, more time.
  auto linear = physplan::make_planner("rrt", problem, {{"seed", "1"}, {"nearest", "linear"}});
  const physplan::PlannerResult scanned = linear->solve({.max_iterations = kMaxIterations});
  std::printf("nearest = linear finds the same path: %s (%.2f ms, k-d tree %.2f ms)\n",
              same_path(scanned.path, result.path) ? "yes" : "no",
              1e3 * scanned.counters.total_seconds, 1e3 * again.counters.total_seconds);
  // [/tutorial:registry]

  // [tutorial:picture]
  // The tree coloured by age. Node i was added before node i + 1, so the sizes noted above split
  // the nodes into bands; the youngest band is drawn first, the oldest on top.
  struct Band {
    const char* label;
    const char* style;
  };
  const Band bands[] = {{"iterations 1-100", R"(stroke="#1d3557" stroke-width="2")"},
                        {"101-1000", R"(stroke="#2a9d8f" stroke-width="1.2")"},
                        {"1001-", R"(stroke="#a8c5e0" stroke-width="0.7")"}};
  physplan::Svg svg = pm::draw_scene(system.scene());
  const physplan::Tree& tree = rrt.tree();
  for (int b = static_cast<int>(sizes.size()) - 1; b >= 0; --b) {
    for (physplan::Index i = b == 0 ? 1 : sizes[b - 1]; i < sizes[b]; ++i) {
      const auto child = tree.state(i), parent = tree.state(tree.parent(i));
      svg.line(parent[0], parent[1], child[0], child[1], bands[b].style);
    }
  }
  std::vector<std::pair<Real, Real>> points;
  for (int i = 0; i <= result.path.segment_count(); ++i)
    points.emplace_back(result.path.state(i)[0], result.path.state(i)[1]);
  svg.polyline(points, R"(stroke="#d62828" stroke-width="2.5")");
  for (int b = 0; b < static_cast<int>(sizes.size()); ++b) {
    const Real y = 9.6 - 0.35 * b;
    svg.line(0.2, y + 0.1, 0.6, y + 0.1, bands[b].style);
    svg.text(0.7, y, bands[b].label);
  }
  svg.save("03_library_rrt.svg");
  std::printf("wrote 03_library_rrt.svg\n");
  // [/tutorial:picture]
  return result.solved() && report.ok() && same_path(again.path, result.path) ? 0 : 1;
}
