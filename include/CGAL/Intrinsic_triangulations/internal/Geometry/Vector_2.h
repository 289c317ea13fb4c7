// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_VECTOR_2_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_VECTOR_2_H

// The one 2D vector type of the package's plane layouts (faces laid out from
// their side lengths, walks, unfoldings), over the number type FT; a point is
// its vector from the origin of the layout. Each operation is one fixed
// formula, so that a quantity gets the same bits whichever caller computes it.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class FT>
struct Vector_2 {
  FT x{0}, y{0};
  friend Vector_2 operator+(const Vector_2& a, const Vector_2& b) { return {a.x + b.x, a.y + b.y}; }
  friend Vector_2 operator-(const Vector_2& a, const Vector_2& b) { return {a.x - b.x, a.y - b.y}; }
  friend Vector_2 operator*(const FT& s, const Vector_2& a) { return {s * a.x, s * a.y}; }
  friend Vector_2 operator/(const Vector_2& a, const FT& s) { return {a.x / s, a.y / s}; }
};

template <class FT> FT cross(const Vector_2<FT>& a, const Vector_2<FT>& b) { return a.x * b.y - a.y * b.x; }
template <class FT> FT dot(const Vector_2<FT>& a, const Vector_2<FT>& b) { return a.x * b.x + a.y * b.y; }
// The counterclockwise quarter turn.
template <class FT> Vector_2<FT> perp(const Vector_2<FT>& a) { return {-a.y, a.x}; }
template <class FT> FT squared_distance(const Vector_2<FT>& a, const Vector_2<FT>& b) { return dot(a - b, a - b); }
// Twice the signed area of the triangle (a, b, c): positive when it turns counterclockwise.
template <class FT> FT twice_signed_area(const Vector_2<FT>& a, const Vector_2<FT>& b, const Vector_2<FT>& c) {
  return cross(b - a, c - a);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_VECTOR_2_H
