// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP's low levels: which node RRT and EST expand from the region the high level chose.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "physplan/planners/syclop/low_level.hpp"
#include "physplan/systems/point_mass.hpp"

namespace physplan::syclop {
namespace {

using point_mass::PointMassSystem;

// A low level on the open field, no goal bias, over a tree the test fills by hand.
struct HandFilledTree {
  explicit HandFilledTree(LowLevelKind kind)
      : system(point_mass::open_field()),
        problem(system.problem()),
        decomposition(problem),
        tree(4, 2, decomposition.region_count()),
        low_level(make(kind, 0.0)) {}
  std::unique_ptr<LowLevel> make(LowLevelKind kind, Real goal_bias) {
    return make_low_level(kind, {problem, decomposition, tree, rng, goal_bias});
  }
  // A node at rest at (x, y), a child of the root (or the root itself).
  Index add(Real x, Real y) {
    const std::vector<Real> state{x, y, 0.0, 0.0}, u{0.0, 0.0};
    const Index parent = tree.tree.size() == 0 ? kNoIndex : 0;
    const Index node =
        tree.add(parent, state, u, 1, decomposition.locate(state), problem.goal->distance(state));
    low_level->node_added(node);
    return node;
  }
  PointMassSystem system;
  Problem problem;
  Decomposition decomposition;
  RegionTree tree;
  Rng rng{11};
  std::unique_ptr<LowLevel> low_level;
};

TEST(SyclopLowLevel, RrtExpandsTheNodeNearestARandomStateInTheRegion) {
  HandFilledTree t(LowLevelKind::kRrt);
  const Index south_west = t.add(0.5, 0.5), north_east = t.add(9.5, 9.5);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(t.low_level->select_node(0), south_west);
    EXPECT_EQ(t.low_level->select_node(99), north_east);
  }
  // Regions without nodes lead to the nearest node anywhere in the tree.
  EXPECT_EQ(t.low_level->select_node(2), south_west);
  t.low_level->clear();
  t.tree.clear();
  EXPECT_EQ(t.add(9.5, 9.5), 0);
  EXPECT_EQ(t.low_level->select_node(0), 0) << "cleared: only the new root is left";
}

TEST(SyclopLowLevel, EstSelectsNodesInSparseCellsMoreOften) {
  HandFilledTree t(LowLevelKind::kEst);
  // Region 0 gets 20 nodes crowded into one coverage cell and one node alone in another (the
  // root has a third cell to itself).
  t.add(0.5, 0.5);
  for (int i = 0; i < 20; ++i) t.add(0.01 + 0.001 * i, 0.02);
  const Index alone = t.add(0.95, 0.95);
  ASSERT_EQ(t.tree.region_size(0), 22);

  constexpr int kSelections = 6000;
  int picked_alone = 0, picked_crowded = 0;
  for (int i = 0; i < kSelections; ++i) {
    const Index node = t.low_level->select_node(0);
    picked_alone += node == alone;
    picked_crowded += node >= 1 && node <= 20;
  }
  // Each occupied cell is picked a third of the time: the lone node gets a third of the
  // selections, each crowded node a sixtieth (a uniform pick would give every node 1/22).
  EXPECT_NEAR(static_cast<Real>(picked_alone) / kSelections, 1.0 / 3.0, 0.03);
  EXPECT_NEAR(static_cast<Real>(picked_crowded) / kSelections, 1.0 / 3.0, 0.03);
}

TEST(SyclopLowLevel, EstsGoalBiasExpandsTheRegionsNodeNearestTheGoal) {
  HandFilledTree t(LowLevelKind::kEst);
  t.add(0.5, 0.5);
  const Index nearest = t.add(0.9, 0.9);  // the open field's goal is up and to the right
  t.add(0.2, 0.8);
  t.low_level = t.make(LowLevelKind::kEst, 1.0);
  for (Index node = 0; node < t.tree.tree.size(); ++node) t.low_level->node_added(node);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(t.low_level->select_node(0), nearest);
}

}  // namespace
}  // namespace physplan::syclop
