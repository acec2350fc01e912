// SPDX-License-Identifier: BSD-3-Clause
// The benchmark's report: see report.hpp. Sections: animations, index.md, write_report.
#include "physplan/bench/report.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "physplan/bench/figures.hpp"
#include "physplan/bench/format.hpp"
#include "physplan/bench/output_files.hpp"
#include "physplan/bench/page.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/pictures.hpp"
#include "physplan/bench/runs_csv.hpp"
#include "physplan/bench/scaling.hpp"
#include "physplan/bench/scene_info.hpp"
#include "physplan/bench/summary_markdown.hpp"

namespace physplan::bench {

namespace {

namespace fs = std::filesystem;

// --- Animations ---------------------------------------------------------------------------------

// The first successful run of every scene x planner, re-simulated from its record and animated;
// one line each saying what was written, or why nothing was.
std::vector<std::string> write_animations(const BenchmarkSummary& s,
                                          const std::vector<RunRecord>& records,
                                          const std::vector<SceneInfo>& scenes,
                                          const std::string& out_dir,
                                          std::vector<std::string>& failed) {
  std::vector<std::string> lines;
  for (const std::string& scene : s.scenes) {
    const SceneInfo* info = find_scene(scenes, scene);
    for (const std::string& planner : s.planners) {
      const CellSummary* c = s.find(scene, planner);
      if (c == nullptr) continue;
      const std::string label = planner_label(planner);
      if (c->first_success < 0) {
        lines.push_back(fmt::format("none for {} on {}: no successful run", label, scene));
        continue;
      }
      if (info == nullptr || !info->scene) {
        lines.push_back(
            fmt::format("none for {} on {}: the scene file could not be read", label, scene));
        continue;
      }
      const auto run = std::find_if(records.begin(), records.end(), [&](const RunRecord& r) {
        return r.scene == scene && r.planner == planner && r.run == c->first_success;
      });
      const std::string name = animation_file(scene, planner);
      try {
        const Replay solution = replay(*info->scene, run->controls, run->steps);
        const AnimationInfo a = write_animation(
            *info->scene, solution, (fs::path(out_dir) / name).string(),
            {fmt::format("{} on {}, run {}", label, scene, run->run), planner_colour(planner)});
        lines.push_back(fmt::format("`{}`: {} on {}, run {} (the first successful run), {:.1f} s{}",
                                    name, label, scene, run->run, a.duration,
                                    a.complete ? ""
                                               : " — the replay stopped at an invalid step, so "
                                                 "the controls do not reproduce the run"));
      } catch (const std::invalid_argument& e) {  // a record whose controls do not fit its scene
        lines.push_back(fmt::format("none for {} on {}: {}", label, scene, e.what()));
      } catch (const std::runtime_error& e) {  // the file cannot be written
        lines.push_back(fmt::format("none for {} on {}: {}", label, scene, e.what()));
        failed.emplace_back(e.what());
      }
    }
  }
  return lines;
}

// --- index.md ---------------------------------------------------------------------------------

std::string describe_file(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  if (name == "summary.md") return "the tables: success, metrics, rule rejections, pairwise tests";
  if (name == "index.md") return "this list";
  if (name == "index.html")
    return "the report as one page: tables, figures, pictures (open it in a browser)";
  if (name == "runs.csv") return "every run, one row (the controls omitted)";
  if (ends(".jsonl")) return "the run records, one JSON object per line (resume, merge)";
  if (ends(".log")) return "OMPL benchmark log: `ompl_benchmark_statistics *.log -d results.db`";
  if (name == "figure_time_distribution.svg")
    return "every run's planning time per scene and planner: boxes over the runs, log axis";
  if (name == "figure_success_over_time.svg")
    return "the share of runs solved by time t, per scene and overall";
  if (name == "figure_cost_over_time.svg")
    return "the median best cost (the --objective) against time per scene, 95 % band, log axis";
  if (name == "figure_scaling.svg")
    return "median time against the number of movable bodies, per planner, log-log, 95 % bands";
  if (name == "figure_time.svg")
    return "mean planning time per scene and overall, log axis, 95 % CIs (paper's Fig. 4)";
  if (starts("figure_"))
    return "bar chart per scene and overall, 95 % CI error bars (paper's Figs. 5-8)";
  if (starts("animation_")) return "animated SVG of the first successful run (paper's Fig. 2)";
  if (starts("solution_") || starts("tree_"))
    return "the tree and the solution of run 0 (paper's Fig. 3)";
  if (ends(".json")) return "the benchmark's configuration";
  if (name == kLockFile) return "locked while a physplan-bench process writes this folder";
  return "";
}

std::string index_markdown(const std::string& out_dir) {
  std::vector<std::string> names;  // relative to the folder (pictures/tree_... included)
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(out_dir))
    if (e.is_regular_file()) names.push_back(fs::relative(e.path(), out_dir).generic_string());
  if (std::find(names.begin(), names.end(), "index.md") == names.end()) names.push_back("index.md");
  auto rank = [](const std::string& path) {
    const std::string n = fs::path(path).filename().string();
    for (int i = 0;
         const char* prefix : {"index.html", "summary", "index", "runs", "results", "config",
                               "figure_", "solution_", "tree_", "animation_"}) {
      if (n.rfind(prefix, 0) == 0) return i;
      ++i;
    }
    return n.size() > 4 && n.substr(n.size() - 4) == ".log" ? 6 : 20;
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
  });
  std::string out = "# physplan-bench output\n\n";
  for (const std::string& n : names) {
    const std::string what = describe_file(n);
    out += fmt::format("- [{}]({}){}\n", n, n, what.empty() ? "" : ": " + what);
  }
  return out;
}

}  // namespace

