// SPDX-License-Identifier: BSD-3-Clause
// What physplan-bench refuses, each before any work, with a message naming the flag, file or
// field: the command line (parse_command_line), then the folders of --resume and merge.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "physplan/bench/command_line.hpp"
#include "physplan/bench/plugin.hpp"
#include "physplan/bench/runner.hpp"
#include "test_support.hpp"

namespace physplan::bench {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::text_of;

// The message of the refusal of `work` (std::invalid_argument), or "" if it was accepted.
std::string refusal_of(const std::function<void()>& work) {
  try {
    work();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The same for the command line `args`.
std::string refusal(const std::vector<std::string>& args) {
  return refusal_of([&] { (void)parse_command_line(args); });
}

Config parsed(const std::vector<std::string>& args) {
  return std::get<BenchCommand>(parse_command_line(args)).config;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(PHYSPLAN_TEST_OUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// --- The command line --------------------------------------------------------------------------

TEST(CommandLine, RefusesAPlannerOrSceneGivenTwice) {
  EXPECT_TRUE(
      contains(refusal({"--planners", "kpiece,kpiece"}), "planner 'kpiece' is given twice"));
  EXPECT_TRUE(
      contains(refusal({"--scenes", "paper_a,paper_b,paper_a"}), "scene 'paper_a' is given twice"));
}

TEST(CommandLine, ReadsRulesAndPlugins) {
  EXPECT_EQ(parsed({}).rule_names, std::vector<std::string>{"paper"});
  EXPECT_EQ(parsed({"--rules", "in-bounds,free-push"}).rule_names,
            (std::vector<std::string>{"in-bounds", "free-push"}));
  EXPECT_TRUE(contains(refusal({"--rules", "paper,my-rule"}),
                       "--rules: unknown rule 'my-rule'; known: paper, axis-only"));
  EXPECT_TRUE(contains(refusal({"--rules", "paper", "--no-rules"}),
                       "--rules 'paper' and --no-rules: expected one of the two"));
  // parse_command_line loads nothing: a plugin is recorded by its absolute path and hash.
  const fs::path dir = scratch("plugin_flag");
  std::ofstream(dir / "libx.so") << "not loaded here";
  const Config c = parsed({"--plugin", (dir / "libx.so").string()});
  ASSERT_EQ(c.plugins.size(), 1u);
  EXPECT_EQ(c.plugins[0].file, fs::absolute(dir / "libx.so").string());
  EXPECT_EQ(c.plugins[0].hash, content_hash((dir / "libx.so").string()));
  EXPECT_TRUE(contains(refusal({"--plugin", (dir / "none.so").string()}), "none.so: no such file"));
  EXPECT_TRUE(contains(
      refusal({"--plugin", (dir / "libx.so").string(), "--plugin", (dir / "libx.so").string()}),
      "libx.so: given twice"));
  EXPECT_EQ(plugin_arguments(
                {"--plugin", "a.so", "--runs", "2", "--plugin=b.so", "merge", "--plugin", "c.so"}),
            (std::vector<std::string>{"a.so", "b.so"}));
  EXPECT_TRUE(contains(refusal_of([] {
                         plugin_arguments({"--runs", "2", "--plugin"});
                       }),
                       "--plugin: expected the path of a shared library"));
}

TEST(CommandLine, RefusesAnEmptyOutputFolder) {
  EXPECT_TRUE(contains(refusal({"--out", ""}), "--out: expected a folder, got an empty name"));
  EXPECT_TRUE(contains(refusal({"merge", "a", "--out", ""}), "merge --out: expected a folder"));
}

TEST(CommandLine, RefusesAnInfiniteOrNotANumberTimeLimit) {
  for (const char* text : {"inf", "nan", "-inf", "1e400", "0", "-1", "2s", ""})
    EXPECT_TRUE(contains(refusal({"--time-limit", text}),
                         "--time-limit '" + std::string(text) + "': expected a finite number"))
        << text;
  EXPECT_EQ(parsed({"--time-limit", "0.5"}).time_limit, 0.5);
}

TEST(CommandLine, RefusesASeedOutOfRange) {
  EXPECT_TRUE(contains(refusal({"--seed", "-1"}),
                       "--seed '-1': expected a whole number in [0, "
                       "18446744073709551615]"));
  EXPECT_TRUE(contains(refusal({"--seed", "18446744073709551616"}), "--seed"));
  EXPECT_TRUE(contains(refusal({"--seed", "+3"}), "--seed"));
  EXPECT_TRUE(contains(refusal({"--seed", "0x10"}), "--seed"));
  EXPECT_EQ(parsed({"--seed", "18446744073709551615"}).seed, 18446744073709551615ULL);
  EXPECT_EQ(parsed({"--seed", "0"}).seed, 0u);
}

TEST(CommandLine, ReadsTheShardStrictly) {
  for (const char* text : {"1/2junk", "1/2/3", "0/2", "3/2", "/2", "1/", "1", "+1/2", " 1/2"})
    EXPECT_TRUE(contains(refusal({"--shard", text}), "--shard")) << text;
  const Config c = parsed({"--shard", "2/4"});
  EXPECT_EQ(c.shard_index, 2);
  EXPECT_EQ(c.shard_count, 4);
}

TEST(CommandLine, RefusesRunsAboveTheMaximum) {
  EXPECT_TRUE(contains(refusal({"--runs", "2147483647"}),
                       "--runs '2147483647': expected a whole number in [1, 10000]"));
  EXPECT_TRUE(contains(refusal({"--runs", "3x"}), "--runs '3x'"));
  EXPECT_TRUE(contains(refusal({"--runs", "0"}), "--runs '0'"));
  EXPECT_EQ(parsed({"--runs", "10000"}).runs, kMaxRuns);
  EXPECT_TRUE(contains(refusal({"--workers", "0"}), "--workers '0'"));
  EXPECT_TRUE(contains(refusal({"--memory-limit", "-1"}), "--memory-limit '-1'"));
}

TEST(CommandLine, TakesAScenePathAsAPathAndNamesItByItsStem) {
  // A path that is no file is refused, naming it, before any work (no "../x/paper_a" outputs).
  const std::string m = refusal({"--scenes", "../x/paper_a"});
  EXPECT_TRUE(contains(m, "--scenes: no scene file '../x/paper_a'")) << m;
  EXPECT_TRUE(contains(m, "paper_a, paper_b, paper_c")) << m;
  // A path without .yaml that names a file is the file.
  const fs::path dir = scratch("scene_paths");
  fs::copy_file(fs::path(PHYSPLAN_TEST_SCENES_DIR) / "paper_a.yaml", dir / "my scene.yaml");
  fs::copy_file(fs::path(PHYSPLAN_TEST_SCENES_DIR) / "paper_b.yaml", dir / "plain");
  const Config c = parsed(
      {"--scenes", (dir / "my scene.yaml").string() + "," + (dir / "plain").string() + ",paper_c"});
  ASSERT_EQ(c.scenes.size(), 3u);
  EXPECT_EQ(c.scenes[0].name, "my scene");
  EXPECT_EQ(c.scenes[1].name, "plain");
  EXPECT_EQ(c.scenes[2].name, "paper_c");
  EXPECT_EQ(c.scenes[0].hash.size(), 16u) << "the file's content hash, in hex";
  // A name that is neither a known scene nor a file.
  EXPECT_TRUE(contains(refusal({"--scenes", "paper_z"}),
                       "'paper_z' is neither a known scene (paper_a, paper_b, paper_c"));
  // Two files with one stem would share their outputs' names.
  fs::create_directories(dir / "other");
  fs::copy_file(dir / "plain", dir / "other" / "plain");
  EXPECT_TRUE(contains(refusal({(dir / "plain").string(), (dir / "other" / "plain").string()}),
                       "two scenes are named 'plain'"));
}

TEST(CommandLine, RefusesSceneFilesGivenTogetherWithScenes) {
  const std::string file = (fs::path(PHYSPLAN_TEST_SCENES_DIR) / "paper_a.yaml").string();
  EXPECT_TRUE(contains(refusal({file, "--scenes", "paper_b"}),
                       "scene files given both as arguments and with --scenes"));
  EXPECT_EQ(parsed({file}).scenes.at(0).name, "paper_a");
}

TEST(CommandLine, HelpIsTextNotAnError) {
  const Command help = parse_command_line({"--help"});
  ASSERT_TRUE(std::holds_alternative<HelpCommand>(help));
  EXPECT_TRUE(contains(std::get<HelpCommand>(help).text, "--shard"));
  const Command merge = parse_command_line({"merge", "--help"});
  EXPECT_TRUE(contains(std::get<HelpCommand>(merge).text, "--force"));
  EXPECT_TRUE(contains(refusal({"--no-such-flag"}), "--no-such-flag"));
}

TEST(CommandLine, ReadsRobustnessAndPerturbKeyByKey) {
  const Config defaults = parsed({});
  EXPECT_EQ(defaults.robustness.worlds, 20);
  EXPECT_EQ(defaults.robustness.perturbation.mass, 0.1);
  EXPECT_EQ(defaults.robustness.perturbation.force, 0.0);
  EXPECT_EQ(parsed({"--robustness", "0"}).robustness.worlds, 0);
  const Config c =
      parsed({"--robustness", "5", "--perturb", "mass=0.2,pose=2mm,angle=0.5deg,force=0.1"});
  EXPECT_EQ(c.robustness.worlds, 5);
  const physics::Perturbation& p = c.robustness.perturbation;
  EXPECT_EQ(p.mass, 0.2);
  EXPECT_EQ(p.friction, 0.2);  // not given: the default
  EXPECT_DOUBLE_EQ(p.pose_m, 0.002);
  EXPECT_EQ(p.angle_deg, 0.5);
  EXPECT_EQ(p.force, 0.1);
  EXPECT_DOUBLE_EQ(parsed({"--perturb", "pose=0.1cm"}).robustness.perturbation.pose_m, 0.001);
}

TEST(CommandLine, RefusesABadPerturbationNamingTheKeyAndWhatItExpects) {
  EXPECT_TRUE(contains(refusal({"--robustness", "-1"}),
                       "--robustness '-1': expected a whole number in [0, 10000]"));
  EXPECT_TRUE(contains(refusal({"--robustness", "20000"}), "--robustness '20000'"));
  EXPECT_TRUE(contains(refusal({"--perturb", "mass=x"}),
                       "--perturb 'mass=x': expected key 'mass' to be a fraction in [0, 0.9]"));
  EXPECT_TRUE(contains(refusal({"--perturb", "mass=0.95"}), "key 'mass' to be a fraction"));
  EXPECT_TRUE(contains(refusal({"--perturb", "friction=-0.1"}), "key 'friction'"));
  EXPECT_TRUE(contains(refusal({"--perturb", "force=10%"}), "key 'force' to be a fraction"));
  EXPECT_TRUE(contains(refusal({"--perturb", "pose=1"}),
                       "key 'pose' to be a length with its unit, mm, cm or m"));
  EXPECT_TRUE(contains(refusal({"--perturb", "pose=2m"}), "at most 1 m"));
  EXPECT_TRUE(contains(refusal({"--perturb", "angle=1"}),
                       "key 'angle' to be an angle with its unit, deg or rad"));
  EXPECT_TRUE(contains(refusal({"--perturb", "weight=0.1"}),
                       "expected keys mass, friction, pose, angle or force, got 'weight'"));
  EXPECT_TRUE(contains(refusal({"--perturb", "mass"}), "expected key=value pairs"));
  EXPECT_TRUE(contains(refusal({"--perturb", "mass=0.1,mass=0.2"}), "'mass' twice"));
  EXPECT_TRUE(contains(refusal({"--perturb", "mass=0.1,"}), "an empty one at the end"));
  EXPECT_TRUE(contains(refusal({"--perturb", ""}), "--perturb ''"));
}

// --- Folders: --resume and merge -----------------------------------------------------------------

Config one_run(const fs::path& out, const std::string& scene_file) {
  Config c;
  c.scenes = {resolve_scene(scene_file)};
  c.planners = {"rrt"};
  c.runs = 1;
  c.time_limit = 20.0;
  c.seed = 3;
  c.workers = 1;
  c.out_dir = out.string();
  return c;
}

TEST(Refusals, ResumeRefusesASceneWhoseFileChanged) {
  const fs::path dir = scratch("changed_scene");
  const fs::path scene = dir / "moved_goal.yaml";
  fs::copy_file(fs::path(PHYSPLAN_TEST_SCENES_DIR) / "paper_a.yaml", scene);
  Config c = one_run(dir / "out", scene.string());
  std::ostringstream quiet;
  run_benchmark(c, false, quiet);
  const std::string results = text_of(dir / "out" / "results.jsonl");
  std::ofstream(scene, std::ios::app) << "# the goal moved\n";
  c.runs = 2;
  c.scenes = {resolve_scene(scene.string())};  // as a new command line would
  const std::string m = refusal_of([&] { run_benchmark(c, true, quiet); });
  EXPECT_TRUE(contains(m, "another content of scene 'moved_goal'")) << m;
  EXPECT_TRUE(contains(m, "content hash")) << m;
  EXPECT_EQ(text_of(dir / "out" / "results.jsonl"), results) << "nothing touched";
}

TEST(Refusals, ResumeRefusesOtherPlannerSettingsObjectiveOrShard) {
  const fs::path dir = scratch("changed_settings");
  Config c = one_run(dir / "out", "paper_a");
  std::ostringstream quiet;
  run_benchmark(c, false, quiet);
  Config other = c;
  other.planner_settings["objective"] = "action";
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(other, true, quiet); }),
                       "another planner setting objective ((not set) then, action now)"));
  other = c;
  other.objective = "smoothness";
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(other, true, quiet); }),
                       "another --objective (action then, smoothness now)"));
  other = c;
  other.shard_count = 2;
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(other, true, quiet); }), "another --shard"));
  other = c;
  other.rule_names = {"in-bounds"};
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(other, true, quiet); }),
                       "other --rules (paper then, in-bounds now)"));
  other = c;
  other.plugins = {{"/somewhere/libmine.so", "0123"}};
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(other, true, quiet); }),
                       "no --plugin /somewhere/libmine.so (content hash 0123)"));
}

