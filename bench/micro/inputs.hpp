// SPDX-License-Identifier: BSD-3-Clause
// Inputs shared by the micro-benchmarks, built before any timed loop.
#pragma once

#include <cstdint>
#include <vector>

#include "physplan/rng.hpp"
#include "physplan/types.hpp"

namespace physplan::bench {

// `count` metric keys of dimension `dim`, uniform in the box the planners sample x_rand from:
// positions in the 10 m x 10 m room, then (dim 4, the point mass) velocities times the metric's
// velocity weight 0.5, in [-1, 1]. Dimension 2 is the push world's key (the robot's x, y).
inline std::vector<Real> random_keys(std::int64_t count, int dim, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Real> keys(static_cast<std::size_t>(count) * static_cast<std::size_t>(dim));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const bool position = static_cast<int>(i % static_cast<std::size_t>(dim)) < 2;
    keys[i] = position ? rng.uniform(0.0, 10.0) : rng.uniform(-1.0, 1.0);
  }
  return keys;
}

// Key `i` of a flat array of keys of dimension `dim`.
inline StateView key_at(const std::vector<Real>& keys, std::int64_t i, int dim) {
  const auto d = static_cast<std::size_t>(dim);
  return {keys.data() + static_cast<std::size_t>(i) * d, d};
}

}  // namespace physplan::bench
