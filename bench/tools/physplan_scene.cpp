// SPDX-License-Identifier: BSD-3-Clause
// physplan-scene: check scene files. For each FILE it prints a summary (bodies by category, the
// goal, whether a collision-free path exists with nothing moved) or the loader's error (file,
// line, field), and exits non-zero if any file failed. With --svg OUT it draws each scene from
// above: OUT is the picture's file name for one scene, a directory for several (OUT/<stem>.svg).
//
//   physplan-scene bench/scenes/paper_b.yaml --svg paper_b.svg
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/physics/scene_svg.hpp"

namespace pp = physplan::physics;

namespace {

void print_summary(const pp::Scene& s, const pp::FreePathResult& fill) {
  std::cout << s.source << ": ok";
  if (!s.description.empty()) std::cout << " (" << s.description << ")";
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
  std::cout << "  free path with nothing moved: " << (fill.exists ? "yes" : "no") << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Load physplan scene files; print a summary or the error."};
  std::vector<std::string> files;
  std::string svg_out;
  app.add_option("FILE", files, "scene files (YAML)")->required();
  app.add_option("--svg", svg_out,
                 "draw the scene(s): a file for one scene, a directory for several");
  CLI11_PARSE(app, argc, argv);

  int failures = 0;
  for (const std::string& file : files) {
    try {
      const pp::Scene scene = pp::load_scene(file);
      const pp::FreePathResult fill = pp::find_free_path(scene);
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
