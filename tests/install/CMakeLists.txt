# SPDX-License-Identifier: BSD-3-Clause
# install.consumer_builds_against_installed_package: installs this build tree into a scratch
# prefix, then builds and runs tests/install/consumer, an outside project that only knows
# find_package(physplan). Catches headers left out of the install, a broken export set and
# dependencies that physplanConfig.cmake forgets to find.
add_test(NAME install.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND}
          -DPHYSPLAN_BINARY_DIR=${PROJECT_BINARY_DIR}
          -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
          -DCONFIG=$<CONFIG>
          "-DGENERATOR=${CMAKE_GENERATOR}"
          "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES
  LABELS install
  TIMEOUT 300)
