// SPDX-License-Identifier: BSD-3-Clause
// The runner's configuration (runner.hpp): the jobs of a configuration, scenes found by name,
// the checks of a configuration before any work, and of a saved one against it (resume, merge).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "physplan/bench/runner.hpp"
#include "physplan/cost.hpp"
#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/planners/registry.hpp"

namespace physplan::bench {

namespace fs = std::filesystem;

std::vector<Job> enumerate_jobs(const Config& config) {
  std::vector<Job> mine;
  std::size_t i = 0;
  for (std::size_t s = 0; s < config.scenes.size(); ++s)
    for (const std::string& planner : config.planners)
      for (int run = 0; run < config.runs; ++run, ++i)
        if (static_cast<int>(i % static_cast<std::size_t>(config.shard_count)) + 1 ==
            config.shard_index)
          mine.push_back(
              {s, planner, run, run_seed(config.seed, config.scenes[s].name, planner, run)});
  return mine;
}

namespace {

// <prefix>/share/physplan/scenes when the running program is <prefix>/bin/...: an installed
// physplan-bench finds its scenes wherever the prefix was moved (dpkg -x into a scratch folder).
std::string installed_scene_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.parent_path().filename() != "bin") return {};
  const fs::path folder = exe.parent_path().parent_path() / "share" / "physplan" / "scenes";
  return fs::is_directory(folder, ec) ? folder.string() : std::string{};
}

// Where a scene's name is looked up, in order: $PHYSPLAN_SCENES, the installed share folder,
// the source tree's bench/scenes; each with its generated families in clutter/ (clutter-10 ...
// 200) and lane/ (lane-10 ... 200).
std::vector<std::string> scene_folders() {
  std::vector<std::string> roots;
  if (const char* env = std::getenv("PHYSPLAN_SCENES")) roots.emplace_back(env);
  if (std::string installed = installed_scene_folder(); !installed.empty())
    roots.push_back(std::move(installed));
  roots.emplace_back(PHYSPLAN_SCENE_DIR);
  std::vector<std::string> folders;
  for (const std::string& root : roots) {
    folders.push_back(root);
    folders.push_back(root + "/clutter");
    folders.push_back(root + "/lane");
  }
  return folders;
}

// "paper_a, paper_b, paper_c, clutter-10, ...": the names resolve_scene knows, folder by folder,
// shorter names first within one (clutter-20 before clutter-100).
std::string known_scene_names() {
  const auto shorter = [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  };
  std::set<std::string> listed;
  std::string text;
  for (const std::string& folder : scene_folders()) {
    std::set<std::string, decltype(shorter)> names(shorter);
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
      if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
    for (const std::string& n : names)
      if (listed.insert(n).second) text += (text.empty() ? "" : ", ") + n;
  }
  return text;
}

}  // namespace

SceneRef resolve_scene(const std::string& name_or_file) {
  const std::string& s = name_or_file;
  std::error_code ec;
  const bool is_path = s.find('/') != std::string::npos || s.ends_with(".yaml") ||
                       s.ends_with(".yml") || fs::is_regular_file(s, ec);
  if (is_path) {
    if (fs::is_regular_file(s, ec)) return {fs::path(s).stem().string(), s, content_hash(s)};
    const bool with_yaml = fs::is_regular_file(s + ".yaml", ec);
    throw std::invalid_argument("--scenes: no scene file '" + s + "'" +
                                (with_yaml ? " (did you mean '" + s + ".yaml'?)" : "") +
                                "; expected a scene file or a known scene (" + known_scene_names() +
                                ")");
  }
  if (!s.empty())
    for (const std::string& folder : scene_folders()) {
      const fs::path file = fs::path(folder) / (s + ".yaml");
      if (fs::is_regular_file(file, ec)) return {s, file.string(), content_hash(file.string())};
    }
  throw std::invalid_argument("--scenes: '" + s + "' is neither a known scene (" +
                              known_scene_names() + ") nor a scene file");
}

