// SPDX-License-Identifier: GPL-3.0-or-later
#include "fitted_correspondence.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace callipack::warp {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// std::remainder(x, 2π), exactly, for the angles a correspondence sums (|x| ≤ 4π): x − 2π for
/// x in [π, 4π] is exact (Sterbenz), and libm's remainder was 2 % of a re-match. Only a tie at
/// exactly 3π would round the other way.
double remainderTwoPi(double x)
{
    constexpr double twoPi = 2.0 * kPi;
    if (!(std::abs(x) <= 2.0 * twoPi))
        return std::remainder(x, twoPi);
    while (x > kPi)
        x -= twoPi;
    while (x < -kPi)
        x += twoPi;
    return x;
}

/// Least-squares nondecreasing fit of a sequence (pool adjacent violators), in place.
void isotonic(std::vector<double> &values)
{
    std::vector<double> mean;
    std::vector<int> count;
    for (const double v : values) {
        mean.push_back(v);
        count.push_back(1);
        while (mean.size() > 1 && mean[mean.size() - 2] > mean.back()) {
            const size_t last = mean.size() - 1;
            const int merged = count[last - 1] + count[last];
            mean[last - 1] = (mean[last - 1] * count[last - 1] + mean[last] * count[last]) / merged;
            count[last - 1] = merged;
            mean.pop_back();
            count.pop_back();
        }
    }
    size_t i = 0;
    for (size_t b = 0; b < mean.size(); ++b)
        for (int c = 0; c < count[b]; ++c)
            values[i++] = mean[b];
}

} // namespace

AreaMoments areaMoments(const QPolygonF &polygon)
{
    // Green's theorem over the edges (closing edge included).
    double a = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
    const int n = int(polygon.size());
    for (int i = 0; i < n; ++i) {
        const QPointF p = polygon[i], q = polygon[(i + 1) % n];
        const double cross = p.x() * q.y() - q.x() * p.y();
        a += cross;
        sx += (p.x() + q.x()) * cross;
        sy += (p.y() + q.y()) * cross;
        sxx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cross;
        syy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cross;
        sxy += (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) * cross;
    }
    AreaMoments m;
    m.area = a / 2.0;
    m.cx = sx / (6.0 * m.area);
    m.cy = sy / (6.0 * m.area);
    m.xx = sxx / (12.0 * m.area) - m.cx * m.cx;
    m.yy = syy / (12.0 * m.area) - m.cy * m.cy;
    m.xy = sxy / (24.0 * m.area) - m.cx * m.cy;
    return m;
}

QPointF AffineFit::map(const QPointF &p) const
{
    const double x = p.x() - fromX, y = p.y() - fromY;
    return {toX + m00 * x + m01 * y, toY + m10 * x + m11 * y};
}

QPointF AffineFit::unmap(const QPointF &q) const
{
    const double det = m00 * m11 - m01 * m10;
    const double x = q.x() - toX, y = q.y() - toY;
    return {fromX + (m11 * x - m01 * y) / det, fromY + (-m10 * x + m00 * y) / det};
}

