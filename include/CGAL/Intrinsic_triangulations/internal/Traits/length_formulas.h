// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_LENGTH_FORMULAS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_LENGTH_FORMULAS_H

// Formulas of triangle and diamond geometry from edge lengths, templated over
// the number type so that the three traits models share one text.

#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// Sign of X*sqrt(D2) + Y*sqrt(D1), for D1, D2 > 0, from exact comparisons of
// polynomials only. With Interval_nt the conversions to certain values throw
// Uncertain_conversion_exception, which the filtered traits catch.
template <class NT>
Sign sign_of_root_sum(const NT& X, const NT& D1, const NT& Y, const NT& D2) {
  const Sign sx = make_certain(CGAL::sign(X));
  const Sign sy = make_certain(CGAL::sign(Y));
  if (sx != NEGATIVE && sy != NEGATIVE) return (sx == ZERO && sy == ZERO) ? ZERO : POSITIVE;
  if (sx != POSITIVE && sy != POSITIVE) return (sx == ZERO && sy == ZERO) ? ZERO : NEGATIVE;
  // Opposite signs: compare the squares of the two terms.
  const NT lhs = X * X * D2, rhs = Y * Y * D1;
  const Comparison_result c = make_certain(CGAL::compare(lhs, rhs));
  return sx == POSITIVE ? Sign(c) : Sign(-int(c));
}

// 16 * area^2 of a triangle with squared sides a2, b2 and c2 (c2 opposite the corner of the other two).
template <class NT>
NT sixteen_area_squared(const NT& a2, const NT& b2, const NT& c2) {
  const NT x = a2 + b2 - c2;
  return NT(4) * a2 * b2 - x * x;
}

// Sign of the cotangent sum of the two angles opposite an edge of squared length e2, in faces
// with the other squared sides (a2, b2) and (c2, d2). Non-negative means locally Delaunay.
template <class NT>
Sign delaunay_sign_from_squares(const NT& a2, const NT& b2, const NT& e2, const NT& c2, const NT& d2) {
  const NT x = a2 + b2 - e2, y = c2 + d2 - e2;
  return sign_of_root_sum<NT>(x, sixteen_area_squared<NT>(a2, b2, e2), y, sixteen_area_squared<NT>(c2, d2, e2));
}

// Sign of sin(alpha1 + alpha2) at the corner A of a diamond, alpha1 in the face (A,B,C),
// alpha2 in (A,D,B); positive iff the diamond's angle at A is below pi.
template <class NT>
Sign convex_corner_sign_from_squares(const NT& ab2, const NT& ac2, const NT& bc2, const NT& ad2, const NT& bd2) {
  const NT p1 = ab2 + ac2 - bc2, p2 = ab2 + ad2 - bd2;
  // sin(a1 + a2) = sin a1 cos a2 + cos a1 sin a2, each term scaled by positive 4 |AB|^2 |AC| |AD|.
  return sign_of_root_sum<NT>(p1, sixteen_area_squared<NT>(ab2, ac2, bc2), p2,
                              sixteen_area_squared<NT>(ab2, ad2, bd2));
}

// 16 area^2 of a triangle with floating-point sides a, b, c by Kahan's
// arrangement of Heron's formula, accurate for needles; 0 when the triangle
// inequality fails.
template <class NT>
NT sixteen_area_squared_Kahan(NT a, NT b, NT c) {
  static_assert(std::is_floating_point_v<NT>);
  if (a < b) std::swap(a, b);
  if (a < c) std::swap(a, c);
  if (b < c) std::swap(b, c);
  const NT p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > NT(0) ? p : NT(0);
}

// Area of a triangle with sides a, b, c: Kahan's arrangement in floating
// point; 0 when the triangle inequality fails.
// Exact number types take Heron's formula as it is: it is exact there, and
// the comparisons of Kahan's sort would cost exact zero tests (exponential
// for CORE::Expr when two sides are equal but built differently).
template <class NT>
NT triangle_area(NT a, NT b, NT c) {
  if constexpr (!std::is_floating_point_v<NT>) {
    // From the squares: with exact sides that are roots of rationals, Heron's sums of the sides would
    // be expressions over three roots, their product's root nested over them.
    using CGAL::sqrt;
    return sqrt(sixteen_area_squared<NT>(a * a, b * b, c * c)) / NT(4);
  } else {
    return std::sqrt(sixteen_area_squared_Kahan(a, b, c)) / NT(4);
  }
}

// Position of the apex of a triangle laid out with base from (0,0) to (base,0):
// the apex is at distance `to_first` from the origin and `to_second` from (base,0),
// above the base (y > 0) for `above`, below otherwise.
template <class NT>
std::pair<NT, NT> apex_position(const NT& base, const NT& to_first, const NT& to_second, bool above) {
  const NT x = (to_first * to_first - to_second * to_second + base * base) / (NT(2) * base);
  const NT y = NT(2) * triangle_area(base, to_first, to_second) / base;
  return {x, above ? y : -y};
}

// The squared other diagonal of the diamond (A,B,C) + (B,A,D) glued along AB,
// from the squared sides. Laid out with A at the origin and B on the x-axis,
// 2|AB| (x_C - x_D) = CA^2 - BC^2 - AD^2 + DB^2 and 2|AB| y_C, -2|AB| y_D are
// the square roots of 16 area^2 of the two triangles, so that
// 4 AB^2 CD^2 = (x term)^2 + D1 + D2 + 2 sqrt(D1 D2): one square root, of a
// product that is a square when both areas are rational (flat inputs) or equal.
template <class NT>
NT flipped_squared_diagonal(const NT& ab2, const NT& bc2, const NT& ca2, const NT& ad2, const NT& db2) {
  using CGAL::sqrt;
  const NT d1 = sixteen_area_squared<NT>(ab2, ca2, bc2), d2 = sixteen_area_squared<NT>(ab2, ad2, db2);
  const NT x = ca2 - bc2 - ad2 + db2;
  return (x * x + d1 + d2 + NT(2) * sqrt(d1 * d2)) / (NT(4) * ab2);
}

