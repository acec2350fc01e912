// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/control_path.hpp"

#include <numeric>

namespace physplan {

int ControlPath::total_steps() const { return std::accumulate(steps.begin(), steps.end(), 0); }

Real ControlPath::duration() const { return step_size * total_steps(); }

}  // namespace physplan
