// SPDX-License-Identifier: BSD-3-Clause
// Fingerprint: a 64-bit hash of a sequence of numbers and strings, for Problem::environment_key
// and the parts it is made of (a scene, a step validator's rules). FNV-1a over the values' bytes
// (a number by its bit pattern, a string by its length and characters), SplitMix64-finalised.
// Equal sequences give equal keys, in every process and on every run; key() is never 0, which
// Problem::environment_key reserves for "unknown".
//
//   Fingerprint f;
//   f.add(scene.radius);
//   f.add(scene.name);
//   problem.environment_key = f.key();
#pragma once

#include <bit>
#include <cstdint>
#include <string_view>

namespace physplan {

class Fingerprint {
 public:
  void add(double v) { add_bits(std::bit_cast<std::uint64_t>(v)); }
  void add(std::int64_t v) { add_bits(static_cast<std::uint64_t>(v)); }
  void add(std::uint64_t v) { add_bits(v); }
  void add(int v) { add(static_cast<std::int64_t>(v)); }
  void add(bool v) { add_bits(v ? 1 : 0); }
  void add(std::string_view text) {
    add(static_cast<std::uint64_t>(text.size()));
    for (const char c : text) byte(static_cast<unsigned char>(c));
  }
  void add(const char* text) { add(std::string_view(text)); }

  std::uint64_t key() const {
    std::uint64_t z = h_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return z == 0 ? 1 : z;  // 0 would mean "unknown"
  }

 private:
  void byte(unsigned char b) { h_ = (h_ ^ b) * 1099511628211ULL; }
  void add_bits(std::uint64_t bits) {
    for (int i = 0; i < 8; ++i) byte(static_cast<unsigned char>(bits >> (8 * i)));
  }
  std::uint64_t h_ = 1469598103934665603ULL;  // FNV-1a's offset basis
};

}  // namespace physplan
