// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The push world: one ODE world holding the robot and the movable bodies as ODE bodies, the fixed
/// bodies as static FCL geometry (they never move, so they are not ODE bodies at all), and the
/// contacts between them (contacts.hpp). One World per planner: it is not thread-safe, and needs
/// nothing global beyond ODE's one-time initialisation and its message handler (trap 4 below), so
/// worlds in different threads do not affect each other's results.
///
/// Each World has its own ODE threading implementation: ODE's default one is shared by every
/// world in the process, without locks, so two worlds stepping in two threads would crash.
///
/// A state is 13 numbers per movable body, the robot first (slot 0), then the movable bodies in
/// scene order:  x y z,  qw qx qy qz,  vx vy vz,  wx wy wz  (position, orientation as a unit
/// quaternion, linear and angular velocity, all in the world frame).
///
/// Four ODE traps, and what the world does about them:
///   1. dWorldQuickStep reorders constraints with ODE's process-global random generator, so the
///      same state and control give different results unless dRandSetSeed is called before every
///      step, and worlds in parallel threads race on that generator. The world steps with
///      dWorldStep (the exact Dantzig LCP solver: deterministic, and on these scenes faster
///      too); a scene may ask for quick_step, and then the generator is reseeded before each
///      step (deterministic in one thread, NOT safe with several worlds in parallel).
///   2. dBodySetQuaternion normalises its argument, and normalising a unit quaternion again may
///      change its last bits, so "read a state, write it back" would not restore the world
///      exactly. The world keeps every quaternion *canonical*: after each step and each write it
///      re-sets the quaternion until ODE's normalisation leaves its bits unchanged. Writing a
///      state the world produced then restores exactly the world that produced it (position,
///      quaternion, and the rotation matrix ODE derives from it), so propagating 20 steps, or 10
///      steps and then 10 more from the stored state, gives the same bits.
///   3. ODE aborts the whole process (dDebug: "!bSafeNormalize4Fault" failed in dxNormalize4())
///      when it is asked to normalise a zero or NaN quaternion, which happens whenever a NaN
///      reaches a body: a contact joint without a unit normal (libccd reports a zero normal when
///      two shapes touch exactly, and ODE then builds NaN friction directions), a non-finite force,
///      or a degenerate state written in. The world never hands ODE such input: a configuration
///      with any of them is *degenerate*, and step() refuses to integrate it (see degenerate()).
///   4. When its LCP solver fails, dWorldStep returns as if nothing happened (with some
///      constraint forces zeroed) and says so only through ODE's message handler, which is one
///      function for the whole process and is given no pointer to the world that is stepping.
///      The handler (installed once by ensure_ode_initialised) raises a thread-local flag; step()
///      clears the flag right before dWorldStep and reads it right after, on the same thread, so
///      the flag belongs to that one call and nothing of it outlives the step. step() returns
///      what happened (StepResult).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <ode/ode.h>

#include "physplan/physics/contacts.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/types.hpp"

