// SPDX-License-Identifier: GPL-3.0-or-later
#include "shape_context_matcher.h"

#include <callipack/stages/stage_error.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace callipack::match {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Points = Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::RowMajor>; // row 0 x, row 1 y

double readDouble(const QVariantMap &parameters, const char *name, double fallback, double min,
                  double max)
{
    const QString key = QString::fromLatin1(name);
    const QVariant value = parameters.value(key);
    if (!value.isValid())
        return fallback;
    bool ok = false;
    const double number = value.toDouble(&ok);
    if (!ok || !std::isfinite(number) || number < min || number > max)
        throw stages::StageError(
            QStringLiteral("match-shapecontext: \"%1\" must be a number in [%2, %3], not \"%4\"")
                .arg(key)
                .arg(min)
                .arg(max)
                .arg(value.toString()));
    return number;
}

int readInt(const QVariantMap &parameters, const char *name, int fallback, int min, int max)
{
    const QString key = QString::fromLatin1(name);
    const QVariant value = parameters.value(key);
    if (!value.isValid())
        return fallback;
    bool ok = false;
    const int number = value.toInt(&ok);
    if (!ok || number < min || number > max)
        throw stages::StageError(
            QStringLiteral("match-shapecontext: \"%1\" must be a whole number in [%2, %3], not \"%4\"")
                .arg(key)
                .arg(min)
                .arg(max)
                .arg(value.toString()));
    return number;
}

bool readBool(const QVariantMap &parameters, const char *name, bool fallback)
{
    const QString key = QString::fromLatin1(name);
    const QVariant value = parameters.value(key);
    if (!value.isValid())
        return fallback;
    if (value.typeId() == QMetaType::Bool)
        return value.toBool();
    const QString text = value.toString().trimmed().toLower();
    if (text == QLatin1String("true") || text == QLatin1String("1"))
        return true;
    if (text == QLatin1String("false") || text == QLatin1String("0"))
        return false;
    throw stages::StageError(
        QStringLiteral("match-shapecontext: \"%1\" must be true or false, not \"%2\"")
            .arg(key, value.toString()));
}

/// What cost() reuses from call to call on one thread.
struct Scratch {
    Points warped;
    std::vector<double> x;
    std::vector<double> y;
    std::vector<float> histograms;
    ShapeContextScratch contexts;
};

Scratch &threadScratch()
{
    thread_local Scratch scratch;
    return scratch;
}

class ShapeContextPlan final : public stages::MatchPlan
{
public:
    ShapeContextPlan(const QPolygonF &original, const ShapeContextBins &bins, double alpha,
                     double beta, double gamma, bool rotationInvariant)
        : m_contexts(bins)
        , m_count(int(original.size()))
        , m_alpha(alpha)
        , m_beta(beta)
        , m_gamma(gamma)
        , m_rotationInvariant(rotationInvariant)
    {
        m_original.resize(2, m_count);
        for (int i = 0; i < m_count; ++i) {
            m_original(0, i) = original[i].x();
            m_original(1, i) = original[i].y();
        }
        m_histograms.resize(size_t(m_count) * size_t(bins.count()));
        ShapeContextScratch scratch;
        if (!m_contexts.compute(m_original.row(0).data(), m_original.row(1).data(), m_count,
                                m_histograms.data(), scratch))
            throw stages::StageError(QStringLiteral(
                "match-shapecontext: the original glyph's points are not finite or all coincide"));
    }

