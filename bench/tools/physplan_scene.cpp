// SPDX-License-Identifier: BSD-3-Clause
// physplan-scene: check scene files, or make clutter scenes.
//
// For each FILE it prints a summary (bodies by category, the goal, whether a collision-free path
// exists with nothing moved) or the loader's error (file, line, field), and exits non-zero if any
// file failed. With --svg OUT it draws each scene from above: OUT is the picture's file name for
// one scene, a directory for several (OUT/<stem>.svg).
//
//   physplan-scene bench/scenes/paper_b.yaml --svg paper_b.svg
//
// `generate` writes a clutter scene (physics/scene_generator.hpp) to --out, or to the standard
// output; the file's first line is the command that makes it again.
//
//   physplan-scene generate --cubes 50 --seed 3 --out clutter.yaml
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/physics/scene_generator.hpp"
#include "physplan/physics/scene_svg.hpp"

namespace pp = physplan::physics;

namespace {

// How much of a description the summary echoes.
constexpr std::size_t kEchoedDescription = 120;

void print_summary(const pp::Scene& s, const pp::FreePathResult& fill) {
  std::cout << s.source << ": ok";
  if (!s.description.empty()) {
    std::cout << " (" << s.description.substr(0, kEchoedDescription);
    if (s.description.size() > kEchoedDescription)
      std::cout << "... " << s.description.size() << " characters";
    std::cout << ")";
  }
  std::cout << "\n  lengths in " << s.length_unit << "; robot: sphere r " << s.robot.radius << ", "
            << s.robot.mass << " kg, start (" << s.robot.start.x() << ", " << s.robot.start.y()
            << ")\n  goal: (" << s.goal.position.x() << ", " << s.goal.position.y() << ") radius "
            << s.goal.radius << '\n';
  for (pp::Category c : {pp::Category::kFixed, pp::Category::kFree, pp::Category::kConstrained}) {
    std::cout << "  " << pp::to_string(c) << " (" << s.count(c) << "):";
    for (const pp::BodySpec& b : s.bodies) {
      if (b.category != c) continue;
      std::cout << ' ' << b.name;
      if (c == pp::Category::kConstrained)
        std::cout << " [axis " << pp::to_string(b.axis) << " in " << pp::to_string(b.axis_frame)
                  << " frame]";
    }
    std::cout << '\n';
  }
  std::cout << "  free path with nothing moved: " << (fill.exists ? "yes" : "no")
            << " (flood fill, " << fill.cell << "-unit cells)\n";
}

int check_files(const std::vector<std::string>& files, const std::string& svg_out) {
  int failures = 0;
  for (const std::string& file : files) {
    try {
      const pp::Scene scene = pp::load_scene(file);
      const pp::FreePathResult fill = pp::find_free_path(scene, pp::free_path_cell(scene));
      print_summary(scene, fill);
      if (!svg_out.empty()) {
        std::filesystem::path out = svg_out;
        if (files.size() > 1 || std::filesystem::is_directory(out)) {
          std::filesystem::create_directories(out);
          out /= std::filesystem::path(file).stem().string() + ".svg";
        }
        physplan::Svg svg = pp::scene_canvas(scene);
        pp::draw_scene(svg, scene, &fill);
        svg.save(out.string());
        std::cout << "  drawn: " << out.string() << '\n';
      }
    } catch (const std::exception& e) {  // SceneError, or the picture could not be written
      std::cerr << "error: " << e.what() << '\n';
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

// A "--flag a,b" option into a pair of numbers.
CLI::Option* add_pair(CLI::App& app, const std::string& flag, std::vector<double>& values,
                      const std::string& help) {
  return app.add_option(flag, values, help)->delimiter(',')->expected(2)->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Load physplan scene files; print a summary or the error. Or make one."};
  std::vector<std::string> files;
  std::string svg_out;
  app.add_option("FILE", files, "scene files (YAML)");
  app.add_option("--svg", svg_out,
                 "draw the scene(s): a file for one scene, a directory for several");

  pp::ClutterSettings s;
  std::vector<double> room{s.room[0], s.room[1]}, cube_size{s.cube_size[0], s.cube_size[1]},
      cube_mass{s.cube_mass[0], s.cube_mass[1]}, start, goal;
  std::string out;
  CLI::App* gen = app.add_subcommand(
      "generate",
      "write a clutter scene: a walled room, random cubes, inner walls; the file's "
      "first line is the command that makes it again");
  gen->add_option("--name", s.name, "the scene's name, first word of its description")
      ->capture_default_str();
  add_pair(*gen, "--room", room, "inner size x,y of the room (units)");
  gen->add_option("--cubes", s.cubes, "how many cubes")->capture_default_str();
  add_pair(*gen, "--cube-size", cube_size, "edge length range low,high (units)");
  add_pair(*gen, "--cube-mass", cube_mass, "mass range low,high (kg)");
  gen->add_option("--fixed-share", s.fixed_share, "share of fixed cubes")->capture_default_str();
  gen->add_option("--constrained-share", s.constrained_share,
                  "share of cubes constrained to a world axis (x or y, at random)")
      ->capture_default_str();
  gen->add_option("--walls", s.walls, "fixed inner walls")->capture_default_str();
  gen->add_option("--robot-radius", s.robot_radius, "the robot sphere's radius (units)")
      ->capture_default_str();
  add_pair(*gen, "--start", start, "the robot's start x,y (default: 0.4 of the room to the NW)");
  add_pair(*gen, "--goal", goal, "the goal x,y (default: 0.4 of the room to the SE)");
  gen->add_option("--gap", s.gap, "free space kept around every body (units)")
      ->capture_default_str();
  gen->add_option("--lane", s.lane,
                  "width of a lane kept clear of walls and cubes along the segment from the "
                  "start to the goal (0: none)")
      ->capture_default_str();
  gen->add_option("--seed", s.seed, "the random generator's seed")->capture_default_str();
  gen->add_option("--out", out, "the scene file to write (default: the standard output)");
  CLI11_PARSE(app, argc, argv);

  if (!gen->parsed()) {
    if (files.empty()) {
      std::cerr << "error: expected scene files, or `generate` (see --help)\n";
      return 2;
    }
    return check_files(files, svg_out);
  }
  if (!files.empty() || !svg_out.empty()) {
    std::cerr << "error: generate takes no scene files and no --svg\n";
    return 2;
  }
  s.room = {room[0], room[1]};
  s.cube_size = {cube_size[0], cube_size[1]};
  s.cube_mass = {cube_mass[0], cube_mass[1]};
  s.start = start.empty() ? std::array<double, 2>{-0.4 * s.room[0], 0.4 * s.room[1]}
                          : std::array<double, 2>{start[0], start[1]};
  s.goal = goal.empty() ? std::array<double, 2>{0.4 * s.room[0], -0.4 * s.room[1]}
                        : std::array<double, 2>{goal[0], goal[1]};
  try {
    const std::string text = pp::generate_clutter(s);
    if (out.empty()) {
      std::cout << text;
      return std::cout.flush() ? 0 : 1;
    }
    std::ofstream file(out, std::ios::binary);
    file << text;
    file.close();
    if (!file) {
      std::cerr << "error: --out " << out << ": cannot write the file\n";
      return 1;
    }
    const std::size_t second = text.find('\n') + 1;  // "# free path with nothing moved: ..."
    std::cout << out << ": written; "
              << text.substr(second + 2, text.find('\n', second) - second - 2) << '\n';
  } catch (const std::exception& e) {  // bad settings, or a room too full
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
