// SPDX-License-Identifier: BSD-3-Clause
// The clutter-scene generator: its scenes load (every check of the loader), nothing overlaps,
// the categories come in the counts asked for, the same seed gives the same bytes and another
// seed other bytes, the file says how it was made and whether a free path exists, a lane keeps
// every wall and cube out of its band (and no lane changes nothing), and the committed clutter
// and lane families are what the generator makes today.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/physics/scene_generator.hpp"

namespace pp = physplan::physics;

namespace {

const std::string kScenes = PHYSPLAN_SCENES_DIR;

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST(SceneGenerator, ScenesLoadAndNothingOverlaps) {
  for (int cubes : {0, 10, 60}) {
    pp::ClutterSettings s;
    s.cubes = cubes;
    s.walls = 3;
    s.seed = 11;
    const pp::Scene scene = pp::parse_scene(pp::generate_clutter(s), "gen.yaml");
    ASSERT_EQ(scene.bodies.size(), static_cast<std::size_t>(4 + 3 + cubes));
    // Every pair but two fixed ones keeps the gap (the loader only asks them not to overlap).
    for (std::size_t i = 0; i < scene.bodies.size(); ++i)
      for (std::size_t j = i + 1; j < scene.bodies.size(); ++j) {
        const pp::BodySpec &a = scene.bodies[i], &b = scene.bodies[j];
        if (i < 4 && j < 4) continue;  // the room's walls meet at its corners
        EXPECT_LT(pp::penetration_depth(a, b), -0.99 * s.gap) << a.name << " " << b.name;
      }
    for (const pp::BodySpec& b : scene.bodies)
      EXPECT_FALSE(pp::robot_overlaps(b, scene.robot.radius, scene.robot.start)) << b.name;
  }
}

TEST(SceneGenerator, MixesTheCategoriesInTheCountsAskedFor) {
  pp::ClutterSettings s;
  s.cubes = 40;
  s.fixed_share = 0.25;
  s.constrained_share = 0.5;
  const pp::Scene scene = pp::parse_scene(pp::generate_clutter(s), "gen.yaml");
  EXPECT_EQ(scene.count(pp::Category::kFixed), 4 + s.walls + 10);  // room, walls, cubes
  EXPECT_EQ(scene.count(pp::Category::kConstrained), 20);
  EXPECT_EQ(scene.count(pp::Category::kFree), 10);
  int along_x = 0;
  for (const pp::BodySpec& b : scene.bodies) {
    if (b.category != pp::Category::kConstrained) continue;
    EXPECT_EQ(b.axis_frame, pp::AxisFrame::kWorld);
    along_x += b.axis == pp::Axis::kX;
  }
  EXPECT_GT(along_x, 0);
  EXPECT_LT(along_x, 20);
}

TEST(SceneGenerator, SameSeedSameBytesOtherSeedOtherBytes) {
  pp::ClutterSettings s;
  s.cubes = 30;
  s.seed = 5;
  const std::string a = pp::generate_clutter(s);
  EXPECT_EQ(pp::generate_clutter(s), a);
  s.seed = 6;
  const std::string b = pp::generate_clutter(s);
  EXPECT_NE(b, a);
  // Only the seed differs in the command line.
  EXPECT_NE(first_line(a).find("--seed 5"), std::string::npos);
  EXPECT_NE(first_line(b).find("--seed 6"), std::string::npos);
}

TEST(SceneGenerator, TheFileSaysHowItWasMadeAndWhetherAFreePathExists) {
  pp::ClutterSettings s;
  s.cubes = 15;
  const std::string text = pp::generate_clutter(s);
  EXPECT_EQ(first_line(text), "# Made by: " + pp::clutter_command(s));
  EXPECT_EQ(pp::clutter_command(s),
            "physplan-scene generate --name clutter --room 300,300 --cubes 15 --cube-size 8,14 "
            "--cube-mass 0.2,1 --fixed-share 0.1 --constrained-share 0.2 --walls 2 "
            "--robot-radius 10 --start -120,120 --goal 120,-120 --gap 1 --seed 1");
  const pp::Scene scene = pp::parse_scene(text, "gen.yaml");
  const bool exists = pp::find_free_path(scene).exists;
  const std::string second =
      text.substr(text.find('\n') + 1, text.find('\n', text.find('\n') + 1) - text.find('\n') - 1);
  EXPECT_EQ(second, std::string("# free path with nothing moved: ") + (exists ? "yes" : "no") +
                        " (flood fill, 1-unit cells)");
}

TEST(SceneGenerator, RefusesBadSettingsNamingTheFlag) {
  auto error_of = [](const pp::ClutterSettings& s) -> std::string {
    try {
      pp::generate_clutter(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  pp::ClutterSettings s;
  s.cubes = -1;
  EXPECT_EQ(error_of(s).rfind("--cubes: -1: expected", 0), 0u) << error_of(s);
  s = {};
  s.cube_mass = {0.005, 1};
  EXPECT_EQ(error_of(s).rfind("--cube-mass: 0.005,1: expected", 0), 0u) << error_of(s);
  s = {};
  s.constrained_share = 0.95;
  EXPECT_EQ(error_of(s).rfind("--constrained-share: 0.95: expected", 0), 0u) << error_of(s);
  s = {};
  s.start = {-149, 0};
  EXPECT_EQ(error_of(s).rfind("--start: -149,0: expected", 0), 0u) << error_of(s);
  s = {};
  s.lane = 5;  // narrower than the robot
  EXPECT_EQ(error_of(s),
            "--lane: 5: expected 0 (no lane) or a width in [2 x robot-radius, the "
            "room's shorter side] = [20, 300] units");
  s.lane = -1;
  EXPECT_EQ(error_of(s).rfind("--lane: -1: expected", 0), 0u) << error_of(s);
  s.lane = 301;
  EXPECT_EQ(error_of(s).rfind("--lane: 301: expected", 0), 0u) << error_of(s);
  s = {};
  s.cubes = 40;  // cubes of 50 to 60: far more than a 300 x 300 room holds
  s.cube_size = {50, 60};
  EXPECT_NE(error_of(s).find("the room is too full"), std::string::npos) << error_of(s);
}

TEST(SceneGenerator, ALaneKeepsEveryWallAndCubeOutOfItsBand) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    pp::ClutterSettings s;
    s.cubes = 150;
    s.walls = 4;
    s.lane = 30;
    s.seed = seed;
    s.start = {-100, 130};  // a segment that is not a diagonal: any yaw of the band
    s.goal = {125, -40};
    const pp::Scene scene = pp::parse_scene(pp::generate_clutter(s), "gen.yaml");
    ASSERT_EQ(scene.bodies.size(), static_cast<std::size_t>(4 + 4 + 150));
    const Eigen::Vector2d a(s.start[0], s.start[1]), b(s.goal[0], s.goal[1]);
    const auto to_segment = [&](const Eigen::Vector2d& p) {
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      return (p - (a + t * (b - a))).norm();
    };
    for (std::size_t i = 4; i < scene.bodies.size(); ++i) {  // the room's walls are outside
      const pp::BodySpec& body = scene.bodies[i];
      // A convex footprint clear of the segment is nearest to it at one of its corners or at
      // one of the segment's ends; points along the segment catch a footprint it crosses.
      double nearest = std::min(pp::footprint_distance(body, a), pp::footprint_distance(body, b));
      for (const Eigen::Vector2d& corner : pp::world_footprint(body))
        nearest = std::min(nearest, to_segment(corner));
      for (int k = 0; k <= 1000; ++k)
        nearest = std::min(nearest, pp::footprint_distance(body, a + (b - a) * (k / 1000.0)));
      EXPECT_GE(nearest, s.lane / 2) << "seed " << seed << ": " << body.name;
    }
    EXPECT_TRUE(pp::find_free_path(scene).exists) << "seed " << seed;
  }
}

TEST(SceneGenerator, NoLaneIsTheSceneAsBeforeTheLaneExisted) {
  pp::ClutterSettings s;
  s.cubes = 50;
  s.lane = 0;  // the default, said again
  pp::ClutterSettings defaults;
  defaults.cubes = 50;
  EXPECT_EQ(pp::generate_clutter(s), pp::generate_clutter(defaults));
  EXPECT_EQ(pp::clutter_command(s).find("--lane"), std::string::npos);
  s.lane = 30;
  const std::string text = pp::generate_clutter(s);
  EXPECT_NE(first_line(text).find(" --gap 1 --lane 30 --seed 1"), std::string::npos);
  EXPECT_NE(text.find(", a lane 30 wide kept clear from start to goal, seed 1"), std::string::npos);
}

// bench/scenes/clutter holds the family clutter-N, bench/scenes/lane the family lane-N (the
// same with --lane 30): each file is what its first line makes.
TEST(SceneGenerator, TheCommittedFamiliesAreWhatTheGeneratorMakes) {
  for (const auto& [family, lane] : {std::pair{"clutter", 0.0}, std::pair{"lane", 30.0}})
    for (int n : {10, 20, 50, 100, 200}) {
      pp::ClutterSettings s;
      s.name = std::string(family) + "-" + std::to_string(n);
      s.cubes = n;
      s.lane = lane;
      const std::string path = kScenes + "/" + family + "/" + s.name + ".yaml";
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      const std::string committed = read_file(path), made = pp::generate_clutter(s);
      if (committed == made) continue;
      std::istringstream in_file(committed), in_made(made);  // name the first line that differs
      std::string la, lb;
      int line = 1;
      while (std::getline(in_file, la) && std::getline(in_made, lb) && la == lb) ++line;
      ADD_FAILURE() << path << ":" << line << " differs from what its first line makes:\n  " << la
                    << "\n  " << lb;
    }
}

// The lane family is the same task at every N: a free path with nothing moved, every time.
TEST(SceneGenerator, EveryLaneSceneHasAFreePath) {
  for (int n : {10, 20, 50, 100, 200}) {
    const pp::Scene scene = pp::load_scene(kScenes + "/lane/lane-" + std::to_string(n) + ".yaml");
    EXPECT_TRUE(pp::find_free_path(scene).exists) << "lane-" << n;
  }
}
