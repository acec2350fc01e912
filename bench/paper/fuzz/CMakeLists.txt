# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer target of physplan-bench's command line; only with PHYSPLAN_FUZZ (the fuzz preset,
# clang++). fuzz/README.md says how to run it; tests/bench replays the corpus in normal builds.
physplan_add_fuzzer(fuzz_command_line SOURCE fuzz_command_line.cpp LIBS physplan::bench)
