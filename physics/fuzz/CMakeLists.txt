# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets of the physics module; only with PHYSPLAN_FUZZ (the `fuzz` preset, clang++).
# physics/fuzz/README.md says how to run them. The corpus is replayed in normal builds by
# tests/physics/test_scene_corpus.cpp.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PHYSPLAN_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
endif()

add_executable(fuzz_scene_loader fuzz_scene_loader.cpp)
target_link_libraries(fuzz_scene_loader PRIVATE physplan::physics)
target_compile_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer,address,undefined)
physplan_set_warnings(fuzz_scene_loader)
