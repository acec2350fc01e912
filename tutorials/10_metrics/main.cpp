// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 10: metrics on a trajectory. Plans on the point mass and on the paper's scene (a),
// re-simulates each solution with metrics::record and prints the paper's criteria with their
// units, checks action and power of a hand-made constant-force segment against the closed form,
// draws the point mass's trajectory coloured by speed with its jerk spikes into 10_metrics.svg,
// and compares two planners over a few seeds with summary statistics and a Mann-Whitney test.
// See README.md beside this file for the walk-through.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "physplan/metrics/metrics.hpp"
#include "physplan/metrics/summary.hpp"
#include "physplan/metrics/trajectory.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/systems/point_mass.hpp"

namespace metrics = physplan::metrics;
namespace pm = physplan::point_mass;
namespace pp = physplan::physics;
using physplan::Real;

namespace {

// [tutorial:print]
// The criteria of one trajectory, in the units of its scene (L: metres or millimetres).
void print_summary(const metrics::Trajectory& t, const char* L) {
  const metrics::Summary s = metrics::summarise(t);
  std::printf("  %d segments, %d steps of %.2f s, every step valid on replay: %s\n", s.segments,
              t.steps(), t.dt, t.all_steps_valid ? "yes" : "no");
  std::printf("  duration    %10.2f s\n", s.duration);
  std::printf("  path length %10.2f %s\n", s.path_length, L);
  std::printf("  action      %10.2f N s %s\n", s.action, L);
  std::printf("  power       %10.2f N %s/s\n", s.power, L);
  std::printf("  smoothness  %10.4g %s^2/s^5\n", s.smoothness, L);
}
// [/tutorial:print]

// A colour for f in [0, 1]: blue, green, orange, red.
std::string ramp(Real f) {
  const Real stops[4][3] = {{44, 123, 182}, {26, 150, 65}, {240, 140, 0}, {215, 25, 28}};
  const int i = std::min(2, static_cast<int>(3 * f));
  const Real w = std::clamp(3 * f - i, 0.0, 1.0);
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x",
                static_cast<int>(std::lround((1 - w) * stops[i][0] + w * stops[i + 1][0])),
                static_cast<int>(std::lround((1 - w) * stops[i][1] + w * stops[i + 1][1])),
                static_cast<int>(std::lround((1 - w) * stops[i][2] + w * stops[i + 1][2])));
  return hex;
}

}  // namespace

