// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_DISK_DOUBLE_MAP_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_DISK_DOUBLE_MAP_H

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Conformal/replay_conformal_flips.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/disk_double.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/face_unfolding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

/// \file Conformal_disk_double_map.h
/// The flat disk of `conformal_disk_double()` on the disk: the half of the
/// double's common subdivision in the original copy, laid out in the plane.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The map of a disk solved on its double (`conformal_disk_double_map()`).
/// The uv are those of the final metric of the double (not scaled).
struct Conformal_disk_map {
  /// The polygons of the common subdivision of the double and its final
  /// triangulation that lie in the original copy: points on the disk, uv in
  /// one chart of the original half; `input_face` is the disk's face,
  /// `final_face` the face of the double's final triangulation.
  Conformal_map_polygons polygons;
  /// Per final halfedge of the double: the uv of its source in its face, for
  /// the faces of the chart (those meeting the original half); NaN otherwise.
  std::vector<std::array<double, 2>> halfedge_uv;
  /// Per disk vertex index: its uv (the first corner of a polygon at it).
  std::vector<std::array<double, 2>> vertex_uv;
  /// The largest distance between two places of one disk vertex, relative to the chart's diameter.
  double max_vertex_uv_mismatch = 0;
  /// Every length was multiplied by `exp(-log_scale)` before the layout, so
  /// that the lengths are representable in `double` (0 unless they were not).
  double log_scale = 0;
  std::size_t laid_out_faces = 0;        ///< final faces of the chart
  std::size_t flipped_triangles = 0;     ///< final faces of the chart clockwise in uv (exact orientation)
  std::size_t degenerate_triangles = 0;  ///< final faces of the chart with collinear uv
  std::size_t unmapped_polygons = 0;     ///< polygons of the original half in no face of the chart (0 expected)
  /// Whether the disk's boundary, as the polygon of its vertices' uv, is simple.
  bool boundary_is_simple = false;
  Conformal_crossing_report crossings;  ///< what the hyperbolic crossings measured
};

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The conformal map of the disk `t` solved on its double
/// (`conformal_disk_double()`):
/// the double of `t` with integer coordinates, the solution's flips replayed on
/// it, the conformal common subdivision (`make_conformal_common_subdivision()`),
/// then the chart of the original half: the final faces unfolded breadth first
/// across the final edges that cross the original half (an edge of the
/// original copy's interior, or one that crosses it), from the final face of a
/// polygon of the original copy. The seam is straight in the flat metric and
/// the cones lie on it, so the chart is one flat layout. `points` is per
/// vertex index of `t`.
/// \throws Invalid_argument if `points` is too short.
/// The same from the parts of a solution on the double: its correspondence
/// `D`, its final triangulation `T` and its flips (`flips`, replayable on the
/// complex of `internal::make_disk_double()` of `t`).
template <class Traits, class Correspondence, class Real>
Conformal_disk_map conformal_disk_double_map(const Intrinsic_triangulation<Traits, Correspondence>& t,
                                             std::span<const std::array<double, 3>> points,
                                             const internal::Disk_double& D,
                                             const internal::Penner_triangulation<Real>& T,
                                             std::span<const Edge_index> flips) {
  using Tri = Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>;
  if (points.size() < std::size_t(t.complex().vertex_capacity()))
    throw Invalid_argument("conformal_disk_double_map: give one point per vertex of the disk");
  auto built = internal::make_disk_double<Tri>(t);
  Tri& replayed = built.first;
  replay_conformal_flips(replayed, flips, T);
  Conformal_disk_map out;
  const auto sub = make_conformal_common_subdivision(replayed, T, &out.crossings);

  // The chart: final edges crossing the original half are unfolded across.
  const Delta_complex& dc = T.complex();
  const auto& corr = replayed.correspondence();
  const auto meets_half = [&](Edge_index e) {
    const Halfedge_index h = Delta_complex::halfedge(e);
    const std::int64_t n = corr.normal_coordinate(e);
    if (n < 0) return D.edge_side[Delta_complex::edge(corr.shared_input_halfedge(h)).idx()] ==
                      internal::Double_side::original;
    for (std::int64_t p = 0; p < n; ++p)
      if (D.edge_side[Delta_complex::edge(corr.crossing_input_halfedge(replayed, h, p)).idx()] !=
          internal::Double_side::copy)
        return true;
    return false;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.halfedge_uv.assign(dc.halfedge_capacity(), {nan, nan});
  out.vertex_uv.assign(t.complex().vertex_capacity(), {nan, nan});
  const std::vector<double> length = internal::lengths_in_double(T, out.log_scale);

  Face_index start;
  for (std::size_t f = 0; f < sub.number_of_faces() && start == Face_index(); ++f)
    if (!D.face_is_copy[sub.input_face(f).idx()]) start = sub.intrinsic_face(f);
  std::vector<unsigned char> placed(t.complex().vertex_capacity(), 0), laid_out(dc.face_capacity(), 0);
  std::vector<signed char> crosses(dc.edge_capacity(), -1);
  double mismatch = 0;
  if (start != Face_index())
    internal::unfold_breadth_first<double>(
        dc, length, start,
        [&](Halfedge_index o) {
          const std::size_t e = Delta_complex::edge(o).idx();
          if (e >= crosses.size()) return false;  // (never: tells GCC)
          if (crosses[e] < 0) crosses[e] = meets_half(Edge_index(static_cast<size_type>(e))) ? 1 : 0;
          return crosses[e] != 0;
        },
        [&](const internal::Laid_out_face<double>& L) {
          ++out.laid_out_faces;
          laid_out[L.face.idx()] = 1;
          for (int k = 0; k < 3; ++k) out.halfedge_uv[L.side[k].idx()] = {L.corner[k].x, L.corner[k].y};
        });

  // The polygons of the original copy, their vertices renumbered.
  std::vector<std::array<double, 3>> double_points(dc.vertex_capacity(), {nan, nan, nan});
  for (const Vertex_index v : dc.vertices()) double_points[v.idx()] = points[D.disk_vertex[v.idx()].idx()];
  const Conformal_map_polygons all = conformal_map_polygons(sub, replayed, double_points, out.halfedge_uv);
  Conformal_map_polygons& m = out.polygons;
  std::vector<std::size_t> renumber(all.points.size(), std::size_t(-1));
  for (std::size_t f = 0; f < all.number_of_faces(); ++f) {
    if (D.face_is_copy[all.input_face[f].idx()]) continue;
    bool finite = true;
    for (std::size_t c = all.face_offsets[f]; c < all.face_offsets[f + 1]; ++c) {
      finite = finite && std::isfinite(all.corner_uv[c][0]) && std::isfinite(all.corner_uv[c][1]);
      std::size_t& i = renumber[all.corner_vertex[c]];
      if (i == std::size_t(-1)) {
        i = m.points.size();
        m.points.push_back(all.points[all.corner_vertex[c]]);
      }
      m.corner_vertex.push_back(i);
      m.corner_uv.push_back(all.corner_uv[c]);
      // A disk vertex's places: the corners of the original half's polygons at it.
      using Sub = std::remove_cv_t<decltype(sub)>;
      if (sub.kind(all.corner_vertex[c]) == Sub::Vertex_kind::crossing) continue;
      const std::size_t w = D.disk_vertex[sub.input_location(all.corner_vertex[c]).vertex.idx()].idx();
      const std::array<double, 2>& p = all.corner_uv[c];
      if (!placed[w]) {
        placed[w] = 1;
        out.vertex_uv[w] = p;
      } else {
        mismatch = (std::max)(mismatch, std::hypot(p[0] - out.vertex_uv[w][0], p[1] - out.vertex_uv[w][1]));
      }
    }
    out.unmapped_polygons += !finite;
    m.face_offsets.push_back(m.corner_vertex.size());
    m.input_face.push_back(D.disk_face[all.input_face[f].idx()]);
    m.final_face.push_back(all.final_face[f]);
  }

  // Checks.
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (std::size_t v = 0; v < placed.size(); ++v)
    if (placed[v]) {
      xmin = (std::min)(xmin, out.vertex_uv[v][0]);
      xmax = (std::max)(xmax, out.vertex_uv[v][0]);
      ymin = (std::min)(ymin, out.vertex_uv[v][1]);
      ymax = (std::max)(ymax, out.vertex_uv[v][1]);
    }
  const double diameter = std::hypot(xmax - xmin, ymax - ymin);
  out.max_vertex_uv_mismatch = diameter > 0 ? mismatch / diameter : mismatch;
  using Point = CGAL::Epick::Point_2;
  const auto point = [&](Halfedge_index h) { return Point(out.halfedge_uv[h.idx()][0], out.halfedge_uv[h.idx()][1]); };
  for (const Face_index f : dc.faces()) {
    if (!laid_out[f.idx()]) continue;
    const Halfedge_index h = dc.halfedge(f);
    const CGAL::Orientation o = CGAL::orientation(point(h), point(dc.next(h)), point(dc.prev(h)));
    out.flipped_triangles += o == CGAL::NEGATIVE;
    out.degenerate_triangles += o == CGAL::COLLINEAR;
  }
  std::vector<Point> corners;
  bool all_placed = true;
  for (const Vertex_index v : D.seam_vertices) {
    const std::size_t w = D.disk_vertex[v.idx()].idx();
    all_placed = all_placed && placed[w];
    corners.push_back(Point(out.vertex_uv[w][0], out.vertex_uv[w][1]));
  }
  // The traits object of Polygon_2 is empty: GCC 12 at -O3 takes the
  // reference to it for a read of uninitialized memory.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
  const CGAL::Polygon_2<CGAL::Epick> polygon(corners.begin(), corners.end());
  out.boundary_is_simple = all_placed && polygon.is_simple();
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  return out;
}

/// \ingroup PkgIntrinsicTriangulationsConformal
/// `conformal_disk_double_map(t, points, r.double_map, r.solution.triangulation, r.solution.flips)`
/// for a result `r` of `conformal_disk_double()`.
template <class Traits, class Correspondence, class Result>
Conformal_disk_map conformal_disk_double_map(const Intrinsic_triangulation<Traits, Correspondence>& t,
                                             std::span<const std::array<double, 3>> points, const Result& r) {
  return conformal_disk_double_map(t, points, r.double_map, r.solution.triangulation,
                                   std::span<const Edge_index>(r.solution.flips));
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
