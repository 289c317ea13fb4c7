// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_WEDGE_ANGLE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_WEDGE_ANGLE_H

// The wedge of a path at one of its vertices (the face corners between the
// incoming and the outgoing halfedge on one side) and the sign of
// `pi - (its angle)`, decided exactly from the lengths where the traits'
// predicates are exact.

#include <CGAL/Intrinsic_triangulations/Exact_real.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The corners of the wedge from `in` (a halfedge into the path vertex b) to
// `out` (a halfedge out of b), turning from `in` through face(in): the
// incoming halfedges g whose face's corner at b (between g and next(g)) lies
// in the wedge, in order. Empty when the wedge holds a border corner or
// `out` is not met within one turn (then the wedge cannot be shortened).
template <class Tri>
bool collect_wedge(const Tri& t, Halfedge_index in, Halfedge_index out, std::vector<Halfedge_index>& corners) {
  corners.clear();
  const std::size_t bound = std::size_t(t.degree(t.target(in))) + 2;
  Halfedge_index g = in;
  while (corners.size() <= bound) {
    if (t.complex().is_border(g)) return false;
    corners.push_back(g);
    if (t.next(g) == out) return true;
    g = t.next_around_target(g);
  }
  corners.clear();
  return false;
}

// The sign of an exact number, by its own sign() where it has one.
template <class X>
Sign exact_sign(const X& x) {
  if constexpr (requires { x.sign(); }) return x.sign();
  else return CGAL::sign(x);
}

// sign(pi - sum of the corner angles) computed in the exact number type E:
// each corner is the complex number X + i sqrt(D) (X = a^2 + c^2 - o^2,
// D = 4 a^2 c^2 - X^2, argument the corner's angle); the prefix sums of the
// angles stay below pi exactly while the imaginary parts of the prefix
// products stay positive (each angle is below pi, so a prefix sum crosses pi
// at the first product whose imaginary part is not positive).
template <class E, class Tri, class Length_of>
Sign exact_wedge_sign(const Tri& t, const std::vector<Halfedge_index>& corners, const Length_of& len) {
  E re(1), im(0);
  for (std::size_t j = 0; j < corners.size(); ++j) {
    const Halfedge_index g = corners[j];
    const E a = len(g), c = len(t.next(g)), o = len(t.prev(g));
    const E X = a * a + c * c - o * o;
    const E D = E(4) * a * a * c * c - X * X;
    const E s = sqrt(D);
    const E nre = re * X - im * s, nim = re * s + im * X;
    re = nre;
    im = nim;
    const Sign si = exact_sign(im);
    if (si == POSITIVE) continue;
    if (si == ZERO && j + 1 == corners.size()) return ZERO;
    return NEGATIVE;
  }
  return POSITIVE;
}

// The angle of the wedge in double, and a bound on its rounding error.
template <class Tri>
double wedge_angle_in_double(const Tri& t, const std::vector<Halfedge_index>& corners, double* error = nullptr) {
  using Traits = typename Tri::Traits_type;
  double sum = 0, err = 0;
  for (const Halfedge_index g : corners) {
    const double a = Traits::to_double(t.length(g)), c = Traits::to_double(t.length(t.next(g))),
                 o = Traits::to_double(t.length(t.prev(g)));
    sum += corner_angle(o, a, c);
    // atan2 of a rounded Kahan area and a rounded a^2 + c^2 - o^2 (absolute error ~ eps (a^2 + c^2 + o^2)).
    err += 16 * std::numeric_limits<double>::epsilon() * (a * a + c * c + o * o) / (a * c);
  }
  if (error) *error = err + 8 * std::numeric_limits<double>::epsilon() * (sum + 1);
  return sum;
}

// sign(pi - angle of the wedge): POSITIVE iff the wedge is below pi, so that
// the path can be shortened there. With exact-predicate traits the sign is
// exact on the stored lengths: a single corner is below pi (the strict
// triangle inequality), two corners are the traits' convex_corner_sign, more
// go through a double filter and then exact arithmetic (the traits' FT when
// its constructions are exact, else Exact_real from the double lengths).
template <class Tri>
Sign wedge_sign(const Tri& t, const std::vector<Halfedge_index>& corners) {
  using Traits = typename Tri::Traits_type;
  using FT = typename Traits::FT;
  if (corners.size() == 1) return POSITIVE;
  if (corners.size() == 2) {
    const Halfedge_index g0 = corners[0], g1 = corners[1];
    return Traits::convex_corner_sign(t.length(t.next(g0)), t.length(g0), t.length(t.prev(g0)), t.length(t.next(g1)),
                                      t.length(t.prev(g1)));
  }
  double err = 0;
  const double sum = wedge_angle_in_double(t, corners, &err);
  const double gap = std::numbers::pi - sum;
  if (gap > err) return POSITIVE;
  if (gap < -err) return NEGATIVE;
  if constexpr (!Traits::has_exact_predicates) {
    return gap > 0 ? POSITIVE : (gap < 0 ? NEGATIVE : ZERO);
  } else if constexpr (Traits::has_exact_constructions) {
    return exact_wedge_sign<FT>(t, corners, [&](Halfedge_index h) -> FT { return t.length(h); });
  } else if constexpr (std::is_same_v<FT, double>) {
    return exact_wedge_sign<Exact_real>(t, corners, [&](Halfedge_index h) { return Exact_real(t.length(h)); });
  } else {
    return gap > 0 ? POSITIVE : (gap < 0 ? NEGATIVE : ZERO);
  }
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_WEDGE_ANGLE_H
