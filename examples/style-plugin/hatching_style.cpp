// SPDX-License-Identifier: GPL-3.0-or-later
// An example Callipack rendering style in one file: parallel hatch lines clipped to the glyph.
// Everything it uses comes from the installed SDK (find_package(Callipack), Callipack::Core).
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/parameters.h>
#include <callipack/stages/render_style.h>

#include <QLineF>
#include <QObject>

#include <algorithm>
#include <cmath>

namespace hatching {

namespace {

double number(const QVariantMap &parameters, const char *name, double fallback, double minimum,
              double maximum)
{
    const QString key = QString::fromLatin1(name);
    bool ok = false;
    const double value = parameters.value(key, fallback).toDouble(&ok);
    if (!ok || !std::isfinite(value) || value < minimum || value > maximum)
        throw callipack::stages::StageError(
            QStringLiteral("style-hatching: \"%1\" must be a number in [%2, %3]")
                .arg(key).arg(minimum).arg(maximum));
    return value;
}

/// The stretches of the line p + t·d that lie inside the contours (odd-even rule), as t pairs.
QVector<QPair<double, double>> insideSpans(const QVector<QPolygonF> &contours, QPointF p, QPointF d)
{
    QVector<double> hits;
    const QPointF n(-d.y(), d.x());
    for (const QPolygonF &contour : contours)
        for (int i = 0; i < contour.size(); ++i) {
            const QPointF a = contour[i], b = contour[(i + 1) % contour.size()];
            const double sa = QPointF::dotProduct(a - p, n), sb = QPointF::dotProduct(b - p, n);
            if ((sa < 0) == (sb < 0))
                continue; // the edge does not cross the line (half-open: no double counting)
            const QPointF x = a + (b - a) * (sa / (sa - sb));
            hits << QPointF::dotProduct(x - p, d);
        }
    std::sort(hits.begin(), hits.end());
    QVector<QPair<double, double>> spans;
    for (int i = 0; i + 1 < hits.size(); i += 2)
        spans.append({hits[i], hits[i + 1]});
    return spans;
}

} // namespace

/// Hatching: straight strokes every "spacing" px at "angle", clipped to the glyph ∩ subregion.
class HatchingStyle : public QObject, public callipack::stages::RenderStyle
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_RENDERSTYLE_IID FILE "style_hatching.json")
    Q_INTERFACES(callipack::stages::RenderStyle)

public:
    /// One stroked path of hatch lines (two when cross-hatching), each line shortened by half the
    /// width at its ends so the ink stays inside the glyph and its subregion.
    QVector<callipack::stages::StyledPath> render(const callipack::stages::StyleInput &input,
                                                  const QVariantMap &parameters) const override
    {
        const QColor color = callipack::stages::parameterColor(
            parameters.value(QStringLiteral("color"), QStringLiteral("#000000")));
        if (!color.isValid())
            throw callipack::stages::StageError(
                QStringLiteral("style-hatching: \"color\" must be #rrggbb or #rrggbbaa"));
        const double spacing = number(parameters, "spacing", 4.0, 0.5, 200.0);
        const double angle = number(parameters, "angle", 45.0, -180.0, 180.0);
        const double width = number(parameters, "width", 1.2, 0.05, 50.0);
        const bool cross = parameters.value(QStringLiteral("cross"), false).toBool();

        QPainterPath region = input.glyph;
        region.setFillRule(Qt::OddEvenFill);
        if (!input.subregion.isEmpty())
            region = region.intersected(input.subregion);
        if (region.isEmpty())
            return {};
        const QVector<QPolygonF> contours = callipack::geometry::flattenPath(region, 0.1);
        const QRectF box = region.boundingRect();
        const double radius = std::hypot(box.width(), box.height()) / 2.0;

        QVector<callipack::stages::StyledPath> out;
        for (const double degrees : cross ? QVector<double>{angle, angle + 90.0}
                                          : QVector<double>{angle}) {
            const double a = degrees * 3.14159265358979323846 / 180.0;
            const QPointF d(std::cos(a), -std::sin(a)); // counter-clockwise on screen (y down)
            const QPointF n(-d.y(), d.x());
            callipack::stages::StyledPath lines;
            for (double offset = -radius + spacing / 2; offset < radius; offset += spacing) {
                const QPointF p = box.center() + n * offset;
                for (const auto &span : insideSpans(contours, p, d)) {
                    if (span.second - span.first <= width)
                        continue;
                    lines.path.moveTo(p + d * (span.first + width / 2));
                    lines.path.lineTo(p + d * (span.second - width / 2));
                }
            }
            if (lines.path.isEmpty())
                continue;
            lines.stroke = color;
            lines.strokeWidth = width;
            lines.cap = Qt::FlatCap;
            out << lines;
        }
        return out;
    }
};

} // namespace hatching

#include "hatching_style.moc"