    model::MatchCosts cost(const QPolygonF &warped, double warpedArea,
                           double regionArea) const override
    {
        const int m = m_count;
        if (warped.size() != m)
            throw stages::StageError(
                QStringLiteral("match-shapecontext: %1 warped points for %2 original ones")
                    .arg(warped.size())
                    .arg(m));
        Scratch &s = threadScratch();
        s.warped.resize(2, m); // allocates only when m changes
        bool finite = true;
        for (int i = 0; i < m; ++i) {
            const QPointF &p = warped[i];
            s.warped(0, i) = p.x();
            s.warped(1, i) = p.y();
            finite = finite && std::isfinite(p.x()) && std::isfinite(p.y());
        }

        model::MatchCosts c;
        bool degenerate = !finite;

        // Δo (§3.4): θ of the least-squares rigid motion v → w (Umeyama 1991, the paper's
        // [22]). The rotation of Umeyama's similarity fit is that of the rigid one (eq. 40 does
        // not depend on the scale of eq. 42), so the scale is left out: it could only multiply
        // R by zero for a collapsed warp. Umeyama corrects a reflection (det < 0) to the best
        // proper rotation, so a mirrored glyph still yields a rotation angle.
        double cosine = 1.0;
        double sine = 0.0;
        if (finite) {
            const Eigen::Matrix3d fit = Eigen::umeyama(m_original, s.warped, false);
            const double theta = std::atan2(fit(1, 0), fit(0, 0));
            if (std::isfinite(theta)) {
                cosine = std::cos(theta);
                sine = std::sin(theta);
                c.orientation = std::min(1.0, std::abs(theta) / kPi);
            } else {
                c.orientation = 1.0;
                degenerate = true;
            }
        } else {
            c.orientation = 1.0;
        }

        // Δg (§3.4): (1/m) Σ χ²(h(v_i), h(w_i)) over the known correspondence, not Belongie's
        // minimum over assignments.
        bool shaped = false;
        if (finite) {
            s.x.resize(size_t(m));
            s.y.resize(size_t(m));
            if (m_rotationInvariant) {
                // Undo the fitted rotation (about the origin: histograms ignore translation).
                for (int i = 0; i < m; ++i) {
                    const double px = s.warped(0, i);
                    const double py = s.warped(1, i);
                    s.x[size_t(i)] = cosine * px + sine * py;
                    s.y[size_t(i)] = -sine * px + cosine * py;
                }
            } else {
                std::copy_n(s.warped.row(0).data(), m, s.x.data());
                std::copy_n(s.warped.row(1).data(), m, s.y.data());
            }
            s.histograms.resize(m_histograms.size());
            shaped = m_contexts.compute(s.x.data(), s.y.data(), m, s.histograms.data(), s.contexts);
        }
        if (shaped) {
            c.shape = meanChiSquared(m_histograms.data(), s.histograms.data(), m,
                                     m_contexts.bins().count());
        } else {
            c.shape = 1.0; // non-finite, or collapsed to one point
            degenerate = true;
        }

        // Δa (§3.4). A glyph warped into its region covers at most all of it; the ratio is
        // clamped to [0, 1] so that an overlapping (or inside-out, negative-area) warp earns
        // no reward.
        if (std::isfinite(warpedArea) && std::isfinite(regionArea) && regionArea > 0.0) {
            c.area = 1.0 - std::clamp(warpedArea / regionArea, 0.0, 1.0);
        } else {
            c.area = 1.0;
            degenerate = true;
        }

        c.total = degenerate ? kDegenerateCost
                             : m_alpha * c.shape + m_beta * c.orientation + m_gamma * c.area;
        return c;
    }

private:
    ShapeContexts m_contexts;
    int m_count;
    Points m_original;
    std::vector<float> m_histograms; ///< m × bins, the original's shape contexts
    double m_alpha;
    double m_beta;
    double m_gamma;
    bool m_rotationInvariant;
};

} // namespace

std::unique_ptr<stages::MatchPlan> ShapeContextMatcher::plan(const QPolygonF &original,
                                                             const QVariantMap &parameters) const
{
    // The defaults and ranges repeat match_shapecontext.json; the host normally passes
    // resolved values.
    const double alpha = readDouble(parameters, "alpha", 0.6, 0.0, 10.0);
    const double beta = readDouble(parameters, "beta", 0.2, 0.0, 10.0);
    const double gamma = readDouble(parameters, "gamma", 0.2, 0.0, 10.0);
    ShapeContextBins bins;
    bins.radial = readInt(parameters, "radialBins", 5, 1, 12);
    bins.angular = readInt(parameters, "angularBins", 12, 1, 36);
    bins.innerRadius = readDouble(parameters, "innerRadius", 0.125, 0.01, 1.0);
    bins.outerRadius = readDouble(parameters, "outerRadius", 2.0, 0.5, 10.0);
    const bool rotationInvariant = readBool(parameters, "rotationInvariant", false);
    const QString problem = bins.problem();
    if (!problem.isEmpty())
        throw stages::StageError(QStringLiteral("match-shapecontext: ") + problem);

    if (original.size() < kMinimumPoints)
        throw stages::StageError(
            QStringLiteral("match-shapecontext: %1 points are too few to match; at least %2 are needed")
                .arg(original.size())
                .arg(kMinimumPoints));
    for (const QPointF &p : original) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            throw stages::StageError(
                QStringLiteral("match-shapecontext: the original glyph has a non-finite point"));
    }
    return std::make_unique<ShapeContextPlan>(original, bins, alpha, beta, gamma,
                                              rotationInvariant);
}

} // namespace callipack::match
