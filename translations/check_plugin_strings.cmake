# SPDX-License-Identifier: GPL-3.0-or-later
# ctest plugin_metadata_strings_current: translations/plugin_metadata_strings.cpp must be what
# plugin_metadata_strings.cmake makes from the plugins' JSON now (a changed label is caught).
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P translations/check_plugin_strings.cmake
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${SOURCE_DIR} -DOUT=${WORK_DIR}/plugin_metadata_strings.cpp
                        -P "${SOURCE_DIR}/translations/plugin_metadata_strings.cmake"
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "generating the plugin metadata strings failed (${status})")
endif()
file(READ "${WORK_DIR}/plugin_metadata_strings.cpp" fresh)
file(READ "${SOURCE_DIR}/translations/plugin_metadata_strings.cpp" checked_in)
if(NOT fresh STREQUAL checked_in)
  message(FATAL_ERROR "translations/plugin_metadata_strings.cpp is out of date with plugins/*/*.json: run\n"
                      "  cmake -DSOURCE_DIR=. -DOUT=translations/plugin_metadata_strings.cpp -P translations/plugin_metadata_strings.cmake\n"
                      "then update_translations (translations/README.md)")
endif()
message(STATUS "plugin metadata strings are current")
