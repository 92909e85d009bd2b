// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/allocator.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace callipack::stages {

namespace {
constexpr int kMmapThreshold = 64 * 1024 * 1024;
constexpr int kTrimThreshold = 128 * 1024 * 1024;
} // namespace

bool keepLargeBuffersInTheHeap()
{
#if defined(__GLIBC__)
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && (std::strstr(tunables, "glibc.malloc.mmap_threshold") || std::strstr(tunables, "glibc.malloc.trim_threshold")))
        return false;
    const bool mmap = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
    const bool trim = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
    return mmap && trim;
#else
    return false;
#endif
}

} // namespace callipack::stages
