// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/record.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "physplan/hash.hpp"

namespace physplan::bench {

using nlohmann::json;

namespace {

// The robustness check's model, as config.json holds it: the numbers and what they mean.
json robustness_json(const knowledge::RobustnessSettings& r) {
  const physics::Perturbation& p = r.perturbation;
  return {{"worlds", r.worlds},
          {"mass", p.mass},
          {"friction", p.friction},
          {"pose_m", p.pose_m},
          {"angle_deg", p.angle_deg},
          {"force", p.force},
          {"model", p.describe() + "; every draw uniform, world k seeded from the run's seed and k "
                                   "(physics/perturbation.hpp)"}};
}

}  // namespace

json to_json(const Config& c) {
  json scenes = json::array();
  for (const SceneRef& s : c.scenes)
    scenes.push_back({{"name", s.name}, {"file", s.file}, {"content_hash", s.hash}});
  json plugins = json::array();
  for (const PluginRef& p : c.plugins)
    plugins.push_back({{"file", p.file}, {"content_hash", p.hash}});
  return {{"scenes", scenes},
          {"planners", c.planners},
          {"planner_settings", c.planner_settings},
          {"objective", c.objective},
          {"runs", c.runs},
          {"time_limit", c.time_limit},
          {"seed", c.seed},
          {"rules", c.rules},
          {"rule_names", c.rule_names},
          {"plugins", plugins},
          {"workers", c.workers},
          {"shard", {c.shard_index, c.shard_count}},
          {"memory_limit_mb", c.memory_limit_mb},
          {"robustness", robustness_json(c.robustness)},
          {"out_dir", c.out_dir},
          {"version", c.version}};
}

std::string rules_in_words(const Config& c) {
  if (!c.rules) return "paper rules off";
  if (c.rule_names == std::vector<std::string>{"paper"}) return "paper rules on";
  return fmt::format("rules {}", fmt::join(c.rule_names, ", "));
}

namespace {

// Typed access to config.json, every mistake named: "DIR/config.json: field 'runs': expected an
// integer, got a string".
class ConfigReader {
 public:
  explicit ConfigReader(std::string file) : file_(std::move(file)) {}

  const json& at(const json& j, const std::string& field) const {
    if (!j.is_object()) fail(field, "an object holding it", j);
    const auto it = j.find(field);
    if (it == j.end()) throw std::invalid_argument(file_ + ": field '" + field + "' is missing");
    return *it;
  }
  std::string text(const json& j, const std::string& field) const {
    const json& v = at(j, field);
    if (!v.is_string()) fail(field, "a string", v);
    return v.get<std::string>();
  }
  std::int64_t integer(const json& j, const std::string& field, std::int64_t low,
                       std::int64_t high) const {
    const json& v = at(j, field);
    if (!v.is_number_integer() || v.get<std::int64_t>() < low || v.get<std::int64_t>() > high)
      fail(field, "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]", v);
    return v.get<std::int64_t>();
  }
  std::uint64_t unsigned_integer(const json& j, const std::string& field) const {
    const json& v = at(j, field);
    if (!v.is_number_unsigned()) fail(field, "an integer in [0, 2^64 - 1]", v);
    return v.get<std::uint64_t>();
  }
  double number(const json& j, const std::string& field) const {
    const json& v = at(j, field);
    if (!v.is_number()) fail(field, "a number", v);
    return v.get<double>();
  }
  bool boolean(const json& j, const std::string& field) const {
    const json& v = at(j, field);
    if (!v.is_boolean()) fail(field, "true or false", v);
    return v.get<bool>();
  }
  const json& array(const json& j, const std::string& field) const {
    const json& v = at(j, field);
    if (!v.is_array()) fail(field, "an array", v);
    return v;
  }
  [[noreturn]] void fail(const std::string& field, const std::string& expected,
                         const json& got) const {
    throw std::invalid_argument(file_ + ": field '" + field + "': expected " + expected + ", got " +
                                got.dump().substr(0, 60));
  }

