// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_SURFACE_POINT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_SURFACE_POINT_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <array>
#include <cstdint>

/// \file Surface_point.h
/// Locations of points on a triangulated surface (the input or the intrinsic
/// triangulation): at a vertex, on an edge at a parameter, or in a face at
/// barycentric coordinates.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// A point of a triangulated surface given combinatorially: a vertex, a point
/// of a halfedge at a parameter, or a point of a face at barycentric
/// coordinates. `Input_location` and `Intrinsic_location` are this type for
/// the input surface and the intrinsic triangulation.
///
/// - `Kind::vertex`: the point is vertex `vertex`.
/// - `Kind::edge`: the point `(1 - t) source(halfedge) + t target(halfedge)`:
///   **`t` runs from the source of `halfedge`** (t = 0 at its source, t = 1 at
///   its target), whichever of the edge's two halfedges `halfedge` is.
/// - `Kind::face`: the point `b0 p0 + b1 p1 + b2 p2` of face `face` with
///   `p0 = source(halfedge(face))`, `p1 = target(halfedge(face))` and
///   `p2 = target(next(halfedge(face)))`; the coordinates sum to one.
///
/// \tparam FT the number type of the parameters.
template <class FT>
struct Surface_point {
  /// The kind of location.
  enum class Kind : std::uint8_t {
    vertex, ///< at a vertex
    edge,   ///< on a halfedge at parameter `t` from its source
    face    ///< in a face at barycentric coordinates
  };
  /// The kind of location.
  Kind kind = Kind::vertex;
  /// The vertex (`Kind::vertex`), else null.
  Vertex_index vertex{};
  /// The halfedge (`Kind::edge`), else null.
  Halfedge_index halfedge{};
  /// The face (`Kind::face`), else null.
  Face_index face{};
  /// Barycentric coordinates (`Kind::face`), in the face's corner order
  /// `source(halfedge(f))`, `target(halfedge(f))`, `target(next(halfedge(f)))`.
  std::array<FT, 3> barycentric{FT(0), FT(0), FT(0)};
  /// The parameter along `halfedge` from its source (`Kind::edge`).
  FT t = FT(0);

  /// The location of vertex `v`.
  static Surface_point at_vertex(Vertex_index v) {
    Surface_point p;
    p.kind = Kind::vertex;
    p.vertex = v;
    return p;
  }
  /// The point of halfedge `h` at parameter `t` from its source.
  static Surface_point on_edge(Halfedge_index h, const FT& t) {
    Surface_point p;
    p.kind = Kind::edge;
    p.halfedge = h;
    p.t = t;
    return p;
  }
  /// The point of face `f` at barycentric coordinates `b`.
  static Surface_point in_face(Face_index f, const std::array<FT, 3>& b) {
    Surface_point p;
    p.kind = Kind::face;
    p.face = f;
    p.barycentric = b;
    return p;
  }
  /// Whether it is a vertex.
  bool is_vertex() const { return kind == Kind::vertex; }
  /// Whether it is a point of an edge.
  bool is_edge() const { return kind == Kind::edge; }
  /// Whether it is a point of a face.
  bool is_face() const { return kind == Kind::face; }
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// A point of the input surface (indices of the input's Delta-complex).
template <class FT>
using Input_location = Surface_point<FT>;

/// \ingroup PkgIntrinsicTriangulationsRef
/// A point of the intrinsic triangulation (indices of the intrinsic Delta-complex).
template <class FT>
using Intrinsic_location = Surface_point<FT>;

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// One crossing of an intrinsic halfedge with an input edge, in the trace of
/// the intrinsic halfedge over the input (`Integer_coordinates::trace()`).
template <class FT>
struct Input_edge_crossing {
  /// The input halfedge crossed, oriented so that it crosses the intrinsic
  /// halfedge **from its right to its left** (seen along the intrinsic halfedge,
  /// on the side where its face is to the left).
  Halfedge_index input_halfedge{};
  /// The parameter of the crossing point along `input_halfedge`, from its source.
  FT t_input = FT(0);
  /// The parameter of the crossing point along the intrinsic halfedge, from its source.
  FT t_intrinsic = FT(0);
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_SURFACE_POINT_H