namespace physplan::physics {

inline constexpr int kBodyStateSize = 13;  ///< x y z, qw qx qy qz, vx vy vz, wx wy wz
/// Offsets within one body's 13 numbers.
///@{
inline constexpr int kPos = 0, kQuat = 3, kLinVel = 7, kAngVel = 10;
///@}

/// What one World::step did. The push propagator takes a step only when it is kOk.
enum class StepResult {
  kOk,            ///< integrated; the new configuration is sound
  kSolverFailed,  ///< integrated, but ODE's LCP solver failed and zeroed some constraint forces
  kDegenerate,    ///< integrated into a configuration ODE must not step from (see degenerate())
  kRefused,       ///< not integrated: the world was degenerate or the force not finite; unchanged
};
/// A short phrase for messages: "ok", "ODE's LCP solver failed", ...
const char* to_string(StepResult result);

/// dInitODE2 once per process (thread-safe) and ODE's per-thread data for the calling thread.
/// Every World calls it; call it yourself before using ODE directly (the tutorial does).
void ensure_ode_initialised();

/// The push world of one scene: ODE bodies for the robot and the movable bodies, contacts from
/// FCL and the floor, and the copies between a state and ODE.
class World {
 public:
  /// Builds the ODE world of `scene` (with a threading implementation of its own), its bodies and
  /// its contact generator; the scene is copied.
  explicit World(const Scene& scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The scene the world was built from.
  const Scene& scene() const { return scene_; }
  /// Movable participants: slot 0 is the robot, slot i > 0 is scene body movable_bodies()[i - 1].
  int slot_count() const { return static_cast<int>(bodies_.size()); }
  /// The scene body index of each movable slot after the robot, and the state's length (13 per
  /// slot).
  ///@{
  const std::vector<int>& movable_bodies() const { return contacts_gen_.movable_bodies(); }
  int state_dimension() const { return kBodyStateSize * slot_count(); }
  ///@}
  /// ODE steps per propagation step (1 for the paper's scenes).
  int substeps() const { return substeps_; }

  // A state is the planner's copy of the world (a planner keeps thousands of them); ODE keeps
  // the one it integrates inside its bodies. write_state and read_state are the two copies
  // between them.
  //
  /// The state of the scene file: everything at rest on the floor at its pose, canonical.
  std::vector<Real> initial_state();
  /// Sets every body's position, orientation, velocities (orientation made canonical; forces
  /// cleared), then finds the contacts at that configuration, and who rests (see step()). Only
  /// the bodies whose 13 numbers differ, bit for bit, from the world's own are written, and only
  /// they and the bodies awake are queried for contacts: afterwards the world is exactly what a
  /// write of every body would make it (numbers, forces, contacts, who rests). A body
  /// whose numbers are not all finite, or whose quaternion cannot be normalised, is put at rest
  /// at the origin instead (ODE would abort on it) and the world is degenerate until the next
  /// write_state.
  void write_state(StateView x);
  /// Reads the full state back.
  void read_state(MutableStateView x) const;
  /// Reads the given slots' 13 numbers back into their places in x; the rest of x is left alone.
  void read_slots(std::span<const int> slots, MutableStateView x) const;
  /// One ODE step of scene.world.ode_step seconds: the force (fx, fy, 0) on the robot's centre,
  /// one contact joint per contact in contacts(), the solver, canonical quaternions; then the
  /// contacts at the new configuration. Returns what happened (StepResult).
  ///
  /// Resting bodies sleep (when scene.world.sleep_resting_bodies), in groups. At a
  /// configuration, a movable body (not the robot) is *still* when it is slower than 1e-3
  /// units/s and 1e-3 rad/s, stands on the floor on a cap (its body z axis within 60 degrees of
  /// vertical, and every corner of the lower cap a floor contact, i.e. within kFloorMargin of the
  /// floor or below it; a sphere: touches the floor), and none of its contacts with a fixed
  /// or movable body is *pressing*: deeper than 1e-3 units/s x ode_step / contact ERP, the depth
  /// that the contact's ERP would push out faster than that speed (the floor's contacts are held
  /// by gravity: they do not count). Two slots (the robot or movable bodies) *touch* when FCL finds
  /// a contact between them, sound or not; a *group* is a set of slots connected by touching (fixed
  /// bodies and the floor join nothing: a body may lean on a wall). A body *rests* when every
  /// member of its group is still: so a group with the robot in it never rests, and neither does
  /// one with a body in motion. A resting body sits the next step out: its velocities are set to
  /// exactly zero, ODE does not integrate it (its 13 numbers are kept by the world and its ODE body
  /// destroyed: see ode_body()), and none of its contacts act (not listed).
  /// It stays frozen, step after step, while its group stays as it is. When, at the configuration a
  /// step or a state write ends in, a member of a resting group is written or a contact appears
  /// between a member and a slot outside the group, the whole group is looked at again at that
  /// configuration, with whatever touches it: the members all wake together (something in their new
  /// group moves) or all rest on (joined by the bodies that came to rest against them). Left to
  /// ODE, still bodies would creep by less than a micro-unit a step (contacts are springs); frozen,
  /// they cost nothing. The rule reads only the state and the contacts at it, so propagation stays
  /// deterministic and "write the state, step" a function of the state. What a sleeping body costs
  /// a step: nothing of FCL (resting groups never touch each other, and none of their members
  /// moved), nothing of ODE (ODE's step visits every body in its world, enabled or not, so a
  /// frozen body is not in it), no state write. Groups, not single bodies: a
  /// body pushed against another one or a wall comes to rest there, and one rule for lone bodies
  /// only would keep it awake, at full cost, for the rest of a run.
  ///
  /// A degenerate world (see degenerate()), or a force that is not finite, is not given to ODE:
  /// the step is refused (StepResult::kRefused) and the world stays as it is.
  StepResult step(Real fx, Real fy);
  /// The contacts at the current configuration that act during the next step: every contact of
  /// a body awake. A resting body's contacts (with the floor, fixed bodies and its own group) do
  /// not act (it sits the step out) and are not listed; it touches nothing awake.
  std::span<const Contact> contacts() const { return contacts_; }
  /// The slots whose 13 numbers the last step() changed (those integrated and those just frozen),
  /// in no particular order; empty after a refused step.
  std::span<const int> moved_slots() const { return moved_; }
  /// The slots awake at the current configuration, ascending: those the next step integrates.
  std::span<const int> awake_slots() const { return awake_; }
  /// The slots whose numbers the last write_state() wrote (they differed), ascending.
  std::span<const int> written_slots() const { return written_; }
  /// Counts the write_state() and step() calls so far: a user who has seen the world at version
  /// v and sees it at v + 1 after a write_state (or step) knows that only written_slots() (or
  /// moved_slots()) may hold other numbers (the push propagator keeps its bounds so).
  std::uint64_t version() const { return version_; }
  /// The movable bodies ODE integrated (the slots awake, less the robot), summed over every step()
  /// that reached ODE since the world was built (a refused step adds nothing): with the steps
  /// taken, the mean number of bodies in motion per step. Never reset; a user who wants the
  /// count of some stretch of steps reads it before and after.
  std::int64_t moving_body_steps() const { return moving_body_steps_; }

  /// Kinetic plus potential energy of every movable body (J in the scene's units).
  Real energy() const;

  /// Whether ODE must not step from the current configuration: FCL found a contact without a
  /// finite point and depth and a unit normal (it is left out of contacts()), or write_state was
  /// given a body it could not write. Such input would make ODE abort the process.
  bool degenerate() const { return degenerate_; }
  /// Whether slot's body rests at the current configuration: it sits out the next step.
  bool resting(int slot) const { return resting_[static_cast<std::size_t>(slot)] != 0; }
  /// Whether slot's body is frozen: it sat out the last step and has not been woken or written
  /// since.
  bool was_resting(int slot) const { return frozen_[static_cast<std::size_t>(slot)] != 0; }

  /// ODE's world and the ODE body of a slot, for tests and tutorials that read ODE directly
  /// (to change a body, write a state: the world keeps a copy of every body's numbers). A
  /// frozen slot (was_resting()) has no ODE body: null. A body is made again (a new dBodyID, the
  /// same numbers) when it wakes or is written, and those after it in slot order are made again
  /// before the next step, so that ODE lists its bodies in descending slot order, as it did when
  /// they were made in slot order: ODE's step depends on that order (its islands start from the
  /// first body listed), and with the order fixed it does not depend on who slept before.
  ///@{
  dWorldID ode_world() const { return world_; }
  dBodyID ode_body(int slot) const { return bodies_[static_cast<std::size_t>(slot)]; }
  ///@}

 private:
  /// The contacts and who rests, after the `queried` slots (ascending) moved or were written
  /// (see step()).
  void find_contacts(std::span<const int> queried);
  void look_at(int slot);      ///< the slot, and the members of the resting group it was in
  int group_of(int slot);      ///< the union-find root of the slot's group, during find_contacts()
  int slot_of(int who) const;  ///< of a contact's participant (not the floor); -1 for a fixed body
  /// Slow and standing on a cap, given the slot's floor contacts (the rest of the rule is the
  /// other contacts).
  bool is_still(int slot, std::size_t floor_contacts) const;
  bool holds(int slot, const Real* s) const;  ///< the slot's 13 numbers are s's, bit for bit
  void hold(int slot);                        ///< a live slot's numbers from ODE into held_
  /// The slot's 13 numbers in held_.
  Real* held_of(int slot) { return &held_[kBodyStateSize * static_cast<std::size_t>(slot)]; }
  const Real* held_of(int slot) const {
    return &held_[kBodyStateSize * static_cast<std::size_t>(slot)];
  }
  void park(int slot);    ///< frozen: its numbers kept in held_, its ODE body destroyed
  void unpark(int slot);  ///< woken or written: its ODE body made again, from held_
  void create_body(int slot, const Real* s);  ///< a new ODE body for the slot, holding s
  void reorder_bodies();  ///< ODE's list in descending slot order again (see ode_body())
  Real friction(int a, int b) const;
  static void set_canonical_quaternion(dBodyID body, const dReal* q);

  Scene scene_;
  ContactGenerator contacts_gen_;
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;  ///< this world's own (see the constructor)
  dJointGroupID contact_group_ = nullptr;
  std::vector<dBodyID> bodies_;  ///< per slot; null while frozen (see ode_body())
  std::vector<dMass> masses_;    ///< per slot
  /// 13 numbers per slot: the world's copy of every body's numbers, ODE's for a live body (kept
  /// up to date at each write and step: ODE changes no other body) and the only copy of a frozen
  /// one's; and per slot whether they are writable (finite; see write_state()).
  std::vector<Real> held_;
  std::vector<char> held_writable_;
  std::uint64_t version_ = 0;            ///< see version()
  std::int64_t moving_body_steps_ = 0;   ///< see moving_body_steps()
  int reorder_from_ = 0;                 ///< the lowest slot made again since the last step
  std::vector<int> slot_of_scene_body_;  ///< per scene body; -1 for fixed ones
  /// Sleeping (see step()), per slot: rests at the current configuration; frozen (parked: out of
  /// ODE's world, velocities zero); queued to be frozen at the next step; the next member of its
  /// resting group (a cycle through the group; -1 for a slot in none).
  std::vector<char> resting_, frozen_, freeze_queued_;
  std::vector<int> group_next_;
  std::vector<int> cap_corners_;  ///< per slot: the corners of a cap (box 4, prism n, sphere 0)
  std::vector<int> awake_, to_freeze_, moved_;  ///< see awake_slots(), step(), moved_slots()
  /// Scratch of find_contacts() and step(), per slot: looked at; still; union-find parent; of a
  /// group's root, whether all of it is still and its first resting member.
  std::vector<char> looking_, still_, group_still_;
  std::vector<int> parent_, group_head_;
  std::vector<int> looked_at_, touching_, next_awake_, stepped_, written_, queried_;
  bool degenerate_ = false;          ///< see degenerate()
  bool written_degenerate_ = false;  ///< write_state could not write some body
  int substeps_ = 1;
  std::vector<Real> mu_;  ///< Coulomb mu per pair of participants (see friction())
  std::vector<Contact> contacts_;
};

}  // namespace physplan::physics
