# SPDX-License-Identifier: GPL-3.0-or-later
# Is every translatable string of the sources in the .ts files, translated? Runs lupdate (as the
# update_translations target does) into a scratch copy of each .ts and fails when lupdate finds
# new strings, drops vanished ones, or leaves any message unfinished. The .ts files are not touched.
# Run as: cmake -DCONFIG=<build>/translations/catalogue_check.cmake -DWORK_DIR=… -P check_catalogue.cmake
include("${CONFIG}")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(json_sources "")
foreach(f IN LISTS SOURCES)
  if(EXISTS "${f}")
    list(APPEND json_sources "\"${f}\"")
  endif()
endforeach()
set(json_includes "")
foreach(d IN LISTS INCLUDE_DIRECTORIES)
  list(APPEND json_includes "\"${d}\"")
endforeach()
list(JOIN json_sources ", " json_sources)
list(JOIN json_includes ", " json_includes)

set(failures "")
foreach(ts IN LISTS TS_FILES)
  get_filename_component(name "${ts}" NAME)
  set(copy "${WORK_DIR}/${name}")
  file(COPY_FILE "${ts}" "${copy}")
  file(WRITE "${WORK_DIR}/project.json"
    "{ \"projectFile\": \"${CMAKE_CURRENT_LIST_FILE}\", \"includePaths\": [ ${json_includes} ],"
    " \"sources\": [ ${json_sources} ], \"translations\": [ \"${copy}\" ] }\n")
  execute_process(COMMAND "${LUPDATE}" -project "${WORK_DIR}/project.json" -no-obsolete
                          -locations none
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lupdate failed (${rc}):\n${out}\n${err}")
  endif()
  string(REGEX MATCH "\\(([0-9]+) new and" new_match "${out}")
  set(new "${CMAKE_MATCH_1}")
  string(REGEX MATCH "Removed ([0-9]+) obsolete" removed_match "${out}")
  set(removed "${CMAKE_MATCH_1}")
  file(READ "${copy}" content)
  string(REGEX MATCHALL "type=\"unfinished\"" unfinished "${content}")
  list(LENGTH unfinished unfinished)
  if(new STREQUAL "")
    list(APPEND failures "${name}: cannot read lupdate's summary:\n${out}")
  elseif(NOT new EQUAL 0 OR NOT removed STREQUAL "" OR NOT unfinished EQUAL 0)
    if(removed STREQUAL "")
      set(removed 0)
    endif()
    list(APPEND failures "${name}: ${new} new, ${removed} vanished and ${unfinished} unfinished messages")
  endif()
endforeach()
if(failures)
  list(JOIN failures "\n  " failures)
  message(FATAL_ERROR "The translations are not up to date with the sources:\n  ${failures}\n"
    "Refresh them with `cmake --build <build> --target update_translations`, translate the "
    "unfinished messages (translations/README.md) and rebuild.")
endif()
message(STATUS "every translatable string is in the catalogues, translated")
file(REMOVE_RECURSE "${WORK_DIR}")