 private:
  std::string file_;
};

}  // namespace

Config config_from_json(const json& j, const std::string& file) {
  const ConfigReader read(file);
  Config c;
  for (const json& s : read.array(j, "scenes"))
    c.scenes.push_back({read.text(s, "name"), read.text(s, "file"), read.text(s, "content_hash")});
  for (const json& p : read.array(j, "planners")) {
    if (!p.is_string()) read.fail("planners", "an array of names", p);
    c.planners.push_back(p.get<std::string>());
  }
  const json& settings = read.at(j, "planner_settings");
  if (!settings.is_object()) read.fail("planner_settings", "an object of strings", settings);
  for (const auto& [key, value] : settings.items())
    c.planner_settings[key] = read.text(settings, key);
  c.objective = read.text(j, "objective");
  c.runs = static_cast<int>(read.integer(j, "runs", 1, kMaxRuns));
  c.time_limit = read.number(j, "time_limit");
  c.seed = read.unsigned_integer(j, "seed");
  c.rules = read.boolean(j, "rules");
  // Folders written before --rules and --plugin existed have neither field: the paper's rules,
  // no plugin.
  if (j.contains("rule_names")) {
    c.rule_names.clear();
    for (const json& r : read.array(j, "rule_names")) {
      if (!r.is_string()) read.fail("rule_names", "an array of names", r);
      c.rule_names.push_back(r.get<std::string>());
    }
  }
  if (j.contains("plugins"))
    for (const json& p : read.array(j, "plugins"))
      c.plugins.push_back({read.text(p, "file"), read.text(p, "content_hash")});
  c.workers = static_cast<int>(read.integer(j, "workers", 1, kMaxWorkers));
  const json& shard = read.array(j, "shard");
  const auto positive = [](const json& v) {
    return v.is_number_unsigned() && v.get<std::uint64_t>() >= 1 &&
           v.get<std::uint64_t>() <= 1 << 30;
  };
  if (shard.size() != 2 || !positive(shard[0]) || !positive(shard[1]) || shard[0] > shard[1])
    read.fail("shard", "[K, N] with 1 <= K <= N", shard);
  c.shard_index = shard[0].get<int>();
  c.shard_count = shard[1].get<int>();
  c.memory_limit_mb = read.integer(j, "memory_limit_mb", 0, std::int64_t{1} << 40);
  c.out_dir = read.text(j, "out_dir");
  c.version = read.text(j, "version");
  if (!j.contains("robustness")) {  // written before the check existed: its runs had none
    c.robustness.worlds = 0;
    return c;
  }
  const json& r = read.at(j, "robustness");
  c.robustness.worlds = static_cast<int>(read.integer(r, "worlds", 0, knowledge::kMaxWorlds));
  physics::Perturbation& p = c.robustness.perturbation;
  p.mass = read.number(r, "mass");
  p.friction = read.number(r, "friction");
  p.pose_m = read.number(r, "pose_m");
  p.angle_deg = read.number(r, "angle_deg");
  p.force = read.number(r, "force");
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": field 'robustness': " + e.what());
  }
  return c;
}

Config read_config(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file + ": cannot read it (" + std::strerror(errno) + ")");
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw std::invalid_argument(file + ": not a JSON document");
  return config_from_json(j, file);
}

namespace {
void put_optional(json& j, const char* key, const std::optional<double>& v) {
  j[key] = v ? json(*v) : json(nullptr);
}
std::optional<double> get_optional(const json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}
}  // namespace

json to_json(const RunRecord& r) {
  json j = {{"scene", r.scene},
            {"planner", r.planner},
            {"run", r.run},
            {"seed", r.seed},
            {"status", r.status},
            {"time", r.time},
            {"goal_distance", r.goal_distance},
            {"iterations", r.iterations},
            {"propagations", r.propagations},
            {"valid_steps", r.valid_steps},
            {"invalid_steps", r.invalid_steps},
            {"tree_size", r.tree_size},
            {"moving_body_steps", r.moving_body_steps},
            {"propagate_seconds", r.propagate_seconds},
            {"other_seconds", r.other_seconds},
            {"replay_reaches_goal", r.replay_reaches_goal},
            {"rules_respected", r.rules_respected},
            {"broken_rule", r.broken_rule},
            {"replay_error", r.replay_error},
            {"success", r.success},
            {"segments", r.segments},
            {"rule_rejections", r.rule_rejections},
            {"physics_stops", r.physics_stops},
            {"steps_checked", r.steps_checked},
            {"controls", r.controls},
            {"steps", r.steps},
            {"robust_worlds", r.robust_worlds},
            {"robustness_seconds", r.robustness_seconds},
            {"wall_seconds", r.wall_seconds}};
  if (!r.finished()) {  // only then: a finished run's record reads as it always did
    j["failure"] = r.failure;
    j["failure_output"] = r.failure_output;
  }
  put_optional(j, "action", r.action);
  put_optional(j, "power", r.power);
  put_optional(j, "smoothness", r.smoothness);
  put_optional(j, "duration", r.duration);
  put_optional(j, "path_length", r.path_length);
  put_optional(j, "robust_success", r.robust_success);
  // The series as three arrays, so that its times stand apart as a timing field.
  json costs = json::array(), iterations = json::array(), seconds = json::array();
  for (const RunRecord::CostSample& s : r.best_cost) {
    costs.push_back(s.cost);
    iterations.push_back(s.iterations);
    seconds.push_back(s.seconds);
  }
  j["best_cost"] = costs;
  j["best_cost_iterations"] = iterations;
  j["best_cost_seconds"] = seconds;
  return j;
}