// --- write_report -----------------------------------------------------------------------------

void write_report(const Config& config, const std::vector<RunRecord>& records) {
  std::ostringstream quiet;
  write_report(config, records, quiet);
}

void write_report(const Config& config, const std::vector<RunRecord>& records,
                  std::ostream& terminal, const ReportOptions& options) {
  const std::string& dir = config.out_dir;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir))
    throw std::runtime_error("physplan-bench report: cannot create the output folder '" + dir +
                             "'" + (error ? ": " + error.message() : ""));

  const BenchmarkSummary summary = summarise(config, records);
  const std::vector<SceneInfo> scenes = load_scene_infos(config, summary.scenes);
  const std::string length_unit = common_length_unit(scenes);
  // Every file is attempted; those that cannot be written are named together at the end.
  std::vector<std::string> failed;
  const auto attempt = [&](const auto& write) {
    try {
      write();
    } catch (const std::runtime_error& e) {
      failed.emplace_back(e.what());
    }
  };
  auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  const std::vector<std::string> animation_lines =
      options.animations ? write_animations(summary, records, scenes, dir, failed)
                         : std::vector<std::string>{"not requested"};
  attempt([&] { write_figures(summary, records, dir, length_unit); });
  const std::vector<ScalingScene> scaling = scaling_scenes(summary, scenes);
  if (!scaling.empty())
    attempt([&] { scaling_figure(path("figure_scaling.svg"), summary, scaling); });
  for (const std::string& scene : summary.scenes)
    attempt(
        [&] { write_ompl_log(config, scene, records, path(file_part(scene) + ".log"), options); });
  attempt([&] { write_runs_csv(records, path("runs.csv")); });
  const std::string text =
      summary_markdown(config, summary, records, scenes, length_unit, animation_lines);
  attempt([&] { write_text(path("summary.md"), text); });
  // The page last but one: it shows only the files that are there.
  attempt([&] { write_page(config, summary, records, scenes, length_unit, path("index.html")); });
  attempt([&] { write_text(path("index.md"), index_markdown(dir)); });
  terminal << text;
  if (!failed.empty()) {
    std::string list;
    for (const std::string& f : failed) list += "\n  " + f;
    throw std::runtime_error("physplan-bench report: " + std::to_string(failed.size()) +
                             " file(s) could not be written:" + list);
  }
}

}  // namespace physplan::bench
