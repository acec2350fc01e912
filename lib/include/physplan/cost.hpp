// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The paper's criteria as costs a planner can optimise: each is a sum over a path's segments, so
/// that a tree node's cost is its parent's plus its segment's. The terms are defined once, here;
/// the metrics module sums the same terms over a re-simulated trajectory, so a planner's cost of
/// its path is the metric of its replay (tests/planners/test_sst.cpp checks it on real paths).
///
/// With p_k the robot's position after propagation step k (p_0 the start), f_i the force of
/// segment i, k_i its number of steps and dt one step [s]:
///
///   ```text
///   duration     sum_i k_i dt                                                  [s]
///   path_length  sum_k |p_k - p_(k-1)|                                         [L]
///   action       sum_i |f_i| (k_i dt) eps_i,  eps_i the arc length of segment i  [N s L]
///   smoothness   sum_k |p_k - 3 p_(k-1) + 3 p_(k-2) - p_(k-3)|^2 / dt^6 * dt,
///                over every step k with p_(k-3) on the path, across segment boundaries
///                (a segment's first three steps reach back into its parent's)        [L^2 / s^5]
///   work         sum_k |f_k . (p_k - p_(k-1))|: the mechanical work of the force, counted
///                positive whether it accelerates or brakes the robot                  [N L]
///   ```
///
/// Power, P = sum_i f_i . d_i / dt_i (d_i the displacement over segment i), is not an objective:
/// it is signed, negative where the force brakes the robot, so minimising it rewards pushing
/// against the motion, and a node's cost could exceed its descendants', which breaks the pruning
/// of cost-based planners (a dominated node may lead to a cheaper path). physplan reports power
/// as the paper defines it (metrics::power) and offers `work`, the absolute mechanical work, as
/// the energy-like cost: an actuator that cannot recover braking energy spends it.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "physplan/types.hpp"

namespace physplan {

/// A criterion a planner can minimise, each a sum of the terms in the table above.
enum class Objective {
  kDuration,    ///< duration [s]
  kPathLength,  ///< the robot's path length [L]
  kAction,      ///< action [N s L]
  kSmoothness,  ///< smoothness, the squared jerk integrated [L^2 / s^5]
  kWork,        ///< the absolute mechanical work [N L]
};
/// Every objective, in the order of the enum (for loops and messages).
inline constexpr std::array<Objective, 5> kObjectives{Objective::kDuration, Objective::kPathLength,
                                                      Objective::kAction, Objective::kSmoothness,
                                                      Objective::kWork};

/// "duration", "path_length", "action", "smoothness", "work".
std::string_view to_string(Objective objective);
/// The objective of that name; anything else throws std::invalid_argument naming `field` and the
/// known names ("power" with the reason it is not one).
Objective parse_objective(std::string_view text, const std::string& field = "objective");

/// Where the robot's position and force live: state coordinates of x and y, control axes of fx
/// and fy. The defaults fit both the point mass and the push world (robot first).
struct RobotLayout {
  int x = 0;   ///< the state coordinate of the robot's x
  int y = 1;   ///< ... of its y
  int fx = 0;  ///< the control axis of the force's x
  int fy = 1;  ///< ... of its y
};

/// A position of the robot in the plane.
struct Point {
  /// Its coordinates [L].
  ///@{
  Real x = 0.0, y = 0.0;
  ///@}
};

/// The terms, shared by the planners' costs and the metrics (the same arithmetic, so both agree
/// to the last bit where they sum in the same order).
namespace terms {

/// |p1 - p0|: one step's share of path length and arc length.
inline Real step_length(Point p0, Point p1) { return std::hypot(p1.x - p0.x, p1.y - p0.y); }
/// |f| (k dt) eps: a segment's action.
inline Real segment_action(Real fx, Real fy, Real seconds, Real arc_length) {
  return std::hypot(fx, fy) * seconds * arc_length;
}
/// f . d / (k dt): a segment's power, signed.
inline Real segment_power(Real fx, Real fy, Point from, Point to, Real seconds) {
  return (fx * (to.x - from.x) + fy * (to.y - from.y)) / seconds;
}
/// |j_k|^2 dt with j_k = (p_k - 3 p_(k-1) + 3 p_(k-2) - p_(k-3)) / dt^3: one step's smoothness.
inline Real step_smoothness(Point p, Point p1, Point p2, Point p3, Real dt) {
  const Real dt3 = dt * dt * dt;
  const Real jx = (p.x - 3 * p1.x + 3 * p2.x - p3.x) / dt3;
  const Real jy = (p.y - 3 * p1.y + 3 * p2.y - p3.y) / dt3;
  return (jx * jx + jy * jy) * dt;
}
/// |f . (p1 - p0)|: one step's absolute mechanical work.
inline Real step_work(Real fx, Real fy, Point p0, Point p1) {
  return std::fabs(fx * (p1.x - p0.x) + fy * (p1.y - p0.y));
}

}  // namespace terms

/// What a segment's cost needs from the path before it: the robot's last three positions (the
/// third difference reaches three steps back), fewer near the start.
struct PathTail {
  std::array<Point, 3> p{};  ///< p[0] the path's last position, p[1] and p[2] the two before it
  int count = 0;             ///< how many of p[] lie on the path: 1 at the start, at most 3

  /// Extends the path by position `q` (the oldest of three drops out).
  void push(Point q) {
    p[2] = p[1];
    p[1] = p[0];
    p[0] = q;
    if (count < 3) ++count;
  }
};

/// The cost of segments under one objective, as a planner computes it on what its propagation
/// produced.
class PathCost {
 public:
  /// `dt`: the propagation step [s]; `state_dimension`: the length of one state.
  PathCost(Objective objective, RobotLayout layout, Real dt, int state_dimension);

  /// The objective whose cost segment() computes.
  Objective objective() const { return objective_; }
  /// The tail of the path that is only its start state.
  PathTail start(StateView x_start) const;
  /// The cost of one segment: control `u` applied for `steps` steps from the end of the path
  /// `before` describes, through `trajectory` (the state after step j, 1-based, at
  /// trajectory[(j-1) * state_dimension], as Propagator::propagate_while_valid writes it).
  /// Writes the tail of the extended path to `after` (which may be `before`). Allocates nothing.
  Real segment(const PathTail& before, ControlView u, StateView trajectory, int steps,
               PathTail& after) const;

 private:
  Point position(StateView trajectory, int step) const;  ///< after step `step`, 1-based

  Objective objective_;
  RobotLayout layout_;
  Real dt_;
  int dim_;
};

}  // namespace physplan
