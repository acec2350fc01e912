// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// index.html: the report as one self-contained page (its style inline, no script, nothing from
/// the network, no server: open the file in a browser). It shows the settings, every figure,
/// then per scene its description, the tables of summary.md (tables.hpp), the tree pictures and
/// the animations, then the overall tables; and links runs.csv, the OMPL logs, summary.md and
/// the raw records. Everything that comes from a scene file or the command line is escaped.
/// Only files that exist in the folder when the page is written are shown or linked.
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/bench/scene_info.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// The page's HTML; `out_dir` is the folder whose files it shows (paths in it are relative).
std::string page_html(const Config& config, const BenchmarkSummary& summary,
                      const std::vector<RunRecord>& records, const std::vector<SceneInfo>& scenes,
                      const std::string& length_unit, const std::string& out_dir);
/// Writes page_html into `file` (its folder is `out_dir`); throws std::runtime_error naming the
/// file if it cannot be written.
void write_page(const Config& config, const BenchmarkSummary& summary,
                const std::vector<RunRecord>& records, const std::vector<SceneInfo>& scenes,
                const std::string& length_unit, const std::string& file);

}  // namespace physplan::bench
