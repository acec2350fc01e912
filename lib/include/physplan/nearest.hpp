// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Nearest-neighbour search over metric keys (see state_space.hpp): "which tree node is closest
/// to x_rand?". Two structures behind one interface:
///   - LinearNearest: the reference, a scan over every key. O(n) a query, exact, trivially right.
///   - KdTreeNearest: one k-d tree with bucket leaves and bounding boxes, kept balanced by
///     rebuilding unbalanced subtrees. O(log n) a query in practice, amortised O(log^2 n) an
///     insertion, exact.
/// Both break ties the same way: the smallest id among the nearest keys.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// Nearest-neighbour search over keys of one dimension, each stored under an id.
class NearestNeighbours {
 public:
  virtual ~NearestNeighbours() = default;
  /// The structure's name ("linear", "kdtree"), for benchmarks and messages.
  virtual std::string_view name() const = 0;
  /// Adds `key` (dimension() values, copied) under the caller's id.
  virtual void add(StateView key, Index id) = 0;
  /// The id of a key nearest to `query` (ties: the smallest id), kNoIndex when empty.
  virtual Index nearest(StateView query) const = 0;
  /// Appends to `out` the id of every key within `radius` of `query` (distance <= radius), in
  /// no particular order (sort them if the order matters). Allocates only if `out` must grow.
  virtual void within(StateView query, Real radius, std::vector<Index>& out) const = 0;
  /// Forgets every key; the dimension stays.
  virtual void clear() = 0;
  /// Keys stored, and their dimension.
  ///@{
  virtual Index size() const = 0;
  virtual int dimension() const = 0;
  ///@}
};

/// The reference structure: every query scans every key.
class LinearNearest final : public NearestNeighbours {
 public:
  /// Keys of `dimension` values.
  explicit LinearNearest(int dimension) : dim_(dimension) {}
  std::string_view name() const override { return "linear"; }
  void add(StateView key, Index id) override;
  Index nearest(StateView query) const override;
  void within(StateView query, Real radius, std::vector<Index>& out) const override;
  void clear() override;
  Index size() const override { return static_cast<Index>(ids_.size()); }
  int dimension() const override { return dim_; }

 private:
  int dim_;
  std::vector<Real> keys_;
  std::vector<Index> ids_;
};

/// A k-d tree (Bentley, "Multidimensional binary search trees used for associative searching",
/// CACM 1975) kept balanced by partial rebuilding, as scapegoat trees do (Galperin & Rivest,
/// "Scapegoat trees", SODA 1993; for k-d trees: Overmars & van Leeuwen, "Dynamic multi-
/// dimensional data structures based on quad- and k-d trees", Acta Informatica 1982).
///   1. An internal node splits its keys on one axis at a value: keys below it go left, the
///      others right (equal keys may sit on either side). A leaf is a bucket of at most
///      kLeafSize keys, scanned.
///   2. Query: descend to the query's leaf, then back up, visiting the far side of a split only
///      if both its splitting plane and its keys' bounding box are no farther than the best key
///      found so far. Exact. (The box matters for queries outside the keys' hull, RRT's usual
///      case: the tree covers part of the sampling box, and the plane alone would let such a
///      query visit most of the tree.)
///   3. Insert: descend to the leaf, growing the boxes on the way, and append. A full bucket is
///      rebuilt into a small subtree.
///   4. Balance: every node counts its keys. When an insertion would give one child more than
///      kBalance of its parent's keys, the highest such node (the "scapegoat") is rebuilt from
///      its keys: median splits on the axis of widest spread, down to buckets. A rebuilt subtree
///      of m keys needs about m more insertions before it can unbalance again, so insertion is
///      amortised O(log^2 n), and the depth stays below log(n) / log(1 / kBalance) + 1 whatever
///      the insertion order (a tree grown outwards from the start would unbalance a plain
///      incremental k-d tree).
/// Deviations: ties go to the smallest id (as LinearNearest), so answers do not depend on the
/// tree's shape. Nodes and buckets live in flat pools with free lists, and the pools are sized
/// for 2n keys whenever n reaches a power of two, so adding allocates only then (and when a
/// rebuild is larger than any before it). Memory: about 40 B a key of dimension 2 and 67 B of
/// dimension 4 in use (the key and id in a bucket that is 8 to 16 full, two nodes and their
/// boxes per bucket), up to twice that reserved.
class KdTreeNearest final : public NearestNeighbours {
 public:
  /// Keys of `dimension` values.
  explicit KdTreeNearest(int dimension);
  std::string_view name() const override { return "kdtree"; }
  void add(StateView key, Index id) override;
  Index nearest(StateView query) const override;
  /// Visits the subtrees whose bounding box is within `radius` of the query.
  void within(StateView query, Real radius, std::vector<Index>& out) const override;
  void clear() override;
  Index size() const override { return size_; }
  int dimension() const override { return dim_; }
  /// Edges from the root to the deepest leaf (0: empty or a single leaf), for the balance tests.
  int depth() const;
  /// Bytes the keys, ids, nodes and boxes occupy (sizes, not the pools' spare capacity).
  std::size_t bytes_in_use() const;

