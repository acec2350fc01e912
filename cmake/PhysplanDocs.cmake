# SPDX-License-Identifier: BSD-3-Clause
# The API reference: the `docs` target runs Doxygen (docs/Doxyfile.in) over every module's
# include/ folder, the headers that are installed, into <build>/docs/api/html/index.html:
#
#   cmake --build --preset release --target docs
#
# When compiler warnings are errors (CI=true, or PHYSPLAN_WARNINGS_AS_ERRORS=ON) so are Doxygen's:
# an undocumented public item or a broken reference fails the target. Without Doxygen the target
# exists and fails, saying how to install it.
# Included at the end of the top-level CMakeLists.txt, once every module has been added.
include_guard(GLOBAL)
find_package(Doxygen QUIET)

get_property(_physplan_doc_dirs GLOBAL PROPERTY PHYSPLAN_INCLUDE_DIRS)
list(REMOVE_DUPLICATES _physplan_doc_dirs)
set(PHYSPLAN_DOCS_OUTPUT "${PROJECT_BINARY_DIR}/docs/api")
set(PHYSPLAN_DOCS_INPUT "\"${PROJECT_SOURCE_DIR}/docs/api.md\" \"${PROJECT_SOURCE_DIR}/docs/namespaces.dox\"")
set(PHYSPLAN_DOCS_INCLUDE_DIRS "")
foreach(dir IN LISTS _physplan_doc_dirs)
  string(APPEND PHYSPLAN_DOCS_INPUT " \"${dir}\"")
  string(APPEND PHYSPLAN_DOCS_INCLUDE_DIRS " \"${dir}\"")
endforeach()
if(PHYSPLAN_WARNINGS_AS_ERRORS)
  set(PHYSPLAN_DOCS_WARN_AS_ERROR FAIL_ON_WARNINGS)
else()
  set(PHYSPLAN_DOCS_WARN_AS_ERROR NO)
endif()
configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PHYSPLAN_DOCS_OUTPUT}/Doxyfile @ONLY)

if(DOXYGEN_FOUND)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${PHYSPLAN_DOCS_OUTPUT}/html
    COMMAND Doxygen::doxygen ${PHYSPLAN_DOCS_OUTPUT}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -E echo "API reference: ${PHYSPLAN_DOCS_OUTPUT}/html/index.html"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Doxygen: the API reference from the public headers"
    VERBATIM)
else()
  message(STATUS "Doxygen not found: the docs target (the API reference) cannot be built; "
                 "bash scripts/install-deps.sh --with-docs installs it")
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo
            "docs: Doxygen was not found when this build was configured. Install it (bash scripts/install-deps.sh --with-docs), then configure again (cmake --preset release)."
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
