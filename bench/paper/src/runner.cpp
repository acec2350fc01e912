// SPDX-License-Identifier: BSD-3-Clause
// The runner (runner.hpp). Sections: one run in a worker process, the benchmark, merge. The
// configuration and its jobs are jobs.cpp; one run is run_one.cpp.
#include "physplan/bench/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <set>

#include <fmt/format.h>

#include "physplan/bench/format.hpp"
#include "physplan/bench/output_files.hpp"
#include "physplan/bench/pictures.hpp"
#include "physplan/bench/report.hpp"

namespace physplan::bench {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------
// One run in a worker process
//
// A worker answers each run with one message: "R" and {"record": ..., "picture_error": ...}
// when the run finished, or "E" and a reason when it threw. Any other end (a signal, a message
// cut short, no message) is read from how the worker ended.

namespace {

// In a worker: the run and its answer. A run that threw leaves its worker to be replaced: the
// exception may have left the process (ODE's state, the heap) half-changed for the next run.
Answer answer_of_run(const Config& config, const PreparedScene& scene, const Job& job,
                     const std::string& picture) {
  try {
    const RunOutcome o = run_one(config, scene, job, picture);
    return {.message = "R" + nlohmann::json{{"record", to_json(o.record)},
                                            {"picture_error", o.picture_error}}
                                 .dump()};
  } catch (const std::bad_alloc& e) {
    return {
        .message = std::string("Eout of memory (") + e.what() + ")" +
                   (config.memory_limit_mb > 0
                        ? " with --memory-limit " + std::to_string(config.memory_limit_mb) + " MB"
                        : std::string()),
        .replace_worker = true};
  } catch (const std::exception& e) {
    return {.message = std::string("Eexception: ") + e.what(), .replace_worker = true};
  }
}

std::string seconds_text(double seconds) { return fmt::format("{:g}", seconds); }

// The seconds after which the runner kills a run that is still going.
double kill_after(const Config& config) { return 2.0 * config.time_limit + config.kill_margin; }

// The record of a job from its worker's answer or end; `picture_error` gets the picture's problem.
RunRecord record_of(const Config& config, const Job& job, const JobEnd& end,
                    std::string& picture_error) {
  RunRecord failed;
  failed.scene = config.scenes[job.scene].name;
  failed.planner = job.planner;
  failed.run = job.run;
  failed.seed = job.seed;
  failed.status = kCrashed;
  failed.time = failed.wall_seconds = end.seconds;
  failed.failure_output = end.stderr_tail;
  if (end.killed) {
    failed.status = kKilled;
    failed.failure = "killed by the runner: still running " + seconds_text(kill_after(config)) +
                     " s after it started (2 x its time limit + " +
                     seconds_text(config.kill_margin) + " s)";
    return failed;
  }
  if (end.answered && end.message.starts_with("R")) {
    const nlohmann::json j = nlohmann::json::parse(end.message.substr(1), nullptr, false);
    if (!j.is_discarded()) try {
        picture_error = j.at("picture_error").get<std::string>();
        return record_from_json(j.at("record"));
      } catch (const nlohmann::json::exception&) {
      }
    failed.failure = "sent a malformed record";
    return failed;
  }
  if (end.answered && end.message.starts_with("E"))
    failed.failure = end.message.substr(1);
  else if (end.answered)
    failed.failure = "sent a malformed record";
  else
    failed.failure = "its process ended by " + end.how;
  return failed;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The benchmark

namespace {

class Progress {
 public:
  Progress(std::ostream& out, int total) : out_(out), total_(total), t0_(Clock::now()) {
    tty_ =
        &out == &std::cerr ? isatty(STDERR_FILENO) : (&out == &std::cout && isatty(STDOUT_FILENO));
  }
  void done(const RunRecord& r) {
    ++done_;
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
    const double eta = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
    const std::string outcome = r.success ? "solved" : r.status;
    char line[320];
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      std::snprintf(line, sizeof line, "\r[%s] %d/%d runs, ETA %dm%02ds  (%s %s #%d: %s)   ",
                    bar.c_str(), done_, total_, static_cast<int>(eta) / 60,
                    static_cast<int>(eta) % 60, r.scene.c_str(), r.planner.c_str(), r.run,
                    outcome.c_str());
      out_ << line << (done_ == total_ ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "run %d/%d: %s %s #%d %s in %.2f s (ETA %.0f s)\n", done_,
                    total_, r.scene.c_str(), r.planner.c_str(), r.run, outcome.c_str(), r.time,
                    eta);
      out_ << line << std::flush;
    }
  }
  // A message between progress lines.
  void say(const std::string& text) { out_ << (tty_ ? "\n" : "") << text << "\n" << std::flush; }

 private:
  std::ostream& out_;
  int total_, done_ = 0;
  bool tty_ = false;
  Clock::time_point t0_;
};

std::string indented(const std::string& text) {
  std::string out = "    ";
  for (char c : text) out += c == '\n' ? std::string("\n    ") : std::string(1, c);
  return out;
}

std::string lines_of(const std::vector<RunRecord>& records) {
  std::string text;
  for (const RunRecord& r : records) text += to_json(r).dump() + "\n";
  return text;
}

// The report's options: the settings each planner was given (the same for all, as in the
// paper, but an optimising planner's objective), the scene's goal bias apart.
ReportOptions report_options(const Config& config, const std::string& started_at) {
  ReportOptions options;
  options.started_at = started_at;
  for (const std::string& planner : config.planners)
    options.planner_settings[planner] = planner_settings(config, planner);
  return options;
}

// Writes the report once every run is recorded; then throws OutputIncomplete naming what could
// not be written (`missing`: the pictures already known), if anything.
void report_or_say_what_is_missing(const Config& config, const std::vector<RunRecord>& records,
                                   std::ostream& out, const ReportOptions& options,
                                   std::vector<std::string> missing) {
  try {
    write_report(config, records, out, options);
  } catch (const std::runtime_error& e) {
    missing.emplace_back(e.what());
  }
  if (missing.empty()) return;
  std::string list;
  for (const std::string& m : missing) list += "\n  " + m;
  throw OutputIncomplete("every run is recorded in " +
                         (fs::path(config.out_dir) / "results.jsonl").string() +
                         ", but some of the output could not be written:" + list);
}

}  // namespace

int run_benchmark(const Config& config, bool resume, std::ostream& progress) {
  validate(config);
  const std::string started_at = now_text();
  const std::vector<PreparedScene> scenes = prepare_scenes(config);  // errors before any work
  const fs::path out = config.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw std::invalid_argument("--out " + out.string() + ": cannot create it" +
                                (ec ? " (" + ec.message() + ")" : ": not a folder"));
  const FolderLock lock(out.string(), FolderLock::Mode::kWrite, "--out " + out.string());
  const fs::path results = out / "results.jsonl", config_file = out / "config.json";

  // Resume, or refuse to overwrite what was already computed.
  std::set<std::string> done;
  std::vector<RunRecord> records;
  if (fs::exists(results) && fs::file_size(results) > 0) {
    if (!resume)
      throw std::invalid_argument("--out " + out.string() +
                                  " already holds results; add --resume "
                                  "to continue them, or choose another --out");
    check_same_experiment(read_config(config_file.string()), config, config_file.string(), true);
    records = read_records(results.string());
    for (const RunRecord& r : records) done.insert(run_key(r));
    // Rewrite the file with the complete records only, so that a line cut short by the
    // interruption is dropped rather than glued to the next record.
    replace_file(results.string(), lines_of(records));
  }
  replace_file(config_file.string(), to_json(config).dump(2) + "\n");

  std::vector<Job> todo;
  for (const Job& job : enumerate_jobs(config))
    if (!done.count(run_key(config.scenes[job.scene].name, job.planner, job.run)))
      todo.push_back(job);

  // Pictures are drawn by the runs (the tree exists only there); one that cannot be written
  // is reported, and never stops the recording of runs.
  std::vector<std::string> picture_errors;
  const fs::path pictures = out / "pictures";
  fs::create_directories(pictures, ec);
  const bool can_draw = !ec && fs::is_directory(pictures);
  if (!can_draw)
    picture_errors.push_back(pictures.string() + ": cannot create it" +
                             (ec ? " (" + ec.message() + ")" : ""));

  RecordLog log(results.string());
  Progress bar(progress, static_cast<int>(todo.size()));
  // What a worker does with job i; it sees `scenes` and `todo` as they are now.
  const auto work = [&](std::size_t i) {
    const Job& job = todo[i];
    const std::string picture =
        job.run == 0 && can_draw
            ? (out / tree_picture_file(config.scenes[job.scene].name, job.planner)).string()
            : "";
    return answer_of_run(config, scenes[job.scene], job, picture);
  };
  {
    // From here on, Ctrl-C is read between steps (Interrupted).
    ProcessPool pool(work, config.workers, config.memory_limit_mb);
    std::size_t next = 0;
    while (next < todo.size() || pool.busy() > 0) {
      for (; next < todo.size() && pool.busy() < pool.workers(); ++next)
        pool.start(next, kill_after(config));
      for (const JobEnd& end : pool.wait()) {
        const Job& job = todo[end.job];
        std::string picture_error;
        const RunRecord r = record_of(config, job, end, picture_error);
        log.append(to_json(r).dump());  // on disk before anything else; throws: stop at once
        records.push_back(r);
        bar.done(r);
        if (!r.finished())
          bar.say("physplan-bench: run " + run_key(r) + " " + r.status + ": " + r.failure +
                  (r.failure_output.empty()
                       ? ""
                       : "; the last lines it wrote to stderr:\n" + indented(r.failure_output)));
        else if (!end.stderr_tail.empty())
          bar.say("physplan-bench: run " + run_key(r) + " wrote to stderr (the last lines):\n" +
                  indented(end.stderr_tail));
        if (!picture_error.empty()) {
          bar.say("physplan-bench: picture of run " + run_key(r) +
                  " not written: " + picture_error);
          picture_errors.push_back(picture_error);
        }
      }
    }
  }

  report_or_say_what_is_missing(config, records, progress, report_options(config, started_at),
                                picture_errors);
  return static_cast<int>(todo.size());
}

// ---------------------------------------------------------------------------------------------
// Merge

namespace {

// The tree pictures are drawn by the runs (run 0 of each scene and planner), so each one is in
// the folder of the shard that ran it: copied into out/pictures, from the first folder that has
// it. Returns what could not be copied.
std::vector<std::string> merge_pictures(const std::vector<std::string>& dirs, const fs::path& out) {
  std::vector<std::string> missing;
  const fs::path to = out / "pictures";
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) return {to.string() + ": cannot create it (" + ec.message() + ")"};
  std::set<std::string> copied;
  for (const std::string& dir : dirs)
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(dir) / "pictures", ec)) {
      const fs::path name = e.path().filename();
      if (!e.is_regular_file() || !copied.insert(name.string()).second) continue;
      if (fs::exists(to / name) && fs::equivalent(e.path(), to / name, ec))
        continue;  // merged in place
      fs::copy_file(e.path(), to / name, fs::copy_options::overwrite_existing, ec);
      if (ec) missing.push_back((to / name).string() + ": not copied (" + ec.message() + ")");
    }
  return missing;
}

}  // namespace

