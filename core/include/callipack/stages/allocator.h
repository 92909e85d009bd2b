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

/// Whether glibc backs this process's heap with transparent huge pages (the tunable
/// glibc.malloc.hugetlb=1 in GLIBC_TUNABLES, read when the process started).
CALLIPACK_CORE_EXPORT bool heapUsesHugePages();

/// Starts this program again, the same arguments and environment, with glibc.malloc.hugetlb=1
/// added to GLIBC_TUNABLES, so that the heap is backed by 2 MB pages (issue 16): a
/// 24-megapixel container's rasters are otherwise faulted in 4 KiB at a time, and in a virtual
/// machine each fault is dear — the elephant scaled to 24 MP packs in 1.18 s instead of 1.45 s,
/// at the same peak (docs/figures.md). glibc reads its tunables only when a process starts, hence
/// the restart; it costs what starting does (about 0.02 s), so the caller asks for it only for
/// large images. Returns (having done nothing) when the heap has them already, when the kernel
/// offers none (transparent_hugepage "never"), off glibc or Linux, or when the exec fails.
CALLIPACK_CORE_EXPORT void restartWithHugePages(char *argv[]);

} // namespace callipack::stages
