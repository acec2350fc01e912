# SPDX-License-Identifier: BSD-3-Clause
# The ctest bench.ompl_benchmark_statistics: writes a sample report (test_report's
# ReportSample test, into DIR), reads its OMPL logs with OMPL's ompl_benchmark_statistics into
# an SQLite database, and checks that the database holds one row per run of runs.csv and the
# best cost over time (progress) of every solved run.
#   cmake -DTEST_REPORT=... -DSCRIPT=.../ompl_benchmark_statistics -DDIR=... -P this_file
file(REMOVE_RECURSE ${DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PHYSPLAN_REPORT_SAMPLE_DIR=${DIR}
          ${TEST_REPORT} --gtest_filter=ReportSample.*
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "writing the sample report failed:\n${out}")
endif()

file(GLOB logs ${DIR}/*.log)
list(LENGTH logs log_count)
if(log_count EQUAL 0)
  message(FATAL_ERROR "the sample report in ${DIR} has no .log file")
endif()
execute_process(COMMAND ${SCRIPT} ${logs} -d ${DIR}/results.db
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR out MATCHES "Traceback|Error|Exception")
  message(FATAL_ERROR "ompl_benchmark_statistics could not read the logs:\n${out}")
endif()

# runs.csv has a header and one line per run.
file(STRINGS ${DIR}/runs.csv csv_lines)
list(LENGTH csv_lines csv_count)
math(EXPR expected "${csv_count} - 1")
find_program(SQLITE3 sqlite3)
function(query sql result)
  if(SQLITE3)
    execute_process(COMMAND ${SQLITE3} ${DIR}/results.db "${sql}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE value OUTPUT_STRIP_TRAILING_WHITESPACE)
  else()
    execute_process(COMMAND python3 -c
      "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute(sys.argv[2]).fetchone()[0])"
      ${DIR}/results.db "${sql}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE value OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the query '${sql}' failed on ${DIR}/results.db")
  endif()
  set(${result} "${value}" PARENT_SCOPE)
endfunction()
query("select count(*) from runs" count)
if(NOT count EQUAL expected)
  message(FATAL_ERROR "the database has '${count}' runs, runs.csv has ${expected}")
endif()
# Every successful run has its best cost over time in the progress table, no other run.
query("select count(*) from runs where solved = 1" solved)
query("select count(distinct runid) from progress where best_cost is not null" progressed)
if(solved EQUAL 0 OR NOT progressed EQUAL solved)
  message(FATAL_ERROR "the progress table has best costs of '${progressed}' runs, ${solved} solved")
endif()
message(STATUS "ompl_benchmark_statistics read ${log_count} logs, ${count} runs, "
               "${progressed} with progress")
