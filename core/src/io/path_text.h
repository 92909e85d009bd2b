// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writing paths as text (SVG path data, PostScript operators). Internal to callipack-core.
#include <QByteArray>
#include <QPainterPath>

#include <functional>

namespace callipack::io::detail {

/// A number with at most `decimals` decimals (three: a thousandth of a container pixel),
/// trailing zeros trimmed, never "-0".
QByteArray formatNumber(double v, int decimals = 3);

/// What a path is made of, one call per segment. `close` follows the last segment of a subpath
/// that ends where it began (a closed outline); open subpaths (strokes) get none.
struct PathVisitor {
    std::function<void(QPointF)> moveTo;
    std::function<void(QPointF)> lineTo;
    std::function<void(QPointF, QPointF, QPointF)> cubicTo;
    std::function<void()> close;
};

/// Walks a path's elements in order.
void visitPath(const QPainterPath &path, const PathVisitor &visitor);

} // namespace callipack::io::detail
