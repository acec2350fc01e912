// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <mutex>

#include "physplan/planners/rrt.hpp"

namespace physplan {

// ---------------------------------------------------------------------------------------------
// Parameters

Parameters::Parameters(std::string planner, ParameterMap values)
    : planner_(std::move(planner)), values_(std::move(values)) {}

const std::string* Parameters::find(const std::string& key) {
  known_.push_back(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

Real Parameters::get_real(const std::string& key, Real fallback) {
  const std::string* text = find(key);
  if (text == nullptr) return fallback;
  Real value = 0.0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  check(error == std::errc{} && end == text->data() + text->size() && std::isfinite(value),
        "planner '" + planner_ + "': setting " + key + " = '" + *text + "': expected a number");
  return value;
}

std::int64_t Parameters::get_int(const std::string& key, std::int64_t fallback) {
  const std::string* text = find(key);
  if (text == nullptr) return fallback;
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  check(error == std::errc{} && end == text->data() + text->size(),
        "planner '" + planner_ + "': setting " + key + " = '" + *text + "': expected an integer");
  return value;
}

std::uint64_t Parameters::get_seed(const std::string& key, std::uint64_t fallback) {
  const std::string* text = find(key);
  if (text == nullptr) return fallback;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  check(error == std::errc{} && end == text->data() + text->size(),
        "planner '" + planner_ + "': setting " + key + " = '" + *text +
            "': expected a non-negative integer");
  return value;
}

std::string Parameters::get_string(const std::string& key, const std::string& fallback) {
  const std::string* text = find(key);
  return text == nullptr ? fallback : *text;
}

void Parameters::reject_unknown() const {
  for (const auto& [key, value] : values_) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string list;
    for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("planner '" + planner_ + "': unknown setting '" + key +
                                "'; known settings: " + list);
  }
}

// ---------------------------------------------------------------------------------------------
// The planners physplan ships. A new planner adds one entry here (or calls register_planner).

namespace {

NearestKind parse_nearest(const std::string& text) {
  if (text == "kdtree") return NearestKind::kKdTree;
  if (text == "linear") return NearestKind::kLinear;
  throw std::invalid_argument("setting nearest = '" + text + "': expected kdtree or linear");
}

std::unique_ptr<Planner> make_rrt(const Problem& problem, Parameters& p) {
  RrtSettings s;
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  s.control_samples = static_cast<int>(p.get_int("control_samples", s.control_samples));
  s.nearest = parse_nearest(p.get_string("nearest", "kdtree"));
  s.seed = p.get_seed("seed", s.seed);
  p.reject_unknown();
  return std::make_unique<Rrt>(problem, s);
}

// -- EST and KPIECE (planner engineers: add make_est, make_kpiece here) --
// -- end EST and KPIECE --

// -- SyCLoP (planner engineers: add make_syclop_rrt, make_syclop_est here) --
// -- end SyCLoP --

struct Registry {
  std::mutex mutex;
  std::vector<PlannerEntry> entries;
  Registry() {
    entries.push_back({"rrt", "kinodynamic RRT (LaValle and Kuffner 2001)", make_rrt});
    // -- EST and KPIECE entries --
    // -- SyCLoP entries --
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void register_planner(PlannerEntry entry) {
  check(!entry.name.empty(), "register_planner: expected a non-empty name");
  check(static_cast<bool>(entry.make), "register_planner: '" + entry.name + "' has no factory");
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (const PlannerEntry& e : r.entries)
    check(e.name != entry.name, "register_planner: a planner named '" + entry.name +
                                    "' is already registered");
  r.entries.push_back(std::move(entry));
}

std::vector<std::string> planner_names() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const PlannerEntry& e : r.entries) names.push_back(e.name);
  return names;
}

bool has_planner(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  return std::any_of(r.entries.begin(), r.entries.end(),
                     [&](const PlannerEntry& e) { return e.name == name; });
}

const PlannerEntry& planner_entry(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (const PlannerEntry& e : r.entries)
    if (e.name == name) return e;
  std::string list;
  for (const PlannerEntry& e : r.entries) list += (list.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown planner '" + std::string(name) + "'; known planners: " +
                              list);
}

std::unique_ptr<Planner> make_planner(std::string_view name, const Problem& problem,
                                      const ParameterMap& settings) {
  const PlannerEntry& entry = planner_entry(name);
  Parameters parameters(entry.name, settings);
  return entry.make(problem, parameters);
}

}  // namespace physplan
