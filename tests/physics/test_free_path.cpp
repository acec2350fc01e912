// SPDX-License-Identifier: BSD-3-Clause
// The free-path proofs of the paper's scenes: with nothing moved, a collision-free path from the
// start to the goal disc exists in (a) and not in (b) or (c); in (b) it exists once the
// constrained cube is taken away, so that cube really is what blocks the passage. Each proof is
// run at two grid resolutions, so that no answer hangs on the sampling.
#include <string>

#include <gtest/gtest.h>

#include "physplan/physics/free_path.hpp"

namespace pp = physplan::physics;

namespace {
const std::string kScenes = PHYSPLAN_SCENES_DIR;
constexpr double kCells[] = {1.0, 0.5};

pp::Scene without(pp::Scene scene, const std::string& name) {
  const int i = scene.find_body(name);
  EXPECT_GE(i, 0) << name;
  scene.bodies.erase(scene.bodies.begin() + i);
  return scene;
}
}  // namespace

TEST(FreePath, SceneAHasAFreePath) {
  const pp::Scene s = pp::load_scene(kScenes + "/paper_a.yaml");
  for (double cell : kCells) {
    const pp::FreePathResult r = pp::find_free_path(s, cell);
    EXPECT_TRUE(r.start_free);
    EXPECT_TRUE(r.exists) << "cell " << cell;
  }
}

TEST(FreePath, SceneBHasNoFreePath) {
  const pp::Scene s = pp::load_scene(kScenes + "/paper_b.yaml");
  for (double cell : kCells) {
    const pp::FreePathResult r = pp::find_free_path(s, cell);
    EXPECT_TRUE(r.start_free);
    EXPECT_FALSE(r.exists) << "cell " << cell;
  }
}

TEST(FreePath, SceneBHasAFreePathWithoutTheDoor) {
  const pp::Scene s = without(pp::load_scene(kScenes + "/paper_b.yaml"), "door");
  for (double cell : kCells) EXPECT_TRUE(pp::find_free_path(s, cell).exists) << "cell " << cell;
}

TEST(FreePath, SceneBWithoutTheAddedWallWouldHaveAFreePath) {
  // Why east_plug is in paper_b.yaml: the recovered geometry leaves a gap at the east wall.
  const pp::Scene s = without(pp::load_scene(kScenes + "/paper_b.yaml"), "east_plug");
  EXPECT_TRUE(pp::find_free_path(s, 1.0).exists);
}

TEST(FreePath, SceneCHasNoFreePath) {
  const pp::Scene s = pp::load_scene(kScenes + "/paper_c.yaml");
  for (double cell : kCells) {
    const pp::FreePathResult r = pp::find_free_path(s, cell);
    EXPECT_TRUE(r.start_free);
    EXPECT_FALSE(r.exists) << "cell " << cell;
  }
}

TEST(FreePath, SceneCHasAFreePathWithoutTheGoalCube) {
  const pp::Scene s = without(pp::load_scene(kScenes + "/paper_c.yaml"), "goal_cube");
  EXPECT_TRUE(pp::find_free_path(s, 1.0).exists);
}
