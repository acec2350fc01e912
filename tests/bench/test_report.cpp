// SPDX-License-Identifier: BSD-3-Clause
// The benchmark report, from hand-made run records (no planning): the tables' numbers, the OMPL
// log's exact structure, the CSV, the figures, the pictures, the animation and the page.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "physplan/bench/figures.hpp"
#include "physplan/bench/ompl_log.hpp"
#include "physplan/bench/page.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/pictures.hpp"
#include "physplan/bench/report.hpp"
#include "physplan/bench/runs_csv.hpp"
#include "physplan/bench/scaling.hpp"
#include "physplan/bench/summary_markdown.hpp"
#include "physplan/bench/tables.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/physics/scene_svg.hpp"

namespace physplan::bench {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = PHYSPLAN_TEST_SCENES_DIR;

// A fresh folder under the system's temporary directory, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("physplan_test_report_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string read(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Pushes paper_a's cube1 (at (20, 100)) to the east: accelerate, coast into it, keep coasting.
const std::vector<double> kPushControls{10.0, 0.0, 0.0, 0.0, 0.0, 0.0};
const std::vector<int> kPushSteps{20, 50, 50};

RunRecord record(const std::string& scene, const std::string& planner, int run, bool success,
                 double time, double action = 0.0) {
  RunRecord r;
  r.scene = scene;
  r.planner = planner;
  r.run = run;
  r.seed = 1000u + static_cast<std::uint64_t>(run);
  r.status = success ? "exact" : "none";
  r.time = time;
  r.iterations = std::int64_t{100} * (run + 1);
  r.propagations = std::int64_t{90} * (run + 1);
  r.tree_size = 50;
  r.moving_body_steps = std::int64_t{7} * (run + 1);
  r.propagate_seconds = 0.75 * time;
  r.other_seconds = 0.25 * time;
  r.replay_reaches_goal = success;
  r.rules_respected = success;
  r.success = success;
  r.steps_checked = 1000;
  r.rule_rejections = {{"axis-only", 31}, {"no-fixed-contact", 0}};
  r.physics_stops = {{"robot touches a fixed body", 4}};
  r.wall_seconds = time + 0.1;
  if (success) {
    r.action = action;
    r.power = 2.0 * action;
    r.smoothness = 3.0 * action;
    r.duration = 8.4;
    r.path_length = 120.0;
    r.segments = 3;
    r.controls = kPushControls;
    r.steps = kPushSteps;
    r.best_cost = {{action, r.iterations, time}};  // one solution, as a planner that stops
  }
  return r;
}

// Two scenes x three planners x four runs: KPIECE fast and always successful, RRT slow with one
// failure and one approximate solution, EST never successful.
Config sample_config(const std::string& out_dir) {
  Config c;
  c.scenes = {{"paper_a", kScenes + "/paper_a.yaml", ""},
              {"paper_b", kScenes + "/paper_b.yaml", ""}};
  c.planners = {"rrt", "est", "kpiece"};
  c.runs = 4;
  c.time_limit = 10.0;
  c.seed = 7;
  c.out_dir = out_dir;
  c.version = "0.1.0";
  return c;
}

std::vector<RunRecord> sample_records() {
  std::vector<RunRecord> records;
  for (const std::string scene : {"paper_a", "paper_b"}) {
    for (int i = 0; i < 4; ++i)
      records.push_back(record(scene, "kpiece", i, true, 1.0 + i, 10.0 + i));
    records.push_back(record(scene, "rrt", 0, true, 5.0, 20.0));
    records.push_back(record(scene, "rrt", 1, true, 6.0, 30.0));
    records.push_back(record(scene, "rrt", 2, true, 7.0, 40.0));
    RunRecord failed = record(scene, "rrt", 3, false, 12.5);  // over the limit: capped at 10
    failed.status = "approximate";
    records.push_back(failed);
    for (int i = 0; i < 4; ++i) records.push_back(record(scene, "est", i, false, 10.0));
  }
  return records;
}

// --- The statistics ---------------------------------------------------------------------------

TEST(ReportSummary, CountsSuccessExactAndApproximateApart) {
  const BenchmarkSummary s = summarise(sample_config("unused"), sample_records());
  const CellSummary* rrt = s.find("paper_a", "rrt");
  ASSERT_NE(rrt, nullptr);
  EXPECT_EQ(rrt->runs, 4);
  EXPECT_EQ(rrt->successes, 3);
  EXPECT_EQ(rrt->exact, 3);
  EXPECT_EQ(rrt->approximate, 1);
  EXPECT_DOUBLE_EQ(rrt->success.rate, 0.75);
  const metrics::Rate wilson = metrics::success_rate(3, 4);
  EXPECT_DOUBLE_EQ(rrt->success.ci.low, wilson.ci.low);
  EXPECT_DOUBLE_EQ(rrt->success.ci.high, wilson.ci.high);
  EXPECT_EQ(rrt->first_success, 0);
  EXPECT_EQ(s.find("paper_a", "est")->successes, 0);
  EXPECT_EQ(s.find("paper_a", "est")->first_success, -1);
  EXPECT_EQ(s.find("paper_a", "nothing"), nullptr);
  EXPECT_EQ(s.scenes, (std::vector<std::string>{"paper_a", "paper_b"}));
  EXPECT_EQ(s.planners, (std::vector<std::string>{"rrt", "est", "kpiece"}));
}

TEST(ReportSummary, MetricsOverSuccessfulRunsTimeAllCappedAtTheLimit) {
  const BenchmarkSummary s = summarise(sample_config("unused"), sample_records());
  const CellSummary& rrt = *s.find("paper_a", "rrt");
  EXPECT_EQ(rrt.stats.at(Metric::kTime).n, 3);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kTime).mean, 6.0);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kTime).median, 6.0);
  EXPECT_EQ(rrt.stats.at(Metric::kTimeAll).n, 4);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kTimeAll).mean, (5.0 + 6.0 + 7.0 + 10.0) / 4.0);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kTimeAll).median, 6.5);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kAction).mean, 30.0);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kPower).median, 60.0);
  EXPECT_DOUBLE_EQ(rrt.stats.at(Metric::kSmoothness).mean, 90.0);
  EXPECT_EQ(s.find("paper_a", "est")->stats.at(Metric::kAction).n, 0);
  ASSERT_TRUE(rrt.outside_propagation.has_value());
  EXPECT_NEAR(*rrt.outside_propagation, 0.25, 1e-12);
  EXPECT_EQ(rrt.rule_rejections.at("axis-only"), 4 * 31);
  EXPECT_EQ(rrt.steps_checked, 4000);
}

