// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace callipack::warp {

/// The instruction set a mean value kernel is compiled for. Both compute the same bits (no FMA;
/// the sums run in corner order): the AVX2 one only has twice the lanes.
enum class MeanValueKernel { Portable, Avx2 };

/// Whether this build and processor can run `kernel`.
bool meanValueKernelAvailable(MeanValueKernel kernel);
/// Avx2 where it runs, else Portable (asked of the processor once).
MeanValueKernel bestMeanValueKernel();

/// Hormann–Floater mean value coordinates of p = (px, py) in a convex piece with `size` corners
/// (hx, hy), applied to the corners (qx, qy) of its image (Xu & Kaplan 2007, §3.3): the image of
/// p, written to out[0], out[1]. `scratch` holds at least 5 (size + 1) doubles and keeps, for
/// the caller, p's offsets to the corners (dx, dy: size + 1 each, the first repeated last) and
/// their lengths (r). Returns false, without a result, when p lies on a corner (r ≤ eps) or on an
/// edge between its corners (the caller maps it linearly), unless `general` asks for the sum
/// regardless. An unavailable kernel falls back to Portable.
bool meanValueInPiece(MeanValueKernel kernel, const double *hx, const double *hy, const double *qx,
                      const double *qy, int size, double px, double py, double eps, bool general,
                      double *scratch, double *out);

} // namespace callipack::warp
