// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The scalar and view types every physplan module speaks, and the one error-reporting habit:
/// bad input throws std::invalid_argument with a message a student can act on.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace physplan {

using Real = double;         ///< every state, control and time is a double
using Index = std::int32_t;  ///< index of a node in a tree, a cell in a grid, ...
/// "No node", "no cell": the index that names nothing.
inline constexpr Index kNoIndex = -1;

/// States and controls are stored contiguously by whoever holds many of them (a tree of 100k
/// states is one std::vector<Real>), and passed around as views into that storage.
///@{
using StateView = std::span<const Real>;
using MutableStateView = std::span<Real>;
using ControlView = std::span<const Real>;
using MutableControlView = std::span<Real>;
///@}

/// Throws std::invalid_argument(message) unless `condition` holds. The message should name the
/// field and what was expected, e.g. "RrtSettings.goal_bias = 1.5: expected a value in [0, 1]".
inline void check(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

/// Squared Euclidean distance between two metric keys of the same length.
inline Real squared_distance(StateView a, StateView b) {
  Real sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Real d = a[i] - b[i];
    sum += d * d;
  }
  return sum;
}

}  // namespace physplan
