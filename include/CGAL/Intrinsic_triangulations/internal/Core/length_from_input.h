// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LENGTH_FROM_INPUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LENGTH_FROM_INPUT_H

// Rounded lengths determine the flipped diagonal of a nearly degenerate
// diamond poorly (the error grows with flipped_diagonal_condition()), and
// chains of such flips drift away from the surface. A correspondence policy
// that knows the input geometry (optional hook `length_on_input`) then
// measures the new edge on the input instead. Only for floating-point
// lengths: exact constructions do not drift.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <cmath>
#include <optional>
#include <type_traits>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

inline constexpr double ill_conditioned_flip = 1e4;

// Whether the flip of e (not yet made) is ill-conditioned enough for `corr` to measure it.
template <class Tri, class Correspondence>
bool flip_needs_length_from_input(const Tri& t, const Correspondence& corr, Edge_index e) {
  using FT = typename Tri::FT;
  if constexpr (std::is_floating_point_v<FT> && requires { corr.length_on_input(t, e); }) {
    const Halfedge_index h = Tri::halfedge(e), o = Tri::opposite(h);
    return flipped_diagonal_condition(t.length(h), t.length(t.next(h)), t.length(t.prev(h)), t.length(t.next(o)),
                                      t.length(t.prev(o))) > ill_conditioned_flip;
  } else {
    (void)t; (void)corr; (void)e;
    return false;
  }
}

// The policy's measure of the flipped edge e, if it keeps both faces strictly triangular.
template <class Tri, class Correspondence>
std::optional<typename Tri::FT> length_from_input(const Tri& t, Correspondence& corr, Edge_index e) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  if constexpr (std::is_floating_point_v<FT> && requires { corr.length_on_input(t, e); }) {
    const std::optional<FT> m = corr.length_on_input(t, e);
    if (!m || !(*m > FT(0)) || !std::isfinite(*m)) return std::nullopt;
    const Halfedge_index h = Tri::halfedge(e), o = Tri::opposite(h);
    if (Traits::strict_triangle_inequality(*m, t.length(t.next(h)), t.length(t.prev(h))) &&
        Traits::strict_triangle_inequality(*m, t.length(t.next(o)), t.length(t.prev(o))))
      return m;
    return std::nullopt;
  } else {
    (void)t; (void)corr; (void)e;
    return std::nullopt;
  }
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
