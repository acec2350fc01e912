// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The paper's evaluation criteria (Muhayyuddin, Akbari, Rosell, ROBOT 2015, section 3), computed
/// exactly on a re-simulated Trajectory. Units: forces in N, times in s, lengths in the scene's
/// unit L (the paper's scenes use nominal millimetres; the point mass uses metres).
///
///   ```text
///   action      A = sum_i |f_i| dt_i eps_i        [N s L]
///               f_i the force of segment i, dt_i its duration, eps_i the distance the robot
///               covers in it (arc length over the recorded steps).
///   power       P = sum_i (f_i . d_i) / dt_i      [N L / s]
///               d_i the robot's displacement vector over segment i.
///   smoothness  S = integral of |jerk|^2 dt       [L^2 / s^5]
///               jerk by the third backward difference of the position at the propagation
///               step: j_k = (p_k - 3 p_{k-1} + 3 p_{k-2} - p_{k-3}) / dt^3, summed as
///               S = sum_k |j_k|^2 dt over every k where the four positions exist. Where the
///               force switches, the true jerk is impulsive (a Dirac); the finite difference
///               turns each switch of size delta a = |delta f| / m into spikes that add about
///               delta a^2 / dt to S (delta a^2 / (2 dt) under the point mass's exact integrator,
///               which spreads it over two windows; delta a^2 / dt under ODE's semi-implicit
///               Euler, one window). So S grows with the number and size of force switches and
///               scales as 1/dt: compare S only at one dt.
///   work        W = sum_k |f_k . (p_k - p_(k-1))|  [N L]
///               the absolute mechanical work: the cost-like counterpart of power, which is
///               signed (physplan/cost.hpp says why power is not an objective).
///   also        duration [s], robot path length [L], number of segments.
///   ```
///
/// Each is a sum of the terms in physplan/cost.hpp, which the planners' costs sum too.
#pragma once

#include "physplan/metrics/trajectory.hpp"

namespace physplan::metrics {

/// The criteria of the file comment, each on a recorded trajectory: action [N s L], power [N L /
/// s], smoothness [L^2 / s^5], work [N L], duration [s] and the robot's path length [L].
///@{
Real action(const Trajectory& t);
Real power(const Trajectory& t);
Real smoothness(const Trajectory& t);
Real work(const Trajectory& t);
Real duration(const Trajectory& t);
Real path_length(const Trajectory& t);
///@}

/// The metric of an objective (physplan/cost.hpp): what a planner optimising it measures as the
/// cost of its path, computed on the re-simulated trajectory.
Real measure(Objective objective, const Trajectory& t);

/// Every criterion of one trajectory, and its number of segments.
struct Summary {
  /// The criteria, as the functions above compute them.
  ///@{
  Real action = 0.0, power = 0.0, smoothness = 0.0, work = 0.0;
  Real duration = 0.0, path_length = 0.0;
  ///@}
  int segments = 0;  ///< path segments
};
/// The Summary of `t`.
Summary summarise(const Trajectory& t);

}  // namespace physplan::metrics
