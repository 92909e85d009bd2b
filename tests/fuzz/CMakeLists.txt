# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets for the loaders of untrusted bytes (docs/reliability.md, "Fuzzing").
# A separate small project because the targets need clang (-fsanitize=fuzzer) while the main
# build uses g++: it compiles the few core sources the loaders need straight into each target.
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && ninja -C build-fuzz
#   build-fuzz/fuzz_project -max_total_time=600 tests/fuzz/corpus/project
#   build-fuzz/fuzz_image   -max_total_time=600 tests/fuzz/corpus/image
#   build-fuzz/fuzz_side_files -max_total_time=600 tests/fuzz/corpus/side
#   build-fuzz/fuzz_shape   -max_total_time=600 tests/fuzz/corpus/shape
cmake_minimum_required(VERSION 3.25)
project(CallipackFuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzz targets need clang++ (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Svg)
set(CMAKE_AUTOMOC ON)

get_filename_component(CALLIPACK_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(CORE "${CALLIPACK_ROOT}/core")

set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g)

# The loader sources shared by both targets (no FreeType, no fontconfig, no QtWidgets).
add_library(callipack-fuzz-core OBJECT
  ${CORE}/src/io/project_file.cpp
  ${CORE}/src/io/project_json.cpp
  ${CORE}/src/io/json_reader.cpp
  ${CORE}/src/io/path_text.cpp
  ${CORE}/src/io/image_io.cpp
  ${CORE}/src/io/container_image.cpp
  ${CORE}/src/io/seeds_file.cpp
  ${CORE}/src/model/types.cpp
  ${CORE}/src/model/project.cpp
  ${CORE}/src/model/project_text.cpp
  ${CORE}/src/model/project_images.cpp
  ${CORE}/include/callipack/model/project.h) # Q_OBJECT: moc'd
target_include_directories(callipack-fuzz-core PUBLIC ${CORE}/include ${CORE}/src/io)
# Compiled into the executable, so the export macro must not mean "import".
target_compile_definitions(callipack-fuzz-core PUBLIC CALLIPACK_CORE_BUILDING
  CALLIPACK_VERSION="fuzz" CALLIPACK_PLUGIN_SUBDIR="lib/callipack/plugins")
target_link_libraries(callipack-fuzz-core PUBLIC Qt6::Core Qt6::Gui)
# The library code gets the sanitizers and coverage instrumentation, but not libFuzzer's main.
target_compile_options(callipack-fuzz-core PRIVATE -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
set_target_properties(callipack-fuzz-core PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(target fuzz_project fuzz_image fuzz_side_files fuzz_shape)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE callipack-fuzz-core)
  target_compile_options(${target} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${FUZZ_FLAGS})
endforeach()
# The shape import: Qt SVG's renderer and potrace besides the loaders.
find_library(POTRACE_LIBRARY NAMES potrace REQUIRED)
find_path(POTRACE_INCLUDE_DIR potracelib.h REQUIRED)
target_sources(fuzz_shape PRIVATE ${CORE}/src/io/shape_import.cpp ${CORE}/src/geometry/trace.cpp)
target_include_directories(fuzz_shape PRIVATE ${POTRACE_INCLUDE_DIR})
target_link_libraries(fuzz_shape PRIVATE Qt6::Svg ${POTRACE_LIBRARY})
