// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_FILTERED_ROOT_SUM_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_FILTERED_ROOT_SUM_H

// The exact sign of X1*sqrt(D2) + X2*sqrt(D1) for double lengths, where for
// each triple (u, v, w): X = u^2 + v^2 - w^2 and D = 4 u^2 v^2 - X^2 (16 times
// the squared area of the triangle u, v, w). Both the Delaunay test and the
// convexity test of a diamond have this form.
//
// Three stages: plain double with a forward error bound; error-free squares
// (fma) with a compensated sum, which settles nearly cocircular diamonds where
// X is tiny; exact rationals for true ties.

#include <CGAL/Intrinsic_triangulations/internal/length_formulas.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/enum.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

inline constexpr double unit_roundoff = std::numeric_limits<double>::epsilon() / 2;

// An approximation x of X = u^2 + v^2 - w^2 and a bound on |x - X|.
struct Approximate_value {
  double value;
  double error;
};

// Plain double evaluation: squares and sums each round once.
inline Approximate_value quick_difference_of_squares(double u, double v, double w) {
  const double s = u * u + v * v - w * w;
  return {s, 8 * unit_roundoff * (u * u + v * v + w * w)};
}

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// Error-free squares, then a compensated sum of the six parts (Ogita, Rump,
// Oishi's Sum2: error at most u|s| + gamma_5^2 sum|p_i|).
inline Approximate_value accurate_difference_of_squares(double u, double v, double w) {
  const double uh = u * u, ul = std::fma(u, u, -uh);
  const double vh = v * v, vl = std::fma(v, v, -vh);
  const double wh = -(w * w), wl = -std::fma(w, w, -(w * w));
  const double p[6] = {uh, vh, wh, ul, vl, wl};
  double s = p[0], c = 0, abs_sum = std::abs(p[0]);
  for (int i = 1; i < 6; ++i) {
    double e;
    two_sum(s, p[i], s, e);
    c += e;
    abs_sum += std::abs(p[i]);
  }
  const double r = s + c;
  return {r, 2 * unit_roundoff * std::abs(r) + 64 * unit_roundoff * unit_roundoff * abs_sum};
}

// Exact fallback on rationals.
inline Sign exact_root_sum_sign(double u1, double v1, double w1, double u2, double v2, double w2) {
  using Q = Exact_rational;
  const Q qu1(u1), qv1(v1), qw1(w1), qu2(u2), qv2(v2), qw2(w2);
  const Q a = qu1 * qu1, b = qv1 * qv1, c = qw1 * qw1, d = qu2 * qu2, e = qv2 * qv2, f = qw2 * qw2;
  const Q x1 = a + b - c, x2 = d + e - f;
  const Q d1 = sixteen_area_squared<Q>(a, b, c), d2 = sixteen_area_squared<Q>(d, e, f);
  return sign_of_root_sum<Q>(x1, d1, x2, d2);
}

// 16 area^2 = 4 u^2 v^2 - X^2 in double from an approximate X; returns false
// when the bound does not separate it from zero.
inline bool approximate_sixteen_area_squared(double u, double v, const Approximate_value& x, double& value,
                                             double& rel_error) {
  const double p = 4 * (u * u) * (v * v);
  const double xx = x.value * x.value;
  const double x_abs_err = x.error * (2 * std::abs(x.value) + x.error) + 2 * unit_roundoff * xx;
  value = p - xx;
  const double err = 4 * unit_roundoff * p + x_abs_err + unit_roundoff * std::abs(value);
  if (!(value > 2 * err)) return false;
  rel_error = err / value;
  return true;
}

inline Sign filtered_root_sum_sign(double u1, double v1, double w1, double u2, double v2, double w2) {
  // Keep every intermediate (degree 8 in the lengths) far from overflow and underflow.
  const auto in_range = [](double t) { return t > 1e-30 && t < 1e30; };
  if (!(in_range(u1) && in_range(v1) && in_range(w1) && in_range(u2) && in_range(v2) && in_range(w2)))
    return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);

  Approximate_value x1 = quick_difference_of_squares(u1, v1, w1);
  Approximate_value x2 = quick_difference_of_squares(u2, v2, w2);
  if (std::abs(x1.value) <= x1.error) {
    x1 = accurate_difference_of_squares(u1, v1, w1);
    if (std::abs(x1.value) <= x1.error) return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  }
  if (std::abs(x2.value) <= x2.error) {
    x2 = accurate_difference_of_squares(u2, v2, w2);
    if (std::abs(x2.value) <= x2.error) return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  }
  const bool p1 = x1.value > 0, p2 = x2.value > 0;
  if (p1 == p2) return p1 ? POSITIVE : NEGATIVE;

  // Opposite signs: compare x1^2 D2 with x2^2 D1.
  double d1, d2, rd1, rd2;
  if (!approximate_sixteen_area_squared(u1, v1, x1, d1, rd1) || !approximate_sixteen_area_squared(u2, v2, x2, d2, rd2))
    return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  const double rx1 = x1.error / std::abs(x1.value), rx2 = x2.error / std::abs(x2.value);
  if (rx1 > 1e-6 || rx2 > 1e-6 || rd1 > 1e-6 || rd2 > 1e-6) return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  const double lhs = x1.value * x1.value * d2, rhs = x2.value * x2.value * d1;
  const double rl = 2.1 * rx1 + rd2 + 3 * unit_roundoff, rr = 2.1 * rx2 + rd1 + 3 * unit_roundoff;
  const double diff = lhs - rhs;
  const double bound = rl * lhs + rr * rhs + 2 * unit_roundoff * (lhs + rhs);
  if (std::abs(diff) <= bound) return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  const Sign s = diff > 0 ? POSITIVE : NEGATIVE;
  return p1 ? s : Sign(-int(s));
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
