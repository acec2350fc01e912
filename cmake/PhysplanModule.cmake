# SPDX-License-Identifier: BSD-3-Clause
# physplan_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library per module folder: target physplan_<name>, alias physplan::<name>, public headers
# in <folder>/include, installed and exported as physplan::<name> (see PhysplanInstall.cmake).
function(physplan_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(physplan_${name} ${ARG_SOURCES})
  add_library(physplan::${name} ALIAS physplan_${name})
  set_target_properties(physplan_${name} PROPERTIES EXPORT_NAME ${name}
                                                    POSITION_INDEPENDENT_CODE ON)
  target_include_directories(physplan_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(physplan_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_features(physplan_${name} PUBLIC cxx_std_20)
  physplan_set_warnings(physplan_${name})
  set_property(GLOBAL APPEND PROPERTY PHYSPLAN_MODULES ${name})
  set_property(GLOBAL APPEND PROPERTY PHYSPLAN_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

# physplan_add_fuzzer(<name> SOURCE <file> LIBS ...): a libFuzzer target (PHYSPLAN_FUZZ, the fuzz
# preset), instrumented with libFuzzer, ASan and UBSan. Needs clang++.
function(physplan_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SOURCE" "LIBS" ${ARGN})
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PHYSPLAN_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
  endif()
  add_executable(${name} ${ARG_SOURCE})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  physplan_set_warnings(${name})
endfunction()
