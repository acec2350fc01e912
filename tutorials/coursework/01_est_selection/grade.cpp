// SPDX-License-Identifier: BSD-3-Clause
// The grader of assignment 01: the planner contract for "student-est", and two properties of
// select_milestone() measured on a tree StudentEst grows on the open field. Prints a summary per
// property, writes grade.json, exits 0 only if every property passes.
//
//   ./grade [--json FILE] [--no-benchmark]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include <physplan/contract/grading.hpp>
#include <physplan/systems/point_mass.hpp>

#include "student_est.hpp"

namespace {

using physplan::Index;
using physplan::contract::guarded;
using physplan::contract::PropertyResult;

constexpr int kGrowIterations =
    400;                       // the tree the draws are measured on: a few hundred milestones
constexpr int kDraws = 50000;  // draws from select_milestone() on that tree
constexpr double kMaxDistance = 0.05;  // total variation allowed; sampling noise is about 0.01
constexpr double kMinContrast = 1.5;   // the tree must have sparse and dense parts to compare
constexpr double kRatioShare = 0.8;    // of the expected sparse / dense ratio, the draws must reach

// A tree grown by StudentEst itself, and how often select_milestone() drew each milestone.
struct Draws {
  std::vector<Index> neighbours;    // per milestone: neighbourhood_count(cell_of(m))
  std::vector<Index> cell;          // per milestone
  std::vector<std::int64_t> drawn;  // per milestone
  Index cells = 0;
};

Draws draw_from_a_grown_tree() {
  physplan::point_mass::PointMassSystem system(physplan::point_mass::open_field());
  coursework::StudentEst est(system.problem(), {.seed = 3});
  for (int i = 0; i < kGrowIterations && est.step() == physplan::StepOutcome::kContinue; ++i) {
  }
  Draws d;
  const Index n = est.tree().size();
  for (Index m = 0; m < n; ++m) {
    d.cell.push_back(est.cell_of(m));
    d.neighbours.push_back(est.neighbourhood_count(est.cell_of(m)));
  }
  d.cells = est.cell_count();
  d.drawn.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < kDraws; ++i) {
    const Index m = est.select_milestone();
    physplan::check(m >= 0 && m < n, "select_milestone() returned " + std::to_string(m) +
                                         ", expected a milestone in [0, " + std::to_string(n) +
                                         ")");
    ++d.drawn[static_cast<std::size_t>(m)];
  }
  return d;
}

// Per cell, the expected share of draws (sum of 1 / neighbours over its milestones, normalised)
// against the drawn share: their total variation distance must be small.
PropertyResult check_selection_follows_inverse_density() {
  return guarded("selection_follows_inverse_density", [] {
    const Draws d = draw_from_a_grown_tree();
    std::vector<double> expected(static_cast<std::size_t>(d.cells), 0.0);
    std::vector<double> drawn(static_cast<std::size_t>(d.cells), 0.0);
    for (std::size_t m = 0; m < d.cell.size(); ++m) {
      const auto c = static_cast<std::size_t>(d.cell[m]);
      expected[c] += 1.0 / d.neighbours[m];
      drawn[c] += static_cast<double>(d.drawn[m]) / kDraws;
    }
    const double total = std::accumulate(expected.begin(), expected.end(), 0.0);
    double distance = 0.0;
    for (std::size_t c = 0; c < expected.size(); ++c)
      distance += 0.5 * std::fabs(expected[c] / total - drawn[c]);
    const std::string measured =
        "total variation " + std::to_string(distance) +
        " between the drawn and the 1/neighbours "
        "shares of " +
        std::to_string(d.cells) + " cells (" + std::to_string(d.cell.size()) + " milestones, " +
        std::to_string(kDraws) + " draws); at most " + std::to_string(kMaxDistance);
    return PropertyResult{"selection_follows_inverse_density", distance <= kMaxDistance, measured};
  });
}

// The sparsest quarter of the milestones (fewest neighbours) must be drawn more often, per
// milestone, than the densest quarter, by close to the ratio the weights 1 / neighbours predict.
PropertyResult check_sparse_selected_more_often() {
  return guarded("sparse_milestones_selected_more_often", [] {
    const Draws d = draw_from_a_grown_tree();
    std::vector<std::size_t> order(d.cell.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return d.neighbours[a] < d.neighbours[b];
    });
    const std::size_t quarter = order.size() / 4;
    physplan::check(quarter > 0, "the tree has " + std::to_string(order.size()) +
                                     " milestones after " + std::to_string(kGrowIterations) +
                                     " iterations: too few to compare");
    double sparse_drawn = 0, dense_drawn = 0, sparse_weight = 0, dense_weight = 0;
    for (std::size_t i = 0; i < quarter; ++i) {
      const std::size_t s = order[i], t = order[order.size() - 1 - i];
      sparse_drawn += static_cast<double>(d.drawn[s]);
      dense_drawn += static_cast<double>(d.drawn[t]);
      sparse_weight += 1.0 / d.neighbours[s];
      dense_weight += 1.0 / d.neighbours[t];
    }
    const double expected = sparse_weight / dense_weight;
    const double measured = sparse_drawn / std::max(dense_drawn, 1.0);
    const bool ok = expected >= kMinContrast && measured >= kRatioShare * expected;
    std::string message = "the sparsest quarter was drawn " + std::to_string(measured) +
                          " times as often per milestone as the densest (1/neighbours predicts " +
                          std::to_string(expected) + ")";
    if (expected < kMinContrast)
      message += "; the tree is too even to tell: does select_milestone() spread it out?";
    return PropertyResult{"sparse_milestones_selected_more_often", ok, message};
  });
}

}  // namespace

int main(int argc, char** argv) {
  namespace contract = physplan::contract;
  const contract::GradeArguments args = contract::parse_grade_arguments(argc, argv);
  coursework::register_student_est();

  contract::Report report{.assignment = "01_est_selection", .planner = "student-est"};
  report.properties = contract::check_contract(contract::registered("student-est"));
  report.properties.push_back(check_selection_follows_inverse_density());
  report.properties.push_back(check_sparse_selected_more_often());
  if (args.benchmark)  // yours against the library's EST
    report.benchmark = contract::benchmark_point_mass(
        {contract::registered("student-est"), contract::registered("est")});
  return contract::finish(report, args.json_path);
}
