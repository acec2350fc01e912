// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// summary.md: per scene and overall, the outcome table, the metrics over successful runs, the
/// rule rejections and the pairwise tests; then the animations written. The same text goes to
/// the terminal.
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/bench/scene_info.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// `animation_lines`: one line per scene x planner saying which animation was written, or why
/// none was.
std::string summary_markdown(const Config& config, const BenchmarkSummary& summary,
                             const std::vector<RunRecord>& records,
                             const std::vector<SceneInfo>& scenes, const std::string& length_unit,
                             const std::vector<std::string>& animation_lines);

}  // namespace physplan::bench
