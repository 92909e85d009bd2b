# SPDX-License-Identifier: GPL-3.0-or-later
# segment-lazysnapping: §3.1 container extraction with Lazy Snapping (Li, Sun, Tang & Shum 2004):
# watershed regions, K-means colour likelihoods, a region graph cut with Boost.Graph's
# boykov_kolmogorov_max_flow and a pixel graph cut in a band along the boundary.
#
# segment-common: what both segmenters share (input checks, min cut, band refinement); a static
# library linked into this plugin and into segment-grabcut.
find_package(Boost 1.74 REQUIRED)
add_library(segment-common STATIC segmentation_common.h segmentation_common.cpp)
target_include_directories(segment-common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(segment-common PUBLIC Callipack::Core Callipack::OpenCV Boost::headers)
set_target_properties(segment-common PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(COMMAND callipack_set_warnings)
  callipack_set_warnings(segment-common)
endif()

callipack_add_plugin(segment-lazysnapping
  SOURCES
    segment_lazysnapping.json
    lazy_snapping_segmenter.h
    lazy_snapping_segmenter.cpp
  LIBRARIES segment-common Callipack::OpenCV)
