# SPDX-License-Identifier: BSD-3-Clause
# physplan-scene: load scene files, print a summary or the error, optionally draw them; or
# generate a clutter scene.
add_executable(physplan-scene physplan_scene.cpp)
target_link_libraries(physplan-scene PRIVATE physplan::physics CLI11::CLI11)
physplan_set_warnings(physplan-scene)
install(TARGETS physplan-scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(PHYSPLAN_BUILD_TESTS)
  # physplan_scene.<name>: physplan-scene on `files`, expected to `pass` or `fail`
  # (check_scene_tool.cmake; more -D arguments after the files).
  function(physplan_scene_check name expect files)
    add_test(NAME physplan_scene.${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:physplan-scene> "-DFILES=${files}"
                     -DEXPECT=${expect} ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_tool.cmake)
  endfunction()
  set(_scenes ${CMAKE_CURRENT_SOURCE_DIR}/../scenes)

  # Every malformed scene fails with "<file>:<line>:" in the message; the paper scenes pass.
  file(GLOB _bad_scenes CONFIGURE_DEPENDS ${_scenes}/bad/*.yaml)
  physplan_scene_check(rejects_malformed_scenes fail "${_bad_scenes}")
  physplan_scene_check(accepts_paper_scenes pass
                       "${_scenes}/paper_a.yaml;${_scenes}/paper_b.yaml;${_scenes}/paper_c.yaml"
                       -DSVG_DIR=${CMAKE_CURRENT_BINARY_DIR}/scene_svgs)
  # The generated families (clutter-N, lane-N) load, and each file is what the command on its
  # first line makes.
  file(GLOB _clutter_scenes CONFIGURE_DEPENDS ${_scenes}/clutter/*.yaml ${_scenes}/lane/*.yaml)
  physplan_scene_check(accepts_clutter_scenes pass "${_clutter_scenes}")
  add_test(NAME physplan_scene.clutter_files_are_reproducible
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:physplan-scene>
                   "-DFILES=${_clutter_scenes}" -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/clutter
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_clutter_files.cmake)
endif()
