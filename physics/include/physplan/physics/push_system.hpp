// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The push system: a scene made into a planning problem. It owns the state space (13 numbers per
/// movable body, robot first: see world.hpp), the control space (the planar force fx, fy on the
/// robot), the goal (the robot's centre in the goal disc), and the propagator over an ODE World,
/// and hands out physplan::Problem values that refer to them.
///
///   ```
///   physics::PushSystem system(physics::load_scene("bench/scenes/paper_a.yaml"));
///   physplan::Rrt rrt(system.problem(), {.goal_bias = system.scene().planning.goal_bias});
///   ```
///
/// Propagation, one propagation step at a time: write the full state into ODE, then for each ODE
/// step (unless the planner's deadline has passed: then the propagation ends before it) apply the
/// control force to the robot, step with the current contacts, read back; then physics' own
/// checks, in this order:
///   1. ODE's LCP solver failed, the step was degenerate (input ODE would abort on: see
///      World::step's StepResult), or the robot touches a fixed body; checked at every ODE step,
///   2. a number is NaN or infinite, or any body is out of the state bounds,
///   3. the StepValidator, if one is plugged in (the knowledge module's rules).
/// The first failing step is not taken, and propagation stops there.
///
/// The distance and the projection are the robot's (x, y), as in the paper's setup (KPIECE's
/// projection and SyCLoP's decomposition both use it).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "physplan/control_space.hpp"
#include "physplan/goal.hpp"
#include "physplan/physics/contacts.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/physics/world.hpp"
#include "physplan/problem.hpp"
#include "physplan/propagator.hpp"
#include "physplan/state_space.hpp"

namespace physplan::physics {

/// The hook the knowledge module plugs into: called for every propagation step that passed
/// physics' own checks. `contacts` are those at `after`, the ones that will act on the next step;
/// together with is_state_valid on the starting state, every contact that ever acts on a body is
/// seen once before it acts.
class StepValidator {
 public:
  virtual ~StepValidator() = default;
  /// Whether the step from `before` to `after`, with `contacts` at `after`, is allowed.
  virtual bool is_step_valid(StateView before, StateView after,
                             std::span<const Contact> contacts) = 0;
  /// A state on its own (the start). Accepts everything unless overridden.
  virtual bool is_state_valid(StateView /*x*/, std::span<const Contact> /*contacts*/) {
    return true;
  }
};

/// Why the last propagation stopped early.
enum class StopReason {
  kNone,
  kRobotTouchesFixed,
  kSolverFailed,  ///< ODE's LCP solver gave up on this step: its result is not physics
  kOutOfBounds,
  kRejectedByValidator,
  kDegenerate,  ///< a contact without a unit normal, or a state ODE cannot integrate (world.hpp)
  kDeadline,    ///< the planner's deadline passed: the step was not finished (not a refusal)
};
/// A short phrase for messages: "robot touches a fixed body", ...
const char* to_string(StopReason reason);
/// stops() has an entry per reason from kNone (always 0) to kDegenerate: those that refuse a step.
inline constexpr int kCountedStopReasons = static_cast<int>(StopReason::kDegenerate) + 1;

/// The push world as a propagator: ODE steps under the control force, then physics' checks and
/// the validator (the steps in push_system.hpp).
class PushPropagator final : public Propagator {
 public:
  /// The world is built from `scene`; `space` gives the bounds to check (it must outlive this).
  PushPropagator(const Scene& scene, const StateSpace& space);

  /// Checks `deadline` before every ODE step (see the steps above).
  int propagate_while_valid(StateView from, ControlView u, int steps, MutableStateView to,
                            MutableStateView trajectory = {},
                            const Deadline& deadline = {}) override;
  bool is_valid(StateView x) override;
  Real step_size() const override { return step_size_; }

  /// Not owned; null removes it.
  void set_validator(StepValidator* validator) { validator_ = validator; }
  /// The validator plugged in (null: none), and why the last propagation stopped.
  ///@{
  StepValidator* validator() const { return validator_; }
  StopReason last_stop_reason() const { return last_stop_; }
  ///@}
  /// Steps refused, per reason (index: StopReason; kDeadline refuses nothing and is not
  /// counted), since construction.
  const std::array<std::int64_t, kCountedStopReasons>& stops() const { return stops_; }

  /// The World the propagation runs in.
  ///@{
  World& world() { return world_; }
  const World& world() const { return world_; }
  ///@}

 private:
  bool robot_touches_fixed() const;
  void check_bounds(StateView x, int slot);  ///< out_of_bounds_ of slot, from its numbers in x

  World world_;
  const StateSpace& space_;
  StepValidator* validator_ = nullptr;
  Real step_size_;
  std::vector<char> is_fixed_;                ///< per scene body
  std::array<std::vector<Real>, 2> scratch_;  ///< states after a step, taking turns (no trajectory)
  std::array<std::vector<int>, 2> moved_;     ///< the slots each scratch state's step moved
  std::array<std::vector<int>, 2> stale_;     ///< the slots each scratch state lacks, at the end
  /// Per slot, whether the world's numbers are out of the bounds, and how many are.
  std::vector<char> out_of_bounds_;
  int out_count_ = 0;
  static constexpr std::uint64_t kUnknownVersion = ~std::uint64_t{0};
  /// The world's version() at the end of the last propagation without a trajectory: the
  /// scratch states (but for stale_) and out_of_bounds_ are then the world's.
  std::uint64_t kept_version_ = kUnknownVersion;
  StopReason last_stop_ = StopReason::kNone;
  std::array<std::int64_t, kCountedStopReasons> stops_{};
};

/// A scene made into a planning problem: it owns the spaces, the goal and the propagator, and
/// every Problem it hands out points into it.
class PushSystem {
 public:
  /// Builds the spaces, the goal and the propagator from `scene` (copied).
  explicit PushSystem(const Scene& scene);
  PushSystem(const PushSystem&) = delete;  ///< problems point into it
  PushSystem& operator=(const PushSystem&) = delete;

  /// The scene, the parts it was built into, and the world the propagator steps.
  ///@{
  const Scene& scene() const { return scene_; }
  const StateSpace& state_space() const { return *space_; }
  const ControlSpace& control_space() const { return controls_; }
  const BallGoal& goal() const { return goal_; }
  PushPropagator& propagator() { return *propagator_; }
  World& world() { return propagator_->world(); }
  ///@}
  /// The scene's initial state (everything at rest at its pose), canonical.
  const std::vector<Real>& start() const { return start_; }

  /// Start, goal, spaces, propagator; control durations from the scene's planning defaults;
  /// as surroundings the (x, y) of every movable body.
  Problem problem();

  /// Where a body's 13 numbers start in a state, or -1 for a fixed body. The robot is at 0.
  int state_offset(int body_index) const;
  /// Plugs a validator (e.g. knowledge::RuleSet) into the propagator; not owned, null removes it.
  void set_validator(StepValidator* validator) { propagator_->set_validator(validator); }

 private:
  Scene scene_;
  std::unique_ptr<StateSpace> space_;
  ControlSpace controls_;
  BallGoal goal_;
  std::unique_ptr<PushPropagator> propagator_;
  std::vector<Real> start_;
  /// Problem::surroundings: every movable body's (x, y); null without movable bodies.
  std::unique_ptr<CoordinateProjection> surroundings_;
};

}  // namespace physplan::physics
