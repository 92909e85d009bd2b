# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (not ctest entries: they measure, they do not pass or fail).
# Run: build/tests/bench_core --benchmark_min_time=0.5
find_package(benchmark REQUIRED)

# callipack_add_benchmark(<name> SOURCES <files…> [LIBRARIES <libs…>] [PLUGINS <plugin targets…>])
# One benchmark program in <build>/tests with the shared main() (bench_main.cpp), the paths of the
# bundled sample, the test data and the built plugins, and the plugins it loads built first.
function(callipack_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;PLUGINS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} bench_main.cpp)
  target_link_libraries(${name} PRIVATE Callipack::Core benchmark::benchmark ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    CALLIPACK_SAMPLE="${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack"
    CALLIPACK_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
  callipack_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(ARG_PLUGINS)
    add_dependencies(${name} ${ARG_PLUGINS})
  endif()
endfunction()

# Project files, glyph outlines, drawing and SVG export of the bundled sample.
callipack_add_benchmark(bench_core SOURCES bench_core.cpp PLUGINS style-solid)

# match-shapecontext: plan() and cost() of §3.4 for m = 100, through the built module, and the
# reference issue 16 names: OpenCV's ShapeContextDistanceExtractor on two 100-point contours
# (libopencv-shape-dev, packaging/debian-packages.txt).
find_library(CALLIPACK_OPENCV_SHAPE opencv_shape REQUIRED)
callipack_add_benchmark(bench_match SOURCES bench_match.cpp
  LIBRARIES Callipack::OpenCV ${CALLIPACK_OPENCV_SHAPE}
  PLUGINS match-shapecontext)

# subdivide-levelset: one growth (the plugin's growth sources compiled in) and a whole subdivide()
# call through the built module, against container size and letter count.
callipack_add_benchmark(bench_subdivide
  SOURCES bench_subdivide.cpp
    ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/level_set_growth.cpp
    ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/level_set_seeding.cpp
    ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/raster.cpp
  LIBRARIES Callipack::OpenCV
  PLUGINS subdivide-levelset)
target_include_directories(bench_subdivide PRIVATE ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset)

# warp-meanvalue: plan() and warp(shift) of §3.3, a DejaVu Serif 'a' into an ellipse and an L,
# through the built module.
callipack_add_benchmark(bench_warp SOURCES bench_warp.cpp PLUGINS warp-meanvalue)

# segment-grabcut and segment-lazysnapping: time per photo (§3.1) on the GrabCut database photos
# with sparse scribbles, and one photo scaled to 24 megapixels, through the built modules.
# (Its own main() registers one benchmark per photo.)
add_executable(bench_segment bench_segment.cpp)
target_link_libraries(bench_segment PRIVATE Callipack::Core benchmark::benchmark)
target_compile_definitions(bench_segment PRIVATE
  CALLIPACK_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_segment)
set_target_properties(bench_segment PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_segment segment-grabcut segment-lazysnapping)

# The packing pipeline per stage on the bundled sample: subdivision, warp & match of all letters,
# re-matching one letter after a hand edit, drawing and SVG export.
callipack_add_benchmark(bench_pack SOURCES bench_pack.cpp
  PLUGINS subdivide-levelset warp-meanvalue match-shapecontext style-solid)
