// SPDX-License-Identifier: BSD-3-Clause
// Nearest-neighbour search over metric keys (see state_space.hpp): "which tree node is closest
// to x_rand?". Two structures behind one interface:
//   - LinearNearest: the reference, a scan over every key. O(n) a query, exact, trivially right.
//   - KdTreeNearest: static k-d trees combined by the Bentley-Saxe logarithmic method. O(log^2 n)
//     a query, amortised O(log^2 n) an insertion, exact, and balanced whatever the insertion
//     order (a tree grown outwards from the start would unbalance a naive incremental k-d tree).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "physplan/types.hpp"

namespace physplan {

class NearestNeighbors {
 public:
  virtual ~NearestNeighbors() = default;
  virtual std::string_view name() const = 0;
  // Adds `key` (dimension() values, copied) under the caller's id.
  virtual void add(StateView key, Index id) = 0;
  // The id of a key nearest to `query` (ties: any of them), kNoIndex when empty.
  virtual Index nearest(StateView query) const = 0;
  virtual void clear() = 0;
  virtual Index size() const = 0;
  virtual int dimension() const = 0;
};

class LinearNearest final : public NearestNeighbors {
 public:
  explicit LinearNearest(int dimension) : dim_(dimension) {}
  std::string_view name() const override { return "linear"; }
  void add(StateView key, Index id) override;
  Index nearest(StateView query) const override;
  void clear() override;
  Index size() const override { return static_cast<Index>(ids_.size()); }
  int dimension() const override { return dim_; }

 private:
  int dim_;
  std::vector<Real> keys_;
  std::vector<Index> ids_;
};

class KdTreeNearest final : public NearestNeighbors {
 public:
  explicit KdTreeNearest(int dimension);
  std::string_view name() const override { return "kdtree"; }
  void add(StateView key, Index id) override;
  Index nearest(StateView query) const override;
  void clear() override;
  Index size() const override { return size_; }
  int dimension() const override { return dim_; }

 private:
  // One static k-d tree, stored implicitly: the node of range [lo, hi) is its median element
  // mid = (lo + hi) / 2, split_axis[mid] says which axis it splits; ranges of at most kLeafSize
  // elements are scanned.
  struct StaticTree {
    std::vector<Real> keys;
    std::vector<Index> ids;
    std::vector<std::uint8_t> split_axis;
    bool empty() const { return ids.empty(); }
  };
  static constexpr int kLeafSize = 8;     // below this a scan beats descending
  static constexpr int kBufferSize = 32;  // new keys wait in a scanned buffer until it is full

  // Builds `tree` from merge_keys_ / merge_ids_.
  void build(StaticTree& tree);
  void build_range(StaticTree& tree, std::vector<Index>& order, const std::vector<Real>& keys,
                   int lo, int hi) const;
  void search(const StaticTree& tree, const Real* query, int lo, int hi, Real& best_d2,
              Index& best_id) const;

  int dim_;
  Index size_ = 0;
  std::vector<Real> buffer_keys_;
  std::vector<Index> buffer_ids_;
  std::vector<StaticTree> levels_;  // levels_[i] holds 0 or kBufferSize * 2^i keys
  // Scratch space of a carry, kept between carries so that adding does not allocate.
  std::vector<Real> merge_keys_;
  std::vector<Index> merge_ids_;
  std::vector<Index> order_;
};

enum class NearestKind { kLinear, kKdTree };
std::unique_ptr<NearestNeighbors> make_nearest(NearestKind kind, int dimension);

}  // namespace physplan
