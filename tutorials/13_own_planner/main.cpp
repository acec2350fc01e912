// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 13: a planner of your own, registered, checked and benchmarked.
//
// RandomTree (random_tree.hpp) is the simplest tree planner there is: expand a node of the tree
// chosen at random (preferring nodes with few children), with a random control. It derives from
// physplan::Planner, has a settings struct that validates itself, and is registered as
// "my-random-tree", so that make_planner, physplan-bench and the contract suite can use it. The
// program solves both point-mass scenes with it, checks a few properties of the planner contract
// by hand, benchmarks it against RRT over 20 seeds, and draws both trees into 13_own_planner.svg.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "physplan/metrics/metrics.hpp"
#include "physplan/metrics/summary.hpp"
#include "physplan/planner.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"
#include "random_tree.hpp"  // the planner, and register_random_tree()

namespace pm = physplan::point_mass;

namespace {

bool same_path(const ControlPath& a, const ControlPath& b) {
  return a.states == b.states && a.controls == b.controls && a.steps == b.steps;
}

// The status of a result, as text.
std::string status(const physplan::PlannerResult& r) { return std::string(to_string(r.status)); }

// One run of the benchmark: what it cost and, if solved, what the trajectory is like.
struct Run {
  bool solved = false;
  Real iterations = 0.0, seconds = 0.0, duration = 0.0, action = 0.0;
};

// Draws one planner's tree into the panel whose room starts at x = dx.
void draw_panel(physplan::Svg& svg, const pm::Scene& scene, Real dx, const physplan::Tree& tree,
                const std::string& title, const std::string& colour) {
  svg.rect(dx + scene.x_min, scene.y_min, dx + scene.x_max, scene.y_max,
           R"(fill="#fbfbf8" stroke="#333" stroke-width="1.5")");
  for (const pm::Box& b : scene.obstacles)
    svg.rect(dx + b.x_min, b.y_min, dx + b.x_max, b.y_max, R"(fill="#777" stroke="none")");
  svg.circle(dx + scene.goal[0], scene.goal[1], scene.goal_radius,
             R"(fill="#f2d22e" fill-opacity="0.8" stroke="#b39a00")");
  for (Index i = 1; i < tree.size(); ++i) {
    const auto child = tree.state(i), parent = tree.state(tree.parent(i));
    svg.line(dx + parent[0], parent[1], dx + child[0], child[1],
             "stroke=\"" + colour + "\" stroke-width=\"0.8\"");
  }
  svg.circle(dx + scene.start[0], scene.start[1], 0.15, R"(fill="#2a9d3a")");
  svg.text(dx + 0.1, scene.y_max + 0.25, title);
}

}  // namespace

int main() {
  register_random_tree();  // random_tree.hpp
  std::printf("registered planners:");
  for (const std::string& name : physplan::planner_names()) std::printf(" %s", name.c_str());
  std::printf("\n");

  // [tutorial:solve]
  // Made by name, like any planner, on both point-mass scenes; the path is checked by replay.
  constexpr std::int64_t kLongBudget = 200000;  // iterations: enough for the random tree
  for (const char* scene_name : {"open_field", "narrow_passage"}) {
    pm::PointMassSystem system(pm::scene_by_name(scene_name));
    auto planner = physplan::make_planner("my-random-tree", system.problem(), {{"seed", "1"}});
    const physplan::PlannerResult r = planner->solve({.max_iterations = kLongBudget});
    const physplan::ReplayReport replay = physplan::replay(system.problem(), r.path);
    std::printf("%-14s %s after %6lld iterations, %6lld nodes, path %2d segments, replay: %s\n",
                scene_name, status(r).c_str(), static_cast<long long>(r.counters.iterations),
                static_cast<long long>(r.counters.tree_size), r.path.segment_count(),
                replay.ok() ? "reaches the goal" : "FAILS");
  }
  // [/tutorial:solve]

  // [tutorial:contract]
  // A few properties of the planner contract (tests/planners/test_contract.cpp), by hand.
  pm::PointMassSystem a(pm::narrow_passage()), b(pm::narrow_passage());
  auto first = physplan::make_planner("my-random-tree", a.problem(), {{"seed", "7"}});
  auto second = physplan::make_planner("my-random-tree", b.problem(), {{"seed", "7"}});
  const physplan::PlannerResult r1 = first->solve({.max_iterations = kLongBudget});
  const physplan::PlannerResult r2 = second->solve({.max_iterations = kLongBudget});
  std::printf("\nsame seed, same result: %s\n",
              same_path(r1.path, r2.path) && r1.counters.iterations == r2.counters.iterations
                  ? "yes"
                  : "no");
  first->clear();
  std::printf(
      "after clear(), the same result again: %s\n",
      same_path(first->solve({.max_iterations = kLongBudget}).path, r1.path) ? "yes" : "no");

  // 40 iterations cannot cross the passage: the status must say so, and tell the truth.
  auto short_run = physplan::make_planner("my-random-tree", a.problem(), {{"seed", "1"}});
  const physplan::PlannerResult early = short_run->solve({.max_iterations = 40});
  const Real distance = a.goal().distance(early.path.final_state());
  std::printf("after 40 iterations: %s, goal_distance %.3f m, the path's end is %.3f m away: %s\n",
              status(early).c_str(), early.goal_distance, distance,
              early.goal_distance == distance ? "true" : "FALSE");

  // Bad settings are exceptions naming the field.
  for (const physplan::ParameterMap& bad : std::vector<physplan::ParameterMap>{
           {{"child_weight", "-1"}}, {{"goal_bias", "x"}}, {{"child_wieght", "2"}}}) {
    try {
      physplan::make_planner("my-random-tree", a.problem(), bad);
      std::printf("accepted %s = %s: WRONG\n", bad.begin()->first.c_str(),
                  bad.begin()->second.c_str());
    } catch (const std::invalid_argument& e) {
      std::printf("rejected: %s\n", e.what());
    }
  }
  // [/tutorial:contract]

  // [tutorial:benchmark]
  // Against RRT: 20 seeds per scene, the contract's budget of 30 000 iterations. Iterations
  // (not seconds) make the comparison repeatable; failures count as the whole budget.
  constexpr int kSeeds = 20;
  constexpr std::int64_t kBudget = 30000;
  namespace metrics = physplan::metrics;
  std::printf("\n%-14s %-14s %-22s %-29s %s\n", "scene", "planner", "solved [95 % CI]",
              "iterations: median [95 % CI]", "solutions' duration: median");
  for (const char* scene_name : {"open_field", "narrow_passage"}) {
    pm::PointMassSystem system(pm::scene_by_name(scene_name));
    std::vector<Real> iterations[2], durations[2];  // per planner: rrt, my-random-tree
    for (int k = 0; k < 2; ++k) {
      const char* planner_name = k == 0 ? "rrt" : "my-random-tree";
      int solved = 0;
      for (int seed = 1; seed <= kSeeds; ++seed) {
        auto planner = physplan::make_planner(planner_name, system.problem(),
                                              {{"seed", std::to_string(seed)}});
        const physplan::PlannerResult r = planner->solve({.max_iterations = kBudget});
        const bool ok = r.solved() && physplan::replay(system.problem(), r.path).ok();
        iterations[k].push_back(static_cast<Real>(ok ? r.counters.iterations : kBudget));
        if (!ok) continue;
        ++solved;
        const metrics::Summary m = metrics::summarise(metrics::record(system.problem(), r.path));
        durations[k].push_back(m.duration);
      }
      const metrics::Rate rate = metrics::success_rate(solved, kSeeds);
      const metrics::Statistics it = metrics::describe(iterations[k]);
      const metrics::Statistics du = metrics::describe(durations[k]);
      std::printf("%-14s %-14s %2d/%d [%3.0f %%, %3.0f %%]  %6.0f [%6.0f, %6.0f]       %.1f s\n",
                  scene_name, planner_name, solved, kSeeds, 100 * rate.ci.low, 100 * rate.ci.high,
                  it.median, it.median_ci.low, it.median_ci.high, du.median);
    }
    const metrics::UTest u_iterations = metrics::mann_whitney_u(iterations[0], iterations[1]);
    const metrics::UTest u_durations = metrics::mann_whitney_u(durations[0], durations[1]);
    std::printf(
        "%-14s rrt vs my-random-tree, Mann-Whitney: iterations p = %.2g, durations p = "
        "%.2g\n",
        "", u_iterations.p_value, u_durations.p_value);
  }
  // [/tutorial:benchmark]

  // [tutorial:picture]
  // Both trees on the open field after the iterations RRT needed to solve it with seed 1.
  pm::PointMassSystem field(pm::open_field());
  physplan::Rrt rrt(field.problem(), {.seed = 1});
  const physplan::PlannerResult rrt_result = rrt.solve({.max_iterations = kBudget});
  RandomTree random_tree(field.problem(), {.seed = 1});
  random_tree.solve({.max_iterations = rrt_result.counters.iterations});
  const pm::Scene& scene = field.scene();
  const Real gap = 0.6, width = scene.x_max - scene.x_min;  // between the two panels [m]
  physplan::Svg svg(scene.x_min - 0.2, scene.y_min - 0.2, scene.x_max + gap + width + 0.2,
                    scene.y_max + 0.6, 1000);
  const std::string iterations = std::to_string(rrt_result.counters.iterations) + " iterations";
  draw_panel(svg, scene, 0.0, rrt.tree(),
             "rrt, " + iterations + ": " + std::to_string(rrt.tree().size()) + " nodes, solved",
             "#1d6fa5");
  draw_panel(
      svg, scene, width + gap, random_tree.tree(),
      "my-random-tree, " + iterations + ": " + std::to_string(random_tree.tree().size()) + " nodes",
      "#c0392b");
  svg.save("13_own_planner.svg");
  std::printf("\nwrote 13_own_planner.svg\n");
  // [/tutorial:picture]
  return r1.solved() && early.status != physplan::Status::kExact ? 0 : 1;
}
