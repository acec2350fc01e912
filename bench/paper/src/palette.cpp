// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/palette.hpp"

#include <array>
#include <cstdint>

#include "physplan/hash.hpp"

namespace physplan::bench {

namespace {

struct KnownPlanner {
  const char* name;
  const char* label;
  const char* colour;
};
constexpr std::array<KnownPlanner, 5> kKnownPlanners{{
    {"rrt", "RRT", "#1f77b4"},
    {"est", "EST", "#8c564b"},
    {"kpiece", "KPIECE", "#d62728"},
    {"syclop-rrt", "SyCLoP-RRT", "#ff7f0e"},
    {"syclop-est", "SyCLoP-EST", "#9467bd"},
}};
constexpr std::array<const char*, 6> kPalette{"#17becf", "#bcbd22", "#e377c2",
                                              "#7f7f7f", "#393b79", "#637939"};

}  // namespace

std::string planner_colour(const std::string& planner) {
  for (const KnownPlanner& p : kKnownPlanners)
    if (planner == p.name) return p.colour;
  return kPalette[fnv1a(planner) % kPalette.size()];
}

std::string planner_label(const std::string& planner) {
  for (const KnownPlanner& p : kKnownPlanners)
    if (planner == p.name) return p.label;
  return planner;
}

}  // namespace physplan::bench