TEST(ReportSummary, OverallPoolsEveryScene) {
  const BenchmarkSummary s = summarise(sample_config("unused"), sample_records());
  const CellSummary* kpiece = s.find(kOverall, "kpiece");
  ASSERT_NE(kpiece, nullptr);
  EXPECT_EQ(kpiece->runs, 8);
  EXPECT_EQ(kpiece->successes, 8);
  EXPECT_DOUBLE_EQ(kpiece->stats.at(Metric::kTime).mean, 2.5);
  EXPECT_DOUBLE_EQ(kpiece->stats.at(Metric::kAction).median, 11.5);
}

// --- summary.md ------------------------------------------------------------------------------

TEST(ReportSummary, MarkdownHasTheTablesTestsAndReadings) {
  TempDir dir("markdown");
  std::ostringstream terminal;
  ReportOptions options;
  options.animations = false;
  write_report(sample_config(dir.str()), sample_records(), terminal, options);
  const std::string md = read(dir.file("summary.md"));
  EXPECT_EQ(md, terminal.str());
  EXPECT_NE(md.find("## paper_a"), std::string::npos);
  EXPECT_NE(md.find("## Overall"), std::string::npos);
  EXPECT_NE(md.find("75 % (3/4)"), std::string::npos);
  EXPECT_NE(md.find("0 % (0/4)"), std::string::npos);
  EXPECT_NE(md.find("axis-only rejected 3.1 %"), std::string::npos) << md;
  EXPECT_NE(md.find("physics refused 16 steps (robot touches a fixed body 16)"), std::string::npos);
  // KPIECE's times 1..4 all below RRT's 5..10: the exact U test gives p = 2/70 = 0.029.
  EXPECT_NE(md.find("KPIECE is faster than RRT on paper_a (time, all runs: median 2.5 vs 6.5 s; "
                    "p = 0.029)"),
            std::string::npos)
      << md;
  // The outcome row of RRT on paper_a: mean time over all runs 7, median 6.5.
  EXPECT_TRUE(std::regex_search(
      md, std::regex(R"(\| RRT +\| +4 \| +75 % \(3/4\) \|.*\| +7 \| .*\| +6\.5 \|)")))
      << md;
  EXPECT_NE(md.find("## Animations\n\n- not requested"), std::string::npos);
  // The best cost (action) at 1 s and at the limit, 10 s: KPIECE's four runs 10..13 by 4 s,
  // RRT's 20, 30, 40 and one failure (infinite); the median over every run, its CI the range.
  EXPECT_NE(md.find("### Best cost over time"), std::string::npos);
  EXPECT_TRUE(
      std::regex_search(md, std::regex(R"(\| +1 \| KPIECE +\| +1/4 \| +∞ \| \[10, ∞\] +\|)")))
      << md;
  EXPECT_TRUE(
      std::regex_search(md, std::regex(R"(\| +10 \| KPIECE +\| +4/4 \| +11\.5 \| \[10, 13\] +\|)")))
      << md;
  EXPECT_TRUE(
      std::regex_search(md, std::regex(R"(\| +10 \| RRT +\| +3/4 \| +35 \| \[20, ∞\] +\|)")))
      << md;
  EXPECT_NE(md.find("KPIECE has the lower best action at 10 s on paper_a (median 11.5 vs 35 "),
            std::string::npos)
      << md;
}

// --- The OMPL log ----------------------------------------------------------------------------

// Reads a log back, line by line, exactly as docs/ompl-log.md describes it.
struct ParsedLog {
  int experiment_properties = 0, planners = 0;
  std::vector<std::string> planner_names;
  std::vector<std::vector<std::string>> common, run_properties;
  std::vector<std::vector<std::vector<std::string>>> runs;    // per planner, per run, values
  std::vector<std::vector<std::string>> progress_properties;  // per planner
  // Per planner, per run, per sample, its values.
  std::vector<std::vector<std::vector<std::vector<std::string>>>> progress;
};

