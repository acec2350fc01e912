# SPDX-License-Identifier: BSD-3-Clause
# Installs physplan as a CMake package, so that another project can write
#
#   find_package(physplan REQUIRED)
#   target_link_libraries(app PRIVATE physplan::physplan)
#
# What is installed: every library registered by physplan_add_module (physplan::core, ...) and the
# umbrella target physplan::physplan, in one export set `physplanTargets`; the headers of every
# module's include/ folder; and physplanConfig.cmake + physplanConfigVersion.cmake.
#
# The external packages a module links to (ODE, FCL, yaml-cpp, Eigen3, ...) must be found again by
# whoever uses the installed package. They are read here off each module's link interface (for a
# static library that includes its private dependencies, which CMake exports as $<LINK_ONLY:...>),
# and written into physplanConfig.cmake module by module. So adding a dependency to a module needs
# no change here; a dependency this file cannot place gets a warning at configure time.
# Included at the end of the top-level CMakeLists.txt, once every module has been added.
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)

set(PHYSPLAN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/physplan"
    CACHE STRING "Where physplanConfig.cmake is installed, relative to the prefix")

get_property(_physplan_modules GLOBAL PROPERTY PHYSPLAN_MODULES)
get_property(_physplan_include_dirs GLOBAL PROPERTY PHYSPLAN_INCLUDE_DIRS)
list(REMOVE_DUPLICATES _physplan_modules)
list(REMOVE_DUPLICATES _physplan_include_dirs)

# ---------------------------------------------------------------------------
# _physplan_dependency_spec(<link item> <out>): how the installed config finds the package that
# provides one link item, as "<kind>|<name>[|<arguments>]", or "" when nothing needs finding:
#   package|fcl                 find_package(fcl)             (a package config or CMake's own module)
#   module|ODE                  find_package(ODE) with our installed FindODE.cmake
#   pkgconfig|ODE|ode>=0.16     pkg_check_modules(ODE IMPORTED_TARGET ode>=0.16) -> PkgConfig::ODE
# Find modules shipped by the project (cmake/Find<X>.cmake, <module>/cmake/Find<X>.cmake) are
# installed beside the config and listed in _physplan_find_modules.
function(_physplan_dependency_spec item out)
  set(spec "")
  if(item MATCHES "^\\$<LINK_ONLY:(.+)>$")
    set(item "${CMAKE_MATCH_1}")
  endif()
  if(item MATCHES "^\\$<" OR item MATCHES "^-" OR IS_ABSOLUTE "${item}"
     OR item MATCHES "^physplan(_.*)?$" OR item MATCHES "^physplan::")
    # Generator expressions (BUILD_INTERFACE parts are not exported), linker flags, paths and our
    # own targets need no lookup.
  elseif(item MATCHES "^PkgConfig::(.+)$")
    set(prefix "${CMAKE_MATCH_1}")
    set(arguments "${__pkg_config_arguments_${prefix}}")  # FindPkgConfig caches what it was asked
    list(REMOVE_ITEM arguments REQUIRED QUIET IMPORTED_TARGET GLOBAL NO_CMAKE_PATH
                               NO_CMAKE_ENVIRONMENT_PATH)
    if(NOT arguments)
      message(WARNING "physplan install: cannot tell which pkg-config modules made ${item}; "
                      "the installed physplanConfig.cmake will not find it")
    else()
      list(JOIN arguments "," arguments)
      set(spec "pkgconfig|${prefix}|${arguments}")
    endif()
  else()
    if(item MATCHES "^([^:]+)::")
      set(package "${CMAKE_MATCH_1}")  # Eigen3::Eigen -> Eigen3, yaml-cpp::yaml-cpp -> yaml-cpp
    else()
      set(package "${item}")           # fcl, yaml-cpp (0.7), ccd: config packages without namespace
    endif()
    set(project_module "")
    foreach(dir IN LISTS _physplan_find_module_dirs)
      if(EXISTS "${dir}/Find${package}.cmake")
        set(project_module "${dir}/Find${package}.cmake")
        break()
      endif()
    endforeach()
    if(project_module)
      set(spec "module|${package}")
      set_property(GLOBAL APPEND PROPERTY _PHYSPLAN_FIND_MODULES "${project_module}")
    elseif(DEFINED CACHE{${package}_DIR} OR EXISTS "${CMAKE_ROOT}/Modules/Find${package}.cmake")
      set(spec "package|${package}")
    elseif(item MATCHES "::")
      message(WARNING "physplan install: ${item} looks like an imported target but no package "
                      "${package} was found with find_package; physplanConfig.cmake will try "
                      "find_package(${package})")
      set(spec "package|${package}")
    endif()
    # Anything else is a plain system library (m, dl, pthread) that the linker finds by itself.
  endif()
  set(${out} "${spec}" PARENT_SCOPE)
