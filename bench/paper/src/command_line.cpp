// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/command_line.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "physplan/bench/plugin.hpp"
#include "physplan/bench/process_pool.hpp"
#include "physplan/bench/runner.hpp"
#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/planners/registry.hpp"

namespace physplan::bench {

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

[[noreturn]] void refuse(const std::string& flag, const std::string& text,
                         const std::string& expected) {
  throw std::invalid_argument(flag + " '" + text + "': expected " + expected);
}

// A whole number in [low, high], digits only (an optional '-' for a negative low).
template <typename Int>
Int whole_number(const std::string& flag, const std::string& text, Int low, Int high) {
  const std::string expected =
      "a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  Int value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || value < low || value > high)
    refuse(flag, text, expected);
  return value;
}

// "K/N", both whole numbers, nothing else.
void parse_shard(const std::string& text, Config& config) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || text.find('/', slash + 1) != std::string::npos)
    refuse("--shard", text, "K/N, e.g. 2/4");
  constexpr int kMax = 1 << 30;
  config.shard_index = whole_number<int>("--shard", text.substr(0, slash), 1, kMax);
  config.shard_count = whole_number<int>("--shard", text.substr(slash + 1), 1, kMax);
  if (config.shard_index > config.shard_count) refuse("--shard", text, "K/N with 1 <= K <= N");
}

double seconds(const std::string& flag, const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  const std::string expected = "a finite number of seconds in (0, " +
                               std::to_string(static_cast<long long>(kMaxTimeLimit)) + "]";
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value) ||
      value <= 0.0 || value > kMaxTimeLimit)
    refuse(flag, text, expected);
  return value;
}

// Every registered planner but a tutorial's own ("my-...") and the optimising ones (they use
// the whole time limit; ask for them by name, e.g. sst).
std::string default_planners() {
  std::string names;
  for (const std::string& name : planner_names())
    if (name.rfind("my-", 0) != 0 && !planner_entry(name).optimises)
      names += (names.empty() ? "" : ",") + name;
  return names;
}

// "mass=0.1,friction=0.2,pose=1mm,angle=1deg,force=0": the keys given replace the defaults.
// A length takes its unit (mm, cm, m), an angle deg or rad; the fractions are plain numbers.
physics::Perturbation parse_perturbation(const std::string& text) {
  constexpr const char* kFlag = "--perturb";
  const std::string keys = "mass, friction, pose, angle or force";
  physics::Perturbation p;
  if (text.empty()) refuse(kFlag, text, "key=value pairs such as mass=0.1,pose=1mm");
  std::set<std::string> seen;
  std::stringstream in(text);
  for (std::string pair; std::getline(in, pair, ',');) {
    const std::size_t eq = pair.find('=');
    const std::string key = pair.substr(0, eq);
    if (eq == std::string::npos || key.empty())
      refuse(kFlag, text, "key=value pairs (" + keys + "), got '" + pair + "'");
    if (!seen.insert(key).second) refuse(kFlag, text, "each key once, got '" + key + "' twice");
    const std::string value = pair.substr(eq + 1);
    // The number at the front of `value` and what follows it.
    double number = 0.0;
    const char* end = value.data() + value.size();
    const auto [stop, error] = std::from_chars(value.data(), end, number);
    const std::string unit = error == std::errc() ? std::string(stop, end) : std::string();
    const bool is_number = !value.empty() && error == std::errc() && std::isfinite(number);
    const auto bad = [&](const std::string& expected) {
      refuse(kFlag, text, "key '" + key + "' " + expected + ", got '" + value + "'");
    };
    const auto fraction = [&](double high) {
      if (!is_number || !unit.empty() || number < 0.0 || number > high)
        bad(fmt::format("to be a fraction in [0, {:g}] (0.1: +-10 %)", high));
      return number;
    };
    if (key == "mass") {
      p.mass = fraction(0.9);
    } else if (key == "friction") {
      p.friction = fraction(1.0);
    } else if (key == "force") {
      p.force = fraction(1.0);
    } else if (key == "pose") {
      const double metres = unit == "mm" ? 1e-3 : unit == "cm" ? 1e-2 : unit == "m" ? 1.0 : 0.0;
      if (!is_number || metres == 0.0 || number < 0.0 || number * metres > 1.0)
        bad("to be a length with its unit, mm, cm or m, at most 1 m (e.g. pose=1mm)");
      p.pose_m = number * metres;
    } else if (key == "angle") {
      const double degrees = unit == "deg" ? 1.0 : unit == "rad" ? 180.0 / 3.14159265358979 : 0.0;
      if (!is_number || degrees == 0.0 || number < 0.0 || number * degrees > 180.0)
        bad("to be an angle with its unit, deg or rad, at most 180 deg (e.g. angle=1deg)");
      p.angle_deg = number * degrees;
    } else {
      refuse(kFlag, text, "keys " + keys + ", got '" + key + "'");
    }
  }
  if (text.back() == ',') refuse(kFlag, text, "key=value pairs, got an empty one at the end");
  return p;
}