ParsedLog parse_log(const std::string& text) {
  const std::vector<std::string> lines = lines_of(text);
  std::size_t i = 0;
  auto next = [&]() -> const std::string& {
    if (i >= lines.size()) throw std::runtime_error("the log ends early");
    return lines[i++];
  };
  auto leading_count = [](const std::string& line, const std::string& rest) {
    std::smatch m;
    if (!std::regex_match(line, m, std::regex(R"((\d+) )" + rest)))
      throw std::runtime_error("expected '<n> " + rest + "', got '" + line + "'");
    return std::stoi(m[1]);
  };
  ParsedLog log;
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"(physplan version \S+)")));
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"(Experiment \S+)")));
  log.experiment_properties = leading_count(next(), "experiment properties");
  for (int k = 0; k < log.experiment_properties; ++k)
    EXPECT_TRUE(std::regex_match(
        next(), std::regex(R"([a-z_]+ (BOOLEAN|INTEGER|REAL|VARCHAR\(\d+\)) = .+)")));
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"(Running on \S+)")));
  EXPECT_TRUE(
      std::regex_match(next(), std::regex(R"(Starting at \d{4}-\d\d-\d\d \d\d:\d\d:\d\d)")));
  for (int block = 0; block < 2 && i < lines.size() && lines[i] == "<<<|"; ++block) {
    ++i;
    while (next() != "|>>>") {
    }
  }
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"(\d+ is the random seed)")));
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"([0-9.e+-]+ seconds per run)")));
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"([0-9.]+ MB per run)")));
  EXPECT_TRUE(std::regex_match(next(), std::regex(R"(\d+ runs per planner)")));
  EXPECT_TRUE(
      std::regex_match(next(), std::regex(R"([0-9.e+-]+ seconds spent to collect the data)")));
  EXPECT_EQ(next(), "1 enum type");
  EXPECT_EQ(next(),
            "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|"
            "Timeout|Approximate solution|Exact solution|Crash|Unknown status");
  log.planners = leading_count(next(), "planners");
  for (int p = 0; p < log.planners; ++p) {
    log.planner_names.push_back(next());
    const int c = leading_count(next(), "common properties");
    log.common.emplace_back();
    for (int k = 0; k < c; ++k) {
      const std::string& line = next();
      EXPECT_NE(line.find(" = "), std::string::npos) << line;
      log.common.back().push_back(line.substr(0, line.find(" = ")));
    }
    const int r = leading_count(next(), "properties for each run");
    log.run_properties.emplace_back();
    for (int k = 0; k < r; ++k) {
      const std::string& line = next();
      EXPECT_TRUE(std::regex_match(
          line, std::regex(R"([a-z_ ]+ (BOOLEAN|INTEGER|REAL|ENUM|VARCHAR\(\d+\)))")))
          << line;
      log.run_properties.back().push_back(line);
    }
    const int n = leading_count(next(), "runs");
    log.runs.emplace_back();
    for (int k = 0; k < n; ++k) {
      const std::string& line = next();
      EXPECT_EQ(line.substr(line.size() - 2), "; ");
      std::vector<std::string> values;
      for (std::size_t at = 0, end; (end = line.find("; ", at)) != std::string::npos; at = end + 2)
        values.push_back(line.substr(at, end - at));
      EXPECT_EQ(static_cast<int>(values.size()), r) << line;
      log.runs.back().push_back(values);
    }
    // The progress properties: "<k> progress properties for each run", k lines "name TYPE",
    // "<n> runs", then per run its samples, each "v,v,...," and ended by ";".
    const int k = leading_count(next(), "progress properties for each run");
    log.progress_properties.emplace_back();
    for (int j = 0; j < k; ++j) log.progress_properties.back().push_back(next());
    EXPECT_EQ(leading_count(next(), "runs"), n);
    log.progress.emplace_back();
    for (int run = 0; run < n; ++run) {
      const std::string& line = next();
      log.progress.back().emplace_back();
      for (std::size_t at = 0, end; (end = line.find(';', at)) != std::string::npos; at = end + 1) {
        const std::string sample = line.substr(at, end - at);
        EXPECT_EQ(sample.back(), ',') << line;
        std::vector<std::string> values;
        for (std::size_t from = 0, comma; (comma = sample.find(',', from)) != std::string::npos;
             from = comma + 1)
          values.push_back(sample.substr(from, comma - from));
        EXPECT_EQ(static_cast<int>(values.size()), k) << line;
        log.progress.back().back().push_back(values);
      }
      EXPECT_TRUE(line.empty() || line.back() == ';') << line;
    }
    EXPECT_EQ(next(), ".");
  }
  EXPECT_EQ(i, lines.size()) << "lines after the last planner";
  return log;
}

TEST(OmplLog, HasExactlyTheDocumentedStructure) {
  TempDir dir("ompl");
  ReportOptions options;
  options.started_at = "2024-05-01 12:00:00";
  options.host = "testhost";
  options.planner_settings = {{"kpiece", {{"goal_bias", "0.1"}}}};
  write_ompl_log(sample_config(dir.str()), "paper_a", sample_records(), dir.file("paper_a.log"),
                 options);
  const std::string text = read(dir.file("paper_a.log"));
  ASSERT_TRUE(text.ends_with(".\n"));
  const ParsedLog log = parse_log(text);
  EXPECT_NE(text.find("Running on testhost\nStarting at 2024-05-01 12:00:00\n<<<|\n"),
            std::string::npos);
  EXPECT_EQ(log.planners, 3);
  EXPECT_EQ(log.planner_names,
            (std::vector<std::string>{"control_RRT", "control_EST", "control_KPIECE"}));
  for (int p = 0; p < 3; ++p) {
    const std::vector<std::string>& common = log.common[static_cast<std::size_t>(p)];
    EXPECT_NE(std::find(common.begin(), common.end(), "goal_bias"), common.end());
    EXPECT_NE(std::find(common.begin(), common.end(), "time_limit"), common.end());
    const std::vector<std::string>& props = log.run_properties[static_cast<std::size_t>(p)];
    for (const char* required :
         {"time REAL", "solved BOOLEAN", "status ENUM", "approximate solution BOOLEAN",
          "correct solution BOOLEAN", "graph states INTEGER", "solution length REAL",
          "solution segments INTEGER", "iterations INTEGER", "propagations INTEGER",
          "moving body steps INTEGER", "action REAL", "power REAL", "smoothness REAL",
          "rule rejections axis_only INTEGER", "physics stops robot_touches_a_fixed_body INTEGER"})
      EXPECT_NE(std::find(props.begin(), props.end(), required), props.end()) << required;
    EXPECT_EQ(log.runs[static_cast<std::size_t>(p)].size(), 4u);
  }
  EXPECT_NE(text.find("goal_bias = 0.1\n"), std::string::npos);  // the given setting wins
  // RRT's runs 0..3: exact, exact, exact, approximate (status 6, 6, 6, 5; solved 1, 1, 1, 0).
  const auto& props = log.run_properties[0];
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(props.begin(), props.end(), name) - props.begin());
  };
  const auto& rrt = log.runs[0];
  EXPECT_EQ(rrt[0][column("status ENUM")], "6");
  EXPECT_EQ(rrt[3][column("status ENUM")], "5");
  EXPECT_EQ(rrt[3][column("solved BOOLEAN")], "0");
  EXPECT_EQ(rrt[3][column("approximate solution BOOLEAN")], "1");
  EXPECT_EQ(rrt[3][column("action REAL")], "");  // no solution: an empty value (NULL)
  EXPECT_EQ(rrt[0][column("time REAL")], "5");
  EXPECT_EQ(rrt[1][column("moving body steps INTEGER")], "14");
  EXPECT_EQ(log.runs[1][0][column("status ENUM")], "4");  // EST: none -> Timeout
  // The best cost over time as progress properties: RRT's run 0 solved at 5 s with action 20
  // after 100 iterations; run 3 failed, so it has no sample.
  for (int p = 0; p < 3; ++p)
    EXPECT_EQ(log.progress_properties[static_cast<std::size_t>(p)],
              (std::vector<std::string>{"time REAL", "best cost REAL", "iterations INTEGER"}));
  EXPECT_EQ(log.progress[0][0], (std::vector<std::vector<std::string>>{{"5", "20", "100"}}));
  EXPECT_TRUE(log.progress[0][3].empty());
  EXPECT_NE(text.find("cost_objective VARCHAR(32) = action\n"), std::string::npos);
}

