// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/indexed_heap.hpp"
#include "physplan/rng.hpp"
#include "physplan/settings.hpp"
#include "physplan/tree.hpp"

namespace physplan {
namespace {

TEST(Tree, PathToFollowsParentsFromTheRoot) {
  Tree tree(2, 1);
  tree.add_root(std::vector<Real>{0, 0});
  const Index a = tree.add(0, std::vector<Real>{1, 0}, std::vector<Real>{0.5}, 3);
  tree.add(0, std::vector<Real>{0, 1}, std::vector<Real>{-0.5}, 2);  // a sibling branch
  const Index c = tree.add(a, std::vector<Real>{2, 0}, std::vector<Real>{0.25}, 4);

  const ControlPath path = tree.path_to(c, 0.1);
  ASSERT_EQ(path.segment_count(), 2);
  EXPECT_EQ(path.states, (std::vector<Real>{0, 0, 1, 0, 2, 0}));
  EXPECT_EQ(path.controls, (std::vector<Real>{0.5, 0.25}));
  EXPECT_EQ(path.steps, (std::vector<int>{3, 4}));
  EXPECT_DOUBLE_EQ(path.duration(), 0.7);
  EXPECT_EQ(tree.depth(c), 2);
  EXPECT_EQ(tree.parent(a), 0);
}

TEST(Tree, PathToTheRootIsEmptyAndRootIsUnique) {
  Tree tree(3, 2);
  tree.add_root(std::vector<Real>{1, 2, 3});
  const ControlPath path = tree.path_to(0, 0.1);
  EXPECT_TRUE(path.empty());
  EXPECT_EQ(path.final_state()[2], 3.0);
  EXPECT_THROW(tree.add_root(std::vector<Real>{1, 2, 3}), std::invalid_argument);
  tree.clear();
  EXPECT_EQ(tree.size(), 0);
}

TEST(Tree, StoresStatesContiguously) {
  Tree tree(70, 2);
  std::vector<Real> x(70, 1.0);
  tree.add_root(x);
  for (int i = 1; i < 100; ++i) tree.add(i - 1, x, std::vector<Real>{0, 0}, 1);
  EXPECT_EQ(tree.state(1).data(), tree.state(0).data() + 70);
  EXPECT_LE(tree.bytes_per_node(), 70 * sizeof(Real) + 64);
}

// A pruning planner removes leaves; their slots are reused, newest removal first, and a path
// through the reused slot is the new node's.
TEST(Tree, RemovedSlotsAreReusedAndCounted) {
  Tree tree(2, 1);
  const std::vector<Real> u{0.5};
  tree.add_root(std::vector<Real>{0.0, 0.0});
  const Index a = tree.add(0, std::vector<Real>{1.0, 0.0}, u, 3);
  const Index b = tree.add(a, std::vector<Real>{2.0, 0.0}, u, 4);
  const Index c = tree.add(a, std::vector<Real>{1.0, 1.0}, u, 5);
  tree.remove(b);
  tree.remove(c);
  EXPECT_TRUE(tree.removed(b));
  EXPECT_FALSE(tree.removed(0));
  EXPECT_FALSE(tree.removed(a));
  EXPECT_EQ(tree.size(), 4);
  EXPECT_EQ(tree.node_count(), 2);
  EXPECT_THROW(tree.remove(b), std::invalid_argument);
  EXPECT_THROW(tree.remove(0), std::invalid_argument);
  const Index d = tree.add(0, std::vector<Real>{0.0, 3.0}, u, 6);
  EXPECT_EQ(d, c);  // the last removed slot first
  EXPECT_EQ(tree.node_count(), 3);
  const ControlPath path = tree.path_to(d, 0.1);
  EXPECT_EQ(path.steps, std::vector<int>{6});
  EXPECT_EQ(path.states, (std::vector<Real>{0.0, 0.0, 0.0, 3.0}));
  EXPECT_EQ(tree.add(d, std::vector<Real>{0.0, 4.0}, u, 7), b);
  EXPECT_EQ(tree.add(d, std::vector<Real>{0.0, 5.0}, u, 8), 4);  // no free slot left: appended
  tree.clear();
  EXPECT_EQ(tree.node_count(), 0);
}

TEST(Grid, LocatesPointsInCellsIncludingNegativeOnes) {
  Grid grid({1.0, 2.0});
  const CellCoord c = grid.locate(std::vector<Real>{-0.5, 3.9});
  EXPECT_EQ(c[0], -1);
  EXPECT_EQ(c[1], 1);
}

TEST(Grid, CountsNeighboursAndTellsInteriorFromExterior) {
  Grid grid({1.0, 1.0});
  const Index centre = grid.add({0, 0});
  EXPECT_FALSE(grid.is_interior(centre));
  grid.add({1, 0});
  grid.add({-1, 0});
  grid.add({0, 1});
  EXPECT_EQ(grid.neighbour_count(centre), 3);
  EXPECT_FALSE(grid.is_interior(centre));
  grid.add({0, -1});
  EXPECT_TRUE(grid.is_interior(centre));
  EXPECT_EQ(grid.neighbour_count(grid.find({1, 0})), 1);
  EXPECT_EQ(grid.add({0, 0}), centre);  // adding again finds the cell
  std::vector<Index> n;
  grid.neighbours(centre, n);
  EXPECT_EQ(n.size(), 4u);
  EXPECT_EQ(grid.find({5, 5}), kNoIndex);
}

TEST(Grid, RejectsBadCellSizes) {
  EXPECT_THROW(Grid({}), std::invalid_argument);
  EXPECT_THROW(Grid({1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(Grid({1, 1, 1, 1, 1}), std::invalid_argument);
}

TEST(Grid, CellSizesSplitEachAxisOfTheProjection) {
  const CoordinateProjection xy({0, 1}, {1.0, 1.0}, {0.0, -2.0}, {10.0, 2.0});
  EXPECT_EQ(grid_cell_sizes(xy, 20, "Est"), (std::vector<Real>{0.5, 0.2}));
  struct Flat final : Projection {  // a projection of the user's, with an empty second axis
    int dimension() const override { return 2; }
    void project(StateView, MutableStateView) const override {}
    Real low(int) const override { return 1.0; }
    Real high(int axis) const override { return axis == 0 ? 2.0 : 1.0; }
  } flat;
  try {
    grid_cell_sizes(flat, 20, "Kpiece");
    ADD_FAILURE() << "accepted an axis without extent";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Kpiece: the coverage projection's axis 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(IndexedHeap, PopsInKeyOrderAfterUpdatesAndRemovals) {
  for (const auto order : {IndexedHeap::Order::kSmallestFirst, IndexedHeap::Order::kLargestFirst}) {
    std::vector<Real> keys;
    IndexedHeap heap(keys, order);
    Rng rng(5);
    for (Index i = 0; i < 200; ++i) {
      keys.push_back(rng.uniform01());
      heap.push(i);
    }
    for (Index i = 0; i < 200; i += 3) {  // re-ranked in place, up or down
      keys[i] = rng.uniform01();
      heap.update(i);
    }
    for (Index i = 1; i < 200; i += 7) heap.remove(i);
    std::vector<Real> popped;
    while (!heap.empty()) {
      const Index top = heap.top();
      EXPECT_TRUE(heap.contains(top));
      popped.push_back(keys[top]);
      heap.remove(top);
      EXPECT_FALSE(heap.contains(top));
    }
    EXPECT_EQ(popped.size(), 200u - 29u);
    if (order == IndexedHeap::Order::kSmallestFirst) {
      EXPECT_TRUE(std::is_sorted(popped.begin(), popped.end()));
    } else {
      EXPECT_TRUE(std::is_sorted(popped.rbegin(), popped.rend()));
    }
    heap.push(3);
    heap.clear();
    EXPECT_TRUE(heap.empty());
    EXPECT_FALSE(heap.contains(3));
  }
}

TEST(Settings, RangeChecksNameTheFieldTheValueAndTheRange) {
  const auto message = [](auto check) -> std::string {
    try {
      check();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message([] { check_range("S.p", 1.5, 0.0, 1.0); }),
            "S.p = 1.500000: expected a value in [0, 1]");
  EXPECT_EQ(message([] { check_range("S.f", 0.0, 0.0, 1.0, true); }),
            "S.f = 0.000000: expected a value in (0, 1]");
  EXPECT_EQ(message([] { check_range("S.n", 0, 1, 100000); }),
            "S.n = 0: expected a value in [1, 100000]");
  EXPECT_EQ(message([] { check_range<std::int64_t>("S.r", -1, 0, 9, false, " (0: never)"); }),
            "S.r = -1: expected a value in [0, 9] (0: never)");
  EXPECT_EQ(message([] { check_at_least("S.k", 0, 1); }), "S.k = 0: expected >= 1");
  EXPECT_EQ(message([] { check_range("S.p", 1.0, 0.0, 1.0); }), "");
  EXPECT_EQ(message([] { check_range("S.f", 1e-9, 0.0, 1.0, true); }), "");
}

}  // namespace
}  // namespace physplan
