// SPDX-License-Identifier: GPL-3.0-or-later
#include "direction_field.h"

#include <callipack/geometry/path_utils.h>

#include <Eigen/Dense>

#include <QLineF>

#include <cmath>

namespace callipack::style {

std::optional<RbfKernel> rbfKernelFromName(const QString &name)
{
    if (name == QLatin1String("gaussian"))
        return RbfKernel::Gaussian;
    if (name == QLatin1String("thin-plate"))
        return RbfKernel::ThinPlate;
    if (name == QLatin1String("multiquadric"))
        return RbfKernel::Multiquadric;
    return std::nullopt;
}

DirectionField DirectionField::constant(double angle)
{
    DirectionField field;
    field.m_fallbackAngle = angle;
    return field;
}

double DirectionField::kernel(double r) const
{
    switch (m_kernel) {
    case RbfKernel::Gaussian: {
        const double q = r / m_scale;
        return std::exp(-q * q);
    }
    case RbfKernel::ThinPlate:
        return r > 0.0 ? r * r * std::log(r) : 0.0;
    case RbfKernel::Multiquadric:
        return std::sqrt(r * r + m_scale * m_scale);
    }
    return 0.0;
}

DirectionField DirectionField::fromGuides(const QVector<QPolygonF> &guides, RbfKernel kernel,
                                          double scale, double spacing, double fallbackAngle,
                                          int maxSamples)
{
    DirectionField field = constant(fallbackAngle);
    field.m_kernel = kernel;
    field.m_scale = scale > 0.0 ? scale : 1.0;

    double total = 0.0;
    for (const QPolygonF &guide : guides)
        for (int i = 1; i < guide.size(); ++i)
            total += QLineF(guide[i - 1], guide[i]).length();
    if (total <= 0.0)
        return field;
    spacing = std::max({spacing, total / std::max(1, maxSamples), 1e-6});

    // Samples every `spacing` of arc length, each with the local tangent's doubled angle.
    QVector<QPointF> values;
    for (const QPolygonF &guide : guides) {
        double next = 0.0, travelled = 0.0;
        for (int i = 1; i < guide.size(); ++i) {
            const QLineF segment(guide[i - 1], guide[i]);
            const double length = segment.length();
            if (length <= 0.0)
                continue;
            const double theta = std::atan2(segment.dy(), segment.dx());
            while (next <= travelled + length) {
                field.m_centres << segment.pointAt((next - travelled) / length);
                values << QPointF(std::cos(2 * theta), std::sin(2 * theta));
                next += spacing;
            }
            travelled += length;
        }
    }
    const int n = int(field.m_centres.size());
    if (n == 0)
        return field;

    QRectF box = QPolygonF(field.m_centres).boundingRect();
    field.m_origin = box.center();
    field.m_extent = std::max({box.width(), box.height(), 1.0});
    // [Φ + λI  P][w]   [f]
    // [Pᵀ      0][c] = [0]   P = [1 x y]; λ keeps duplicate samples (crossing guides) solvable.
    const int m = n + 3;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, 2);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j)
            a(i, j) = field.kernel(QLineF(field.m_centres[i], field.m_centres[j]).length());
        a(i, i) += 1e-8 * (1.0 + std::abs(a(i, i)));
        const QPointF q = (field.m_centres[i] - field.m_origin) / field.m_extent;
        a(i, n) = a(n, i) = 1.0;
        a(i, n + 1) = a(n + 1, i) = q.x();
        a(i, n + 2) = a(n + 2, i) = q.y();
        b(i, 0) = values[i].x();
        b(i, 1) = values[i].y();
    }
    const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
    if (!x.allFinite())
        return constant(fallbackAngle);
    field.m_weights.resize(n);
    for (int i = 0; i < n; ++i)
        field.m_weights[i] = QPointF(x(i, 0), x(i, 1));
    for (int k = 0; k < 3; ++k)
        field.m_affine[k] = QPointF(x(n + k, 0), x(n + k, 1));
    return field;
}

double DirectionField::angle(const QPointF &p) const
{
    if (m_centres.isEmpty())
        return m_fallbackAngle;
    const QPointF q = (p - m_origin) / m_extent;
    QPointF v = m_affine[0] + m_affine[1] * q.x() + m_affine[2] * q.y();
    for (int i = 0; i < m_centres.size(); ++i)
        v += m_weights[i] * kernel(QLineF(p, m_centres[i]).length());
    if (std::hypot(v.x(), v.y()) < 1e-9)
        return m_fallbackAngle;
    double theta = std::atan2(v.y(), v.x()) / 2.0; // halve the doubled angle: (-π/2, π/2]
    return theta;
}

QPointF DirectionField::direction(const QPointF &p) const
{
    const double theta = angle(p);
    return QPointF(std::cos(theta), std::sin(theta));
}

double principalAxisAngle(const QPainterPath &glyph)
{
    const QVector<QPolygonF> contours = geometry::flattenPath(glyph, 0.2);
    const QVector<int> depths = geometry::nestingDepths(contours);
    double area = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (int c = 0; c < contours.size(); ++c) {
        const QPolygonF &poly = contours[c];
        double a = 0, x1 = 0, y1 = 0, xx = 0, yy = 0, xy = 0;
        for (int i = 0; i < poly.size(); ++i) {
            const QPointF p = poly[i], q = poly[(i + 1) % poly.size()];
            const double cross = p.x() * q.y() - q.x() * p.y();
            a += cross / 2;
            x1 += (p.x() + q.x()) * cross / 6;
            y1 += (p.y() + q.y()) * cross / 6;
            xx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cross / 12;
            yy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cross / 12;
            xy += (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y()) * cross
                / 24;
        }
        // Odd-even: contours at even depth add area, those at odd depth (holes) remove it.
        const double sign = (a < 0 ? -1.0 : 1.0) * (depths.value(c) % 2 ? -1.0 : 1.0);
        area += sign * a;
        sx += sign * x1;
        sy += sign * y1;
        sxx += sign * xx;
        syy += sign * yy;
        sxy += sign * xy;
    }
    if (area <= 0.0)
        return 0.0;
    const double cx = sx / area, cy = sy / area;
    const double mu20 = sxx / area - cx * cx;
    const double mu02 = syy / area - cy * cy;
    const double mu11 = sxy / area - cx * cy;
    if (std::abs(mu11) < 1e-12 * (mu20 + mu02) && std::abs(mu20 - mu02) < 1e-9 * (mu20 + mu02))
        return 0.0;
    double theta = 0.5 * std::atan2(2 * mu11, mu20 - mu02);
    return theta;
}

} // namespace callipack::style
