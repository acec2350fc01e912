// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Grading: properties (the contract's and an assignment's own) gathered in a Report, printed as a
/// summary per property and written as JSON for an autograder. physplan-grade and the coursework
/// graders (tutorials/coursework/*/grade.cpp) are a few lines on top of this.
///```
///
///   contract::Report report{.assignment = "03_new_planner", .planner = "my-sst"};
///   report.properties = contract::check_contract(contract::registered("my-sst"));
///```
///   return contract::finish(report, "grade.json");   // prints; 0 if every property passed
///
/// The JSON: {"assignment", "planner", "physplan_version", "passed", "passed_count",
/// "property_count", "properties": [{"name", "passed", "message"}], "benchmark": [rows]}.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "physplan/contract/contract.hpp"

namespace physplan::contract {

/// One planner on one point-mass scene over `runs` seeds: informational, never graded.
struct BenchmarkRow {
  std::string planner;               ///< its name
  std::string scene;                 ///< open_field or narrow_passage
  int runs = 0;                      ///< seeds 1..runs
  int solved = 0;                    ///< runs that solved
  double median_iterations = 0.0;    ///< over solved runs (0 if none)
  double median_seconds = 0.0;       ///< wall time, over solved runs
  double median_path_seconds = 0.0;  ///< duration of the solution, over solved runs
};

/// Each planner on open_field and narrow_passage, seeds 1..runs, `budget` iterations per run.
std::vector<BenchmarkRow> benchmark_point_mass(const std::vector<PlannerUnderTest>& planners,
                                               int runs = 10, std::int64_t budget = 30000);

/// What a grader gathered: the properties and, optionally, the benchmark rows.
struct Report {
  std::string assignment;  ///< what is graded, e.g. "01_est_selection" or "contract"
  std::string planner;     ///< the planner under test ("" if none)
  // ({} so that Report{.assignment = ..., .planner = ...} is clean under -Wextra.)
  std::vector<PropertyResult> properties{};  ///< graded, in the order checked
  std::vector<BenchmarkRow> benchmark{};     ///< optional, not graded
  bool passed() const;                       ///< every property passed (and there is at least one)
};

/// The physplan version this library was built from, e.g. "0.1.0".
std::string physplan_version();

/// One line per property (PASS/FAIL, name, message), the benchmark table, and the verdict
/// ("DONE" or "NOT YET DONE").
void print_summary(std::ostream& out, const Report& report);
void write_json(const std::string& path, const Report& report);  ///< throws if it cannot write
/// print_summary to `out` (std::cout when not given), write_json to json_path; returns 0 if
/// report.passed(), else 1.
///@{
int finish(const Report& report, const std::string& json_path);
int finish(const Report& report, const std::string& json_path, std::ostream& out);
///@}

/// A grader's command line: [--json FILE] (default grade.json) [--no-benchmark] and `names`
/// other arguments (physplan-grade: the planner).
struct GradeArguments {
  std::string json_path = "grade.json";  ///< --json
  bool benchmark = true;                 ///< false with --no-benchmark
  std::vector<std::string> names{};      ///< the other arguments, in order
};
/// On a bad command line, prints what is wrong and `"usage: <program> <usage>"` to stderr and exits
/// with status 2.
GradeArguments parse_grade_arguments(int argc, const char* const* argv, std::size_t names = 0,
                                     const std::string& usage = "[--json FILE] [--no-benchmark]");

}  // namespace physplan::contract
