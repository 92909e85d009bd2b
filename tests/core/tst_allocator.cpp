// SPDX-License-Identifier: GPL-3.0-or-later
// stages::keepLargeBuffersInTheHeap (issue 16): a freed raster's pages are reused, not faulted in
// again.
#include <callipack/stages/allocator.h>

#include <QTest>

#include <cstdlib>
#include <cstring>
#include <memory>

#include <sys/resource.h>

class TestAllocator : public QObject
{
    Q_OBJECT

private slots:
    void aFreedRasterIsReusedWithoutPageFaults();
};

namespace {

long minorFaults()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

/// Allocates and writes a buffer of `bytes` (as a 24-megapixel mask of two bytes a pixel is)
/// and returns a byte of it, so that nothing is optimised away.
int touch(size_t bytes)
{
    std::unique_ptr<char[]> buffer(new char[bytes]);
    std::memset(buffer.get(), 1, bytes);
    return buffer[bytes / 2];
}

} // namespace

void TestAllocator::aFreedRasterIsReusedWithoutPageFaults()
{
#if !defined(__GLIBC__)
    QSKIP("glibc's allocator only");
#endif
#if defined(__SANITIZE_ADDRESS__)
    QSKIP("AddressSanitizer's allocator, not glibc's, serves this build");
#endif
    if (std::getenv("GLIBC_TUNABLES"))
        QSKIP("GLIBC_TUNABLES is set: the allocator's settings are the caller's");
    QVERIFY(callipack::stages::keepLargeBuffersInTheHeap());
    constexpr size_t kBytes = 48u * 1024u * 1024u; // 12,288 pages; above glibc's 32 MiB cap
    QCOMPARE(touch(kBytes), 1);
    const long before = minorFaults();
    QCOMPARE(touch(kBytes), 1);
    const long faults = minorFaults() - before;
    // Without the setting every page of the second buffer is new (about 12,300 faults).
    QVERIFY2(faults < 1000, qPrintable(QStringLiteral("%1 page faults writing the second buffer").arg(faults)));
}

QTEST_GUILESS_MAIN(TestAllocator)
#include "tst_allocator.moc"
