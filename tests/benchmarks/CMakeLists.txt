# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (not ctest entries: they measure, they do not pass or fail).
# Run: build/tests/bench_core --benchmark_min_time=0.5
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE Callipack::Core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE
  CALLIPACK_SAMPLE="${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack"
  CALLIPACK_BUILT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
callipack_set_warnings(bench_core)
set_target_properties(bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(bench_core style-solid)
