// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_POINT_LAYOUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_POINT_LAYOUT_H

// Small 2D layout helpers in double for point tracking: triangles laid out
// from their side lengths, barycentric coordinates, clamping to a face.

#include <CGAL/Intrinsic_triangulations/internal/length_formulas.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

struct Point2 {
  double x = 0, y = 0;
};

// The apex of a triangle with base (0,0) -> (base,0), at distance `to_first`
// from the origin and `to_second` from (base,0), above the base.
inline Point2 apex_in_frame(double base, double to_first, double to_second) {
  const auto a = apex_position(base, to_first, to_second, true);
  return {a.first, a.second};
}

// The apex left of P -> Q of the triangle with sides |PQ| = l_base, |Q apex| =
// l_next, |apex P| = l_prev; the frame is the actual direction of P -> Q.
inline Point2 apex_on(Point2 P, Point2 Q, double l_base, double l_next, double l_prev) {
  const Point2 a = apex_in_frame(l_base, l_prev, l_next);
  double ux = Q.x - P.x, uy = Q.y - P.y;
  const double n = std::hypot(ux, uy);
  if (n > 0) { ux /= n; uy /= n; } else { ux = 1; uy = 0; }
  return {P.x + a.x * ux - a.y * uy, P.y + a.x * uy + a.y * ux};
}

// Barycentric coordinates of p with respect to (a, b, c); a degenerate
// triangle gives the coordinates of its nearest corner.
inline std::array<double, 3> barycentric(Point2 p, Point2 a, Point2 b, Point2 c) {
  const double d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(std::abs(d) > 0) || !std::isfinite(d)) {
    const auto d2 = [&](Point2 q) { return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y); };
    const double da = d2(a), db = d2(b), dc = d2(c);
    if (da <= db && da <= dc) return {1, 0, 0};
    return db <= dc ? std::array<double, 3>{0, 1, 0} : std::array<double, 3>{0, 0, 1};
  }
  const double l1 = ((c.x - b.x) * (p.y - b.y) - (c.y - b.y) * (p.x - b.x)) / d;
  const double l2 = ((a.x - c.x) * (p.y - c.y) - (a.y - c.y) * (p.x - c.x)) / d;
  return {l1, l2, 1.0 - l1 - l2};
}

// Nonnegative coordinates summing to one: negative ones (a point just outside
// the face) are set to zero and the rest renormalized.
inline std::array<double, 3> clamp_to_simplex(std::array<double, 3> b) {
  for (double& x : b)
    if (!(x > 0)) x = 0;
  const double s = b[0] + b[1] + b[2];
  if (!(s > 0) || !std::isfinite(s)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  return {b[0] / s, b[1] / s, b[2] / s};
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
