// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TO_INPUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TO_INPUT_H

/// \file Common_subdivision/to_input.h
/// Point correspondence from the intrinsic triangulation to the input surface,
/// through the common subdivision (either correspondence).

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/locate_in_subdivision.h>

#include <array>
#include <ranges>
#include <string>

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// The subdivision face of intrinsic face f holding the point of coordinates `bary` there, and the point in it.
template <class Tri>
Subdivision_point<typename Tri::FT> locate_intrinsic_point(const Common_subdivision<Tri>& sub, Face_index f,
                                                           const std::array<typename Tri::FT, 3>& bary,
                                                           const char* caller) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  if (!sub.has_intrinsic_face(f))
    throw Invalid_argument(std::string(caller) + ": " + std::to_string(f.idx()) + " is not an intrinsic face");
  const FT sum = bary[0] + bary[1] + bary[2];
  if (sum == FT(0)) throw Invalid_argument(std::string(caller) + ": barycentric coordinates sum to zero");
  const std::array<FT, 3> b{bary[0] / sum, bary[1] / sum, bary[2] / sum};
  const auto [first, last] = sub.faces_in_intrinsic_face(f);
  const auto size = [&](std::size_t g) { return sub.face_vertices(g).size(); };
  const auto intrinsic_bary = [&](std::size_t g, std::size_t k) -> const std::array<FT, 3>& {
    return sub.intrinsic_barycentric(g, k);
  };
  const auto p = locate_in_subdivision<Traits>(std::views::iota(first, last), intrinsic_bary, size, b);
  if (!p) throw Invalid_argument(std::string(caller) + ": the subdivision faces of intrinsic face " +
                                 std::to_string(f.idx()) + " are all degenerate");
  return *p;
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The point of the input surface at the point of intrinsic face `f` with
/// barycentric coordinates `bary` (in `f`'s corner order: `source(halfedge(f))`,
/// `target(halfedge(f))`, the third corner; they are normalized): an
/// `Input_location` of kind `face` (input face and barycentric coordinates in
/// its corner order). The inverse of `to_intrinsic()`, computed the same way
/// (the subdivision faces inside `f`, the one the point is deepest in, a
/// triangle of its fan); with signposts or integer coordinates alike.
/// Cost: linear in the number of subdivision faces inside `f`.
/// \throws Invalid_argument if `f` is not a face of the triangulation the
///         subdivision was made of, or `bary` sums to zero.
template <class Tri>
Input_location<typename Tri::FT> to_input(const Common_subdivision<Tri>& sub, Face_index f,
                                          const std::array<typename Tri::FT, 3>& bary) {
  using FT = typename Tri::FT;
  const auto p = internal::locate_intrinsic_point(sub, f, bary, "to_input");
  const std::array<FT, 3> out = internal::carry_across(
      p, [&](std::size_t g, std::size_t k) -> const std::array<FT, 3>& { return sub.input_barycentric(g, k); });
  return Input_location<FT>::in_face(sub.input_face(p.face), out);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
