// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TO_INTRINSIC_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TO_INTRINSIC_H

/// \file Common_subdivision/to_intrinsic.h
/// Point correspondence from the input surface to the intrinsic triangulation.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <limits>
#include <string>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The point of the intrinsic triangulation at the point of input face `F`
/// with barycentric coordinates `bary` (in `F`'s corner order; they are
/// normalized): an `Intrinsic_location` of kind `face` (intrinsic face and
/// barycentric coordinates in its corner order).
///
/// The faces of the common subdivision `sub` inside `F` tile it with convex
/// polygons on which the map from `F`'s barycentric coordinates to the
/// intrinsic face's is affine (both faces are flat there): the point is
/// located in one of them (the one it is deepest inside, so that a point on
/// a shared side is given a consistent answer), then in a triangle of a fan
/// of it, and mapped exactly by that triangle's barycentric coordinates.
/// Cost: linear in the number of subdivision faces inside `F`.
/// \throws Invalid_argument if `F` is not a face of the input or `bary` sums to zero.
template <class Tri>
Intrinsic_location<typename Tri::FT> to_intrinsic(const Common_subdivision<Tri>& sub, Face_index F,
                                                  const std::array<typename Tri::FT, 3>& bary) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  if (F.idx() >= sub.input().face_capacity() || sub.input().is_removed(F))
    throw Invalid_argument("to_intrinsic: " + std::to_string(F.idx()) + " is not an input face");
  const FT sum = bary[0] + bary[1] + bary[2];
  if (sum == FT(0)) throw Invalid_argument("to_intrinsic: barycentric coordinates sum to zero");
  const FT px = bary[1] / sum, py = bary[2] / sum;
  // Orientation of (a, b, p) in the plane of F's coordinates (b1, b2): affine image of F, orientation kept.
  const auto orient = [](const FT& ax, const FT& ay, const FT& bx, const FT& by, const FT& cx, const FT& cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  };
  double best_depth = -std::numeric_limits<double>::infinity();
  std::size_t best = std::size_t(-1);
  for (const std::size_t f : sub.faces_in_input_face(F)) {
    const std::size_t m = sub.face_vertices(f).size();
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < m; ++k) {
      const auto& a = sub.input_barycentric(f, k);
      const auto& b = sub.input_barycentric(f, (k + 1) % m);
      const double ex = Traits::to_double(b[1] - a[1]), ey = Traits::to_double(b[2] - a[2]);
      const double len = std::sqrt(ex * ex + ey * ey);
      if (!(len > 0)) continue;
      depth = (std::min)(depth, Traits::to_double(orient(a[1], a[2], b[1], b[2], px, py)) / len);
    }
    if (depth > best_depth) {
      best_depth = depth;
      best = f;
    }
  }
  if (best == std::size_t(-1)) throw Invalid_argument("to_intrinsic: input face " + std::to_string(F.idx()) +
                                                      " holds no face of the common subdivision");
  // A fan of the polygon: the triangle the point is deepest in (degenerate triangles skipped).
  const std::size_t m = sub.face_vertices(best).size();
  std::array<FT, 3> lambda{FT(1), FT(0), FT(0)};
  std::size_t tri_k = 1;
  double best_min = -std::numeric_limits<double>::infinity();
  const auto& a = sub.input_barycentric(best, 0);
  for (std::size_t k = 1; k + 1 < m; ++k) {
    const auto& b = sub.input_barycentric(best, k);
    const auto& c = sub.input_barycentric(best, k + 1);
    const FT area = orient(a[1], a[2], b[1], b[2], c[1], c[2]);
    if (!(area > FT(0))) continue;
    const std::array<FT, 3> l{orient(px, py, b[1], b[2], c[1], c[2]) / area,
                              orient(a[1], a[2], px, py, c[1], c[2]) / area,
                              orient(a[1], a[2], b[1], b[2], px, py) / area};
    const double mn = (std::min)({Traits::to_double(l[0]), Traits::to_double(l[1]), Traits::to_double(l[2])});
    if (mn > best_min) {
      best_min = mn;
      lambda = l;
      tri_k = k;
    }
  }
  std::array<FT, 3> out{FT(0), FT(0), FT(0)};
  const std::array<std::size_t, 3> corners{0, tri_k, tri_k + 1};
  for (int i = 0; i < 3; ++i) {
    const auto& ib = sub.intrinsic_barycentric(best, corners[i] % m);
    for (int j = 0; j < 3; ++j) out[j] = out[j] + lambda[i] * ib[j];
  }
  return Intrinsic_location<FT>::in_face(sub.intrinsic_face(best), out);
}

/// \ingroup PkgIntrinsicTriangulationsRef
/// The same for one query on `tri`: builds the common subdivision first
/// (linear in its size); for many queries build it once with
/// `make_common_subdivision()`.
template <class Tri>
Intrinsic_location<typename Tri::FT> to_intrinsic(const Tri& tri, Face_index F,
                                                  const std::array<typename Tri::FT, 3>& bary) {
  return to_intrinsic(make_common_subdivision(tri), F, bary);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
