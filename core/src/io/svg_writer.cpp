// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/image_io.h>
#include <callipack/io/svg_writer.h>

#include <QXmlStreamWriter>

#include <optional>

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

/// `text` with what XML 1.0 cannot hold (unpaired surrogates, control characters other than
/// tab and line breaks, U+FFFE, U+FFFF) replaced by U+FFFD: the last line that keeps an export
/// well-formed whatever a font name or a plugin hands over (issue 19, item 9; the readers
/// refuse such text earlier with a message).
QString xmlSafe(const QString &text)
{
    QString out;
    out.reserve(text.size());
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char16_t c = text.at(i).unicode();
        if (QChar::isHighSurrogate(c) && i + 1 < text.size() && QChar::isLowSurrogate(text.at(i + 1).unicode())) {
            out += text.at(i);
            out += text.at(++i);
        } else if (QChar::isSurrogate(c) || (c < 0x20 && c != u'\t' && c != u'\n' && c != u'\r') || c == 0xFFFE
                   || c == 0xFFFF) {
            out += QChar(QChar::ReplacementCharacter);
        } else {
            out += text.at(i);
        }
    }
    return out;
}

void writeGlyphAttributes(QXmlStreamWriter &xml, const DrawnGlyph &g)
{
    xml.writeAttribute(QStringLiteral("class"), QStringLiteral("glyph"));
    xml.writeAttribute(QStringLiteral("data-index"), QString::number(g.letter));
    xml.writeAttribute(QStringLiteral("data-letter"), xmlSafe(model::codePointToString(g.letterCharacter) + g.marks));
    xml.writeAttribute(QStringLiteral("data-word"), QString::number(g.word));
    xml.writeAttribute(QStringLiteral("data-line"), QString::number(g.line));
    xml.writeAttribute(QStringLiteral("data-glyph"), xmlSafe(model::codePointToString(g.glyphCharacter) + g.marks));
    xml.writeAttribute(QStringLiteral("data-font"), xmlSafe(g.fontFamily));
    xml.writeAttribute(QStringLiteral("data-warped"), g.warped ? QStringLiteral("true") : QStringLiteral("false"));
}

/// A path coordinate: two decimals (a hundredth of a container pixel).
QByteArray formatPathNumber(double v)
{
    return detail::formatNumber(v, 2);
}

} // namespace

