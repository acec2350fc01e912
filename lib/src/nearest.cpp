// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/nearest.hpp"

#include <algorithm>
#include <limits>

namespace physplan {

namespace {
// Both structures break ties by the smallest id, so their answers are comparable id for id.
// Whether (d2, id) beats the best so far: nearer, or as near with a smaller id.
bool better(Real d2, Index id, Real best_d2, Index best_id) {
  return d2 < best_d2 || (d2 == best_d2 && id < best_id);
}
}  // namespace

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
    if (better(d2, ids_[i], best_d2, best)) {
      best_d2 = d2;
      best = ids_[i];
    }
  }
  return best;
}

void LinearNearest::within(StateView query, Real radius, std::vector<Index>& out) const {
  const Real r2 = radius * radius;
  const auto dim = static_cast<std::size_t>(dim_);
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (squared_distance(query, {keys_.data() + i * dim, dim}) <= r2) out.push_back(ids_[i]);
}

void LinearNearest::clear() {
  keys_.clear();
  ids_.clear();
}

// ---------------------------------------------------------------------------------------------
// KdTreeNearest: one k-d tree with bucket leaves, balanced by partial rebuilding (the header
// explains the design, steps 1 to 4).

KdTreeNearest::KdTreeNearest(int dimension) : dim_(dimension) {
  check(dimension >= 1 && dimension <= 255,
        "KdTreeNearest: dimension " + std::to_string(dimension) + " is outside 1..255");
  path_.reserve(64);  // depth <= log(2^31) / log(1 / kBalance) + 1 < 64
  reserve_for(64);
}

// Room for `keys` keys in the node and bucket pools, so that adding allocates nothing until
// size() reaches them. A rebuilt leaf holds at least (kLeafSize + 1) / 2 keys and leaves never
// shrink, so there are at most keys / ((kLeafSize + 1) / 2) + 1 leaves and twice as many nodes.
// The scratch space of a rebuild is not reserved: it grows to the largest rebuild so far (a
// rebuild of the root, rarely), which saves a third of the heap (bench/RESULTS.md, TreeMemory).
void KdTreeNearest::reserve_for(Index keys) {
  const auto k = static_cast<std::size_t>(keys);
  const std::size_t leaves = k / ((kLeafSize + 1) / 2) + 1;
  nodes_.reserve(2 * leaves);
  boxes_.reserve(2 * leaves * 2 * static_cast<std::size_t>(dim_));
  free_nodes_.reserve(2 * leaves);
  free_buckets_.reserve(leaves);
  bucket_keys_.reserve(leaves * kLeafSize * static_cast<std::size_t>(dim_));
  bucket_ids_.reserve(leaves * kLeafSize);
}

Index KdTreeNearest::new_node() {
  if (!free_nodes_.empty()) {
    const Index node = free_nodes_.back();
    free_nodes_.pop_back();
    return node;  // a freed node is reused only by build(), which sets all of it
  }
  nodes_.emplace_back();
  boxes_.resize(boxes_.size() + 2 * static_cast<std::size_t>(dim_));
  return static_cast<Index>(nodes_.size() - 1);
}

// A node's bounding box starts empty and grows around every key added below it.
void KdTreeNearest::reset_box(Index node) {
  Real* box = box_of(node);
  Real* high = box + dim_;
  std::fill(box, high, std::numeric_limits<Real>::infinity());
  std::fill(high, high + dim_, -std::numeric_limits<Real>::infinity());
}

void KdTreeNearest::grow_box(Index node, const Real* key) {
  Real* low = box_of(node);
  Real* high = low + dim_;
  for (int a = 0; a < dim_; ++a) {
    low[a] = std::min(low[a], key[a]);
    high[a] = std::max(high[a], key[a]);
  }
}

Real KdTreeNearest::box_distance2(Index node, const Real* query) const {
  const Real* low = box_of(node);
  const Real* high = low + dim_;
  Real d2 = 0.0;
  for (int a = 0; a < dim_; ++a) {
    const Real below = low[a] - query[a], above = query[a] - high[a];
    const Real gap = std::max(Real{0.0}, std::max(below, above));
    d2 += gap * gap;
  }
  return d2;
}

Index KdTreeNearest::new_bucket() {
  if (!free_buckets_.empty()) {
    const Index bucket = free_buckets_.back();
    free_buckets_.pop_back();
    return bucket;
  }
  bucket_keys_.resize(bucket_keys_.size() + static_cast<std::size_t>(kLeafSize * dim_));
  bucket_ids_.resize(bucket_ids_.size() + kLeafSize);
  return static_cast<Index>(bucket_ids_.size() / kLeafSize - 1);
}

