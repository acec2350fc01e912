// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP's discrete layer, part 1: the workspace decomposition. A grid_columns x grid_rows grid
// of regions over the first two axes of problem.coverage_projection() (the robot's x, y), each
// region split again into coverage_cells x coverage_cells coverage cells (the paper's coverage
// estimate counts the cells a region's tree nodes fall in). Regions are numbered row by row,
// region = row * grid_columns + column. Two regions are adjacent when they share a side or a
// corner (the 8-neighbourhood, as OMPL's GridDecomposition).
//
// The decomposition also estimates each region's free volume, once, when it is built: the share
// of free_volume_samples validity checks in the region that pass (see estimate_free_volume()).
// It is immutable afterwards, so one decomposition can serve several planners on one problem.
//
// Free volume is estimated once per problem, not once per run: when the problem names its
// environment (Problem::environment_key != 0), the estimate is kept in a small process-wide,
// thread-safe cache, keyed by everything it depends on (the environment key, the start state the
// samples are written into, the plane and its coordinates, grid_columns, grid_rows and
// free_volume_samples), and a later decomposition of the same problem, e.g. the next run of a
// benchmark on a fresh system, copies it instead of spending the validity checks again. The
// estimate is deterministic, so a copy and a fresh estimate are the same numbers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "physplan/problem.hpp"
#include "physplan/projection.hpp"
#include "physplan/types.hpp"

namespace physplan::syclop {

struct DecompositionSettings {
  int grid_columns = 10;         // regions along the projection's first axis, in [1, 1000]
  int grid_rows = 10;            // regions along its second axis, in [1, 1000]
  int coverage_cells = 12;       // coverage cells along each axis of a region, in [1, 64]
                                 // (OMPL: a 128-cell grid over the space, 12.8 a region at 10x10)
  int free_volume_samples = 64;  // validity checks per region for its free volume, in [1, 100000]

  // Throws std::invalid_argument naming the field ("SyclopSettings.decomposition.grid_columns").
  void validate() const;
};

// Where a state lies: its region, and its coverage cell inside that region.
struct Location {
  Index region = kNoIndex;
  int cell = 0;  // 0 .. coverage_cells^2 - 1
};

// A point of the decomposed plane (the projection's first two axes).
using Point = std::array<Real, 2>;

class Decomposition {
 public:
  // Builds the grid and estimates every region's free volume (validity checks through
  // problem.propagator). Throws if the projection has fewer than two axes. The decomposition
  // keeps using the problem's projection, so the system that owns it must outlive it.
  Decomposition(const Problem& problem, const DecompositionSettings& settings = {});

  const DecompositionSettings& settings() const { return settings_; }
  const Projection& projection() const { return *projection_; }
  Point low() const { return low_; }  // the grid's lower corner in the plane
  Point high() const { return high_; }
  Index region_count() const {
    return static_cast<Index>(settings_.grid_columns * settings_.grid_rows);
  }
  int cells_per_region() const { return settings_.coverage_cells * settings_.coverage_cells; }

  // Locating: a state, or a point of the plane, to its region (points outside the grid go to the
  // nearest border region).
  Location locate(StateView x) const;
  Location locate(const Point& p) const;
  Point project(StateView x) const;
  Index column(Index region) const { return region % settings_.grid_columns; }
  Index row(Index region) const { return region / settings_.grid_columns; }
  Point region_low(Index region) const;   // the region's lower corner
  Point region_high(Index region) const;  // its upper corner

  // Adjacency as flat arrays: the edges leaving `region` are first_edge(region) ..
  // first_edge(region + 1) - 1, edge e leads to edge_target(e). Edges are directed (the lead's
  // estimates differ by direction); every adjacency appears once each way.
  Index edge_count() const { return static_cast<Index>(edge_target_.size()); }
  Index first_edge(Index region) const { return first_edge_[region]; }
  Index edge_source(Index edge) const { return edge_source_[edge]; }
  Index edge_target(Index edge) const { return edge_target_[edge]; }
  std::span<const Index> neighbours(Index region) const {
    return {edge_target_.data() + first_edge_[region],
            static_cast<std::size_t>(first_edge_[region + 1] - first_edge_[region])};
  }
  // The edge from `from` to `to`, or kNoIndex if they are not adjacent.
  Index find_edge(Index from, Index to) const;
  bool adjacent(Index a, Index b) const { return find_edge(a, b) != kNoIndex; }

  // Free volume, as the free share of the region's volume, in (0, 1]. (Every region has the same
  // volume, so the share orders regions and weighs the lead exactly as the volume would.)
  Real free_volume(Index region) const { return free_volume_[region]; }
  // Whether free volume was measured (false: the projection is not a CoordinateProjection, so no
  // state can be built from a point, and every region counts as entirely free).
  bool free_volume_estimated() const { return free_volume_estimated_; }
  // Whether the estimate was copied from the process-wide cache rather than measured here.
  bool free_volume_reused() const { return free_volume_reused_; }
  // How many validity checks this decomposition spent (region_count() * free_volume_samples, or
  // 0 when the estimate was reused or not made).
  std::int64_t free_volume_checks() const { return free_volume_checks_; }

  // Bridges between the plane and states / metric keys, available when the projection and the
  // state space's metric pick coordinates of the state (CoordinateProjection):
  //   - write_point(p, x): overwrite the state coordinates that project to p;
  //   - write_point_to_metric(p, key): overwrite the metric-key axes of those coordinates;
  //   - point_from_metric(key, p): read p back from a metric key (e.g. a goal sample).
  bool can_write_states() const { return coordinates_ != nullptr; }
  bool can_use_metric_keys() const { return metric_axis_[0] >= 0 && metric_axis_[1] >= 0; }
  void write_point(const Point& p, MutableStateView x) const;
  void write_point_to_metric(const Point& p, MutableStateView key) const;
  Point point_from_metric(StateView key) const;

 private:
  void build_adjacency();
  void estimate_free_volume(const Problem& problem);

  DecompositionSettings settings_;
  const Projection* projection_;
  const CoordinateProjection* coordinates_;     // projection_ if it picks coordinates, else null
  std::array<int, 2> metric_axis_{-1, -1};      // metric-key axis of each plane axis, or -1
  std::array<Real, 2> metric_scale_{1.0, 1.0};  // metric weight / projection weight
  Point low_{}, high_{}, size_{}, region_size_{}, cell_size_{};
  std::vector<Index> first_edge_, edge_source_, edge_target_;
  std::vector<Real> free_volume_;
  bool free_volume_estimated_ = false;
  bool free_volume_reused_ = false;
  std::int64_t free_volume_checks_ = 0;
};

// The process-wide free-volume cache (see above): what it has done since the process started
// or since clear_free_volume_cache(). It keeps at most kFreeVolumeCacheEntries estimates, the
// oldest going first.
inline constexpr std::size_t kFreeVolumeCacheEntries = 64;
struct FreeVolumeCacheStats {
  std::int64_t estimates = 0;  // decompositions that measured free volume for a named problem
  std::int64_t reuses = 0;     // decompositions that copied an estimate instead
  std::size_t entries = 0;     // estimates held now
};
FreeVolumeCacheStats free_volume_cache_stats();
void clear_free_volume_cache();  // forgets the estimates and zeroes the counts

}  // namespace physplan::syclop
