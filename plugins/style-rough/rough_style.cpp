// SPDX-License-Identifier: GPL-3.0-or-later
#include "rough_style.h"

#include <callipack/geometry/path_utils.h>
#include <callipack/stages/parameters.h>

#include <QLineF>

#include <algorithm>
#include <cmath>

namespace callipack::style {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A 32-bit integer hash (lowbias32): lattice values depend only on their coordinates and seed.
quint32 hash32(quint32 x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

/// Lattice value in [-1, 1] for (seed, contour, octave, index).
double latticeValue(quint32 seed, int contour, int octave, int index)
{
    quint32 h = hash32(seed ^ 0x9e3779b9U);
    h = hash32(h ^ quint32(contour) * 0x85ebca6bU);
    h = hash32(h ^ quint32(octave) * 0xc2b2ae35U);
    h = hash32(h ^ quint32(index));
    return double(h) / double(0xffffffffU) * 2.0 - 1.0;
}

/// Periodic 1-D value noise along a closed contour: `cells` lattice points around it, cosine
/// interpolation between them, so the displacement closes up without a seam. t in [0, 1).
double periodicNoise(double t, int cells, quint32 seed, int contour, int octave)
{
    const double x = t * cells;
    const int i0 = int(std::floor(x));
    const double f = x - i0;
    const int a = ((i0 % cells) + cells) % cells;
    const int b = (a + 1) % cells;
    const double w = (1.0 - std::cos(f * kPi)) * 0.5;
    return latticeValue(seed, contour, octave, a) * (1.0 - w)
         + latticeValue(seed, contour, octave, b) * w;
}

/// Points every ~`spacing` along a closed polygon, with their arc length fractions.
QPolygonF resampleClosed(const QPolygonF &polygon, double spacing, QVector<double> *fractions)
{
    const int n = polygon.size();
    QVector<double> cumulative(n + 1, 0.0);
    for (int i = 0; i < n; ++i)
        cumulative[i + 1] = cumulative[i] + QLineF(polygon[i], polygon[(i + 1) % n]).length();
    const double perimeter = cumulative[n];
    QPolygonF out;
    fractions->clear();
    if (perimeter <= 0.0)
        return out;
    const int count = std::max(8, int(std::ceil(perimeter / spacing)));
    int segment = 0;
    for (int k = 0; k < count; ++k) {
        const double s = perimeter * k / count;
        while (segment < n - 1 && cumulative[segment + 1] < s)
            ++segment;
        const double length = cumulative[segment + 1] - cumulative[segment];
        const double u = length > 0.0 ? (s - cumulative[segment]) / length : 0.0;
        const QPointF a = polygon[segment];
        const QPointF b = polygon[(segment + 1) % n];
        out << a + (b - a) * u;
        fractions->append(s / perimeter);
    }
    return out;
}

double numberParameter(const QVariantMap &parameters, const QString &name, double fallback,
                       double minimum, double maximum)
{
    return stages::numberParameter(parameters, name, fallback, minimum, maximum, QStringLiteral("style-rough"));
}

} // namespace

QPainterPath roughOutline(const QPainterPath &glyph, double amplitude, double wavelength,
                          int octaves, quint32 seed)
{
    QPainterPath out;
    out.setFillRule(Qt::OddEvenFill);
    const QVector<QPolygonF> contours = geometry::flattenPath(glyph, 0.1);
    for (int c = 0; c < contours.size(); ++c) {
        const QPolygonF &contour = contours[c];
        if (contour.size() < 3)
            continue;
        if (amplitude <= 0.0) {
            out.addPolygon(contour);
            out.closeSubpath();
            continue;
        }
        // Sample densely enough for the finest octave and for the glyph's own corners.
        const double finest = wavelength / double(1 << (octaves - 1));
        QVector<double> fractions;
        const QPolygonF samples = resampleClosed(contour, std::clamp(finest / 6.0, 0.25, 1.5),
                                                 &fractions);
        const int n = samples.size();
        if (n < 3)
            continue;
        double perimeter = 0.0;
        for (int i = 0; i < contour.size(); ++i)
            perimeter += QLineF(contour[i], contour[(i + 1) % contour.size()]).length();
        QPolygonF displaced;
        displaced.reserve(n);
        for (int i = 0; i < n; ++i) {
            // The normal from the neighbours' chord: its sign does not matter for symmetric noise.
            const QPointF tangent = samples[(i + 1) % n] - samples[(i + n - 1) % n];
            const double length = std::hypot(tangent.x(), tangent.y());
            const QPointF normal = length > 0.0 ? QPointF(-tangent.y(), tangent.x()) / length
                                                : QPointF();
            double noise = 0.0;
            double weight = 1.0;
            double total = 0.0;
            for (int o = 0; o < octaves; ++o) {
                const int cells = std::max(3, int(std::lround(perimeter * (1 << o) / wavelength)));
                noise += weight * periodicNoise(fractions[i], cells, seed, c, o);
                total += weight;
                weight *= 0.5;
            }
            displaced << samples[i] + normal * (amplitude * noise / total);
        }
        out.addPolygon(displaced);
        out.closeSubpath();
    }
    return out;
}

QVector<stages::StyledPath> RoughStyle::render(const stages::StyleInput &input,
                                               const QVariantMap &parameters) const
{
    const QColor color = stages::colorParameter(parameters, QStringLiteral("color"), QStringLiteral("#000000"),
                                                QStringLiteral("style-rough"));
    const double amplitude = numberParameter(parameters, QStringLiteral("amplitude"), 2.5, 0.0, 50.0);
    const double wavelength =
        numberParameter(parameters, QStringLiteral("wavelength"), 12.0, 1.0, 1000.0);
    const int octaves = int(numberParameter(parameters, QStringLiteral("octaves"), 2, 1, 6));
    const quint32 seed = quint32(qint64(
        numberParameter(parameters, QStringLiteral("seed"), 0, 0, 2147483647.0)));

    if (input.glyph.isEmpty())
        return {};
    QPainterPath path = roughOutline(input.glyph, amplitude, wavelength, octaves,
                                     seed * 0x9e3779b1U ^ input.seed);
    if (!input.subregion.isEmpty()) {
        QPainterPath subregion = input.subregion;
        path = path.intersected(subregion);
    }
    path.setFillRule(Qt::OddEvenFill);

    stages::StyledPath styled;
    styled.path = path;
    styled.fill = color;
    return {styled};
}

} // namespace callipack::style
