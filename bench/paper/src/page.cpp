// SPDX-License-Identifier: BSD-3-Clause
// The report's page: see page.hpp. Sections: pieces of HTML, the sections of the page, the page.
#include "physplan/bench/page.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "physplan/bench/cost_over_time.hpp"
#include "physplan/bench/figures.hpp"
#include "physplan/bench/format.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/pictures.hpp"
#include "physplan/bench/scaling.hpp"
#include "physplan/bench/tables.hpp"
#include "physplan/svg.hpp"

namespace physplan::bench {

namespace {

namespace fs = std::filesystem;

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 0 auto; max-width: 1180px; padding: 0 16px 40px;
       color: #222; line-height: 1.4; }
h1 { margin-top: 24px; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 4px; margin-top: 36px; }
nav a { margin-right: 10px; }
table { border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }
th, td { border: 1px solid #ddd; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f4f4f4; } td.r, th.r { text-align: right; }
.figures, .pictures { display: flex; flex-wrap: wrap; gap: 16px; }
figure { margin: 0; } figure img { max-width: 100%; border: 1px solid #eee; }
.pictures figure img { width: 380px; }
figcaption { font-size: 13px; color: #555; max-width: 800px; }
.description { font-style: italic; } .note { color: #555; font-size: 13px; }
)";

std::string esc(const std::string& text) { return xml_escape(text); }

// A caption written for Markdown: `code` spans as <code>, the rest escaped.
std::string inline_code(const std::string& text) {
  std::string out;
  bool code = false;
  std::size_t from = 0;
  for (std::size_t at = text.find('`'); at != std::string::npos; at = text.find('`', from)) {
    out += esc(text.substr(from, at - from)) + (code ? "</code>" : "<code>");
    code = !code;
    from = at + 1;
  }
  return out + esc(text.substr(from)) + (code ? "</code>" : "");
}

std::string list(const std::vector<std::string>& items) {
  std::string out = "<ul>\n";
  for (const std::string& item : items) out += "<li>" + esc(item) + "</li>\n";
  return out + "</ul>\n";
}

// A picture of the folder, if it is there: <figure> with the image and its caption.
std::string figure(const std::string& out_dir, const std::string& file, const std::string& alt,
                   const std::string& caption) {
  if (!fs::exists(fs::path(out_dir) / file)) return "";
  return fmt::format(
      "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><figcaption>{2}</figcaption>"
      "</figure>\n",
      esc(url_path(file)), esc(alt), esc(caption));
}

// --- The sections of the page -----------------------------------------------------------------

std::string links(const BenchmarkSummary& s, const std::string& out_dir) {
  std::vector<std::pair<std::string, std::string>> files{
      {"summary.md", "summary.md (the tables as text)"}, {"runs.csv", "runs.csv (every run)"}};
  for (const std::string& scene : s.scenes)
    files.emplace_back(file_part(scene) + ".log", "OMPL log of " + scene);
  files.emplace_back("results.jsonl", "results.jsonl (the records)");
  files.emplace_back("config.json", "config.json (the settings)");
  files.emplace_back("index.md", "index.md (every file)");
  std::string out = "<nav>Files: ";
  for (const auto& [file, label] : files)
    if (file == "summary.md" || file == "index.md" || fs::exists(fs::path(out_dir) / file))
      out += fmt::format("<a href=\"{}\">{}</a> ", esc(url_path(file)), esc(label));
  out += "</nav>\n<nav>Sections: <a href=\"#figures\">figures</a> ";
  for (std::size_t i = 0; i < s.scenes.size(); ++i)
    out += fmt::format("<a href=\"#scene-{}\">{}</a> ", i + 1, esc(s.scenes[i]));
  out += "<a href=\"#overall\">overall</a></nav>\n";
  return out;
}

// The robust success of the successful runs (summary.md says how it is measured) and its tests.
std::string robustness(const Config& config, const BenchmarkSummary& s,
                       const std::vector<RunRecord>& records, const std::string& scene) {
  std::string out = "<h3>Robustness in perturbed worlds</h3>\n";
  const bool checked = std::any_of(records.begin(), records.end(), [&](const RunRecord& r) {
    return r.scene == scene && r.robust_success.has_value();
  });
  if (!checked)
    return out + "<p>No run was checked (<code>--robustness 0</code>, or none succeeded).</p>\n";
  out += "<p class=\"note\">" +
         esc(fmt::format("The share of {} perturbed worlds ({}) in which a successful run's "
                         "controls, replayed open-loop, reach the goal with every rule respected.",
                         config.robustness.worlds, config.robustness.perturbation.describe())) +
         "</p>\n" + html(robustness_table(s, scene));
  const PairwiseTests t = robustness_tests(s, records, scene);
  if (t.table.rows.empty()) return out;
  out += "<p class=\"note\">" +
         esc(fmt::format("Mann-Whitney U, two-sided; * p < 0.05, ** below Bonferroni's 0.05 / {} "
                         "= {}.",
                         t.tests, p_value(t.threshold))) +
         "</p>\n" + html(t.table);
  if (t.readings.empty())
    out += "<p>" +
           esc(fmt::format("No pair of planners differs at p < 0.05 on {} in robust success.",
                           scene)) +
           "</p>\n";
  return out + list(t.readings);
}

// The best cost over time at fixed times, and its pairwise tests (as summary.md has them).
std::string cost_tables(const Config& config, const BenchmarkSummary& s,
                        const std::vector<RunRecord>& records, const std::string& scene,
                        const std::string& length_unit) {
  std::string out = "<h3>Best cost over time</h3>\n<p class=\"note\">" +
                    inline_code(cost_caption(config.objective)) + "</p>\n" +
                    html(cost_table(s, records, scene, length_unit));
  const PairwiseTests t = cost_tests(s, records, scene, length_unit);
  if (t.table.rows.empty()) return out;
  out += "<p class=\"note\">" + inline_code(cost_tests_caption(t, config.objective)) + "</p>\n" +
         html(t.table);
  if (t.readings.empty())
    out += "<p>" +
           esc(fmt::format("No pair of planners differs at p < 0.05 on {} in best {}.", scene,
                           objective_info(config.objective).title)) +
           "</p>\n";
  return out + list(t.readings);
}

std::string tables(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                   const std::string& scene, const std::string& length_unit, bool tests) {
  std::string out = "<h3>Outcome</h3>\n" + html(outcome_table(s, scene));
  out += "<h3>Metrics over successful runs</h3>\n" + html(metrics_table(s, scene, length_unit));
  out += "<h3>Rule rejections while planning</h3>\n" + list(rules_lines(s, scene));
  if (!tests) return out;
  out += "<h3>Pairwise tests</h3>\n";
  const PairwiseTests t = pairwise_tests(s, records, scene, length_unit);
  if (t.table.rows.empty())
    return out + "<p>Fewer than two planners ran here: no pairwise tests.</p>\n";
  out += "<p class=\"note\">" + inline_code(pairwise_caption(t)) + "</p>\n" + html(t.table);
  if (t.readings.empty())
    out += "<p>" + esc(fmt::format("No pair of planners differs at p < 0.05 on {}.", scene)) +
           "</p>\n";
  return out + list(t.readings);
}

std::string scene_section(const Config& config, std::size_t index, const SceneInfo* info,
                          const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                          const std::string& scene, const std::string& length_unit,
                          const std::string& out_dir) {
  std::string out = fmt::format("<section id=\"scene-{}\">\n<h2>{}</h2>\n", index + 1, esc(scene));
  if (info != nullptr && info->scene && !info->scene->description.empty())
    out += "<p class=\"description\">" + esc(info->scene->description) + "</p>\n";
  if (info != nullptr && !info->file.empty())
    out += "<p class=\"note\">scene file: " + esc(info->file) +
           (info->scene ? "" : " (could not be read: " + esc(info->error) + ")") + "</p>\n";
  out += tables(s, records, scene, length_unit, true);
  out += cost_tables(config, s, records, scene, length_unit);
  out += robustness(config, s, records, scene);
  std::string trees, animations;
  for (const std::string& planner : s.planners) {
    const std::string label = planner_label(planner);
    trees += figure(out_dir, tree_picture_file(scene, planner),
                    "tree and solution of " + label + " on " + scene,
                    label + ": run 0's tree and its solution");
    animations +=
        figure(out_dir, animation_file(scene, planner), "animation of " + label + " on " + scene,
               label + ": the first successful run, executed (it loops)");
  }
  if (!trees.empty())
    out += "<h3>Trees and solutions (the paper's Fig. 3)</h3>\n<div class=\"pictures\">\n" + trees +
           "</div>\n";
  if (!animations.empty())
    out += "<h3>Animations (the paper's Fig. 2)</h3>\n<div class=\"pictures\">\n" + animations +
           "</div>\n";
  return out + "</section>\n";
}

}  // namespace

// --- The page ---------------------------------------------------------------------------------

std::string page_html(const Config& config, const BenchmarkSummary& s,
                      const std::vector<RunRecord>& records, const std::vector<SceneInfo>& scenes,
                      const std::string& length_unit, const std::string& out_dir) {
  std::vector<std::string> labels;
  for (const std::string& p : s.planners) labels.push_back(planner_label(p));
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>physplan-bench results</title>\n<style>" + std::string(kStyle) + "</style>\n";
  out += "</head>\n<body>\n<h1>physplan-bench results</h1>\n";
  out += "<p>" +
         esc(fmt::format("physplan {} · scenes {} · planners {} · {} runs each · time limit {} s "
                         "per run · base seed {} · {} · {} runs recorded",
                         config.version.empty() ? "(version unknown)" : config.version,
                         fmt::join(s.scenes, ", "), fmt::join(labels, ", "), config.runs,
                         num(config.time_limit), config.seed, rules_in_words(config),
                         records.size())) +
         "</p>\n";
  out += "<p class=\"note\">" +
         esc("A run succeeds when the planner reports an exact solution and its controls, "
             "replayed from the start, reach the goal with every rule respected. Intervals are "
             "95 %: Wilson for success rates, Student's t for means, order statistics for "
             "medians. Lengths are in " +
             (length_unit == "L" ? std::string("each scene's unit (L)") : length_unit) + ".") +
         "</p>\n";
  out += links(s, out_dir);
  out += "<section id=\"figures\">\n<h2>Figures</h2>\n<div class=\"figures\">\n";
  for (const FigureInfo& f : figure_infos())
    out += figure(out_dir, "figure_" + f.key + ".svg", f.caption, f.caption);
  out += "</div>\n</section>\n";
  for (std::size_t i = 0; i < s.scenes.size(); ++i)
    out += scene_section(config, i, find_scene(scenes, s.scenes[i]), s, records, s.scenes[i],
                         length_unit, out_dir);
  out += "<section id=\"overall\">\n<h2>Overall (every scene's runs pooled)</h2>\n";
  out += tables(s, records, kOverall, length_unit, false) + "</section>\n";
  const std::vector<ScalingScene> scaling = scaling_scenes(s, scenes);
  if (!scaling.empty())
    out += "<section id=\"scaling\">\n<h2>Scaling with the number of movable bodies</h2>\n" +
           html(scaling_table(s, scaling)) + "</section>\n";
  return out + "</body>\n</html>\n";
}

void write_page(const Config& config, const BenchmarkSummary& summary,
                const std::vector<RunRecord>& records, const std::vector<SceneInfo>& scenes,
                const std::string& length_unit, const std::string& file) {
  write_text(file, page_html(config, summary, records, scenes, length_unit,
                             fs::path(file).parent_path().string()));
}

}  // namespace physplan::bench
