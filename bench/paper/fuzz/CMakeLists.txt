# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer target of physplan-bench's command line; only with PHYSPLAN_FUZZ (the fuzz preset,
# clang++). fuzz/README.md says how to run it; tests/bench replays the corpus in normal builds.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PHYSPLAN_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
endif()

add_executable(fuzz_command_line fuzz_command_line.cpp)
target_link_libraries(fuzz_command_line PRIVATE physplan::bench)
target_compile_options(fuzz_command_line PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_command_line PRIVATE -fsanitize=fuzzer,address,undefined)
physplan_set_warnings(fuzz_command_line)
