// SPDX-License-Identifier: GPL-3.0-or-later
#include "shape_context.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

// The binning loop is also built for AVX2 and picked at run time (GCC and Clang on x86-64).
#if defined(__GNUC__) && defined(__x86_64__)
#define CALLIPACK_MATCH_AVX2 1
#define CALLIPACK_MATCH_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define CALLIPACK_MATCH_AVX2 0
#define CALLIPACK_MATCH_ALWAYS_INLINE inline
#endif

namespace callipack::match {

namespace {

constexpr float kPiF = 3.14159265358979323846f;
constexpr int kMaxRadialBins = 12; // the binning loop is instantiated for each count
constexpr int kMaxAngularBins = 360;

/// atan2(y, x) in [−π, π] within 1e-5 rad (Abramowitz & Stegun 4.4.47 on [0, 1], then the
/// octant symmetries by copysign). Free of branches and selects, so the loop over a point's
/// partners vectorises (GCC does not if-convert floating-point selects under its default
/// -ftrapping-math); std::atan2 would cost more than everything else in cost() together.
/// The error only moves the bin edges, by the same amount for every shape. Coincident points
/// give π/2.
inline float approxAtan2(float y, float x)
{
    const float ax = std::abs(x);
    const float ay = std::abs(y);
    const float a = std::min(ax, ay) / (std::max(ax, ay) + 1e-30f);
    const float s = a * a;
    float p = 0.0208351f;
    p = p * s - 0.0851330f;
    p = p * s + 0.1801410f;
    p = p * s - 0.3302995f;
    p = p * s + 0.9998660f;
    const float octant = a * p;                                                    // [0, π/4]
    const float quadrant = kPiF / 4 + std::copysign(kPiF / 4 - octant, ay - ax); // [0, π/2]
    const float half = kPiF / 2 - std::copysign(kPiF / 2 - quadrant, x);          // [0, π]
    return std::copysign(half, y);
}

/// How the angular bins are laid out, for the binning loop: one bin, an even count (the bin
/// of the opposite direction is half a turn away) or an odd count.
enum class AngularLayout { Single, Even, Odd };

inline int angleBin(float dx, float dy, float binsPerRadian, int angular)
{
    // Bin k spans [k − ¾, k + ¼) bin widths (see ShapeContextBins); + angular keeps the value
    // positive so that truncation is floor. For angular ≥ 2 the value lies in
    // [angular/2, 2·angular), so one subtraction wraps it.
    int bin = int(approxAtan2(dy, dx) * binsPerRadian + (0.75f + float(angular)));
    bin -= bin >= angular ? angular : 0;
    return bin;
}

/// Bin indices, into a row of (Radial + 1) × angular counts, of the partners j > i of point i:
/// forward[j] as seen from i, backward[j] (the opposite direction) as seen from j. Radial bin
/// Radial is the row's overflow part, never read. Radial is a template parameter so that the
/// edge tests unroll and the loop vectorises.
template<int Radial, AngularLayout Layout>
CALLIPACK_MATCH_ALWAYS_INLINE void
binPartnersBody(const float *x, const float *y, int m, int i, const float *edge2, int angular,
                float binsPerRadian, int *forward, int *backward)
{
    const float xi = x[i];
    const float yi = y[i];
    const int half = angular / 2;
    for (int j = i + 1; j < m; ++j) {
        const float dx = x[j] - xi;
        const float dy = y[j] - yi;
        const float d2 = dx * dx + dy * dy;
        int offset = 0; // radial bin × angular, without an integer multiply (SSE2 has none)
        for (int k = 0; k < Radial; ++k)
            offset += d2 >= edge2[k] ? angular : 0;
        if constexpr (Layout == AngularLayout::Single) {
            forward[j] = offset;
            backward[j] = offset;
        } else {
            const int ab = angleBin(dx, dy, binsPerRadian, angular);
            int back;
            if constexpr (Layout == AngularLayout::Even) {
                back = ab + half;
                back -= back >= angular ? angular : 0;
            } else {
                back = angleBin(-dx, -dy, binsPerRadian, angular);
            }
            forward[j] = offset + ab;
            backward[j] = offset + back;
        }
    }
}

template<int Radial, AngularLayout Layout>
void binPartners(const float *x, const float *y, int m, int i, const float *edge2, int angular,
                 float binsPerRadian, int *forward, int *backward)
{
    binPartnersBody<Radial, Layout>(x, y, m, i, edge2, angular, binsPerRadian, forward, backward);
}

#if CALLIPACK_MATCH_AVX2
// The same loop compiled for AVX2 (twice the lanes), chosen at run time. Without FMA, every
// lane computes exactly what the SSE2 loop does, so results do not depend on the processor.
template<int Radial, AngularLayout Layout>
__attribute__((target("avx2"))) void
binPartnersAvx2(const float *x, const float *y, int m, int i, const float *edge2, int angular,
                float binsPerRadian, int *forward, int *backward)
{
    binPartnersBody<Radial, Layout>(x, y, m, i, edge2, angular, binsPerRadian, forward, backward);
}
#endif

using PartnerBinner = void (*)(const float *, const float *, int, int, const float *, int, float,
                               int *, int *);

template<AngularLayout Layout, bool Avx2, int... Counts>
constexpr std::array<PartnerBinner, sizeof...(Counts)>
partnerBinners(std::integer_sequence<int, Counts...>)
{
#if CALLIPACK_MATCH_AVX2
    if constexpr (Avx2)
        return {&binPartnersAvx2<Counts + 1, Layout>...};
#endif
    return {&binPartners<Counts + 1, Layout>...};
}

template<bool Avx2>
PartnerBinner partnerBinnerFor(int radial, int angular)
{
    using Sequence = std::make_integer_sequence<int, kMaxRadialBins>;
    static constexpr auto single = partnerBinners<AngularLayout::Single, Avx2>(Sequence());
    static constexpr auto even = partnerBinners<AngularLayout::Even, Avx2>(Sequence());
    static constexpr auto odd = partnerBinners<AngularLayout::Odd, Avx2>(Sequence());
    const auto &table = angular == 1 ? single : angular % 2 == 0 ? even : odd;
    return table[size_t(radial - 1)];
}

PartnerBinner partnerBinner(int radial, int angular)
{
#if CALLIPACK_MATCH_AVX2
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2)
        return partnerBinnerFor<true>(radial, angular);
#endif
    return partnerBinnerFor<false>(radial, angular);
}

} // namespace

