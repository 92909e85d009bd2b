# SPDX-License-Identifier: GPL-3.0-or-later
# callipack_add_test(<name> SOURCES <files…> [LIBRARIES <libs…>] [LABELS <labels…>])
# One Qt Test executable per tst_<unit>.cpp, registered with ctest. Widget tests run offscreen.
function(callipack_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test Callipack::Core ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    CALLIPACK_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
    CALLIPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CALLIPACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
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
