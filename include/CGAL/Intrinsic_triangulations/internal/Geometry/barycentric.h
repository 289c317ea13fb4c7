// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_BARYCENTRIC_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_BARYCENTRIC_H

// Barycentric coordinates in a laid-out triangle: the point at given
// coordinates, the coordinates of a point (with the behaviour on a degenerate
// triangle that point tracking needs), and clamping coordinates to the simplex.

#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The point of barycentric coordinates b in the triangle c.
template <class FT>
Vector_2<FT> point_at(const std::array<Vector_2<FT>, 3>& c, const std::array<FT, 3>& b) {
  return {b[0] * c[0].x + b[1] * c[1].x + b[2] * c[2].x, b[0] * c[0].y + b[1] * c[1].y + b[2] * c[2].y};
}

// How barycentric() forms its ratios of signed areas. With A the face's
// twice_signed_area(c0, c1, c2), the formulas agree in exact arithmetic and
// round differently in double; each caller keeps the one its results were
// always computed with.
enum class Barycentric_formula {
  // b_k = a_k / (a_0 + a_1 + a_2), a_k = twice_signed_area(X, c_k+1, c_k+2):
  // they sum to one exactly with exact number types (integer coordinates).
  areas_at_point_over_their_sum,
  // b_0 = a_0 / A, b_1 = a_1 / A (a_k as above), b_2 = 1 - b_0 - b_1 (walks).
  areas_at_point_over_face,
  // b_k = twice_signed_area(c_k+1, c_k+2, X) / A for k = 0, 1, b_2 = 1 - b_0 - b_1
  // (point tracking).
  areas_at_corners_over_face,
  // b_k = the twice_signed_area of the face with X in place of c_k, over A
  // (ODT smoothing).
  point_in_place_of_corner_over_face
};

// The barycentric coordinates of X in the triangle c (not flat).
template <Barycentric_formula formula, class FT>
std::array<FT, 3> barycentric(const std::array<Vector_2<FT>, 3>& c, const Vector_2<FT>& X) {
  using enum Barycentric_formula;
  if constexpr (formula == areas_at_point_over_their_sum) {
    const FT a0 = twice_signed_area(X, c[1], c[2]), a1 = twice_signed_area(X, c[2], c[0]),
             a2 = twice_signed_area(X, c[0], c[1]);
    const FT s = a0 + a1 + a2;
    return {a0 / s, a1 / s, a2 / s};
  } else {
    const FT A = twice_signed_area(c[0], c[1], c[2]);
    if constexpr (formula == point_in_place_of_corner_over_face) {
      return {twice_signed_area(X, c[1], c[2]) / A, twice_signed_area(c[0], X, c[2]) / A,
              twice_signed_area(c[0], c[1], X) / A};
    } else {
      const FT b0 = formula == areas_at_point_over_face ? twice_signed_area(X, c[1], c[2]) / A
                                                        : twice_signed_area(c[1], c[2], X) / A;
      const FT b1 = formula == areas_at_point_over_face ? twice_signed_area(X, c[2], c[0]) / A
                                                        : twice_signed_area(c[2], c[0], X) / A;
      return {b0, b1, FT(1) - b0 - b1};
    }
  }
}

// Barycentric coordinates of X for point tracking: areas_at_corners_over_face,
// and on a degenerate triangle (zero or non-finite area) those of its corner
// nearest to X (the first of equally near ones), so that a point is never lost.
inline std::array<double, 3> barycentric_or_nearest_corner(const std::array<Vector_2<double>, 3>& c,
                                                           const Vector_2<double>& X) {
  const double A = twice_signed_area(c[0], c[1], c[2]);
  if (!(std::abs(A) > 0) || !std::isfinite(A)) {
    const double d0 = squared_distance(X, c[0]), d1 = squared_distance(X, c[1]), d2 = squared_distance(X, c[2]);
    if (d0 <= d1 && d0 <= d2) return {1, 0, 0};
    return d1 <= d2 ? std::array<double, 3>{0, 1, 0} : std::array<double, 3>{0, 0, 1};
  }
  return barycentric<Barycentric_formula::areas_at_corners_over_face>(c, X);
}

// Coordinates of a point just outside the face brought back to it: negative
// ones set to zero, the others divided by their sum.
template <class FT>
std::array<FT, 3> clamp_to_simplex(std::array<FT, 3> b) {
  FT s(0);
  for (FT& x : b) {
    if (x < FT(0)) x = FT(0);
    s = s + x;
  }
  for (FT& x : b) x = x / s;
  return b;
}

// clamp_to_simplex() for double coordinates that may come from a degenerate
// layout: what is not positive (a NaN too) is set to zero, and a sum that is
// not positive and finite gives the centroid.
inline std::array<double, 3> clamp_to_simplex_or_centroid(std::array<double, 3> b) {
  for (double& x : b)
    if (!(x > 0)) x = 0;
  const double s = b[0] + b[1] + b[2];
  if (!(s > 0) || !std::isfinite(s)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  return {b[0] / s, b[1] / s, b[2] / s};
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_BARYCENTRIC_H
