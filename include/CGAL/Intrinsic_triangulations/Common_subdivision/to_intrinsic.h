// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TO_INTRINSIC_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TO_INTRINSIC_H

/// \file Common_subdivision/to_intrinsic.h
/// Point correspondence from the input surface to the intrinsic triangulation.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/locate_in_subdivision.h>

#include <array>
#include <string>

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// The subdivision face of input face F holding the point of coordinates `bary` there, and the point in it.
template <class Tri>
Subdivision_point<typename Tri::FT> locate_input_point(const Common_subdivision<Tri>& sub, Face_index F,
                                                       const std::array<typename Tri::FT, 3>& bary,
                                                       const char* caller) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  if (F.idx() >= sub.input().face_capacity() || sub.input().is_removed(F))
    throw Invalid_argument(std::string(caller) + ": " + std::to_string(F.idx()) + " is not an input face");
  const FT sum = bary[0] + bary[1] + bary[2];
  if (sum == FT(0)) throw Invalid_argument(std::string(caller) + ": barycentric coordinates sum to zero");
  const std::array<FT, 3> b{bary[0] / sum, bary[1] / sum, bary[2] / sum};
  const auto input_bary = [&](std::size_t f, std::size_t k) -> const std::array<FT, 3>& {
    return sub.input_barycentric(f, k);
  };
  const auto size = [&](std::size_t f) { return sub.face_vertices(f).size(); };
  const auto p = locate_in_subdivision<Traits>(sub.faces_in_input_face(F), input_bary, size, b);
  if (!p) throw Invalid_argument(std::string(caller) + ": input face " + std::to_string(F.idx()) +
                                 " holds no face of the common subdivision");
  return *p;
}

} // namespace internal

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
  const auto p = internal::locate_input_point(sub, F, bary, "to_intrinsic");
  const std::array<FT, 3> out = internal::carry_across(
      p, [&](std::size_t f, std::size_t k) -> const std::array<FT, 3>& { return sub.intrinsic_barycentric(f, k); });
  return Intrinsic_location<FT>::in_face(sub.intrinsic_face(p.face), out);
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
