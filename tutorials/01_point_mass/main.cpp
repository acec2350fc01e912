// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 01: states, controls and propagation on the point mass.
//
// Builds the teaching system, pushes the mass with a constant force one step at a time, checks
// the numbers against the closed form, watches a propagation stop before an obstacle, tries a few
// random controls, and draws it all into 01_point_mass.svg. README.md walks through it.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "physplan/rng.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Real;

namespace {

void print_row(Real t, const std::vector<Real>& x) {
  std::printf("%6.1f %8.4f %8.4f %9.4f %9.4f\n", t, x[0], x[1], x[2], x[3]);
}

// The (x, y) of each state in a flat array of point-mass states (4 numbers each), for drawing.
std::vector<std::pair<Real, Real>> positions(const std::vector<Real>& states) {
  std::vector<std::pair<Real, Real>> points;
  for (std::size_t i = 0; i + 3 < states.size(); i += 4)
    points.emplace_back(states[i], states[i + 1]);
  return points;
}

}  // namespace

int main() {
  // [tutorial:system]
  pm::PointMassSystem system(pm::open_field());
  const physplan::Problem problem = system.problem();
  const physplan::StateSpace& space = *problem.state_space;
  const physplan::ControlSpace& controls = *problem.control_space;
  physplan::Propagator& propagator = *problem.propagator;

  std::printf("state: %d numbers (%s, %s, %s, %s)\n", space.dimension(), space.name(0).c_str(),
              space.name(1).c_str(), space.name(2).c_str(), space.name(3).c_str());
  std::printf("control: %d numbers (fx, fy), each in [%g, %g] N\n", controls.dimension(),
              controls.low(0), controls.high(0));
  std::printf("one propagation step lasts dt = %g s\n", propagator.step_size());
  // [/tutorial:system]

  // [tutorial:step_by_step]
  const Real dt = propagator.step_size();
  std::vector<Real> x = problem.start;     // (x, y, vx, vy) = (1, 1, 0, 0): at rest
  const std::vector<Real> u = {1.0, 0.5};  // (fx, fy) in N, held constant
  std::vector<Real> next(4);
  std::vector<Real> trajectory = x;  // all the states, one after the other

  std::printf("\n     t        x        y        vx        vy\n");
  print_row(0.0, x);
  for (int k = 1; k <= 10; ++k) {
    propagator.propagate_while_valid(x, u, 1, next);  // one step of dt seconds
    x = next;
    trajectory.insert(trajectory.end(), x.begin(), x.end());
    print_row(k * dt, x);
  }
  // [/tutorial:step_by_step]

  // [tutorial:closed_form]
  // A constant force gives a constant acceleration a = u / m, so x(t) = x0 + a t^2 / 2.
  const Real t = 10 * dt;
  const Real a_x = u[0] / system.scene().mass;
  std::printf("\nt = %.1f s: x = %.4f m, closed form %.4f m\n", t, x[0],
              problem.start[0] + a_x * t * t / 2);
  std::printf("t = %.1f s: vx = %.4f m/s, closed form %.4f m/s\n", t, x[2], a_x * t);

  // Ten steps in one call give the same state, to the last bit.
  std::vector<Real> end(4);
  const int valid = propagator.propagate_while_valid(problem.start, u, 10, end);
  std::printf("one call of 10 steps: %d valid, same end state: %s\n", valid,
              end == x ? "yes" : "no");
  // [/tutorial:closed_form]

  // [tutorial:valid_prefix]
  const std::vector<Real> x_wall = {1.0, 4.5, 0.0, 0.0};  // left of the box [3, 4] x [2, 7]
  const std::vector<Real> push = {0.8, 0.0};              // towards it
  constexpr int kAsked = 30;
  std::vector<Real> stop(4), prefix(kAsked * 4);
  const int kept = propagator.propagate_while_valid(x_wall, push, kAsked, stop, prefix);
  std::printf(
      "\nasked for %d steps, %d were valid: stopped at x = %.3f m, before the box at x = 3 m\n",
      kAsked, kept, stop[0]);
  std::printf("is a state inside the box valid? %s\n",
              propagator.is_valid(std::vector<Real>{3.5, 4.5, 0.0, 0.0}) ? "yes" : "no");
  // [/tutorial:valid_prefix]

  // [tutorial:random_controls]
  physplan::Rng rng(7);  // seeded: the same "random" controls on every run
  constexpr int kSteps = 20;
  std::vector<Real> u_rand(2), fan_end(4), fan(kSteps * 4);
  std::vector<std::vector<Real>> fans;
  int stopped_early = 0;
  for (int i = 0; i < 12; ++i) {
    controls.sample_uniform(rng, u_rand);
    const int k = propagator.propagate_while_valid(problem.start, u_rand, kSteps, fan_end, fan);
    if (k < kSteps) ++stopped_early;
    std::vector<Real> motion = problem.start;
    motion.insert(motion.end(), fan.begin(), fan.begin() + 4 * k);
    fans.push_back(motion);
  }
  std::printf("\n12 random controls for %g s each from the start: %d stopped early\n", kSteps * dt,
              stopped_early);
  // [/tutorial:random_controls]

  // [tutorial:picture]
  physplan::Svg svg = pm::draw_scene(system.scene());
  for (const std::vector<Real>& motion : fans)
    svg.polyline(positions(motion), R"(stroke="#8fb3d9" stroke-width="1.5")");
  std::vector<Real> blocked = x_wall;
  blocked.insert(blocked.end(), prefix.begin(), prefix.begin() + 4 * kept);
  svg.polyline(positions(blocked), R"(stroke="#e07a00" stroke-width="2.5")");
  svg.circle(stop[0], stop[1], 0.1, R"(fill="#e07a00")");
  svg.polyline(positions(trajectory), R"(stroke="#d62828" stroke-width="3")");
  for (const auto& [px, py] : positions(trajectory)) svg.circle(px, py, 0.04, R"(fill="#d62828")");
  svg.text(4.4, 1.5, "10 steps of u = (1, 0.5)", R"(fill="#d62828")");
  svg.text(4.4, 1.1, "12 random controls, 2 s each", R"(fill="#5b8fc7")");
  svg.text(4.4, 0.7, std::to_string(kAsked) + " steps asked, " + std::to_string(kept) + " valid",
           R"(fill="#e07a00")");
  svg.save("01_point_mass.svg");
  std::printf("wrote 01_point_mass.svg\n");
  // [/tutorial:picture]
  return 0;
}
