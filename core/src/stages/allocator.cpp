// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/allocator.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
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

bool heapUsesHugePages()
{
#if defined(__GLIBC__)
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    if (!tunables)
        return false;
    const char *at = std::strstr(tunables, "glibc.malloc.hugetlb=");
    return at && at[std::strlen("glibc.malloc.hugetlb=")] != '0';
#else
    return false;
#endif
}

void restartWithHugePages(char *argv[])
{
#if defined(__GLIBC__) && defined(__linux__)
    const char *given = std::getenv("GLIBC_TUNABLES");
    if (!argv || !argv[0] || (given && std::strstr(given, "glibc.malloc.hugetlb")))
        return; // set already (by us, before this restart, or by the user)
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    if (!std::getline(mode, line) || line.find("[never]") != std::string::npos)
        return;
    const bool hadTunables = given != nullptr;
    const std::string tunables = given ? given : ""; // setenv below may free what getenv gave
    const std::string value = (tunables.empty() ? std::string() : tunables + ":") + "glibc.malloc.hugetlb=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
        return;
    execv("/proc/self/exe", argv);
    // Still here: the exec failed; go on as we are, without the setting.
    if (hadTunables)
        setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
    else
        unsetenv("GLIBC_TUNABLES");
#else
    (void)argv;
#endif
}

} // namespace callipack::stages
