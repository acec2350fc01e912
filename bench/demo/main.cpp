// SPDX-License-Identifier: BSD-3-Clause
// physplan-demo: plans with a registered planner on a point-mass scene, checks the solution by
// replaying its controls from the start, prints the result and writes an SVG of the obstacles,
// the tree and the path. Until the paper benchmark exists this is README's "main job".
//
//   physplan-demo [--scene open_field|narrow_passage] [--planner rrt] [--seed S]
//                 [--iterations N] [--svg FILE]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace {

void draw_tree(physplan::Svg& svg, const physplan::Tree& tree) {
  for (physplan::Index i = 1; i < tree.size(); ++i) {
    const auto child = tree.state(i), parent = tree.state(tree.parent(i));
    svg.line(parent[0], parent[1], child[0], child[1], R"(stroke="#8fb3d9" stroke-width="0.7")");
  }
}

void draw_path(physplan::Svg& svg, const physplan::ControlPath& path) {
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i <= path.segment_count(); ++i)
    points.emplace_back(path.state(i)[0], path.state(i)[1]);
  svg.polyline(points, R"(stroke="#d62828" stroke-width="2.5")");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"physplan-demo: plan on a point-mass scene, replay the solution, draw it"};
  std::string scene_name = "narrow_passage", planner_name = "rrt", svg_file = "physplan-demo.svg";
  std::uint64_t seed = 1;
  std::int64_t iterations = 50000;
  app.add_option("--scene", scene_name, "open_field or narrow_passage")->capture_default_str();
  app.add_option("--planner", planner_name, "a registered planner")->capture_default_str();
  app.add_option("--seed", seed, "the planner's random seed")->capture_default_str();
  app.add_option("--iterations", iterations, "iteration budget")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--svg", svg_file, "where to write the picture")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    physplan::point_mass::PointMassSystem system(physplan::point_mass::scene_by_name(scene_name));
    const physplan::Problem problem = system.problem();
    auto planner = physplan::make_planner(planner_name, problem, {{"seed", std::to_string(seed)}});
    const physplan::PlannerResult result = planner->solve({.max_iterations = iterations});
    const physplan::ReplayReport replay = physplan::replay(problem, result.path);
    const physplan::Counters& c = result.counters;

    std::printf("scene %s, planner %s, seed %llu\n", scene_name.c_str(), planner_name.c_str(),
                static_cast<unsigned long long>(seed));
    std::printf("status: %s (goal distance %.3f)\n", std::string(to_string(result.status)).c_str(),
                result.goal_distance);
    std::printf("path: %d segments, %.2f s\n", result.path.segment_count(), result.path.duration());
    std::printf(
        "iterations %lld, propagations %lld, tree %lld nodes, %.1f ms (%.0f %% propagating)\n",
        static_cast<long long>(c.iterations), static_cast<long long>(c.propagations),
        static_cast<long long>(c.tree_size), 1e3 * c.total_seconds,
        c.total_seconds > 0 ? 100.0 * c.propagate_seconds / c.total_seconds : 0.0);
    std::printf("replay: %s (max state error %.3g, final goal distance %.3f)\n",
                replay.ok() ? "reaches the goal" : "FAILS", replay.max_state_error,
                replay.final_goal_distance);

    physplan::Svg svg = physplan::point_mass::draw_scene(system.scene());
    if (const auto* rrt = dynamic_cast<const physplan::Rrt*>(planner.get()))
      draw_tree(svg, rrt->tree());
    draw_path(svg, result.path);
    svg.save(svg_file);
    std::printf("wrote %s\n", svg_file.c_str());
    return result.solved() && replay.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "physplan-demo: %s\n", e.what());
    return 2;
  }
}
