// SPDX-License-Identifier: BSD-3-Clause
// physplan-bench's program (main.hpp): the paper's benchmark in one command (command_line.hpp
// lists the flags).
//
// Every run is seeded from --seed and its identity (scene, planner, run index), planned in a
// worker process (one that dies takes only its run), appended to DIR/results.jsonl as soon as
// it ends, and checked by replaying its controls from the start under the paper's rules. At the
// end DIR holds the tables, CSV, OMPL logs and figures. Exit status: 0 done; 1 every run recorded,
// but a picture or report file could not be written; 2 refused or stopped by an error (the message
// says which); 130 interrupted (SIGINT or SIGTERM; every finished run is kept for --resume).
#include "physplan/bench/main.hpp"

#include <csignal>
#include <iostream>
#include <variant>

#include "physplan/bench/command_line.hpp"
#include "physplan/bench/plugin.hpp"
#include "physplan/bench/runner.hpp"

namespace physplan::bench {

int main(int argc, char** argv) {
  // A write beyond a file-size limit (ulimit -f) then fails with EFBIG, reported as any other
  // write error, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  std::string out_dir;
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    // Plugins first (plugin.hpp): their planners and rules are then known to the flags, and
    // every worker process, forked later, has them.
    for (const std::string& plugin : plugin_arguments(args)) load_plugin(plugin);
    const Command command = parse_command_line(args);
    if (const auto* help = std::get_if<HelpCommand>(&command)) {
      std::cout << help->text;
      return 0;
    }
    if (const auto* merge = std::get_if<MergeCommand>(&command)) {
      merge_results(merge->dirs, merge->out, std::cout, merge->force);
      return 0;
    }
    const auto& run = std::get<BenchCommand>(command);
    out_dir = run.config.out_dir;
    const int ran = run_benchmark(run.config, run.resume, std::cerr);
    std::cerr << "physplan-bench: " << ran << " runs done; results in " << out_dir << "/\n";
    return 0;
  } catch (const Interrupted& e) {
    std::cerr << "\nphysplan-bench: " << e.what() << "; every finished run is in " << out_dir
              << "/results.jsonl; run again with --resume to go on\n";
    return 130;
  } catch (const OutputIncomplete& e) {
    std::cerr << "physplan-bench: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "physplan-bench: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace physplan::bench
