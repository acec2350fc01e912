// SPDX-License-Identifier: BSD-3-Clause
// What the push-world micro-benchmarks share (bm_physics, bm_ode_state, bm_contacts, bm_rules):
// the paper's scenes, one planner-like workload per scene, and the same bodies in an ODE world
// of their own, collided by ODE's own collider (the floor the push world is measured against).
// Everything here is set-up, built before the timed loops.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "physplan/physics/push_system.hpp"
#include "physplan/types.hpp"

namespace physplan::bench {

inline const char* const kPaperScenes[] = {"paper_a", "paper_b", "paper_c"};

// bench/scenes/<name>.yaml.
physics::Scene paper_scene(const std::string& name);

// One propagation of the workload: from a tree node, one control, for a number of steps.
struct Propagation {
  std::vector<Real> from;
  Real u[2];
  int steps;     // asked for
  int computed;  // ODE steps the propagator computed (valid ones + the one that failed, if any)
};

// A planner-like workload: grow a random tree with `system`'s propagator (and whatever
// validator is plugged into it), `propagations` times a random node, a random control in
// [-10, 10] N, 10 to 50 steps, and remember every propagation. With `keep`, a propagation
// drawn (its from, u and steps) joins the workload, and its end the tree, only if keep says so.
std::vector<Propagation> grow_workload(physics::PushSystem& system, int propagations,
                                       std::uint64_t seed,
                                       const std::function<bool(const Propagation&)>& keep = {});
// The standard workload of a paper scene, computed once: 2000 propagations, seed 7, physics'
// own checks only.
const std::vector<Propagation>& workload(const std::string& scene);

// The scene's bodies in a plain ODE world, collided by ODE itself: a simple space (all pairs,
// bounding boxes first; with about 15 geoms it beats a hash space), box, sphere and convex
// geoms, a plane for the floor, and the scene's contact parameters. No checks, no quaternion
// care: the floor the push world is compared with.
class OdeOnlyWorld {
 public:
  explicit OdeOnlyWorld(const physics::Scene& scene);
  ~OdeOnlyWorld();
  OdeOnlyWorld(const OdeOnlyWorld&) = delete;
  OdeOnlyWorld& operator=(const OdeOnlyWorld&) = delete;

  // Every movable body's position and orientation from a push-world state (what collision
  // needs), and set_state() its velocities too.
  void place(StateView x);
  void set_state(StateView x);
  // One step: the force on the robot, dSpaceCollide making one contact joint per contact,
  // dWorldStep, the joints emptied.
  void step(Real fx, Real fy);
  // The contacts only: dSpaceCollide and dCollide on every pair of geoms with a body, up to
  // max_contacts_per_pair each, no joints. Returns how many were found.
  int count_contacts();
  dBodyID robot() const { return bodies_.front(); }

 private:
  static void joint_callback(void* data, dGeomID g1, dGeomID g2);
  static void count_callback(void* data, dGeomID g1, dGeomID g2);
  int collide_pair(dGeomID g1, dGeomID g2, dContactGeom* found) const;
  dGeomID make_geom(const physics::BodySpec& b);

  const physics::Scene& scene_;
  dWorldID world_;
  dSpaceID space_;
  dJointGroupID contacts_;
  std::vector<dBodyID> bodies_;  // robot first, as in the state
  // Convex prisms need their planes, points and polygons kept alive.
  std::vector<std::vector<dReal>> planes_, points_;
  std::vector<std::vector<unsigned>> polygons_;
  std::vector<std::string> materials_;  // per geom, through dGeomSetData
  int counted_ = 0;                     // count_contacts()' tally
};

}  // namespace physplan::bench
