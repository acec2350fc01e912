// SPDX-License-Identifier: BSD-3-Clause
// The push system and its propagator: a scene made into a physplan::Problem. See push_system.hpp.
#include "physplan/physics/push_system.hpp"

#include <algorithm>
#include <cstring>

namespace physplan::physics {

namespace {

// Quaternion components of a unit quaternion lie in [-1, 1]; normalisation in floating point may
// overshoot by an ulp or so, which must not make a state "out of bounds".
constexpr Real kQuaternionBound = 1.0 + 1e-9;
constexpr const char* kCoordinateNames[kBodyStateSize] = {"x",  "y",  "z",  "qw", "qx", "qy", "qz",
                                                          "vx", "vy", "vz", "wx", "wy", "wz"};

std::unique_ptr<StateSpace> make_state_space(const Scene& scene) {
  const StateBounds& b = scene.bounds;
  std::vector<Real> low, high;
  std::vector<std::string> names;
  std::vector<std::string> bodies = {"robot"};
  for (const BodySpec& body : scene.bodies)
    if (body.movable()) bodies.push_back(body.name);
  for (const std::string& body : bodies) {
    const std::array<double, 2> ranges[kBodyStateSize] = {b.x,
                                                          b.y,
                                                          b.z,
                                                          {-kQuaternionBound, kQuaternionBound},
                                                          {-kQuaternionBound, kQuaternionBound},
                                                          {-kQuaternionBound, kQuaternionBound},
                                                          {-kQuaternionBound, kQuaternionBound},
                                                          b.linear_velocity,
                                                          b.linear_velocity,
                                                          b.linear_velocity,
                                                          b.angular_velocity,
                                                          b.angular_velocity,
                                                          b.angular_velocity};
    for (int i = 0; i < kBodyStateSize; ++i) {
      low.push_back(ranges[i][0]);
      high.push_back(ranges[i][1]);
      names.push_back(body + "." + kCoordinateNames[i]);
    }
  }
  // The metric: the robot's (x, y), weight 1.
  CoordinateProjection metric({0, 1}, {1.0, 1.0}, {b.x[0], b.y[0]}, {b.x[1], b.y[1]});
  return std::make_unique<StateSpace>(std::move(low), std::move(high), std::move(metric),
                                      std::move(names));
}

}  // namespace

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kNone: return "none";
    case StopReason::kRobotTouchesFixed: return "robot touches a fixed body";
    case StopReason::kSolverFailed: return "ODE's LCP solver failed";
    case StopReason::kOutOfBounds: return "out of the state bounds";
    case StopReason::kRejectedByValidator: return "rejected by the step validator";
    case StopReason::kDegenerate: return "degenerate contact or state";
    case StopReason::kDeadline: return "the planner's deadline passed";
  }
  return "?";
}

// --- PushPropagator ---------------------------------------------------------------------------

PushPropagator::PushPropagator(const Scene& scene, const StateSpace& space)
    : world_(scene), space_(space), step_size_(scene.world.ode_step * world_.substeps()) {
  check(space_.dimension() == world_.state_dimension(),
        "PushPropagator: the state space does not match the scene's movable bodies");
  for (const BodySpec& body : scene.bodies) is_fixed_.push_back(body.movable() ? 0 : 1);
  for (std::vector<Real>& x : scratch_)
    x.resize(static_cast<std::size_t>(world_.state_dimension()));
  out_of_bounds_.assign(static_cast<std::size_t>(world_.slot_count()), 0);
}

bool PushPropagator::robot_touches_fixed() const {
  // The robot is always the first participant of its contacts (see contacts.hpp).
  for (const Contact& c : world_.contacts())
    if (c.a == kRobotId && c.b >= 0 && is_fixed_[static_cast<std::size_t>(c.b)]) return true;
  return false;
}

