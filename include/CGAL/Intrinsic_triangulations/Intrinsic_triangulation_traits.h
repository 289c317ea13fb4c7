// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTRINSIC_TRIANGULATION_TRAITS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTRINSIC_TRIANGULATION_TRAITS_H

#include <CGAL/Intrinsic_triangulations/Exact_real.h>
#include <CGAL/Intrinsic_triangulations/concepts.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/filtered_root_sum.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <CGAL/CORE_Expr.h>

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

/// \file Intrinsic_triangulation_traits.h
/// The three number traits models: filtered (default), plain double, exact.

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// The geometric constructions shared by the two double-length models.
struct Double_length_constructions {
  using FT = double;
  static double to_double(double x) { return x; }
  static double from_double(double x) { return x; }
  static double sqrt(double x) { return std::sqrt(x); }
  static double area(double a, double b, double c) { return triangle_area(a, b, c); }
  static double flipped_length(double ab, double bc, double ca, double ad, double db) {
    return flipped_diagonal_of_doubles(ab, bc, ca, ad, db);
  }
};

// The sign of `f` of the squares of `x...` in interval arithmetic, when the
// lengths are `Exact_real`s with rational squares and the intervals decide it.
template <class F, class... X>
std::optional<Sign> filtered_sign_of_squares(const F& f, const X&... x) {
  if constexpr ((std::is_same_v<X, Exact_real> && ...)) {
    if (!(x.has_rational_square() && ...)) return std::nullopt;
    ((void)x.square_interval(), ...);  // computed (by MPFR) before the rounding mode changes
    Protect_FPU_rounding<true> protect;
    try {
      using I = Interval_nt<false>;
      return Sign(f(I(x.square_interval().first, x.square_interval().second)...));
    } catch (Uncertain_conversion_exception&) {
      return std::nullopt;
    }
  } else {
    (void)f; ((void)x, ...);
    return std::nullopt;
  }
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsTraits
///
/// The default traits: edge lengths are `double`, and every predicate is
/// *exact on the stored lengths*: the Delaunay test, the convexity of a
/// diamond and the triangle inequality return the sign of the exact real
/// expression of the stored `double` values. A forward error bound decides
/// the common case in `double`; error-free squares (a fused multiply-add,
/// chosen at run time on x86-64 when the build does not target it, or
/// Dekker's product on processors without one), summed exactly but for their
/// small parts, settle nearly cocircular diamonds, double-double arithmetic the near ties of
/// opposite signs; an exact floating-point ring type (`CGAL::Mpzf`, else
/// `CGAL::Exact_rational`) decides true ties. The new diagonal of a flip is
/// rounded to a `double`, so a flip is exact up to one rounding of the new
/// length; the sequence of flips is the one exact arithmetic would choose for
/// those stored lengths.
///
/// \cgalModels `IntrinsicTriangulationTraits`
struct Filtered_intrinsic_traits : internal::Double_length_constructions {
  /// The name used by the CLI (`--kernel filtered`).
  static constexpr const char* name() { return "filtered"; }
  /// Predicates are exact on the stored lengths.
  static constexpr bool has_exact_predicates = true;
  /// Constructions (flipped diagonals) round to `double`.
  static constexpr bool has_exact_constructions = false;

  /// Sign of the sum of the cotangents of the two angles opposite an edge of
  /// length `e`, in faces with the other sides `(a, b)` and `(c, d)`.
  static Sign delaunay_sign(double a, double b, double e, double c, double d) {
    return internal::filtered_root_sum_sign(a, b, e, c, d, e);
  }

  /// Sign of the sine of the angle at corner `A` of the diamond `(A,B,C)+(A,D,B)`.
  static Sign convex_corner_sign(double ab, double ac, double bc, double ad, double bd) {
    return internal::filtered_root_sum_sign(ab, ac, bc, ab, ad, bd);
  }

  /// Whether `a < b + c`, `b < c + a` and `c < a + b` hold exactly.
  static bool strict_triangle_inequality(double a, double b, double c) {
    if (!(a > 0 && b > 0 && c > 0) || !(a + b + c < std::numeric_limits<double>::infinity())) return false;
    return less_than_sum(a, b, c) && less_than_sum(b, c, a) && less_than_sum(c, a, b);
  }

private:
  // x < y + z, decided exactly: with rounding to nearest, a double x below
  // (above) the rounded sum s is below (above) the exact sum, and when x == s
  // the sign of the sum's rounding error (Knuth's two_sum, exact barring
  // overflow, which the caller excludes) decides.
  static bool less_than_sum(double x, double y, double z) {
    const double s = y + z;
    if (x != s) return x < s;
    double rounded, error;
    internal::two_sum(y, z, rounded, error);
    return error > 0;
  }

};

/// \ingroup PkgIntrinsicTriangulationsTraits
///
/// Plain floating point: lengths are `double` and predicates are evaluated in
/// `double`, with no guarantee. Near-degenerate configurations may be decided
/// wrongly (an edge left non-Delaunay, or a flip cycle, which
/// `flip_to_Delaunay` reports with `Non_termination`). It is the reference
/// point for speed.
///
/// \cgalModels `IntrinsicTriangulationTraits`
struct Double_intrinsic_traits : internal::Double_length_constructions {
  /// The name used by the CLI (`--kernel double`).
  static constexpr const char* name() { return "double"; }
  /// Predicates are evaluated in floating point.
  static constexpr bool has_exact_predicates = false;
  /// Constructions round to `double`.
  static constexpr bool has_exact_constructions = false;

  /// Sign of the cotangent sum opposite an edge, evaluated in `double`.
  static Sign delaunay_sign(double a, double b, double e, double c, double d) {
    const double a2 = a * a, b2 = b * b, e2 = e * e;
    const double c2 = c * c, d2 = d * d;
    const double x = a2 + b2 - e2, y = c2 + d2 - e2;
    const double d1 = 4 * a2 * b2 - x * x, dd2 = 4 * c2 * d2 - y * y;
    const double v = x * std::sqrt((std::max)(dd2, 0.0)) + y * std::sqrt((std::max)(d1, 0.0));
    return CGAL::sign(v);
  }
  /// Sign of the sine of the diamond angle at `A`, in `double`.
  static Sign convex_corner_sign(double ab, double ac, double bc, double ad, double bd) {
    const double ab2 = ab * ab, ac2 = ac * ac, bc2 = bc * bc, ad2 = ad * ad, bd2 = bd * bd;
    const double p1 = ab2 + ac2 - bc2, p2 = ab2 + ad2 - bd2;
    const double d1 = 4 * ab2 * ac2 - p1 * p1, d2 = 4 * ab2 * ad2 - p2 * p2;
    return CGAL::sign(p1 * std::sqrt((std::max)(d2, 0.0)) + p2 * std::sqrt((std::max)(d1, 0.0)));
  }
  /// The strict triangle inequality in `double`.
  static bool strict_triangle_inequality(double a, double b, double c) {
    return a > 0 && b > 0 && c > 0 && std::isfinite(a + b + c) && a < b + c && b < c + a && c < a + b;
  }
};

/// \ingroup PkgIntrinsicTriangulationsTraits
///
/// Fully exact: lengths are exact real numbers, and every construction and
/// predicate is exact, so that the intrinsic geometry after any sequence of
/// operations is exactly the input's. With the default length type,
/// `Exact_real`, a length is the square root of a rational wherever it can
/// be (every input edge, since coordinates are rational; on a flat input every
/// edge a flip makes), and every predicate is a polynomial in the squared
/// lengths: then the predicates are rational arithmetic, exact ties included.
/// Elsewhere a flip's new length is the square root of an expression in the
/// squared lengths of its diamond with one square root (see
/// `internal::flipped_squared_diagonal`), decided by `CORE::Expr`.
///
/// \tparam ExactFT a number type with exact `sqrt`, comparisons and arithmetic
/// (`Exact_real` by default; `CORE::Expr` works too, with expressions that
/// nest deeper with every flip).
///
/// \cgalModels `IntrinsicTriangulationTraits`
template <class ExactFT = Exact_real>
struct Exact_intrinsic_traits {
  /// The length type.
  using FT = ExactFT;
  /// The name used by the CLI (`--kernel exact`).
  static constexpr const char* name() { return "exact"; }
  /// Predicates are exact.
  static constexpr bool has_exact_predicates = true;
  /// Constructions are exact.
  static constexpr bool has_exact_constructions = true;

  /// Converts to `double` (nearest, up to the rounding of a square root).
  static double to_double(const FT& x) { return CGAL::to_double(x); }
  /// Converts a `double` exactly.
  static FT from_double(double x) { return FT(x); }
  /// The exact square root.
  static FT sqrt(const FT& x) { return CGAL::sqrt(x); }
  /// The exact area, from the squared sides.
  static FT area(const FT& a, const FT& b, const FT& c) {
    return sqrt(internal::sixteen_area_squared<FT>(a * a, b * b, c * c)) / FT(4);
  }
  /// The exact new diagonal: the square root of its square from the squared sides.
  static FT flipped_length(const FT& ab, const FT& bc, const FT& ca, const FT& ad, const FT& db) {
    return sqrt(internal::flipped_squared_diagonal<FT>(ab * ab, bc * bc, ca * ca, ad * ad, db * db));
  }
  /// The exact sign of the cotangent sum.
  static Sign delaunay_sign(const FT& a, const FT& b, const FT& e, const FT& c, const FT& d) {
    if (const std::optional<Sign> s = internal::filtered_sign_of_squares(
            [](const auto&... x) { return internal::delaunay_sign_from_squares(x...); }, a, b, e, c, d))
      return *s;
    return internal::delaunay_sign_from_squares<FT>(a * a, b * b, e * e, c * c, d * d);
  }
  /// The exact sign of the sine of the diamond angle at `A`.
  static Sign convex_corner_sign(const FT& ab, const FT& ac, const FT& bc, const FT& ad, const FT& bd) {
    if (const std::optional<Sign> s = internal::filtered_sign_of_squares(
            [](const auto&... x) { return internal::convex_corner_sign_from_squares(x...); }, ab, ac, bc, ad, bd))
      return *s;
    return internal::convex_corner_sign_from_squares<FT>(ab * ab, ac * ac, bc * bc, ad * ad, bd * bd);
  }
  /// The exact strict triangle inequality: for positive sides, the same as a
  /// positive 16 area^2 (at most one of `b + c - a`, `c + a - b`, `a + b - c`
  /// can fail to be positive, and the product of the three has its sign).
  static bool strict_triangle_inequality(const FT& a, const FT& b, const FT& c) {
    if (!(CGAL::is_positive(a) && CGAL::is_positive(b) && CGAL::is_positive(c))) return false;
    if (const std::optional<Sign> s = internal::filtered_sign_of_squares(
            [](const auto&... x) { return CGAL::sign(internal::sixteen_area_squared(x...)); }, a, b, c))
      return *s == POSITIVE;
    return CGAL::is_positive(internal::sixteen_area_squared<FT>(a * a, b * b, c * c));
  }
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
