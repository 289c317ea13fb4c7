// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_TRACE_STRAIGHT_LINE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_TRACE_STRAIGHT_LINE_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>

#include <array>
#include <cmath>
#include <cstddef>

/// \file trace_straight_line.h
/// Straight-line walks (geodesics without vertices) on an intrinsic
/// triangulation, by unfolding its faces into one plane.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// How a straight-line walk ended.
enum class Trace_status {
  reached,       ///< the whole distance was walked; the end point is inside (or on the border of) `face`
  blocked,       ///< the walk hit a blocking edge (boundary, or one the caller's predicate blocks) first
  step_limit     ///< the walk crossed more edges than its step bound (very long walks); it stopped there
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The result of `trace_straight_line()`. Coordinates are `double`: a walk is
/// a construction, computed from the lengths converted to `double`.
struct Trace_result {
  /// How the walk ended.
  Trace_status status = Trace_status::reached;
  /// The face holding the end point: the last face entered.
  Face_index face;
  /// Barycentric coordinates of the end point in `face`, with respect to
  /// `source(halfedge(face))`, `target(halfedge(face))` and the third corner
  /// (they sum to one; they may be slightly negative by rounding).
  std::array<double, 3> barycentric{1.0 / 3, 1.0 / 3, 1.0 / 3};
  /// For `Trace_status::blocked`: the halfedge of `face` the walk hit (its
  /// face is `face`), and the parameter of the hit point along it, from its
  /// source (0) to its target (1).
  Halfedge_index blocking_halfedge;
  /// See `blocking_halfedge`.
  double edge_parameter = 0;
  /// The distance walked.
  double distance = 0;
  /// The number of edges crossed.
  std::size_t edges_crossed = 0;
  /// The end point in the unfolded plane of the walk (the start face laid out
  /// as by `Intrinsic_triangulation::layout_face()`).
  std::array<double, 2> end_point{0, 0};
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Walks the straight line starting at the point of barycentric coordinates
/// `start` in face `f` (with respect to `source(halfedge(f))`,
/// `target(halfedge(f))` and the third corner; positive, normalized here), in
/// direction `direction` given in the layout of `f` by
/// `Intrinsic_triangulation::layout_face()` (`halfedge(f)` along the positive
/// x axis; any non-zero length), for `distance`. Each face crossed is unfolded
/// into the plane of `f` across the edge the line leaves by.
///
/// The walk stops before crossing a boundary edge or an edge for which
/// `is_blocking(e)` is true, and reports that edge and the hit point's
/// parameter on it (`Trace_status::blocked`). Which edge the line leaves a face
/// by is decided by one orientation test per face, against the corner
/// opposite the entry edge: a line through a vertex is taken to pass to its
/// right, so the walk never branches or loops, and it crosses at most
/// `max_steps` edges (default: four times the number of faces plus 64).
/// A zero direction or distance returns the start point.
///
/// \tparam Tri an `Intrinsic_triangulation` (any traits, any correspondence).
/// \tparam IsBlocking a callable `bool(Edge_index)`.
template <class Tri, class IsBlocking>
Trace_result trace_straight_line(const Tri& t, Face_index f, const std::array<double, 3>& start,
                                 const std::array<double, 2>& direction, double distance, IsBlocking&& is_blocking,
                                 std::size_t max_steps = 0) {
  using Traits = typename Tri::Traits_type;
  using P = internal::Vector_2<double>;
  const auto len = [&](Halfedge_index h) { return Traits::to_double(t.length(h)); };
  // An unfolded face's apex is placed along the measured direction of its base.
  constexpr auto frame = internal::Base_frame::measured_direction;
  constexpr auto formula = internal::Barycentric_formula::areas_at_point_over_face;
  const auto as_array = [](const P& x) { return std::array<double, 2>{x.x, x.y}; };

  Trace_result r;
  r.face = f;
  if (max_steps == 0) max_steps = 4 * std::size_t(t.number_of_faces()) + 64;
  // Corners of f as laid out by layout_face(): corner k is the source of the k-th halfedge of f.
  const Halfedge_index h0 = t.halfedge(f), h1 = t.next(h0), h2 = t.next(h1);
  std::array<P, 3> corner{P{0, 0}, P{len(h0), 0}, P{0, 0}};
  corner[2] = internal::apex_left_of<frame>(corner[0], corner[1], len(h0), len(h2), len(h1));
  std::array<Halfedge_index, 3> side{h0, h1, h2};
  double bs = start[0] + start[1] + start[2];
  if (!(bs > 0) || !std::isfinite(bs)) bs = 1;
  const std::array<double, 3> b{start[0] / bs, start[1] / bs, start[2] / bs};
  const P origin = internal::point_at(corner, b);
  r.barycentric = b;
  r.end_point = as_array(origin);
  const double dn = std::hypot(direction[0], direction[1]);
  if (!(dn > 0) || !std::isfinite(dn) || !(distance > 0) || !std::isfinite(distance)) return r;
  const P d{direction[0] / dn, direction[1] / dn};
  const auto side_of = [&](const P& x) { return internal::cross(d, x - origin); };  // > 0: left of the line
  const P end = origin + distance * d;

  // The first exit: the side running from a corner right of the line to one on (or left of) it.
  int exit_k = -1;
  {
    std::array<double, 3> o{side_of(corner[0]), side_of(corner[1]), side_of(corner[2])};
    for (int k = 0; k < 3; ++k)
      if (o[k] < 0 && o[(k + 1) % 3] >= 0) { exit_k = k; break; }
    if (exit_k < 0) {  // rounding left no corner on the right: the line is degenerate here; stop at the start
      return r;
    }
  }
  // State: the current face's three sides and corners; the exit side runs from corner A (right) to B (left).
  P A = corner[exit_k], B = corner[(exit_k + 1) % 3];
  Halfedge_index exit_h = side[exit_k];
  for (std::size_t step = 0;; ++step) {
    const double oa = side_of(A), ob = side_of(B);
    double s = oa / (oa - ob);  // parameter of the crossing along A -> B
    if (!(s >= 0)) s = 0;
    if (!(s <= 1)) s = 1;
    const P x = A + s * (B - A);
    const double along = internal::dot(x - origin, d);
    if (along >= distance) {  // the end point lies in the current face
      r.status = Trace_status::reached;
      r.barycentric = internal::barycentric<formula>(corner, end);
      r.end_point = as_array(end);
      r.distance = distance;
      return r;
    }
    const Halfedge_index g = Tri::opposite(exit_h);
    if (!t.face(g).is_valid() || is_blocking(Tri::edge(exit_h))) {
      r.status = Trace_status::blocked;
      r.blocking_halfedge = exit_h;
      r.edge_parameter = s;
      r.distance = (std::max)(along, 0.0);
      r.end_point = as_array(x);
      r.barycentric = internal::barycentric<formula>(corner, x);
      return r;
    }
    if (step >= max_steps) {
      r.status = Trace_status::step_limit;
      r.distance = (std::max)(along, 0.0);
      r.end_point = as_array(x);
      r.barycentric = internal::barycentric<formula>(corner, x);
      return r;
    }
    // Unfold the next face across g, which runs B -> A there.
    const Halfedge_index gn = t.next(g), gp = t.next(gn);
    const P apex = internal::apex_left_of<frame>(B, A, len(g), len(gp), len(gn));
    r.face = t.face(g);
    ++r.edges_crossed;
    // Corners in the order of halfedge(face): find g's position in the face.
    const Halfedge_index fh = t.halfedge(r.face);
    const std::array<Halfedge_index, 3> sides{fh, t.next(fh), t.next(t.next(fh))};
    const std::array<P, 3> by_g{B, A, apex};  // sources of g, gn, gp
    for (int k = 0; k < 3; ++k) {
      const int offset = sides[k] == g ? 0 : sides[k] == gn ? 1 : 2;
      corner[k] = by_g[offset];
      side[k] = sides[k];
    }
    if (side_of(apex) >= 0) {  // leave by gn: A (right) -> apex (left)
      B = apex;
      exit_h = gn;
    } else {                   // leave by gp: apex (right) -> B (left)
      A = apex;
      exit_h = gp;
    }
  }
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// `trace_straight_line()` stopped by boundary and constrained edges
/// (`Intrinsic_triangulation::is_constrained()`).
template <class Tri>
Trace_result trace_straight_line(const Tri& t, Face_index f, const std::array<double, 3>& start,
                                 const std::array<double, 2>& direction, double distance) {
  return trace_straight_line(t, f, start, direction, distance, [&](Edge_index e) { return t.is_constrained(e); });
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The unit direction making the angle `radians` (counterclockwise) with
/// `halfedge(f)` in the layout of `f`: the `direction` argument of
/// `trace_straight_line()` for a walk given by an angle.
inline std::array<double, 2> direction_from_angle(double radians) { return {std::cos(radians), std::sin(radians)}; }

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_TRACE_STRAIGHT_LINE_H
