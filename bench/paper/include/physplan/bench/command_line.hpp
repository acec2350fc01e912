// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// physplan-bench's command line, parsed into what to do without doing any of it: every refusal
/// of a flag comes before any work, and the parser can be fuzzed on its own (fuzz/).
///
///   ```text
///   physplan-bench [--scenes paper_a,paper_b,paper_c | FILE.yaml ...] [--planners rrt,est,...]
///                  [--runs N] [--time-limit SECONDS] [--seed S] [--workers N] [--out DIR]
///                  [--resume] [--shard K/N] [--no-rules | --rules paper,my-rule,...]
///                  [--memory-limit MB] [--objective NAME] [--plugin LIB.so ...]
///                  [--robustness K] [--perturb mass=0.1,pose=1mm,...]
///   physplan-bench merge DIR... --out DIR [--force]
///   ```
///
/// Numbers are read strictly: a whole number is digits only and in range ("--seed -1" and
/// "--runs 3x" are refused), "--shard" is exactly K/N, "--time-limit" a finite number, and
/// "--perturb" key=value pairs of mass, friction, force (fractions), pose (a length with mm, cm
/// or m) and angle (deg or rad), each refusal naming the key and what it expects.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "physplan/bench/record.hpp"

namespace physplan::bench {

/// Run the benchmark (the default command).
struct BenchCommand {
  Config config;        ///< validated (runner.hpp's validate), scenes resolved
  bool resume = false;  ///< --resume: keep and skip the runs already in the output folder
};
/// `merge DIR... --out DIR`: join the results of shards.
struct MergeCommand {
  std::vector<std::string> dirs;  ///< the folders merged
  std::string out;                ///< --out: the folder written
  bool force = false;             ///< replace the results already in `out`
};
/// --help.
struct HelpCommand {
  std::string text;  ///< --help: print it and exit 0
};
/// What a command line asks for.
using Command = std::variant<BenchCommand, MergeCommand, HelpCommand>;

/// `args`: the arguments after the program's name. Throws std::invalid_argument naming the flag
/// and what was expected. Loads nothing: the plugins of --plugin are recorded in the Config, and
/// their planners and rules are known only if they were loaded before (plugin.hpp; main() does).
Command parse_command_line(const std::vector<std::string>& args);

/// Arguments stored as text, one a line (the fuzz target's input and its corpus files): the text
/// split at each newline, a newline at the very end closing the last argument.
std::vector<std::string> arguments_from_text(std::string_view text);

/// The default per-run time limit [s]. Most runs take well under a second (bench/RESULTS.md), so
/// the default benchmark (3 scenes x 5 planners x 10 runs on 2 workers) ends in a minute or two;
/// the limit, the one of OMPL's reference run, only bounds a rare slow run. --time-limit 500
/// gives the paper's.
inline constexpr double kDefaultTimeLimit = 60.0;
/// The default address-space limit of a worker process [MB] for `workers` parallel ones: three
/// quarters of the machine's memory shared among them (0, no limit, if the memory is unknown or
/// the build uses AddressSanitizer).
std::int64_t default_memory_limit_mb(int workers);

}  // namespace physplan::bench
