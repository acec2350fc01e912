// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// runs.csv: every run, one row, every RunRecord field but the controls; the rule and physics
/// counters flattened into one column per name any record has (rule_<name>, stop_<name>).
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/record.hpp"

namespace physplan::bench {

/// Throws std::runtime_error naming the file if it cannot be written.
void write_runs_csv(const std::vector<RunRecord>& records, const std::string& file);

}  // namespace physplan::bench