void validate(const Config& c) {
  check(!c.scenes.empty(), "--scenes: expected at least one scene");
  check(!c.planners.empty(), "--planners: expected at least one planner");
  std::set<std::string> planners;
  for (const std::string& p : c.planners) {
    check(planners.insert(p).second, "--planners: planner '" + p + "' is given twice");
    if (has_planner(p)) continue;
    std::string known;
    for (const std::string& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--planners: unknown planner '" + p + "'; known: " + known);
  }
  parse_objective(c.objective, "--objective");
  knowledge::expand_rule_names(c.rule_names, "--rules");
  std::map<std::string, std::string> scenes;  // name -> file
  for (const SceneRef& s : c.scenes) {
    const auto [it, fresh] = scenes.emplace(s.name, s.file);
    check(fresh, it->second == s.file
                     ? "--scenes: scene '" + s.name + "' is given twice"
                     : "--scenes: two scenes are named '" + s.name + "' (" + it->second + " and " +
                           s.file + "); outputs are named by a file's stem: rename one");
  }
  check(c.runs >= 1 && c.runs <= kMaxRuns, "--runs " + std::to_string(c.runs) +
                                               ": expected a number of runs in [1, " +
                                               std::to_string(kMaxRuns) + "]");
  check(std::isfinite(c.time_limit) && c.time_limit > 0.0 && c.time_limit <= kMaxTimeLimit,
        "--time-limit " + std::to_string(c.time_limit) + ": expected seconds in (0, " +
            std::to_string(static_cast<long long>(kMaxTimeLimit)) + "]");
  check(c.workers >= 1 && c.workers <= kMaxWorkers, "--workers " + std::to_string(c.workers) +
                                                        ": expected a number in [1, " +
                                                        std::to_string(kMaxWorkers) + "]");
  check(c.shard_count >= 1 && c.shard_index >= 1 && c.shard_index <= c.shard_count,
        "--shard " + std::to_string(c.shard_index) + "/" + std::to_string(c.shard_count) +
            ": expected K/N with 1 <= K <= N");
  check(!c.out_dir.empty(), "--out: expected a folder, got an empty name");
  check(c.memory_limit_mb >= 0, "--memory-limit " + std::to_string(c.memory_limit_mb) +
                                    ": expected megabytes (0: no limit)");
  check(c.memory_limit_mb == 0 || can_limit_address_space(),
        "--memory-limit " + std::to_string(c.memory_limit_mb) +
            ": this build uses AddressSanitizer, whose shadow memory needs the address space; "
            "expected 0 (no limit)");
  try {
    c.robustness.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--robustness / --perturb: ") + e.what());
  }
  check(std::isfinite(c.kill_margin) && c.kill_margin >= 0.0,
        "kill_margin: expected a non-negative number of seconds");
}

void check_same_experiment(const Config& saved, const Config& now, const std::string& where,
                           bool resume) {
  const auto differs = [&](const std::string& what) {
    throw std::invalid_argument(where + " was written with " + what +
                                "; run with the same settings, or choose another --out");
  };
  // Plugins first (without one, its planners and rules are missing too), by content: a shard
  // may load the same build from another path.
  const auto loads = [](const Config& c, const PluginRef& p) {
    return std::any_of(c.plugins.begin(), c.plugins.end(),
                       [&](const PluginRef& q) { return q.hash == p.hash; });
  };
  for (const PluginRef& p : saved.plugins)
    if (!loads(now, p))
      differs("--plugin " + p.file + " (content hash " + p.hash +
              "), which is not loaded now: add the same --plugin (a planner or rule of it would "
              "be missing, or another build of it would plan differently)");
  for (const PluginRef& p : now.plugins)
    if (!loads(saved, p)) differs("no --plugin " + p.file + " (content hash " + p.hash + ")");
  std::vector<std::string> a, b;
  for (const SceneRef& s : saved.scenes) a.push_back(s.name);
  for (const SceneRef& s : now.scenes) b.push_back(s.name);
  if (a != b) differs("other --scenes");
  for (std::size_t i = 0; i < a.size(); ++i)
    if (saved.scenes[i].hash != now.scenes[i].hash)
      differs("another content of scene '" + a[i] + "' (" + now.scenes[i].file + ": content hash " +
              saved.scenes[i].hash + " then, " + now.scenes[i].hash + " now)");
  if (saved.planners != now.planners) differs("other --planners");
  for (const auto* m : {&saved.planner_settings, &now.planner_settings})
    for (const auto& [key, value] : *m) {
      const auto then = saved.planner_settings.find(key);
      const auto here = now.planner_settings.find(key);
      const auto text = [&](auto it, const auto& map) {
        return it == map.end() ? std::string("(not set)") : it->second;
      };
      if (then == saved.planner_settings.end() || here == now.planner_settings.end() ||
          then->second != here->second)
        differs("another planner setting " + key + " (" + text(then, saved.planner_settings) +
                " then, " + text(here, now.planner_settings) + " now)");
    }
  if (saved.objective != now.objective)
    differs("another --objective (" + saved.objective + " then, " + now.objective + " now)");
  if (saved.time_limit != now.time_limit) differs("another --time-limit");
  if (saved.seed != now.seed) differs("another --seed");
  if (saved.rules != now.rules) differs("another --no-rules setting");
  if (saved.rule_names != now.rule_names)
    differs(fmt::format("other --rules ({} then, {} now)", fmt::join(saved.rule_names, ","),
                        fmt::join(now.rule_names, ",")));
  const auto robustness = [](const Config& c) { return to_json(c).at("robustness"); };
  if (robustness(saved) != robustness(now))
    differs("another --robustness or --perturb (" + robustness(saved).dump() + " then, " +
            robustness(now).dump() + " now)");
  if (resume && (saved.shard_index != now.shard_index || saved.shard_count != now.shard_count))
    differs("another --shard (" + std::to_string(saved.shard_index) + "/" +
            std::to_string(saved.shard_count) + ")");
}

}  // namespace physplan::bench