AffineFit momentFit(const AreaMoments &glyph, const AreaMoments &region, double theta, double maxStretch)
{
    // The region's principal axes e1, e2 and its variances along them.
    const double psi = 0.5 * std::atan2(2.0 * region.xy, region.xx - region.yy);
    const double c = std::cos(psi), s = std::sin(psi);
    const auto along = [](const AreaMoments &m, double ux, double uy) {
        return ux * ux * m.xx + 2.0 * ux * uy * m.xy + uy * uy * m.yy;
    };
    const double lambda1 = along(region, c, s), lambda2 = along(region, -s, c);
    // The glyph turned by θ: its variance along e1 is its variance along R(−θ)·e1.
    const double ct = std::cos(theta), st = std::sin(theta);
    const auto unturned = [&](double ux, double uy) { return QPointF(ct * ux + st * uy, -st * ux + ct * uy); };
    const QPointF u1 = unturned(c, s), u2 = unturned(-s, c);
    const double v1 = along(glyph, u1.x(), u1.y()), v2 = along(glyph, u2.x(), u2.y());
    double s1 = std::sqrt(std::max(lambda1, 1e-300) / std::max(v1, 1e-300));
    double s2 = std::sqrt(std::max(lambda2, 1e-300) / std::max(v2, 1e-300));
    const double limit = std::max(1.0, maxStretch);
    const double mean = std::sqrt(s1 * s2);
    const double ratio = std::clamp(s1 / s2, 1.0 / limit, limit);
    s1 = mean * std::sqrt(ratio);
    s2 = mean / std::sqrt(ratio);
    // M = E·diag(s1, s2)·Eᵀ·R(θ).
    const double a00 = s1 * c * c + s2 * s * s, a01 = (s1 - s2) * c * s, a11 = s1 * s * s + s2 * c * c;
    AffineFit fit;
    fit.m00 = a00 * ct + a01 * st;
    fit.m01 = -a00 * st + a01 * ct;
    fit.m10 = a01 * ct + a11 * st;
    fit.m11 = -a01 * st + a11 * ct;
    fit.fromX = glyph.cx;
    fit.fromY = glyph.cy;
    fit.toX = region.cx;
    fit.toY = region.cy;
    return fit;
}

bool radialCorrespondence(const QPolygonF &convex, const QPointF &centre, const QPolygonF &regionSamples,
                          const AffineFit &fit, QPolygonF *out)
{
    const int n = int(regionSamples.size());
    const int m = int(convex.size());
    if (n < 3 || m < 3)
        return false;
    // Directions of the carried-back samples, unwrapped into a continuous sequence.
    std::vector<double> phi(size_t(n) + 1);
    double previous = 0.0;
    for (int j = 0; j <= n; ++j) {
        const QPointF q = fit.unmap(regionSamples[j % n]) - centre;
        const double a = std::atan2(q.y(), q.x());
        if (j == 0) {
            phi[0] = previous = a;
            continue;
        }
        const double step = remainderTwoPi(a - remainderTwoPi(previous));
        previous += step;
        phi[size_t(j)] = previous;
    }
    if (std::abs(phi[size_t(n)] - phi[0] - 2.0 * kPi) > 1e-6)
        return false;
    phi.pop_back();
    isotonic(phi);
    const double lo = phi[0];
    for (double &a : phi)
        a = std::clamp(a, lo, lo + 2.0 * kPi * (1.0 - 1e-9));

    // C's vertex directions from the centre, unwrapped from vertex 0 (increasing: C is convex,
    // positively oriented and contains the centre).
    std::vector<double> vertex(size_t(m) + 1);
    for (int i = 0; i <= m; ++i) {
        const QPointF v = convex[i % m] - centre;
        double a = std::atan2(v.y(), v.x());
        if (i > 0)
            while (a <= vertex[size_t(i - 1)])
                a += 2.0 * kPi;
        vertex[size_t(i)] = a;
    }
    QPolygonF points;
    points.reserve(n);
    for (const double angle : phi) {
        double a = vertex[0] + std::fmod(std::fmod(angle - vertex[0], 2.0 * kPi) + 2.0 * kPi, 2.0 * kPi);
        const int edge = std::clamp(int(std::upper_bound(vertex.begin(), vertex.end(), a) - vertex.begin()) - 1, 0, m - 1);
        const QPointF p = convex[edge] - centre, q = convex[(edge + 1) % m] - centre;
        const double dx = std::cos(a), dy = std::sin(a);
        const double ex = q.x() - p.x(), ey = q.y() - p.y();
        const double denominator = dx * ey - dy * ex;
        const double t = std::abs(denominator) > 1e-300 ? (p.x() * ey - p.y() * ex) / denominator : 0.0;
        points.append(centre + QPointF(t * dx, t * dy));
    }
    *out = points;
    return true;
}

} // namespace callipack::warp
