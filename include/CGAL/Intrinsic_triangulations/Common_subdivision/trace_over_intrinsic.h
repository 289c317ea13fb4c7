// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TRACE_OVER_INTRINSIC_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TRACE_OVER_INTRINSIC_H

/// \file Common_subdivision/trace_over_intrinsic.h
/// A straight line from a point of the input surface, walked over the
/// intrinsic triangulation, its end carried back to the input.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/to_input.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/to_intrinsic.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>
#include <CGAL/Intrinsic_triangulations/trace_straight_line.h>

#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The result of `trace_over_intrinsic()`.
template <class FT>
struct Intrinsic_line_trace {
  /// The start on the intrinsic triangulation (kind `face`).
  Intrinsic_location<FT> start;
  /// The direction at the start in the layout of `start.face` by
  /// `Intrinsic_triangulation::layout_face()`: the angle from its halfedge.
  double start_direction = 0;
  /// The walk over the intrinsic triangulation (`trace_straight_line()`, from
  /// `start` along `start_direction`).
  Trace_result walk;
  /// Where the walk ended, on the input (kind `face`).
  Input_location<FT> end;
};

namespace internal {

// The rotation from the plane of input face F to that of intrinsic face f, both laid out from their
// halfedge, measured on the subdivision face of point p (flat in both): the direction of its two corners
// farthest apart on the input, seen in both layouts.
template <class Tri>
double input_to_intrinsic_rotation(const Common_subdivision<Tri>& sub, const Tri& tri,
                                   const Subdivision_point<typename Tri::FT>& p) {
  using Traits = typename Tri::Traits_type;
  using P = Vector_2<double>;
  const Delta_complex& in = sub.input();
  const Face_index F = sub.input_face(p.face), f = sub.intrinsic_face(p.face);
  const auto& corr = tri.correspondence();
  const Halfedge_index g0 = in.halfedge(F), g1 = in.next(g0), g2 = in.next(g1);
  const auto input_len = [&](Halfedge_index g) { return Traits::to_double(corr.input_length(Delta_complex::edge(g))); };
  const auto LF = face_layout(input_len(g0), input_len(g1), input_len(g2));
  const Halfedge_index h0 = tri.halfedge(f), h1 = tri.next(h0), h2 = tri.next(h1);
  const auto len = [&](Halfedge_index h) { return Traits::to_double(tri.length(h)); };
  const auto Lf = face_layout(len(h0), len(h1), len(h2));
  const auto as_double = [](const std::array<typename Tri::FT, 3>& b) {
    return std::array<double, 3>{Traits::to_double(b[0]), Traits::to_double(b[1]), Traits::to_double(b[2])};
  };
  const std::size_t m = sub.face_vertices(p.face).size();
  double best = -1, rotation = 0;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const P X = point_at(LF, as_double(sub.input_barycentric(p.face, b))) -
                  point_at(LF, as_double(sub.input_barycentric(p.face, a)));
      const P Y = point_at(Lf, as_double(sub.intrinsic_barycentric(p.face, b))) -
                  point_at(Lf, as_double(sub.intrinsic_barycentric(p.face, a)));
      const double d = dot(X, X);
      if (d > best) {
        best = d;
        rotation = std::atan2(cross(X, Y), dot(X, Y));
      }
    }
  return rotation;
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Walks the straight line (a geodesic of the intrinsic metric, which is the
/// input's) from the point of input face `F` with barycentric coordinates
/// `bary` (in `F`'s corner order, normalized here) in direction `direction`,
/// the angle in `F`'s plane from `halfedge(F)` (counterclockwise, as the
/// signposts' coordinates in a face), for `distance`, over the intrinsic
/// triangulation `tri` whose common subdivision is `sub` (with signposts or
/// integer coordinates alike).
///
/// The start is located on the intrinsic triangulation as by `to_intrinsic()`
/// and the direction carried into its intrinsic face by the isometry between
/// the two faces on the subdivision face that holds it; the walk is
/// `trace_straight_line()` over the intrinsic faces (stopped by the boundary
/// only: constrained edges do not block a line), and its end is carried back
/// to the input as by `to_input()`. It is the line that
/// `Signposts::trace_on_input()` traces over the input faces, found on the
/// intrinsic faces instead; like any straight-line walk it passes an
/// intrinsic vertex on its right (a cone point has no straight continuation).
/// On the border of `F`, `direction` should point into `F`.
///
/// \throws Invalid_argument if `F` is not an input face, `bary` sums to zero,
///         or `direction` or `distance` is not finite.
template <class Tri>
Intrinsic_line_trace<typename Tri::FT> trace_over_intrinsic(const Common_subdivision<Tri>& sub, const Tri& tri,
                                                            Face_index F,
                                                            const std::array<typename Tri::FT, 3>& bary,
                                                            double direction, double distance,
                                                            std::size_t max_steps = 0) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  if (!std::isfinite(direction) || !std::isfinite(distance))
    throw Invalid_argument("trace_over_intrinsic: the direction and the distance must be finite");
  const auto p = internal::locate_input_point(sub, F, bary, "trace_over_intrinsic");
  Intrinsic_line_trace<FT> r;
  const auto start = internal::carry_across(
      p, [&](std::size_t g, std::size_t k) -> const std::array<FT, 3>& { return sub.intrinsic_barycentric(g, k); });
  r.start = Intrinsic_location<FT>::in_face(sub.intrinsic_face(p.face), start);
  r.start_direction = direction + internal::input_to_intrinsic_rotation(sub, tri, p);
  const std::array<double, 3> b{Traits::to_double(start[0]), Traits::to_double(start[1]),
                                Traits::to_double(start[2])};
  r.walk = trace_straight_line(tri, r.start.face, b, direction_from_angle(r.start_direction), distance,
                               [](Edge_index) { return false; }, max_steps);
  r.end = to_input(sub, r.walk.face,
                   std::array<FT, 3>{FT(r.walk.barycentric[0]), FT(r.walk.barycentric[1]), FT(r.walk.barycentric[2])});
  return r;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
