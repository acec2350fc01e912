// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/metrics/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace physplan::metrics {

namespace {

// Two-sided 97.5 % quantiles of Student's t for 1..30 degrees of freedom; 1.96 beyond.
Real t_quantile_975(int df) {
  static constexpr Real kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                      2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                      2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                      2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df <= 30) return kTable[df - 1];
  return 1.96 + 2.4 / df;  // within 0.3 % of the true quantile for df > 30
}

Real median_of_sorted(const std::vector<Real>& v) {
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Real binomial_cdf_half(int k, int n) {      // P(X <= k), X ~ Binomial(n, 1/2)
  Real sum = 0.0, term = std::pow(0.5, n);  // C(n, 0) / 2^n
  for (int i = 0; i <= k; ++i) {
    sum += term;
    term = term * (n - i) / (i + 1);
  }
  return sum;
}

// The median's interval [x_(k+1), x_(n-k)] of sorted values for the largest k with
// P(X <= k) <= 2.5 %; with fewer than 6 values no such k exists and the interval is the range.
Interval median_interval_of_sorted(const std::vector<Real>& v) {
  const int n = static_cast<int>(v.size());
  int k = -1;
  while (binomial_cdf_half(k + 1, n) <= 0.025) ++k;
  if (k < 0) return {v.front(), v.back()};
  return {v[static_cast<std::size_t>(k)], v[static_cast<std::size_t>(n - 1 - k)]};
}

Real normal_cdf(Real z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

Statistics describe(std::vector<Real> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](Real v) { return !std::isfinite(v); }),
      values.end());
  Statistics s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.n;
  s.median = median_of_sorted(values);
  s.mean_ci = {s.mean, s.mean};
  s.median_ci = {s.median, s.median};
  if (s.n < 2) return s;
  Real ss = 0.0;
  for (Real v : values) ss += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(ss / (s.n - 1));
  const Real half = t_quantile_975(s.n - 1) * s.stddev / std::sqrt(static_cast<Real>(s.n));
  s.mean_ci = {s.mean - half, s.mean + half};
  s.median_ci = median_interval_of_sorted(values);
  return s;
}

Median median_with_infinities(std::vector<Real> values) {
  check(!values.empty(), "median_with_infinities: expected at least one value");
  for (Real v : values)
    check(!std::isnan(v) && v != -std::numeric_limits<Real>::infinity(),
          "median_with_infinities: expected numbers or +infinity, got " + std::to_string(v));
  std::sort(values.begin(), values.end());
  // The mean of two middle values is infinite when the upper one is.
  return {median_of_sorted(values), median_interval_of_sorted(values)};
}