void KdTreeNearest::add(StateView key, Index id) {
  ++size_;
  if (size_ >= 64 && (size_ & (size_ - 1)) == 0) reserve_for(2 * size_);
  if (root_ == kNoIndex) {
    root_ = new_node();
    nodes_[static_cast<std::size_t>(root_)].bucket = new_bucket();
    reset_box(root_);
  }
  // Step 3: the path from the root to the key's leaf.
  path_.clear();
  Index node = root_;
  for (;;) {
    path_.push_back(node);
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.is_leaf()) break;
    node = key[n.axis] < n.split ? n.left : n.right;
  }
  // Step 4: the highest node whose child on the path would hold more than kBalance of its
  // keys; failing that, the leaf if its bucket is full. Either is rebuilt with the new key.
  std::size_t target = path_.size();
  for (std::size_t i = 0; i + 1 < path_.size() && target == path_.size(); ++i) {
    const auto parent = static_cast<double>(nodes_[static_cast<std::size_t>(path_[i])].count + 1);
    const auto child =
        static_cast<double>(nodes_[static_cast<std::size_t>(path_[i + 1])].count + 1);
    if (child > kBalance * parent) target = i;
  }
  const Index leaf = path_.back();
  if (target == path_.size() && nodes_[static_cast<std::size_t>(leaf)].count == kLeafSize)
    target = path_.size() - 1;
  for (std::size_t i = 0; i < target && i + 1 < path_.size(); ++i) {  // the leaf counts below
    ++nodes_[static_cast<std::size_t>(path_[i])].count;
    grow_box(path_[i], key.data());
  }
  if (target < path_.size()) {
    rebuild(path_[target], key, id);
    return;
  }
  grow_box(leaf, key.data());
  Node& l = nodes_[static_cast<std::size_t>(leaf)];
  std::copy(key.begin(), key.end(), bucket_key(l.bucket, l.count));
  bucket_ids_[slot_index(l.bucket, l.count)] = id;
  ++l.count;
}

void KdTreeNearest::rebuild(Index node, StateView key, Index id) {
  scratch_keys_.clear();
  scratch_ids_.clear();
  gather(node);
  scratch_keys_.insert(scratch_keys_.end(), key.begin(), key.end());
  scratch_ids_.push_back(id);
  const auto n = static_cast<int>(scratch_ids_.size());
  order_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order_[static_cast<std::size_t>(i)] = i;
  build(node, 0, n);
}

void KdTreeNearest::gather(Index node) {
  Node& n = nodes_[static_cast<std::size_t>(node)];
  if (n.is_leaf()) {
    scratch_keys_.insert(scratch_keys_.end(), bucket_key(n.bucket, 0),
                         bucket_key(n.bucket, n.count));
    const auto first = bucket_ids_.begin() + static_cast<std::ptrdiff_t>(slot_index(n.bucket, 0));
    scratch_ids_.insert(scratch_ids_.end(), first, first + n.count);
    free_buckets_.push_back(n.bucket);
    return;
  }
  const Index left = n.left, right = n.right;
  gather(left);
  gather(right);
  free_nodes_.push_back(left);
  free_nodes_.push_back(right);
}

// Makes `node` the root of a balanced subtree over the scratch keys order_[lo, hi).
void KdTreeNearest::build(Index node, int lo, int hi) {
  const auto dim = static_cast<std::size_t>(dim_);
  const auto key_of = [&](int i) {
    return scratch_keys_.data() +
           static_cast<std::size_t>(order_[static_cast<std::size_t>(i)]) * dim;
  };
  if (hi - lo <= kLeafSize) {  // a leaf: copy its keys into a bucket
    const Index bucket = new_bucket();
    for (int i = lo; i < hi; ++i) {
      std::copy_n(key_of(i), dim, bucket_key(bucket, i - lo));
      bucket_ids_[slot_index(bucket, i - lo)] =
          scratch_ids_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    }
    Node& n = nodes_[static_cast<std::size_t>(node)];
    n = Node{};
    n.count = hi - lo;
    n.bucket = bucket;
    reset_box(node);
    for (int i = lo; i < hi; ++i) grow_box(node, key_of(i));
    return;
  }
  // Split on the axis of widest spread, at the median.
  int axis = 0;
  Real widest = -1.0;
  for (int a = 0; a < dim_; ++a) {
    Real low = std::numeric_limits<Real>::infinity();
    Real high = -low;
    for (int i = lo; i < hi; ++i) {
      low = std::min(low, key_of(i)[a]);
      high = std::max(high, key_of(i)[a]);
    }
    if (high - low > widest) {
      widest = high - low;
      axis = a;
    }
  }
  const int mid = (lo + hi) / 2;
  std::nth_element(
      order_.begin() + lo, order_.begin() + mid, order_.begin() + hi, [&](Index a, Index b) {
        return scratch_keys_[static_cast<std::size_t>(a) * dim + static_cast<std::size_t>(axis)] <
               scratch_keys_[static_cast<std::size_t>(b) * dim + static_cast<std::size_t>(axis)];
      });
  // order_[lo, mid) are at most the split value, order_[mid, hi) at least.
  const Index left = new_node(), right = new_node();
  Node& n = nodes_[static_cast<std::size_t>(node)];
  n = Node{};
  n.count = hi - lo;
  n.left = left;
  n.right = right;
  n.split = key_of(mid)[axis];
  n.axis = static_cast<std::uint8_t>(axis);
  build(left, lo, mid);
  build(right, mid, hi);
  // The box of the two children's boxes.
  const Real* l = box_of(left);
  const Real* r = box_of(right);
  Real* box = box_of(node);
  for (int a = 0; a < 2 * dim_; ++a)
    box[a] = a < dim_ ? std::min(l[a], r[a]) : std::max(l[a], r[a]);
}

