// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <callipack/core_export.h>

namespace callipack::stages {

/// Keeps the stages' large rasters in the heap between uses (issue 16). glibc serves an
/// allocation above its mmap threshold (128 KiB at first, adjusted up to 32 MiB) from fresh pages
/// and returns them when it is freed, so every mask, label image and distance field of a
/// 24-megapixel container is faulted in again each time one is made: 0.2 s of the 1.8 s a pack
/// of one took. With the threshold at 64 MiB and the heap trimmed only past 128 MiB free, freed
/// rasters are reused: the same pack takes 0.87 of the time and peaks lower (246 against
/// 269 MiB), small containers do not move (docs/figures.md). Call once, first thing in main();
/// a malloc setting given in GLIBC_TUNABLES is left as given; nothing happens without glibc.
/// Returns whether it changed anything.
CALLIPACK_CORE_EXPORT bool keepLargeBuffersInTheHeap();

} // namespace callipack::stages
