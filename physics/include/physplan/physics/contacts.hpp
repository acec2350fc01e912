// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Contacts: the one collision layer of the push world. Given the poses of the movable bodies
/// (robot first), it lists every contact between the robot, the movable bodies, the fixed
/// geometry and the floor: point, normal, depth. The world turns the list into ODE contact joints
/// for the next step, and the propagator hands the same list to the validity rules.
///
/// Who finds what:
///   - FCL finds contacts between shapes (sphere, box, convex prism/polygon). Which pairs it is
///     asked about is FCL's broad phase: every body has a bounding box (for a movable body the
///     cube around its bounding sphere), the fixed bodies' boxes sit in one dynamic AABB tree
///     built once, the movable bodies' in another, updated body by body as they move; only pairs
///     whose boxes overlap reach the narrow phase. A query costs about log N per body queried,
///     so a world that asks only about the bodies in motion pays for those (World::step).
///   - The floor (z = 0) is handled here, not by FCL: FCL's box-halfspace test returns a single
///     point, and a cube resting on one point tips and spins. Instead every corner of a box or
///     prism below kFloorMargin is a contact, so a cube resting flat has its 4 bottom corners in
///     contact and slides without tipping; a sphere touches at its lowest point.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "physplan/physics/scene.hpp"

namespace physplan::physics {

/// Who takes part in a contact: a scene body index (0, 1, ...), the robot, or the floor.
///@{
inline constexpr int kRobotId = -1;
inline constexpr int kFloorId = -2;
///@}

/// A floor contact is made for every corner closer to the floor than this (in length units).
/// It lets a resting body keep its support contacts from one step to the next (the contact's depth
/// is then 0: ODE stops the body sinking without pushing it up), instead of alternately falling
/// and bouncing; it is much less than gravity's drop in one 0.07 s step (9.8 * 0.07^2 = 0.048).
inline constexpr double kFloorMargin = 1e-3;

/// One contact, in physplan's terms: FCL's contacts and the floor's are turned into these once,
/// in collide(), because FCL stays private to this module and the floor is not FCL's; the world
/// turns each into an ODE contact joint (dContact, what dJointCreateContact takes), and the rules
/// read them as they are.
struct Contact {
  int a = kRobotId;          ///< never the floor
  int b = kFloorId;          ///< a fixed body, a movable body later in slot order, or kFloorId
                             ///< (a is the robot or a movable body: the one that moves)
  Eigen::Vector3d position;  ///< world frame
  Eigen::Vector3d normal;    ///< unit, pointing from a towards b (FCL's convention)
  double depth = 0.0;        ///< penetration, >= 0

  /// Whether `who` (a body index, kRobotId or kFloorId) is a or b.
  bool involves(int who) const { return a == who || b == who; }
};

/// The pose of a body: where its centre is (translation()) and how it is turned (linear(), a
/// rotation matrix), as the rigid transform FCL reads (fcl::Transform3d is this very type), so
/// nothing is converted between the world and FCL. Like every Eigen matrix it starts
/// uninitialised: begin from BodyPose::Identity().
using BodyPose = Eigen::Isometry3d;

/// Finds the contacts of a scene's bodies at given poses (FCL for shapes, its own floor test).
class ContactGenerator {
 public:
  /// Movable participants, in the order of poses given to collide(): slot 0 is the robot, slot
  /// i > 0 is scene body movable_bodies()[i - 1].
  explicit ContactGenerator(const Scene& scene);
  ~ContactGenerator();
  ContactGenerator(const ContactGenerator&) = delete;
  ContactGenerator& operator=(const ContactGenerator&) = delete;

  /// The scene body index of each movable slot after the robot, and the number of slots (the
  /// robot's included).
  ///@{
  const std::vector<int>& movable_bodies() const { return movable_; }
  int slot_count() const { return static_cast<int>(movable_.size()) + 1; }
  ///@}
  /// The participant id of a slot: kRobotId for slot 0, else the scene body index.
  int id_of_slot(int slot) const { return slot == 0 ? kRobotId : movable_[slot - 1]; }

  /// Replaces `out` with every contact at the given poses (one per slot), in a fixed order: for
  /// each slot (the robot first) its contacts with the fixed bodies, then with the later slots;
  /// then every slot's floor contacts. The order is part of the determinism: ODE's result depends
  /// on the order of its contact joints.
  ///
  /// Returns how many contacts FCL reported without a finite point and depth and a unit normal
  /// (libccd gives a zero normal when two shapes touch exactly): they are left out of `out`, and
  /// the world refuses to step a configuration that has any (ODE would abort on them).
  /// Not thread-safe (the broad phase is the generator's own): one generator per world.
  int collide(std::span<const BodyPose> poses, std::vector<Contact>& out) const;

  /// collide() in parts, for a world where most bodies stay where they are: collide() is move()
  /// of every slot, collide_pairs() of all slots, then collide_floor() of each slot in order.
  ///   - move(slot, pose): the slot's pose, and its box in the broad phase (a few tree nodes).
  ///   - collide_pairs(queried, out, touching): appends the contacts of every pair with at least
  ///     one slot in `queried` (ascending), in collide()'s order; appends to `touching` both
  ///     slots, one after the other, of every such pair of two slots (the robot or movable
  ///     bodies) that touches, soundly or not. Pairs of two slots outside `queried` are not
  ///     looked at. Returns the unsound contacts left out.
  ///   - collide_floor(slot, out): appends the slot's floor contacts.
  ///@{
  void move(int slot, const BodyPose& pose);
  int collide_pairs(std::span<const int> queried, std::vector<Contact>& out,
                    std::vector<int>& touching);
  void collide_floor(int slot, std::vector<Contact>& out) const;
  ///@}

 private:
  struct Impl;  ///< the FCL objects, hidden so that FCL stays a private dependency
  std::unique_ptr<Impl> impl_;
  std::vector<int> movable_;
};

}  // namespace physplan::physics
