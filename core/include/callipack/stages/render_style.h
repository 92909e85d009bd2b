// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/stages/stage_error.h>

#include <QColor>
#include <QPainterPath>
#include <QPolygonF>
#include <QVariantMap>
#include <QVector>
#include <QtPlugin>

#include <chrono>

class QPainter;

namespace callipack::stages {

/// What a style draws: one warped glyph with its surroundings (§4).
struct StyleInput {
    QPainterPath glyph;              ///< the warped outline, container frame, odd-even holes
    QPainterPath subregion;          ///< the glyph's subregion; ink must stay inside it
    QVector<QPolygonF> guideCurves;  ///< stroke-direction curves the designer drew
    quint32 seed = 0;                ///< for deterministic randomness
    /// When the host stops waiting for this glyph (issue 19: a style's wall time is bounded).
    /// A style with long loops checks expired() in them and throws StageError when it is; the
    /// host fails a glyph whose style returns after the deadline anyway. Appended last, so a
    /// style built against an older header still reads the fields above.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    bool expired() const { return std::chrono::steady_clock::now() > deadline; }
};

/// One drawn path. No fill when `fill` is invalid, no stroke when `stroke` is invalid.
struct StyledPath {
    QPainterPath path;
    QColor fill;
    QColor stroke;
    double strokeWidth = 1.0;
    Qt::PenCapStyle cap = Qt::RoundCap;
    Qt::PenJoinStyle join = Qt::RoundJoin;
    friend bool operator==(const StyledPath &a, const StyledPath &b)
    {
        return a.path == b.path && a.fill == b.fill && a.stroke == b.stroke
            && a.strokeWidth == b.strokeWidth && a.cap == b.cap && a.join == b.join;
    }
};

/// Turns a warped glyph into paths with fill or stroke attributes; the canvas and every exporter
/// draw exactly these.
class RenderStyle
{
public:
    virtual ~RenderStyle() = default;
    /// The paths to draw for one glyph, in drawing order. Pure: the same input and parameters
    /// give the same paths. Throws StageError for parameters it cannot use.
    virtual QVector<StyledPath> render(const StyleInput &input,
                                       const QVariantMap &parameters) const = 0;
};

/// Draws styled paths with a QPainter (fill rule of each path kept).
CALLIPACK_CORE_EXPORT void paintStyledPaths(QPainter &painter, const QVector<StyledPath> &paths);

} // namespace callipack::stages

#define CALLIPACK_RENDERSTYLE_IID "org.callipack.RenderStyle/1.0"
Q_DECLARE_INTERFACE(callipack::stages::RenderStyle, CALLIPACK_RENDERSTYLE_IID)