void KdTreeNearest::search(Index node, const Real* query, Real& best_d2, Index& best_id) const {
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  const auto dim = static_cast<std::size_t>(dim_);
  if (n.is_leaf()) {
    const std::size_t first = slot_index(n.bucket, 0);
    for (std::size_t i = first; i < first + static_cast<std::size_t>(n.count); ++i) {
      const Real d2 = squared_distance({query, dim}, {bucket_keys_.data() + i * dim, dim});
      if (better(d2, bucket_ids_[i], best_d2, best_id)) {
        best_d2 = d2;
        best_id = bucket_ids_[i];
      }
    }
    return;
  }
  // Step 2: the query's side first; the other side only if its keys' bounding box is no farther
  // than the best found so far ("no farther": a key as near with a smaller id may lie there).
  // The box is tighter than the splitting plane: a query far outside the tree (RRT samples the
  // whole box, the tree may cover a corner of it) would otherwise visit most of the tree.
  const Real diff = query[n.axis] - n.split;
  const Index near = diff < 0.0 ? n.left : n.right;
  const Index far = diff < 0.0 ? n.right : n.left;
  search(near, query, best_d2, best_id);
  if (diff * diff <= best_d2 && box_distance2(far, query) <= best_d2)
    search(far, query, best_d2, best_id);
}

Index KdTreeNearest::nearest(StateView query) const {
  Index best_id = kNoIndex;
  Real best_d2 = std::numeric_limits<Real>::infinity();
  if (root_ != kNoIndex) search(root_, query.data(), best_d2, best_id);
  return best_id;
}

void KdTreeNearest::within(StateView query, Real radius, std::vector<Index>& out) const {
  if (root_ != kNoIndex) collect(root_, query.data(), radius * radius, out);
}

void KdTreeNearest::collect(Index node, const Real* query, Real radius2,
                            std::vector<Index>& out) const {
  if (box_distance2(node, query) > radius2) return;
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  if (!n.is_leaf()) {
    collect(n.left, query, radius2, out);
    collect(n.right, query, radius2, out);
    return;
  }
  const auto dim = static_cast<std::size_t>(dim_);
  const std::size_t first = slot_index(n.bucket, 0);
  for (std::size_t i = first; i < first + static_cast<std::size_t>(n.count); ++i)
    if (squared_distance({query, dim}, {bucket_keys_.data() + i * dim, dim}) <= radius2)
      out.push_back(bucket_ids_[i]);
}

void KdTreeNearest::clear() {  // the pools keep their capacity for the next growth
  nodes_.clear();
  boxes_.clear();
  bucket_keys_.clear();
  bucket_ids_.clear();
  free_nodes_.clear();
  free_buckets_.clear();
  root_ = kNoIndex;
  size_ = 0;
}

std::size_t KdTreeNearest::bytes_in_use() const {
  return nodes_.size() * sizeof(Node) + boxes_.size() * sizeof(Real) +
         bucket_keys_.size() * sizeof(Real) + bucket_ids_.size() * sizeof(Index);
}

int KdTreeNearest::depth() const { return root_ == kNoIndex ? 0 : depth_below(root_); }

int KdTreeNearest::depth_below(Index node) const {
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  if (n.is_leaf()) return 0;
  return 1 + std::max(depth_below(n.left), depth_below(n.right));
}

std::unique_ptr<NearestNeighbours> make_nearest(NearestKind kind, int dimension) {
  switch (kind) {
    case NearestKind::kLinear: return std::make_unique<LinearNearest>(dimension);
    case NearestKind::kKdTree: return std::make_unique<KdTreeNearest>(dimension);
  }
  throw std::invalid_argument("make_nearest: unknown NearestKind");
}

}  // namespace physplan
