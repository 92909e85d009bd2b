// SPDX-License-Identifier: GPL-3.0-or-later
#include "streamlines_style.h"

#include "direction_field.h"
#include "streamline_tracer.h"

#include <callipack/stages/parameters.h>

#include <QLineF>

#include <cmath>

namespace callipack::style {

namespace {

double numberParameter(const QVariantMap &parameters, const QString &name, double fallback,
                       double minimum, double maximum)
{
    return stages::numberParameter(parameters, name, fallback, minimum, maximum, QStringLiteral("style-streamlines"));
}

QString choiceParameter(const QVariantMap &parameters, const QString &name, const QString &fallback,
                        const QStringList &choices)
{
    const QString value = parameters.value(name, fallback).toString();
    if (!choices.contains(value))
        throw stages::StageError(QStringLiteral("style-streamlines: \"%1\" must be one of %2, not "
                                                "\"%3\"")
                                     .arg(name, choices.join(QStringLiteral(", ")), value));
    return value;
}

/// Appends the stretch of `line` between arc lengths a and b (cumulative lengths `arcs`) to path.
void appendStretch(QPainterPath &path, const QPolygonF &line, const QVector<double> &arcs,
                   double a, double b)
{
    const auto pointAt = [&](double s) {
        const auto it = std::lower_bound(arcs.begin(), arcs.end(), s);
        const int i = std::clamp(int(it - arcs.begin()), 1, int(line.size()) - 1);
        const double length = arcs[i] - arcs[i - 1];
        const double u = length > 0 ? std::clamp((s - arcs[i - 1]) / length, 0.0, 1.0) : 0.0;
        return line[i - 1] + (line[i] - line[i - 1]) * u;
    };
    path.moveTo(pointAt(a));
    // Interior points every ~1 px keep the curve smooth without bloating the file.
    double last = a;
    for (int i = 0; i < line.size(); ++i)
        if (arcs[i] > a && arcs[i] < b && (arcs[i] - last >= 1.0)) {
            path.lineTo(line[i]);
            last = arcs[i];
        }
    path.lineTo(pointAt(b));
}

} // namespace

QVector<stages::StyledPath> StreamlinesStyle::render(const stages::StyleInput &input,
                                                     const QVariantMap &parameters) const
{
    const QColor color = stages::colorParameter(parameters, QStringLiteral("color"), QStringLiteral("#000000"),
                                                QStringLiteral("style-streamlines"));
    const double width = numberParameter(parameters, QStringLiteral("width"), 1.6, 0.05, 50.0);
    StreamlineSettings settings;
    settings.separation = numberParameter(parameters, QStringLiteral("d_sep"), 4.0, 0.5, 200.0);
    settings.testFraction = numberParameter(parameters, QStringLiteral("d_test"), 0.5, 0.05, 1.0);
    settings.step = numberParameter(parameters, QStringLiteral("step"), 0.5, 0.05, 20.0);
    settings.minLength =
        numberParameter(parameters, QStringLiteral("min_length"), 6.0, 0.0, 1000.0);
    settings.rk4 = choiceParameter(parameters, QStringLiteral("integrator"), QStringLiteral("rk4"),
                                   {QStringLiteral("rk2"), QStringLiteral("rk4")})
        == QLatin1String("rk4");
    settings.margin = width / 2;
    settings.deadline = input.deadline;
    const double taper = numberParameter(parameters, QStringLiteral("taper"), 6.0, 0.0, 200.0);
    const RbfKernel kernel = *rbfKernelFromName(choiceParameter(
        parameters, QStringLiteral("kernel"), QStringLiteral("thin-plate"),
        {QStringLiteral("gaussian"), QStringLiteral("thin-plate"), QStringLiteral("multiquadric")}));
    const double kernelScale =
        numberParameter(parameters, QStringLiteral("kernel_scale"), 40.0, 0.5, 10000.0);

    if (input.glyph.isEmpty())
        return {};
    const double axis = principalAxisAngle(input.glyph);
    const DirectionField field = DirectionField::fromGuides(
        input.guideCurves, kernel, kernelScale, 2.0 * settings.separation, axis);
    const StreamlineDomain domain(input.glyph, input.subregion, settings.margin);
    const QVector<QPolygonF> lines = traceStreamlines(field, domain, settings);

    // Tapering stays vector: each end is cut into short stretches stroked at decreasing widths
    // (round caps join them), one path per width level; the bodies share one full-width path.
    constexpr int kLevels = 4;
    QPainterPath body;
    QPainterPath ends[kLevels];
    for (const QPolygonF &line : lines) {
        QVector<double> arcs(line.size(), 0.0);
        for (int i = 1; i < line.size(); ++i)
            arcs[i] = arcs[i - 1] + QLineF(line[i - 1], line[i]).length();
        const double length = arcs.last();
        const double t = std::min(taper, length / 2);
        if (t <= 0.0) {
            appendStretch(body, line, arcs, 0.0, length);
            continue;
        }
        if (length - 2 * t > 1e-6)
            appendStretch(body, line, arcs, t, length - t);
        for (int k = 0; k < kLevels; ++k) {
            const double a = t * k / kLevels, b = t * (k + 1) / kLevels;
            appendStretch(ends[k], line, arcs, a, b);
            appendStretch(ends[k], line, arcs, length - b, length - a);
        }
    }
    QVector<stages::StyledPath> out;
    const auto addPath = [&](const QPainterPath &path, double strokeWidth) {
        if (path.isEmpty())
            return;
        stages::StyledPath styled;
        styled.path = path;
        styled.stroke = color;
        styled.strokeWidth = strokeWidth;
        styled.cap = Qt::RoundCap;
        styled.join = Qt::RoundJoin;
        out << styled;
    };
    addPath(body, width);
    for (int k = kLevels - 1; k >= 0; --k)
        addPath(ends[k], width * (k + 1) / (kLevels + 1));
    if (out.isEmpty()) {
        // No streamline fits (a glyph narrower than the lines' spacing): the letter is filled
        // instead of vanishing from the drawing.
        stages::StyledPath filled;
        filled.path = input.glyph;
        filled.fill = color;
        out << filled;
    }
    return out;
}

} // namespace callipack::style
