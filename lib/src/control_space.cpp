// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/control_space.hpp"

#include <string>

namespace physplan {

ControlSpace::ControlSpace(std::vector<Real> low, std::vector<Real> high)
    : low_(std::move(low)), high_(std::move(high)) {
  check(!low_.empty(), "ControlSpace: expected at least one control axis");
  check(low_.size() == high_.size(), "ControlSpace: low and high bounds differ in length");
  for (std::size_t i = 0; i < low_.size(); ++i)
    check(low_[i] < high_[i],
          "ControlSpace: axis " + std::to_string(i) + " has low >= high; expected low < high");
}

bool ControlSpace::within_bounds(ControlView u) const {
  for (std::size_t i = 0; i < low_.size(); ++i)
    if (!(u[i] >= low_[i] && u[i] <= high_[i])) return false;
  return true;
}

}  // namespace physplan