TEST(OmplLog, AnOptimisingPlannersEveryImprovementIsAProgressSample) {
  TempDir dir("ompl_progress");
  RunRecord sst = record("paper_a", "sst", 0, true, 10.0, 7.0);
  sst.best_cost = {{12.5, 40, 0.25}, {9.0, 900, 2.5}, {7.0, 5000, 9.75}};
  Config c = sample_config(dir.str());
  c.planners = {"sst"};
  write_ompl_log(c, "paper_a", {sst}, dir.file("paper_a.log"));
  const ParsedLog log = parse_log(read(dir.file("paper_a.log")));
  ASSERT_EQ(log.progress.size(), 1u);
  EXPECT_EQ(log.progress[0][0],
            (std::vector<std::vector<std::string>>{
                {"0.25", "12.5", "40"}, {"2.5", "9", "900"}, {"9.75", "7", "5000"}}));
}

// --- runs.csv --------------------------------------------------------------------------------

TEST(RunsCsv, OneRowPerRunWithEveryFieldButTheControls) {
  TempDir dir("csv");
  std::vector<RunRecord> records = sample_records();
  records[0].broken_rule = "axis-only, then \"more\"";
  write_runs_csv(records, dir.file("runs.csv"));
  const std::vector<std::string> lines = lines_of(read(dir.file("runs.csv")));
  ASSERT_EQ(lines.size(), records.size() + 1);
  const std::string& header = lines[0];
  for (const char* column : {"scene", "planner", "run", "seed", "status", "time", "success",
                             "action", "power", "smoothness", "duration", "path_length",
                             "steps_checked", "moving_body_steps", "wall_seconds", "rule_axis-only",
                             "rule_no-fixed-contact", "stop_robot touches a fixed body"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  EXPECT_EQ(header.find("controls"), std::string::npos);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  EXPECT_NE(lines[1].find(R"("axis-only, then ""more""")"), std::string::npos);
  EXPECT_EQ(std::count(lines[2].begin(), lines[2].end(), ','), columns - 1);
  EXPECT_EQ(lines[1].substr(0, 19), "paper_a,kpiece,0,10");
}

TEST(RunsCsv, HoldsTheBestCostItsTimeAndTheSeriesLength) {
  TempDir dir("csv_cost");
  std::vector<RunRecord> records = sample_records();
  records[0].best_cost = {{12.5, 40, 0.25}, {9.0, 900, 2.5}};  // an optimising planner's series
  write_runs_csv(records, dir.file("runs.csv"));
  const std::vector<std::string> lines = lines_of(read(dir.file("runs.csv")));
  auto field = [&](const std::string& line, const std::string& column) {
    std::vector<std::string> names, values;
    std::stringstream h(lines[0]), v(line);
    for (std::string x; std::getline(h, x, ',');) names.push_back(x);
    for (std::string x; std::getline(v, x, ',');) values.push_back(x);
    const auto at = std::find(names.begin(), names.end(), column) - names.begin();
    return static_cast<std::size_t>(at) < values.size() ? values[static_cast<std::size_t>(at)]
                                                        : std::string("(none)");
  };
  EXPECT_EQ(field(lines[1], "best_cost"), "9");
  EXPECT_EQ(field(lines[1], "best_cost_seconds"), "2.5");
  EXPECT_EQ(field(lines[1], "best_cost_samples"), "2");
  // EST never succeeds: no cost, no time, no samples.
  const auto est = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
    return l.rfind("paper_a,est,", 0) == 0;
  });
  ASSERT_NE(est, lines.end());
  EXPECT_EQ(field(*est, "best_cost"), "");
  EXPECT_EQ(field(*est, "best_cost_samples"), "0");
}

TEST(RunsCsv, HoldsTheRobustSuccessAndItsWorlds) {
  TempDir dir("csv_robust");
  std::vector<RunRecord> records = sample_records();
  records[0].robust_success = 0.25;
  records[0].robust_worlds = 20;
  write_runs_csv(records, dir.file("runs.csv"));
  const std::vector<std::string> lines = lines_of(read(dir.file("runs.csv")));
  std::vector<std::string> names, first, est;
  std::stringstream h(lines[0]), v(lines[1]), e(lines.back());
  for (std::string x; std::getline(h, x, ',');) names.push_back(x);
  for (std::string x; std::getline(v, x, ',');) first.push_back(x);
  for (std::string x; std::getline(e, x, ',');) est.push_back(x);
  for (const char* column : {"robust_success", "robust_worlds", "robustness_seconds"}) {
    const auto at = std::find(names.begin(), names.end(), column);
    ASSERT_NE(at, names.end()) << column;
  }
  const auto at = [&](const char* column) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), column) - names.begin());
  };
  EXPECT_EQ(first[at("robust_success")], "0.25");
  EXPECT_EQ(first[at("robust_worlds")], "20");
  EXPECT_EQ(est[at("robust_success")], "");  // a failed run is not checked
  EXPECT_EQ(est[at("robust_worlds")], "0");
}

TEST(ReportSummary, RobustnessHasItsTableTestsAndAFigure) {
  TempDir dir("robustness");
  std::vector<RunRecord> records = sample_records();
  for (RunRecord& r : records) {
    if (!r.success) continue;
    r.robust_worlds = 20;
    r.robust_success = r.planner == "kpiece" ? 0.9 + 0.025 * r.run : 0.05 * r.run;
  }
  const Config config = sample_config(dir.str());
  const BenchmarkSummary s = summarise(config, records);
  const CellSummary* kpiece = s.find("paper_a", "kpiece");
  ASSERT_NE(kpiece, nullptr);
  EXPECT_EQ(kpiece->stats.at(Metric::kRobustness).n, 4);
  EXPECT_DOUBLE_EQ(kpiece->stats.at(Metric::kRobustness).mean, 100.0 * (0.9 + 0.025 * 1.5));
  const std::string md = summary_markdown(config, s, records, {}, "mm", {});
  EXPECT_EQ(count_of(md, "### Robustness in perturbed worlds"), 2);  // one per scene
  EXPECT_TRUE(md.find("| RRT vs KPIECE | ") != std::string::npos);
  EXPECT_TRUE(md.find("in 20 perturbed worlds (mass x U[0.9, 1.1]") != std::string::npos);
  const Table t = robustness_table(s, "paper_a");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][1], "3/3");  // RRT: three successes, all checked
  EXPECT_EQ(t.rows[1][1], "0/0");  // EST: none
  const PairwiseTests tests = robustness_tests(s, records, "paper_a");
  EXPECT_EQ(tests.tests, 1);  // only RRT vs KPIECE has values on both sides
  const std::vector<std::string> files = write_figures(s, records, dir.str(), "mm");
  const std::string svg = read(dir.file("figure_robustness.svg"));
  EXPECT_NE(svg.find("Robust success"), std::string::npos);
  EXPECT_NE(svg.find(R"(data-planner="kpiece")"), std::string::npos);
}

// --- Figures ---------------------------------------------------------------------------------

TEST(Figures, AreSvgDocumentsOnePerMetric) {
  TempDir dir("figures");
  const std::vector<std::string> files = write_figures(
      summarise(sample_config(dir.str()), sample_records()), sample_records(), dir.str(), "mm");
  ASSERT_EQ(files.size(), 9u);
  for (const char* name : {"time", "time_distribution", "success_over_time", "cost_over_time",
                           "success", "action", "power", "smoothness", "robustness"}) {
    const std::string svg = read(dir.file(std::string("figure_") + name + ".svg"));
    EXPECT_TRUE(svg.starts_with("<svg")) << name;
    EXPECT_TRUE(svg.ends_with("</svg>\n")) << name;
    EXPECT_EQ(count_of(svg, "<svg"), 1);
    EXPECT_EQ(count_of(svg, "<text"), count_of(svg, "</text>"));
    EXPECT_EQ(count_of(svg, "&"), count_of(svg, "&amp;") + count_of(svg, "&lt;") +
                                      count_of(svg, "&gt;") + count_of(svg, "&quot;"));
    for (const char* label : {"paper_a", "paper_b", "RRT", "EST", "KPIECE"})
      EXPECT_NE(svg.find(label), std::string::npos) << name << ": " << label;
    EXPECT_NE(svg.find(R"(width="800")"), std::string::npos) << name;
  }
  for (const char* name : {"time", "success", "action", "power", "smoothness", "robustness"}) {
    const std::string svg = read(dir.file(std::string("figure_") + name + ".svg"));
    for (const char* label : {"overall", "95 % CI"})
      EXPECT_NE(svg.find(label), std::string::npos) << name << ": " << label;
  }
  EXPECT_NE(read(dir.file("figure_action.svg")).find("action [N s mm]"), std::string::npos);
  EXPECT_NE(read(dir.file("figure_time.svg")).find("time limit 10 s"), std::string::npos);
}

TEST(Figures, PlannerWithoutSuccessGetsNoBarButANote) {
  TempDir dir("nobar");
  write_figures(summarise(sample_config(dir.str()), sample_records()), sample_records(), dir.str());
  for (const char* name : {"success", "action", "power", "smoothness"}) {
    const std::string svg = read(dir.file(std::string("figure_") + name + ".svg"));
    EXPECT_EQ(count_of(svg, R"(data-planner="est")"), 0) << name;
    EXPECT_EQ(count_of(svg, R"(data-planner="kpiece")"), 3) << name;  // 2 scenes + overall
    EXPECT_EQ(count_of(svg, "no success"), 3) << name;
    EXPECT_EQ(count_of(svg, R"(class="error-bar")"), 6) << name;  // rrt, kpiece: n >= 2
  }
  // Time counts every run, capped at the limit: EST's bar is the limit itself, with the note.
  const std::string time = read(dir.file("figure_time.svg"));
  EXPECT_NE(time.find(R"(data-group="paper_a" data-planner="est" data-value="10")"),
            std::string::npos);
  EXPECT_EQ(count_of(time, "no success"), 3);
}

TEST(Figures, TimeAxisIsLogarithmicAndShowsTheLimitWhenRunsFail) {
  TempDir dir("timeaxis");
  write_figures(summarise(sample_config(dir.str()), sample_records()), sample_records(), dir.str());
  const std::string time = read(dir.file("figure_time.svg"));
  EXPECT_NE(time.find("planning time [s], log scale"), std::string::npos);
  // Times 1 to 10 s (12.5 capped at the limit): one decade, labelled 1 and 10, with the limit.
  EXPECT_NE(time.find(R"(text-anchor="end">1</text>)"), std::string::npos) << time;
  EXPECT_NE(time.find(R"(text-anchor="end">10</text>)"), std::string::npos);
  EXPECT_NE(time.find("stroke-dasharray=\"6 3\""), std::string::npos);  // the limit line
  EXPECT_EQ(time.find("no run came near it"), std::string::npos);
  // Every run fast and successful: the limit is a note, not a line 3 decades above the bars.
  std::vector<RunRecord> fast;
  for (RunRecord r : sample_records())
    if (r.success) {
      r.time *= 0.01;
      fast.push_back(r);
    }
  TempDir fast_dir("timeaxis_fast");
  write_figures(summarise(sample_config(fast_dir.str()), fast), fast, fast_dir.str());
  const std::string fast_time = read(fast_dir.file("figure_time.svg"));
  EXPECT_NE(fast_time.find("no run came near it"), std::string::npos);
  EXPECT_EQ(fast_time.find("stroke-dasharray=\"6 3\""), std::string::npos);
  EXPECT_NE(fast_time.find(R"(text-anchor="end">0.01</text>)"), std::string::npos);
  EXPECT_EQ(fast_time.find(R"(text-anchor="end">10</text>)"), std::string::npos);
}

TEST(Figures, DistributionHasABoxPerCellOverEveryRun) {
  TempDir dir("distribution");
  write_figures(summarise(sample_config(dir.str()), sample_records()), sample_records(), dir.str());
  const std::string svg = read(dir.file("figure_time_distribution.svg"));
  EXPECT_EQ(count_of(svg, R"(class="box")"), 6);  // 2 scenes x 3 planners
  EXPECT_EQ(count_of(svg, R"(data-runs="4")"), 6);
  EXPECT_EQ(count_of(svg, R"(class="run)"), 24);
  EXPECT_EQ(count_of(svg, R"(class="run failed")"), 10);  // RRT's run 3 and EST's four, twice
  EXPECT_NE(svg.find("time limit 10 s"), std::string::npos);
}

TEST(Figures, SuccessOverTimeEndsAtEachPlannersShare) {
  TempDir dir("overtime");
  write_figures(summarise(sample_config(dir.str()), sample_records()), sample_records(), dir.str());
  const std::string svg = read(dir.file("figure_success_over_time.svg"));
  EXPECT_EQ(count_of(svg, R"(class="success-curve")"), 9);  // paper_a, paper_b, overall
  for (const char* group : {"paper_a", "paper_b", "overall"}) {
    const std::string g = std::string(R"(data-group=")") + group + R"(" )";
    EXPECT_NE(svg.find(g + R"(data-planner="kpiece" data-final="100")"), std::string::npos);
    EXPECT_NE(svg.find(g + R"(data-planner="rrt" data-final="75")"), std::string::npos);
    EXPECT_NE(svg.find(g + R"(data-planner="est" data-final="0")"), std::string::npos);
  }
}

TEST(Figures, CostOverTimeEndsAtEachPlannersMedianBestCost) {
  TempDir dir("costovertime");
  write_figures(summarise(sample_config(dir.str()), sample_records()), sample_records(), dir.str(),
                "mm");
  const std::string svg = read(dir.file("figure_cost_over_time.svg"));
  // Per scene: KPIECE's median 11.5 at the limit (four runs, 10..13), RRT's 35 (20, 30, 40 and
  // a failure); EST never solved: no curve. The median is finite from KPIECE's third run on.
  EXPECT_EQ(count_of(svg, R"(class="cost-curve")"), 4);
  EXPECT_EQ(count_of(svg, R"(class="band")"), 4);
  for (const char* group : {"paper_a", "paper_b"}) {
    const std::string g = std::string(R"(data-group=")") + group + R"(" )";
    EXPECT_NE(svg.find(g + R"(data-planner="kpiece" data-final="11.5")"), std::string::npos);
    EXPECT_NE(svg.find(g + R"(data-planner="rrt" data-final="35")"), std::string::npos);
    EXPECT_EQ(svg.find(g + R"(data-planner="est")"), std::string::npos);
  }
  EXPECT_NE(svg.find("best action [N s mm]"), std::string::npos);
  EXPECT_NE(svg.find("log scale"), std::string::npos);
  EXPECT_EQ(svg.find("overall"), std::string::npos);  // costs of different scenes: not pooled
}

// --- The page --------------------------------------------------------------------------------

TEST(Page, ShowsTheFiguresTablesAndEscapesNamesAndDescriptions) {
  TempDir dir("page");
  const std::string name = "tag<i>&amp";
  const std::string description = "<script>alert(1)</script> &";
  // paper_a, described in markup.
  std::string yaml = read(kScenes + "/paper_a.yaml");
  yaml = std::regex_replace(yaml, std::regex("description: [^\n]*"),
                            "description: \"" + description + "\"");
  std::ofstream(dir.file("evil.yaml")) << yaml;
  Config c = sample_config(dir.file("out"));
  c.scenes[1] = {name, dir.file("evil.yaml"), ""};
  std::vector<RunRecord> records = sample_records();
  for (RunRecord& r : records)
    if (r.scene == "paper_b") r.scene = name;
  write_report(c, records);
  const std::string html = read(dir.file("out/index.html"));
  EXPECT_TRUE(html.starts_with("<!DOCTYPE html>"));
  EXPECT_TRUE(html.ends_with("</html>\n"));
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("tag<i>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp;"), std::string::npos);
  EXPECT_NE(html.find("tag&lt;i&gt;&amp;amp"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "nothing from the network";
  for (const char* figure : {"time", "time_distribution", "success_over_time", "success", "action",
                             "power", "smoothness"})
    EXPECT_NE(html.find(std::string(R"(<img src="figure_)") + figure + ".svg\""), std::string::npos)
        << figure;
  EXPECT_NE(html.find(R"(<img src="animation_tag_i__amp_kpiece.svg")"), std::string::npos);
  EXPECT_NE(html.find(R"(<a href="runs.csv">)"), std::string::npos);
  EXPECT_NE(html.find(R"(<a href="summary.md">)"), std::string::npos);
  EXPECT_NE(html.find(R"(<a href="tag_i__amp.log">)"), std::string::npos);
  // Per scene: outcome, metrics, pairwise tests, best cost over time and its tests; overall 2.
  EXPECT_EQ(count_of(html, "<table>"), 2 * 5 + 2);
  EXPECT_EQ(count_of(html, "<h3>Best cost over time</h3>"), 2);
  // The SVGs escape the name too: no raw markup in any figure or animation.
  for (const fs::directory_entry& e : fs::directory_iterator(dir.file("out")))
    if (e.path().extension() == ".svg") {
      const std::string svg = read(e.path().string());
      EXPECT_EQ(svg.find("tag<i>"), std::string::npos) << e.path();
      EXPECT_EQ(count_of(svg, "<text"), count_of(svg, "</text>")) << e.path();
    }
  EXPECT_NE(read(dir.file("out/animation_tag_i__amp_kpiece.svg")).find("tag&lt;i&gt;&amp;amp"),
            std::string::npos);
}

// --- Pictures --------------------------------------------------------------------------------

TEST(Pictures, PlannersKeepTheirColoursAndNames) {
  EXPECT_EQ(planner_colour("kpiece"), planner_colour("kpiece"));
  std::vector<std::string> colours;
  for (const char* p : {"rrt", "est", "kpiece", "syclop-rrt", "syclop-est"})
    colours.push_back(planner_colour(p));
  std::sort(colours.begin(), colours.end());
  EXPECT_EQ(std::unique(colours.begin(), colours.end()), colours.end());
  EXPECT_EQ(planner_colour("my-planner"), planner_colour("my-planner"));
  EXPECT_EQ(planner_label("syclop-rrt"), "SyCLoP-RRT");
  EXPECT_EQ(planner_label("my-planner"), "my-planner");
}

TEST(Pictures, ReplayChainsTheSegmentsFromTheStart) {
  const physics::Scene scene = physics::load_scene(kScenes + "/paper_a.yaml");
  const Replay r = replay(scene, kPushControls, kPushSteps);
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.steps_requested, 120);
  const Execution& e = r.execution;
  EXPECT_EQ(e.steps(), 120);
  EXPECT_EQ(e.segment_end, (std::vector<int>{20, 70, 120}));
  EXPECT_NEAR(e.state(0)[0], -84.24, 1e-9);
  // a = 10 units/s^2 under ODE's semi-implicit Euler: x_n = x_0 + a dt^2 n (n + 1) / 2.
  EXPECT_NEAR(e.state(20)[0], -84.24 + 10.0 * 0.07 * 0.07 * 20 * 21 / 2, 1e-6);
  EXPECT_THROW(replay(scene, {1.0}, {10}), std::invalid_argument);
}

TEST(Pictures, AnimationMovesThePushedCubeAndLoops) {
  TempDir dir("animation");
  const physics::Scene scene = physics::load_scene(kScenes + "/paper_a.yaml");
  const AnimationInfo info = write_animation(scene, replay(scene, kPushControls, kPushSteps),
                                             dir.file("a.svg"), {"test", "#d62728"});
  EXPECT_EQ(info.steps, 120);
  EXPECT_NEAR(info.duration, 120 * 0.07, 1e-9);
  const std::string svg = read(dir.file("a.svg"));
  EXPECT_TRUE(svg.starts_with("<svg"));
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
  EXPECT_NE(svg.find(R"(repeatCount="indefinite")"), std::string::npos);
  EXPECT_NE(svg.find(R"(dur="9.400s")"), std::string::npos);  // 8.4 s of motion, 1 s hold
  // The translate keyframes of a body: its first and last positions (canvas pixels).
  auto first_and_last = [&](const std::string& body) {
    const std::size_t g = svg.find("data-body=\"" + body + "\"");
    EXPECT_NE(g, std::string::npos) << body;
    const std::size_t v = svg.find("values=\"", g) + 8;
    const std::string values = svg.substr(v, svg.find('"', v) - v);
    return std::make_pair(values.substr(0, values.find(';')), values.substr(values.rfind(';') + 1));
  };
  const auto robot = first_and_last("robot");
  EXPECT_NE(robot.first, robot.second);
  const auto cube = first_and_last("cube1");
  EXPECT_NE(cube.first, cube.second) << "the robot runs into cube1 and pushes it";
  // cube3 (at (-90, -40)) is never touched: drawn where it is, not animated.
  const std::size_t cube3 = svg.find(R"(data-body="cube3")");
  ASSERT_NE(cube3, std::string::npos);
  EXPECT_EQ(svg.substr(cube3, svg.find("</g>", cube3) - cube3).find("<animateTransform"),
            std::string::npos);
  EXPECT_EQ(count_of(svg, "<g"), count_of(svg, "</g>"));
}

TEST(Pictures, SolutionShowsTreePathStartAndGoal) {
  TempDir dir("solution");
  const physics::Scene scene = physics::load_scene(kScenes + "/paper_a.yaml");
  const Replay r = replay(scene, kPushControls, kPushSteps);
  const Execution& e = r.execution;
  Tree tree(e.dimension, 2);
  Index parent = tree.add_root(e.state(0));
  for (std::size_t i = 0; i < kPushSteps.size(); ++i)
    parent = tree.add(parent, e.state(e.segment_end[i]),
                      ControlView(kPushControls.data() + 2 * i, 2), kPushSteps[i]);
  draw_solution(scene, &tree, &r, dir.file("s.svg"), {"KPIECE on paper_a", "#d62728"});
  const std::string svg = read(dir.file("s.svg"));
  EXPECT_TRUE(svg.starts_with("<svg"));
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
  EXPECT_EQ(count_of(svg, "<path d=\"M"), 1);                    // the tree
  EXPECT_NE(svg.find("stroke-width=\"3\""), std::string::npos);  // the path, thick
  EXPECT_NE(svg.find(physics::scene_colour::kGoal), std::string::npos);
  EXPECT_NE(svg.find(physics::scene_colour::kRobot), std::string::npos);
  EXPECT_NE(svg.find("tree: 4 nodes · solution: 3 segments, 8.4 s"), std::string::npos);
  Tree wrong(3, 2);
  EXPECT_THROW(draw_solution(scene, &wrong, &r, dir.file("w.svg")), std::invalid_argument);
  draw_solution(scene, nullptr, nullptr, dir.file("empty.svg"));
  EXPECT_NE(read(dir.file("empty.svg")).find("no tree · no solution"), std::string::npos);
}

// --- Scaling ----------------------------------------------------------------------------------

TEST(Scaling, OnlyForScenesThatDifferInTheirNumberOfMovableBodies) {
  auto scaling_of = [](const std::vector<std::string>& names, const std::string& folder) {
    Config c;
    BenchmarkSummary s;
    for (const std::string& n : names) c.scenes.push_back({n, kScenes + folder + n + ".yaml", ""});
    s.scenes = names;
    return scaling_scenes(s, load_scene_infos(c, names));
  };
  // The paper's scenes: 3, 3 and 4 movable bodies; 3 and 4 alone are less than a factor 2 apart.
  EXPECT_TRUE(scaling_of({"paper_a", "paper_b", "paper_c"}, "/").empty());
  EXPECT_TRUE(scaling_of({"paper_a", "paper_c"}, "/").empty());
  EXPECT_TRUE(scaling_of({"clutter-10"}, "/clutter/").empty());
  // clutter-N: N cubes, a tenth of them fixed; in the order of their movable bodies.
  const std::vector<ScalingScene> family = scaling_of({"clutter-20", "clutter-10"}, "/clutter/");
  ASSERT_EQ(family.size(), 2U);
  EXPECT_EQ(family[0].scene, "clutter-10");
  EXPECT_EQ(family[0].movable_bodies, 9);
  EXPECT_EQ(family[1].scene, "clutter-20");
  EXPECT_EQ(family[1].movable_bodies, 18);
}

// --- The whole folder ------------------------------------------------------------------------

// Also the sample that the ctest bench.ompl_benchmark_statistics feeds to OMPL's script.
TEST(ReportSample, WritesTheWholeFolder) {
  const char* env = std::getenv("PHYSPLAN_REPORT_SAMPLE_DIR");
  const std::string dir = env != nullptr ? env : PHYSPLAN_REPORT_SAMPLE_DIR;
  fs::remove_all(dir);
  std::ostringstream terminal;
  ReportOptions options;
  options.started_at = "2024-05-01 12:00:00";
  write_report(sample_config(dir), sample_records(), terminal, options);
  for (const char* name :
       {"summary.md", "index.md", "index.html", "runs.csv", "paper_a.log", "paper_b.log",
        "figure_time.svg", "figure_time_distribution.svg", "figure_success_over_time.svg",
        "figure_success.svg", "figure_action.svg", "figure_power.svg", "figure_smoothness.svg",
        "animation_paper_a_rrt.svg", "animation_paper_a_kpiece.svg", "animation_paper_b_rrt.svg",
        "animation_paper_b_kpiece.svg"})
    EXPECT_TRUE(fs::exists(fs::path(dir) / name)) << name;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "animation_paper_a_est.svg"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "figure_scaling.svg"));  // both have 3 movable bodies
  const std::string md = read((fs::path(dir) / "summary.md").string());
  EXPECT_NE(md.find("none for EST on paper_a: no successful run"), std::string::npos);
  EXPECT_NE(md.find("`animation_paper_a_kpiece.svg`: KPIECE on paper_a, run 0"), std::string::npos);
  EXPECT_NE(md.find("Lengths are in mm"), std::string::npos);
  const std::string index = read((fs::path(dir) / "index.md").string());
  for (const char* name : {"summary.md", "runs.csv", "paper_b.log", "figure_power.svg",
                           "animation_paper_b_rrt.svg", "index.md", "index.html"})
    EXPECT_NE(index.find(std::string("[") + name + "]"), std::string::npos) << name;
  EXPECT_FALSE(terminal.str().empty());
}

TEST(ReportSample, UnreadableSceneFileCostsOnlyTheAnimations) {
  TempDir dir("noscene");
  Config c = sample_config(dir.str());
  c.scenes[1].file = dir.file("missing.yaml");
  std::ostringstream terminal;
  write_report(c, sample_records(), terminal);
  const std::string md = read(dir.file("summary.md"));
  EXPECT_NE(md.find("Scene paper_b: its file could not be read"), std::string::npos);
  EXPECT_NE(md.find("none for KPIECE on paper_b: the scene file could not be read"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir.file("paper_b.log")));
}

TEST(ReportSample, UnwritableFolderThrowsNamingIt) {
  TempDir dir("unwritable");
  std::ofstream(dir.file("a_file")) << "not a folder";
  const std::string bad = dir.file("a_file") + "/results";
  try {
    write_report(sample_config(bad), sample_records());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_runs_csv(sample_records(), bad + "/runs.csv"), std::runtime_error);
}

}  // namespace
}  // namespace physplan::bench