TEST(Refusals, ResumeRefusesAnotherRobustnessCheck) {
  const fs::path dir = scratch("changed_robustness");
  Config c = one_run(dir / "out", "paper_a");
  c.robustness.worlds = 2;
  std::ostringstream quiet;
  run_benchmark(c, false, quiet);
  Config other = c;
  other.robustness.perturbation.mass = 0.3;
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(other, true, quiet); }),
                       "another --robustness or --perturb"));
  // config.json holds the model; a folder written before the check existed reads as K = 0.
  const fs::path config = dir / "out" / "config.json";
  nlohmann::json j = nlohmann::json::parse(text_of(config));
  EXPECT_EQ(j.at("robustness").at("worlds"), 2);
  EXPECT_EQ(j.at("robustness").at("mass"), 0.1);
  EXPECT_TRUE(j.at("robustness").at("model").get<std::string>().starts_with("mass x U[0.9, 1.1]"));
  EXPECT_EQ(config_from_json(j, "c.json").robustness.worlds, 2);
  j.erase("robustness");
  EXPECT_EQ(config_from_json(j, "c.json").robustness.worlds, 0);
  j["robustness"] = {{"worlds", 3},   {"mass", 5.0},      {"friction", 0.2},
                     {"pose_m", 0.0}, {"angle_deg", 0.0}, {"force", 0.0}};
  EXPECT_TRUE(contains(refusal_of([&] { (void)config_from_json(j, "c.json"); }),
                       "c.json: field 'robustness': Perturbation.mass"));
  // The run itself: one successful run, checked in two worlds.
  const std::vector<RunRecord> records = read_records((dir / "out" / "results.jsonl").string());
  ASSERT_EQ(records.size(), 1u);
  ASSERT_TRUE(records[0].success);
  EXPECT_EQ(records[0].robust_worlds, 2);
  ASSERT_TRUE(records[0].robust_success.has_value());
}

