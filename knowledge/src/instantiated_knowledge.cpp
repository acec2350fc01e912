// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/knowledge/instantiated_knowledge.hpp"

#include "physplan/angles.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

namespace physplan::knowledge {

InstantiatedKnowledge::InstantiatedKnowledge(const AbstractKnowledge& abstract)
    : abstract_(abstract), motion_(abstract.bodies.size()), yaw_memo_(abstract.bodies.size()) {}

double InstantiatedKnowledge::yaw_at(const double* q, YawMemo& memo) {
  // The bits, not the values (-0.0 != 0.0, and a NaN never equals itself).
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  if (memo.set && std::memcmp(q, memo.q.data(), sizeof(memo.q)) == 0) return memo.yaw;
  std::memcpy(memo.q.data(), q, sizeof(memo.q));
  memo.yaw = yaw_of(q[0], q[1], q[2], q[3]);
  memo.set = true;
  return memo.yaw;
}

BodyMotion InstantiatedKnowledge::motion_of(StateView before, StateView after, int offset,
                                            YawMemo& memo) {
  using physics::kPos;
  using physics::kQuat;
  const auto o = static_cast<std::size_t>(offset);
  BodyMotion m;
  m.position = {after[o + kPos], after[o + kPos + 1]};
  m.z = after[o + kPos + 2];
  // Before first: it is mostly the state the last update ended in, whose yaw the memo holds.
  const double yaw_before = before.empty() ? 0.0 : yaw_at(&before[o + kQuat], memo);
  m.yaw = yaw_at(&after[o + kQuat], memo);
  if (!before.empty()) {
    m.displacement = m.position - Eigen::Vector2d(before[o + kPos], before[o + kPos + 1]);
    m.yaw_change = wrap_angle(m.yaw - yaw_before);
  }
  return m;
}

void InstantiatedKnowledge::update(StateView before, StateView after,
                                   std::span<const physics::Contact> contacts) {
  after_ = after;
  robot_ = motion_of(before, after, abstract_.robot_state_offset, robot_yaw_memo_);
  for (const BodyKnowledge& b : abstract_.bodies) {
    BodyMotion& m = motion_[static_cast<std::size_t>(b.body)];
    if (b.state_offset >= 0) {
      m = motion_of(before, after, b.state_offset, yaw_memo_[static_cast<std::size_t>(b.body)]);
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
