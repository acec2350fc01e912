// SPDX-License-Identifier: BSD-3-Clause
// physplan-grade: the planner contract for a registered planner, as a summary and as JSON.
//
//   physplan-grade PLANNER [--json FILE] [--no-benchmark]
//
// Exit status 0 if every property passes, 1 if one fails, 2 for a bad command line. With the
// benchmark on (the default), PLANNER is also compared with every other registered planner on
// the point mass. Out-of-tree planners are graded by their own grader (tutorials/coursework).
#include <iostream>

#include "physplan/contract/grading.hpp"

int main(int argc, char** argv) {
  using namespace physplan;
  const contract::GradeArguments args =
      contract::parse_grade_arguments(argc, argv, 1, "PLANNER [--json FILE] [--no-benchmark]");
  if (!has_planner(args.names[0])) {
    std::cerr << "physplan-grade: unknown planner '" << args.names[0] << "'; known planners:";
    for (const std::string& known : planner_names()) std::cerr << ' ' << known;
    std::cerr << '\n';
    return 2;
  }
  const std::string& name = args.names[0];
  contract::Report report{.assignment = "the planner contract", .planner = name};
  report.properties = contract::check_contract(contract::registered(name));
  if (args.benchmark) {
    std::vector<contract::PlannerUnderTest> planners{contract::registered(name)};
    for (const std::string& other : planner_names())
      if (other != name) planners.push_back(contract::registered(other));
    report.benchmark = contract::benchmark_point_mass(planners);
  }
  return contract::finish(report, args.json_path);
}
