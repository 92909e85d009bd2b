// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Style suites judge what a style draws by painting it into a mask, as the canvas and the PNG
// export paint it (stages::paintStyledPaths), and counting ink.
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/render_style.h>

#include <QImage>
#include <QPainterPath>
#include <QSize>

namespace callipack::testing {

/// What the style `id` loaded in `registry` draws for `input` with `parameters` resolved through
/// its schema first, as the host resolves them; throws StageError when the schema refuses them.
QVector<stages::StyledPath> renderWithSchema(const plugins::PluginRegistry &registry, const QString &id,
                                             const stages::StyleInput &input, const QVariantMap &parameters);

/// The paths painted black-on-white into an image of `size` (no antialiasing unless asked:
/// crisp masks).
QImage paintPaths(const QVector<stages::StyledPath> &paths, QSize size = QSize(200, 200), bool antialias = false);

/// `path` filled black (its own fill rule) into an image of `size`.
QImage paintFill(const QPainterPath &path, QSize size = QSize(200, 200));

/// Whether a pixel of such an image is ink (red below half).
inline bool isInk(const QImage &image, int x, int y) { return qRed(image.pixel(x, y)) < 128; }

/// Pixels inked in a, in b, and in both (images of one size).
struct InkOverlap {
    int a = 0, b = 0, both = 0;
    double iou() const { return a + b - both > 0 ? double(both) / (a + b - both) : 1.0; }
};
InkOverlap inkOverlap(const QImage &a, const QImage &b);

} // namespace callipack::testing
