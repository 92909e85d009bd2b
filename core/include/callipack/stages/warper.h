// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/stage_error.h>

#include <QPolygonF>
#include <QVariantMap>
#include <QVector>
#include <QtPlugin>

#include <memory>
#include <vector>

namespace callipack::stages {

/// A glyph and the subregion it is to be warped into (§3.3).
struct WarpInput {
    QVector<QPolygonF> glyph;  ///< flattened closed contours of the glyph, holes included
    QPolygonF region;          ///< the subregion R_i, flattened, container frame
    int samples = 100;         ///< n, points placed evenly on C_i and R_i
    /// Every contour of the subregion (outer boundary, holes, islands; odd-even fill), container
    /// frame, for tests of what is inside it; empty: `region` alone.
    QVector<QPolygonF> regionContours;
};

/// One warp: the glyph mapped through the correspondence with a given shift.
struct WarpOutput {
    QVector<QPolygonF> outline; ///< the warped contours
    QPolygonF sourcePoints;     ///< v_i, points on the original glyph used for matching
    QPolygonF warpedPoints;     ///< w_i, the same points warped
    double warpedArea = 0.0;    ///< A_w
    double regionArea = 0.0;    ///< A_r
    bool folded = false;        ///< a mapped piece folded over (the warp is not injective)
};

/// The work a warp shares across shifts, prepared once per (glyph, region) pair.
class WarpPlan
{
public:
    virtual ~WarpPlan() = default;
    /// Number of distinct shifts k (normally n).
    virtual int shiftCount() const = 0;
    /// The warp for shift k in [0, shiftCount()). Safe to call from several threads at once.
    virtual WarpOutput warp(int shift) const = 0;
    /// The warp for shift k as the matcher scores it (§3.4): sourcePoints, warpedPoints,
    /// warpedArea, regionArea and folded must be those of warp(shift) (but see scoresThinned());
    /// the outline may be left empty, so a plan whose drawn outline is costly (the spine warp
    /// expands its strokes) draws it only for the correspondences that are kept. The default is
    /// warp(shift).
    virtual WarpOutput warpForScoring(int shift) const { return warp(shift); }
    /// True when warpForScoring() approximates warpedArea (or folded) to save time — a thinned
    /// outline — so the host scores the cheapest few correspondences again with warp(). Such a
    /// plan's warpForScoring() may also give every k-th of warp()'s sourcePoints and their
    /// warpedPoints (the same subset for every shift it thins); the host then scores them with a
    /// match plan of those points, and warp()'s with one of all of them. The default, false:
    /// warpForScoring() gives warp()'s figures.
    virtual bool scoresThinned() const { return false; }
    /// Shifts in the order of what they vary — a turn's angle, say — so that neighbours in it
    /// warp alike (Warper 2.2, issue 16): the host searches them coarse to fine, every third
    /// first and then around the cheapest two, instead of scoring every one; shifts not listed
    /// are always scored. Distinct shifts in [0, shiftCount()); empty (the default) scores every
    /// shift.
    virtual std::vector<int> shiftOrder() const { return {}; }
};

/// Warps glyphs into subregions (convex partition + mean value coordinates, …).
class Warper
{
public:
    virtual ~Warper() = default;
    /// Prepares the warps of one glyph into one region. Throws StageError when the input cannot
    /// be warped (degenerate region, empty glyph).
    virtual std::unique_ptr<WarpPlan> plan(const WarpInput &input,
                                           const QVariantMap &parameters) const = 0;
};

} // namespace callipack::stages

#define CALLIPACK_WARPER_IID "org.callipack.Warper/2.2"
Q_DECLARE_INTERFACE(callipack::stages::Warper, CALLIPACK_WARPER_IID)
