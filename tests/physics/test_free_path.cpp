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
  if (i >= 0) scene.bodies.erase(scene.bodies.begin() + i);
  return scene;
}

// One proof: a paper scene, perhaps with one body taken away, and whether a free path exists.
struct Proof {
  const char* name;     // the test's name
  const char* scene;    // bench/scenes/<scene>.yaml
  const char* removed;  // the body taken away first, or "" for none
  bool exists;
};

const Proof kProofs[] = {
    {"SceneAHasAFreePath", "paper_a", "", true},
    {"SceneBHasNoFreePath", "paper_b", "", false},
    {"SceneBHasAFreePathWithoutTheDoor", "paper_b", "door", true},
    // Why east_plug is in paper_b.yaml: the recovered geometry leaves a gap at the east wall.
    {"SceneBWithoutTheAddedWallWouldHaveAFreePath", "paper_b", "east_plug", true},
    {"SceneCHasNoFreePath", "paper_c", "", false},
    {"SceneCHasAFreePathWithoutTheGoalCube", "paper_c", "goal_cube", true},
};

class FreePath : public testing::TestWithParam<Proof> {};

TEST_P(FreePath, AtBothResolutions) {
  const Proof& proof = GetParam();
  pp::Scene s = pp::load_scene(kScenes + "/" + proof.scene + ".yaml");
  if (*proof.removed != '\0') s = without(s, proof.removed);
  for (double cell : kCells) {
    const pp::FreePathResult r = pp::find_free_path(s, cell);
    EXPECT_TRUE(r.start_free) << "cell " << cell;
    EXPECT_EQ(r.exists, proof.exists) << "cell " << cell;
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, FreePath, testing::ValuesIn(kProofs),
                         [](const testing::TestParamInfo<Proof>& p) { return p.param.name; });

}  // namespace
