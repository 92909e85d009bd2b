// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The centre line of a glyph — its "zero-thickness drawing" (Xu & Kaplan 2007, §6) — with the
// stroke's half-width along it, so that the letter can be warped as a spine and drawn again with
// its own stroke contrast.
#include <QPolygonF>
#include <QVector>

#include <opencv2/core.hpp>

namespace callipack::spine {

/// The centre line of a glyph as a graph: points (the skeleton's pixels, in glyph units) with the
/// stroke's half-width at each, and the links between neighbouring points. A loop of links is a
/// counter; a point without links is a dot.
struct Skeleton {
    QPolygonF points;
    QVector<double> radii;
    QVector<QPair<int, int>> links;
    double scale = 1.0; ///< raster pixels per glyph unit the skeleton was found at
    bool isEmpty() const { return points.isEmpty(); }
    /// Pieces of the graph and its independent loops (links − points + pieces).
    int pieces() const;
    int loops() const { return int(links.size()) - int(points.size()) + pieces(); }
};

/// The skeleton of the filled contours (odd-even, glyph frame): rasterised so that the glyph's
/// larger side has `resolution` pixels, thinned (Zhang & Suen 1984), its spurs shorter than
/// `spur` × the stroke's half-width pruned (serifs and terminals: the letter keeps only its
/// strokes), and linked pixel to pixel: 4-neighbours, and diagonal ones that share no 4-neighbour
/// on the skeleton (so that a staircase makes no little loops). A dot becomes a point without
/// links. Empty when the contours have no area.
Skeleton skeletonOf(const QVector<QPolygonF> &contours, int resolution = 128, double spur = 1.6);

/// Zhang–Suen thinning of a binary image (255 set) in place: one-pixel-wide, 8-connected, the
/// same pieces and holes. The outermost ring must be clear.
void thin(cv::Mat1b &image);

} // namespace callipack::spine
