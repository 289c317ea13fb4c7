// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Every command computes on the input rescaled by a power of two, 2^-k with
// k the binary exponent of the largest absolute coordinate, so that the
// coordinates lie in [-2, 2] and the lengths well inside the library's
// supported window. Intrinsic geometry is scale-invariant and the rescaling is
// exact in floating point: a mesh and the same mesh scaled by 2^j compute the
// same bits, and the outputs (lengths, points) are scaled back by 2^k.

#ifndef INTRINSIC_CLI_INPUT_SCALE_H
#define INTRINSIC_CLI_INPUT_SCALE_H

#include <algorithm>
#include <cmath>

namespace {

// The length unit of the computation: one unit is 2^exponent in the file.
struct Input_scale {
  int exponent = 0;
  double to_file(double length) const { return std::ldexp(length, exponent); }
  double to_computation(double length) const { return std::ldexp(length, -exponent); }
};

template <class Point>
Point scaled_point(const Point& p, int exponent) {
  return Point(std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent), std::ldexp(p.z(), exponent));
}

// Rescales the points of `mesh` so that the largest absolute coordinate is in
// [1, 2); returns the scale. Non-finite or all-zero coordinates are left as
// they are (the triangulation reports them).
template <class Mesh>
Input_scale normalize_scale(Mesh& mesh) {
  double largest = 0;
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    largest = (std::max)({largest, std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
  }
  if (!(largest > 0) || !std::isfinite(largest)) return {};
  const Input_scale s{std::ilogb(largest)};
  if (s.exponent != 0)
    for (const auto v : mesh.vertices()) mesh.point(v) = scaled_point(mesh.point(v), -s.exponent);
  return s;
}

// The points of `mesh` back in the file's unit.
template <class Mesh>
void scale_to_file(Mesh& mesh, const Input_scale& s) {
  if (s.exponent != 0)
    for (const auto v : mesh.vertices()) mesh.point(v) = scaled_point(mesh.point(v), s.exponent);
}

} // namespace

#endif // INTRINSIC_CLI_INPUT_SCALE_H
