// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 07: SyCLoP, decompositions and leads.
//
// Drives physplan::Syclop (with RRT as its low level) one step() at a time on the open field,
// prints the decomposition's free volume, every lead it computes and the lead it was following
// when it solved, checks that lead is a chain of adjacent regions from the start's region to a
// goal region, and draws the regions shaded by free volume, the lead and the tree into
// 07_syclop.svg.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "physplan/planners/syclop/syclop.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Index;
using physplan::Real;

namespace {

// [tutorial:print_lead]
// A lead as "(column, row)" pairs: region r is column r % 10, row r / 10 of the 10 x 10 grid.
void print_lead(const physplan::syclop::Decomposition& d, std::span<const Index> lead) {
  for (const Index r : lead) std::printf(" (%d,%d)", d.column(r), d.row(r));
  std::printf("\n");
}
// [/tutorial:print_lead]

}  // namespace

int main() {
  // [tutorial:setup]
  pm::PointMassSystem system(pm::open_field());
  const physplan::Problem problem = system.problem();
  physplan::SyclopSettings settings;  // 10 x 10 regions, 100 region selections a lead
  settings.seed = 2;
  physplan::Syclop syclop(problem, physplan::syclop::LowLevelKind::kRrt, settings);
  // [/tutorial:setup]

  // [tutorial:grow]
  // step() is one low-level expansion; a new lead is computed when the last one is used up or
  // abandoned (syclop_counters().leads grows). The decomposition exists from the first step on.
  constexpr std::int64_t kMaxIterations = 20000;
  std::int64_t leads = 0;
  std::vector<Index> first_lead;  // kept for the picture
  while (syclop.counters().iterations < kMaxIterations &&
         syclop.step() == physplan::StepOutcome::kContinue) {
    if (syclop.syclop_counters().leads > leads && leads < 3) {
      std::printf("lead %lld, iteration %3lld:", static_cast<long long>(leads + 1),
                  static_cast<long long>(syclop.counters().iterations));
      print_lead(*syclop.decomposition(), syclop.lead());
      if (leads == 0) first_lead.assign(syclop.lead().begin(), syclop.lead().end());
    }
    leads = syclop.syclop_counters().leads;
  }
  const physplan::PlannerResult result = syclop.result();
  const physplan::ReplayReport report = physplan::replay(problem, result.path);
  const physplan::SyclopCounters& sc = syclop.syclop_counters();
  std::printf("status: %s after %lld iterations, %d nodes, replay: %s\n",
              std::string(to_string(result.status)).c_str(),
              static_cast<long long>(result.counters.iterations), syclop.tree().size(),
              report.ok() ? "reaches the goal" : "FAILS");
  std::printf("%lld leads (%lld random, %lld abandoned early), %lld region selections\n",
              static_cast<long long>(sc.leads), static_cast<long long>(sc.random_leads),
              static_cast<long long>(sc.abandoned_leads),
              static_cast<long long>(sc.region_selections));
  // [/tutorial:grow]

  // [tutorial:decomposition]
  const physplan::syclop::Decomposition& d = *syclop.decomposition();
  int free = 0, blocked = 0;
  for (Index r = 0; r < d.region_count(); ++r) {
    if (d.free_volume(r) == 1.0) ++free;
    if (d.free_volume(r) < 0.05) ++blocked;
  }
  std::printf(
      "\ndecomposition: %d x %d regions, free volume from %lld validity checks: "
      "%d free, %d blocked, %d partly free\n",
      d.settings().grid_columns, d.settings().grid_rows,
      static_cast<long long>(d.free_volume_checks()), free, blocked,
      d.region_count() - free - blocked);
  // [/tutorial:decomposition]

  // [tutorial:lead]
  // The lead being followed when the goal was reached: it must start in the start's region, end
  // in a goal region, and each region must be adjacent (side or corner) to the one before.
  const std::span<const Index> lead = syclop.lead();
  const std::span<const Index> goals = syclop.goal_regions();
  const Index start_region = d.locate(problem.start).region;
  bool chain = !lead.empty() && lead.front() == start_region &&
               std::find(goals.begin(), goals.end(), lead.back()) != goals.end();
  for (std::size_t i = 1; i < lead.size(); ++i) chain &= d.adjacent(lead[i - 1], lead[i]);
  std::printf("the current lead, %zu regions:", lead.size());
  print_lead(d, lead);
  std::printf("a chain of adjacent regions from the start's region (%d,%d) to a goal region: %s\n",
              d.column(start_region), d.row(start_region), chain ? "yes" : "no");
  Index on_lead = 0;
  for (const Index r : lead) on_lead += syclop.region_tree().region_size(r);
  std::printf("%d of the %d nodes lie in its regions\n", on_lead, syclop.tree().size());
  // [/tutorial:lead]

  // [tutorial:picture]
  // Regions shaded by what the high level knows of the world, their free volume (white: free,
  // dark: blocked); the tree; the first lead as a dashed line through its regions' centres; the
  // current lead as a chain of outlined, numbered regions; the path.
  physplan::Svg svg = pm::draw_scene(system.scene());
  for (Index r = 0; r < d.region_count(); ++r) {
    const auto lo = d.region_low(r), hi = d.region_high(r);
    const Real blocked_share = 1.0 - d.free_volume(r);
    svg.rect(lo[0], lo[1], hi[0], hi[1],
             R"(fill="#3d405b" fill-opacity=")" + std::to_string(0.85 * blocked_share) +
                 R"(" stroke="#bbb" stroke-width="0.5")");
  }
  const physplan::Tree& tree = syclop.tree();
  for (Index i = 1; i < tree.size(); ++i) {
    const auto child = tree.state(i), parent = tree.state(tree.parent(i));
    svg.line(parent[0], parent[1], child[0], child[1], R"(stroke="#2a9d8f" stroke-width="1")");
  }
  std::vector<std::pair<Real, Real>> centres;
  for (const Index r : first_lead) {
    const auto lo = d.region_low(r), hi = d.region_high(r);
    centres.emplace_back((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2);
  }
  const char* first_style = R"(stroke="#457b9d" stroke-width="2" stroke-dasharray="6 4")";
  svg.polyline(centres, first_style);
  const char* lead_style = R"(fill="none" stroke="#e76f51" stroke-width="2")";
  for (std::size_t i = 0; i < lead.size(); ++i) {
    const auto lo = d.region_low(lead[i]), hi = d.region_high(lead[i]);
    svg.rect(lo[0], lo[1], hi[0], hi[1], lead_style);
    svg.text(lo[0] + 0.06, hi[1] - 0.3, std::to_string(i), R"(fill="#e76f51")");
  }
  std::vector<std::pair<Real, Real>> points;
  for (int i = 0; i <= result.path.segment_count(); ++i)
    points.emplace_back(result.path.state(i)[0], result.path.state(i)[1]);
  svg.polyline(points, R"(stroke="#d62828" stroke-width="2.5")");
  svg.line(0.2, 9.6, 0.8, 9.6, first_style);
  svg.text(1.0, 9.5, "lead 1");
  svg.rect(0.2, 8.8, 0.8, 9.2, lead_style);
  svg.text(1.0, 8.9, "lead " + std::to_string(sc.leads) + ", the current one");
  svg.save("07_syclop.svg");
  std::printf("wrote 07_syclop.svg\n");
  // [/tutorial:picture]
  return result.solved() && report.ok() && chain ? 0 : 1;
}
