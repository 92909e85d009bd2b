// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/image_io.h>
#include <callipack/io/svg_writer.h>

#include <QXmlStreamWriter>

#include "path_text.h"

namespace callipack::io {

namespace {

QString colorName(const QColor &c)
{
    return c.name(QColor::HexRgb);
}

void writePaintAttributes(QXmlStreamWriter &xml, const stages::StyledPath &p)
{
    if (p.fill.isValid()) {
        xml.writeAttribute(QStringLiteral("fill"), colorName(p.fill));
        if (p.fill.alpha() != 255)
            xml.writeAttribute(QStringLiteral("fill-opacity"), QString::fromLatin1(detail::formatNumber(p.fill.alphaF())));
        xml.writeAttribute(QStringLiteral("fill-rule"),
                           p.path.fillRule() == Qt::OddEvenFill ? QStringLiteral("evenodd") : QStringLiteral("nonzero"));
    } else {
        xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("none"));
    }
    if (p.stroke.isValid()) {
        xml.writeAttribute(QStringLiteral("stroke"), colorName(p.stroke));
        if (p.stroke.alpha() != 255)
            xml.writeAttribute(QStringLiteral("stroke-opacity"), QString::fromLatin1(detail::formatNumber(p.stroke.alphaF())));
        xml.writeAttribute(QStringLiteral("stroke-width"), QString::fromLatin1(detail::formatNumber(p.strokeWidth)));
        xml.writeAttribute(QStringLiteral("stroke-linecap"),
                           p.cap == Qt::FlatCap ? QStringLiteral("butt")
                           : p.cap == Qt::SquareCap ? QStringLiteral("square") : QStringLiteral("round"));
        xml.writeAttribute(QStringLiteral("stroke-linejoin"),
                           p.join == Qt::MiterJoin ? QStringLiteral("miter")
                           : p.join == Qt::BevelJoin ? QStringLiteral("bevel") : QStringLiteral("round"));
    }
}

void writeGlyphAttributes(QXmlStreamWriter &xml, const DrawnGlyph &g)
{
    xml.writeAttribute(QStringLiteral("class"), QStringLiteral("glyph"));
    xml.writeAttribute(QStringLiteral("data-index"), QString::number(g.letter));
    xml.writeAttribute(QStringLiteral("data-letter"), model::codePointToString(g.letterCharacter) + g.marks);
    xml.writeAttribute(QStringLiteral("data-word"), QString::number(g.word));
    xml.writeAttribute(QStringLiteral("data-line"), QString::number(g.line));
    xml.writeAttribute(QStringLiteral("data-glyph"), model::codePointToString(g.glyphCharacter) + g.marks);
    xml.writeAttribute(QStringLiteral("data-font"), g.fontFamily);
    xml.writeAttribute(QStringLiteral("data-warped"), g.warped ? QStringLiteral("true") : QStringLiteral("false"));
}

} // namespace

QByteArray svgPathData(const QPainterPath &path)
{
    QByteArray d;
    auto point = [&](QPointF p) {
        d += detail::formatNumber(p.x());
        d += ' ';
        d += detail::formatNumber(p.y());
    };
    detail::visitPath(path, {[&](QPointF p) {
                                 if (!d.isEmpty())
                                     d += ' ';
                                 d += "M ";
                                 point(p);
                             },
                             [&](QPointF p) {
                                 d += " L ";
                                 point(p);
                             },
                             [&](QPointF c1, QPointF c2, QPointF p) {
                                 d += " C ";
                                 point(c1);
                                 d += ' ';
                                 point(c2);
                                 d += ' ';
                                 point(p);
                             },
                             [&] { d += " Z"; }});
    return d;
}

