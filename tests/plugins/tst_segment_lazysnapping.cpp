// SPDX-License-Identifier: GPL-3.0-or-later
// segment-lazysnapping (Lazy Snapping (watershed regions, K-means, Boost.Graph min cut)) through the shared segmenter suite in segment_suite.h
// (SEGMENTER_ID comes from tests/plugins/CMakeLists.txt).
#include "segment_suite.h"

QTEST_GUILESS_MAIN(TestSegmenter)