int default_workers() {
  return static_cast<int>(
      std::clamp<unsigned>(std::thread::hardware_concurrency(), 1, kMaxWorkers));
}

}  // namespace

std::vector<std::string> arguments_from_text(std::string_view text) {
  std::vector<std::string> args;
  if (text.ends_with('\n')) text.remove_suffix(1);
  if (text.empty()) return args;
  for (std::size_t begin = 0;;) {
    const std::size_t end = text.find('\n', begin);
    args.emplace_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) return args;
    begin = end + 1;
  }
}

std::int64_t default_memory_limit_mb(int workers) {
  if (!can_limit_address_space()) return 0;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0;  // unknown: no limit
  const std::int64_t total_mb =
      static_cast<std::int64_t>(pages) * page / (std::int64_t{1024} * 1024);
  return std::max<std::int64_t>(256, total_mb * 3 / 4 / std::max(1, workers));
}

Command parse_command_line(const std::vector<std::string>& args) {
  CLI::App app{
      "physplan-bench: the paper's benchmark (scenes x planners x runs), its metrics, "
      "tables, OMPL logs and figures",
      "physplan-bench"};
  app.require_subcommand(0, 1);

  std::string scenes_text = "paper_a,paper_b,paper_c", planners_text = default_planners();
  std::vector<std::string> scene_files, plugins;
  std::string rules_text = std::string(knowledge::kPaperRules);
  std::string runs = "10", time_limit = fmt::format("{:g}", kDefaultTimeLimit), seed = "1", workers,
              out = "results", shard = "1/1", memory_limit,
              objective = std::string(kDefaultObjective),
              robustness = std::to_string(knowledge::RobustnessSettings{}.worlds), perturb;
  bool resume = false, no_rules = false;
  app.add_option("--scenes", scenes_text, "comma-separated scene names or files")
      ->capture_default_str();
  app.add_option("files", scene_files, "scene files (instead of --scenes)");
  app.add_option("--planners", planners_text, "comma-separated registered planners")
      ->capture_default_str();
  app.add_option("--runs", runs, "runs per scene and planner, at most " + std::to_string(kMaxRuns))
      ->capture_default_str();
  app.add_option("--time-limit", time_limit, "seconds per run (the paper: 500)")
      ->capture_default_str();
  app.add_option("--seed", seed, "base seed in [0, 2^64 - 1]; each run's seed derives from it")
      ->capture_default_str();
  app.add_option("--workers", workers, "parallel runs (default: the number of cores)");
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_flag("--resume", resume, "continue the runs already in --out");
  app.add_option("--shard", shard, "run only shard K of N (K/N), e.g. for a Slurm array")
      ->capture_default_str();
  app.add_flag("--no-rules", no_rules,
               "plan with physics' own checks only (no manipulation rules)");
  app.add_option("--rules", rules_text,
                 "comma-separated registered rules planned with and checked; 'paper' is the "
                 "paper's three (axis-only, in-bounds, free-push)")
      ->capture_default_str();
  app.add_option("--plugin", plugins,
                 "a shared library adding planners or rules (physplan_add_planner_plugin); "
                 "repeatable; loaded before the other flags are read")
      ->allow_extra_args(false);
  app.add_option("--memory-limit", memory_limit,
                 "address-space limit of each worker process (it plans run after run) in MB, "
                 "0 for none (default: 3/4 of the memory shared among the workers)");
  app.add_option("--objective", objective,
                 "the cost of every run's best cost over time, which optimising planners (sst) "
                 "minimise: duration, path_length, action, smoothness or work")
      ->capture_default_str();
  app.add_option("--robustness", robustness,
                 "replay every successful run's controls in K perturbed worlds (0: off)")
      ->capture_default_str();
  app.add_option("--perturb", perturb,
                 "how the worlds differ, e.g. mass=0.1,friction=0.2,pose=1mm,angle=1deg,force=0 "
                 "(uniform +-10 % mass, +-20 % friction, start within 1 mm and 1 deg, no force "
                 "error: the defaults; keys not given keep theirs)");

  CLI::App* merge = app.add_subcommand("merge", "join the results of several shards and report");
  MergeCommand merge_command;
  merge->add_option("dirs", merge_command.dirs, "result folders")->required();
  merge->add_option("--out", merge_command.out, "output folder")->required();
  merge->add_flag("--force", merge_command.force, "replace the results already in --out");

  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return HelpCommand{(*merge ? merge : &app)->help()};
  } catch (const CLI::CallForAllHelp&) {
    return HelpCommand{app.help("", CLI::AppFormatMode::All)};
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(std::string(e.what()) + " (physplan-bench --help lists the flags)");
  }

  if (*merge) {
    if (merge_command.out.empty())
      throw std::invalid_argument("merge --out: expected a folder, got an empty name");
    return merge_command;
  }
  BenchCommand command;
  Config& config = command.config;
  command.resume = resume;
  if (!scene_files.empty() && app.count("--scenes") > 0)
    throw std::invalid_argument("scene files given both as arguments and with --scenes ('" +
                                scenes_text + "'): use one of the two");
  for (const std::string& name : scene_files.empty() ? split(scenes_text) : scene_files)
    config.scenes.push_back(resolve_scene(name));
  config.planners = split(planners_text);
  config.runs = whole_number<int>("--runs", runs, 1, kMaxRuns);
  config.time_limit = seconds("--time-limit", time_limit);
  config.seed =
      whole_number<std::uint64_t>("--seed", seed, 0, std::numeric_limits<std::uint64_t>::max());
  config.workers =
      workers.empty() ? default_workers() : whole_number<int>("--workers", workers, 1, kMaxWorkers);
  config.out_dir = out;
  parse_shard(shard, config);
  config.rules = !no_rules;
  if (no_rules && app.count("--rules") > 0)
    throw std::invalid_argument("--rules '" + rules_text +
                                "' and --no-rules: expected one of the two");
  config.rule_names = split(rules_text);
  for (const std::string& path : plugins) {
    config.plugins.push_back(plugin_ref(path));
    for (std::size_t i = 0; i + 1 < config.plugins.size(); ++i)
      if (config.plugins[i].file == config.plugins.back().file)
        throw std::invalid_argument("--plugin " + path + ": given twice");
  }
  config.memory_limit_mb =
      memory_limit.empty()
          ? default_memory_limit_mb(config.workers)
          : whole_number<std::int64_t>("--memory-limit", memory_limit, 0, std::int64_t{1} << 40);
  config.objective = objective;
  config.robustness.worlds =
      whole_number<int>("--robustness", robustness, 0, knowledge::kMaxWorlds);
  if (app.count("--perturb") > 0) config.robustness.perturbation = parse_perturbation(perturb);
  config.version = PHYSPLAN_VERSION;
  validate(config);
  return command;
}

}  // namespace physplan::bench
