// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LENGTH_FROM_INPUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LENGTH_FROM_INPUT_H

// Rounded lengths determine the flipped diagonal of a nearly degenerate
// diamond poorly (the error grows with flipped_diagonal_condition()), and
// chains of such flips drift away from the surface. A correspondence policy
// that knows the input geometry (optional hook `length_on_input`) then
// measures the new edge on the input instead. Exact lengths do not drift, but
// a flip of a diamond with a side made by an earlier flip nests that side's
// expression in the new one, so that their depth (and the cost of deciding a
// tie) would grow with the history of flips; measured on the input, the
// depth is bounded by the input faces the edge crosses. A diamond whose sides
// are nested less deeply (`Exact_real::root_depth()`) keeps the flip formula:
// with rational squares its result is at most a square root over rationals,
// and rational on a flat input.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <CGAL/Intrinsic_triangulations/Exact_real.h>

#include <cmath>
#include <optional>
#include <type_traits>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

inline constexpr double ill_conditioned_flip = 1e4;
// The nesting of square roots in a diamond's sides (Exact_real::root_depth())
// from which a flip's new length is measured on the input. Why 2: every
// length then has depth at most 2 and its square lies in the field of the
// input's square roots, where an exact tie is decided by writing polynomials
// over a coprime basis of radicands (internal/Traits/exact_real_elimination.h);
// a nest of roots of polynomials costs an elimination step per level.
inline constexpr int exact_flip_nesting_limit = 2;

// Whether the flip of e (not yet made) is ill-conditioned enough for `corr` to
// measure it (floating point), or would nest an expression (Exact_real).
template <class Tri, class Correspondence>
bool flip_needs_length_from_input(const Tri& t, const Correspondence& corr, Edge_index e) {
  using FT = typename Tri::FT;
  if constexpr (std::is_floating_point_v<FT> && requires { corr.length_on_input(t, e); }) {
    const Halfedge_index h = Tri::halfedge(e), o = Tri::opposite(h);
    return flipped_diagonal_condition(t.length(h), t.length(t.next(h)), t.length(t.prev(h)), t.length(t.next(o)),
                                      t.length(t.prev(o))) > ill_conditioned_flip;
  } else if constexpr (std::is_same_v<FT, Exact_real> && requires { corr.length_on_input(t, e); }) {
    const Halfedge_index h = Tri::halfedge(e), o = Tri::opposite(h);
    for (const Halfedge_index s : {h, t.next(h), t.prev(h), t.next(o), t.prev(o)})
      if (t.length(s).root_depth() >= exact_flip_nesting_limit) return true;
    return false;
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
  if constexpr ((std::is_floating_point_v<FT> || std::is_same_v<FT, Exact_real>) &&
                requires { corr.length_on_input(t, e); }) {
    const std::optional<FT> m = corr.length_on_input(t, e);
    if (!m || !(*m > FT(0))) return std::nullopt;
    if constexpr (!std::is_floating_point_v<FT>) {
      return m;  // exact: the same number as the flip formula's
    } else {
      if (!std::isfinite(*m)) return std::nullopt;
      const Halfedge_index h = Tri::halfedge(e), o = Tri::opposite(h);
      if (Traits::strict_triangle_inequality(*m, t.length(t.next(h)), t.length(t.prev(h))) &&
          Traits::strict_triangle_inequality(*m, t.length(t.next(o)), t.length(t.prev(o))))
        return m;
      return std::nullopt;
    }
  } else {
    (void)t; (void)corr; (void)e;
    return std::nullopt;
  }
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
