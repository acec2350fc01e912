// SPDX-License-Identifier: BSD-3-Clause
// Instantiated knowledge: the per-step view the rules reason over, updated at every propagation
// step from the state and that step's contacts: who touches whom, where, with which normal in
// the touched body's frame, and how each body moved during the step.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "physplan/knowledge/abstract_knowledge.hpp"
#include "physplan/physics/contacts.hpp"

namespace physplan::knowledge {

struct Touch {
  int a = physics::kRobotId;                        // the robot, or a body index
  int b = physics::kFloorId;                        // a body index, or the floor
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world frame
  // The horizontal part of the unit contact normal (pointing from a into b) in b's body frame
  // (world frame for the floor and for fixed bodies, which never turn).
  Eigen::Vector2d normal_in_b = Eigen::Vector2d::Zero();
  double depth = 0.0;
};

struct BodyMotion {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();      // after the step
  double yaw = 0.0;                                        // after the step, rad
  Eigen::Vector2d displacement = Eigen::Vector2d::Zero();  // during the step
  double yaw_change = 0.0;                                 // during the step, rad
  double z = 0.0;                                          // height of the centre
};

class InstantiatedKnowledge {
 public:
  explicit InstantiatedKnowledge(const AbstractKnowledge& abstract);

  // Refreshes everything for the step before -> after whose resulting contacts are `contacts`.
  // `before` may be empty (a state on its own: no motion).
  void update(StateView before, StateView after, std::span<const physics::Contact> contacts);

  const AbstractKnowledge& abstract() const { return abstract_; }
  const std::vector<Touch>& touches() const { return touches_; }
  // Motion of a movable scene body (index in scene.bodies); for fixed ones, their pose.
  const BodyMotion& motion(int body) const { return motion_[static_cast<std::size_t>(body)]; }
  const BodyMotion& robot() const { return robot_; }
  StateView state() const { return after_; }

 private:
  BodyMotion motion_of(StateView before, StateView after, int offset) const;

  const AbstractKnowledge& abstract_;
  std::vector<Touch> touches_;
  std::vector<BodyMotion> motion_;
  BodyMotion robot_;
  StateView after_;
};

}  // namespace physplan::knowledge
