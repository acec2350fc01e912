// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A seeded random generator. Every planner owns one; physplan has no global random state, so the
/// same seed gives the same result, bit for bit, on one machine.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "physplan/types.hpp"

namespace physplan {

/// A 64-bit Mersenne Twister (std::mt19937_64, whose sequence the standard fixes) with draws of
/// its own instead of std's distributions, whose results differ between standard libraries.
class Rng {
 public:
  /// Seeds the engine (seed 1 by default).
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

  /// Starts the sequence again from `seed`.
  void reseed(std::uint64_t seed) { engine_.seed(seed); }

  /// Uniform in [0, 1), from the top 53 bits of one 64-bit draw (the same on every compiler,
  /// unlike std::uniform_real_distribution).
  Real uniform01() { return static_cast<Real>(engine_() >> 11) * 0x1.0p-53; }

  /// Uniform in [low, high).
  Real uniform(Real low, Real high) { return low + (high - low) * uniform01(); }

  /// Uniform integer in [low, high], both included. Draws above the largest multiple of the range
  /// are rejected, so that every value is exactly equally likely.
  std::int64_t uniform_int(std::int64_t low, std::int64_t high) {
    const std::uint64_t range = static_cast<std::uint64_t>(high - low) + 1;
    if (range == 0) return static_cast<std::int64_t>(engine_());  // the full 64-bit range
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
    std::uint64_t draw = engine_();
    while (draw >= limit) draw = engine_();
    return low + static_cast<std::int64_t>(draw % range);
  }

  /// Standard normal by the Box-Muller transform (one of the pair is kept for the next call).
  Real normal(Real mean = 0.0, Real stddev = 1.0) {
    if (has_spare_) {
      has_spare_ = false;
      return mean + stddev * spare_;
    }
    Real u = 0.0;
    while (u <= 0.0) u = uniform01();
    const Real v = uniform01();
    const Real radius = std::sqrt(-2.0 * std::log(u));
    constexpr Real kTwoPi = 6.283185307179586476925;
    spare_ = radius * std::sin(kTwoPi * v);
    has_spare_ = true;
    return mean + stddev * radius * std::cos(kTwoPi * v);
  }

  /// |N(0, 1)| scaled so that most draws fall in [0, high]: used to prefer small indices.
  Real half_normal(Real high) { return std::fabs(normal(0.0, high / 3.0)); }

  /// The raw 64-bit draw, e.g. to seed a child generator.
  std::uint64_t next_u64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  Real spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace physplan