RunRecord record_from_json(const json& j) {
  RunRecord r;
  r.scene = j.at("scene");
  r.planner = j.at("planner");
  r.run = j.at("run");
  r.seed = j.at("seed");
  r.status = j.at("status");
  r.time = j.at("time");
  r.goal_distance = j.at("goal_distance");
  r.iterations = j.at("iterations");
  r.propagations = j.at("propagations");
  r.valid_steps = j.at("valid_steps");
  r.invalid_steps = j.at("invalid_steps");
  r.tree_size = j.at("tree_size");
  r.moving_body_steps = j.value("moving_body_steps", std::int64_t{0});  // absent in older records
  r.propagate_seconds = j.at("propagate_seconds");
  r.other_seconds = j.at("other_seconds");
  r.replay_reaches_goal = j.at("replay_reaches_goal");
  r.rules_respected = j.at("rules_respected");
  r.broken_rule = j.at("broken_rule");
  r.replay_error = j.at("replay_error");
  r.success = j.at("success");
  r.segments = j.at("segments");
  r.rule_rejections = j.at("rule_rejections").get<std::map<std::string, std::int64_t>>();
  r.physics_stops = j.at("physics_stops").get<std::map<std::string, std::int64_t>>();
  r.steps_checked = j.at("steps_checked");
  r.controls = j.at("controls").get<std::vector<double>>();
  r.steps = j.at("steps").get<std::vector<int>>();
  r.wall_seconds = j.value("wall_seconds", 0.0);
  r.failure = j.value("failure", "");
  r.failure_output = j.value("failure_output", "");
  r.action = get_optional(j, "action");
  r.power = get_optional(j, "power");
  r.smoothness = get_optional(j, "smoothness");
  r.duration = get_optional(j, "duration");
  r.path_length = get_optional(j, "path_length");
  r.robust_success = get_optional(j, "robust_success");  // absent in records before the check
  r.robust_worlds = j.value("robust_worlds", 0);
  r.robustness_seconds = j.value("robustness_seconds", 0.0);
  const auto costs = j.at("best_cost").get<std::vector<double>>();
  const auto iterations = j.at("best_cost_iterations").get<std::vector<std::int64_t>>();
  const auto seconds = j.at("best_cost_seconds").get<std::vector<double>>();
  if (iterations.size() != costs.size() || seconds.size() != costs.size())
    throw std::invalid_argument(
        "best_cost, best_cost_iterations and best_cost_seconds: expected arrays of one length, "
        "got " +
        std::to_string(costs.size()) + ", " + std::to_string(iterations.size()) + " and " +
        std::to_string(seconds.size()));
  for (std::size_t i = 0; i < costs.size(); ++i)
    r.best_cost.push_back({costs[i], iterations[i], seconds[i]});
  return r;
}

json without_timing(const RunRecord& r) {
  json j = to_json(r);
  for (const std::string& field : kTimingFields) j.erase(field);
  return j;
}

bool same_outcome(const RunRecord& a, const RunRecord& b) {
  return without_timing(a) == without_timing(b);
}

std::string run_key(const std::string& scene, const std::string& planner, int run) {
  return scene + "/" + planner + "/" + std::to_string(run);
}

std::string content_hash(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in && !in.eof()) throw std::invalid_argument(file + ": cannot read it to hash its content");
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(bytes)));
  return hex;
}

std::uint64_t run_seed(std::uint64_t base, const std::string& scene, const std::string& planner,
                       int run) {
  const std::uint64_t h = fnv1a(run_key(scene, planner, run));  // over the identity
  std::uint64_t z = h ^ (base * 0x9E3779B97F4A7C15ULL);         // SplitMix64 finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::vector<RunRecord> read_records(const std::string& path) {
  std::vector<RunRecord> records;
  std::ifstream in(path);
  if (!in) return records;  // no file yet: no runs
  std::string line;
  int number = 0;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (const std::string& text : lines) {
    ++number;
    if (text.empty()) continue;
    json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) {
      if (number == static_cast<int>(lines.size())) {
        std::cerr << "physplan-bench: " << path << ":" << number
                  << ": skipping a truncated last line (a run interrupted while being written)\n";
        continue;
      }
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not a JSON object");
    }
    try {
      records.push_back(record_from_json(j));
    } catch (const std::exception& e) {  // a json::exception, or a field out of shape
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": malformed run record: " + e.what());
    }
  }
  return records;
}

}  // namespace physplan::bench
