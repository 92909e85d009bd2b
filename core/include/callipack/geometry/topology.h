// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How many pieces and holes a filled shape has: the check that a warped glyph is still the letter
// it draws (issue 13: "a warped glyph has the pieces and holes of the letter it draws, ignoring
// specks under 1 % of its ink"). Counted on a raster, the way a reader — and
// callipack-measure's `torn` figure — sees the drawing: ink is what an antialiased fill covers by
// more than half, pieces are 8-connected, holes are 4-connected background not reaching the
// border.
#include <callipack/core_export.h>

#include <QImage>
#include <QPainterPath>

namespace callipack::geometry {

/// Pieces and holes of a shape, specks ignored.
struct Topology {
    int pieces = 0;
    int holes = 0;
    friend bool operator==(const Topology &a, const Topology &b) { return a.pieces == b.pieces && a.holes == b.holes; }
    friend bool operator!=(const Topology &a, const Topology &b) { return !(a == b); }
};

/// The default speck size: pieces and holes under this share of the ink are not counted.
inline constexpr double kTopologySpeck = 0.01;

/// Topology of a bi-level raster (8-bit rows, nonzero is ink), pieces and holes smaller than
/// `speck` × the ink's pixel count ignored. An empty raster has no piece and no hole.
CALLIPACK_CORE_EXPORT Topology rasterTopology(const uchar *bits, int width, int height, qsizetype bytesPerLine,
                                              double speck = kTopologySpeck);

/// The path filled (its own fill rule) at `pixelsPerUnit`, ink (255) where the exact area it
/// covers of a pixel is above one half, in an Alpha8 image framed on the path's bounding box with
/// a 2-pixel margin. At most `maxSide` pixels a side: a larger shape is drawn at a smaller scale.
/// Our own fill, not QPainter's (whose fills wake Qt's thread pool): it agrees with an
/// antialiased QPainter fill on all but pixels covered within a few percent of one half.
CALLIPACK_CORE_EXPORT QImage rasterizeFilled(const QPainterPath &path, double pixelsPerUnit, int maxSide = 2048);

/// Topology of a filled path drawn at `pixelsPerUnit` (rasterizeFilled()).
CALLIPACK_CORE_EXPORT Topology pathTopology(const QPainterPath &path, double pixelsPerUnit = 1.0,
                                            double speck = kTopologySpeck);

/// Topology of a glyph outline in em units as a reader sees it unwarped: drawn at 150 px per em
/// (the size callipack-measure draws its unwarped reference at).
CALLIPACK_CORE_EXPORT Topology glyphTopology(const QPainterPath &emOutline, double speck = kTopologySpeck);

/// How far the longest spike of a bi-level raster (nonzero is ink) reaches out, in units of
/// r, a quarter of its thick strokes' half width (the 95th percentile of the ink's distance to
/// the background): the ink an opening by a disc of radius r removes, measured by its distance to
/// what the opening keeps. Unwarped letters of the four default typefaces reach at most 1.7 (a
/// "Q"'s tail; tst_topology), 0.20 at the median of 2,494 drawings chosen in the shared and
/// tuxpaint packings; a sliver that a warp pulled out to its region's corner 3–7 (the
/// 24-megapixel elephant's "p" 3.6, a hand's "a" 6.8). 0 for an empty raster. Distances by
/// Borgefors' 3-4 chamfer mask, within 8 % of the Euclidean (core does not link OpenCV; an exact
/// transform cost three times as much).
CALLIPACK_CORE_EXPORT double rasterSpikeReach(const uchar *bits, int width, int height, qsizetype bytesPerLine);

/// rasterSpikeReach() of a filled path drawn kSpikeRasterSide px on its longer side, whatever
/// its size: a spike is a property of the drawing, not of the container's resolution.
inline constexpr int kSpikeRasterSide = 96;
CALLIPACK_CORE_EXPORT double pathSpikeReach(const QPainterPath &path);

/// A reach beyond this, and beyond the unwarped glyph's own by kSpikeMargin, is a spike.
inline constexpr double kSpikeReach = 3.0;
inline constexpr double kSpikeMargin = 1.5;

} // namespace callipack::geometry
