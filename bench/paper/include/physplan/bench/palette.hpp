// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The planners' colours and names, the same in every figure, picture and table of the report.
/// (The scene's own colours are physics' palette: physplan/physics/scene_svg.hpp.)
#pragma once

#include <string>

namespace physplan::bench {

/// The paper's five planners and SST have fixed colours (rrt blue, est brown, kpiece red,
/// syclop-rrt orange, syclop-est violet, sst green); any other name gets one from a palette,
/// chosen by a hash of the name, so it is the same in every figure and every report.
std::string planner_colour(const std::string& planner);
/// How the papers write a planner's name: "rrt" -> "RRT", "syclop-rrt" -> "SyCLoP-RRT", "sst"
/// -> "SST"; other names are returned unchanged.
std::string planner_label(const std::string& planner);

}  // namespace physplan::bench