int main() {
  // [tutorial:point_mass]
  // Plan on the point mass (tutorial 03's planner on tutorial 01's open field), then re-simulate
  // the solution: record() replays its controls from the start and keeps every step.
  pm::PointMassSystem mass(pm::open_field());
  const physplan::Problem mass_problem = mass.problem();
  physplan::Rrt mass_rrt(mass_problem, {.seed = 3});
  const physplan::PlannerResult mass_result = mass_rrt.solve({.max_iterations = 20000});
  const metrics::Trajectory mass_trajectory = metrics::record(mass_problem, mass_result.path);
  std::printf("point mass, open field, rrt seed 3: %s after %lld iterations\n",
              std::string(to_string(mass_result.status)).c_str(),
              static_cast<long long>(mass_result.counters.iterations));
  print_summary(mass_trajectory, "m");
  // [/tutorial:point_mass]

  // [tutorial:push_world]
  // The same on the paper's scene (a): the state is 13 numbers per body, but the robot comes
  // first, so the default RobotLayout (x, y = state 0, 1; fx, fy = control 0, 1) fits.
  pp::PushSystem push(pp::load_scene(std::string(PHYSPLAN_SCENE_DIR) + "/paper_a.yaml"));
  const physplan::Problem push_problem = push.problem();
  physplan::Rrt push_rrt(push_problem, {.goal_bias = push.scene().planning.goal_bias, .seed = 1});
  const physplan::PlannerResult push_result = push_rrt.solve({.max_iterations = 20000});
  const metrics::Trajectory push_trajectory = metrics::record(push_problem, push_result.path);
  std::printf("\npaper_a, rrt seed 1: %s after %lld iterations\n",
              std::string(to_string(push_result.status)).c_str(),
              static_cast<long long>(push_result.counters.iterations));
  print_summary(push_trajectory, push.scene().length_unit.c_str());
  // [/tutorial:push_world]

  // [tutorial:closed_form]
  // A hand-made path: one segment, force (0.6, 0.8) N (|F| = 1 N) for 10 steps (T = 1 s) from
  // rest. The mass (1 kg) covers eps = |F| T^2 / (2 m) in a straight line, so
  //   action A = |F| T eps,  power P = F . d / T = |F| eps / T,  smoothness S = 0 (no switch).
  physplan::ControlPath by_hand;
  by_hand.state_dimension = 4;
  by_hand.control_dimension = 2;
  by_hand.step_size = mass_problem.step_size();
  by_hand.states = mass_problem.start;  // (1, 1) at rest
  by_hand.controls = {0.6, 0.8};
  by_hand.steps = {10};
  std::vector<Real> end(4);  // the segment's end state, as a planner would store it
  mass.propagator().propagate_while_valid(mass_problem.start, by_hand.controls, 10, end);
  by_hand.states.insert(by_hand.states.end(), end.begin(), end.end());
  const metrics::Trajectory line = metrics::record(mass_problem, by_hand);
  const Real F = 1.0, T = 1.0, m = mass.scene().mass, eps = F * T * T / (2 * m);
  std::printf("\none segment of |F| = 1 N for 1 s from rest:\n");
  std::printf("  path length %.6f m, closed form %.6f m\n", metrics::path_length(line), eps);
  std::printf("  action %.6f N s m, closed form %.6f N s m\n", metrics::action(line), F * T * eps);
  std::printf("  power %.6f N m/s, closed form %.6f N m/s\n", metrics::power(line), F * eps / T);
  std::printf("  smoothness %.6f m^2/s^5, closed form 0\n", metrics::smoothness(line));
  // [/tutorial:closed_form]

  // [tutorial:statistics]
  // A claim such as "KPIECE finds shorter solutions than RRT" needs more than one run each. Ten
  // seeds per planner on the narrow passage; per run the iterations it needed, and the duration
  // and action of its solution. A run that does not solve within the budget is a failure: its
  // values are NaN, which describe() and mann_whitney_u() skip.
  pm::PointMassSystem passage(pm::narrow_passage());
  const physplan::Problem passage_problem = passage.problem();
  constexpr int kSeeds = 10;
  const char* planners[2] = {"rrt", "kpiece"};
  const char* measures[3] = {"iterations", "duration [s]", "action [N s m]"};
  std::vector<Real> values[2][3];  // [planner][measure], one value per seed
  for (int p = 0; p < 2; ++p) {
    int solved = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      auto planner =
          physplan::make_planner(planners[p], passage_problem, {{"seed", std::to_string(seed)}});
      const physplan::PlannerResult result = planner->solve({.max_iterations = 20000});
      const Real nan = std::numeric_limits<Real>::quiet_NaN();
      const metrics::Trajectory run = metrics::record(passage_problem, result.path);
      solved += result.solved() ? 1 : 0;
      values[p][0].push_back(result.solved() ? static_cast<Real>(result.counters.iterations) : nan);
      values[p][1].push_back(result.solved() ? metrics::duration(run) : nan);
      values[p][2].push_back(result.solved() ? metrics::action(run) : nan);
    }
    const metrics::Rate rate = metrics::success_rate(solved, kSeeds);
    std::printf("%s%s solved %d of %d (95 %% CI %.0f-%.0f %%)\n", p == 0 ? "\n" : "", planners[p],
                rate.successes, rate.trials, 100 * rate.ci.low, 100 * rate.ci.high);
  }
  std::printf("%-15s %-24s %-24s %s\n", "median", "rrt [95 % CI]", "kpiece [95 % CI]",
              "Mann-Whitney U");
  for (int i = 0; i < 3; ++i) {
    char cell[2][48];
    for (int p = 0; p < 2; ++p) {
      const metrics::Statistics d = metrics::describe(values[p][i]);
      std::snprintf(cell[p], sizeof cell[p], "%.1f [%.1f, %.1f]", d.median, d.median_ci.low,
                    d.median_ci.high);
    }
    const metrics::UTest u = metrics::mann_whitney_u(values[0][i], values[1][i]);
    std::printf("%-15s %-24s %-24s U = %4.1f, p = %.4f (%s)\n", measures[i], cell[0], cell[1], u.u,
                u.p_value, u.exact ? "exact" : "normal approximation");
  }
  // [/tutorial:statistics]

  // [tutorial:picture]
  // The point mass's trajectory, each step coloured by its speed (blue slow, red fast); the force
  // of each segment as a grey arrow where it starts (0.5 m per N); and a ring at every step whose
  // jerk, the third difference of smoothness, is not zero: where the force switched.
  physplan::Svg svg = pm::draw_scene(mass.scene());
  const metrics::Trajectory& t = mass_trajectory;
  const int n = static_cast<int>(t.x.size());
  std::vector<Real> speed;  // of step k, from position k to k + 1
  for (int k = 0; k + 1 < n; ++k)
    speed.push_back(std::hypot(t.x[k + 1] - t.x[k], t.y[k + 1] - t.y[k]) / t.dt);
  const auto [slowest, fastest] = std::minmax_element(speed.begin(), speed.end());
  for (int k = 0; k + 1 < n; ++k) {
    const Real f = (speed[k] - *slowest) / (*fastest - *slowest);
    svg.line(t.x[k], t.y[k], t.x[k + 1], t.y[k + 1],
             "stroke=\"" + ramp(f) + "\" stroke-width=\"4\" stroke-linecap=\"round\"");
  }
  for (int i = 0; i < t.segments(); ++i) {
    const int k = t.segment_begin[i];
    svg.line(t.x[k], t.y[k], t.x[k] + 0.5 * t.fx[k], t.y[k] + 0.5 * t.fy[k],
             R"(stroke="#555" stroke-width="1.5")");
    svg.circle(t.x[k] + 0.5 * t.fx[k], t.y[k] + 0.5 * t.fy[k], 0.04, R"(fill="#555")");
  }
  const Real dt3 = t.dt * t.dt * t.dt;
  int spikes = 0;
  for (int k = 3; k < n; ++k) {
    const Real jx = (t.x[k] - 3 * t.x[k - 1] + 3 * t.x[k - 2] - t.x[k - 3]) / dt3;
    const Real jy = (t.y[k] - 3 * t.y[k - 1] + 3 * t.y[k - 2] - t.y[k - 3]) / dt3;
    const Real jerk = std::hypot(jx, jy);  // m/s^3
    if (jerk < 1e-6) continue;             // zero but for rounding: no switch here
    ++spikes;
    svg.circle(t.x[k - 1], t.y[k - 1], 0.05 * std::sqrt(jerk),
               R"(fill="none" stroke="#222" stroke-width="1")");
  }
  for (int i = 0; i < 10; ++i)  // the colour scale
    svg.rect(0.3 + 0.25 * i, 9.3, 0.55 + 0.25 * i, 9.6, "fill=\"" + ramp(i / 9.0) + "\"");
  char scale[96];
  std::snprintf(scale, sizeof scale, "speed %.2f to %.2f m/s", *slowest, *fastest);
  svg.text(2.9, 9.35, scale);
  svg.text(0.3, 8.9, "grey: force per segment; rings: jerk spikes");
  svg.save("10_metrics.svg");
  std::printf("\n%d steps with jerk, at %d force switches\nwrote 10_metrics.svg\n", spikes,
              t.segments() - 1);
  // [/tutorial:picture]
  return mass_result.solved() && mass_trajectory.all_steps_valid && push_result.solved() &&
                 push_trajectory.all_steps_valid
             ? 0
             : 1;
}
