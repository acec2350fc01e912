// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 06: KPIECE, projections and cells.
//
// Drives physplan::Kpiece one step() at a time on the narrow passage, counting interior and
// exterior cells and the chance of expanding an exterior one (the border fraction in effect),
// lists the most important cells with the five terms of their importance, and draws the cells
// (interior or exterior), the motions and the top cells into 06_kpiece.svg.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "physplan/planners/kpiece.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Index;
using physplan::Real;

namespace {

// [tutorial:sides]
// KPIECE keeps the cells that hold an expandable motion in two heaps: interior cells (all 4
// axis-neighbours occupied) and exterior cells, the frontier of the tree.
struct Sides {
  Index interior = 0, exterior = 0;
  Real exterior_share() const { return static_cast<Real>(exterior) / (interior + exterior); }
};

Sides count_sides(const physplan::Kpiece& kpiece) {
  Sides sides;
  for (Index c = 0; c < kpiece.grid().size(); ++c) {
    if (kpiece.expandable_motions(c) == 0) continue;  // in neither heap
    ++(kpiece.grid().is_interior(c) ? sides.interior : sides.exterior);
  }
  return sides;
}
// [/tutorial:sides]

}  // namespace

int main() {
  // [tutorial:setup]
  pm::PointMassSystem system(pm::narrow_passage());
  const physplan::Problem problem = system.problem();
  physplan::KpieceSettings settings;  // border_fraction 0.8, a 20 x 20 grid over (x, y)
  settings.seed = 3;
  physplan::Kpiece kpiece(problem, settings);
  // [/tutorial:setup]

  // [tutorial:grow]
  // Before each step, the chance that select_cell() takes an exterior cell is
  // max(border_fraction, exterior share). Add it up over the steps that did choose between the
  // two heaps (border_choices grew), to compare with how often the exterior heap won.
  constexpr std::int64_t kMaxIterations = 20000;
  Real expected_exterior = 0.0, variance = 0.0;  // of the number of exterior choices
  std::printf("iteration  cells  interior  exterior  exterior share  P(exterior)\n");
  for (;;) {
    const Sides sides = count_sides(kpiece);
    const std::int64_t choices = kpiece.kpiece_counters().border_choices;
    const std::int64_t i = kpiece.counters().iterations;
    if (i == 50 || i == 100 || i == 200 || i == 400 || i == 800)
      std::printf("%9lld  %5d  %8d  %8d  %13.0f %%  %9.0f %%\n", static_cast<long long>(i),
                  kpiece.grid().size(), sides.interior, sides.exterior,
                  100.0 * sides.exterior_share(),
                  100.0 * std::max(settings.border_fraction, sides.exterior_share()));
    if (i >= kMaxIterations || kpiece.step() == physplan::StepOutcome::kSolved) break;
    if (kpiece.kpiece_counters().border_choices > choices) {
      const Real p = std::max(settings.border_fraction, sides.exterior_share());
      expected_exterior += p;
      variance += p * (1.0 - p);
    }
  }
  const physplan::PlannerResult result = kpiece.result();
  const physplan::ReplayReport report = physplan::replay(problem, result.path);
  std::printf("status: %s after %lld iterations, replay: %s\n",
              std::string(to_string(result.status)).c_str(),
              static_cast<long long>(result.counters.iterations),
              report.ok() ? "reaches the goal" : "FAILS");
  // [/tutorial:grow]

  // [tutorial:cells]
  const physplan::KpieceCounters& kpiece_only = kpiece.kpiece_counters();
  const Sides sides = count_sides(kpiece);
  // Every control that lasted was cut at each cell boundary it crossed, one motion per piece.
  const std::int64_t controls = result.counters.propagations - kpiece_only.failed_expansions;
  std::printf(
      "%lld controls, cut at cell boundaries into %d motions, in %d cells: %d interior, "
      "%d exterior\n",
      static_cast<long long>(controls), kpiece.tree().size() - 1, kpiece.grid().size(),
      sides.interior, sides.exterior);
  std::printf("cell selections: %lld exterior, %lld interior, %lld goal-biased\n",
              static_cast<long long>(kpiece_only.exterior_selections),
              static_cast<long long>(kpiece_only.interior_selections),
              static_cast<long long>(kpiece_only.close_selections));
  const auto choices = static_cast<Real>(kpiece_only.border_choices);
  std::printf(
      "border fraction in effect: exterior won %lld of %lld choices (%.1f %%), "
      "expected %.1f %% +- %.1f %%\n",
      static_cast<long long>(kpiece_only.exterior_choices),
      static_cast<long long>(kpiece_only.border_choices),
      100.0 * static_cast<Real>(kpiece_only.exterior_choices) / choices,
      100.0 * expected_exterior / choices, 100.0 * std::sqrt(variance) / choices);
  // [/tutorial:cells]

  // [tutorial:importance]
  // The importance of a cell is (1 + log I) * score / (C * S * (N + 1)): recent, well-scored,
  // little covered, rarely selected cells with few neighbours come first. Recompute it from the
  // five terms for every cell, and list the top three of each heap: step 2 expands the top one.
  const physplan::Grid& grid = kpiece.grid();
  bool terms_agree = true;
  std::vector<std::pair<Real, Index>> ranked[2];  // interior, exterior: (importance, cell)
  for (Index c = 0; c < grid.size(); ++c) {
    const Real from_terms =
        (1.0 + std::log(static_cast<Real>(kpiece.cell_created(c)))) * kpiece.cell_score(c) /
        (kpiece.cell_coverage(c) * static_cast<Real>(kpiece.cell_selections(c)) *
         (grid.neighbour_count(c) + 1));
    terms_agree &= std::abs(from_terms - kpiece.cell_importance(c)) <= 1e-9 * from_terms;
    if (kpiece.expandable_motions(c) == 0) continue;  // in neither heap
    ranked[grid.is_interior(c) ? 0 : 1].emplace_back(kpiece.cell_importance(c), c);
  }
  std::printf("importance = (1 + log I) * score / (C * S * (N + 1)) in every cell: %s\n",
              terms_agree ? "yes" : "no");
  std::printf("\n    cell      side        I     score    C    S  N  importance\n");
  for (int side : {1, 0}) {
    std::sort(ranked[side].rbegin(), ranked[side].rend());
    for (int k = 0; k < 3; ++k) {
      const Index c = ranked[side][static_cast<std::size_t>(k)].second;
      std::printf("%c%d (%2d, %2d)  %-8s  %4lld  %8.4g  %3.0f  %3lld  %d  %10.3g\n",
                  side == 1 ? 'E' : 'I', k + 1, grid.coord(c)[0], grid.coord(c)[1],
                  side == 1 ? "exterior" : "interior",
                  static_cast<long long>(kpiece.cell_created(c)), kpiece.cell_score(c),
                  kpiece.cell_coverage(c), static_cast<long long>(kpiece.cell_selections(c)),
                  grid.neighbour_count(c), kpiece.cell_importance(c));
    }
  }
  // [/tutorial:importance]

  // [tutorial:picture]
  // Cells coloured by side, the motions (each one lies in one cell), the path, and the top three
  // cells of each heap labelled E1..E3 and I1..I3.
  const pm::Scene& scene = system.scene();
  physplan::Svg svg = pm::draw_scene(scene);
  const Real size = grid.cell_size(0);  // 0.5 m
  const auto corner = [&](Index c) {
    return std::pair<Real, Real>{grid.coord(c)[0] * size, grid.coord(c)[1] * size};
  };
  const char* interior_style = R"(fill="#a8dadc" stroke="#fff" stroke-width="1")";
  const char* exterior_style =
      R"(fill="#f4a261" fill-opacity="0.55" stroke="#fff" stroke-width="1")";
  for (Index c = 0; c < grid.size(); ++c) {
    const auto [x, y] = corner(c);
    svg.rect(x, y, x + size, y + size, grid.is_interior(c) ? interior_style : exterior_style);
  }
  const physplan::Tree& tree = kpiece.tree();
  for (Index i = 1; i < tree.size(); ++i) {
    const auto child = tree.state(i), parent = tree.state(tree.parent(i));
    svg.line(parent[0], parent[1], child[0], child[1], R"(stroke="#1d3557" stroke-width="0.8")");
  }
  for (const pm::Box& b : scene.obstacles)
    svg.rect(b.x_min, b.y_min, b.x_max, b.y_max, R"(fill="#777" stroke="none")");
  svg.circle(scene.start[0], scene.start[1], 0.12, R"(fill="#2a9d3a")");
  std::vector<std::pair<Real, Real>> points;
  for (int i = 0; i <= result.path.segment_count(); ++i)
    points.emplace_back(result.path.state(i)[0], result.path.state(i)[1]);
  svg.polyline(points, R"(stroke="#d62828" stroke-width="2.5")");
  for (int side : {1, 0}) {
    for (int k = 0; k < 3; ++k) {
      const auto [x, y] = corner(ranked[side][static_cast<std::size_t>(k)].second);
      svg.rect(x, y, x + size, y + size, R"(fill="none" stroke="#000" stroke-width="2")");
      svg.text(x + 0.06, y + 0.15, (side == 1 ? "E" : "I") + std::to_string(k + 1),
               R"(font-weight="bold")");
    }
  }
  svg.rect(5.6, 8.2, 6.1, 8.7, interior_style);
  svg.text(6.25, 8.3, "interior cell");
  svg.rect(5.6, 7.5, 6.1, 8.0, exterior_style);
  svg.text(6.25, 7.6, "exterior cell");
  svg.save("06_kpiece.svg");
  std::printf("wrote 06_kpiece.svg\n");
  // [/tutorial:picture]
  return result.solved() && report.ok() && terms_agree ? 0 : 1;
}