endfunction()

# Folders where the project keeps find modules of its own.
set(_physplan_find_module_dirs "${PROJECT_SOURCE_DIR}/cmake")
foreach(dir IN LISTS _physplan_include_dirs)
  get_filename_component(module_dir "${dir}" DIRECTORY)
  list(APPEND _physplan_find_module_dirs "${module_dir}/cmake")
endforeach()

# ---------------------------------------------------------------------------
# Targets, and what each module needs from outside.
set(_physplan_targets "")
set(PHYSPLAN_CONFIG_MODULE_DEPENDENCIES "")
foreach(module IN LISTS _physplan_modules)
  set(target physplan_${module})
  list(APPEND _physplan_targets ${target})
  if(PHYSPLAN_SANITIZE)
    # The installed libraries are instrumented, so whatever links them needs the sanitizer
    # runtimes too. (The build tree gets them from add_link_options in the top-level file.)
    target_link_options(${target} INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  endif()
  get_target_property(link_items ${target} INTERFACE_LINK_LIBRARIES)
  set(specs "")
  foreach(item IN LISTS link_items)
    if(item)
      _physplan_dependency_spec("${item}" spec)
      if(spec)
        list(APPEND specs "${spec}")
      endif()
    endif()
  endforeach()
  list(REMOVE_DUPLICATES specs)
  string(APPEND PHYSPLAN_CONFIG_MODULE_DEPENDENCIES
         "set(_physplan_${module}_dependencies \"${specs}\")\n")
endforeach()
string(STRIP "${PHYSPLAN_CONFIG_MODULE_DEPENDENCIES}" PHYSPLAN_CONFIG_MODULE_DEPENDENCIES)
set(PHYSPLAN_CONFIG_MODULES "${_physplan_modules}")

install(TARGETS ${_physplan_targets} physplan
  EXPORT physplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every module's include/ holds include/physplan/..., so they all merge into <prefix>/include.
foreach(dir IN LISTS _physplan_include_dirs)
  if(IS_DIRECTORY "${dir}")
    install(DIRECTORY "${dir}/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
            FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h" PATTERN "*.inl")
  endif()
endforeach()

install(EXPORT physplanTargets
  NAMESPACE physplan::
  FILE physplanTargets.cmake
  DESTINATION ${PHYSPLAN_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/physplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/physplanConfig.cmake
  INSTALL_DESTINATION ${PHYSPLAN_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so 0.1 only promises 0.1.*.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/physplanConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)

get_property(_physplan_find_modules GLOBAL PROPERTY _PHYSPLAN_FIND_MODULES)
list(REMOVE_DUPLICATES _physplan_find_modules)
install(FILES
  ${PROJECT_BINARY_DIR}/physplanConfig.cmake
  ${PROJECT_BINARY_DIR}/physplanConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/PhysplanPlugin.cmake
  ${_physplan_find_modules}
  DESTINATION ${PHYSPLAN_INSTALL_CMAKEDIR})

list(LENGTH _physplan_modules _physplan_module_count)
message(STATUS "physplan install: ${_physplan_module_count} modules (${_physplan_modules}) "
               "-> ${CMAKE_INSTALL_PREFIX}")
