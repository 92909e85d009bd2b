// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/export.h>
#include <callipack/io/image_io.h>
#include <callipack/io/svg_writer.h>

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include "path_text.h"

namespace callipack::io {

namespace {

QByteArray psNumber(double v)
{
    return detail::formatNumber(v);
}

QByteArray psColor(const QColor &c)
{
    const QColor rgb = c.toRgb();
    return psNumber(rgb.redF()) + ' ' + psNumber(rgb.greenF()) + ' ' + psNumber(rgb.blueF()) + " setrgbcolor\n";
}

// The path as PostScript construction operators, one subpath per line; closed subpaths (ending
// where they began) get closepath, open ones stay open.
QByteArray psPath(const QPainterPath &path)
{
    QByteArray out = "newpath\n";
    bool first = true;
    auto point = [](QPointF p) -> QByteArray { return psNumber(p.x()) + ' ' + psNumber(p.y()); };
    detail::visitPath(path, {[&](QPointF p) {
                                 if (!first)
                                     out += '\n';
                                 first = false;
                                 out += point(p) + " m";
                             },
                             [&](QPointF p) { out += ' ' + point(p) + " l"; },
                             [&](QPointF c1, QPointF c2, QPointF p) {
                                 out += ' ' + point(c1) + ' ' + point(c2) + ' ' + point(p) + " c";
                             },
                             [&] { out += " closepath"; }});
    if (!first)
        out += '\n';
    return out;
}

QByteArray psStyled(const stages::StyledPath &p)
{
    QByteArray out;
    if (p.fill.isValid()) {
        out += psColor(p.fill) + psPath(p.path) + (p.path.fillRule() == Qt::OddEvenFill ? "eofill\n" : "fill\n");
    }
    if (p.stroke.isValid()) {
        const int cap = p.cap == Qt::FlatCap ? 0 : p.cap == Qt::SquareCap ? 2 : 1;
        const int join = p.join == Qt::MiterJoin ? 0 : p.join == Qt::BevelJoin ? 2 : 1;
        out += psColor(p.stroke) + psNumber(p.strokeWidth) + " setlinewidth " + QByteArray::number(cap) + " setlinecap "
            + QByteArray::number(join) + " setlinejoin\n" + psPath(p.path) + "stroke\n";
    }
    return out;
}

} // namespace

QStringList exportSuffixes()
{
    return {QStringLiteral("svg"), QStringLiteral("pdf"), QStringLiteral("ps"), QStringLiteral("eps"), QStringLiteral("png")};
}

bool isExportFileName(const QString &fileName)
{
    return exportSuffixes().contains(QFileInfo(fileName).suffix().toLower());
}

QByteArray postScriptDocument(const Drawing &drawing, const ExportOptions &options, bool eps)
{
    const int w = drawing.size.width();
    const int h = drawing.size.height();
    QByteArray out;
    out += eps ? "%!PS-Adobe-3.0 EPSF-3.0\n" : "%!PS-Adobe-3.0\n";
    out += "%%BoundingBox: 0 0 " + QByteArray::number(w) + ' ' + QByteArray::number(h) + '\n';
    out += "%%HiResBoundingBox: 0 0 " + QByteArray::number(w) + ' ' + QByteArray::number(h) + '\n';
    out += "%%Creator: Callipack\n%%LanguageLevel: 2\n";
    if (!eps)
        out += "%%DocumentMedia: container " + QByteArray::number(w) + ' ' + QByteArray::number(h) + " 0 () ()\n%%Pages: 1\n";
    out += "%%EndComments\n%%BeginProlog\n/m { moveto } bind def /l { lineto } bind def /c { curveto } bind def\n%%EndProlog\n";
    if (!eps) {
        out += "%%BeginSetup\n<< /PageSize [" + QByteArray::number(w) + ' ' + QByteArray::number(h)
            + "] >> setpagedevice\n%%EndSetup\n%%Page: 1 1\n";
    }
    // The container frame has y down; PostScript's default user space has y up.
    out += "gsave\n0 " + QByteArray::number(h) + " translate 1 -1 scale\n";
    if (options.background.isValid())
        out += psColor(options.background) + "0 0 " + QByteArray::number(w) + ' ' + QByteArray::number(h) + " rectfill\n";
    if (options.layers.container && !drawing.container.isNull())
        out += psColor(QColor(0xe0, 0xe0, 0xe0)) + psPath(containerPath(drawing.container)) + "eofill\n";
    if (options.layers.subregions) {
        for (const DrawnSubregion &s : drawing.subregions) {
            stages::StyledPath p{s.path, QColor(0xc8, 0xdc, 0xf0), QColor(0x30, 0x70, 0xc0), 1.0, Qt::RoundCap, Qt::RoundJoin};
            out += psStyled(p);
        }
    }
    if (options.layers.glyphs) {
        if (!drawing.excluded.isEmpty())
            out += "% excluded part of the container\n" + psColor(Qt::black) + psPath(drawing.excluded) + "eofill\n";
        for (const DrawnGlyph &g : drawing.glyphs) {
            out += "% glyph " + QByteArray::number(g.letter) + '\n';
            for (const stages::StyledPath &p : g.paths)
                out += psStyled(p);
        }
    }
    out += "grestore\n";
    out += eps ? "%%EOF\n" : "showpage\n%%Trailer\n%%EOF\n";
    return out;
}

QByteArray pdfDocument(const Drawing &drawing, const ExportOptions &options)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setCreator(QStringLiteral("Callipack"));
        writer.setResolution(72); // one container pixel is one point
        writer.setPageSize(QPageSize(QSizeF(drawing.size), QPageSize::Point, QString(), QPageSize::ExactMatch));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter(&writer);
        if (options.background.isValid())
            painter.fillRect(QRectF(QPointF(0, 0), QSizeF(drawing.size)), options.background);
        paintDrawing(painter, drawing, options.layers);
        painter.end();
    }
    return bytes;
}

