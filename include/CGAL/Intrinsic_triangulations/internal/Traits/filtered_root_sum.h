// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_FILTERED_ROOT_SUM_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_FILTERED_ROOT_SUM_H

// The exact sign of X1*sqrt(D2) + X2*sqrt(D1) for double lengths, where for
// each triple (u, v, w): X = u^2 + v^2 - w^2 and D = 4 u^2 v^2 - X^2 (16 times
// the squared area of the triangle u, v, w). Both the Delaunay test and the
// convexity test of a diamond have this form: with alpha the angle opposite w,
// it is the sign of cot(alpha1) + cot(alpha2), that is of sin(alpha1 + alpha2),
// whether alpha1 + alpha2 is below pi.
//
// Stages: plain X1 and X2 of the same sign, in double with a forward error
// bound; for clear opposite signs, the sign of cos(alpha1) + cos(alpha2)
// (alpha1 + alpha2 < pi iff cos(alpha1) > cos(pi - alpha2)), that is of
// X1 u2 v2 + X2 u1 v1, a polynomial without square roots, in plain double;
// X from error-free squares where it is too small for its bound (nearly right
// corners; once for mirror triangles); for opposite signs, X1 u2 v2 + X2 u1 v1
// from those, then a comparison of X1^2 D2 with X2^2 D1 in double, then
// double-double; an exact ring type (Mpzf, else rationals) for true ties. The
// triangles must not be degenerate (D1, D2 > 0: the strict triangle
// inequality), for the cosine form.

#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/processor_features.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Mpzf.h>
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

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// Whether the build has a hardware fma (then std::fma is one instruction).
#if defined(__FMA__) || defined(FP_FAST_FMA)
inline constexpr bool build_has_fma = true;
#else
inline constexpr bool build_has_fma = false;
#endif

// a * b = hi + lo exactly, barring overflow and underflow (the callers keep
// the lengths within 1e-30..1e30): with `HardwareFma`, one fma; otherwise
// Dekker's product on Veltkamp's split, inline (std::fma without hardware
// support is a library call, too slow for the predicate's hot path). Both
// give the same result.
template <bool HardwareFma = build_has_fma>
inline void exact_product(double a, double b, double& hi, double& lo) {
  hi = a * b;
  if constexpr (HardwareFma) {
    lo = std::fma(a, b, -hi);
  } else {
    const double ta = 134217729.0 * a, tb = 134217729.0 * b;  // 2^27 + 1
    const double ah = ta - (ta - a), al = a - ah, bh = tb - (tb - b), bl = b - bh;
    lo = ((ah * bh - hi) + ah * bl + al * bh) + al * bl;
  }
}

// X = u^2 + v^2 - w^2 from error-free squares u^2 = uh + ul (and so on).
// The callers need it when X is too close to zero for the plain bound, that
// is, when uh + vh nearly equals wh (a corner nearly a right angle). Then,
// with uh + vh = s + e exactly (two_sum), s - wh is exact (Sterbenz: s and wh
// within a factor 2 of each other), and only the small parts e + ul + vl - wl
// round, three times, each by at most u of their sum of magnitudes m: the
// error is at most u|r| + 2.01 u m, bounded by 2u|r| + 4u m. This replaces a
// compensated sum of the six parts, a chain of five dependent two_sums, which
// stays for other inputs (Ogita, Rump, Oishi's Sum2: error at most
// u|s| + gamma_5^2 sum|p_i|).
template <bool HardwareFma>
inline Approximate_value accurate_difference_of_squares_with(double u, double v, double w) {
  double uh, ul, vh, vl, wh, wl;
  exact_product<HardwareFma>(u, u, uh, ul);
  exact_product<HardwareFma>(v, v, vh, vl);
  exact_product<HardwareFma>(w, w, wh, wl);
  double s, e;
  two_sum(uh, vh, s, e);
  if (s <= 2 * wh && wh <= 2 * s) {
    const double r = (s - wh) + ((e + ul) + (vl - wl));
    const double m = std::abs(e) + std::abs(ul) + std::abs(vl) + std::abs(wl);
    return {r, 2 * unit_roundoff * std::abs(r) + 4 * unit_roundoff * m};
  }
  const double p[6] = {uh, vh, -wh, ul, vl, -wl};
  double sum = p[0], c = 0, abs_sum = std::abs(p[0]);
  for (int i = 1; i < 6; ++i) {
    double err;
    two_sum(sum, p[i], sum, err);
    c += err;
    abs_sum += std::abs(p[i]);
  }
  const double r = sum + c;
  return {r, 2 * unit_roundoff * std::abs(r) + 64 * unit_roundoff * unit_roundoff * abs_sum};
}

// Builds without a hardware fma for x86-64 (the default flags) choose at run
// time: the fma instruction, where the processor has it, is about four times
// cheaper than Dekker's product.
#if !(defined(__FMA__) || defined(FP_FAST_FMA)) && defined(CGAL_INTRINSIC_TRIANGULATIONS_RUN_TIME_FEATURES)
#define CGAL_INTRINSIC_TRIANGULATIONS_FMA_AT_RUN_TIME 1
__attribute__((target("fma"))) inline Approximate_value accurate_difference_of_squares_by_fma(double u, double v,
                                                                                            double w) {
  return accurate_difference_of_squares_with<true>(u, v, w);
}
#endif