// The length of the other diagonal of the diamond in double, with one
// division and no apex positions: laid out with AB on the x-axis, 2|AB| (x_C - x_D) = (|CA|^2 - |BC|^2) -
// (|AD|^2 - |DB|^2), where the |AB|^2 of the two abscissae cancels before
// any rounding, and 2|AB| (y_C - y_D) is the sum of 4 times the two areas.
// Its error is of the order of the apex positions' (apex_position()) in double, about
// 2u (1 + condition) at most (the Robustness tests of the flipped diagonal
// check 8u (1 + condition) against exact arithmetic).
inline double flipped_diagonal_of_doubles(double ab, double bc, double ca, double ad, double db) {
  if (ca == db && bc == ad) {
    // A parallelogram (a rectangle split by a diagonal, common in CAD meshes):
    // AB^2 + CD^2 = 2 (CA^2 + BC^2). With CD^2 >= AB^2 / 2 the cancellation
    // costs little: the error is at most about 9u of CD^2, 4.5u of CD.
    const double ab2 = ab * ab, cd2 = 2 * (ca * ca + bc * bc) - ab2;
    if (cd2 >= 0.5 * ab2 && ab2 < 1e300) return std::sqrt(cd2);
  }
  const double n = (ca - bc) * (ca + bc) - (ad - db) * (ad + db);
  const double m =
      std::sqrt(sixteen_area_squared_Kahan(ab, bc, ca)) + std::sqrt(sixteen_area_squared_Kahan(ab, ad, db));
  const double r = 1 / (2 * ab);
  const double dx = n * r, dy = m * r;
  return std::sqrt(dx * dx + dy * dy);
}

// The next double below x, for a positive finite x (one step of the bit
// pattern: cheaper than std::nextafter, which handles every case).
inline double next_double_below(double x) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) - 1); }

// A double l with l^2 < a^2 + b^2 exactly, a few units in the last place below
// sqrt(a^2 + b^2), for a, b in 1e-100..1e100. With u the unit roundoff:
// s = a*a + b*b rounded is at most (a^2 + b^2)(1 + u)^2, s (1 - 4u) rounded
// at most (a^2 + b^2)(1 - u), its rounded square root r at most
// sqrt(that)(1 + u), and one step down takes off more than u r.
inline double double_below_hypotenuse(double a, double b) {
  const double s = a * a + b * b;
  const double r = std::sqrt(s * (1 - 2 * std::numeric_limits<double>::epsilon()));
  return next_double_below(r);  // r > 0
}

// Whether each corner of a triangle of sides l0, l1, l2 (corner k opposite
// side k) is certainly acute: l_(k+1)^2 + l_(k+2)^2 - l_k^2 > 0 beyond the
// rounding errors of its evaluation in double (8 units of roundoff of the sum
// of the squares, whatever the order of that sum; squares far from overflow
// and underflow). False only means "not certain".
inline std::array<bool, 3> certainly_acute_corners(double l0, double l1, double l2) {
  const double a = l0 * l0, b = l1 * l1, c = l2 * l2;
  const double s = a + b + c;
  const double bound = 4 * std::numeric_limits<double>::epsilon() * s;
  const bool in_range = s > 1e-280 && s < 1e280;
  return {in_range && b + c - a > bound, in_range && c + a - b > bound, in_range && a + b - c > bound};
}

// First-order condition number of the flipped diagonal in double: a bound on
// how much a relative perturbation of the five lengths (their rounding) is
// amplified in the new diagonal. About 1 for well-shaped diamonds; large when
// an old triangle is nearly flat (its apex is poorly determined by the
// lengths) or a needle (the apex's abscissa cancels); infinite when degenerate.
inline double flipped_diagonal_condition(double ab, double bc, double ca, double ad, double db) {
  const std::pair<double, double> c = apex_position(ab, ca, bc, true);
  const std::pair<double, double> d = apex_position(ab, ad, db, false);
  const double yc = c.second, yd = -d.second;
  const double dx = c.first - d.first, dy = yc + yd;
  const double cd = std::sqrt(dx * dx + dy * dy);
  if (!(yc > 0 && yd > 0 && cd > 0)) return std::numeric_limits<double>::infinity();
  // |d apex| per unit relative change of each length: the abscissa from the law of
  // cosines, the ordinate from y^2 = side^2 - x^2.
  const double sx_c = (ca * ca + bc * bc + ab * ab) / ab, sx_d = (ad * ad + db * db + ab * ab) / ab;
  const double sy_c = (ca * ca + std::abs(c.first) * sx_c) / yc, sy_d = (ad * ad + std::abs(d.first) * sx_d) / yd;
  return (std::abs(dx) * (sx_c + sx_d) + dy * (sy_c + sy_d)) / (cd * cd);
}

// The corner angle between sides b and c, opposite side a, in radians, from double lengths.
inline double corner_angle(double a, double b, double c) {
  const double area4 = 4.0 * triangle_area(a, b, c);
  return std::atan2(area4, b * b + c * c - a * a);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
