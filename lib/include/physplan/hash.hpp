// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// FNV-1a, the hash physplan uses wherever a hash must be the same on every machine and in every
/// run: a run's seed from its identity, a scene file's content hash, the grid's cell lookup, the
/// colour of a planner the report does not know. Fast and well spread for short keys; not
/// cryptographic. Each word is mixed in as h = (h ^ word) * prime.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

namespace physplan {

/// The start value is 1469598103934665603, not FNV's published 14695981039346656037: every run
/// seed physplan has derived comes from it, so it stays.
inline constexpr std::uint64_t kFnvStart = 1469598103934665603ULL;
/// FNV's 64-bit prime, each word's multiplier.
inline constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

/// Over words (e.g. a grid cell's four std::int32_t coordinates), each taken as unsigned.
template <class Word>
constexpr std::uint64_t fnv1a(std::span<const Word> words) {
  std::uint64_t h = kFnvStart;
  for (Word w : words) h = (h ^ static_cast<std::make_unsigned_t<Word>>(w)) * kFnvPrime;
  return h;
}

/// Over the bytes of a string.
constexpr std::uint64_t fnv1a(std::string_view bytes) {
  return fnv1a(std::span<const char>(bytes.data(), bytes.size()));
}

}  // namespace physplan
