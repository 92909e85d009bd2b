# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (not ctest entries: they measure, they do not pass or fail).
# Run: build/tests/bench_core --benchmark_min_time=0.5
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp bench_main.cpp)
target_link_libraries(bench_core PRIVATE Callipack::Core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE
  CALLIPACK_SAMPLE="${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack"
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_core)
set_target_properties(bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_core style-solid)

# match-shapecontext: plan() and cost() of §3.4 for m = 100, through the built module.
add_executable(bench_match bench_match.cpp bench_main.cpp)
target_link_libraries(bench_match PRIVATE Callipack::Core benchmark::benchmark)
target_compile_definitions(bench_match PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_match)
set_target_properties(bench_match PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_match match-shapecontext)

# subdivide-levelset: one growth (the plugin's growth sources compiled in) and a whole subdivide()
# call through the built module, against container size and letter count.
add_executable(bench_subdivide bench_subdivide.cpp bench_main.cpp
  ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/level_set_growth.cpp
  ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/raster.cpp)
target_include_directories(bench_subdivide PRIVATE ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset)
target_link_libraries(bench_subdivide PRIVATE Callipack::Core Callipack::OpenCV benchmark::benchmark)
target_compile_definitions(bench_subdivide PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_subdivide)
set_target_properties(bench_subdivide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_subdivide subdivide-levelset)

# warp-meanvalue: plan() and warp(shift) of §3.3, a DejaVu Serif 'a' into an ellipse and an L,
# through the built module.
add_executable(bench_warp bench_warp.cpp bench_main.cpp)
target_link_libraries(bench_warp PRIVATE Callipack::Core benchmark::benchmark)
target_compile_definitions(bench_warp PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_warp)
set_target_properties(bench_warp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_warp warp-meanvalue)

# segment-grabcut and segment-lazysnapping: time per photo (§3.1) on the GrabCut database photos
# with sparse scribbles, and one photo scaled to 24 megapixels, through the built modules.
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
add_executable(bench_pack bench_pack.cpp bench_main.cpp)
target_link_libraries(bench_pack PRIVATE Callipack::Core benchmark::benchmark)
target_compile_definitions(bench_pack PRIVATE
  CALLIPACK_SAMPLE="${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack"
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_pack)
set_target_properties(bench_pack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_pack subdivide-levelset warp-meanvalue match-shapecontext style-solid)
