# SPDX-License-Identifier: GPL-3.0-or-later
# ctest "fuzz_smoke": builds the libFuzzer targets of tests/fuzz with clang++ in a cached build
# folder and runs each briefly over its seed corpus. Prints CALLIPACK_FUZZ_SKIP (ctest's
# SKIP_REGULAR_EXPRESSION) when clang++ is absent.
#   cmake -DSOURCE_DIR=<repo>/tests/fuzz -DBINARY_DIR=<build>/tests/fuzz-build [-DGENERATOR=Ninja]
#         [-DQt6_DIR=…] [-DRUNS=2000] [-DMAX_TIME=20] -P fuzz_smoke.cmake
foreach(var SOURCE_DIR BINARY_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "fuzz_smoke.cmake needs -D${var}=…")
  endif()
endforeach()
if(NOT RUNS)
  set(RUNS 2000)
endif()
if(NOT MAX_TIME)
  set(MAX_TIME 20)
endif()

find_program(CLANGXX NAMES clang++ clang++-14)
if(NOT CLANGXX)
  message(STATUS "CALLIPACK_FUZZ_SKIP: clang++ not found; install clang (packaging/debian-packages.txt)")
  return()
endif()

# Configure once per build tree; later runs only rebuild what changed.
if(NOT EXISTS "${BINARY_DIR}/CMakeCache.txt")
  set(args -S "${SOURCE_DIR}" -B "${BINARY_DIR}" "-DCMAKE_CXX_COMPILER=${CLANGXX}")
  if(GENERATOR)
    list(APPEND args -G "${GENERATOR}")
  endif()
  if(Qt6_DIR)
    list(APPEND args "-DQt6_DIR=${Qt6_DIR}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" ${args} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(REMOVE "${BINARY_DIR}/CMakeCache.txt")
    message(FATAL_ERROR "configuring the fuzz targets failed (${rc})")
  endif()
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the fuzz targets failed (${rc})")
endif()

foreach(pair "fuzz_project;project" "fuzz_image;image" "fuzz_side_files;side" "fuzz_shape;shape")
  list(GET pair 0 target)
  list(GET pair 1 corpus)
  # New inputs go to a scratch folder, emptied each run, so the seed corpus stays untouched.
  set(scratch "${BINARY_DIR}/scratch-${corpus}")
  file(REMOVE_RECURSE "${scratch}")
  file(MAKE_DIRECTORY "${scratch}")
  message(STATUS "${target}: ${RUNS} runs (at most ${MAX_TIME} s) over corpus/${corpus}")
  execute_process(
    COMMAND "${BINARY_DIR}/${target}" "-runs=${RUNS}" "-max_total_time=${MAX_TIME}"
      -timeout=10 -rss_limit_mb=2048 "-artifact_prefix=${BINARY_DIR}/${target}-"
      "${scratch}" "${SOURCE_DIR}/corpus/${corpus}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message("${out}")
    message(FATAL_ERROR "${target} found a problem (exit ${rc}); the input is saved as ${BINARY_DIR}/${target}-*")
  endif()
  string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${out}")
  message(STATUS "${target}: ${done}s, no finding")
endforeach()