std::optional<QImage> rasterImage(const Drawing &drawing, const ExportOptions &options, QString *error)
{
    const QSize size = (QSizeF(drawing.size) * options.scale).toSize().expandedTo(QSize(1, 1));
    if (!(options.scale > 0.0) || size.width() > ImageLimits::maxSide || size.height() > ImageLimits::maxSide
        || qint64(size.width()) * size.height() > ImageLimits::maxPixels) {
        if (error)
            *error = QStringLiteral("a %1×%2 pixel image is too large").arg(size.width()).arg(size.height());
        return std::nullopt;
    }
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    if (image.isNull()) {
        if (error)
            *error = QStringLiteral("not enough memory for a %1×%2 pixel image").arg(size.width()).arg(size.height());
        return std::nullopt;
    }
    image.fill(options.background.isValid() ? options.background : QColor(Qt::transparent));
    QPainter painter(&image);
    painter.scale(double(size.width()) / drawing.size.width(), double(size.height()) / drawing.size.height());
    paintDrawing(painter, drawing, options.layers);
    painter.end();
    return image;
}

std::optional<QByteArray> exportBytes(const Drawing &drawing, const QString &format, const ExportOptions &options,
                                      QString *error)
{
    const QString f = format.toLower();
    if (f == QLatin1String("svg"))
        return svgDocument(drawing, SvgOptions{options.layers, options.background});
    if (f == QLatin1String("pdf"))
        return pdfDocument(drawing, options);
    if (f == QLatin1String("ps") || f == QLatin1String("eps"))
        return postScriptDocument(drawing, options, f == QLatin1String("eps"));
    if (f == QLatin1String("png")) {
        const std::optional<QImage> image = rasterImage(drawing, options, error);
        if (!image)
            return std::nullopt;
        return encodePng(image->convertToFormat(QImage::Format_ARGB32));
    }
    if (error)
        *error = QStringLiteral("unknown export format '%1' (use %2)").arg(format, exportSuffixes().join(QStringLiteral(", ")));
    return std::nullopt;
}

bool exportDrawing(const Drawing &drawing, const QString &fileName, const ExportOptions &options, QString *error)
{
    QString message;
    const std::optional<QByteArray> bytes = exportBytes(drawing, QFileInfo(fileName).suffix(), options, &message);
    if (!bytes) {
        if (error)
            *error = fileName + QStringLiteral(": ") + message;
        return false;
    }
    return writeFileAtomically(fileName, *bytes, error);
}

} // namespace callipack::io