inline Approximate_value accurate_difference_of_squares(double u, double v, double w) {
#ifdef CGAL_INTRINSIC_TRIANGULATIONS_FMA_AT_RUN_TIME
  if (processor_features().fma) return accurate_difference_of_squares_by_fma(u, v, w);
#endif
  return accurate_difference_of_squares_with<build_has_fma>(u, v, w);
}

// Exact fallback. The expression is a polynomial in the doubles (no
// division), so an exact floating-point ring type suffices: CGAL's Mpzf where
// available (much faster than rationals), else exact rationals.
#ifdef CGAL_HAS_MPZF
using Exact_ring_for_doubles = Mpzf;
#else
using Exact_ring_for_doubles = Exact_rational;
#endif

inline Sign exact_root_sum_sign(double u1, double v1, double w1, double u2, double v2, double w2) {
  using Q = Exact_ring_for_doubles;
  const Q qu1(u1), qv1(v1), qw1(w1), qu2(u2), qv2(v2), qw2(w2);
  const Q a = qu1 * qu1, b = qv1 * qv1, c = qw1 * qw1, d = qu2 * qu2, e = qv2 * qv2, f = qw2 * qw2;
  const Q x1 = a + b - c, x2 = d + e - f;
  const Q d1 = sixteen_area_squared<Q>(a, b, c), d2 = sixteen_area_squared<Q>(d, e, f);
  return sign_of_root_sum<Q>(x1, d1, x2, d2);
}

// Double-double arithmetic (unevaluated sums hi + lo), for the stage that
// settles nearly cocircular diamonds whose X are not small (isosceles
// trapezoids of CAD tessellations).
struct Double_double {
  double hi, lo;
};
inline Double_double dd_square(double a) {
  Double_double r;
  exact_product(a, a, r.hi, r.lo);
  return r;
}
inline Double_double dd_add(const Double_double& a, const Double_double& b) {
  double s, e;
  two_sum(a.hi, b.hi, s, e);
  e += a.lo + b.lo;
  const double hi = s + e;
  return {hi, e - (hi - s)};
}
inline Double_double dd_neg(const Double_double& a) { return {-a.hi, -a.lo}; }
inline Double_double dd_mul(const Double_double& a, const Double_double& b) {
  double p, e;
  exact_product(a.hi, b.hi, p, e);
  e += a.hi * b.lo + a.lo * b.hi;
  const double hi = p + e;
  return {hi, e - (hi - p)};
}

// Sign of X1^2 D2 - X2^2 D1 in double-double with a generous error bound
// (each operation errs by a few 2^-104 of the magnitudes involved); ZERO
// when the bound does not decide.
inline Sign dd_compare_sign(double u1, double v1, double w1, double u2, double v2, double w2) {
  const Double_double a = dd_square(u1), b = dd_square(v1), c = dd_square(w1);
  const Double_double d = dd_square(u2), e = dd_square(v2), f = dd_square(w2);
  const Double_double x1 = dd_add(dd_add(a, b), dd_neg(c)), x2 = dd_add(dd_add(d, e), dd_neg(f));
  const Double_double four{4, 0};
  const Double_double d1 = dd_add(dd_mul(four, dd_mul(a, b)), dd_neg(dd_mul(x1, x1)));
  const Double_double d2 = dd_add(dd_mul(four, dd_mul(d, e)), dd_neg(dd_mul(x2, x2)));
  const Double_double p = dd_add(dd_mul(dd_mul(x1, x1), d2), dd_neg(dd_mul(dd_mul(x2, x2), d1)));
  const double s1 = a.hi + b.hi + c.hi, s2 = d.hi + e.hi + f.hi;
  const double magnitude = s1 * s1 * (4 * d.hi * e.hi + s2 * s2) + s2 * s2 * (4 * a.hi * b.hi + s1 * s1);
  const double bound = 1e-28 * magnitude;
  if (p.hi > bound) return POSITIVE;
  if (p.hi < -bound) return NEGATIVE;
  return ZERO;
}

// 16 area^2 = 4 u^2 v^2 - X^2 in double from an approximate X, and a bound
// on its error; returns false when the bound does not separate it from zero.
inline bool approximate_sixteen_area_squared(double u, double v, const Approximate_value& x, double& value,
                                             double& error) {
  const double p = 4 * (u * u) * (v * v);
  const double xx = x.value * x.value;
  const double x_abs_err = x.error * (2 * std::abs(x.value) + x.error) + 2 * unit_roundoff * xx;
  value = p - xx;
  error = 4 * unit_roundoff * p + x_abs_err + unit_roundoff * std::abs(value);
  return value > 2 * error;
}

