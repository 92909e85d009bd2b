// SPDX-License-Identifier: GPL-3.0-or-later
#include "engraving_style.h"

#include <callipack/stages/parameters.h>
#include <callipack/stages/stage_error.h>
#include <callipack/stages/style_helpers.h>

#include <cmath>

namespace callipack::style {

namespace {

const QString kId = QStringLiteral("style-engraving");

/// Dots in a glyph at most: each is an ellipse of 13 path elements, so this stays well under the
/// host's 1,000,000 elements a glyph (io/drawing.h).
constexpr int kMaxDots = 60000;

double number(const QVariantMap &parameters, const QString &name, double fallback, double minimum, double maximum)
{
    return stages::numberParameter(parameters, name, fallback, minimum, maximum, kId);
}

/// Points a glyph's wavy hatch lines may have at most, well under the host's 1,000,000 path
/// elements a glyph (io/drawing.h).
constexpr double kMaxWavePoints = 400000;

/// One stroked path of the hatch lines of `area` (the glyph's area already shrunk by half the
/// width) at `angle`, drawn `width` wide. With `wave` > 0 the lines are sine waves across the
/// hatching direction (amplitude wave × 2 spacings, wavelength 10 spacings, in phase with the
/// drawing so neighbouring glyphs' waves continue and no two lines cross), cut to the area.
stages::StyledPath hatching(const QPainterPath &area, double spacing, double angle, double width, double phase,
                            double wave, const QColor &color)
{
    stages::StyledPath lines;
    lines.stroke = color;
    lines.strokeWidth = width;
    lines.cap = Qt::FlatCap;
    lines.join = Qt::RoundJoin;
    if (wave <= 0.0) {
        for (const QLineF &line : stages::hatchLines(area, spacing, angle, phase)) {
            if (line.length() < 0.5 * width)
                continue; // a crumb where a line grazes a corner
            lines.path.moveTo(line.p1());
            lines.path.lineTo(line.p2());
        }
        return lines;
    }
    const double amplitude = 2.0 * wave * spacing, wavelength = 10.0 * spacing;
    const double step = std::max(0.5, wavelength / 24.0);
    // Straight lines across the whole box, a wave's height beyond it, then waved and cut.
    const QRectF box = area.boundingRect().adjusted(-amplitude - 1, -amplitude - 1, amplitude + 1, amplitude + 1);
    QPainterPath extent;
    extent.addRect(box);
    const QVector<QLineF> straight = stages::hatchLines(extent, spacing, angle, phase);
    double points = 0.0;
    for (const QLineF &line : straight)
        points += line.length() / step;
    if (points > kMaxWavePoints)
        throw stages::StageError(QStringLiteral("a wave of %1 at a spacing of %2 px needs about %3 points in this glyph, more than %4")
                                     .arg(wave).arg(spacing).arg(points, 0, 'f', 0).arg(kMaxWavePoints, 0, 'f', 0));
    constexpr double kTau = 6.28318530717958647692;
    QVector<QPolygonF> waves;
    waves.reserve(straight.size());
    for (const QLineF &line : straight) {
        const QPointF d = (line.p2() - line.p1()) / line.length();
        const QPointF n(-d.y(), d.x());
        QPolygonF w;
        const int count = int(std::ceil(line.length() / step));
        for (int k = 0; k <= count; ++k) {
            const QPointF p = line.p1() + d * (line.length() * k / count);
            w << p + n * (amplitude * std::sin(kTau * QPointF::dotProduct(p, d) / wavelength));
        }
        waves << w;
    }
    for (const QPolygonF &piece : stages::clipPolylines(waves, area)) {
        double length = 0.0;
        for (int i = 0; i + 1 < piece.size(); ++i)
            length += QLineF(piece[i], piece[i + 1]).length();
        if (length < 0.5 * width)
            continue;
        lines.path.addPolygon(piece);
    }
    return lines;
}

} // namespace

QVector<stages::StyledPath> EngravingStyle::render(const stages::StyleInput &input, const QVariantMap &parameters) const
{
    const QColor color = stages::colorParameter(parameters, QStringLiteral("color"), QStringLiteral("#000000"), kId);
    const QString pattern = parameters.value(QStringLiteral("pattern"), QStringLiteral("hatch")).toString();
    if (pattern != QLatin1String("hatch") && pattern != QLatin1String("cross-hatch") && pattern != QLatin1String("stipple"))
        throw stages::StageError(QStringLiteral("%1: \"pattern\" must be hatch, cross-hatch or stipple, not \"%2\"").arg(kId, pattern));
    const double spacing = number(parameters, QStringLiteral("spacing"), 3.0, 1.0, 200.0);
    const double angle = number(parameters, QStringLiteral("angle"), 45.0, -180.0, 180.0);
    const double width = number(parameters, QStringLiteral("width"), 1.2, 0.1, 50.0);
    const double jitter = number(parameters, QStringLiteral("jitter"), 0.3, 0.0, 1.0);
    const double wave = number(parameters, QStringLiteral("wave"), 0.0, 0.0, 1.0);
    const bool outline = parameters.value(QStringLiteral("outline"), true).toBool();
    const quint32 seed = quint32(qint64(number(parameters, QStringLiteral("seed"), 0, 0, 2147483647.0)));

    const QPainterPath area = stages::inkArea(input);
    if (area.isEmpty())
        return {};
    // One stream per pass, so turning the outline on or off does not redraw the marks.
    stages::StyleRandom hatchRandom(input.seed, seed, 1), dotRandom(input.seed, seed, 2);

    QVector<stages::StyledPath> out;
    // The marks' centre lines stay inside the area shrunk by half a width, so no ink leaves it;
    // the outline is that shrunk area's edge stroked one width wide (its ink from the glyph's
    // edge inwards), which needs no boolean operation on the dense warped outline.
    const QPainterPath inner = stages::insetArea(area, width / 2.0);
    if (inner.isEmpty()) {
        // A glyph thinner than one mark is all edge: filled, so no letter vanishes.
        stages::StyledPath solid;
        solid.path = area;
        solid.fill = color;
        return {solid};
    }
    if (outline) {
        stages::StyledPath band;
        band.path = inner;
        band.stroke = color;
        band.strokeWidth = width;
        band.join = Qt::RoundJoin;
        out << band;
    }

    try {
        if (pattern == QLatin1String("stipple")) {
            // Dots up to (1 + jitter / 2) × width / 2 in radius, centres at least `spacing` apart,
            // inside the area shrunk by the largest radius.
            const double largest = 0.5 * width * (1.0 + 0.5 * jitter);
            const QVector<QPointF> points =
                stages::samplePointsInside(stages::insetArea(area, largest), spacing, dotRandom, kMaxDots);
            stages::StyledPath dots;
            dots.path.setFillRule(Qt::WindingFill); // touching dots are one ink
            for (const QPointF &p : points) {
                const double r = 0.5 * width * (1.0 + 0.5 * jitter * dotRandom.uniform(-1.0, 1.0));
                dots.path.addEllipse(p, r, r);
            }
            dots.fill = color;
            if (!dots.path.isEmpty())
                out << dots;
        } else {
            const QVector<double> angles = pattern == QLatin1String("cross-hatch") ? QVector<double>{angle, angle + 90.0}
                                                                                 : QVector<double>{angle};
            for (const double a : angles) {
                // Jitter turns each glyph's lines a little and shifts them across; without it the
                // lines of neighbouring glyphs continue each other (hatchLines anchors them to
                // the drawing).
                const double turned = a + 7.5 * jitter * hatchRandom.uniform(-1.0, 1.0);
                const double phase = 0.5 + 0.5 * jitter * hatchRandom.uniform(-1.0, 1.0);
                const stages::StyledPath lines = hatching(inner, spacing, turned, width, phase, wave, color);
                if (!lines.path.isEmpty())
                    out << lines;
            }
        }
    } catch (const stages::StageError &e) {
        throw stages::StageError(QStringLiteral("%1: %2 (use a larger spacing)").arg(kId, e.message()));
    }
    return out;
}

} // namespace callipack::style