QString ShapeContextBins::problem() const
{
    if (radial < 1 || radial > kMaxRadialBins)
        return QStringLiteral("radialBins must be 1 to %1, not %2").arg(kMaxRadialBins).arg(radial);
    if (angular < 1 || angular > kMaxAngularBins)
        return QStringLiteral("angularBins must be 1 to %1, not %2").arg(kMaxAngularBins).arg(angular);
    if (!std::isfinite(innerRadius) || !(innerRadius > 0.0))
        return QStringLiteral("innerRadius must be positive, not %1").arg(innerRadius);
    if (!std::isfinite(outerRadius) || !(outerRadius > innerRadius))
        return QStringLiteral("innerRadius %1 is not below outerRadius %2")
            .arg(innerRadius)
            .arg(outerRadius);
    return QString();
}

ShapeContexts::ShapeContexts(const ShapeContextBins &bins)
    : m_bins(bins)
{
    Q_ASSERT(bins.problem().isEmpty());
    // Belongie et al.: logspace(log10(r_inner), log10(r_outer), nbins_r).
    const int radial = m_bins.radial;
    m_edges.resize(size_t(radial));
    for (int k = 0; k < radial; ++k) {
        const double t = radial == 1 ? 1.0 : double(k) / double(radial - 1);
        m_edges[size_t(k)] = m_bins.innerRadius * std::pow(m_bins.outerRadius / m_bins.innerRadius, t);
    }
    m_edges.back() = m_bins.outerRadius; // exactly, whatever pow rounds to
    m_binsPerRadian = float(m_bins.angular / (2.0 * 3.14159265358979323846));
}

int ShapeContexts::radialBin(double normalisedDistance) const
{
    int bin = 0;
    for (double edge : m_edges)
        bin += normalisedDistance >= edge ? 1 : 0;
    return bin;
}

int ShapeContexts::angularBin(double dx, double dy) const
{
    if (m_bins.angular == 1)
        return 0;
    return angleBin(float(dx), float(dy), m_binsPerRadian, m_bins.angular);
}