bool PushPropagator::is_valid(StateView x) {
  if (!space_.within_bounds(x)) return false;
  world_.write_state(x);
  if (world_.degenerate() || robot_touches_fixed()) return false;
  return validator_ == nullptr || validator_->is_state_valid(x, world_.contacts());
}

void PushPropagator::check_bounds(StateView x, int slot) {
  bool in = true;
  for (int k = kBodyStateSize * slot, end = k + kBodyStateSize; k < end && in; ++k) {
    const auto i = static_cast<std::size_t>(k);
    in = x[i] >= space_.low(k) && x[i] <= space_.high(k);  // NaN is out
  }
  char& out = out_of_bounds_[static_cast<std::size_t>(slot)];
  out_count_ += (in ? 0 : 1) - out;
  out = in ? 0 : 1;
}

int PushPropagator::propagate_while_valid(StateView from, ControlView u, int steps,
                                          MutableStateView to, MutableStateView trajectory,
                                          const Deadline& deadline) {
  const std::size_t dim = scratch_[0].size();
  const int substeps = world_.substeps();
  // What the scratch states lack and which slots of the world are out of bounds are known from
  // the last propagation when nothing but this write has touched the world since: then only the
  // slots written can have changed.
  const bool known = trajectory.empty() && kept_version_ == world_.version();
  world_.write_state(from);
  last_stop_ = StopReason::kNone;
  kept_version_ = kUnknownVersion;  // until the end of a propagation that kept them
  // Without a trajectory the states after each step go to two scratch states taking turns, each
  // a full copy of the world's: both start as the state just written (as the world holds it),
  // and a step reads back only the slots that moved in it or in the step before (the slots
  // whose numbers the scratch state taking its turn lacks). Both are kept from one propagation
  // to the next: made the state written by reading the slots written and those each lacked at
  // the end of the last one (stale_), or, when unknown, every slot. The bounds are kept per slot
  // (out_of_bounds_) likewise, and after each step for the slots moved; the state is in bounds
  // when no slot is out.
  if (trajectory.empty()) {
    if (known) {
      for (std::size_t k = 0; k < 2; ++k) {
        world_.read_slots(stale_[k], scratch_[k]);
        world_.read_slots(world_.written_slots(), scratch_[k]);
      }
      for (int slot : world_.written_slots()) check_bounds(scratch_[0], slot);
    } else {
      world_.read_state(scratch_[0]);
      scratch_[1] = scratch_[0];
      for (int slot = 0; slot < world_.slot_count(); ++slot) check_bounds(scratch_[0], slot);
    }
    for (std::vector<int>& moved : moved_) moved.clear();
  }
  StateView before = from;  // the last valid state
  int valid = 0;
  int last = 0;  // the last step begun
  for (int j = 1; j <= steps; ++j) {
    // Step 1: integrate one propagation step, one ODE step after the other while the deadline
    // has not passed; the solver must have succeeded, the step must not be degenerate, and the
    // robot must not touch fixed geometry.
    last = j;
    std::vector<int>& moved = moved_[static_cast<std::size_t>(j % 2)];
    moved.clear();
    for (int s = 0; s < substeps && last_stop_ == StopReason::kNone; ++s) {
      if (deadline.stop_now()) {
        last_stop_ = StopReason::kDeadline;
        break;
      }
      const StepResult result = world_.step(u[0], u[1]);
      moved.insert(moved.end(), world_.moved_slots().begin(), world_.moved_slots().end());
      if (result == StepResult::kSolverFailed)
        last_stop_ = StopReason::kSolverFailed;
      else if (result != StepResult::kOk)  // stepped into, or refused, a degenerate configuration
        last_stop_ = StopReason::kDegenerate;
      else if (robot_touches_fixed())
        last_stop_ = StopReason::kRobotTouchesFixed;
    }
    // Step 2: the state must be finite and in bounds; Step 3: the validator must accept it. The
    // state is read out of ODE once, straight into the trajectory's slot when one is asked for
    // (the checks read it there), else into the scratch state taking its turn (see above; read
    // after a stop too, so that it stays what the world holds).
    MutableStateView after = trajectory.empty()
                                 ? MutableStateView(scratch_[static_cast<std::size_t>(j % 2)])
                                 : trajectory.subspan(static_cast<std::size_t>(j - 1) * dim, dim);
    bool in_bounds = false;
    if (trajectory.empty()) {
      world_.read_slots(moved_[0], after);
      world_.read_slots(moved_[1], after);
      for (int slot : moved) check_bounds(after, slot);
      in_bounds = out_count_ == 0;
    } else if (last_stop_ == StopReason::kNone) {
      world_.read_state(after);
      in_bounds = space_.within_bounds(after);
    }
    if (last_stop_ == StopReason::kNone) {
      if (!in_bounds)
        last_stop_ = StopReason::kOutOfBounds;
      else if (validator_ != nullptr &&
               !validator_->is_step_valid(before, after, world_.contacts()))
        last_stop_ = StopReason::kRejectedByValidator;
    }
    if (last_stop_ != StopReason::kNone) {
      if (last_stop_ != StopReason::kDeadline) ++stops_[static_cast<std::size_t>(last_stop_)];
      break;
    }
    valid = j;
    before = after;
  }
  std::copy(before.begin(), before.end(), to.begin());  // the last valid state
  if (trajectory.empty()) {
    // The scratch state of the last step begun holds the world's numbers; the other one lacks
    // the slots that step moved.
    const auto current = static_cast<std::size_t>(last % 2);
    stale_[current].clear();
    if (last == 0)
      stale_[1 - current].clear();
    else
      stale_[1 - current] = moved_[current];
    kept_version_ = world_.version();
  }
  return valid;
}

