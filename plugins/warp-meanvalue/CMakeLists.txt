# SPDX-License-Identifier: GPL-3.0-or-later
# warp-meanvalue: §3.3 of the paper — the glyph's convex hull and the region sampled evenly, a
# cyclic shift as the correspondence, Greene's convex partition of the region carried onto the
# hull, Hormann–Floater mean value coordinates per piece.
find_package(CGAL REQUIRED)

# The geometry, in a static library so that tests/plugins/tst_warp_meanvalue can check the
# sampling, the partition and the mean value coordinates directly; CGAL is used by one TU only
# (convex_partition.cpp), which keeps compile times down.
add_library(warp-meanvalue-geometry STATIC
  warp_geometry.h
  warp_geometry.cpp
  fitted_correspondence.h
  fitted_correspondence.cpp
  convex_partition.h
  convex_partition.cpp
  mean_value_warp_plan.h
  mean_value_warp_plan.cpp
  mean_value_warp_plan_warp.cpp
  mean_value_warp_plan_fitted.cpp
  mean_value_kernel.h
  mean_value_kernel.cpp
  plan_indices.h)
target_include_directories(warp-meanvalue-geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(warp-meanvalue-geometry PUBLIC Callipack::Core PRIVATE CGAL::CGAL plugin-cpu-clones)
set_target_properties(warp-meanvalue-geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The mean value sums are `omp simd` reductions (vectorised; no OpenMP runtime is used), and
# sqrt without errno vectorises too; nothing here reads errno.
target_compile_options(warp-meanvalue-geometry PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fopenmp-simd>)
# CGAL's -frounding-math (its interval arithmetic needs it) makes GCC treat sqrt as reading the
# rounding mode, and the default -ftrapping-math keeps it from if-converting selects of doubles:
# either stops the mean value kernel's loops from vectorising. The kernel uses no CGAL, and
# neither flag changes a computed value (rounding is always to nearest here).
set_source_files_properties(mean_value_kernel.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-rounding-math;-fno-trapping-math>")
callipack_set_warnings(warp-meanvalue-geometry)

callipack_add_plugin(warp-meanvalue
  SOURCES
    warp_meanvalue.json
    mean_value_warper.h
    mean_value_warper.cpp
  LIBRARIES warp-meanvalue-geometry)
