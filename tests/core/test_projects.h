// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small projects built in code for the core suites: every part of the model filled in.
#include <callipack/io/drawing.h>
#include <callipack/model/project.h>

#include <QPainter>

#include <limits>

namespace callipack::tests {

/// A 64×48 container with a filled ellipse inside.
inline QImage ellipseContainer(int w = 64, int h = 48)
{
    QImage image(w, h, QImage::Format_Grayscale8);
    image.fill(255);
    QPainter p(&image);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    p.drawEllipse(QRectF(4, 4, w - 8, h - 8));
    p.end();
    return model::normalizedContainer(image);
}

/// A project in which every field differs from its default.
inline model::ProjectData richProject()
{
    using namespace callipack::model;
    ProjectData d;
    QImage photo(64, 48, QImage::Format_RGB32);
    for (int y = 0; y < photo.height(); ++y)
        for (int x = 0; x < photo.width(); ++x)
            photo.setPixel(x, y, qRgb(x * 4, y * 5, (x + y) % 256));
    d.sourceImage = photo;
    d.strokes = {Stroke{Stroke::Kind::Foreground, 6.5, QPolygonF({{10, 10}, {20, 12.25}, {30, 14}})},
                 Stroke{Stroke::Kind::Background, 3, QPolygonF({{1, 1}, {60, 2}})}};
    QImage mask(64, 48, QImage::Format_Grayscale8);
    mask.fill(0);
    for (int y = 8; y < 40; ++y)
        for (int x = 8; x < 56; ++x)
            mask.scanLine(y)[x] = 255;
    d.objectMask = mask;
    d.containerSettings = ContainerSettings{3.5, 140};
    d.container = ellipseContainer();
    d.letters = lettersForText(QStringLiteral("añ\U0001D49C"));
    d.letters[1].seed = Seed{QPointF(31.5, 22.125), -15.0, 0.3};
    d.letters[2].style.styleId = QStringLiteral("style-rough");
    d.letters[2].style.parameters = {{QStringLiteral("amplitude"), 1.5}, {QStringLiteral("color"), QStringLiteral("#ff0000")},
                                     {QStringLiteral("closed"), true}};
    d.letters[2].style.guideCurves = {QPolygonF({{1, 2}, {3, 4}, {5, 7}})};
    d.constraints = {ConstraintCurve{ConstraintCurve::Kind::ForcedCluster, QPolygonF({{10, 10}, {20, 10}, {15, 20}})},
                     ConstraintCurve{ConstraintCurve::Kind::Exclusion, QPolygonF({{40, 10}, {50, 10}, {45, 20}, {41, 19}})},
                     ConstraintCurve{ConstraintCurve::Kind::Exclusion, QPolygonF({{2, 40}, {8, 40}, {5, 47}}), true}};
    QPainterPath region;
    region.moveTo(5, 5);
    region.cubicTo(10, 2, 20, 2, 25, 5);
    region.lineTo(25, 30);
    region.closeSubpath();
    d.subregions = {Subregion{0, region}, Subregion{2, QPainterPath(QPointF(30, 30))}};
    d.subregions[1].path.lineTo(40, 30);
    d.subregions[1].path.lineTo(40, 40);
    d.subregions[1].path.closeSubpath();
    WarpedGlyph g;
    g.letter = 1;
    g.chosen = GlyphCandidate{QStringLiteral("DejaVu Serif"), U'Ñ', 17, MatchCosts{0.25, 0.125, 0.5, 0.275}, false, QString(), {}, {}};
    g.sampleCount = 100;
    QPainterPath outline;
    outline.addEllipse(QRectF(20, 10, 10, 12));
    outline.addEllipse(QRectF(23, 13, 4, 6));
    outline.setFillRule(Qt::OddEvenFill);
    g.outline = outline;
    g.handEdited = true;
    g.candidates = {g.chosen, GlyphCandidate{QStringLiteral("URW Bookman"), U'ñ', 3, MatchCosts{0.3, 0.2, 0.6, 0.34}, true, QStringLiteral("warp-spine"), {}, {}}};
    // Δ over every shift (Fig. 9, version 4): one shift folded and not scored.
    for (int k = 0; k < g.sampleCount; ++k) {
        g.candidates[1].shiftCosts.append(k == 40 ? std::numeric_limits<double>::quiet_NaN() : 0.34 + 0.001 * ((k * 37) % 100));
        g.candidates[1].shiftRanks.append(k == 40 ? '3' : k > 90 ? '2' : '0');
    }
    d.glyphs = {g};
    d.typefaces = {QStringLiteral("DejaVu Serif"), QStringLiteral("URW Bookman")};
    d.tryUpperCase = false;
    d.stageParameters = {{QStringLiteral("subdivide-levelset"), {{QStringLiteral("iterations"), 12}}},
                         {QStringLiteral("match-shapecontext"), {{QStringLiteral("alpha"), 0.5}}}};
    return d;
}

/// A 64×48 drawing: a ring glyph (odd-even hole), a two-stroke glyph, one subregion.
inline io::Drawing sampleDrawing()
{
    io::Drawing d;
    d.size = QSize(64, 48);
    d.container = tests::ellipseContainer();
    QPainterPath ring;
    ring.addEllipse(QRectF(10, 10, 20, 20));
    ring.addEllipse(QRectF(15, 15, 10, 10));
    ring.setFillRule(Qt::OddEvenFill);
    io::DrawnGlyph o;
    o.letter = 0;
    o.letterCharacter = U'o';
    o.glyphCharacter = U'O';
    o.fontFamily = QStringLiteral("DejaVu Serif");
    o.warped = true;
    o.paths = {stages::StyledPath{ring, QColor(Qt::black), QColor(), 1.0, Qt::RoundCap, Qt::RoundJoin}};
    io::DrawnGlyph l;
    l.letter = 1;
    l.letterCharacter = U'&';
    l.glyphCharacter = U'&';
    l.fontFamily = QStringLiteral("A \"quoted\" <font>");
    QPainterPath stroke1(QPointF(40, 10));
    stroke1.lineTo(40, 38);
    QPainterPath stroke2(QPointF(50, 10));
    stroke2.cubicTo(52, 20, 48, 30, 50, 38);
    l.paths = {stages::StyledPath{stroke1, QColor(), QColor(Qt::black), 3.0, Qt::FlatCap, Qt::MiterJoin},
               stages::StyledPath{stroke2, QColor(), QColor(Qt::black), 3.0, Qt::RoundCap, Qt::RoundJoin}};
    d.glyphs = {o, l};
    QPainterPath region;
    region.addRect(5, 5, 30, 30);
    d.subregions = {io::DrawnSubregion{0, U'o', region}};
    return d;
}


} // namespace callipack::tests
