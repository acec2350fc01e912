// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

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

// The k-d tree must answer exactly what the linear scan answers (same distance; ids may differ
// only on exact ties), at every size, whatever the dimension and the insertion order.
class NearestAgreement : public ::testing::TestWithParam<int> {};

TEST_P(NearestAgreement, KdTreeAgreesWithLinearScan) {
  const int dim = GetParam();
  Rng rng(static_cast<std::uint64_t>(dim));
  LinearNearest linear(dim);
  KdTreeNearest kdtree(dim);
  std::vector<std::vector<Real>> keys;
  for (Index id = 0; id < 3000; ++id) {
    keys.push_back(random_key(rng, dim));
    linear.add(keys.back(), id);
    kdtree.add(keys.back(), id);
    if (id % 97 == 0 || id < 70) {
      for (int q = 0; q < 20; ++q) {
        const std::vector<Real> query = random_key(rng, dim);
        const Index a = linear.nearest(query), b = kdtree.nearest(query);
        ASSERT_EQ(squared_distance(query, keys[static_cast<std::size_t>(a)]),
                  squared_distance(query, keys[static_cast<std::size_t>(b)]))
            << "size " << id + 1 << ", dimension " << dim;
      }
    }
  }
  EXPECT_EQ(kdtree.size(), 3000);
}
INSTANTIATE_TEST_SUITE_P(Dimensions, NearestAgreement, ::testing::Values(1, 2, 4, 7));

TEST(KdTreeNearest, StaysExactForPointsAddedAlongALine) {
  // A tree grown outwards from a start adds points in order: the worst case for a naive
  // incremental k-d tree. The logarithmic method keeps every level balanced.
  KdTreeNearest kdtree(2);
  LinearNearest linear(2);
  for (Index i = 0; i < 5000; ++i) {
    const std::vector<Real> key{0.01 * i, 0.0};
    kdtree.add(key, i);
    linear.add(key, i);
  }
  const std::vector<Real> query{12.344, 3.0};
  EXPECT_EQ(kdtree.nearest(query), linear.nearest(query));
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