QByteArray svgPathData(const QPainterPath &path, bool axisLines)
{
    // Compact but plain absolute path data, as Inkscape's own "optimised" output minus the
    // relative coordinates: absolute x y pairs (a reader that only collects numbers still gets
    // the points), two decimals (a hundredth of a container pixel), a command letter only when
    // the command changes, no space next to a letter or before a minus sign, and no closing line
    // segment that Z draws anyway (issue 18: exports at least 3 times smaller). With
    // `axisLines`, a horizontal or vertical line is H x or V y (the container's pixel runs).
    QByteArray d;
    char command = 0;
    QByteArray atX, atY; // the current point as written
    auto number = [&](const QByteArray &n) {
        if (!d.isEmpty() && !n.startsWith('-') && d.back() != command)
            d += ' ';
        d += n;
    };
    auto letter = [&](char c) {
        if (c != command || c == 'M') {
            d += c;
            command = c;
        }
    };
    auto put = [&](char c, std::initializer_list<QPointF> points) {
        letter(c);
        for (QPointF p : points) {
            atX = formatPathNumber(p.x());
            atY = formatPathNumber(p.y());
            number(atX);
            number(atY);
        }
    };
    QPointF start;
    std::optional<QPointF> pendingLine; // held back: dropped if the subpath closes on it
    auto flushLine = [&] {
        if (pendingLine) {
            const QByteArray x = formatPathNumber(pendingLine->x()), y = formatPathNumber(pendingLine->y());
            if (axisLines && y == atY) {
                letter('H');
                number(x);
                atX = x;
            } else if (axisLines && x == atX) {
                letter('V');
                number(y);
                atY = y;
            } else {
                put('L', {*pendingLine});
            }
        }
        pendingLine.reset();
    };
    detail::visitPath(path, {[&](QPointF p) {
                                 flushLine();
                                 put('M', {p});
                                 start = p;
                             },
                             [&](QPointF p) {
                                 flushLine();
                                 pendingLine = p;
                             },
                             [&](QPointF c1, QPointF c2, QPointF p) {
                                 flushLine();
                                 put('C', {c1, c2, p});
                             },
                             [&] {
                                 if (pendingLine && formatPathNumber(pendingLine->x()) == formatPathNumber(start.x())
                                     && formatPathNumber(pendingLine->y()) == formatPathNumber(start.y()))
                                     pendingLine.reset();
                                 flushLine();
                                 d += 'Z';
                                 command = 'Z';
                                 atX = formatPathNumber(start.x());
                                 atY = formatPathNumber(start.y());
                             }});
    flushLine();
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
    xml.writeNamespace(QStringLiteral("http://www.w3.org/1999/xlink"), QStringLiteral("xlink"));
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
    xml.writeTextElement(QStringLiteral("title"), QStringLiteral("Calligraphic packing of \u201c%1\u201d").arg(xmlSafe(word)));
    xml.writeTextElement(QStringLiteral("desc"), QStringLiteral("Made with Callipack"));

    if (options.background.isValid()) {
        xml.writeEmptyElement(QStringLiteral("rect"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("background"));
        xml.writeAttribute(QStringLiteral("width"), w);
        xml.writeAttribute(QStringLiteral("height"), h);
        xml.writeAttribute(QStringLiteral("fill"), colorName(options.background));
    }
    // The excluded part (the container inside the exclusion curves) is the container's own
    // outline clipped to those curves: the outline is written once, the excluded part refers
    // to it (a clone in Inkscape and Illustrator) instead of tracing the same legs again.
    const bool containerLayer = options.layers.container && !drawing.container.isNull();
    const bool excludedLayer = options.layers.glyphs && !drawing.excluded.isEmpty();
    const bool clipExcluded = excludedLayer && !drawing.exclusionAreas.isEmpty() && !drawing.container.isNull();
    const QString outline = clipExcluded || containerLayer ? QString::fromLatin1(svgPathData(containerPath(drawing.container), true))
                                                           : QString();
    if (clipExcluded) {
        xml.writeStartElement(QStringLiteral("defs"));
        xml.writeStartElement(QStringLiteral("clipPath"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("exclusion-curves"));
        xml.writeAttribute(QStringLiteral("clipPathUnits"), QStringLiteral("userSpaceOnUse"));
        for (const QPolygonF &polygon : drawing.exclusionAreas) {
            QPainterPath area;
            area.addPolygon(polygon);
            area.closeSubpath();
            xml.writeEmptyElement(QStringLiteral("path"));
            xml.writeAttribute(QStringLiteral("clip-rule"), QStringLiteral("evenodd"));
            xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(area)));
        }
        xml.writeEndElement(); // clipPath
        if (!containerLayer) {
            xml.writeEmptyElement(QStringLiteral("path"));
            xml.writeAttribute(QStringLiteral("id"), QStringLiteral("container-outline"));
            xml.writeAttribute(QStringLiteral("fill-rule"), QStringLiteral("evenodd"));
            xml.writeAttribute(QStringLiteral("d"), outline);
        }
        xml.writeEndElement(); // defs
    }
    if (containerLayer) {
        xml.writeStartElement(QStringLiteral("g"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("container"));
        xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("#e0e0e0"));
        xml.writeEmptyElement(QStringLiteral("path"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("container-outline"));
        xml.writeAttribute(QStringLiteral("class"), QStringLiteral("container"));
        xml.writeAttribute(QStringLiteral("fill-rule"), QStringLiteral("evenodd"));
        xml.writeAttribute(QStringLiteral("d"), outline);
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
                xml.writeAttribute(QStringLiteral("data-letter"), xmlSafe(model::codePointToString(s.letterCharacter)));
            xml.writeAttribute(QStringLiteral("fill-rule"), s.path.fillRule() == Qt::OddEvenFill ? QStringLiteral("evenodd") : QStringLiteral("nonzero"));
            xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(s.path)));
        }
        xml.writeEndElement();
    }
    if (excludedLayer) {
        xml.writeStartElement(QStringLiteral("g"));
        xml.writeAttribute(QStringLiteral("id"), QStringLiteral("excluded"));
        if (clipExcluded) {
            xml.writeEmptyElement(QStringLiteral("use"));
            xml.writeAttribute(QStringLiteral("class"), QStringLiteral("excluded"));
            xml.writeAttribute(QStringLiteral("http://www.w3.org/1999/xlink"), QStringLiteral("href"), QStringLiteral("#container-outline"));
            xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("#000000"));
            xml.writeAttribute(QStringLiteral("clip-path"), QStringLiteral("url(#exclusion-curves)"));
        } else {
            xml.writeEmptyElement(QStringLiteral("path"));
            xml.writeAttribute(QStringLiteral("class"), QStringLiteral("excluded"));
            xml.writeAttribute(QStringLiteral("fill"), QStringLiteral("#000000"));
            xml.writeAttribute(QStringLiteral("fill-rule"), QStringLiteral("evenodd"));
            xml.writeAttribute(QStringLiteral("d"), QString::fromLatin1(svgPathData(drawing.excluded)));
        }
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
