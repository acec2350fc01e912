# SPDX-License-Identifier: BSD-3-Clause
# cmake -DPHYSPLAN_BINARY_DIR=... -DPLUGIN_SOURCE_DIR=... -DWORK_DIR=... -DCPACK=cpack -DDPKG=dpkg
#       [-DCONFIG=Release] [-DGENERATOR=Ninja] [-DCXX_COMPILER=g++] [-DCXX_FLAGS=...]
#       -P run_package.cmake
#
# 1. cpack -G DEB in the build tree: the Debian package of the installed layout
# 2. dpkg -x it into WORK_DIR/root (as a teacher would dpkg -i it, without touching the system)
# 3. run the extracted physplan-bench from another folder on paper_a, found by name beside it
# 4. build tests/install/plugin against WORK_DIR/root/usr and run it in that physplan-bench
# Each step that fails stops the script with FATAL_ERROR, its command and its output.
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/out_of_tree.cmake)
out_of_tree_prepare("package test" PLUGIN_SOURCE_DIR CPACK DPKG)

# Step 1: the package, built from the build tree's install rules.
out_of_tree_step("cpack -G DEB" ${CPACK} -G DEB -C ${CONFIG} -B "${WORK_DIR}/package"
                 --config "${PHYSPLAN_BINARY_DIR}/CPackConfig.cmake")
file(GLOB deb "${WORK_DIR}/package/physplan_*.deb")
list(LENGTH deb count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "package test: cpack ran, but ${WORK_DIR}/package holds ${count} "
                      "physplan_*.deb files, expected 1\n${step_output}")
endif()

# Step 2: extracted into a scratch folder; the package's prefix is /usr.
out_of_tree_step("dpkg -x ${deb}" ${DPKG} -x "${deb}" "${WORK_DIR}/root")
set(prefix "${WORK_DIR}/root/usr")
foreach(file bin/physplan-bench bin/physplan-grade bin/physplan-scene
             include/physplan/bench/main.hpp lib/cmake/physplan/physplanConfig.cmake
             lib/cmake/physplan/PhysplanPlugin.cmake share/physplan/scenes/paper_a.yaml)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "package test: the package has no usr/${file}")
  endif()
endforeach()

# Step 3: its physplan-bench, from a folder that is neither the build nor the source tree.
set(elsewhere "${WORK_DIR}/elsewhere")
out_of_tree_run_bench("${elsewhere}")

# Step 4: a plugin built against the extracted tree, in its physplan-bench.
out_of_tree_plugin("${prefix}/bin/physplan-bench" "${PLUGIN_SOURCE_DIR}" "${elsewhere}")
