// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Abstract knowledge: what is known about a scene before planning starts, derived once from it.
/// In the paper's planner (Muhayyuddin et al. 2015) this came from an ontology queried with
/// Prolog; here it is a plain struct a student can print.
///
///   - each body's category: fixed, free (pushable any way) or constrained (pushable only along
///     one axis), and, for constrained bodies, that axis and the manipulation regions: the faces
///     the robot may push them from (those whose normal is along the axis);
///   - whether the goal region is occupied, and by which body.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "physplan/angles.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/physics/scene.hpp"

namespace physplan::knowledge {

/// A face of a constrained body from which the robot may push it.
struct ManipulationRegion {
  ///@{
  Eigen::Vector2d a_body, b_body;  ///< the face's end points, body frame
  ///@}
  Eigen::Vector2d outward_body;  ///< the face's outward unit normal, body frame
};

/// What is known of one scene body.
struct BodyKnowledge {
  int body = -1;                                           ///< index in scene.bodies
  std::string name;                                        ///< as in the scene file
  physics::Category category = physics::Category::kFixed;  ///< fixed, free or constrained
  int state_offset = -1;  ///< where its 13 numbers start in a state; -1 for fixed bodies
  /// Constrained bodies: the allowed axis, and the frame it is given in (scene file).
  physics::AxisFrame axis_frame = physics::AxisFrame::kWorld;
  Eigen::Vector2d axis_world = Eigen::Vector2d::UnitX();  ///< at the initial pose
  Eigen::Vector2d axis_body = Eigen::Vector2d::UnitX();   ///< the same axis in the body frame
  std::vector<ManipulationRegion>
      regions;  ///< constrained bodies: the faces the robot may push from
  /// The pose at the start: the reference for drift along / across the axis.
  Eigen::Vector2d initial_position = Eigen::Vector2d::Zero();
  double initial_yaw = 0.0;  ///< rad
};

/// What is known of a scene before planning: its bodies, the goal, the bounds.
struct AbstractKnowledge {
  std::vector<BodyKnowledge> bodies;  ///< one per scene body, in scene order
  int goal_occupied_by = -1;          ///< scene body index overlapping the goal disc, or -1
  /// The goal disc: its centre and radius (length units).
  ///@{
  Eigen::Vector2d goal_position = Eigen::Vector2d::Zero();
  double goal_radius = 0.0;
  ///@}
  physics::StateBounds bounds;  ///< the scene's state bounds
  int robot_state_offset = 0;   ///< where the robot's 13 numbers start in a state

  /// The knowledge of scene body `index`.
  const BodyKnowledge& body(int index) const { return bodies[static_cast<std::size_t>(index)]; }
  /// A readable summary: one line per movable body, and the goal.
  std::string describe() const;
};

/// Derives what is known of the system's scene. `angle_tolerance_deg`: a face is a manipulation
/// region when its normal is within this angle of the allowed axis.
AbstractKnowledge derive_abstract_knowledge(const physics::PushSystem& system,
                                            double angle_tolerance_deg = 10.0);

/// The yaw (rotation about z, rad) of a unit quaternion (w, x, y, z): lib's angles.hpp.
using physplan::yaw_of;

}  // namespace physplan::knowledge
