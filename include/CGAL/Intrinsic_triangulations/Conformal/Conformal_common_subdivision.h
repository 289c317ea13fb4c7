// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_COMMON_SUBDIVISION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_COMMON_SUBDIVISION_H

/// \file Conformal/Conformal_common_subdivision.h
/// The correspondence of a discrete conformal map (Gillespie, Springborn and
/// Crane 2021): the common subdivision of the input and the final
/// triangulation, its crossings found in the hyperbolic metric both share, and
/// the map on it (a point of the input and a uv per corner), by projective
/// interpolation. doc/conformal_correspondence.md.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Conformal/replay_conformal_flips.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/signpost_edge_traces.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/projective_crossings.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// What the hyperbolic crossings measured (`make_conformal_common_subdivision()`).
struct Conformal_crossing_report {
  std::size_t arcs = 0;              ///< final edges crossing the input (strips laid out, each from both ends)
  std::size_t longest_strip = 0;     ///< the most crossings of one final edge
  std::size_t crossings = 0;         ///< crossings in all
  /// The largest |log l_strip - log l_final| over the final edges: the Penner length of each edge as its
  /// strip measures it (from either end) against the final triangulation's. A measure of the strips' rounding.
  double max_strip_log_length_error = 0;
};

/// \ingroup PkgIntrinsicTriangulationsConformal
///
/// The common subdivision of the input and the final triangulation of a
/// conformal map, `replayed` being the input with integer coordinates after
/// `replay_conformal_flips()` of the map's flips. Its combinatorics come from
/// the integer coordinates; each crossing of a final edge with an input edge
/// is where the two ideal arcs of the hyperbolic surface with cusps that both
/// triangulations share cross (not a Euclidean straight line over the input):
/// `crossing_t_input()` is the Euclidean parameter along the input halfedge of
/// the point by projective interpolation in the input triangle (its
/// homogeneous coordinates normalized), `crossing_t_intrinsic()` the same along
/// the final edge in the final metric (scale factors included), the one in
/// which the uv layout is flat. `report`, if given, receives the measures.
/// \throws Intrinsic_error if the integer coordinates are inconsistent or a
///         strip product is not positive (overflow of a very long strip).
template <class Traits, class Real>
Common_subdivision<Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>> make_conformal_common_subdivision(
    const Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>& replayed,
    const internal::Penner_triangulation<Real>& final_triangulation, Conformal_crossing_report* report = nullptr) {
  using FT = typename Traits::FT;
  const auto& corr = replayed.correspondence();
  const Delta_complex& in = corr.input();
  Conformal_crossing_report measured;
  const auto input_length = [&](Halfedge_index g) { return Traits::to_double(corr.input_length(g)); };
  const auto crossings = [&](Edge_index e) {
    internal::Edge_crossings<FT> out;
    const Halfedge_index h = Delta_complex::halfedge(e);
    const std::int64_t n = corr.normal_coordinate(e);
    if (n < 0) {
      out.shared = corr.shared_input_halfedge(h);
      return out;
    }
    if (n == 0) return out;
    std::vector<Halfedge_index> g;
    g.reserve(std::size_t(n));
    for (std::int64_t p = 0; p < n; ++p) g.push_back(corr.crossing_input_halfedge(replayed, h, p));
    long double log_fwd = 0, log_back = 0;
    const auto x = internal::projective_crossings(in, std::span<const Halfedge_index>(g), input_length, log_fwd,
                                                  log_back);
    const auto us = static_cast<long double>(final_triangulation.scale_factor(replayed.source(h)));
    const auto ue = static_cast<long double>(final_triangulation.scale_factor(replayed.target(h)));
    const long double log_final = 2 * static_cast<long double>(final_triangulation.log_lengths()[e.idx()]);
    measured.max_strip_log_length_error =
        std::max({measured.max_strip_log_length_error, double(std::fabs(log_fwd - log_final) / 2),
                  double(std::fabs(log_back - log_final) / 2)});
    ++measured.arcs;
    measured.crossings += g.size();
    measured.longest_strip = std::max(measured.longest_strip, g.size());
    out.crossings.reserve(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
      Input_edge_crossing<FT> c;
      c.input_halfedge = g[k];
      c.t_input = FT(x[k].t_input);
      c.t_intrinsic = FT(internal::arc_parameter(x[k], us, ue));
      out.crossings.push_back(c);
    }
    return out;
  };
  auto s = internal::build_common_subdivision(replayed, parameters::default_values(), crossings);
  if (report) *report = measured;
  return s;
}

/// \ingroup PkgIntrinsicTriangulationsConformal
///
/// A conformal map on its common subdivision: polygons (the subdivision's
/// faces, counterclockwise), each corner with its subdivision vertex, its
/// point on the input and its uv.
struct Conformal_map_polygons {
  std::vector<std::array<double, 3>> points;      ///< per subdivision vertex: its point on the input
  std::vector<std::size_t> face_offsets{0};       ///< face f has the corners [face_offsets[f], face_offsets[f+1])
  std::vector<std::size_t> corner_vertex;         ///< per corner: the subdivision vertex
  std::vector<std::array<double, 2>> corner_uv;   ///< per corner: its uv in the layout of the face's final face
  std::vector<Face_index> input_face;             ///< per face: the input face holding it
  std::vector<Face_index> final_face;             ///< per face: the final face holding it
  /// The number of faces.
  std::size_t number_of_faces() const { return face_offsets.size() - 1; }
};