inline Sign filtered_root_sum_sign(double u1, double v1, double w1, double u2, double v2, double w2) {
  // Stage 1, the common case: both signs clear in plain double. The bound
  // 8u * (sum of squares) covers the roundings as long as the sums are far
  // from overflow and underflow (subnormal squares err by far less).
  const double a = u1 * u1, b = v1 * v1, c = w1 * w1, d = u2 * u2, e = v2 * v2, f = w2 * w2;
  const double s1 = a + b + c, s2 = d + e + f;
  Approximate_value x1{a + b - c, 8 * unit_roundoff * s1}, x2{d + e - f, 8 * unit_roundoff * s2};
  const double q1 = u1 * v1, q2 = u2 * v2;
  if (s1 > 1e-280 && s1 < 1e280 && s2 > 1e-280 && s2 < 1e280) {
    if (x1.value > x1.error && x2.value > x2.error) return POSITIVE;
    if (x1.value < -x1.error && x2.value < -x2.error) return NEGATIVE;
    // Stage 2, clear opposite signs: y = X1 u2 v2 + X2 u1 v1 in plain double.
    // With s < 1e60 and u v > 1e-60 every length is in 1e-90..1e30, so nothing
    // overflows or leaves the normal range. Each X errs by at most 8u s and
    // |X| <= s, so with the roundings of u v, of the products and of the sum,
    // y errs by at most 11.1u (s1 u2 v2 + s2 u1 v1): 16u covers it and the
    // rounding of the bound itself.
    if (std::abs(x1.value) > x1.error && std::abs(x2.value) > x2.error && s1 < 1e60 && s2 < 1e60 && q1 > 1e-60 &&
        q2 > 1e-60) {
      const double y = x1.value * q2 + x2.value * q1;
      if (std::abs(y) > 16 * unit_roundoff * (s1 * q2 + s2 * q1)) return y > 0 ? POSITIVE : NEGATIVE;
    }
  }
  // Keep every intermediate (degree 8 in the lengths) far from overflow and underflow.
  const auto in_range = [](double t) { return t > 1e-30 && t < 1e30; };
  if (!(in_range(u1) && in_range(v1) && in_range(w1) && in_range(u2) && in_range(v2) && in_range(w2)))
    return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);

  // Mirror triangles (a rectangle's two halves): the same X, whose sign is the answer.
  if (w1 == w2 && ((u1 == u2 && v1 == v2) || (u1 == v2 && v1 == u2))) {
    if (std::abs(x1.value) <= x1.error) {
      x1 = accurate_difference_of_squares(u1, v1, w1);
      if (std::abs(x1.value) <= x1.error) return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
    }
    // x1 is not zero. From its sign bit, not a comparison that the compiler
    // would turn into a branch: on CAD meshes this outcome is a coin toss.
    return static_cast<Sign>(1 - 2 * int(std::signbit(x1.value)));
  }

  // Stage 3: an X too close to zero for its plain bound is evaluated accurately.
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

  // Opposite signs: y = x1 u2 v2 + x2 u1 v1 as in stage 2, from the accurate
  // x and their error bounds (the lengths are in 1e-30..1e30 here).
  {
    const double y = x1.value * q2 + x2.value * q1;
    const double bound = (x1.error + 3 * unit_roundoff * std::abs(x1.value)) * q2 +
                         (x2.error + 3 * unit_roundoff * std::abs(x2.value)) * q1;
    if (std::abs(y) > 1.001 * bound + 2 * unit_roundoff * std::abs(y)) return y > 0 ? POSITIVE : NEGATIVE;
  }
  // Then compare x1^2 D2 with x2^2 D1. With relative errors r of
  // x1, x2 (at most 1e-6) and of d1, d2, the products err by at most
  // (2.1 r_x + r_d + 3u) of themselves; written without divisions.
  double d1, d2, ed1, ed2;
  if (!approximate_sixteen_area_squared(u1, v1, x1, d1, ed1) || !approximate_sixteen_area_squared(u2, v2, x2, d2, ed2))
    return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  const double ax1 = std::abs(x1.value), ax2 = std::abs(x2.value);
  if (x1.error > 1e-6 * ax1 || x2.error > 1e-6 * ax2 || ed1 > 1e-6 * d1 || ed2 > 1e-6 * d2)
    return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  const double xx1 = x1.value * x1.value, xx2 = x2.value * x2.value;
  const double lhs = xx1 * d2, rhs = xx2 * d1;
  const double diff = lhs - rhs;
  const double bound = 2.1 * x1.error * ax1 * d2 + ed2 * xx1 + 2.1 * x2.error * ax2 * d1 + ed1 * xx2 +
                       5 * unit_roundoff * (lhs + rhs);
  Sign s = diff > 0 ? POSITIVE : NEGATIVE;
  if (std::abs(diff) <= bound) {
    s = dd_compare_sign(u1, v1, w1, u2, v2, w2);
    if (s == ZERO) return exact_root_sum_sign(u1, v1, w1, u2, v2, w2);
  }
  return p1 ? s : Sign(-int(s));
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
