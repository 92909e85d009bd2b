# SPDX-License-Identifier: GPL-3.0-or-later
# segment-grabcut: §3.1 container extraction with OpenCV's grabCut seeded from the strokes; shares
# the input checks and band refinement with segment-lazysnapping (plugins/common/segmentation,
# the segment-common library).
callipack_add_plugin(segment-grabcut
  SOURCES
    segment_grabcut.json
    grabcut_segmenter.h
    grabcut_segmenter.cpp
  LIBRARIES segment-common Callipack::OpenCV)