/// \ingroup PkgIntrinsicTriangulationsConformal
///
/// The map on the common subdivision `s` (from
/// `make_conformal_common_subdivision()`): each vertex's point on the input
/// from `input_points` (per input vertex index; an input vertex exactly, a
/// crossing at `crossing_t_input()` along its input edge), each corner's uv
/// from `uv`, per halfedge `h` of the final triangulation the uv of
/// `source(h)` in the layout of `face(h)` (border halfedges are not read): a
/// final vertex its uv there, a crossing at `crossing_t_intrinsic()` along the
/// final edge, so that a crossing seen from two final faces whose layouts
/// agree on their common edge gets the same uv, bit for bit.
/// \throws Invalid_argument if `uv` or `input_points` are too short.
template <class Tri>
Conformal_map_polygons conformal_map_polygons(const Common_subdivision<Tri>& s, const Tri& replayed,
                                              std::span<const std::array<double, 3>> input_points,
                                              std::span<const std::array<double, 2>> uv) {
  using Sub = Common_subdivision<Tri>;
  using Traits = typename Tri::Traits_type;
  const Delta_complex& dc = replayed.complex();
  if (uv.size() < std::size_t(dc.halfedge_capacity()))
    throw Invalid_argument("conformal_map_polygons: " + std::to_string(uv.size()) + " uvs for " +
                           std::to_string(dc.halfedge_capacity()) + " halfedges; give one per final halfedge");
  if (input_points.size() < std::size_t(replayed.correspondence().input().vertex_capacity()))
    throw Invalid_argument("conformal_map_polygons: give one point per input vertex");
  const Delta_complex& in = replayed.correspondence().input();
  Conformal_map_polygons m;
  m.points.reserve(s.number_of_vertices());
  for (std::size_t i = 0; i < s.number_of_vertices(); ++i) {
    if (s.kind(i) != Sub::Vertex_kind::crossing) {
      const auto l = s.input_location(i);
      if (!l.is_vertex()) throw Invalid_argument("conformal_map_polygons: a final vertex is not an input vertex");
      m.points.push_back(input_points[l.vertex.idx()]);
      continue;
    }
    const Halfedge_index a = s.crossing_input_halfedge(i);
    const double t = Traits::to_double(s.crossing_t_input(i));
    const auto& p = input_points[in.source(a).idx()];
    const auto& q = input_points[in.target(a).idx()];
    m.points.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])});
  }
  for (std::size_t f = 0; f < s.number_of_faces(); ++f) {
    const Face_index F = s.intrinsic_face(f);
    const Halfedge_index h[3] = {dc.halfedge(F), dc.next(dc.halfedge(F)), dc.prev(dc.halfedge(F))};
    const auto vs = s.face_vertices(f);
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::size_t i = vs[k];
      const auto& b = s.intrinsic_barycentric(f, k);
      std::array<double, 2> w{};
      if (s.kind(i) != Sub::Vertex_kind::crossing) {
        int c = 0;
        while (c < 2 && !(Traits::to_double(b[c]) == 1.0)) ++c;
        w = uv[h[c].idx()];
      } else {
        const Edge_index e = s.crossing_intrinsic_edge(i);
        int side = -1;
        for (int c = 0; c < 3 && side < 0; ++c)
          if (Delta_complex::edge(h[c]) == e && Traits::to_double(b[(c + 2) % 3]) == 0.0) side = c;
        if (side < 0) throw Intrinsic_error("conformal_map_polygons: a crossing is on no side of its final face");
        // Endpoints of halfedge 2e in this face's layout, then the same arithmetic from either face.
        const bool even = (h[side].idx() & 1u) == 0;
        const auto& u0 = uv[(even ? h[side] : dc.next(h[side])).idx()];
        const auto& u1 = uv[(even ? dc.next(h[side]) : h[side]).idx()];
        const double t = Traits::to_double(s.crossing_t_intrinsic(i));
        w = {u0[0] + t * (u1[0] - u0[0]), u0[1] + t * (u1[1] - u0[1])};
      }
      m.corner_vertex.push_back(i);
      m.corner_uv.push_back(w);
    }
    m.face_offsets.push_back(m.corner_vertex.size());
    m.input_face.push_back(s.input_face(f));
    m.final_face.push_back(F);
  }
  return m;
}

/// \ingroup PkgIntrinsicTriangulationsConformal
///
/// The whole correspondence in one call: `input` (the conformal map's input
/// with integer coordinates, unchanged since built) copied,
/// `replay_conformal_flips()` of `flips` on the copy,
/// `make_conformal_common_subdivision()` and `conformal_map_polygons()` with
/// `input_points` (per input vertex) and `uv` (per final halfedge, the uv of
/// its source in its face's layout).
template <class Traits, class Real>
Conformal_map_polygons conformal_common_subdivision(
    const Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>& input,
    std::span<const std::array<double, 3>> input_points, std::span<const Edge_index> flips,
    const internal::Penner_triangulation<Real>& final_triangulation, std::span<const std::array<double, 2>> uv,
    Conformal_crossing_report* report = nullptr) {
  Intrinsic_triangulation<Traits, Integer_coordinates<Traits>> t = input;
  replay_conformal_flips(t, flips, final_triangulation);
  const auto s = make_conformal_common_subdivision(t, final_triangulation, report);
  return conformal_map_polygons(s, t, input_points, uv);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_COMMON_SUBDIVISION_H
