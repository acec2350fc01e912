# SPDX-License-Identifier: BSD-3-Clause
# support: what several test executables share (header only, physplan::testing_support).
add_library(physplan_testing_support INTERFACE)
add_library(physplan::testing_support ALIAS physplan_testing_support)
target_include_directories(physplan_testing_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(physplan_testing_support INTERFACE physplan::core)