void merge_results(const std::vector<std::string>& dirs, const std::string& out_dir,
                   std::ostream& log, bool force) {
  check(!dirs.empty(), "merge: expected at least one results folder");
  check(!out_dir.empty(), "merge --out: expected a folder, got an empty name");
  const fs::path out = out_dir;
  if (fs::exists(out / "results.jsonl") && fs::file_size(out / "results.jsonl") > 0 && !force)
    throw std::invalid_argument("merge --out " + out_dir +
                                ": the folder already holds results; add --force to replace "
                                "them, or choose another --out");
  Config merged;
  std::map<std::string, RunRecord> runs;
  {
    std::vector<std::unique_ptr<FolderLock>> reading;  // no shard is written while it is read
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const fs::path dir = dirs[i];
      reading.push_back(std::make_unique<FolderLock>(dir.string(), FolderLock::Mode::kRead,
                                                     "merge: " + dir.string()));
      const fs::path results = dir / "results.jsonl";
      if (!fs::is_regular_file(results))
        throw std::invalid_argument("merge: " + dir.string() +
                                    " holds no results.jsonl: not a physplan-bench output folder");
      const std::string file = (dir / "config.json").string();
      const Config c = read_config(file);
      if (i == 0)
        merged = c;
      else
        check_same_experiment(merged, c, file, /*resume=*/false);
      merged.runs = std::max(merged.runs, c.runs);
      for (RunRecord& r : read_records(results.string())) {
        const std::string key = run_key(r);
        const auto [it, inserted] = runs.try_emplace(key, r);
        if (!inserted && !same_outcome(it->second, r))
          throw std::invalid_argument("merge: run " + key + " is in two folders with different " +
                                      "outcomes (" + dir.string() + " and an earlier one)");
      }
      log << "merge: " << dir.string() << "\n";
    }
  }
  merged.out_dir = out_dir;
  merged.shard_index = merged.shard_count = 1;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw std::invalid_argument("merge --out " + out_dir + ": cannot create it" +
                                (ec ? " (" + ec.message() + ")" : ": not a folder"));
  const FolderLock lock(out_dir, FolderLock::Mode::kWrite, "merge --out " + out_dir);
  std::vector<RunRecord> records;
  records.reserve(runs.size());
  for (auto& [key, r] : runs) records.push_back(r);
  replace_file((out / "config.json").string(), to_json(merged).dump(2) + "\n");
  replace_file((out / "results.jsonl").string(), lines_of(records));
  log << "merge: " << records.size() << " runs into " << out_dir << "\n";
  report_or_say_what_is_missing(merged, records, log, report_options(merged, ""),
                                merge_pictures(dirs, out));
}

}  // namespace physplan::bench
