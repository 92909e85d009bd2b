# SPDX-License-Identifier: GPL-3.0-or-later
# segment-common: what both segmenters (segment-lazysnapping, segment-grabcut) share — the input
# checks, the min cut, the band refinement along the boundary; a static library linked into both.
# Not a plugin: it lives here, beside the plugins, so neither plugin's folder holds the other's
# dependency (issue 17).
find_package(Boost 1.74 REQUIRED)
add_library(segment-common STATIC segmentation_common.h segmentation_common.cpp)
target_include_directories(segment-common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(segment-common PUBLIC Callipack::Core Callipack::OpenCV Boost::headers)
set_target_properties(segment-common PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(COMMAND callipack_set_warnings)
  callipack_set_warnings(segment-common)
endif()
