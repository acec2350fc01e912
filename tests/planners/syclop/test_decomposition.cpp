// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP's decomposition: regions, adjacency, free volume.
#include <gtest/gtest.h>

#include <cmath>

#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/systems/point_mass.hpp"
#include "syclop_test_support.hpp"

namespace physplan::syclop {
namespace {

using point_mass::PointMassSystem;

// A wall region of the narrow passage: column 4 or 5 (the wall is x in [4.8, 5.2]).
bool touches_wall(const Decomposition& d, Index r) { return d.column(r) == 4 || d.column(r) == 5; }

TEST(SyclopDecomposition, NumbersRegionsRowByRowAndLinksTheEightNeighbours) {
  PointMassSystem system(point_mass::open_field());
  const Decomposition d(system.problem());
  EXPECT_EQ(d.region_count(), 100);
  EXPECT_EQ(region_at(d, 1.5, 0.5), 1);
  EXPECT_EQ(region_at(d, 0.5, 1.5), 10);
  EXPECT_EQ(region_at(d, 10.0, 10.0), 99);            // the upper bound belongs to the last region
  EXPECT_EQ(d.first_edge(1) - d.first_edge(0), 3);    // a corner
  EXPECT_EQ(d.first_edge(6) - d.first_edge(5), 5);    // a side
  EXPECT_EQ(d.first_edge(56) - d.first_edge(55), 8);  // inside
  for (Index e = 0; e < d.edge_count(); ++e)
    EXPECT_NE(d.find_edge(d.edge_target(e), d.edge_source(e)), kNoIndex) << "edge " << e;
  EXPECT_FALSE(d.adjacent(0, 2));
  const Location where = d.locate(Point{0.99, 0.01});
  EXPECT_EQ(where.region, 0);
  EXPECT_EQ(where.cell, d.settings().coverage_cells - 1);  // last column, first row of cells
}

TEST(SyclopDecomposition, FreeVolumeIsLowerWhereTheNarrowPassageWallIs) {
  PointMassSystem system(point_mass::narrow_passage());
  const Decomposition d(system.problem());
  EXPECT_EQ(d.free_volume_checks(), 100 * d.settings().free_volume_samples);
  for (Index r = 0; r < d.region_count(); ++r) {
    if (touches_wall(d, r)) {
      // The wall covers 0.2 m of the region's 1 m width (less in the two gap rows).
      EXPECT_LT(d.free_volume(r), 0.95) << "region " << r;
      EXPECT_NEAR(d.free_volume(r), 0.8, 0.1) << "region " << r;
    } else {
      EXPECT_EQ(d.free_volume(r), 1.0) << "region " << r;
    }
  }
}

TEST(SyclopDecomposition, RegionsInsideAnObstacleKeepHalfASampleOfFreeVolume) {
  PointMassSystem system(point_mass::open_field());  // the box x in [3, 4], y in [2, 7]
  const Decomposition d(system.problem());
  EXPECT_EQ(d.free_volume(region_at(d, 3.5, 4.5)), 0.5 / d.settings().free_volume_samples);
}

TEST(SyclopDecomposition, RejectsAFreeVolumeOfAnotherGridAndAProjectionItCannotDecompose) {
  PointMassSystem system(point_mass::narrow_passage());
  const FreeVolume known = measure_free_volume(system.problem());
  EXPECT_EQ(known.share.size(), 100u);
  const Decomposition copied(system.problem(), {}, &known);
  EXPECT_EQ(copied.free_volume_checks(), 0);
  EXPECT_EQ(copied.free_volumes().share, known.share);
  EXPECT_THROW(Decomposition(system.problem(), {.grid_rows = 5}, &known), std::invalid_argument);
  EXPECT_NO_THROW(Decomposition(system.problem(), {.coverage_cells = 4}, &known))
      << "coverage cells do not enter the free volume";

  // A projection of the user's that is not a CoordinateProjection: SyCLoP cannot write its
  // points into states (free volume) nor metric keys (SyCLoP-RRT's samples), so it refuses it.
  struct Polar final : Projection {
    int dimension() const override { return 2; }
    void project(StateView x, MutableStateView out) const override {
      out[0] = std::hypot(x[0], x[1]);
      out[1] = std::atan2(x[1], x[0]);
    }
    Real low(int) const override { return 0.0; }
    Real high(int) const override { return 15.0; }
  } polar;
  Problem problem = system.problem();
  problem.projection = &polar;
  EXPECT_THROW(Decomposition::plane_of(problem), std::invalid_argument);
  EXPECT_THROW(Decomposition{problem}, std::invalid_argument);
}

}  // namespace
}  // namespace physplan::syclop
