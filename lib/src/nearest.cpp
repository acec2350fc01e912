// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/nearest.hpp"

#include <algorithm>
#include <limits>

namespace physplan {

// ---------------------------------------------------------------------------------------------
// LinearNearest: the reference. Every other structure must agree with it (tests check).

void LinearNearest::add(StateView key, Index id) {
  keys_.insert(keys_.end(), key.begin(), key.end());
  ids_.push_back(id);
}

Index LinearNearest::nearest(StateView query) const {
  Index best = kNoIndex;
  Real best_d2 = std::numeric_limits<Real>::infinity();
  const auto dim = static_cast<std::size_t>(dim_);
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    const Real d2 = squared_distance(query, {keys_.data() + i * dim, dim});
    if (d2 < best_d2) {
      best_d2 = d2;
      best = ids_[i];
    }
  }
  return best;
}

void LinearNearest::clear() {
  keys_.clear();
  ids_.clear();
}

// ---------------------------------------------------------------------------------------------
// KdTreeNearest: Bentley & Saxe, "Decomposable searching problems I: static-to-dynamic
// transformation", J. Algorithms 1980. Keys live in static k-d trees of sizes B, 2B, 4B, ...
// (B = kBufferSize), like the digits of a binary counter; a full buffer carries into the first
// empty level, merging every smaller level with it. A query asks every level and the buffer.

KdTreeNearest::KdTreeNearest(int dimension) : dim_(dimension) {
  check(dimension >= 1 && dimension <= 255,
        "KdTreeNearest: dimension " + std::to_string(dimension) + " is outside 1..255");
  buffer_keys_.reserve(static_cast<std::size_t>(kBufferSize) * static_cast<std::size_t>(dim_));
  buffer_ids_.reserve(kBufferSize);
}

void KdTreeNearest::add(StateView key, Index id) {
  buffer_keys_.insert(buffer_keys_.end(), key.begin(), key.end());
  buffer_ids_.push_back(id);
  ++size_;
  if (static_cast<int>(buffer_ids_.size()) < kBufferSize) return;

  // Carry: the buffer and levels 0..j-1 (all full) become level j. Every vector keeps its
  // capacity, and level i always holds the same number of keys, so once each level has been
  // filled once, adding allocates nothing.
  std::size_t j = 0;
  while (j < levels_.size() && !levels_[j].empty()) ++j;
  if (j == levels_.size()) levels_.emplace_back();
  merge_keys_.assign(buffer_keys_.begin(), buffer_keys_.end());
  merge_ids_.assign(buffer_ids_.begin(), buffer_ids_.end());
  for (std::size_t i = 0; i < j; ++i) {
    StaticTree& level = levels_[i];
    merge_keys_.insert(merge_keys_.end(), level.keys.begin(), level.keys.end());
    merge_ids_.insert(merge_ids_.end(), level.ids.begin(), level.ids.end());
    level.keys.clear();
    level.ids.clear();
    level.split_axis.clear();
  }
  build(levels_[j]);
  buffer_keys_.clear();
  buffer_ids_.clear();
}

void KdTreeNearest::build(StaticTree& tree) {
  const auto n = static_cast<int>(merge_ids_.size());
  const auto dim = static_cast<std::size_t>(dim_);
  order_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order_[static_cast<std::size_t>(i)] = i;
  tree.split_axis.assign(static_cast<std::size_t>(n), 0);
  build_range(tree, order_, merge_keys_, 0, n);
  // Lay keys and ids out in the tree's order.
  tree.keys.resize(merge_keys_.size());
  tree.ids.resize(merge_ids_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const auto src = static_cast<std::size_t>(order_[i]);
    std::copy_n(merge_keys_.begin() + static_cast<std::ptrdiff_t>(src * dim), dim,
                tree.keys.begin() + static_cast<std::ptrdiff_t>(i * dim));
    tree.ids[i] = merge_ids_[src];
  }
}