Real quantile(std::vector<Real> values, Real q) {
  check(q >= 0.0 && q <= 1.0, "quantile: expected 0 <= q <= 1, got " + std::to_string(q));
  values.erase(
      std::remove_if(values.begin(), values.end(), [](Real v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return std::numeric_limits<Real>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const Real h = q * static_cast<Real>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (h - static_cast<Real>(below)) * (values[above] - values[below]);
}

Rate success_rate(int successes, int trials) {
  Rate r{successes, trials, 0.0, {0.0, 0.0}};
  if (trials <= 0) return r;
  const Real n = trials, p = successes / n, z = 1.96;
  r.rate = p;
  const Real centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const Real half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  r.ci = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
  return r;
}

UTest mann_whitney_u(const std::vector<Real>& a, const std::vector<Real>& b) {
  UTest t;
  const int n1 = static_cast<int>(a.size()), n2 = static_cast<int>(b.size());
  if (n1 == 0 || n2 == 0) return t;
  // Rank the pooled sample, averaging the ranks of ties.
  std::vector<std::pair<Real, int>> pooled;  // value, sample (0 = a, 1 = b)
  pooled.reserve(a.size() + b.size());
  for (Real v : a) pooled.emplace_back(v, 0);
  for (Real v : b) pooled.emplace_back(v, 1);
  std::sort(pooled.begin(), pooled.end());
  const int n = n1 + n2;
  Real rank_sum_a = 0.0, tie_term = 0.0;
  bool ties = false;
  for (int i = 0; i < n;) {
    int j = i;
    while (j < n && pooled[j].first == pooled[i].first) ++j;
    const Real average_rank = 0.5 * (i + 1 + j);  // ranks i+1 .. j
    for (int k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_a += average_rank;
    const Real tied = j - i;
    if (tied > 1) ties = true;
    tie_term += tied * tied * tied - tied;
    i = j;
  }
  t.u = rank_sum_a - n1 * (n1 + 1) / 2.0;
  const Real mean_u = n1 * n2 / 2.0;

  if (!ties && n1 <= 20 && n2 <= 20) {
    // Exact: count the arrangements giving each U by the recurrence
    // N(u; m, k) = N(u - k; m - 1, k) + N(u; m, k - 1).
    const int max_u = n1 * n2;
    std::vector<std::vector<Real>> prev(n2 + 1, std::vector<Real>(max_u + 1, 0.0));
    for (int k = 0; k <= n2; ++k) prev[k][0] = 1.0;  // m = 0
    for (int m = 1; m <= n1; ++m) {
      std::vector<std::vector<Real>> cur(n2 + 1, std::vector<Real>(max_u + 1, 0.0));
      cur[0][0] = 1.0;
      for (int k = 1; k <= n2; ++k)
        for (int u = 0; u <= m * k; ++u)
          cur[k][u] = (u >= k ? prev[k][u - k] : 0.0) + cur[k - 1][u];
      prev = std::move(cur);
    }
    const std::vector<Real>& counts = prev[n2];
    const Real total = std::accumulate(counts.begin(), counts.end(), 0.0);
    const Real u_low = std::min(t.u, max_u - t.u);
    Real tail = 0.0;
    for (int u = 0; u <= static_cast<int>(u_low); ++u) tail += counts[u];
    t.p_value = std::min(1.0, 2.0 * tail / total);
    t.exact = true;
    return t;
  }
  const Real variance = n1 * n2 / 12.0 * ((n + 1) - tie_term / (static_cast<Real>(n) * (n - 1)));
  if (variance <= 0.0) return t;  // every value equal: no evidence of a difference
  const Real z = (std::fabs(t.u - mean_u) - 0.5) / std::sqrt(variance);
  t.p_value = std::min(1.0, 2.0 * (1.0 - normal_cdf(std::max(0.0, z))));
  return t;
}

Real fisher_exact(int successes_a, int trials_a, int successes_b, int trials_b) {
  if (successes_a < 0 || successes_b < 0 || successes_a > trials_a || successes_b > trials_b)
    throw std::invalid_argument("fisher_exact: expected 0 <= successes <= trials, got " +
                                std::to_string(successes_a) + "/" + std::to_string(trials_a) +
                                " and " + std::to_string(successes_b) + "/" +
                                std::to_string(trials_b));
  if (trials_a == 0 || trials_b == 0) return 1.0;
  const int successes = successes_a + successes_b, n = trials_a + trials_b;
  auto log_choose = [](int m, int k) {
    return std::lgamma(m + 1.0) - std::lgamma(k + 1.0) - std::lgamma(m - k + 1.0);
  };
  auto log_p = [&](int x) {  // the probability of x successes in a, in logs
    return log_choose(trials_a, x) + log_choose(trials_b, successes - x) - log_choose(n, successes);
  };
  // "At most as likely" up to rounding: a relative 1e-9, as ties of probability are common.
  const Real observed = log_p(successes_a);
  Real p = 0.0;
  for (int x = std::max(0, successes - trials_b); x <= std::min(successes, trials_a); ++x)
    if (log_p(x) <= observed + 1e-9) p += std::exp(log_p(x));
  return std::min(1.0, p);
}

Real bonferroni_threshold(Real alpha, int tests) { return alpha / std::max(1, tests); }

}  // namespace physplan::metrics
