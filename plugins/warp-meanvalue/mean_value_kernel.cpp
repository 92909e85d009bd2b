// SPDX-License-Identifier: GPL-3.0-or-later
// The mean value loop of the fitted warp (mean_value_kernel.h), built for SSE2 and for AVX2 and
// chosen at run time (issue 16: 27 % of a 200-letter pack was its scalar square roots and
// divisions). Compiled without CGAL's -frounding-math and with -fno-trapping-math
// (CMakeLists.txt), without which GCC vectorises neither loop.
#include "mean_value_kernel.h"

#include <cmath>

namespace callipack::warp {

namespace {

#if defined(__GNUC__) && defined(__x86_64__)
#define CALLIPACK_WARP_AVX2 1
#define CALLIPACK_WARP_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define CALLIPACK_WARP_AVX2 0
#define CALLIPACK_WARP_ALWAYS_INLINE inline
#endif

/// meanValueInPiece(). The per-corner terms are plain element-wise loops without branches (both
/// operands of tanHalfAngle()'s select are formed, then one division), so they vectorise; the
/// sums run in corner order, so every lane width gives the same bits.
CALLIPACK_WARP_ALWAYS_INLINE bool meanValueBody(const double *__restrict hx, const double *__restrict hy,
                                                const double *__restrict qx, const double *__restrict qy,
                                                int size, double px, double py, double eps, bool general,
                                                double *__restrict scratch, double *out)
{
    const int stride = size + 1;
    double *__restrict dx = scratch;
    double *__restrict dy = dx + stride;
    double *__restrict r = dy + stride;
    double *__restrict tan = r + stride;
    double *__restrict weight = tan + stride;
    for (int i = 0; i < size; ++i) {
        dx[i] = hx[i] - px;
        dy[i] = hy[i] - py;
    }
    dx[size] = dx[0];
    dy[size] = dy[0];
#pragma omp simd
    for (int i = 0; i <= size; ++i)
        r[i] = std::sqrt(dx[i] * dx[i] + dy[i] * dy[i]);
    long long special = 0; // as wide as a double, so that AVX2 keeps one lane width
#pragma omp simd reduction(| : special)
    for (int i = 0; i < size; ++i) {
        const double c = dx[i] * dy[i + 1] - dy[i] * dx[i + 1];
        const double dot = dx[i] * dx[i + 1] + dy[i] * dy[i + 1];
        const double rr = r[i] * r[i + 1];
        const bool acute = dot > 0.0;
        // tanHalfAngle(): c / (rr + dot) when the angle is acute, else (rr − dot) / c.
        tan[i] = (acute ? c : rr - dot) / (acute ? rr + dot : c);
        special |= (long long)(r[i] <= eps)
                   | ((long long)(dot <= 0.0) & (long long)(std::abs(c) <= eps * (r[i] + r[i + 1])));
    }
    if (special && !general)
        return false;
    weight[0] = (tan[size - 1] + tan[0]) / r[0];
#pragma omp simd
    for (int i = 1; i < size; ++i)
        weight[i] = (tan[i - 1] + tan[i]) / r[i];
    double sw = weight[0], sx = weight[0] * qx[0], sy = weight[0] * qy[0];
    for (int i = 1; i < size; ++i) {
        sw += weight[i];
        sx += weight[i] * qx[i];
        sy += weight[i] * qy[i];
    }
    out[0] = sx / sw;
    out[1] = sy / sw;
    return true;
}

bool meanValuePortable(const double *hx, const double *hy, const double *qx, const double *qy, int size,
                       double px, double py, double eps, bool general, double *scratch, double *out)
{
    return meanValueBody(hx, hy, qx, qy, size, px, py, eps, general, scratch, out);
}

#if CALLIPACK_WARP_AVX2
// Without FMA every lane computes what the SSE2 code does, so the warp does not depend on the
// processor (tst_warp_meanvalue::meanValueKernelsAgree).
__attribute__((target("avx2"))) bool meanValueAvx2(const double *hx, const double *hy, const double *qx,
                                                   const double *qy, int size, double px, double py,
                                                   double eps, bool general, double *scratch, double *out)
{
    return meanValueBody(hx, hy, qx, qy, size, px, py, eps, general, scratch, out);
}
#endif

} // namespace

bool meanValueKernelAvailable(MeanValueKernel kernel)
{
    if (kernel == MeanValueKernel::Portable)
        return true;
#if CALLIPACK_WARP_AVX2
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
#else
    return false;
#endif
}

MeanValueKernel bestMeanValueKernel()
{
    return meanValueKernelAvailable(MeanValueKernel::Avx2) ? MeanValueKernel::Avx2 : MeanValueKernel::Portable;
}

bool meanValueInPiece(MeanValueKernel kernel, const double *hx, const double *hy, const double *qx,
                      const double *qy, int size, double px, double py, double eps, bool general,
                      double *scratch, double *out)
{
#if CALLIPACK_WARP_AVX2
    if (kernel == MeanValueKernel::Avx2 && meanValueKernelAvailable(kernel))
        return meanValueAvx2(hx, hy, qx, qy, size, px, py, eps, general, scratch, out);
#else
    (void)kernel;
#endif
    return meanValuePortable(hx, hy, qx, qy, size, px, py, eps, general, scratch, out);
}

} // namespace callipack::warp
