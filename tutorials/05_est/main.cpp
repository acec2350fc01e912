// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 05: EST and milestone density.
//
// Drives physplan::Est one step() at a time on the narrow passage, reads its density estimate
// (a grid of cells over the robot's x, y, each milestone weighted by 1 / the milestones around
// it), measures on a frozen copy of the tree that sparse milestones really are drawn more often,
// and draws the milestones over the grid shaded by neighbour count into 05_est.svg.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "physplan/planners/est.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Index;
using physplan::Real;

namespace {

// [tutorial:freeze]
// Forwards to the point mass's propagator until frozen; frozen, every motion fails before its
// first step, so EST's tree stops growing and each step() is one more draw from a fixed
// selection distribution.
class FreezablePropagator final : public physplan::Propagator {
 public:
  explicit FreezablePropagator(physplan::Propagator& inner) : inner_(inner) {}
  int propagate_while_valid(physplan::StateView from, physplan::ControlView u, int steps,
                            physplan::MutableStateView to, physplan::MutableStateView trajectory,
                            const physplan::Deadline& deadline) override {
    if (!frozen) return inner_.propagate_while_valid(from, u, steps, to, trajectory, deadline);
    std::copy(from.begin(), from.end(), to.begin());
    return 0;
  }
  bool is_valid(physplan::StateView x) override { return inner_.is_valid(x); }
  Real step_size() const override { return inner_.step_size(); }
  bool frozen = false;

 private:
  physplan::Propagator& inner_;
};
// [/tutorial:freeze]

}  // namespace