bool ShapeContexts::compute(const double *x, const double *y, int m, float *out,
                            ShapeContextScratch &scratch) const
{
    if (m < 2)
        return false;

    // Centre and scale in double, so that the float work below sees coordinates of order 1
    // wherever the shape lies; a moved or scaled copy then rounds to the same floats.
    double cx = 0.0;
    double cy = 0.0;
    for (int i = 0; i < m; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            return false;
        cx += x[i];
        cy += y[i];
    }
    cx /= m;
    cy /= m;
    double extent = 0.0;
    for (int i = 0; i < m; ++i)
        extent = std::max({extent, std::abs(x[i] - cx), std::abs(y[i] - cy)});
    if (!std::isfinite(extent) || !(extent > 0.0))
        return false; // all points coincide
    scratch.x.resize(size_t(m));
    scratch.y.resize(size_t(m));
    float *xs = scratch.x.data();
    float *ys = scratch.y.data();
    for (int i = 0; i < m; ++i) {
        xs[i] = float((x[i] - cx) / extent);
        ys[i] = float((y[i] - cy) / extent);
    }

    // Belongie et al. normalise distances by the mean distance between the shape's points;
    // here over the m(m − 1)/2 pairs of distinct points.
    double sum = 0.0;
    for (int i = 0; i + 1 < m; ++i) {
        const Eigen::Index n = m - i - 1;
        const Eigen::Map<const Eigen::ArrayXf> px(xs + i + 1, n);
        const Eigen::Map<const Eigen::ArrayXf> py(ys + i + 1, n);
        sum += double(((px - xs[i]).square() + (py - ys[i]).square()).sqrt().sum());
    }
    const double mean = sum / (0.5 * double(m) * double(m - 1));
    if (!std::isfinite(mean) || !(mean > 0.0))
        return false;

    const int radial = m_bins.radial;
    const int angular = m_bins.angular;
    float edge2[kMaxRadialBins];
    for (int k = 0; k < radial; ++k)
        edge2[k] = float((m_edges[size_t(k)] * mean) * (m_edges[size_t(k)] * mean));

    // Counts per point, with one overflow band (radial bin `radial`) for the far points.
    const size_t stride = size_t(radial + 1) * size_t(angular);
    scratch.counts.assign(size_t(m) * stride, 0.0f);
    scratch.forward.resize(size_t(m));
    scratch.backward.resize(size_t(m));
    float *counts = scratch.counts.data();
    int *forward = scratch.forward.data();
    int *backward = scratch.backward.data();
    const PartnerBinner bin = partnerBinner(radial, angular);
    for (int i = 0; i + 1 < m; ++i) {
        // Each pair is binned once and counted for both of its points.
        bin(xs, ys, m, i, edge2, angular, m_binsPerRadian, forward, backward);
        float *own = counts + size_t(i) * stride;
        for (int j = i + 1; j < m; ++j) {
            own[forward[j]] += 1.0f;
            counts[size_t(j) * stride + size_t(backward[j])] += 1.0f;
        }
    }

    const int bins = radial * angular;
    for (int i = 0; i < m; ++i) {
        const float *row = counts + size_t(i) * stride;
        float *histogram = out + size_t(i) * size_t(bins);
        // The m − 1 partners less those in the overflow band (whole numbers, exact).
        float total = float(m - 1);
        for (int k = bins; k < bins + angular; ++k)
            total -= row[k];
        const float scale = total > 0.0f ? 1.0f / total : 0.0f;
        for (int k = 0; k < bins; ++k)
            histogram[k] = row[k] * scale;
    }
    return true;
}

std::vector<float> ShapeContexts::compute(const QPolygonF &points) const
{
    const int m = int(points.size());
    std::vector<double> x(static_cast<size_t>(m));
    std::vector<double> y(static_cast<size_t>(m));
    for (int i = 0; i < m; ++i) {
        x[size_t(i)] = points[i].x();
        y[size_t(i)] = points[i].y();
    }
    std::vector<float> histograms(size_t(m) * size_t(m_bins.count()));
    ShapeContextScratch scratch;
    if (!compute(x.data(), y.data(), m, histograms.data(), scratch))
        return {};
    return histograms;
}

double chiSquared(const float *a, const float *b, int n)
{
    return meanChiSquared(a, b, 1, n);
}

double meanChiSquared(const float *a, const float *b, int m, int n)
{
    if (m <= 0 || n <= 0)
        return 0.0;
    const Eigen::Index size = Eigen::Index(m) * n;
    const Eigen::Map<const Eigen::ArrayXf> ha(a, size);
    const Eigen::Map<const Eigen::ArrayXf> hb(b, size);
    // A bin empty in both has a − b = 0; the tiny addend makes it 0/1e-30 = 0 instead of 0/0,
    // and changes no other bin (every non-empty bin holds at least 1/(m − 1)).
    const float sum = ((ha - hb).square() / (ha + hb + 1e-30f)).sum();
    return 0.5 * double(sum) / double(m);
}

} // namespace callipack::match
