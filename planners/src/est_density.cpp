// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/est_density.hpp"

#include <utility>

namespace physplan {

EstDensity::EstDensity(std::vector<Real> cell_sizes) : grid_(std::move(cell_sizes)) {
  around_.reserve(2 * static_cast<std::size_t>(kMaxGridDimension));
}

Index EstDensity::add(Index milestone, StateView projected) {
  const CellCoord coord = grid_.locate(projected);
  Index cell = grid_.find(coord);
  around_.clear();
  if (cell == kNoIndex) {
    cell = grid_.add(coord);
    members_.emplace_back();
    weight_.push_back(0.0);
    cell_selections_.push_back(0);
    weights_.append(0.0);
    grid_.neighbours(cell, around_);
    Index already_around = 0;  // milestones in the new cell's neighbours
    for (Index n : around_) already_around += static_cast<Index>(members_[n].size());
    neighbourhood_.push_back(already_around);
  } else {
    grid_.neighbours(cell, around_);
  }
  members_[cell].push_back(milestone);
  cell_of_.push_back(cell);
  ++neighbourhood_[cell];
  reweigh(cell);
  for (Index n : around_) {
    ++neighbourhood_[n];
    reweigh(n);
  }
  return cell;
}

Index EstDensity::select(Rng& rng) {
  const Index cell = weights_.find(rng.uniform01() * weights_.total());
  ++cell_selections_[cell];
  const std::vector<Index>& in_cell = members_[cell];
  const auto pick = rng.uniform_int(0, static_cast<std::int64_t>(in_cell.size()) - 1);
  return in_cell[static_cast<std::size_t>(pick)];
}

void EstDensity::clear() {
  grid_.clear();
  cell_of_.clear();
  members_.clear();
  neighbourhood_.clear();
  weight_.clear();
  cell_selections_.clear();
  weights_.clear();
}

void EstDensity::reweigh(Index cell) {
  const Real w = static_cast<Real>(members_[cell].size()) / static_cast<Real>(neighbourhood_[cell]);
  weights_.add(cell, w - weight_[cell]);
  weight_[cell] = w;
}

// ---------------------------------------------------------------------------------------------
// The Fenwick (binary indexed) tree. Positions are 1-based inside: position p holds the sum of
// the values at positions (p - lowbit(p), p].

namespace {
constexpr std::size_t lowbit(std::size_t p) { return p & (~p + 1); }
}  // namespace

void FenwickTree::append(Real value) {
  values_.push_back(value);
  const std::size_t p = values_.size();
  // The new position covers (p - lowbit(p), p]: itself plus the earlier positions it spans,
  // which are the disjoint ranges p - 1, p - 1 - lowbit(p - 1), ... down to p - lowbit(p).
  Real sum = value;
  for (std::size_t q = p - 1; q > p - lowbit(p); q -= lowbit(q)) sum += tree_[q - 1];
  tree_.push_back(sum);
  total_ += value;
}

void FenwickTree::add(Index i, Real delta) {
  values_[static_cast<std::size_t>(i)] += delta;
  for (std::size_t p = static_cast<std::size_t>(i) + 1; p <= tree_.size(); p += lowbit(p))
    tree_[p - 1] += delta;
  total_ += delta;
}

Index FenwickTree::find(Real target) const {
  const std::size_t n = tree_.size();
  std::size_t step = 1;
  while (step * 2 <= n) step *= 2;
  std::size_t p = 0;  // the largest position whose prefix sum is <= target
  for (; step > 0; step /= 2) {
    if (p + step <= n && tree_[p + step - 1] <= target) {
      p += step;
      target -= tree_[p - 1];
    }
  }
  // p values lie wholly below target, so the answer is position p + 1 (0-based index p); rounding
  // can push p to n when target is the total itself.
  return static_cast<Index>(p < n ? p : n - 1);
}

}  // namespace physplan
