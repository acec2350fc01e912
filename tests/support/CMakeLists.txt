# SPDX-License-Identifier: BSD-3-Clause
# support: what several test executables set up the same way (header-only, physplan::test_support).
add_library(physplan_test_support INTERFACE)
add_library(physplan::test_support ALIAS physplan_test_support)
target_include_directories(physplan_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(physplan_test_support INTERFACE physplan::core)
