// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/contract/grading.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "physplan/systems/point_mass.hpp"

namespace physplan::contract {

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::size_t widest_name(const Report& report) {
  std::size_t width = 0;
  for (const PropertyResult& p : report.properties) width = std::max(width, p.name.size());
  return width;
}

void print_benchmark(std::ostream& out, const std::vector<BenchmarkRow>& rows) {
  out << "\nMini benchmark on the point mass (not graded; medians over the solved runs, wall "
         "time on this machine):\n"
      << std::left << std::setw(16) << "  planner" << std::setw(16) << "scene" << std::right
      << std::setw(8) << "solved" << std::setw(12) << "iterations" << std::setw(12) << "time [ms]"
      << std::setw(12) << "path [s]" << '\n';
  for (const BenchmarkRow& r : rows) {
    out << "  " << std::left << std::setw(14) << r.planner << std::setw(16) << r.scene << std::right
        << std::setw(5) << r.solved << '/' << std::setw(2) << r.runs;
    if (r.solved == 0) {
      out << std::setw(12) << "-" << std::setw(12) << "-" << std::setw(12) << "-" << '\n';
      continue;
    }
    out << std::fixed << std::setprecision(0) << std::setw(12) << r.median_iterations
        << std::setprecision(1) << std::setw(12) << 1000.0 * r.median_seconds << std::setw(12)
        << r.median_path_seconds << '\n';
    out.unsetf(std::ios::floatfield);
  }
}

}  // namespace

std::vector<BenchmarkRow> benchmark_point_mass(const std::vector<PlannerUnderTest>& planners,
                                               int runs, std::int64_t budget) {
  std::vector<BenchmarkRow> rows;
  for (const PlannerUnderTest& planner : planners) {
    for (const char* scene : {"open_field", "narrow_passage"}) {
      point_mass::PointMassSystem system(point_mass::scene_by_name(scene));
      BenchmarkRow row{.planner = planner.name, .scene = scene, .runs = runs};
      std::vector<double> iterations, seconds, durations;
      for (int seed = 1; seed <= runs; ++seed) {
        PlannerResult r;
        try {
          const auto p = planner.make(system.problem(), {{"seed", std::to_string(seed)}});
          r = p->solve({.max_iterations = budget});
        } catch (const std::exception&) {
          continue;  // a run that throws counts as unsolved (the contract reports why)
        }
        if (!r.solved()) continue;
        ++row.solved;
        iterations.push_back(static_cast<double>(r.counters.iterations));
        seconds.push_back(r.counters.total_seconds);
        durations.push_back(r.path.duration());
      }
      row.median_iterations = median(iterations);
      row.median_seconds = median(seconds);
      row.median_path_seconds = median(durations);
      rows.push_back(row);
    }
  }
  return rows;
}

bool Report::passed() const {
  return !properties.empty() && std::all_of(properties.begin(), properties.end(),
                                            [](const PropertyResult& p) { return p.passed; });
}

std::string physplan_version() { return PHYSPLAN_CONTRACT_VERSION; }

void print_summary(std::ostream& out, const Report& report) {
  out << "Grading " << report.assignment;
  if (!report.planner.empty()) out << ", planner '" << report.planner << "'";
  out << " (physplan " << physplan_version() << ")\n";
  const std::size_t width = widest_name(report);
  int passed = 0;
  for (const PropertyResult& p : report.properties) {
    passed += p.passed ? 1 : 0;
    out << (p.passed ? "  PASS  " : "  FAIL  ") << std::left << std::setw(static_cast<int>(width))
        << p.name << "  " << p.message << '\n';
  }
  if (!report.benchmark.empty()) print_benchmark(out, report.benchmark);
  out << '\n'
      << passed << " of " << report.properties.size()
      << " properties pass: " << (report.passed() ? "DONE" : "NOT YET DONE") << '\n';
}

void write_json(const std::string& path, const Report& report) {
  nlohmann::ordered_json properties = nlohmann::ordered_json::array();
  int passed = 0;
  for (const PropertyResult& p : report.properties) {
    passed += p.passed ? 1 : 0;
    properties.push_back({{"name", p.name}, {"passed", p.passed}, {"message", p.message}});
  }
  nlohmann::ordered_json benchmark = nlohmann::ordered_json::array();
  for (const BenchmarkRow& r : report.benchmark)
    benchmark.push_back({{"planner", r.planner},
                         {"scene", r.scene},
                         {"runs", r.runs},
                         {"solved", r.solved},
                         {"median_iterations", r.median_iterations},
                         {"median_seconds", r.median_seconds},
                         {"median_path_seconds", r.median_path_seconds}});
  const nlohmann::ordered_json document = {{"assignment", report.assignment},
                                           {"planner", report.planner},
                                           {"physplan_version", physplan_version()},
                                           {"passed", report.passed()},
                                           {"passed_count", passed},
                                           {"property_count", report.properties.size()},
                                           {"properties", properties},
                                           {"benchmark", benchmark}};
  std::ofstream file(path);
  check(static_cast<bool>(file), "grading: cannot write '" + path + "'");
  file << document.dump(2) << '\n';
  check(static_cast<bool>(file), "grading: writing '" + path + "' failed");
}

int finish(const Report& report, const std::string& json_path) {
  return finish(report, json_path, std::cout);
}

int finish(const Report& report, const std::string& json_path, std::ostream& out) {
  print_summary(out, report);
  write_json(json_path, report);
  out << "Wrote " << json_path << '\n';
  return report.passed() ? 0 : 1;
}

GradeArguments parse_grade_arguments(int argc, const char* const* argv, std::size_t names,
                                     const std::string& usage) {
  GradeArguments args;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--json") {
        check(i + 1 < argc, "--json: expected a file name after it");
        args.json_path = argv[++i];
      } else if (arg == "--no-benchmark") {
        args.benchmark = false;
      } else {
        check(arg.empty() || arg[0] != '-', "unknown option '" + arg + "'");
        args.names.push_back(arg);
      }
    }
    check(args.names.size() == names, "expected " + std::to_string(names) + " argument(s) " +
                                          "besides the options, got " +
                                          std::to_string(args.names.size()));
  } catch (const std::invalid_argument& e) {
    std::cerr << argv[0] << ": " << e.what() << "\nusage: " << argv[0] << ' ' << usage << '\n';
    std::exit(2);
  }
  return args;
}

}  // namespace physplan::contract
