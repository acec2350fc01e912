# SPDX-License-Identifier: BSD-3-Clause
# tests/bench: physplan-bench's report, tested with hand-made run records (no planning), and
# its runner on small real benchmarks.
physplan_add_test(test_report SOURCES test_report.cpp LIBS physplan::bench)
target_compile_definitions(test_report PRIVATE
  PHYSPLAN_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/bench/scenes"
  PHYSPLAN_REPORT_SAMPLE_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_sample")

# The runner on real runs; test-only planners that fault (fault_planners.hpp) share its binary.
physplan_add_test(test_runner
  SOURCES test_runner.cpp test_isolation.cpp test_process_pool.cpp test_refusals.cpp
          test_command_line_corpus.cpp fault_planners.cpp
  LIBS physplan::bench)
target_compile_definitions(test_runner PRIVATE
  PHYSPLAN_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/runner"
  PHYSPLAN_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/bench/scenes"
  PHYSPLAN_COMMAND_LINE_CORPUS="${PROJECT_SOURCE_DIR}/bench/paper/fuzz/corpus")

# A real Ctrl-C: physplan-bench interrupted by SIGINT, then --resume.
add_test(NAME bench.interrupt_then_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_resume.sh $<TARGET_FILE:physplan-bench>
          ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.interrupt_then_resume PROPERTIES TIMEOUT 300)

# A write that fails (a file-size limit, ulimit -f): the benchmark stops at once, non-zero, naming
# results.jsonl; the records already on disk stay whole; a picture that cannot be written is
# reported and does not stop the runs.
add_test(NAME bench.write_failure_stops_at_once
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/write_failure.sh $<TARGET_FILE:physplan-bench>
          ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.write_failure_stops_at_once PROPERTIES TIMEOUT 300)

# Two processes on one folder: the second is refused at once, naming the folder and the pid.
add_test(NAME bench.one_writer_per_folder
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_writer.sh $<TARGET_FILE:physplan-bench>
          ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.one_writer_per_folder PROPERTIES TIMEOUT 300)

# OMPL's own script reads the logs into an SQLite database (label ompl; Debian: ompl-demos).
find_program(PHYSPLAN_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
if(PHYSPLAN_OMPL_BENCHMARK_STATISTICS)
  add_test(NAME bench.ompl_benchmark_statistics
    COMMAND ${CMAKE_COMMAND} -DTEST_REPORT=$<TARGET_FILE:test_report>
            -DSCRIPT=${PHYSPLAN_OMPL_BENCHMARK_STATISTICS}
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/ompl_check
            -P ${CMAKE_CURRENT_SOURCE_DIR}/ompl_benchmark_statistics.cmake)
  set_tests_properties(bench.ompl_benchmark_statistics PROPERTIES LABELS ompl TIMEOUT 300)
else()
  message(STATUS "ompl_benchmark_statistics not found (Debian package ompl-demos): the test "
                 "that reads physplan's OMPL logs with it (label ompl) is not registered")
endif()

# The report page, opened in headless Chromium (label browser; Debian: chromium; skipped
# without it).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench.report_page_in_browser
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_page.sh $<TARGET_FILE:physplan-bench>
            ${PROJECT_SOURCE_DIR}/bench/scenes ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(bench.report_page_in_browser PROPERTIES LABELS browser TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endif()

# bench/cluster/parallel.sh: shards through GNU parallel, merged, equal one process's records.
add_test(NAME bench.shards_through_parallel_equal_single_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shards_equal_single.sh $<TARGET_FILE:physplan-bench>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.shards_through_parallel_equal_single_run PROPERTIES TIMEOUT 300)

# physplan-bench --plugin: tests/install/plugin's planner and rule built as a plugin in this tree,
# run next to rrt on paper_a; bad plugins, --rules and a resume without the plugin refused.
physplan_add_planner_plugin(test_plugin SOURCES ${PROJECT_SOURCE_DIR}/tests/install/plugin/my_plugin.cpp)
physplan_add_planner_plugin(test_plugin_taken_name SOURCES plugin_taken_name.cpp)
physplan_add_planner_plugin(test_plugin_missing_symbol SOURCES plugin_missing_symbol.cpp)
add_test(NAME bench.plugin_planner_and_rule
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin.sh $<TARGET_FILE:physplan-bench>
          $<TARGET_FILE:test_plugin> $<TARGET_FILE:test_plugin_taken_name>
          $<TARGET_FILE:test_plugin_missing_symbol> ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.plugin_planner_and_rule PROPERTIES TIMEOUT 300)
