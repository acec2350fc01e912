// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The planner registry: make a planner from its name and its settings written as text, so that
/// command lines, scene files and coursework can choose planners without recompiling.
///
///   ```
///   auto planner = make_planner("rrt", problem, {{"goal_bias", "0.1"}, {"seed", "7"}});
///   ```
///
/// Unknown names and unknown or malformed settings throw std::invalid_argument naming them and
/// listing what is known. A user's own planner is added with register_planner(), to the
/// program's one registry of planners (a NamedRegistry, physplan/named_registry.hpp: threads may
/// add and look up at once, and an entry, once added, stays as it is where it is).
///
/// Whoever runs many planners on one problem (the benchmark) may compute once what they would
/// each compute alike, and hand it to each as SharedEstimates (make_planner's last argument; a
/// factory reads it as Parameters::shared()). A planner given none computes its own; one that
/// has no use for an estimate ignores it. The caller vouches that an estimate was made for this
/// problem (the same scene, start and validity checks); planners check what they can.
#pragma once

#include <charconv>
#include <cmath>
#include <concepts>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "physplan/planner.hpp"
#include "physplan/planners/syclop/decomposition.hpp"

namespace physplan {

/// Settings as text, e.g. {"goal_bias", "0.05"}. Each factory reads what it knows through
/// Parameters and rejects the rest.
using ParameterMap = std::map<std::string, std::string>;

/// What make_planner() may hand every planner instead of each computing it alike.
struct SharedEstimates {
  /// SyCLoP's free volume per region (syclop::measure_free_volume() on the problem with the
  /// default decomposition settings, or those the SyCLoP planners are given).
  std::optional<syclop::FreeVolume> syclop_free_volume;
};

/// A factory's view of the settings: typed reads that name the planner and the setting when the
/// text is bad, and a record of what was read, so that reject_unknown() can refuse the rest.
class Parameters {
 public:
  /// `planner` names the planner in messages; `values` are its settings as text.
  Parameters(std::string planner, ParameterMap values, SharedEstimates shared = {});
  /// The setting `key` read as a number of the fallback's type (an integer: within that type's
  /// range), or `fallback` when it is not given; other text throws, naming the setting.
  ///@{
  Real get_real(const std::string& key, Real fallback) { return get_number(key, fallback); }
  template <std::integral Int>
  Int get_int(const std::string& key, Int fallback) {
    return get_number(key, fallback);
  }
  ///@}
  /// The setting `key` read as a seed (any 64-bit unsigned integer), or `fallback`.
  std::uint64_t get_seed(const std::string& key, std::uint64_t fallback) {
    return get_number(key, fallback);
  }
  /// The setting `key` as it is written, or `fallback`.
  std::string get_string(const std::string& key, const std::string& fallback);
  /// Throws if any key was never read: a typo is an error, never a silent default.
  void reject_unknown() const;
  /// The estimates make_planner() was given (empty ones when none).
  const SharedEstimates& shared() const { return shared_; }

 private:
  const std::string* find(const std::string& key);
  template <class Number>
  Number get_number(const std::string& key, Number fallback);
  std::string planner_;
  ParameterMap values_;
  SharedEstimates shared_;
  std::vector<std::string> known_;
};

/// One parser for every kind of number (get_real, get_int, get_seed).
template <class Number>
Number Parameters::get_number(const std::string& key, Number fallback) {
  const std::string* text = find(key);
  if (text == nullptr) return fallback;
  Number value{};
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  bool ok = error == std::errc{} && end == text->data() + text->size();
  std::string expected = "a number";
  if constexpr (std::is_floating_point_v<Number>) {
    ok = ok && std::isfinite(value);
  } else {
    expected = "an integer in [" + std::to_string(std::numeric_limits<Number>::min()) + ", " +
               std::to_string(std::numeric_limits<Number>::max()) + "]";
  }
  check(ok,
        "planner '" + planner_ + "': setting " + key + " = '" + *text + "': expected " + expected);
  return value;
}

/// Makes a planner for a problem from its settings; the factory calls reject_unknown() last.
using PlannerFactory = std::function<std::unique_ptr<Planner>(const Problem&, Parameters&)>;

/// A registered planner: its name, a line saying what it is, and its factory.
struct PlannerEntry {
  std::string name;         ///< e.g. "rrt"
  std::string description;  ///< one line
  /// Makes the planner from a problem and its settings.
  PlannerFactory make;
  /// An optimising (anytime) planner: it takes the setting "objective" (physplan/cost.hpp) and
  /// improves its solution until the budget ends, instead of stopping at the first.
  bool optimises = false;
};

/// Adds a planner; throws if the name is taken.
void register_planner(PlannerEntry entry);
/// The registered names, in registration order ("rrt", ...).
std::vector<std::string> planner_names();
/// Whether a planner of that name is registered.
bool has_planner(std::string_view name);
/// The entry of that name; throws std::invalid_argument listing the known names if none.
const PlannerEntry& planner_entry(std::string_view name);
/// A planner of that name for `problem`, with `settings` as text and the shared estimates; throws
/// std::invalid_argument naming an unknown planner or a setting that is unknown or bad.
std::unique_ptr<Planner> make_planner(std::string_view name, const Problem& problem,
                                      const ParameterMap& settings = {},
                                      const SharedEstimates& shared = {});

}  // namespace physplan