QByteArray svgDocument(const Drawing &drawing, const SvgOptions &options)
{
    QByteArray out;
    QXmlStreamWriter xml(&out);
    xml.setAutoFormatting(true);
    xml.setAutoFormattingIndent(1);
    xml.writeStartDocument();
    const QString w = QString::number(drawing.size.width());
    const QString h = QString::number(drawing.size.height());
    xml.writeStartElement(QStringLiteral("svg"));
    xml.writeDefaultNamespace(QStringLiteral("http://www.w3.org/2000/svg"));
    xml.writeAttribute(QStringLiteral("version"), QStringLiteral("1.1"));
    xml.writeAttribute(QStringLiteral("width"), w);
    xml.writeAttribute(QStringLiteral("height"), h);
    xml.writeAttribute(QStringLiteral("viewBox"), QStringLiteral("0 0 %1 %2").arg(w, h));
    QString word;
    for (int i = 0; i < drawing.glyphs.size(); ++i) {
        const DrawnGlyph &g = drawing.glyphs[i];
        if (i > 0 && g.word != drawing.glyphs[i - 1].word)
            word += QLatin1Char(' ');
        word += model::codePointToString(g.letterCharacter) + g.marks;
    }
    xml.writeTextElement(QStringLiteral("title"), QStringLiteral("Calligraphic packing of \u201c%1\u201d").arg(word));
    xml.writeTextElement(QStringLiteral("desc"), QStringLiteral("Made with Callipack"));

    if (options.background.isValid()) {
        xml.writeEmptyElement(QStringLiteral("rect"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("background"));
        xml.writeAttribute(QStringLiteral("width"), w);
        xml.writeAttribute(QStringLiteral("height"), h);
        xml.writeAttribute(QStringLiteral("fill"), colorName(options.background));
    }
    if (options.layers.container && !drawing.container.isNull()) {
        xml.writeStartElement(QStringLiteral("g"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("container"));
        xml.writeEmptyElement(QStringLiteral("path"));
        xml.writeAttribute(QStringLiteral("class"), QStringLiteral("container"));
        xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("#e0e0e0"));
        xml.writeAttribute(QStringLiteral("fill-rule"), QStringLiteral("evenodd"));
        xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(containerPath(drawing.container))));
        xml.writeEndElement();
    }
    if (options.layers.subregions && !drawing.subregions.isEmpty()) {
        xml.writeStartElement(QStringLiteral("g"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("subregions"));
        xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("#c8dcf0"));
        xml.writeAttribute(QStringLiteral("stroke"), QStringLiteral("#3070c0"));
        xml.writeAttribute(QStringLiteral("stroke-width"), QStringLiteral("1"));
        for (const DrawnSubregion &s : drawing.subregions) {
            xml.writeEmptyElement(QStringLiteral("path"));
            xml.writeAttribute(QStringLiteral("class"), QStringLiteral("subregion"));
            xml.writeAttribute(QStringLiteral("data-index"), QString::number(s.letter));
            if (s.letterCharacter)
                xml.writeAttribute(QStringLiteral("data-letter"), model::codePointToString(s.letterCharacter));
            xml.writeAttribute(QStringLiteral("fill-rule"), s.path.fillRule() == Qt::OddEvenFill ? QStringLiteral("evenodd") : QStringLiteral("nonzero"));
            xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(s.path)));
        }
        xml.writeEndElement();
    }
    if (options.layers.glyphs && !drawing.excluded.isEmpty()) {
        xml.writeStartElement(QStringLiteral("g"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("excluded"));
        xml.writeEmptyElement(QStringLiteral("path"));
        xml.writeAttribute(QStringLiteral("class"), QStringLiteral("excluded"));
        xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("#000000"));
        xml.writeAttribute(QStringLiteral("fill-rule"), QStringLiteral("evenodd"));
        xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(drawing.excluded)));
        xml.writeEndElement();
    }
    if (options.layers.glyphs) {
        xml.writeStartElement(QStringLiteral("g"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("glyphs"));
        for (const DrawnGlyph &g : drawing.glyphs) {
            if (g.paths.size() == 1) {
                // The common case, one filled outline: the element itself is the glyph.
                xml.writeEmptyElement(QStringLiteral("path"));
                writeGlyphAttributes(xml, g);
                writePaintAttributes(xml, g.paths.first());
                xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(g.paths.first().path)));
                continue;
            }
            xml.writeStartElement(QStringLiteral("g"));
            writeGlyphAttributes(xml, g);
            for (const stages::StyledPath &p : g.paths) {
                xml.writeEmptyElement(QStringLiteral("path"));
                writePaintAttributes(xml, p);
                xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(p.path)));
            }
            xml.writeEndElement();
        }
        xml.writeEndElement();
    }
    xml.writeEndElement(); // svg
    xml.writeEndDocument();
    return out;
}

bool writeSvg(const Drawing &drawing, const SvgOptions &options, const QString &fileName, QString *error)
{
    return writeFileAtomically(fileName, svgDocument(drawing, options), error);
}

} // namespace callipack::io
