// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_PROCESSOR_FEATURES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_PROCESSOR_FEATURES_H

// What the processor offers beyond the instruction set the build targets,
// asked once at run time (x86-64 with GCC or Clang, which then define
// CGAL_INTRINSIC_TRIANGULATIONS_RUN_TIME_FEATURES): the fma instruction (the
// error-free products of filtered_root_sum.h) and AVX (the packed square
// roots of sqrt_in_place.h). The default x86-64 flags target neither.

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CGAL_INTRINSIC_TRIANGULATIONS_RUN_TIME_FEATURES 1

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

struct Processor_features {
  bool fma;
  bool avx;
};

inline const Processor_features& processor_features() {
  static const Processor_features features = [] {
    __builtin_cpu_init();
    return Processor_features{__builtin_cpu_supports("fma") != 0, __builtin_cpu_supports("avx") != 0};
  }();
  return features;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif

#endif