// --- PushSystem -------------------------------------------------------------------------------

PushSystem::PushSystem(const Scene& scene)
    : scene_(scene),
      space_(make_state_space(scene_)),
      controls_({scene_.planning.control_bounds[0], scene_.planning.control_bounds[0]},
                {scene_.planning.control_bounds[1], scene_.planning.control_bounds[1]}),
      goal_({0, 1}, {scene_.goal.position.x(), scene_.goal.position.y()}, scene_.goal.radius,
            {0, 1}, 2),
      propagator_(std::make_unique<PushPropagator>(scene_, *space_)) {
  start_ = world().initial_state();
  // The surroundings: the (x, y) of every movable body after the robot, weight 1 like the metric.
  std::vector<int> coords;
  for (int c = kBodyStateSize; c < space_->dimension(); c += kBodyStateSize) {
    coords.push_back(c);
    coords.push_back(c + 1);
  }
  if (!coords.empty()) {
    const StateBounds& b = scene_.bounds;
    std::vector<Real> low, high;
    for (std::size_t i = 0; i < coords.size(); i += 2) {
      low.insert(low.end(), {b.x[0], b.y[0]});
      high.insert(high.end(), {b.x[1], b.y[1]});
    }
    surroundings_ = std::make_unique<CoordinateProjection>(
        coords, std::vector<Real>(coords.size(), 1.0), std::move(low), std::move(high));
  }
}

Problem PushSystem::problem() {
  Problem p;
  p.state_space = space_.get();
  p.control_space = &controls_;
  p.propagator = propagator_.get();
  p.goal = &goal_;
  p.surroundings = surroundings_.get();
  p.start = start_;
  p.min_control_steps = scene_.planning.min_control_steps;
  p.max_control_steps = scene_.planning.max_control_steps;
  return p;
}

int PushSystem::state_offset(int body_index) const {
  const auto& movable = propagator_->world().movable_bodies();
  const auto it = std::find(movable.begin(), movable.end(), body_index);
  if (it == movable.end()) return -1;
  return kBodyStateSize * static_cast<int>(1 + (it - movable.begin()));
}

}  // namespace physplan::physics
