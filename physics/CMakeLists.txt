# SPDX-License-Identifier: BSD-3-Clause
# physics: the ODE push world, FCL contacts, scene files (physplan::physics).
# Depends on lib (physplan_core), ODE, FCL, yaml-cpp and Eigen; never on planners.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

physplan_add_module(physics SOURCES
  src/scene.cpp
  src/scene_reader.cpp
  src/scene_fields.cpp
  src/scene_checks.cpp
  src/scene_geometry.cpp
  src/scene_generator.cpp
  src/free_path.cpp
  src/scene_svg.cpp
  src/contacts.cpp
  src/world.cpp
  src/push_system.cpp
  src/perturbation.cpp
  PUBLIC_DEPS physplan_core Eigen3::Eigen PkgConfig::ODE
  PRIVATE_DEPS fcl yaml-cpp
)
if(PHYSPLAN_FUZZ)  # libFuzzer targets (the fuzz preset)
  add_subdirectory(fuzz)
endif()
