// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/cost.hpp"

#include <stdexcept>

namespace physplan {

std::string_view to_string(Objective objective) {
  switch (objective) {
    case Objective::kDuration: return "duration";
    case Objective::kPathLength: return "path_length";
    case Objective::kAction: return "action";
    case Objective::kSmoothness: return "smoothness";
    case Objective::kWork: return "work";
  }
  return "unknown";
}

Objective parse_objective(std::string_view text, const std::string& field) {
  for (Objective o : kObjectives)
    if (to_string(o) == text) return o;
  std::string known;
  for (Objective o : kObjectives) known += (known.empty() ? "" : ", ") + std::string(to_string(o));
  std::string message = field + " = '" + std::string(text) + "': expected one of " + known;
  if (text == "power")
    message +=
        " (power is signed, negative where the force brakes, so it cannot be minimised as a "
        "cost; 'work' is the absolute mechanical work)";
  throw std::invalid_argument(message);
}

PathCost::PathCost(Objective objective, RobotLayout layout, Real dt, int state_dimension)
    : objective_(objective), layout_(layout), dt_(dt), dim_(state_dimension) {
  check(dt > 0.0, "PathCost: expected a positive step size dt");
  check(layout.x >= 0 && layout.x < state_dimension && layout.y >= 0 && layout.y < state_dimension,
        "PathCost: RobotLayout x = " + std::to_string(layout.x) +
            ", y = " + std::to_string(layout.y) + ": expected state coordinates in [0, " +
            std::to_string(state_dimension) + ")");
  check(layout.fx >= 0 && layout.fy >= 0, "PathCost: RobotLayout fx, fy: expected control axes");
}

Point PathCost::position(StateView trajectory, int step) const {
  const std::size_t base = static_cast<std::size_t>(step - 1) * static_cast<std::size_t>(dim_);
  return {trajectory[base + static_cast<std::size_t>(layout_.x)],
          trajectory[base + static_cast<std::size_t>(layout_.y)]};
}

PathTail PathCost::start(StateView x_start) const {
  PathTail tail;
  tail.push(
      {x_start[static_cast<std::size_t>(layout_.x)], x_start[static_cast<std::size_t>(layout_.y)]});
  return tail;
}

Real PathCost::segment(const PathTail& before, ControlView u, StateView trajectory, int steps,
                       PathTail& after) const {
  const Real fx = u[static_cast<std::size_t>(layout_.fx)];
  const Real fy = u[static_cast<std::size_t>(layout_.fy)];
  PathTail tail = before;
  Real sum = 0.0;
  switch (objective_) {
    case Objective::kDuration:
      for (int j = 1; j <= steps; ++j) tail.push(position(trajectory, j));
      sum = steps * dt_;
      break;
    case Objective::kPathLength:
    case Objective::kAction:
      for (int j = 1; j <= steps; ++j) {
        const Point q = position(trajectory, j);
        sum += terms::step_length(tail.p[0], q);
        tail.push(q);
      }
      if (objective_ == Objective::kAction) sum = terms::segment_action(fx, fy, steps * dt_, sum);
      break;
    case Objective::kSmoothness:
      for (int j = 1; j <= steps; ++j) {
        const Point q = position(trajectory, j);
        if (tail.count == 3) sum += terms::step_smoothness(q, tail.p[0], tail.p[1], tail.p[2], dt_);
        tail.push(q);
      }
      break;
    case Objective::kWork:
      for (int j = 1; j <= steps; ++j) {
        const Point q = position(trajectory, j);
        sum += terms::step_work(fx, fy, tail.p[0], q);
        tail.push(q);
      }
      break;
  }
  after = tail;
  return sum;
}

}  // namespace physplan
