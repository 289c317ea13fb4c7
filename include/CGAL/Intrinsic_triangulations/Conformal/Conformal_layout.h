// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_LAYOUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_LAYOUT_H

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_equivalence.h>
#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_boundary.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/face_unfolding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

/// \file Conformal_layout.h
/// The flat metric of a conformal map laid out in the plane: `conformal_layout()`.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// A flat metric laid out in the plane by `conformal_layout()`, with its checks.
struct Conformal_layout {
  /// Per halfedge index of the final complex: the uv of its source in its
  /// face. For a border halfedge `h` (no face), the uv of its source in the
  /// face of its opposite. Removed halfedges and faces not reached: NaN.
  std::vector<std::array<double, 2>> halfedge_uv;
  /// Per vertex index: the uv of the vertex in the first face laid out around
  /// it (one place per vertex when `vertex_uv_consistent`).
  std::vector<std::array<double, 2>> vertex_uv;
  /// The largest distance between two uv of one vertex, relative to the
  /// layout's diameter: zero up to rounding for a flat simply connected surface.
  double max_vertex_uv_mismatch = 0;
  /// Whether `max_vertex_uv_mismatch <= 1e-9`.
  bool vertex_uv_consistent = false;
  /// Every length was multiplied by `exp(-log_scale)` before the layout, so
  /// that the lengths are representable in `double` (0 unless they were not).
  double log_scale = 0;
  /// The faces of the layout oriented clockwise (exact orientation on the uv).
  std::size_t flipped_triangles = 0;
  /// The faces of the layout whose uv are collinear (exact orientation).
  std::size_t degenerate_triangles = 0;
  /// Whether every boundary loop, as a polygon of its vertices' uv, is simple
  /// (`CGAL::Polygon_2::is_simple()`); true without boundary.
  bool boundary_is_simple = true;
  /// Faces reached from the first face across interior edges.
  std::size_t laid_out_faces = 0;
};

/// \ingroup PkgIntrinsicTriangulationsConformal
/// Lays out the current metric of `T` (the lengths with the scale factors) in
/// the plane: its first face with the source of its halfedge at the origin
/// and the target on the positive x axis, then every other face unfolded
/// across an interior edge, breadth first. Meant for flat simply connected
/// metrics (the disk targets of `conformal_equivalence()`); for others the
/// vertices get several places (`vertex_uv_consistent` false).
template <class Real>
Conformal_layout conformal_layout(const internal::Penner_triangulation<Real>& T) {
  const Delta_complex& dc = T.complex();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Conformal_layout out;
  out.halfedge_uv.assign(dc.halfedge_capacity(), {nan, nan});
  out.vertex_uv.assign(dc.vertex_capacity(), {nan, nan});
  if (dc.number_of_faces() == 0) return out;

  // Lengths in double, rescaled only when beyond its range.
  const std::vector<double> length = internal::lengths_in_double(T, out.log_scale);
  std::vector<unsigned char> placed(dc.vertex_capacity(), 0), laid_out(dc.face_capacity(), 0);
  double mismatch = 0;
  internal::unfold_breadth_first<double>(
      dc, length, *dc.faces().begin(), [](Halfedge_index) { return true; },
      [&](const internal::Laid_out_face<double>& L) {
        ++out.laid_out_faces;
        laid_out[L.face.idx()] = 1;
        for (int k = 0; k < 3; ++k) {
          const std::array<double, 2> p{L.corner[k].x, L.corner[k].y};
          out.halfedge_uv[L.side[k].idx()] = p;
          const std::size_t v = dc.source(L.side[k]).idx();
          if (!placed[v]) {
            placed[v] = 1;
            out.vertex_uv[v] = p;
          } else {
            mismatch = (std::max)(mismatch, std::hypot(p[0] - out.vertex_uv[v][0], p[1] - out.vertex_uv[v][1]));
          }
        }
      });
  for (const Halfedge_index h : dc.halfedges())
    if (dc.is_border(h)) out.halfedge_uv[h.idx()] = out.halfedge_uv[dc.next(Delta_complex::opposite(h)).idx()];

  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (const Vertex_index v : dc.vertices()) {
    const auto& p = out.vertex_uv[v.idx()];
    if (!placed[v.idx()]) continue;
    xmin = (std::min)(xmin, p[0]);
    xmax = (std::max)(xmax, p[0]);
    ymin = (std::min)(ymin, p[1]);
    ymax = (std::max)(ymax, p[1]);
  }
  const double diameter = std::hypot(xmax - xmin, ymax - ymin);
  out.max_vertex_uv_mismatch = diameter > 0 ? mismatch / diameter : mismatch;
  out.vertex_uv_consistent = out.max_vertex_uv_mismatch <= 1e-9;

  using Point = CGAL::Epick::Point_2;
  const auto point = [&](Halfedge_index h) { return Point(out.halfedge_uv[h.idx()][0], out.halfedge_uv[h.idx()][1]); };
  for (const Face_index f : dc.faces()) {
    if (!laid_out[f.idx()]) continue;
    const Halfedge_index h = dc.halfedge(f);
    const CGAL::Orientation o = CGAL::orientation(point(h), point(dc.next(h)), point(dc.prev(h)));
    if (o == CGAL::NEGATIVE) ++out.flipped_triangles;
    if (o == CGAL::COLLINEAR) ++out.degenerate_triangles;
  }
  for (const std::vector<Halfedge_index>& loop : internal::surface_topology(dc).border_loops) {
    std::vector<Point> corners;
    for (const Halfedge_index h : loop) corners.push_back(point(h));
    // The traits object of Polygon_2 is empty: GCC 12 at -O3 takes the
    // reference to it for a read of uninitialized memory.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
    const CGAL::Polygon_2<CGAL::Epick> polygon(corners.begin(), corners.end());
    if (!polygon.is_simple()) out.boundary_is_simple = false;
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  }
  return out;
}

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The layout of the result of `conformal_equivalence()`: `conformal_layout(r.triangulation)`.
template <class Real>
Conformal_layout conformal_layout(const Conformal_equivalence_result<Real>& r) {
  return conformal_layout(r.triangulation);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
