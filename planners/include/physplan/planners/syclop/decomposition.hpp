// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// SyCLoP's discrete layer, part 1: the decomposition. A grid of regions over the robot's (x, y),
/// the first two axes of problem.coverage_projection(), each split again into coverage cells (the
/// paper's coverage estimate counts those holding tree nodes). Region = row * grid_columns +
/// column; regions sharing a side or a corner are adjacent (as OMPL's GridDecomposition). A
/// region's free volume is the share of its validity checks that pass, measured once.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "physplan/problem.hpp"

namespace physplan::syclop {

/// The grid of regions and how each region's free volume is measured, with their defaults.
struct DecompositionSettings {
  int grid_columns = 10;         ///< regions along the projection's first axis, in [1, 1000]
  int grid_rows = 10;            ///< regions along its second axis, in [1, 1000]
  int coverage_cells = 12;       ///< per region axis, in [1, 64] (OMPL: 128 over the whole space)
  int free_volume_samples = 64;  ///< validity checks per region for its free volume, in [1, 100000]
  void validate() const;         ///< throws naming the field, e.g. "...decomposition.grid_rows"
};

/// Where a state lies: its region, and its coverage cell (0 .. coverage_cells^2 - 1) in it.
struct Location {
  Index region = kNoIndex;  ///< the region
  int cell = 0;             ///< the coverage cell in it
};
using Point = std::array<Real, 2>;  ///< a point of the decomposed plane

/// Every region's free volume, as measured for one problem on one grid: what whoever runs many
/// planners on one problem (the benchmark) measures once and hands to each (registry.hpp).
struct FreeVolume {
  ///@{
  int grid_columns = 0, grid_rows = 0, samples = 0;  ///< the grid and checks it was measured with
  Point low{}, high{};                               ///< the plane it covers
  ///@}
  std::vector<Real> share;  ///< per region: the free share, in (0, 1]
};

/// SyCLoP's grid of regions over the plane: locating, adjacency and free volume.
class Decomposition {
 public:
  /// Builds the grid and measures each region's free volume through problem.propagator, or
  /// copies `known`, measured for this problem on the same grid (else std::invalid_argument).
  /// Keeps the problem's projection: the system that owns it must outlive the decomposition.
  Decomposition(const Problem& problem, const DecompositionSettings& settings = {},
                const FreeVolume* known = nullptr);
  /// The projection decomposed; throws unless it picks 2 to 4 state coordinates (a
  /// CoordinateProjection), the first two also in the state space's metric.
  static const CoordinateProjection& plane_of(const Problem& problem);

  /// The settings, the number of regions and coverage cells per region.
  ///@{
  const DecompositionSettings& settings() const { return settings_; }
  Index region_count() const { return settings_.grid_columns * settings_.grid_rows; }
  int cells_per_region() const { return settings_.coverage_cells * settings_.coverage_cells; }
  ///@}

  /// A state, or a point, to its region (outside the grid: the nearest border region).
  ///@{
  Location locate(StateView x) const {
    return locate(
        Point{plane_.weight(0) * x[plane_.coords()[0]], plane_.weight(1) * x[plane_.coords()[1]]});
  }
  Location locate(const Point& p) const;
  ///@}
  /// A region's column and row, and its lower and upper corners in the plane.
  ///@{
  Index column(Index region) const { return region % settings_.grid_columns; }
  Index row(Index region) const { return region / settings_.grid_columns; }
  Point region_low(Index region) const {
    return {low_[0] + column(region) * region_size_[0], low_[1] + row(region) * region_size_[1]};
  }
  Point region_high(Index region) const {
    const Point lo = region_low(region);
    return {lo[0] + region_size_[0], lo[1] + region_size_[1]};
  }
  ///@}

  /// Adjacency, directed (the lead's estimates differ by direction; every adjacency appears once
  /// each way): the edges, those leaving a region (first_edge(region) up to, not including,
  /// first_edge(region + 1)), their ends, the edge from one region to another (kNoIndex if they
  /// are not adjacent).
  ///@{
  Index edge_count() const { return static_cast<Index>(edge_target_.size()); }
  Index first_edge(Index region) const { return first_edge_[region]; }
  Index edge_source(Index edge) const { return edge_source_[edge]; }
  Index edge_target(Index edge) const { return edge_target_[edge]; }
  Index find_edge(Index from, Index to) const {
    for (Index e = first_edge_[from]; e < first_edge_[from + 1]; ++e)
      if (edge_target_[e] == to) return e;
    return kNoIndex;
  }
  bool adjacent(Index a, Index b) const { return find_edge(a, b) != kNoIndex; }
  ///@}

  /// The free share of a region's volume (regions all have the same volume, so the share weighs
  /// them as the volume would), and the validity checks spent on it here (0 if given).
  ///@{
  Real free_volume(Index region) const { return free_volume_.share[region]; }
  const FreeVolume& free_volumes() const { return free_volume_; }
  std::int64_t free_volume_checks() const { return free_volume_checks_; }
  ///@}

  /// Between the plane and metric keys (a random state in a region, a goal sample's region).
  ///@{
  void write_to_metric(const Point& p, MutableStateView key) const {
    for (int a = 0; a < 2; ++a) key[metric_axis_[a]] = metric_scale_[a] * p[a];
  }
  Point from_metric(StateView key) const {
    return {key[metric_axis_[0]] / metric_scale_[0], key[metric_axis_[1]] / metric_scale_[1]};
  }
  ///@}

 private:
  void build_adjacency();
  void measure(const Problem& problem);

  DecompositionSettings settings_;
  const CoordinateProjection& plane_;
  std::array<int, 2> metric_axis_{};            ///< metric-key axis of each plane axis
  std::array<Real, 2> metric_scale_{1.0, 1.0};  ///< metric weight / projection weight
  Point low_{}, high_{}, region_size_{}, cell_size_{};
  std::vector<Index> first_edge_, edge_source_, edge_target_;
  FreeVolume free_volume_;
  std::int64_t free_volume_checks_ = 0;
};

/// The free volume a decomposition of `problem` measures (the checks go through
/// problem.propagator: measure on a system of its own to keep a run's counters clean).
FreeVolume measure_free_volume(const Problem& problem, const DecompositionSettings& settings = {});

}  // namespace physplan::syclop
