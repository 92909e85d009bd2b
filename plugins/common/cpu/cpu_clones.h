// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

/// Put before a function whose hot loop gains from AVX2 (its rounding instruction for
/// std::floor and std::ceil, wider element-wise arithmetic): GCC builds it twice, for AVX2 and
/// for the x86-64 baseline Debian ships, and picks one when the library loads. Without FMA in
/// either, so both compute the same products and sums; a loop whose result depends on the lane
/// width (an `omp simd` reduction) must say why the bits stay the same. Empty elsewhere.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define CALLIPACK_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CALLIPACK_AVX2_CLONES
#endif
