// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A grid over a projection: the cells of EST's density estimate, KPIECE's coverage and SyCLoP's
/// decomposition. The grid only names cells (a dense Index per occupied cell) and knows their
/// neighbours; a planner keeps whatever it tracks per cell in its own flat arrays, indexed by the
/// cell's Index. Only occupied cells exist.
///
/// A cell is *interior* when all 2k axis-neighbours (k = dimension) are occupied, *exterior*
/// otherwise (Sucan & Kavraki's KPIECE uses the exterior cells to push the frontier).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "physplan/hash.hpp"
#include "physplan/projection.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// The most projected axes a grid takes (a CellCoord has this many).
inline constexpr int kMaxGridDimension = 4;
using CellCoord = std::array<std::int32_t, kMaxGridDimension>;  ///< unused axes are 0

/// Cells of a fixed size over a projection, named by a dense Index in the order they were added.
class Grid {
 public:
  /// One cell size per projected axis (1 to kMaxGridDimension axes, each > 0).
  explicit Grid(std::vector<Real> cell_sizes);

  /// Axes, and the cell size along each (in projected units).
  ///@{
  int dimension() const { return static_cast<int>(cell_sizes_.size()); }
  Real cell_size(int axis) const { return cell_sizes_[axis]; }
  ///@}
  /// The cell a projected point falls in.
  CellCoord locate(StateView projected) const;
  /// The index of an occupied cell, or kNoIndex.
  Index find(const CellCoord& coord) const;
  /// The index of the cell, creating it (and updating its neighbours' counts) if needed.
  Index add(const CellCoord& coord);
  /// Forgets every cell; the cell sizes stay.
  void clear();

  /// Occupied cells, and the coordinates of one.
  ///@{
  Index size() const { return static_cast<Index>(coords_.size()); }
  const CellCoord& coord(Index cell) const { return coords_[cell]; }
  ///@}
  /// How many of the 2k axis-neighbours are occupied.
  int neighbour_count(Index cell) const { return neighbours_[cell]; }
  /// Whether all 2k axis-neighbours of the cell are occupied.
  bool is_interior(Index cell) const { return neighbours_[cell] == 2 * dimension(); }
  /// The occupied axis-neighbours of a cell (at most 2k), appended to `out`.
  void neighbours(Index cell, std::vector<Index>& out) const;

 private:
  struct CoordHash {
    std::size_t operator()(const CellCoord& c) const {
      return static_cast<std::size_t>(fnv1a(std::span<const std::int32_t>(c)));
    }
  };
  std::vector<Real> cell_sizes_;
  std::vector<CellCoord> coords_;
  std::vector<int> neighbours_;
  std::unordered_map<CellCoord, Index, CoordHash> index_;
};

/// Cells of 1/cells_per_axis of the projection's extent on every axis: the grid EST and KPIECE
/// lay over problem.coverage_projection(). Throws, naming `planner`, if an axis has no extent.
std::vector<Real> grid_cell_sizes(const Projection& projection, int cells_per_axis,
                                  std::string_view planner);

}  // namespace physplan