void KdTreeNearest::build_range(StaticTree& tree, std::vector<Index>& order,
                                const std::vector<Real>& keys, int lo, int hi) const {
  if (hi - lo <= kLeafSize) return;
  const auto dim = static_cast<std::size_t>(dim_);
  // Split on the axis of widest spread, at the median.
  int axis = 0;
  Real widest = -1.0;
  for (int a = 0; a < dim_; ++a) {
    Real low = std::numeric_limits<Real>::infinity();
    Real high = -low;
    for (int i = lo; i < hi; ++i) {
      const Real v = keys[static_cast<std::size_t>(order[static_cast<std::size_t>(i)]) * dim +
                          static_cast<std::size_t>(a)];
      low = std::min(low, v);
      high = std::max(high, v);
    }
    if (high - low > widest) {
      widest = high - low;
      axis = a;
    }
  }
  const int mid = (lo + hi) / 2;
  std::nth_element(
      order.begin() + lo, order.begin() + mid, order.begin() + hi, [&](Index a, Index b) {
        return keys[static_cast<std::size_t>(a) * dim + static_cast<std::size_t>(axis)] <
               keys[static_cast<std::size_t>(b) * dim + static_cast<std::size_t>(axis)];
      });
  tree.split_axis[static_cast<std::size_t>(mid)] = static_cast<std::uint8_t>(axis);
  build_range(tree, order, keys, lo, mid);
  build_range(tree, order, keys, mid + 1, hi);
}

void KdTreeNearest::search(const StaticTree& tree, const Real* query, int lo, int hi, Real& best_d2,
                           Index& best_id) const {
  const auto dim = static_cast<std::size_t>(dim_);
  const StateView q{query, dim};
  if (hi - lo <= kLeafSize) {
    for (int i = lo; i < hi; ++i) {
      const Real d2 =
          squared_distance(q, {tree.keys.data() + static_cast<std::size_t>(i) * dim, dim});
      if (d2 < best_d2) {
        best_d2 = d2;
        best_id = tree.ids[static_cast<std::size_t>(i)];
      }
    }
    return;
  }
  const int mid = (lo + hi) / 2;
  const Real* split = tree.keys.data() + static_cast<std::size_t>(mid) * dim;
  const Real d2 = squared_distance(q, {split, dim});
  if (d2 < best_d2) {
    best_d2 = d2;
    best_id = tree.ids[static_cast<std::size_t>(mid)];
  }
  const int axis = tree.split_axis[static_cast<std::size_t>(mid)];
  const Real diff = query[axis] - split[axis];
  // Search the query's side first; the other side only if the splitting plane is nearer than
  // the best found so far.
  if (diff < 0.0) {
    search(tree, query, lo, mid, best_d2, best_id);
    if (diff * diff < best_d2) search(tree, query, mid + 1, hi, best_d2, best_id);
  } else {
    search(tree, query, mid + 1, hi, best_d2, best_id);
    if (diff * diff < best_d2) search(tree, query, lo, mid, best_d2, best_id);
  }
}

Index KdTreeNearest::nearest(StateView query) const {
  Index best_id = kNoIndex;
  Real best_d2 = std::numeric_limits<Real>::infinity();
  const auto dim = static_cast<std::size_t>(dim_);
  for (std::size_t i = 0; i < buffer_ids_.size(); ++i) {
    const Real d2 = squared_distance(query, {buffer_keys_.data() + i * dim, dim});
    if (d2 < best_d2) {
      best_d2 = d2;
      best_id = buffer_ids_[i];
    }
  }
  for (const StaticTree& tree : levels_) {
    if (tree.empty()) continue;
    search(tree, query.data(), 0, static_cast<int>(tree.ids.size()), best_d2, best_id);
  }
  return best_id;
}

void KdTreeNearest::clear() {
  buffer_keys_.clear();
  buffer_ids_.clear();
  for (StaticTree& level : levels_) {  // keep the capacity for the next growth
    level.keys.clear();
    level.ids.clear();
    level.split_axis.clear();
  }
  size_ = 0;
}

std::unique_ptr<NearestNeighbors> make_nearest(NearestKind kind, int dimension) {
  switch (kind) {
    case NearestKind::kLinear: return std::make_unique<LinearNearest>(dimension);
    case NearestKind::kKdTree: return std::make_unique<KdTreeNearest>(dimension);
  }
  throw std::invalid_argument("make_nearest: unknown NearestKind");
}

}  // namespace physplan
