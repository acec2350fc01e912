# SPDX-License-Identifier: BSD-3-Clause
# The Debian package of the installed layout, for lab machines:
#
#   cmake --preset release && cmake --build --preset release
#   (cd build/release && cpack -G DEB)    # physplan_<version>_<arch>.deb
#   sudo dpkg -i build/release/physplan_*.deb   # or: dpkg -x physplan_*.deb <folder>
#
# It holds what `cmake --install` puts under the prefix, with the prefix /usr: bin/physplan-bench,
# physplan-grade and physplan-scene, the headers, the static libraries and the CMake package
# (lib/cmake/physplan, physplan_add_planner_plugin included), and share/physplan/scenes. It
# depends on the Debian packages physplan was built with, in their -dev form: the installed
# CMake package finds them again when a user builds against it. Extracted anywhere (dpkg -x), the
# tree works from where it is: physplan-bench finds its scenes beside its bin/ folder, and the
# CMake package is found with CMAKE_PREFIX_PATH=<folder>/usr. Included at the end of the
# top-level CMakeLists.txt, after PhysplanInstall.cmake.
include_guard(GLOBAL)

set(PHYSPLAN_PACKAGE_CONTACT "physplan <physplan@invalid>"
    CACHE STRING "The Maintainer of the Debian package (cpack -G DEB)")

set(CPACK_PACKAGE_NAME physplan)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${PHYSPLAN_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "physics-based kinodynamic motion planning, for teaching: library, benchmark, scenes")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "physplan's libraries (static) and headers, its CMake package (find_package(physplan)), "
    "physplan-bench (the paper's benchmark; --plugin loads planners and rules of your own), "
    "physplan-grade, physplan-scene, and the paper's scenes in /usr/share/physplan/scenes.")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # physplan_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
string(CONCAT CPACK_DEBIAN_PACKAGE_DEPENDS
    "libeigen3-dev, libode-dev, pkg-config | pkgconf, libfcl-dev, libyaml-cpp-dev, "
    "nlohmann-json3-dev, libfmt-dev, libcli11-dev")
# gzip, not xz: a package built by a test on a loaded machine, in seconds.
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
include(CPack)