int main() {
  // [tutorial:setup]
  pm::PointMassSystem system(pm::narrow_passage());
  FreezablePropagator propagator(system.propagator());
  physplan::Problem problem = system.problem();
  problem.propagator = &propagator;  // the same physics, until we freeze it in section 4
  physplan::EstSettings settings;    // goal_bias 0.05, a 20 x 20 density grid
  settings.seed = 3;
  physplan::Est est(problem, settings);
  // [/tutorial:setup]

  // [tutorial:grow]
  // step() is one iteration: select a milestone by density, apply a random control for a random
  // duration, keep the valid end as a new milestone. Look at the estimate now and then.
  constexpr std::int64_t kMaxIterations = 20000;
  while (est.counters().iterations < kMaxIterations &&
         est.step() == physplan::StepOutcome::kContinue) {
    const std::int64_t i = est.counters().iterations;
    if (i == 100 || i == 1000) {
      std::printf("after %4lld iterations: %4d milestones in %3d cells\n",
                  static_cast<long long>(i), est.tree().size(), est.grid().size());
    }
  }
  const physplan::PlannerResult result = est.result();
  const physplan::EstCounters& est_only = est.est_counters();
  std::printf("status: %s after %lld iterations: %d milestones in %d cells\n",
              std::string(to_string(result.status)).c_str(),
              static_cast<long long>(result.counters.iterations), est.tree().size(),
              est.grid().size());
  std::printf("selections: %lld by density, %lld goal-biased; %lld expansions too short to keep\n",
              static_cast<long long>(est_only.density_selections),
              static_cast<long long>(est_only.goal_selections),
              static_cast<long long>(est_only.short_expansions));
  const physplan::ReplayReport report = physplan::replay(problem, result.path);
  std::printf("replay: %s\n", report.ok() ? "reaches the goal" : "FAILS");
  // [/tutorial:grow]

  // [tutorial:density]
  // The estimate, cell by cell: milestones_in(c), neighbourhood_count(c) (the milestones in c and
  // its 4 axis-neighbours) and cell_probability(c), the chance that a density draw picks c.
  const physplan::Grid& grid = est.grid();
  Index sparse = 0, dense = 0;  // the cells with the fewest and the most milestones around
  Real total = 0.0;
  for (Index c = 0; c < grid.size(); ++c) {
    if (est.neighbourhood_count(c) < est.neighbourhood_count(sparse)) sparse = c;
    if (est.neighbourhood_count(c) > est.neighbourhood_count(dense)) dense = c;
    total += est.cell_probability(c);
  }
  std::printf("cell probabilities sum to %.6f\n", total);
  for (const Index c : {sparse, dense}) {
    const physplan::CellCoord& at = grid.coord(c);
    std::printf("%s cell (%d, %d): %d in it, %d around, so each of its milestones weighs 1/%d\n",
                c == sparse ? "sparsest" : "densest ", at[0], at[1], est.milestones_in(c),
                est.neighbourhood_count(c), est.neighbourhood_count(c));
  }
  // [/tutorial:density]

  // [tutorial:measure]
  // A second EST with the same seed grows the same tree; stop it one iteration short of the goal,
  // freeze the physics and let it draw 100 000 times.
  physplan::Est frozen(problem, settings);
  frozen.solve({.max_iterations = result.counters.iterations - 1});
  propagator.frozen = true;
  const Index cells = frozen.grid().size();
  std::vector<std::int64_t> before(static_cast<std::size_t>(cells));
  for (Index c = 0; c < cells; ++c) before[c] = frozen.cell_selections(c);
  const std::int64_t draws_before = frozen.est_counters().density_selections;
  frozen.solve({.max_iterations = 100000});
  const auto draws = static_cast<Real>(frozen.est_counters().density_selections - draws_before);
  std::vector<Real> drawn(static_cast<std::size_t>(cells));  // each cell's draws while frozen
  for (Index c = 0; c < cells; ++c)
    drawn[c] = static_cast<Real>(frozen.cell_selections(c) - before[c]);

  // Each cell's count is binomial: within four standard deviations of its probability's share.
  bool as_predicted = true;
  for (Index c = 0; c < cells; ++c) {
    const Real p = frozen.cell_probability(c);
    as_predicted &= std::abs(drawn[c] - p * draws) <= 4.0 * std::sqrt(draws * p * (1 - p)) + 1;
  }

  // Sparse cells (at most kSparse milestones around) against dense ones (at least kDense).
  constexpr Index kSparse = 10, kDense = 50;
  struct Class {
    std::string name;
    Index cells = 0, milestones = 0;
    Real drawn = 0.0, predicted = 0.0;  // shares of the draws
  } sparse_cells{"sparse cells (<= " + std::to_string(kSparse) + " around)"},
      dense_cells{"dense  cells (>= " + std::to_string(kDense) + " around)"};
  for (Index c = 0; c < cells; ++c) {
    const Index around = frozen.neighbourhood_count(c);
    if (around > kSparse && around < kDense) continue;
    Class& k = around <= kSparse ? sparse_cells : dense_cells;
    ++k.cells;
    k.milestones += frozen.milestones_in(c);
    k.drawn += drawn[c] / draws;
    k.predicted += frozen.cell_probability(c);
  }
  const Index milestones = frozen.tree().size();
  std::printf("\nfrozen at %d milestones in %d cells, %.0f density draws:\n", milestones, cells,
              draws);
  for (const Class& k : {sparse_cells, dense_cells}) {
    std::printf(
        "%s: %3d cells, %4.1f %% of the milestones, drawn %4.1f %% of the time "
        "(predicted %4.1f %%)\n",
        k.name.c_str(), k.cells, 100.0 * k.milestones / milestones, 100.0 * k.drawn,
        100.0 * k.predicted);
  }
  // Per milestone: a class's share of the draws over its number of milestones.
  const Real measured =
      (sparse_cells.drawn / sparse_cells.milestones) / (dense_cells.drawn / dense_cells.milestones);
  const Real predicted = (sparse_cells.predicted / sparse_cells.milestones) /
                         (dense_cells.predicted / dense_cells.milestones);
  std::printf("a sparse milestone is drawn %.1fx as often as a dense one (predicted %.1fx)\n",
              measured, predicted);
  std::printf("each of the %d cells drawn as often as its probability predicts: %s\n", cells,
              as_predicted ? "yes" : "no");
  // [/tutorial:measure]

  // [tutorial:picture]
  // Each occupied cell shaded by its neighbourhood count (dark: many milestones around, each of
  // them rarely drawn), the milestones on top, then the scene again so the cells do not hide it.
  const pm::Scene& scene = system.scene();
  physplan::Svg svg = pm::draw_scene(scene);
  const Real size = grid.cell_size(0);  // 0.5 m: the projection's 10 m over 20 cells
  const auto corner = [&](Index c) {
    return std::pair<Real, Real>{grid.coord(c)[0] * size, grid.coord(c)[1] * size};
  };
  const auto shade = [&](Index around) {
    const Real opacity = 0.08 + 0.8 * around / est.neighbourhood_count(dense);
    return R"(fill="#1d3557" fill-opacity=")" + std::to_string(opacity) + R"(" stroke="none")";
  };
  for (Index c = 0; c < grid.size(); ++c) {
    const auto [x, y] = corner(c);
    svg.rect(x, y, x + size, y + size, shade(est.neighbourhood_count(c)));
  }
  const physplan::Tree& tree = est.tree();
  for (Index i = 0; i < tree.size(); ++i)
    svg.circle(tree.state(i)[0], tree.state(i)[1], 0.035, R"(fill="#e76f51")");
  for (const pm::Box& b : scene.obstacles)
    svg.rect(b.x_min, b.y_min, b.x_max, b.y_max, R"(fill="#777" stroke="none")");
  svg.circle(scene.start[0], scene.start[1], 0.12, R"(fill="#2a9d3a")");
  std::vector<std::pair<Real, Real>> points;
  for (int i = 0; i <= result.path.segment_count(); ++i)
    points.emplace_back(result.path.state(i)[0], result.path.state(i)[1]);
  svg.polyline(points, R"(stroke="#d62828" stroke-width="2.5")");
  for (const Index c : {sparse, dense}) {  // the two cells printed above, outlined
    const auto [x, y] = corner(c);
    svg.rect(x, y, x + size, y + size, R"(fill="none" stroke="#000" stroke-width="1.5")");
    svg.text(x + size + 0.1, y + 0.1, "1/" + std::to_string(est.neighbourhood_count(c)));
  }
  // The legend: the shades of a few neighbourhood counts.
  svg.text(5.6, 2.5, "milestones around a cell;");
  svg.text(5.6, 2.1, "each of its milestones weighs 1 / that");
  const Index legend[] = {3, 25, 50, 75, 100};
  for (int k = 0; k < 5; ++k) {
    const Real x = 5.6 + 0.8 * k;
    svg.rect(x, 1.2, x + 0.5, 1.7, shade(legend[k]));
    svg.text(x, 0.8, std::to_string(legend[k]));
  }
  svg.save("05_est.svg");
  std::printf("wrote 05_est.svg\n");
  // [/tutorial:picture]
  return result.solved() && report.ok() && as_predicted ? 0 : 1;
}
