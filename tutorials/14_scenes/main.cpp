// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 14: a scene of your own. Writes my_scene.yaml (a room split by a wall whose one gap
// holds a door that may be pushed along y only), loads it, shows the loader refusing two mistakes
// by file, line and field, proves with the flood fill that the door is the only way through,
// draws it into 14_scenes.svg, and benchmarks RRT and KPIECE on it with the paper's rules.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/bench/runner.hpp"
#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/physics/scene_svg.hpp"

namespace bench = physplan::bench;
namespace fs = std::filesystem;
namespace physics = physplan::physics;

namespace {

// `text` with its first `from` replaced by `to`; throws if `from` is not there.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the scene text");
  return text.replace(at, from.size(), to);
}

}  // namespace

int main() {
  // [tutorial:scene]
  // A room 200 x 200 units split by a wall along y = 0, one gap in it (x 20..50), and in the gap
  // a door: a cube that may be pushed along the world's y axis only. Units as in the paper's
  // scenes: nominal mm, kg, N, s; the fields are those of bench/scenes/README.md.
  const std::string text = R"(# Tutorial 14: a room split by a wall; a door fills the one gap.
length_unit: mm
description: "tutorial 14: a wall with one gap, a door in it"
robot: {radius: 10, mass: 1, start: [-60, 60]}
goal: {position: [60, -60], radius: 10}
bodies:
  - {name: south, shape: box, size: [200, 2, 40], pose: [0, -100, 0], category: fixed}
  - {name: north, shape: box, size: [200, 2, 40], pose: [0, 100, 0], category: fixed}
  - {name: west, shape: box, size: [2, 200, 40], pose: [-100, 0, 0], category: fixed}
  - {name: east, shape: box, size: [2, 200, 40], pose: [100, 0, 0], category: fixed}
  - {name: wall_west, shape: box, size: [120, 20, 20], pose: [-40, 0, 0], category: fixed}
  - {name: wall_east, shape: box, size: [50, 20, 20], pose: [75, 0, 0], category: fixed}
  - {name: door, shape: box, size: [20, 20, 20], pose: [35, 0, 0], mass: 0.5, category: constrained, axis: y, axis_frame: world}
  - {name: cube, shape: box, size: [20, 20, 20], pose: [-50, -50, 0], mass: 0.5, category: free}
state_bounds: {x: [-100, 100], y: [-100, 100], z: [-5, 40]}
)";
  std::ofstream("my_scene.yaml") << text;
  const physics::Scene scene = physics::load_scene("my_scene.yaml");
  std::printf("my_scene.yaml: %zu bodies, lengths in %s, robot r %g at (%g, %g), goal r %g\n",
              scene.bodies.size(), scene.length_unit.c_str(), scene.robot.radius,
              scene.robot.start.x(), scene.robot.start.y(), scene.goal.radius);
  // [/tutorial:scene]

  // [tutorial:mistakes]
  // Two mistakes, each refused with the file, the line, the field and what was expected.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"mass: 0.5, category: free", "mass: -0.5, category: free"},
           {", axis: y, axis_frame: world", ""}}) {
    try {
      physics::parse_scene(edited(text, from, to), "my_scene.yaml");
      std::printf("accepted a mistake: that is a bug\n");
    } catch (const physics::SceneError& e) {
      std::printf("refused: %s\n", e.what());
    }
  }
  // [/tutorial:mistakes]

  // [tutorial:proof]
  // The free-path proof: a flood fill of the robot's centre, every body held fixed. With the
  // door in its gap the robot cannot reach the goal without pushing; without the door it can.
  const physics::FreePathResult fill = physics::find_free_path(scene);
  const physics::Scene open = physics::parse_scene(
      edited(text, "  - {name: door,", "  # - {name: door,"), "my_scene.yaml without the door");
  const physics::FreePathResult open_fill = physics::find_free_path(open);
  std::printf("free path with the door in place: %s (%d cells reached)\n",
              fill.exists ? "yes" : "no", fill.reached_count);
  std::printf("free path without the door: %s\n", open_fill.exists ? "yes" : "no");
  // [/tutorial:proof]

  // [tutorial:picture]
  // The scene from above, the cells the robot's centre reaches with nothing moved, faint.
  physplan::Svg svg = physics::scene_canvas(scene);
  physics::draw_scene(svg, scene, &fill);
  svg.save("14_scenes.svg");
  std::printf("wrote 14_scenes.svg\n");
  // [/tutorial:picture]

  // [tutorial:benchmark]
  // The benchmark on it, as `physplan-bench --scenes my_scene.yaml` would run it: the paper's
  // rules, each run checked by replaying its controls.
  bench::Config config;
  config.scenes = {bench::resolve_scene("my_scene.yaml")};
  config.planners = {"rrt", "kpiece"};
  config.runs = 3;
  config.time_limit = 20.0;
  config.seed = 1;
  config.workers = 2;
  config.out_dir = "bench-my-scene";
  bench::validate(config);
  fs::remove_all(config.out_dir);
  std::ostringstream progress;
  bench::run_benchmark(config, /*resume=*/false, progress);
  const std::vector<bench::RunRecord> records =
      bench::read_records(config.out_dir + "/results.jsonl");
  for (const std::string& planner : config.planners) {
    int runs = 0, succeeded = 0, respected = 0;
    for (const bench::RunRecord& r : records) {
      if (r.planner != planner) continue;
      ++runs;
      succeeded += r.success ? 1 : 0;
      respected += r.rules_respected ? 1 : 0;
    }
    std::printf("%-6s %d runs: %d succeeded, %d replayed with every rule respected\n",
                planner.c_str(), runs, succeeded, respected);
  }
  // [/tutorial:benchmark]
}
