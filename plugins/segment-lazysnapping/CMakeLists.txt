# SPDX-License-Identifier: GPL-3.0-or-later
# segment-lazysnapping: §3.1 container extraction with Lazy Snapping (Li, Sun, Tang & Shum 2004):
# watershed regions, K-means colour likelihoods, a region graph cut with Boost.Graph's
# boykov_kolmogorov_max_flow and a pixel graph cut in a band along the boundary.
# The shared code is plugins/common/segmentation (segment-common).

callipack_add_plugin(segment-lazysnapping
  SOURCES
    segment_lazysnapping.json
    lazy_snapping_segmenter.h
    lazy_snapping_segmenter.cpp
  LIBRARIES segment-common Callipack::OpenCV)
