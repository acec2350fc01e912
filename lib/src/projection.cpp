// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/projection.hpp"

#include <string>

namespace physplan {

CoordinateProjection::CoordinateProjection(std::vector<int> coords, std::vector<Real> weights,
                                           std::vector<Real> low, std::vector<Real> high)
    : coords_(std::move(coords)), weights_(std::move(weights)) {
  const std::size_t k = coords_.size();
  check(k > 0, "CoordinateProjection: expected at least one coordinate");
  check(weights_.size() == k && low.size() == k && high.size() == k,
        "CoordinateProjection: coords, weights, low and high must have the same length (" +
            std::to_string(k) + ")");
  for (std::size_t i = 0; i < k; ++i) {
    check(coords_[i] >= 0, "CoordinateProjection.coords[" + std::to_string(i) +
                               "] = " + std::to_string(coords_[i]) + ": expected >= 0");
    check(weights_[i] > 0.0,
          "CoordinateProjection.weights[" + std::to_string(i) + "]: expected a positive weight");
    check(low[i] < high[i], "CoordinateProjection: low[" + std::to_string(i) +
                                "] must be below high[" + std::to_string(i) + "]");
    low_.push_back(weights_[i] * low[i]);
    high_.push_back(weights_[i] * high[i]);
  }
}

}  // namespace physplan
