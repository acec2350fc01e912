# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets of the physics module; only with PHYSPLAN_FUZZ (the `fuzz` preset, clang++).
# physics/fuzz/README.md says how to run them. The corpus is replayed in normal builds by
# tests/physics/test_scene_corpus.cpp.
physplan_add_fuzzer(fuzz_scene_loader SOURCE fuzz_scene_loader.cpp LIBS physplan::physics)
