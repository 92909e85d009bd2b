// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/trace.h>
#include <callipack/io/image_io.h>
#include <callipack/io/shape_import.h>

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <cmath>

namespace callipack::io {

namespace {

constexpr int kRasterSide = 600;  // pixels on the drawing's long side
constexpr double kShapeHeight = 0.7; // em, a capital's height

std::nullopt_t fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return std::nullopt;
}

} // namespace

std::optional<QPainterPath> shapeFromSvgData(const QByteArray &svg, const QString &name, QString *error)
{
    if (svg.size() > kMaxShapeFileSize)
        return fail(error, QStringLiteral("%1: larger than %2 MB").arg(name).arg(kMaxShapeFileSize / (1024 * 1024)));
    // No gzip (QSvgRenderer would inflate it unbounded), no file references (issue 19, item 2).
    if (const QString problem = svgProblem(svg); !problem.isEmpty())
        return fail(error, name + QStringLiteral(": ") + problem);
    QSvgRenderer renderer;
    if (svg.trimmed().isEmpty() || !renderer.load(svg) || !renderer.isValid())
        return fail(error, QStringLiteral("%1: not an SVG drawing Qt can read").arg(name));
    QRectF box = renderer.viewBoxF();
    if (!(box.width() > 0 && box.height() > 0)) {
        const QSize size = renderer.defaultSize();
        box = QRectF(0, 0, size.width(), size.height());
    }
    if (!(box.width() > 0 && box.height() > 0) || !std::isfinite(box.width()) || !std::isfinite(box.height()))
        return fail(error, QStringLiteral("%1: the drawing has no size").arg(name));
    const double scale = kRasterSide / std::max(box.width(), box.height());
    // A margin so outlines touching the canvas edge still close.
    const int margin = 4;
    const int w = std::max(1, int(std::ceil(box.width() * scale))) + 2 * margin;
    const int h = std::max(1, int(std::ceil(box.height() * scale))) + 2 * margin;
    QImage image(w, h, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.render(&painter, QRectF(margin, margin, w - 2 * margin, h - 2 * margin));
    }
    // Ink: opaque pixels; a drawing that paints its whole canvas (a white page) has its ink in
    // the dark pixels instead.
    qint64 opaque = 0;
    for (int y = 0; y < h; ++y) {
        const QRgb *row = reinterpret_cast<const QRgb *>(image.constScanLine(y));
        for (int x = 0; x < w; ++x)
            opaque += qAlpha(row[x]) > 127;
    }
    const qint64 canvas = qint64(w - 2 * margin) * (h - 2 * margin);
    const bool darkInk = opaque >= canvas * 98 / 100;
    QImage mask(w, h, QImage::Format_Grayscale8);
    qint64 inked = 0;
    for (int y = 0; y < h; ++y) {
        const QRgb *row = reinterpret_cast<const QRgb *>(image.constScanLine(y));
        uchar *out = mask.scanLine(y);
        for (int x = 0; x < w; ++x) {
            const QRgb p = row[x];
            // Composited over white, for the dark-ink test.
            const int a = qAlpha(p);
            const int grey = qGray(qRed(p) + 255 - a, qGreen(p) + 255 - a, qBlue(p) + 255 - a);
            const bool ink = darkInk ? grey < 128 : a > 127;
            out[x] = ink ? 255 : 0;
            inked += ink;
        }
    }
    if (inked == 0)
        return fail(error, QStringLiteral("%1: the drawing inks nothing to use as a shape").arg(name));
    QPainterPath traced = geometry::traceBitmap(mask.constBits(), w, h, mask.bytesPerLine(), QPointF());
    if (traced.isEmpty())
        return fail(error, QStringLiteral("%1: no outline could be traced (only specks?)").arg(name));
    // To the em square: kShapeHeight high, base on y = 0, left edge on x = 0.
    const QRectF bounds = traced.boundingRect();
    const double s = kShapeHeight / std::max(bounds.height(), 1e-9);
    QTransform toEm;
    toEm.scale(s, s);
    toEm.translate(-bounds.left(), -bounds.bottom());
    QPainterPath shape = toEm.map(traced);
    shape.setFillRule(Qt::OddEvenFill);
    return shape;
}

std::optional<QPainterPath> shapeFromSvg(const QString &fileName, QString *error)
{
    const QString name = QFileInfo(fileName).fileName();
    QFile file(fileName);
    if (!file.exists())
        return fail(error, QStringLiteral("%1: no such file").arg(fileName));
    if (file.size() > kMaxShapeFileSize)
        return fail(error, QStringLiteral("%1: larger than %2 MB").arg(name).arg(kMaxShapeFileSize / (1024 * 1024)));
    if (!file.open(QIODevice::ReadOnly))
        return fail(error, QStringLiteral("%1: %2").arg(fileName, file.errorString()));
    return shapeFromSvgData(file.read(kMaxShapeFileSize + 1), name, error);
}

} // namespace callipack::io
