# SPDX-License-Identifier: BSD-3-Clause
# Tests of the physics module. Scenes are read from the source tree.
physplan_add_test(test_physics
  SOURCES test_scene.cpp test_scene_checks.cpp test_scene_ranges.cpp test_scene_generator.cpp
          test_free_path.cpp test_world.cpp test_push_system.cpp test_degenerate_step.cpp
          test_sleep.cpp test_perturbation.cpp
  LIBS physplan::physics physplan::testing_support)
target_compile_definitions(test_physics PRIVATE
  PHYSPLAN_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../bench/scenes")
find_package(Threads REQUIRED)
target_link_libraries(test_physics PRIVATE Threads::Threads)

# Planners in the push world (RRT on paper_a; every planner under a time limit on a scene with
# long propagation steps, and with the robot starting in the goal): the planners are used here
# only, physics never depends on them.
if(TARGET physplan_planners)
  physplan_add_test(test_physics_rrt SOURCES test_rrt_paper_a.cpp test_deadline.cpp
                    test_start_in_goal.cpp
                    LIBS physplan::physics physplan::planners)
  target_compile_definitions(test_physics_rrt PRIVATE
    PHYSPLAN_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../bench/scenes")
endif()

# The fuzzer's seed corpus (physics/fuzz/corpus), replayed without libFuzzer.
physplan_add_test(test_scene_corpus SOURCES test_scene_corpus.cpp LIBS physplan::physics)
target_compile_definitions(test_scene_corpus PRIVATE
  PHYSPLAN_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../physics/fuzz/corpus")

# The benchmark run that aborted in ODE (RRT, rules on, paper_c): planners and knowledge here only.
if(TARGET physplan_planners AND TARGET physplan_knowledge)
  physplan_add_test(test_physics_rrt_paper_c SOURCES test_rrt_paper_c.cpp
                    LIBS physplan::physics physplan::planners physplan::knowledge)
  target_compile_definitions(test_physics_rrt_paper_c PRIVATE
    PHYSPLAN_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../bench/scenes")
endif()

# SST on paper_a with the rules: its cost against the metrics of the replayed path.
if(TARGET physplan_planners AND TARGET physplan_knowledge AND TARGET physplan_metrics)
  physplan_add_test(test_physics_sst SOURCES test_sst_paper_a.cpp
                    LIBS physplan::physics physplan::planners physplan::knowledge physplan::metrics)
  target_compile_definitions(test_physics_sst PRIVATE
    PHYSPLAN_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../bench/scenes")
endif()