TEST(Refusals, AMalformedConfigJsonIsNamedWithItsField) {
  const fs::path dir = scratch("malformed_config");
  Config c = one_run(dir / "out", "paper_a");
  std::ostringstream quiet;
  run_benchmark(c, false, quiet);
  const fs::path config = dir / "out" / "config.json";
  nlohmann::json j = nlohmann::json::parse(text_of(config));
  j["runs"] = "three";
  std::ofstream(config) << j.dump(2);
  const std::string m = refusal_of([&] { run_benchmark(c, true, quiet); });
  EXPECT_TRUE(contains(m, config.string() + ": field 'runs': expected an integer in [1, 10000], "
                                            "got \"three\""))
      << m;
  EXPECT_TRUE(contains(
      refusal_of([&] { merge_results({(dir / "out").string()}, (dir / "m").string(), quiet); }),
      "field 'runs'"));
  j.erase("runs");
  std::ofstream(config) << j.dump(2);
  EXPECT_TRUE(
      contains(refusal_of([&] { run_benchmark(c, true, quiet); }), "field 'runs' is missing"));
  std::ofstream(config) << "{ not json";
  EXPECT_TRUE(contains(refusal_of([&] { run_benchmark(c, true, quiet); }), "not a JSON document"));
}

TEST(Refusals, MergeRefusesWhatItCannotJoinBeforeWritingAnything) {
  const fs::path dir = scratch("merge_refusals");
  std::ostringstream quiet;
  Config c = one_run(dir / "a", "paper_a");
  run_benchmark(c, false, quiet);
  const std::string a = (dir / "a").string();

  // A folder without results.jsonl.
  fs::create_directories(dir / "empty");
  EXPECT_TRUE(contains(refusal_of([&] {
                         merge_results({a, (dir / "empty").string()}, (dir / "m").string(), quiet);
                       }),
                       "holds no results.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "m"));

  // A shard of a scene whose content differs.
  fs::copy(dir / "a", dir / "b", fs::copy_options::recursive);
  nlohmann::json j = nlohmann::json::parse(text_of(dir / "b" / "config.json"));
  j["scenes"][0]["content_hash"] = "0123456789abcdef";
  std::ofstream(dir / "b" / "config.json") << j.dump(2);
  EXPECT_TRUE(contains(refusal_of([&] {
                         merge_results({a, (dir / "b").string()}, (dir / "m").string(), quiet);
                       }),
                       "another content of scene 'paper_a'"));

  // The same run with another outcome.
  fs::remove_all(dir / "b");
  fs::copy(dir / "a", dir / "b", fs::copy_options::recursive);
  RunRecord r = read_records((dir / "a" / "results.jsonl").string()).at(0);
  r.iterations += 1;
  std::ofstream(dir / "b" / "results.jsonl") << to_json(r).dump() << "\n";
  EXPECT_TRUE(contains(refusal_of([&] {
                         merge_results({a, (dir / "b").string()}, (dir / "m").string(), quiet);
                       }),
                       "run paper_a/rrt/0 is in two folders with different outcomes"));
  EXPECT_FALSE(fs::exists(dir / "m"));

  // An output folder that holds results, unless --force.
  merge_results({a}, (dir / "m").string(), quiet);
  EXPECT_TRUE(contains(refusal_of([&] { merge_results({a}, (dir / "m").string(), quiet); }),
                       "already holds results; add --force"));
  merge_results({a}, (dir / "m").string(), quiet, /*force=*/true);
  EXPECT_EQ(read_records((dir / "m" / "results.jsonl").string()).size(), 1u);
}

}  // namespace
}  // namespace physplan::bench
