// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "physplan/settings.hpp"

namespace physplan::syclop {

void DecompositionSettings::validate() const {
  check_range("SyclopSettings.decomposition.grid_columns", grid_columns, 1, 1000);
  check_range("SyclopSettings.decomposition.grid_rows", grid_rows, 1, 1000);
  check_range("SyclopSettings.decomposition.coverage_cells", coverage_cells, 1, 64);
  check_range("SyclopSettings.decomposition.free_volume_samples", free_volume_samples, 1, 100000);
}

namespace {
// The i-th point of a Halton sequence along one axis: bases 2 and 3 spread points evenly over a
// square, with no lattice to line up with walls and no random generator (the same every run).
Real radical_inverse(int i, int base) {
  Real result = 0.0;
  Real digit_weight = 1.0 / base;
  for (; i > 0; i /= base, digit_weight /= base) result += digit_weight * (i % base);
  return result;
}

// The bin of `offset` among `count` bins of `size` from 0, clamped: a point on the upper bound
// belongs to the last (OMPL does the same), a point outside to the nearest.
int bin(Real offset, Real size, int count) {
  return static_cast<int>(std::clamp(std::floor(offset / size), 0.0, static_cast<Real>(count - 1)));
}

// The metric-key axis that holds state coordinate `coord`, or -1.
int metric_axis_of(const Problem& problem, int coord) {
  const CoordinateProjection& metric = problem.state_space->metric();
  for (int m = 0; m < metric.dimension(); ++m)
    if (metric.coords()[m] == coord) return m;
  return -1;
}
}  // namespace

const CoordinateProjection& Decomposition::plane_of(const Problem& problem) {
  problem.validate();
  const auto* p = dynamic_cast<const CoordinateProjection*>(&problem.coverage_projection());
  check(p != nullptr && p->dimension() >= 2 && p->dimension() <= 4 &&
            metric_axis_of(problem, p->coords()[0]) >= 0 &&
            metric_axis_of(problem, p->coords()[1]) >= 0,
        "SyCLoP: the problem's coverage projection must pick 2 to 4 coordinates of the state "
        "(a CoordinateProjection), the first two also in the state space's metric: SyCLoP "
        "decomposes those two");
  return *p;
}

Decomposition::Decomposition(const Problem& problem, const DecompositionSettings& settings,
                             const FreeVolume* known)
    : settings_(validated(settings)), plane_(plane_of(problem)) {
  const std::array<int, 2> counts{settings_.grid_columns, settings_.grid_rows};
  for (int a = 0; a < 2; ++a) {
    low_[a] = plane_.low(a);
    high_[a] = plane_.high(a);
    region_size_[a] = (high_[a] - low_[a]) / counts[a];
    cell_size_[a] = region_size_[a] / settings_.coverage_cells;
    metric_axis_[a] = metric_axis_of(problem, plane_.coords()[a]);
    metric_scale_[a] = problem.state_space->metric().weight(metric_axis_[a]) / plane_.weight(a);
  }
  build_adjacency();
  if (known == nullptr) {
    measure(problem);
    return;
  }
  check(known->grid_columns == settings_.grid_columns && known->grid_rows == settings_.grid_rows &&
            known->samples == settings_.free_volume_samples && known->low == low_ &&
            known->high == high_ && known->share.size() == static_cast<std::size_t>(region_count()),
        "syclop::Decomposition: the given free volume was measured on another grid (grid_columns, "
        "grid_rows, free_volume_samples and the projection's bounds must all match)");
  free_volume_ = *known;
}

Location Decomposition::locate(const Point& p) const {
  const std::array<int, 2> counts{settings_.grid_columns, settings_.grid_rows};
  std::array<int, 2> region{}, cell{};
  for (int a = 0; a < 2; ++a) {
    region[a] = bin(p[a] - low_[a], region_size_[a], counts[a]);
    const Real offset = p[a] - (low_[a] + region[a] * region_size_[a]);
    cell[a] = bin(offset, cell_size_[a], settings_.coverage_cells);
  }
  return {static_cast<Index>(region[1] * settings_.grid_columns + region[0]),
          cell[1] * settings_.coverage_cells + cell[0]};
}

void Decomposition::build_adjacency() {
  const int columns = settings_.grid_columns, rows = settings_.grid_rows;
  for (Index r = 0; r < region_count(); ++r) {
    first_edge_.push_back(edge_count());
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int c = column(r) + dc, w = row(r) + dr;
        if ((dc == 0 && dr == 0) || c < 0 || c >= columns || w < 0 || w >= rows) continue;
        edge_source_.push_back(r);
        edge_target_.push_back(static_cast<Index>(w * columns + c));
      }
    }
  }
  first_edge_.push_back(edge_count());
}

// Free volume: free_volume_samples Halton points in each region, each written into a copy of the
// start state (the rest of the state, e.g. the other bodies of a push world, stays as at the
// start), and checked with the propagator's is_valid(). A region where no sample is valid keeps
// half a sample's worth, so that it stays expensive to lead through yet not impossible.
void Decomposition::measure(const Problem& problem) {
  const int n = settings_.free_volume_samples;
  free_volume_ = {settings_.grid_columns, settings_.grid_rows, n, low_, high_, {}};
  std::vector<Real> x = problem.start;
  for (Index r = 0; r < region_count(); ++r) {
    const Point lo = region_low(r);
    int valid = 0;
    for (int i = 1; i <= n; ++i) {
      const Point p{lo[0] + radical_inverse(i, 2) * region_size_[0],
                    lo[1] + radical_inverse(i, 3) * region_size_[1]};
      for (int a = 0; a < 2; ++a) x[plane_.coords()[a]] = p[a] / plane_.weight(a);
      if (problem.propagator->is_valid(x)) ++valid;
    }
    free_volume_checks_ += n;
    free_volume_.share.push_back(std::max(static_cast<Real>(valid), 0.5) / n);
  }
}

FreeVolume measure_free_volume(const Problem& problem, const DecompositionSettings& settings) {
  return Decomposition(problem, settings).free_volumes();
}

}  // namespace physplan::syclop
