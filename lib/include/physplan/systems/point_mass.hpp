// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The teaching system: a planar point mass driven by a bounded force among box obstacles.
///
///   ```text
///   state   x = (x, y, vx, vy)          [m, m, m/s, m/s]
///   control u = (fx, fy)                [N], each in [-max_force, max_force]
///   dynamics  m * (d/dt)(vx, vy) = (fx, fy)
///   ```
///
/// A control is constant over a step of dt seconds, so each step is integrated exactly:
///   ```text
///   p' = p + v dt + a dt^2 / 2,   v' = v + a dt,   a = u / m.
///   ```
/// A step is valid when its end state is within the bounds (the velocity bound included) and the
/// straight chord from its start to its end misses every obstacle (the true arc deviates from the
/// chord by at most a dt^2 / 8, a few millimetres here).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "physplan/problem.hpp"
#include "physplan/svg.hpp"

namespace physplan::point_mass {

/// An axis-aligned box obstacle [x_min, x_max] x [y_min, y_max], in metres.
struct Box {
  /// The corners.
  ///@{
  Real x_min, y_min, x_max, y_max;
  ///@}
  /// Whether (x, y) lies in the box, its border included.
  bool contains(Real x, Real y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

/// A point-mass scene: the room, the limits, the start, the goal and the obstacles.
struct Scene {
  /// The scene's name: "open_field", "narrow_passage", or "custom" for one of your own.
  std::string name = "custom";
  ///@{
  Real x_min = 0.0, x_max = 10.0, y_min = 0.0, y_max = 10.0;  ///< the room [m]
  ///@}
  Real max_speed = 2.0;        ///< |vx|, |vy| <= max_speed [m/s]
  Real max_force = 1.0;        ///< |fx|, |fy| <= max_force [N]
  Real mass = 1.0;             ///< [kg]
  Real step_size = 0.1;        ///< dt of one propagation step [s]
  int min_control_steps = 1;   ///< a control lasts min..max steps
  int max_control_steps = 10;  ///< >= min_control_steps
  Real velocity_weight = 0.5;  ///< weight of velocities in the distance (positions weigh 1)
  std::array<Real, 2> start{1.0, 1.0};  ///< at rest
  /// The centre of the goal ball [m].
  std::array<Real, 2> goal{9.0, 9.0};
  Real goal_radius = 0.5;  ///< the goal: position within this radius of `goal`, any velocity
  /// Boxes the point mass may not touch.
  std::vector<Box> obstacles;

  /// Throws std::invalid_argument naming the field (non-positive mass, start inside a box, ...).
  void validate() const;
};

/// An open room with three boxes.
Scene open_field();
/// A wall across the room with one gap 0.8 m wide.
Scene narrow_passage();
/// Looks a scene up by name ("open_field", "narrow_passage"); throws naming the known ones.
Scene scene_by_name(const std::string& name);

/// Exact integration of the point mass, with the chord test for obstacles.
class PointMassPropagator final : public Propagator {
 public:
  /// The scene must outlive the propagator.
  explicit PointMassPropagator(const Scene& scene) : scene_(scene) {}
  /// Ignores the deadline: a step costs nanoseconds (see propagator.hpp).
  int propagate_while_valid(StateView from, ControlView u, int steps, MutableStateView to,
                            MutableStateView trajectory = {},
                            const Deadline& deadline = {}) override;
  bool is_valid(StateView x) override;
  Real step_size() const override { return scene_.step_size; }
  /// Whether the chord from (x0, y0) to (x1, y1) misses every obstacle.
  bool segment_is_free(Real x0, Real y0, Real x1, Real y1) const;

 private:
  const Scene& scene_;
};

/// Owns the spaces, the propagator and the goal of one scene, and hands out the Problem.
class PointMassSystem {
 public:
  /// Builds the spaces, the propagator, the goal and the projection of `scene` (validated).
  explicit PointMassSystem(Scene scene);
  PointMassSystem(const PointMassSystem&) = delete;
  PointMassSystem& operator=(const PointMassSystem&) = delete;

  /// The scene, the parts it was built into, and a problem over them (start at rest, the scene's
  /// control durations, position_projection() as the projection).
  ///@{
  const Scene& scene() const { return scene_; }
  Problem problem();
  const StateSpace& state_space() const { return state_space_; }
  const ControlSpace& control_space() const { return control_space_; }
  PointMassPropagator& propagator() { return propagator_; }
  const BallGoal& goal() const { return goal_; }
  ///@}
  /// The position (x, y): the projection of EST, KPIECE and SyCLoP's decomposition.
  const CoordinateProjection& position_projection() const { return position_; }

 private:
  Scene scene_;
  StateSpace state_space_;
  ControlSpace control_space_;
  PointMassPropagator propagator_;
  BallGoal goal_;
  CoordinateProjection position_;
};

/// Draws the room, the obstacles, the start and the goal; returns the canvas to draw more on.
Svg draw_scene(const Scene& scene, int width_px = 600);

}  // namespace physplan::point_mass
