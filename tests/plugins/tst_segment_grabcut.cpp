// SPDX-License-Identifier: GPL-3.0-or-later
// segment-grabcut (OpenCV GrabCut seeded from the strokes) through the shared segmenter suite in segment_suite.h
// (SEGMENTER_ID comes from tests/plugins/CMakeLists.txt).
#include "segment_suite.h"

QTEST_GUILESS_MAIN(TestSegmenter)
