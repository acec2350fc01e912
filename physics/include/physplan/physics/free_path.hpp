// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The free-path proof: does a collision-free path exist from the start to the goal disc when
/// nothing may move? A flood fill of the robot's centre over a fine grid of the floor, every body
/// treated as fixed and inflated by the robot's clearance (see robot_clearance in scene.hpp).
/// Scene (a) has such a path; (b) and (c) must not, which is what makes them push problems.
///
/// The grid is a sampling, not an exact decomposition: a gap narrower than one cell may be missed
/// or, at a corner, found. With a 1-unit cell and gaps of tens of units this is immaterial; the
/// tests run the fill at two resolutions.
#pragma once

#include <vector>

#include "physplan/physics/scene.hpp"

namespace physplan::physics {

/// What find_free_path() found, with its grid (for pictures).
struct FreePathResult {
  bool exists = false;      ///< a free path reaches a point within the goal radius
  bool start_free = false;  ///< the start itself is collision-free
  ///@{
  int columns = 0, rows = 0;  ///< grid size; cell (i, j) is centred at (x0 + i h, y0 + j h)
  ///@}
  /// The centre of cell (0, 0) and the cell size h, in length units.
  ///@{
  double x0 = 0.0, y0 = 0.0, cell = 1.0;
  ///@}
  std::vector<char> free;     ///< rows * columns: the robot's centre may be there
  std::vector<char> reached;  ///< rows * columns: reachable from the start
  int reached_count = 0;      ///< cells in `reached`
};

/// The largest grid find_free_path fills (64 MiB of flags each for `free` and `reached`).
inline constexpr long kMaxFreePathCells = 1L << 26;

/// Flood fill (4-connected) over the state bounds' (x, y) box with square cells of `cell` units.
/// Throws std::invalid_argument when the grid would exceed kMaxFreePathCells.
FreePathResult find_free_path(const Scene& scene, double cell = 1.0);
/// The cell find_free_path should use: 1 unit, or the smallest power of two above it whose grid
/// has at most `max_cells` cells.
double free_path_cell(const Scene& scene, long max_cells = 1L << 22);

}  // namespace physplan::physics
