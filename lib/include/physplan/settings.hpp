// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What every settings struct's validate() checks, in one wording: the field, its value and the
/// range expected, e.g. "EstSettings.cells_per_axis = 0: expected a value in [1, 100000]".
///
///   ```
///   void EstSettings::validate() const {
///     check_range("EstSettings.goal_bias", goal_bias, 0.0, 1.0);
///     check_at_least("EstSettings.goal_control_samples", goal_control_samples, 1);
///   }
///   Est::Est(const Problem& problem, const EstSettings& settings)
///       : Planner(problem, validated(settings).seed), ...   // checked before anything is built
///   ```
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

#include "physplan/types.hpp"

namespace physplan {

namespace settings_detail {
/// A bound as written in a range: "1", "0.5", "100000".
template <class T>
std::string bound(T v) {
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(v);
  } else {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
    return text;
  }
}
}  // namespace settings_detail

/// Throws std::invalid_argument unless value lies in [low, high], or (low, high] when
/// `open_below`; the message names `field` and the range, and `note` follows the range,
/// e.g. " (0: never)".
template <class T>
void check_range(std::string_view field, T value, T low, T high, bool open_below = false,
                 std::string_view note = {}) {
  if ((open_below ? value > low : value >= low) && value <= high) return;
  throw std::invalid_argument(std::string(field) + " = " + std::to_string(value) +
                              ": expected a value in " + (open_below ? "(" : "[") +
                              settings_detail::bound(low) + ", " + settings_detail::bound(high) +
                              "]" + std::string(note));
}

/// Throws std::invalid_argument unless value >= low, naming `field` and the bound.
template <class T>
void check_at_least(std::string_view field, T value, T low) {
  if (value >= low) return;
  throw std::invalid_argument(std::string(field) + " = " + std::to_string(value) +
                              ": expected >= " + settings_detail::bound(low));
}

/// The settings, once their validate() has passed: for constructors' initialiser lists.
template <class Settings>
const Settings& validated(const Settings& settings) {
  settings.validate();
  return settings;
}

}  // namespace physplan
