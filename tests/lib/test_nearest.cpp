// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "physplan/nearest.hpp"
#include "physplan/rng.hpp"

namespace physplan {
namespace {

std::vector<Real> random_key(Rng& rng, int dim) {
  std::vector<Real> key(static_cast<std::size_t>(dim));
  for (Real& v : key) v = rng.uniform(-100.0, 100.0);
  return key;
}

// The k-d tree must answer exactly what the linear scan answers, the same id (both break ties
// by the smallest id), at every size, whatever the dimension and the insertion order.
class NearestAgreement : public ::testing::TestWithParam<int> {};

TEST_P(NearestAgreement, KdTreeAgreesWithLinearScan) {
  const int dim = GetParam();
  Rng rng(static_cast<std::uint64_t>(dim));
  LinearNearest linear(dim);
  KdTreeNearest kdtree(dim);
  for (Index id = 0; id < 3000; ++id) {
    const std::vector<Real> key = random_key(rng, dim);
    linear.add(key, id);
    kdtree.add(key, id);
    if (id % 97 == 0 || id < 70) {
      for (int q = 0; q < 20; ++q) {
        const std::vector<Real> query = random_key(rng, dim);
        ASSERT_EQ(linear.nearest(query), kdtree.nearest(query))
            << "size " << id + 1 << ", dimension " << dim;
      }
    }
  }
  EXPECT_EQ(kdtree.size(), 3000);
}
INSTANTIATE_TEST_SUITE_P(Dimensions, NearestAgreement, ::testing::Values(1, 2, 4, 7));

// within(): the keys at most `radius` away, the same set from both structures, and exactly the
// ones a distance check finds (the boundary included: a key at exactly the radius is in).
TEST_P(NearestAgreement, KdTreeWithinAgreesWithLinearScan) {
  const int dim = GetParam();
  Rng rng(static_cast<std::uint64_t>(100 + dim));
  LinearNearest linear(dim);
  KdTreeNearest kdtree(dim);
  std::vector<std::vector<Real>> keys;
  for (Index id = 0; id < 2000; ++id) {
    keys.push_back(random_key(rng, dim));
    linear.add(keys.back(), id);
    kdtree.add(keys.back(), id);
  }
  std::vector<Index> a, b;
  for (int q = 0; q < 200; ++q) {
    const std::vector<Real> query = random_key(rng, dim);
    const Real radius = rng.uniform(0.0, 60.0);
    a.clear();
    b.clear();
    linear.within(query, radius, a);
    kdtree.within(query, radius, b);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << "query " << q << ", radius " << radius;
    std::size_t expected = 0;
    for (const std::vector<Real>& key : keys)
      expected += squared_distance(key, query) <= radius * radius ? 1 : 0;
    ASSERT_EQ(a.size(), expected);
  }
  const std::vector<Real> on_a_key = keys[7];
  b.clear();
  kdtree.within(on_a_key, 0.0, b);
  EXPECT_NE(std::find(b.begin(), b.end(), 7), b.end());
}

// Insertion orders a growing tree may produce, from harmless to adversarial.
enum class Order { kRandom, kSorted, kOutwards, kLattice };

std::vector<Real> ordered_key(Order order, Rng& rng, Index i, int dim) {
  std::vector<Real> key = random_key(rng, dim);
  switch (order) {
    case Order::kRandom: break;
    case Order::kSorted: key[0] = 0.01 * i; break;  // sorted on the first axis
    case Order::kOutwards: {                        // a spiral growing from the origin
      const Real r = 0.01 * i, angle = 0.1 * i;
      key[0] = r * std::cos(angle);
      if (dim > 1) key[1] = r * std::sin(angle);
      break;
    }
    case Order::kLattice:  // many exact ties and duplicate keys
      for (Real& v : key) v = std::floor(v / 25.0);
      break;
  }
  return key;
}

// Every query agrees with the scan, and the tree stays within its depth bound, for every order.
class KdTreeOrders : public ::testing::TestWithParam<std::tuple<Order, int>> {};

TEST_P(KdTreeOrders, StaysExactAndBalanced) {
  const auto [order, dim] = GetParam();
  Rng rng(7);
  LinearNearest linear(dim);
  KdTreeNearest kdtree(dim);
  for (Index id = 0; id < 6000; ++id) {
    const std::vector<Real> key = ordered_key(order, rng, id, dim);
    linear.add(key, id);
    kdtree.add(key, id);
    if (id % 251 == 0) {
      for (int q = 0; q < 20; ++q) {
        std::vector<Real> query =
            ordered_key(order, rng, static_cast<Index>(rng.uniform_int(0, id)), dim);
        if (q % 2 == 1) query = random_key(rng, dim);
        ASSERT_EQ(linear.nearest(query), kdtree.nearest(query)) << "size " << id + 1;
      }
      // Each node's children hold at most kBalance of its keys, and a leaf at least one.
      const double n = id + 1;
      const int bound = 1 + static_cast<int>(std::log(n) / std::log(1.0 / KdTreeNearest::kBalance));
      ASSERT_LE(kdtree.depth(), bound) << "size " << id + 1;
    }
  }
}
INSTANTIATE_TEST_SUITE_P(OrdersAndDimensions, KdTreeOrders,
                         ::testing::Combine(::testing::Values(Order::kRandom, Order::kSorted,
                                                              Order::kOutwards, Order::kLattice),
                                            ::testing::Values(2, 4)));

TEST(KdTreeNearest, StaysExactAndShallowForPointsAddedAlongALine) {
  // A tree grown outwards from a start adds points in order: the worst case for a naive
  // incremental k-d tree (depth n / kLeafSize). Partial rebuilding keeps it logarithmic.
  KdTreeNearest kdtree(2);
  LinearNearest linear(2);
  for (Index i = 0; i < 5000; ++i) {
    const std::vector<Real> key{0.01 * i, 0.0};
    kdtree.add(key, i);
    linear.add(key, i);
  }
  const std::vector<Real> query{12.344, 3.0};
  EXPECT_EQ(kdtree.nearest(query), linear.nearest(query));
  EXPECT_LE(kdtree.depth(), 25);  // log(5000) / log(1 / 0.7) + 1 = 24.9
}

TEST(KdTreeNearest, DuplicateKeysGiveTheSmallestId) {
  KdTreeNearest kdtree(2);
  const std::vector<Real> key{1.0, 2.0};
  for (Index i = 0; i < 1000; ++i) kdtree.add(key, 1000 - i);
  EXPECT_EQ(kdtree.nearest(key), 1);
  EXPECT_LE(kdtree.depth(), 20);
}

TEST(Nearest, EmptyGivesNoIndexAndClearEmpties) {
  for (NearestKind kind : {NearestKind::kLinear, NearestKind::kKdTree}) {
    auto nn = make_nearest(kind, 3);
    const std::vector<Real> q{0, 0, 0};
    EXPECT_EQ(nn->nearest(q), kNoIndex);
    nn->add(q, 5);
    EXPECT_EQ(nn->nearest(q), 5);
    nn->clear();
    EXPECT_EQ(nn->size(), 0);
    EXPECT_EQ(nn->nearest(q), kNoIndex);
  }
}

}  // namespace
}  // namespace physplan
