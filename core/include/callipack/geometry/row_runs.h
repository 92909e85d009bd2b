// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The connected parts of a binary raster found on its rows' runs of pixels, joined by a
// union–find: memory in proportion to the runs (a few per row of a silhouette or a region), not
// a 32-bit label per pixel — 96 MB for a 24-megapixel photo's mask (issue 16). Written here, not
// taken from OpenCV's connectedComponents, for that memory and because a mask made of a few runs
// a row is labelled several times faster this way; the segmenters, the placement's room check
// and the subdivision's region tracing share it.
#include <callipack/core_export.h>

#include <QtGlobal>

#include <cstddef>
#include <cstring>
#include <vector>

namespace callipack::geometry {

/// Where the run of bytes that, like row[x], are set (non-zero) or clear ends: the first index
/// from x (at most `width`) where that changes — eight bytes at a time while all eight agree, for
/// the long runs of a silhouette's rows.
inline int runEnd(const uchar *row, int x, int width)
{
    const bool set = row[x] != 0;
    constexpr quint64 ones = 0x0101010101010101ull, highs = 0x8080808080808080ull;
    while (x + 8 <= width) {
        quint64 v;
        std::memcpy(&v, row + x, 8);
        // All eight clear, or (for set) none of the eight zero.
        if (set ? ((v - ones) & ~v & highs) != 0 : v != 0)
            break;
        x += 8;
    }
    while (x < width && (row[x] != 0) == set)
        ++x;
    return x;
}

class CALLIPACK_CORE_EXPORT RowRunParts
{
public:
    struct Run {
        int y, x0, x1; ///< pixels [x0, x1) of row y
    };
    enum class Connectivity { Four, Eight };

    /// The runs of the pixels of a width × height raster of bytes (rows `bytesPerLine` apart)
    /// that are non-zero (`set`) or zero (!`set`), joined into parts: runs of adjacent rows
    /// that overlap (Four), or touch corner to corner too (Eight).
    RowRunParts(const uchar *bits, int width, int height, qsizetype bytesPerLine, bool set, Connectivity connectivity);

    /// Every run in raster order (by row, then by x).
    const std::vector<Run> &runs() const { return m_runs; }
    /// The part of run i, named by its first run in raster order: parts compare in the order in
    /// which a raster scan first meets them (as OpenCV numbers its labels).
    std::size_t part(std::size_t i) const;
    /// The parts' first runs, in raster order.
    std::vector<std::size_t> parts() const;
    /// Pixels per part, indexed by the part's first run (0 for runs that are not first).
    std::vector<long long> areas() const;

private:
    void join(std::size_t a, std::size_t b);
    std::vector<Run> m_runs;
    mutable std::vector<std::size_t> m_parent;
};

} // namespace callipack::geometry
