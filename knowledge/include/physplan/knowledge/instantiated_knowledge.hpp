// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Instantiated knowledge: the per-step view the rules reason over, updated at every propagation
/// step from the state and that step's contacts: who touches whom, where, with which normal in
/// the touched body's frame (asked per contact), and how each body moved during the step.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "physplan/knowledge/abstract_knowledge.hpp"
#include "physplan/physics/contacts.hpp"

namespace physplan::knowledge {

/// How one body moved during a step, and where it is after it (floor plane, length units).
struct BodyMotion {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();      ///< after the step
  double yaw = 0.0;                                        ///< after the step, rad
  Eigen::Vector2d displacement = Eigen::Vector2d::Zero();  ///< during the step
  double yaw_change = 0.0;                                 ///< during the step, rad
  double z = 0.0;                                          ///< height of the centre
};

/// The per-step view the rules reason over; one update() per propagation step.
class InstantiatedKnowledge {
 public:
  /// Over the bodies of `abstract`, which must outlive it.
  explicit InstantiatedKnowledge(const AbstractKnowledge& abstract);

  /// Refreshes everything for the step before -> after whose resulting contacts are `contacts`.
  /// `before` may be empty (a state on its own: no motion).
  void update(StateView before, StateView after, std::span<const physics::Contact> contacts);

  /// The abstract knowledge it was made from.
  const AbstractKnowledge& abstract() const { return abstract_; }
  /// Who touches whom after the step: the contacts as physics found them (not copied; valid until
  /// the next update).
  std::span<const physics::Contact> contacts() const { return contacts_; }
  /// The horizontal part of a contact's unit normal (pointing from c.a into c.b) in c.b's body
  /// frame, so that "which face was touched" does not depend on how b has turned (the world frame
  /// for the floor and for fixed bodies, which never turn). It is not renormalised: a mostly
  /// vertical contact has a short normal here and never passes for a push on a side face.
  Eigen::Vector2d normal_in_b(const physics::Contact& c) const;
  /// Motion of a movable scene body (index in scene.bodies); for fixed ones, their pose.
  const BodyMotion& motion(int body) const { return motion_[static_cast<std::size_t>(body)]; }
  /// The robot's motion, and the state after the step.
  ///@{
  const BodyMotion& robot() const { return robot_; }
  StateView state() const { return after_; }
  ///@}

 private:
  /// The last quaternion turned into a yaw, and that yaw: a body at rest (most of them, in
  /// clutter) keeps its quaternion, and its yaw is not computed again (the same bits: atan2 of
  /// the same numbers).
  struct YawMemo {
    std::array<double, 4> q{};
    double yaw = 0.0;
    bool set = false;
  };
  static double yaw_at(const double* q, YawMemo& memo);
  BodyMotion motion_of(StateView before, StateView after, int offset, YawMemo& memo);

  const AbstractKnowledge& abstract_;
  std::span<const physics::Contact> contacts_;
  std::vector<BodyMotion> motion_;
  std::vector<YawMemo> yaw_memo_;  ///< per scene body
  YawMemo robot_yaw_memo_;
  BodyMotion robot_;
  StateView after_;
};

}  // namespace physplan::knowledge
