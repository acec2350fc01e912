// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/knowledge/instantiated_knowledge.hpp"

#include "physplan/angles.hpp"

#include <cmath>
#include <numbers>

namespace physplan::knowledge {

InstantiatedKnowledge::InstantiatedKnowledge(const AbstractKnowledge& abstract)
    : abstract_(abstract), motion_(abstract.bodies.size()) {}

BodyMotion InstantiatedKnowledge::motion_of(StateView before, StateView after, int offset) const {
  using physics::kPos;
  using physics::kQuat;
  const auto o = static_cast<std::size_t>(offset);
  BodyMotion m;
  m.position = {after[o + kPos], after[o + kPos + 1]};
  m.z = after[o + kPos + 2];
  m.yaw =
      yaw_of(after[o + kQuat], after[o + kQuat + 1], after[o + kQuat + 2], after[o + kQuat + 3]);
  if (!before.empty()) {
    m.displacement = m.position - Eigen::Vector2d(before[o + kPos], before[o + kPos + 1]);
    const double yaw_before = yaw_of(before[o + kQuat], before[o + kQuat + 1],
                                     before[o + kQuat + 2], before[o + kQuat + 3]);
    m.yaw_change = wrap_angle(m.yaw - yaw_before);
  }
  return m;
}

void InstantiatedKnowledge::update(StateView before, StateView after,
                                   std::span<const physics::Contact> contacts) {
  after_ = after;
  robot_ = motion_of(before, after, abstract_.robot_state_offset);
  for (const BodyKnowledge& b : abstract_.bodies) {
    BodyMotion& m = motion_[static_cast<std::size_t>(b.body)];
    if (b.state_offset >= 0) {
      m = motion_of(before, after, b.state_offset);
    } else {
      m.position = b.initial_position;
      m.yaw = b.initial_yaw;
    }
  }
  contacts_ = contacts;
}

Eigen::Vector2d InstantiatedKnowledge::normal_in_b(const physics::Contact& c) const {
  // The world normal's horizontal part turned by -yaw of b.
  const double yaw_b = c.b >= 0 ? motion_[static_cast<std::size_t>(c.b)].yaw : 0.0;
  const double cs = std::cos(-yaw_b), sn = std::sin(-yaw_b);
  return {cs * c.normal.x() - sn * c.normal.y(), sn * c.normal.x() + cs * c.normal.y()};
}

}  // namespace physplan::knowledge
