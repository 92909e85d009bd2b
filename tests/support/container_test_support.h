// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Containers and labellings for the subdivision and placement suites: the copied silhouettes of
// tests/data/silhouettes as model containers, containers drawn with a painter, and the areas
// of a label image with their spread.
#include <QImage>
#include <QPainter>
#include <QPolygonF>
#include <QRectF>
#include <QSize>
#include <QString>

#include <functional>
#include <vector>

namespace callipack::testing {

/// A copied MPEG-7 silhouette (tests/data/silhouettes/`file`, white object on black), scaled by
/// `factor`, as a model container (Grayscale8, 0 inside). A missing or unreadable file stops
/// the suite (qFatal): the data is part of the test.
QImage silhouetteContainer(const QString &file, double factor = 1.0);

/// A model container (Grayscale8, 0 inside) drawn by `draw` in black on white.
QImage drawnContainer(QSize size, const std::function<void(QPainter &)> &draw);
/// … holding a filled ellipse, or a filled polygon.
QImage ellipseContainer(QSize size, const QRectF &ellipse);
QImage polygonContainer(QSize size, const QPolygonF &polygon);

/// The areas of the letters 1 … n of a 16-bit label image (0 none, i + 1 letter i).
std::vector<int> labelAreas(const QImage &labels, int n);
/// Standard deviation over mean of `areas`.
double coefficientOfVariation(const std::vector<int> &areas);

} // namespace callipack::testing
