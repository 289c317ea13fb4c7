// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_FLIP_GEODESIC_BEZIER_CURVE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_FLIP_GEODESIC_BEZIER_CURVE_H

/// \file Geodesics/Flip_geodesic_Bezier_curve.h
/// Bezier curves on an intrinsic triangulation by de Casteljau subdivision
/// with geodesic segments (FlipOut, Sharp & Crane 2020, section 6).

#include <CGAL/Intrinsic_triangulations/Geodesics/Flip_geodesic_path.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsGeodesics
/// A Bezier curve made by `flip_geodesic_Bezier_curve()`.
template <class FT>
struct Geodesic_Bezier_curve {
  /// The curve as an edge path of the triangulation, from the first control
  /// point to the last: the geodesic segments of `polygon`, one after the other.
  std::vector<Halfedge_index> halfedges;
  /// The control polygon after the subdivisions: the vertices (given or
  /// inserted) that the curve's geodesic segments join, in order.
  std::vector<Vertex_index> polygon;
  /// The curve's length: the sum of its edges' lengths.
  FT length = FT(0);
  /// The edge flips made, for the midpoints and for the final segments.
  std::size_t flips = 0;
  /// The vertices inserted (at midpoints of geodesics).
  std::size_t inserted_vertices = 0;
  /// Whether every geodesic made (those of the midpoints and the final
  /// segments) converged (see `Geodesic_path::converged`).
  bool converged = false;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The vertex halfway along the geodesic from a to b: a vertex of the path when
// the midpoint is within a millionth of an edge of one, else a new vertex
// splitting the path's edge there.
template <class Tri>
Vertex_index geodesic_midpoint(Tri& t, Vertex_index a, Vertex_index b, const Flipout_settings& settings,
                               Geodesic_Bezier_curve<typename Tri::FT>& out) {
  using Traits = typename Tri::Traits_type;
  if (a == b) return a;
  const auto g = geodesic_between(t, a, b, settings);
  out.flips += g.flips;
  if (!g.converged) out.converged = false;  // the midpoint is then not the geodesic's
  double half = 0;
  for (const Halfedge_index h : g.halfedges) half += Traits::to_double(t.length(h));
  half /= 2;
  double before = 0;
  for (const Halfedge_index h : g.halfedges) {
    const double l = Traits::to_double(t.length(h));
    if (before + l < half) {
      before += l;
      continue;
    }
    const double s = (half - before) / l;
    if (s <= 1e-6) return t.source(h);
    if (s >= 1 - 1e-6) return t.target(h);
    ++out.inserted_vertices;
    return t.split_edge(h, typename Tri::FT(s));
  }
  return b;  // not reached: the path's halves add up to its length
}

} // namespace internal
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The Bezier curve of the control points `control` (vertices of `t`; `n + 1`
/// of them for degree `n`) by de Casteljau's construction with geodesics for
/// straight lines, as in Sharp & Crane's FlipOut paper: each round replaces
/// every piece of the curve, a control polygon of `n + 1` vertices, by the
/// two polygons of de Casteljau's subdivision at one half, whose new
/// vertices are midpoints of geodesics (`flip_geodesic_path()` between
/// consecutive points, the edge holding the midpoint split there, so the new
/// vertex is a vertex of `t`); after `subdivision_rounds` rounds the curve is
/// made of the geodesics joining consecutive vertices of the refined polygon
/// (`flip_geodesic_path()`, one after the other, each constrained while the
/// next is made), which converges to the Bezier curve of the surface as the
/// rounds increase. On a flat region it is the plane's
/// Bezier curve's control polygon after as many subdivisions, which lies
/// within `O(4^-rounds)` of the curve. A midpoint within a millionth of an
/// edge's length of a path vertex is taken to be that vertex.
///
/// \param t the triangulation, changed by the call (flips, and a vertex
///        inserted at each new midpoint: `split_edge()`, so any
///        correspondence policy follows).
/// \param control the control points, at least two (equal consecutive
///        points are allowed).
/// \param np named parameters: `subdivision_rounds` (default 4, at most 12),
///        and those of `flip_geodesic_path()` (`steiner_points_per_edge`,
///        `start_paths` for the midpoints' geodesics, `max_flips` per
///        geodesic, `constrain_path` for the final segments).
/// \throws Invalid_argument if there are fewer than two control points, a
///         control point is not a live vertex of `t`, the rounds are more
///         than 12, or two control points are not connected.
template <class Traits, class Correspondence, class NamedParameters = parameters::Default_named_parameters>
Geodesic_Bezier_curve<typename Traits::FT>
flip_geodesic_Bezier_curve(Intrinsic_triangulation<Traits, Correspondence>& t, const std::vector<Vertex_index>& control,
                           const NamedParameters& np = parameters::default_values()) {
  if (control.size() < 2) throw Invalid_argument("flip_geodesic_Bezier_curve: fewer than two control points");
  for (const Vertex_index v : control) internal::require_live_vertex(t, v, "control");
  const unsigned rounds = unsigned(parameters::get_parameter_or(np, internal_np::subdivision_rounds, 4));
  if (rounds > 12) throw Invalid_argument("flip_geodesic_Bezier_curve: more than 12 subdivision rounds");
  internal::Flipout_settings midpoint_settings(t, np);
  const bool keep = midpoint_settings.keep_constrained;
  midpoint_settings.keep_constrained = false;  // a midpoint's geodesic is not kept

  Geodesic_Bezier_curve<typename Traits::FT> curve;
  curve.converged = true;  // until a midpoint's geodesic or a final segment is not
  std::vector<std::vector<Vertex_index>> pieces{control};
  for (unsigned r = 0; r < rounds; ++r) {
    std::vector<std::vector<Vertex_index>> next;
    next.reserve(2 * pieces.size());
    for (const std::vector<Vertex_index>& q : pieces) {
      // de Casteljau at one half: the left polygon takes the first point of
      // each level, the right one the last.
      std::vector<Vertex_index> level = q, left{q.front()}, right{q.back()};
      while (level.size() > 1) {
        std::vector<Vertex_index> mid(level.size() - 1);
        for (std::size_t i = 0; i + 1 < level.size(); ++i)
          mid[i] = internal::geodesic_midpoint(t, level[i], level[i + 1], midpoint_settings, curve);
        left.push_back(mid.front());
        right.push_back(mid.back());
        level = std::move(mid);
      }
      std::reverse(right.begin(), right.end());
      next.push_back(std::move(left));
      next.push_back(std::move(right));
    }
    pieces = std::move(next);
  }
  for (const std::vector<Vertex_index>& q : pieces)
    for (const Vertex_index v : q)
      if (curve.polygon.empty() || curve.polygon.back() != v) curve.polygon.push_back(v);

  // The final segments one after the other, each from its own starts, which
  // pass through no vertex of the polygon or of the segments made before
  // (where they can): a start that touches another segment is blocked by it
  // (its edges are constrained) and cannot be straightened there.
  std::vector<char> avoid(t.complex().vertex_capacity(), 0);
  for (const Vertex_index v : curve.polygon) avoid[v.idx()] = 1;
  std::vector<unsigned char> was_constrained;
  was_constrained.reserve(t.complex().edge_capacity());
  for (size_type e = 0; e < t.complex().edge_capacity(); ++e) {
    const Edge_index edge{e};
    was_constrained.push_back(!t.complex().is_removed(edge) && t.is_constrained(edge) ? 1 : 0);
  }
  internal::Flipout_settings final_settings = midpoint_settings;
  final_settings.keep_constrained = true;
  const std::size_t n = curve.polygon.size() > 0 ? curve.polygon.size() - 1 : 0;
  std::vector<Geodesic_path<typename Traits::FT>> segment(n);
  for (std::size_t i = 0; i < n; ++i) {
    segment[i] = internal::geodesic_between(t, curve.polygon[i], curve.polygon[i + 1], final_settings, &avoid);
    for (const Halfedge_index h : segment[i].halfedges) avoid[t.target(h).idx()] = 1;
  }
  // A segment left bent (with double lengths, a flip next to a midpoint split
  // into an edge can need a face of zero area) is made again from the
  // triangulation the later segments' flips left, once.
  for (std::size_t i = 0; i < n; ++i) {
    if (segment[i].converged) continue;
    for (const Halfedge_index h : segment[i].halfedges) {
      if (Delta_complex::edge(h).idx() >= was_constrained.size() || !was_constrained[Delta_complex::edge(h).idx()])
        t.set_constrained(Delta_complex::edge(h), false);
      if (t.target(h) != curve.polygon[i + 1]) avoid[t.target(h).idx()] = 0;
    }
    auto again = internal::geodesic_between(t, curve.polygon[i], curve.polygon[i + 1], final_settings, &avoid);
    for (const Halfedge_index h : again.halfedges) avoid[t.target(h).idx()] = 1;
    curve.flips += segment[i].flips;
    segment[i] = std::move(again);
  }
  for (const auto& g : segment) {
    curve.flips += g.flips;
    curve.converged = curve.converged && g.converged;
    curve.halfedges.insert(curve.halfedges.end(), g.halfedges.begin(), g.halfedges.end());
    curve.length = curve.length + g.length;
  }
  if (!keep)
    for (const Halfedge_index h : curve.halfedges)
      if (Delta_complex::edge(h).idx() >= was_constrained.size() || !was_constrained[Delta_complex::edge(h).idx()])
        t.set_constrained(Delta_complex::edge(h), false);
  return curve;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_FLIP_GEODESIC_BEZIER_CURVE_H
