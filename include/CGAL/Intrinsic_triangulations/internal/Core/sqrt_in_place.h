// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_SQRT_IN_PLACE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_SQRT_IN_PLACE_H

// The square roots of many doubles at once (the lengths of a new
// triangulation from its squared lengths). A loop of std::sqrt is bound by
// the throughput of the scalar square root, which the packed instructions
// multiply by two or four, and the compiler cannot
// vectorize it itself while sqrt may set errno. The packed instructions are
// IEEE square roots like the scalar one: the results are the same, bit for
// bit (NaN stays NaN; the callers pass no negative value).

#include <CGAL/Intrinsic_triangulations/internal/Traits/processor_features.h>

#include <cmath>
#include <cstddef>

#ifdef CGAL_INTRINSIC_TRIANGULATIONS_RUN_TIME_FEATURES
#include <immintrin.h>
#define CGAL_INTRINSIC_TRIANGULATIONS_PACKED_SQRT 1
#endif

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

#ifdef CGAL_INTRINSIC_TRIANGULATIONS_PACKED_SQRT
// SSE2 is part of x86-64; the wider AVX form is chosen at run time.
inline void sqrt_in_place_sse2(double* x, std::size_t n) {
  std::size_t i = 0;
  for (; i + 2 <= n; i += 2) _mm_storeu_pd(x + i, _mm_sqrt_pd(_mm_loadu_pd(x + i)));
  for (; i < n; ++i) x[i] = std::sqrt(x[i]);
}
__attribute__((target("avx"))) inline void sqrt_in_place_avx(double* x, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) _mm256_storeu_pd(x + i, _mm256_sqrt_pd(_mm256_loadu_pd(x + i)));
  for (; i < n; ++i) x[i] = std::sqrt(x[i]);
}
#endif

// x[i] = std::sqrt(x[i]) for i in [0, n).
inline void sqrt_in_place(double* x, std::size_t n) {
#ifdef CGAL_INTRINSIC_TRIANGULATIONS_PACKED_SQRT
  // (The eight at once of AVX-512 would save little more, and GCC 12 warns in its load intrinsic.)
  if (processor_features().avx) return sqrt_in_place_avx(x, n);
  sqrt_in_place_sse2(x, n);
#else
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sqrt(x[i]);
#endif
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
