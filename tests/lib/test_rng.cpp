// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <vector>

#include "physplan/rng.hpp"

namespace physplan {
namespace {

TEST(Rng, SameSeedGivesSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.uniform01(), b.uniform01());
    ASSERT_EQ(a.uniform_int(-3, 17), b.uniform_int(-3, 17));
    ASSERT_EQ(a.normal(), b.normal());
  }
}

TEST(Rng, ReseedRestartsTheSequence) {
  Rng a(7);
  std::vector<double> first;
  for (int i = 0; i < 10; ++i) first.push_back(a.uniform01());
  a.reseed(7);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.uniform01(), first[i]);
}

TEST(Rng, Uniform01StaysInHalfOpenUnitInterval) {
  Rng r(1);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Rng, UniformIntCoversBothEndsEvenly) {
  Rng r(3);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) {
    const auto v = r.uniform_int(10, 14);
    ASSERT_GE(v, 10);
    ASSERT_LE(v, 14);
    ++counts[static_cast<std::size_t>(v - 10)];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng r(5);
  double sum = 0.0, sum2 = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
}

}  // namespace
}  // namespace physplan
