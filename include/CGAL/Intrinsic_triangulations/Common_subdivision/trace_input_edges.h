// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TRACE_INPUT_EDGES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TRACE_INPUT_EDGES_H

/// \file Common_subdivision/trace_input_edges.h
/// Tracing the input halfedges over an intrinsic triangulation tracked with
/// integer coordinates.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// One point of the trace of an input halfedge over the intrinsic triangulation.
template <class FT>
struct Input_trace_point {
  /// What the point is.
  enum class Kind {
    vertex,   ///< an intrinsic vertex (the two ends, and inserted vertices on the input edge)
    crossing  ///< a crossing with an intrinsic edge
  };
  /// What the point is.
  Kind kind = Kind::vertex;
  /// The intrinsic vertex (`Kind::vertex`).
  Vertex_index vertex{};
  /// The intrinsic halfedge crossed (`Kind::crossing`), oriented so that it crosses the
  /// input halfedge **from its right to its left**, as in `Input_edge_crossing`.
  Halfedge_index intrinsic_halfedge{};
  /// The parameter of the point along `intrinsic_halfedge`, from its source (`Kind::crossing`).
  FT t_intrinsic = FT(0);
  /// The parameter of the point along the input halfedge, from its source.
  FT t_input = FT(0);
  /// The vertex of the common subdivision at this point.
  std::size_t subdivision_vertex = 0;
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// The trace of one input halfedge: from the intrinsic vertex at its source to
/// the one at its target, with every crossing and every intrinsic vertex on
/// the way, in order.
template <class FT>
struct Input_halfedge_trace {
  /// The input halfedge traced.
  Halfedge_index input_halfedge{};
  /// The points in order; the first and the last are vertices.
  std::vector<Input_trace_point<FT>> points;
};

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The traces of every input halfedge over the intrinsic triangulation of
/// `sub` (see `Common_subdivision`): entry `a` is the trace of input halfedge
/// `a` (`2e` and `2e+1` for input edge `e`; removed or unused indices are
/// empty). Combinatorial: each input edge is followed from arc to arc across
/// the intrinsic faces, where the arcs are given by the normal coordinates,
/// and through the intrinsic vertices inserted on it; the crossings are the
/// subdivision's, so their positions are those of the intrinsic edge traces.
/// Linear in the size of the subdivision.
/// \throws Invalid_argument if an input edge cannot be followed from its
///         source to its target (a corrupted correspondence).
template <class Tri>
std::vector<Input_halfedge_trace<typename Tri::FT>> trace_input_halfedges(const Tri& tri,
                                                                           const Common_subdivision<Tri>& sub) {
  using FT = typename Tri::FT;
  using Point = Input_trace_point<FT>;
  const Delta_complex& in = sub.input();
  const std::size_t nvi = sub.number_of_intrinsic_vertices();
  // Pieces of input edges between intrinsic vertices: by (input halfedge, start vertex id).
  struct Piece {
    std::size_t first = 0;  // first crossing (subdivision id) or, for a shared edge, nvi + nothing
    bool forward = true;    // the piece runs along the crossing's input halfedge
    Halfedge_index shared;  // a shared intrinsic halfedge, oriented along the input halfedge
  };
  std::unordered_map<std::uint64_t, Piece> pieces;
  const auto key = [](Halfedge_index a, std::size_t w) { return (std::uint64_t(a.idx()) << 32) | std::uint64_t(w); };
  for (std::size_t i = nvi; i < sub.number_of_vertices(); ++i) {
    const Halfedge_index a = sub.crossing_input_halfedge(i);
    if (sub.previous_along_input(i) < nvi) pieces[key(a, sub.previous_along_input(i))] = Piece{i, true, {}};
    if (sub.next_along_input(i) < nvi)
      pieces[key(Delta_complex::opposite(a), sub.next_along_input(i))] = Piece{i, false, {}};
  }
  for (const Edge_index e : tri.edges()) {
    const Halfedge_index s = sub.shared_input_halfedge(e);
    if (!s.is_valid()) continue;
    const Halfedge_index h = tri.halfedge(e);
    pieces[key(s, sub.vertex_of(tri.source(h)))] = Piece{0, true, h};
    pieces[key(Delta_complex::opposite(s), sub.vertex_of(tri.target(h)))] = Piece{0, true, tri.opposite(h)};
  }

  std::vector<Input_halfedge_trace<FT>> out(in.halfedge_capacity());
  for (const Halfedge_index a : in.halfedges()) {
    auto& tr = out[a.idx()];
    tr.input_halfedge = a;
    const Vertex_index start = in.source(a), end = in.target(a);  // input vertices are intrinsic vertices
    std::size_t w = sub.vertex_of(start);
    const auto vertex_point = [&](std::size_t id) {
      Point p;
      p.kind = Point::Kind::vertex;
      p.vertex = sub.intrinsic_vertex(id);
      p.subdivision_vertex = id;
      const auto t = internal::Correspondence_access<Tri>::parameter_on(in, a, sub.input_location(id));
      if (!t) throw Invalid_argument("trace_input_halfedges: an intrinsic vertex on input halfedge " +
                                     std::to_string(a.idx()) + " is not located on it");
      p.t_input = *t;
      return p;
    };
    tr.points.push_back(vertex_point(w));
    for (std::size_t guard = 0; sub.intrinsic_vertex(w) != end || tr.points.size() == 1; ++guard) {
      if (guard > sub.number_of_vertices())
        throw Invalid_argument("trace_input_halfedges: input halfedge " + std::to_string(a.idx()) + " does not close");
      const auto it = pieces.find(key(a, w));
      if (it == pieces.end())
        throw Invalid_argument("trace_input_halfedges: input halfedge " + std::to_string(a.idx()) +
                               " cannot be followed from intrinsic vertex " +
                               std::to_string(sub.intrinsic_vertex(w).idx()));
      const Piece& piece = it->second;
      if (piece.shared.is_valid()) {
        w = sub.vertex_of(tri.target(piece.shared));
      } else {
        std::size_t c = piece.first;
        while (c >= nvi) {
          // Each crossing stores its input halfedge oriented across its own intrinsic edge.
          const Halfedge_index ci = sub.crossing_input_halfedge(c);
          if (ci != a && ci != Delta_complex::opposite(a))
            throw Invalid_argument("trace_input_halfedges: the trace of input halfedge " + std::to_string(a.idx()) +
                                   " reaches a crossing of another input edge");
          const bool forward = ci == a;
          Point p;
          p.kind = Point::Kind::crossing;
          p.subdivision_vertex = c;
          const Edge_index e = sub.crossing_intrinsic_edge(c);
          // The stored input halfedge crosses 2e from right to left, so 2e crosses it from left to right.
          p.intrinsic_halfedge = forward ? tri.opposite(tri.halfedge(e)) : tri.halfedge(e);
          p.t_intrinsic = forward ? FT(1) - sub.crossing_t_intrinsic(c) : sub.crossing_t_intrinsic(c);
          p.t_input = forward ? sub.crossing_t_input(c) : FT(1) - sub.crossing_t_input(c);
          tr.points.push_back(p);
          c = forward ? sub.next_along_input(c) : sub.previous_along_input(c);
        }
        w = c;
      }
      tr.points.push_back(vertex_point(w));
    }
  }
  return out;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
