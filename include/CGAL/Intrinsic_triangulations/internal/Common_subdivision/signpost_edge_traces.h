// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_SIGNPOST_EDGE_TRACES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_SIGNPOST_EDGE_TRACES_H

// What the common subdivision reads from the signposts: the crossings of one
// intrinsic edge with the input edges, from a trace over the input that is
// checked before it is used (it must end at the edge's target and pass through
// no input vertex, since an intrinsic edge contains no vertex in its interior;
// else the trace from the other end is tried), and the input face of an
// intrinsic face that no input edge enters. The combinatorial checks of the
// builder (every face's crossing counts admissible, arcs joining crossings of
// one input edge, crossings ordered along each input edge) catch the traces
// that pass these checks and still disagree with their neighbours.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/input_directions.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/trace_on_input.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The crossings of one intrinsic edge along halfedge 2e, or the input halfedge it runs along.
template <class FT>
struct Edge_crossings {
  Halfedge_index shared;                         // valid iff the edge runs along an input edge
  std::vector<Input_edge_crossing<FT>> crossings;  // along 2e
};

// A policy with signposts: directions per halfedge, a trace over the input.
template <class Tri>
concept Has_signposts = requires(const Tri& t, Halfedge_index h) {
  t.correspondence().angle(h);
  t.correspondence().trace(t, h);
  t.correspondence().shared_input_halfedge(t, h);
};

// Two input locations are the same point when they lie on a common closed input face with
// barycentric coordinates within `tolerance` of each other there.
template <class Traits, class FT, class Faces_at, class Bary>
bool same_input_point(const Surface_point<FT>& a, const Surface_point<FT>& b, Faces_at faces_at, Bary bary,
                      double tolerance) {
  if (a.is_vertex() && b.is_vertex()) return a.vertex == b.vertex;
  std::vector<Face_index> fa;
  faces_at(a, fa);
  for (const Face_index F : fa) {
    const auto x = bary(F, a), y = bary(F, b);
    if (!x || !y) continue;
    double d = 0;
    for (int k = 0; k < 3; ++k) d = (std::max)(d, std::abs(Traits::to_double((*x)[k]) - Traits::to_double((*y)[k])));
    if (d <= tolerance) return true;
  }
  return false;
}

// An end within this (in barycentric coordinates) of the target is the target.
inline constexpr double trace_end_tolerance = 1e-6;

template <class Tri, class Faces_at, class Bary>
Edge_crossings<typename Tri::FT> signpost_edge_crossings(const Tri& tri, Edge_index e, Faces_at faces_at, Bary bary) {
  using FT = typename Tri::FT;
  const auto& sp = tri.correspondence();
  const Halfedge_index h = tri.halfedge(e), o = tri.opposite(h);
  Edge_crossings<FT> out;
  // Shared: either direction equal to an input halfedge's (a snap may have set only one).
  if (const Halfedge_index a = sp.shared_input_halfedge(tri, h); a.is_valid()) {
    out.shared = a;
    return out;
  }
  if (const Halfedge_index a = sp.shared_input_halfedge(tri, o); a.is_valid()) {
    out.shared = Delta_complex::opposite(a);
    return out;
  }
  const auto usable = [&](const auto& tr, Halfedge_index g) {
    if (tr.status != Trace_status::reached || tr.vertices_passed != 0) return false;
    for (const auto& x : tr.crossings)
      if (!(x.t_input > FT(0) && x.t_input < FT(1)) || !(x.t_intrinsic >= FT(0) && x.t_intrinsic <= FT(1)))
        return false;
    return same_input_point<typename Tri::Traits_type>(tr.end, sp.vertex_location(tri.target(g)), faces_at, bary, trace_end_tolerance);
  };
  auto tr = sp.trace(tri, h);
  if (usable(tr, h)) {
    out.crossings.assign(tr.crossings.begin(), tr.crossings.end());
    return out;
  }
  const auto back = sp.trace(tri, o);
  if (usable(back, o)) {
    // Along 2e: reversed order, the input halfedge turned to cross 2e from right to left.
    for (auto it = back.crossings.rbegin(); it != back.crossings.rend(); ++it)
      out.crossings.push_back({Delta_complex::opposite(it->input_halfedge), FT(1) - it->t_input,
                               FT(1) - it->t_intrinsic});
    return out;
  }
  throw Invalid_argument("make_common_subdivision: intrinsic edge " + std::to_string(e.idx()) +
                         " cannot be traced over the input from either end (the trace " +
                         (tr.vertices_passed != 0 ? std::string("runs through an input vertex")
                                                  : std::string("misses its target")) +
                         ")");
}

// The input face of intrinsic face f when no input edge enters it and no side is shared:
// the end of the line from its first corner to its centroid.
template <class Tri>
Face_index signpost_face_of_centroid(const Tri& tri, Face_index f) {
  using Traits = typename Tri::Traits_type;
  const auto& sp = tri.correspondence();
  const Halfedge_index h0 = tri.halfedge(f), h1 = tri.next(h0), h2 = tri.next(h1);
  const auto c = face_layout(Traits::to_double(tri.length(h0)), Traits::to_double(tri.length(h1)),
                             Traits::to_double(tri.length(h2)));
  const Vector_2<double> m = (1.0 / 3.0) * (c[0] + c[1] + c[2]), u = c[1] - c[0], w = m - c[0];
  const double turn = std::atan2(cross(u, w), dot(u, w));
  const double dir = sp.angle(h0) + sp.angle_scale(tri.source(h0)) * turn;
  const auto tr = sp.trace_on_input(sp.vertex_location(tri.source(h0)), wrap_angle(dir), std::sqrt(dot(w, w)));
  return tr.end.is_face() ? tr.end.face : Face_index();
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
