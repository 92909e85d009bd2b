// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QPainterPath>
#include <QPointF>

namespace callipack::geometry {

/// How potrace fits curves (Selinger 2003): `curveTolerance` > 0 joins Bézier segments
/// (opttolerance; 0 keeps every one), `cornerThreshold` is alphamax (0 polygons … 1.334 no
/// corners), and regions of at most `turdSize` pixels are dropped.
struct TraceSettings {
    double curveTolerance = 0.2;
    double cornerThreshold = 1.0;
    int turdSize = 2;
};

/// Traces a bi-level bitmap (8-bit rows, nonzero inside) into one closed path per outline and
/// hole, odd-even filled, in the bitmap's own y-down frame (pixel (x, y) is the square [x, x+1] ×
/// [y, y+1]) shifted by `offset`. Empty for an empty bitmap or when potrace fails.
CALLIPACK_CORE_EXPORT QPainterPath traceBitmap(const unsigned char *bits, int width, int height,
                                               qsizetype bytesPerLine, const QPointF &offset,
                                               const TraceSettings &settings = TraceSettings());

} // namespace callipack::geometry
