# SPDX-License-Identifier: GPL-3.0-or-later
# callipack_add_test(<name> SOURCES <files…> [LIBRARIES <libs…>] [PLUGINS <plugin targets…>]
#                    [LABELS …] [ENVIRONMENT …] [TIMEOUT s])
# One Qt Test executable in <build>/tests registered with ctest (widget tests offscreen), linked with tests/support
# (<support/…> headers: shared helpers). PLUGINS: the plugins it loads are
# built first, CALLIPACK_BUILT_PLUGIN_DIR names the folder they are built into, and each one's
# metadata file is CALLIPACK_<ID>_JSON (style-solid: CALLIPACK_STYLE_SOLID_JSON).
function(callipack_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBRARIES;PLUGINS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test Callipack::Core callipack-test-support ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    CALLIPACK_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
    CALLIPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CALLIPACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ARG_PLUGINS)
    add_dependencies(${name} ${ARG_PLUGINS})
    target_compile_definitions(${name} PRIVATE
      CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
    foreach(plugin IN LISTS ARG_PLUGINS)
      string(REPLACE "-" "_" file "${plugin}")
      set(json "${PROJECT_SOURCE_DIR}/plugins/${plugin}/${file}.json")
      if(EXISTS "${json}")
        string(TOUPPER "${file}" macro)
        target_compile_definitions(${name} PRIVATE CALLIPACK_${macro}_JSON="${json}")
      endif()
    endforeach()
  endif()
  callipack_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CALLIPACK_PLUGIN_PATH=;${ARG_ENVIRONMENT}"
    LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(support)
add_subdirectory(fixtures)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
add_subdirectory(packaging)
if(CALLIPACK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# libFuzzer smoke run (tests/fuzz): a separate clang++ build cached in tests/fuzz-build.
add_test(NAME fuzz_smoke COMMAND ${CMAKE_COMMAND}
  -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/fuzz
  -DBINARY_DIR=${PROJECT_BINARY_DIR}/tests/fuzz-build
  -DGENERATOR=${CMAKE_GENERATOR}
  -DQt6_DIR=${Qt6_DIR}
  -P ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_smoke.cmake)
set_tests_properties(fuzz_smoke PROPERTIES
  TIMEOUT 300
  SKIP_REGULAR_EXPRESSION "CALLIPACK_FUZZ_SKIP"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=detect_leaks=1"
  LABELS "fuzz")
