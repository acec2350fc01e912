# SPDX-License-Identifier: BSD-3-Clause
# physplan::bench: the paper's benchmark as a module (headers in include/physplan/bench/), and
# physplan-bench, its program. Installed with the other modules; the scenes (bench/scenes, with
# the clutter and lane families) go to share/physplan/scenes, where an installed physplan-bench finds them
# by name. An executable of one's own links physplan::bench and calls physplan::bench::main
# (main.hpp) after registering its planners. Nothing else in the tree depends on this module.
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

physplan_add_module(bench
  SOURCES
    src/record.cpp src/jobs.cpp src/run_one.cpp src/runner.cpp src/process_pool.cpp
    src/output_files.cpp src/command_line.cpp src/plugin.cpp src/main.cpp
    # the report (report.hpp lists its outputs)
    src/report.cpp src/summary.cpp src/tables.cpp src/format.cpp src/palette.cpp
    src/scene_info.cpp src/summary_markdown.cpp src/runs_csv.cpp src/ompl_log.cpp src/chart.cpp
    src/figures.cpp src/run_figures.cpp src/cost_over_time.cpp src/scaling.cpp
    src/resimulation.cpp src/pictures.cpp src/page.cpp
  PUBLIC_DEPS physplan::physplan nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE_DEPS CLI11::CLI11 ${CMAKE_DL_LIBS})
# The source tree's scenes: the last place a scene's name is looked up (runner.hpp).
target_compile_definitions(physplan_bench PRIVATE
  PHYSPLAN_SCENE_DIR="${PROJECT_SOURCE_DIR}/bench/scenes")
target_compile_definitions(physplan_bench PUBLIC PHYSPLAN_VERSION="${PROJECT_VERSION}")

# physplan-bench loads plugins (--plugin, plugin.hpp) that share its registries: it holds every
# physplan library whole (each one's object files, whether the program uses them or not, where
# linking the static library would keep only those it uses) and exports their symbols
# (ENABLE_EXPORTS), and a plugin (cmake/PhysplanPlugin.cmake) leaves its references to physplan
# for the loader to bind to these.
set(physplan_whole "")
foreach(module core planners physics knowledge metrics bench)
  list(APPEND physplan_whole $<TARGET_OBJECTS:physplan_${module}>)
endforeach()
add_executable(physplan-bench main.cpp ${physplan_whole})
target_link_libraries(physplan-bench PRIVATE physplan::bench)
set_target_properties(physplan-bench PROPERTIES ENABLE_EXPORTS ON)
physplan_set_warnings(physplan-bench)

install(TARGETS physplan-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/bench/scenes/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/physplan/scenes
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.md"
        PATTERN "bad" EXCLUDE)

if(PHYSPLAN_FUZZ)  # the command line's libFuzzer target (the fuzz preset)
  add_subdirectory(fuzz)
endif()
