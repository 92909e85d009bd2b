// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers for rendering styles (issue 17, item 3): what most styles need and every style author
// would otherwise write again — where ink may go, clipping strokes and fills to it, hatch lines,
// points spread inside a glyph, and random numbers that are the same for the same glyph on every
// machine. docs/plugin-sdk.md § "Helpers" shows them in use; style-engraving uses each one.
#include <callipack/core_export.h>
#include <callipack/stages/render_style.h>

#include <QLineF>
#include <QPainterPath>
#include <QPair>
#include <QPointF>
#include <QPolygonF>
#include <QVector>

namespace callipack::stages {

/// Random numbers for one glyph: the same seeds give the same next(), uniform() and below() on
/// every platform and compiler (SplitMix64, Steele et al. 2014, with its own transforms — not
/// <random>'s distributions, whose output the C++ standard leaves to each library); normal() is
/// as exact as the platform's log and cos.
class CALLIPACK_CORE_EXPORT StyleRandom
{
public:
    /// `glyphSeed` is StyleInput::seed (each glyph has its own), `styleSeed` a style's "seed"
    /// parameter (so the designer can reroll), `stream` separates independent sequences of one
    /// glyph (one per pass of a style), so adding draws to one pass does not shift another.
    explicit StyleRandom(quint32 glyphSeed, quint32 styleSeed = 0, quint32 stream = 0);
    /// The generator whose first next() is SplitMix64's first output from `state`.
    static StyleRandom fromState(quint64 state);

    quint64 next();                            ///< 64 random bits
    double uniform();                          ///< in [0, 1), 53 bits
    double uniform(double low, double high);   ///< in [low, high)
    int below(int n);                          ///< in [0, n) for n ≥ 1; 0 otherwise
    double normal();                           ///< standard normal (Box–Muller)

private:
    StyleRandom() = default;
    quint64 m_state = 0;
};

/// Where a style's ink may go: the glyph (odd-even: counters stay empty) inside its subregion
/// when it has one. Empty when they do not meet.
CALLIPACK_CORE_EXPORT QPainterPath inkArea(const StyleInput &input);

/// `area` shrunk by `distance` px on every side (holes grow): a stroke of width w drawn inside
/// insetArea(area, w / 2) keeps its ink inside `area`. `area` itself when distance ≤ 0.
CALLIPACK_CORE_EXPORT QPainterPath insetArea(const QPainterPath &area, double distance);

/// The stretches of the line through `origin` along the unit vector `direction` that lie inside
/// the closed `contours` (odd-even), as sorted (t0, t1) pairs: origin + t · direction.
CALLIPACK_CORE_EXPORT QVector<QPair<double, double>> insideSpans(const QVector<QPolygonF> &contours,
                                                                 QPointF origin, QPointF direction);

/// An open polyline (a stroke's centre line) clipped to `area` (odd-even): the pieces inside, in
/// order along the line, each cut exactly where it crosses the boundary. A stroke of width w
/// clipped to insetArea(area, w / 2) keeps its ink inside `area`.
CALLIPACK_CORE_EXPORT QVector<QPolygonF> clipPolyline(const QPolygonF &line, const QPainterPath &area);
/// Many polylines clipped to one `area` (its outline flattened and indexed once): the pieces of
/// each line in turn.
CALLIPACK_CORE_EXPORT QVector<QPolygonF> clipPolylines(const QVector<QPolygonF> &lines, const QPainterPath &area);

/// A filled path clipped to `area`: their intersection, odd-even (QPainterPath::intersected
/// with the fill rules set so a glyph's counters stay holes).
CALLIPACK_CORE_EXPORT QPainterPath clipFill(const QPainterPath &fill, const QPainterPath &area);

/// At most this many hatch lines or points the helpers below make for one call; more throws a
/// StageError naming the spacing (the host's own limits, io/drawing.h, are far above).
constexpr int kMaxStyleHelperItems = 100000;

/// Parallel hatch lines across `area`: one every `spacing` px, at `angleDegrees` (counter-clockwise
/// from the +x axis as seen on screen), clipped to the area (odd-even). `phase` in [0, 1) shifts
/// the lines across by that share of the spacing. Lines keep to the area exactly: hatch
/// insetArea(area, w / 2) for strokes of width w. Throws StageError when the spacing would need
/// more than kMaxStyleHelperItems lines or is not a positive number.
CALLIPACK_CORE_EXPORT QVector<QLineF> hatchLines(const QPainterPath &area, double spacing,
                                                 double angleDegrees, double phase = 0.5);

/// Points inside `area` (odd-even), no two closer than `spacing` and none further than about
/// 1.25 × `spacing` from a point — blue noise for stippling: dart throwing over shuffled
/// candidates on a jittered grid of spacing / 2 (maximal Poisson-disc sampling, which covers
/// disconnected parts and counters alike). Deterministic for the same `random` state. Throws
/// StageError when the spacing is not a positive number or would make more than `maxPoints`.
CALLIPACK_CORE_EXPORT QVector<QPointF> samplePointsInside(const QPainterPath &area, double spacing,
                                                          StyleRandom &random,
                                                          int maxPoints = kMaxStyleHelperItems);

} // namespace callipack::stages
