// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_TRIANGLE_LAYOUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_TRIANGLE_LAYOUT_H

// Triangles laid out in the plane from their side lengths: the apex over a
// base (in the base's own frame, or left of a base already laid out), the
// layouts of a face and of a diamond, and the circumcenter of a laid-out
// triangle. The apex formula itself is apex_position() (length_formulas.h).

#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <array>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The apex of a triangle whose base runs from (0,0) to (base,0), at distance
// `to_first` from (0,0) and `to_second` from (base,0): above the base, and its
// mirror image below.
template <class FT>
Vector_2<FT> apex_above_base(const FT& base, const FT& to_first, const FT& to_second) {
  const std::pair<FT, FT> a = apex_position(base, to_first, to_second, true);
  return {a.first, a.second};
}
template <class FT>
Vector_2<FT> apex_below_base(const FT& base, const FT& to_first, const FT& to_second) {
  const std::pair<FT, FT> a = apex_position(base, to_first, to_second, false);
  return {a.first, a.second};
}

// The frame of a base P -> Q laid out elsewhere, in which apex_left_of()
// places the apex. The frames are the same in exact arithmetic and round
// differently; each caller keeps the one its results were always computed in.
enum class Base_frame {
  // (Q - P) / base with the stored length: no square root, so exact number
  // types stay exact (the traces of the integer coordinates).
  stored_length,
  // (Q - P) / |Q - P| by std::hypot: a unit frame even where the layout has
  // drifted from the stored length (double walks: tracing, unfoldings of the
  // refinement). Not a number when P == Q.
  measured_direction,
  // measured_direction, and the x axis when P == Q: point tracking and
  // tangent prolongation must place a point even on a degenerate layout.
  measured_direction_or_x_axis
};

// The apex left of the base P -> Q (whose stored length is `base`), at
// distance `to_P` from P and `to_Q` from Q.
template <Base_frame frame, class FT>
Vector_2<FT> apex_left_of(const Vector_2<FT>& P, const Vector_2<FT>& Q, const FT& base, const FT& to_P,
                          const FT& to_Q) {
  const Vector_2<FT> a = apex_above_base(base, to_P, to_Q);
  Vector_2<FT> u;  // the unit vector along the base
  if constexpr (frame == Base_frame::stored_length) {
    u = (FT(1) / base) * (Q - P);
  } else {
    static_assert(std::is_floating_point_v<FT>, "a measured frame takes std::hypot");
    const Vector_2<FT> d = Q - P;
    const FT n = std::hypot(d.x, d.y);
    if constexpr (frame == Base_frame::measured_direction_or_x_axis)
      u = n > 0 ? d / n : Vector_2<FT>{FT(1), FT(0)};
    else
      u = d / n;
  }
  return P + a.x * u + a.y * perp(u);
}

// A face laid out from its sides l0 = |c0 c1|, l1 = |c1 c2|, l2 = |c2 c0|:
// c0 at the origin, c1 on the positive x axis, c2 above it.
template <class FT>
std::array<Vector_2<FT>, 3> face_layout(const FT& l0, const FT& l1, const FT& l2) {
  return {Vector_2<FT>{FT(0), FT(0)}, Vector_2<FT>{l0, FT(0)}, apex_above_base(l0, l2, l1)};
}

// The diamond of an edge of length l: corners 0 and 1 its ends, at the origin
// and on the positive x axis; corner 2 the apex above it (at distance
// `above_to_0` from corner 0, `above_to_1` from corner 1), corner 3 the apex below.
template <class FT>
std::array<Vector_2<FT>, 4> diamond_layout(const FT& l, const FT& above_to_0, const FT& above_to_1,
                                           const FT& below_to_0, const FT& below_to_1) {
  return {Vector_2<FT>{FT(0), FT(0)}, Vector_2<FT>{l, FT(0)}, apex_above_base(l, above_to_0, above_to_1),
          apex_below_base(l, below_to_0, below_to_1)};
}

// The circumcenter of the triangle (origin, a, b); nothing when it is flat
// (cross(a, b) zero, or not a number).
template <class FT>
std::optional<Vector_2<FT>> circumcenter_with_origin(const Vector_2<FT>& a, const Vector_2<FT>& b) {
  const FT d = FT(2) * cross(a, b);
  if (!(d < FT(0) || d > FT(0))) return std::nullopt;
  const FT sa = dot(a, a), sb = dot(b, b);
  return Vector_2<FT>{(b.y * sa - a.y * sb) / d, (a.x * sb - b.x * sa) / d};
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_TRIANGLE_LAYOUT_H
