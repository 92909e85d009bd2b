// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "direction_field.h"

#include <QImage>
#include <QPainterPath>
#include <QPolygonF>
#include <QVector>

#include <chrono>

namespace callipack::style {

/// Settings of Jobard–Lefer evenly-spaced streamline placement (all lengths in px).
struct StreamlineSettings {
    double separation = 4.0;    ///< d_sep: distance between neighbouring lines' seeds
    double testFraction = 0.5;  ///< d_test = testFraction · d_sep: a line stops this close to another
    double step = 0.5;          ///< integration step
    double margin = 0.75;       ///< keep-out band along the boundary (half the stroke width)
    double minLength = 8.0;     ///< shorter lines are dropped
    bool rk4 = true;            ///< RK4, or RK2 (midpoint) when false
    /// The host's deadline for the glyph (StyleInput::deadline): tracing throws StageError once
    /// it has passed.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Where streamlines may run: the glyph (odd-even) ∩ subregion (when not empty), eroded by a
/// margin, as a raster mask used only for the point tests (the output stays vector).
class StreamlineDomain
{
public:
    /// The domain of `glyph` ∩ `subregion` minus a band of `margin` px along their boundaries.
    StreamlineDomain(const QPainterPath &glyph, const QPainterPath &subregion, double margin);
    /// Whether p lies in the eroded domain.
    bool contains(const QPointF &p) const;
    /// The domain's bounding box (px).
    QRectF bounds() const { return m_bounds; }

private:
    QImage m_mask;
    QRectF m_bounds;
    double m_scale = 1.0;
};

/// Evenly-spaced streamlines of `field` in `domain` (Jobard & Lefer 1997): lines seeded at d_sep
/// beside existing ones, traced both ways, stopped at the domain's edge or at d_test from other
/// lines (a grid of cell d_sep answers neighbour queries); regions no line reached are seeded
/// from a lattice. Deterministic. Each line is a polyline with points every `step`.
QVector<QPolygonF> traceStreamlines(const DirectionField &field, const StreamlineDomain &domain,
                                    const StreamlineSettings &settings);

} // namespace callipack::style
