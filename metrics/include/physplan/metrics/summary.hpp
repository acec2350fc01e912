// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Honest statistics over runs: success rate, mean and median with 95 % confidence intervals, and
/// the tests that compare two planners (Fisher's exact test for success, the Mann-Whitney U test
/// for a metric, Bonferroni's correction for many tests at once), so that "KPIECE is fastest"
/// comes with a p-value, not a mean of 10.
#pragma once

#include <vector>

#include "physplan/types.hpp"

namespace physplan::metrics {

/// A confidence interval [low, high].
struct Interval {
  Real low = 0.0;   ///< the lower bound
  Real high = 0.0;  ///< the upper bound
};

/// Statistics of the finite values of a sample.
struct Statistics {
  int n = 0;  ///< finite values
  /// Of the finite values (all 0 when there is none).
  ///@{
  Real mean = 0.0, median = 0.0, stddev = 0.0, min = 0.0, max = 0.0;
  ///@}
  Interval mean_ci;    ///< 95 %, Student's t (needs n >= 2; else the mean itself)
  Interval median_ci;  ///< 95 %, distribution-free, from order statistics (binomial)
};

/// Statistics of the finite values in `values` (NaN and infinities are skipped).
Statistics describe(std::vector<Real> values);

/// The median of `values` and its 95 % distribution-free interval (order statistics, as
/// describe's), where +infinity counts as a value larger than any other: e.g. the cost of a run
/// that has no solution yet. The median, or an end of its interval, is infinite when that many
/// values are. Throws std::invalid_argument for an empty sample or a NaN or -infinity in it.
struct Median {
  Real median = 0.0;  ///< may be +infinity
  Interval ci;        ///< its 95 % interval; an end may be +infinity
};
/// See Median.
Median median_with_infinities(std::vector<Real> values);

/// The q-quantile (0 <= q <= 1) of the finite values, interpolated linearly between order
/// statistics (R's and numpy's default: the median for q = 0.5); NaN for no value.
Real quantile(std::vector<Real> values, Real q);

/// Success rate with a 95 % Wilson score interval.
struct Rate {
  /// Successes out of trials, their share (0 when there is no trial) and its 95 % interval.
  ///@{
  int successes = 0, trials = 0;
  Real rate = 0.0;
  Interval ci;
  ///@}
};
/// The Rate of `successes` out of `trials`.
Rate success_rate(int successes, int trials);

/// Two-sided Mann-Whitney U test of "a and b come from the same distribution". Exact p-value when
/// both samples have at most 20 values and there are no ties; the normal approximation with tie
/// and continuity corrections otherwise. p = 1 when either sample is empty.
struct UTest {
  Real u = 0.0;        ///< U of sample a
  Real p_value = 1.0;  ///< two-sided
  bool exact = false;  ///< whether p is exact or the normal approximation
};
/// The test of sample `a` against sample `b`.
UTest mann_whitney_u(const std::vector<Real>& a, const std::vector<Real>& b);

/// Two-sided Fisher exact test of "a and b succeed equally often", from successes out of trials
/// of each: the probability, with both margins fixed (hypergeometric), of every table at most as
/// likely as the one observed. p = 1 when either has no trial. Throws std::invalid_argument if a
/// count is negative or successes exceed trials.
Real fisher_exact(int successes_a, int trials_a, int successes_b, int trials_b);

/// Bonferroni's correction: the threshold a p-value must be under for `tests` tests together to
/// keep the chance of any false difference at `alpha` (alpha / tests; alpha when tests < 1).
Real bonferroni_threshold(Real alpha, int tests);

}  // namespace physplan::metrics
