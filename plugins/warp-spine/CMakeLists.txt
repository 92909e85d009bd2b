# SPDX-License-Identifier: GPL-3.0-or-later
# warp-spine: the glyph's centre line warped into its subregion and drawn again around it — the
# paper's future work 2 (§6), issue 13.
add_library(warp-spine-geometry STATIC
  skeleton.h
  skeleton.cpp
  spine_warp_plan.h
  spine_warp_plan.cpp)
target_include_directories(warp-spine-geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(warp-spine-geometry PUBLIC Callipack::Core Callipack::Potrace Callipack::OpenCV)
set_target_properties(warp-spine-geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
callipack_set_warnings(warp-spine-geometry)

callipack_add_plugin(warp-spine
  SOURCES
    warp_spine.json
    spine_warper.h
    spine_warper.cpp
  LIBRARIES warp-spine-geometry)