  /// A bucket's capacity: below this a scan beats descending (16 measured faster than 8 for
  /// queries, insertions and memory alike on this tree, bench/RESULTS.md; tutorial 12 tries 32).
  static constexpr int kLeafSize = 16;
  /// A child may hold at most this share of its parent's keys before the parent is rebuilt.
  static constexpr double kBalance = 0.7;

 private:
  struct Node {
    Index count = 0;        // keys in this subtree
    Index left = kNoIndex;  // children of an internal node; kNoIndex for a leaf
    Index right = kNoIndex;
    Index bucket = kNoIndex;  // a leaf's bucket
    Real split = 0.0;         // an internal node's splitting value on `axis`
    std::uint8_t axis = 0;
    bool is_leaf() const { return left == kNoIndex; }
  };

  void search(Index node, const Real* query, Real& best_d2, Index& best_id) const;
  void collect(Index node, const Real* query, Real radius2, std::vector<Index>& out) const;
  /// Rebuilds the subtree of `node` from its keys and `key` / `id`, by median splits.
  void rebuild(Index node, StateView key, Index id);
  void gather(Index node);  ///< appends the subtree's keys to scratch, frees its nodes and buckets
  void build(Index node, int lo, int hi);
  Index new_node();
  void reset_box(Index node);
  void grow_box(Index node, const Real* key);
  Real box_distance2(Index node, const Real* query) const;  ///< 0 inside the box
  Real* box_of(Index node) {
    return boxes_.data() + static_cast<std::size_t>(node) * 2 * static_cast<std::size_t>(dim_);
  }
  const Real* box_of(Index node) const {
    return boxes_.data() + static_cast<std::size_t>(node) * 2 * static_cast<std::size_t>(dim_);
  }
  Index new_bucket();
  void reserve_for(Index keys);
  int depth_below(Index node) const;
  /// Slot `slot` of bucket `bucket`: its id in bucket_ids_, its key at bucket_key().
  static std::size_t slot_index(Index bucket, Index slot) {
    return static_cast<std::size_t>(bucket) * kLeafSize + static_cast<std::size_t>(slot);
  }
  Real* bucket_key(Index bucket, Index slot) {
    return bucket_keys_.data() + slot_index(bucket, slot) * static_cast<std::size_t>(dim_);
  }

  int dim_;
  Index size_ = 0;
  Index root_ = kNoIndex;
  std::vector<Node> nodes_;
  std::vector<Real> boxes_;        ///< per node: the low corner, then the high corner, of its keys
  std::vector<Real> bucket_keys_;  ///< kLeafSize keys a bucket
  std::vector<Index> bucket_ids_;  ///< kLeafSize ids a bucket
  std::vector<Index> free_nodes_, free_buckets_;
  // Scratch space, kept between insertions so that adding does not allocate.
  std::vector<Index> path_;  ///< root to leaf of the current insertion
  std::vector<Real> scratch_keys_;
  std::vector<Index> scratch_ids_;
  std::vector<Index> order_;
};

/// Which structure make_nearest() builds.
enum class NearestKind { kLinear, kKdTree };
/// A nearest-neighbour structure of that kind for keys of `dimension` values.
std::unique_ptr<NearestNeighbours> make_nearest(NearestKind kind, int dimension);

}  // namespace physplan
