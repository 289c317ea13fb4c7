// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_COMMON_SUBDIVISION_ACCESS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_COMMON_SUBDIVISION_ACCESS_H

// What the common subdivision reads from its correspondence policy, in one
// place: the input complex, vertex locations, the crossings of every intrinsic
// edge (from the normal coordinates and traces of the integer coordinates, or
// from the checked traces of the signposts, signpost_edge_traces.h); plus
// small location helpers on the input.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/signpost_edge_traces.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class Tri>
struct Correspondence_access {
  using FT = typename Tri::FT;
  using Input_location = Surface_point<FT>;
  using Crossing = Input_edge_crossing<FT>;

  static const Delta_complex& input(const Tri& tri) { return tri.correspondence().input(); }

  static Input_location edge_location(Halfedge_index a, const FT& t) { return Input_location::on_edge(a, t); }

  static bool is_on_edge(const Input_location& l) { return l.is_edge(); }

  // The crossings of intrinsic halfedge h with input edges, in order along h.
  static std::vector<Crossing> crossings(const Tri& tri, Halfedge_index h) {
    auto tr = tri.correspondence().trace(tri, h);
    return std::vector<Crossing>(tr.crossings.begin(), tr.crossings.end());
  }

  // The parameter along input halfedge a of a point of the closed edge of a, or nothing.
  static std::optional<FT> parameter_on(const Delta_complex& input, Halfedge_index a, const Input_location& l) {
    if (l.is_vertex()) {
      if (l.vertex == input.source(a)) return FT(0);
      if (l.vertex == input.target(a)) return FT(1);
      return std::nullopt;
    }
    if (l.is_edge()) {
      if (l.halfedge == a) return l.t;
      if (l.halfedge == Delta_complex::opposite(a)) return FT(1) - l.t;
    }
    return std::nullopt;
  }

  // Signposts: crossings from checked traces; the order of the crossings along the input
  // edges is checked against the arcs (input_edge_order.h).
  static constexpr bool has_signposts = Has_signposts<Tri>;

  // The crossings of intrinsic edge e along halfedge 2e, or the input halfedge it runs along.
  static Edge_crossings<FT> edge_crossings(const Tri& tri, Edge_index e) {
    const Halfedge_index h = tri.halfedge(e);
    if constexpr (has_signposts) {
      const Delta_complex& in = input(tri);
      return signpost_edge_crossings(
          tri, e, [&](const Input_location& l, std::vector<Face_index>& out) { faces_at(in, l, out); },
          [&](Face_index F, const Input_location& l) { return barycentric_in_face(in, F, l); });
    } else {
      Edge_crossings<FT> out;
      const std::int64_t n = tri.correspondence().normal_coordinate(e);
      if (n < 0) out.shared = shared_halfedge_along(tri, h);
      if (n <= 0) return out;
      out.crossings = crossings(tri, h);
      if (out.crossings.size() != std::size_t(n))
        throw Invalid_argument("make_common_subdivision: the trace of intrinsic edge " + std::to_string(e.idx()) +
                               " has " + std::to_string(out.crossings.size()) + " crossings, its normal coordinate is " +
                               std::to_string(n));
      return out;
    }
  }

  // The input halfedge that the shared intrinsic halfedge h runs along, oriented like h.
  static Halfedge_index shared_halfedge_along(const Tri& tri, Halfedge_index h) {
    const Halfedge_index a = tri.correspondence().shared_input_halfedge(h);
    if (!a.is_valid())
      throw Invalid_argument("common subdivision: intrinsic edge " + std::to_string(tri.edge(h).idx()) +
                             " has a negative normal coordinate but no shared input edge");
    return a;
  }

  // The corners of input face F, in its barycentric order.
  static std::array<Halfedge_index, 3> sides(const Delta_complex& in, Face_index F) {
    const Halfedge_index h0 = in.halfedge(F), h1 = in.next(h0), h2 = in.next(h1);
    return {h0, h1, h2};
  }

  // Barycentric coordinates of location l in input face F, if l is on the closed face.
  static std::optional<std::array<FT, 3>> barycentric_in_face(const Delta_complex& in, Face_index F,
                                                              const Input_location& l) {
    const auto s = sides(in, F);
    std::array<FT, 3> b{FT(0), FT(0), FT(0)};
    if (l.is_face()) {
      if (l.face != F) return std::nullopt;
      return l.barycentric;
    }
    if (l.is_vertex()) {
      for (int k = 0; k < 3; ++k)
        if (in.source(s[k]) == l.vertex) {
          b[k] = FT(1);
          return b;
        }
      return std::nullopt;
    }
    for (int k = 0; k < 3; ++k) {
      if (s[k] == l.halfedge) {
        b[k] = FT(1) - l.t;
        b[(k + 1) % 3] = l.t;
        return b;
      }
      if (s[k] == Delta_complex::opposite(l.halfedge)) {
        b[k] = l.t;
        b[(k + 1) % 3] = FT(1) - l.t;
        return b;
      }
    }
    return std::nullopt;
  }

  // The input faces whose closure holds location l.
  static void faces_at(const Delta_complex& in, const Input_location& l, std::vector<Face_index>& out) {
    out.clear();
    if (l.is_face()) {
      out.push_back(l.face);
    } else if (l.is_edge()) {
      for (const Halfedge_index a : {l.halfedge, Delta_complex::opposite(l.halfedge)})
        if (!in.is_border(a)) out.push_back(in.face(a));
    } else {
      for (const Face_index f : in.faces_around_target(l.vertex))
        if (f.is_valid()) out.push_back(f);
    }
  }

  // The input face containing intrinsic face f, when no input edge enters f
  // and no side of f is shared: the face common to its three corners, or the
  // one holding its centroid.
  static Face_index face_of_face_without_arcs(const Tri& tri, Face_index f) {
    const auto& corr = tri.correspondence();
    const Delta_complex& in = input(tri);
    const Halfedge_index h0 = tri.halfedge(f);
    std::vector<Face_index> common, here, next;
    faces_at(in, corr.vertex_location(tri.source(h0)), common);
    for (const Vertex_index v : {tri.target(h0), tri.target(tri.next(h0))}) {
      faces_at(in, corr.vertex_location(v), here);
      next.clear();
      for (const Face_index F : common)
        for (const Face_index G : here)
          if (F == G) { next.push_back(F); break; }
      common.swap(next);
    }
    if (common.size() == 1) return common.front();
    if constexpr (has_signposts) {
      const Face_index F = signpost_face_of_centroid(tri, f);
      return F.is_valid() ? F : (common.empty() ? Face_index() : common.front());
    } else {
      const FT third = FT(1) / FT(3);
      const auto l = corr.to_input(tri, f, std::array<FT, 3>{third, third, third});
      if (l.is_face()) return l.face;
      return common.empty() ? Face_index() : common.front();
    }
  }
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
