// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_DELAUNAY_FLIP_GUARD_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_DELAUNAY_FLIP_GUARD_H

// The guard after a flip made for the Delaunay property with rounded double
// lengths (see Intrinsic_triangulation::make_flipped_edge_Delaunay()): a
// function of the lengths alone, so that the core writes the result and
// tells its correspondence policy.

#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The length to store for the diagonal l just flipped into the diamond of
// sides a, b (one face) and c, d (the other): l itself, or a few units in the
// last place less so that the stored lengths pass the traits' Delaunay test.
template <class Traits>
double Delaunay_flipped_length(double l, const std::array<double, 4>& side) {
  const double a = side[0], b = side[1], c = side[2], d = side[3];
  if constexpr (Traits::has_exact_predicates) {
    // A mirror diamond (two triangles with the same sides, as a rectangle's
    // halves): its Delaunay sign is that of a^2 + b^2 - l^2. After the flip of
    // a non-Delaunay edge the exact diagonal is below sqrt(a^2 + b^2); where
    // the rounded one is not certainly below (nearly cocircular: a rectangle),
    // a length a few units in the last place lower is, with no test. (below
    // passes the triangle inequality whenever l <= below does.)
    if (((a == c && b == d) || (a == d && b == c)) && a > 1e-100 && a < 1e100 && b > 1e-100 && b < 1e100 && l > 0 &&
        l < 1e100) {
      const double below = double_below_hypotenuse(a, b);
      if (l <= below * (1 + 16 * std::numeric_limits<double>::epsilon()) &&
          Traits::strict_triangle_inequality(below, a, b))
        return std::min(l, below);  // without a branch: for a rectangle, a coin toss
    }
  }
  for (int k = 0; k < 16 && Traits::delaunay_sign(a, b, l, c, d) == NEGATIVE; ++k) {
    const double shorter = next_double_below(l);  // l is positive and finite
    if (!Traits::strict_triangle_inequality(shorter, a, b) || !Traits::strict_triangle_inequality(shorter, c, d))
      break;
    l = shorter;
  }
  return l;
}

// The nearest double to l within 64 units in the last place that makes both
// faces (x, a, b) and (x, c, d) strictly triangular; throws if none does.
template <class Traits>
double nearest_length_keeping_triangles(double l, double a, double b, double c, double d) {
  const auto triangles = [&](double x) {
    return Traits::strict_triangle_inequality(x, a, b) && Traits::strict_triangle_inequality(x, c, d);
  };
  if (triangles(l)) return l;
  double up = l, down = l;
  for (int k = 0; k < 64; ++k) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    if (triangles(up)) return up;
    down = std::nextafter(down, 0.0);
    if (down > 0 && triangles(down)) return down;
  }
  std::ostringstream s;
  s.precision(17);
  s << "a flip would make a face thinner than a double can represent (its diagonal " << l << " with sides " << a
    << ", " << b << " and " << c << ", " << d << "): use the exact kernel";
  throw Invalid_geometry(s.str());
}

// The length to store for the diagonal l of a flip, rounded to double, whose
// new faces have the other sides a, b and c, d: l, or the nearest double that
// keeps both faces strictly triangular. The exact diagonal of a strictly convex
// diamond makes two triangles, but its rounding may not, where a new face is a
// needle thinner than a unit in the last place of its long sides (fuzzing
// found sides of 1e34 and 1e-8).
template <class Traits>
inline double flipped_length_keeping_triangles(double l, double a, double b, double c, double d) {
  // The common case without a branch per test: a double below the rounded sum of two
  // positive doubles is below their exact sum (and this excludes l <= 0 and NaN).
  if ((l < a + b) & (a < l + b) & (b < l + a) & (l < c + d) & (c < l + d) & (d < l + c)) return l;
  return nearest_length_keeping_triangles<Traits>(l, a, b, c, d);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
