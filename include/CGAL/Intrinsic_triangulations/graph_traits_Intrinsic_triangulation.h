// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_GRAPH_TRAITS_INTRINSIC_TRIANGULATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_GRAPH_TRAITS_INTRINSIC_TRIANGULATION_H

/// \file graph_traits_Intrinsic_triangulation.h
/// Makes `Intrinsic_triangulation` a model of CGAL's `FaceGraph` (and of
/// Boost's `VertexListGraph`, `EdgeListGraph` and `IncidenceGraph`), read-only,
/// with index property maps and an edge-length map.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <utility>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// A readable property map from an index type to its integer index.
template <class Key>
struct Index_property_map {
  using key_type = Key;                                  ///< The index type.
  using value_type = std::size_t;                        ///< Its integer index.
  using reference = std::size_t;                         ///< Returned by value.
  using category = boost::readable_property_map_tag;     ///< Readable.
  /// The index of `k`.
  friend std::size_t get(Index_property_map, Key k) { return k.idx(); }
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// A readable property map from `Edge_index` to the edge's length as
/// `double`, for instance the weight map of `boost::dijkstra_shortest_paths`.
template <class Triangulation>
struct Edge_length_map {
  using key_type = Edge_index;                           ///< The edge.
  using value_type = double;                             ///< Its length.
  using reference = double;                              ///< Returned by value.
  using category = boost::readable_property_map_tag;     ///< Readable.
  const Triangulation* tri = nullptr;                    ///< The triangulation read.
  /// The length of `e`, rounded to `double`.
  friend double get(const Edge_length_map& m, Edge_index e) {
    return Triangulation::Traits_type::to_double(m.tri->length(e));
  }
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// The edge-length map of `t`.
template <class T, class C>
Edge_length_map<Intrinsic_triangulation<T, C>> edge_length_map(const Intrinsic_triangulation<T, C>& t) {
  return {&t};
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

namespace boost {

/// \ingroup PkgIntrinsicTriangulationsRef
/// The graph traits of an intrinsic triangulation (a read-only FaceGraph).
template <class T, class C>
struct graph_traits<CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>> {
private:
  using Tri = CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>;
  using DC = CGAL::Intrinsic_triangulations::Delta_complex;

public:
  struct Traversal_category : public virtual boost::bidirectional_graph_tag,
                              public virtual boost::vertex_list_graph_tag,
                              public virtual boost::edge_list_graph_tag {};

  using vertex_descriptor = CGAL::Intrinsic_triangulations::Vertex_index;     ///< Vertex.
  using halfedge_descriptor = CGAL::Intrinsic_triangulations::Halfedge_index; ///< Halfedge.
  using edge_descriptor = CGAL::Intrinsic_triangulations::Edge_index;         ///< Edge.
  using face_descriptor = CGAL::Intrinsic_triangulations::Face_index;         ///< Face.
  using vertex_iterator = DC::Vertex_iterator;      ///< Over live vertices.
  using halfedge_iterator = DC::Halfedge_iterator;  ///< Over live halfedges.
  using edge_iterator = DC::Edge_iterator;          ///< Over live edges.
  using face_iterator = DC::Face_iterator;          ///< Over live faces.
  using out_edge_iterator = CGAL::Out_edge_iterator<Tri>;  ///< Edges leaving a vertex.
  using in_edge_iterator = CGAL::In_edge_iterator<Tri>;    ///< Edges entering a vertex.
  using adjacency_iterator = void;                          ///< Not provided.
  using directed_category = boost::undirected_tag;          ///< Undirected.
  using edge_parallel_category = boost::allow_parallel_edge_tag;  ///< Multi-edges are legal.
  using traversal_category = Traversal_category;            ///< Incidence, vertex and edge lists.
  using vertices_size_type = std::size_t;   ///< Size type.
  using edges_size_type = std::size_t;      ///< Size type.
  using halfedges_size_type = std::size_t;  ///< Size type.
  using faces_size_type = std::size_t;      ///< Size type.
  using degree_size_type = std::size_t;     ///< Size type.

  /// The null vertex.
  static vertex_descriptor null_vertex() { return vertex_descriptor(); }
  /// The null halfedge.
  static halfedge_descriptor null_halfedge() { return halfedge_descriptor(); }
  /// The null face.
  static face_descriptor null_face() { return face_descriptor(); }
};

/// Const triangulations have the same traits.
template <class T, class C>
struct graph_traits<const CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>>
    : graph_traits<CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>> {};

} // namespace boost

namespace CGAL {
namespace Intrinsic_triangulations {

// The free functions of the BGL and CGAL HalfedgeGraph/FaceGraph concepts,
// found by argument-dependent lookup. Sizes are index capacities, so that
// property maps indexed by `get(vertex_index, g)` stay valid with garbage.

/// \cond SKIP_IN_MANUAL
#define CGAL_IT_TEMPLATE template <class T, class C>
#define CGAL_IT_GRAPH Intrinsic_triangulation<T, C>
CGAL_IT_TEMPLATE std::size_t num_vertices(const CGAL_IT_GRAPH& g) { return g.complex().vertex_capacity(); }
CGAL_IT_TEMPLATE std::size_t num_edges(const CGAL_IT_GRAPH& g) { return g.complex().edge_capacity(); }
CGAL_IT_TEMPLATE std::size_t num_halfedges(const CGAL_IT_GRAPH& g) { return g.complex().halfedge_capacity(); }
CGAL_IT_TEMPLATE std::size_t num_faces(const CGAL_IT_GRAPH& g) { return g.complex().face_capacity(); }
CGAL_IT_TEMPLATE auto vertices(const CGAL_IT_GRAPH& g) { return g.vertices(); }
CGAL_IT_TEMPLATE auto edges(const CGAL_IT_GRAPH& g) { return g.edges(); }
CGAL_IT_TEMPLATE auto halfedges(const CGAL_IT_GRAPH& g) { return g.halfedges(); }
CGAL_IT_TEMPLATE auto faces(const CGAL_IT_GRAPH& g) { return g.faces(); }
CGAL_IT_TEMPLATE Vertex_index source(Edge_index e, const CGAL_IT_GRAPH& g) { return g.source(e.halfedge()); }
CGAL_IT_TEMPLATE Vertex_index target(Edge_index e, const CGAL_IT_GRAPH& g) { return g.target(e.halfedge()); }
CGAL_IT_TEMPLATE Vertex_index source(Halfedge_index h, const CGAL_IT_GRAPH& g) { return g.source(h); }
CGAL_IT_TEMPLATE Vertex_index target(Halfedge_index h, const CGAL_IT_GRAPH& g) { return g.target(h); }
CGAL_IT_TEMPLATE Halfedge_index next(Halfedge_index h, const CGAL_IT_GRAPH& g) { return g.next(h); }
CGAL_IT_TEMPLATE Halfedge_index prev(Halfedge_index h, const CGAL_IT_GRAPH& g) { return g.prev(h); }
CGAL_IT_TEMPLATE Halfedge_index opposite(Halfedge_index h, const CGAL_IT_GRAPH&) { return CGAL_IT_GRAPH::opposite(h); }
CGAL_IT_TEMPLATE Edge_index edge(Halfedge_index h, const CGAL_IT_GRAPH&) { return Edge_index(h); }
CGAL_IT_TEMPLATE Halfedge_index halfedge(Edge_index e, const CGAL_IT_GRAPH&) { return e.halfedge(); }
CGAL_IT_TEMPLATE Halfedge_index halfedge(Vertex_index v, const CGAL_IT_GRAPH& g) { return g.halfedge(v); }
CGAL_IT_TEMPLATE Halfedge_index halfedge(Face_index f, const CGAL_IT_GRAPH& g) { return g.halfedge(f); }
CGAL_IT_TEMPLATE Face_index face(Halfedge_index h, const CGAL_IT_GRAPH& g) { return g.face(h); }
CGAL_IT_TEMPLATE std::pair<Halfedge_index, bool> halfedge(Vertex_index u, Vertex_index v, const CGAL_IT_GRAPH& g) {
  for (const Halfedge_index h : g.halfedges_around_target(v))
    if (g.source(h) == u) return {h, true};
  return {Halfedge_index(), false};
}
CGAL_IT_TEMPLATE std::pair<Edge_index, bool> edge(Vertex_index u, Vertex_index v, const CGAL_IT_GRAPH& g) {
  const auto r = halfedge(u, v, g);
  return {Edge_index(r.first), r.second};
}
CGAL_IT_TEMPLATE std::size_t degree(Vertex_index v, const CGAL_IT_GRAPH& g) { return g.degree(v); }
CGAL_IT_TEMPLATE std::size_t out_degree(Vertex_index v, const CGAL_IT_GRAPH& g) { return g.degree(v); }
CGAL_IT_TEMPLATE std::size_t in_degree(Vertex_index v, const CGAL_IT_GRAPH& g) { return g.degree(v); }
CGAL_IT_TEMPLATE Iterator_range<Out_edge_iterator<CGAL_IT_GRAPH>> out_edges(Vertex_index v, const CGAL_IT_GRAPH& g) {
  using It = Out_edge_iterator<CGAL_IT_GRAPH>;
  return make_range(It(g.halfedge(v), g), It(g.halfedge(v), g, 1));
}
CGAL_IT_TEMPLATE Iterator_range<In_edge_iterator<CGAL_IT_GRAPH>> in_edges(Vertex_index v, const CGAL_IT_GRAPH& g) {
  using It = In_edge_iterator<CGAL_IT_GRAPH>;
  return make_range(It(g.halfedge(v), g), It(g.halfedge(v), g, 1));
}
CGAL_IT_TEMPLATE Index_property_map<Vertex_index> get(boost::vertex_index_t, const CGAL_IT_GRAPH&) { return {}; }
CGAL_IT_TEMPLATE Index_property_map<Halfedge_index> get(boost::halfedge_index_t, const CGAL_IT_GRAPH&) { return {}; }
CGAL_IT_TEMPLATE Index_property_map<Edge_index> get(boost::edge_index_t, const CGAL_IT_GRAPH&) { return {}; }
CGAL_IT_TEMPLATE Index_property_map<Face_index> get(boost::face_index_t, const CGAL_IT_GRAPH&) { return {}; }
#undef CGAL_IT_TEMPLATE
#undef CGAL_IT_GRAPH
/// \endcond

} // namespace Intrinsic_triangulations
} // namespace CGAL

namespace boost {
/// \cond SKIP_IN_MANUAL
template <class T, class C>
struct property_map<CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>, boost::vertex_index_t> {
  using type = CGAL::Intrinsic_triangulations::Index_property_map<CGAL::Intrinsic_triangulations::Vertex_index>;
  using const_type = type;
};
template <class T, class C>
struct property_map<CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>, boost::halfedge_index_t> {
  using type = CGAL::Intrinsic_triangulations::Index_property_map<CGAL::Intrinsic_triangulations::Halfedge_index>;
  using const_type = type;
};
template <class T, class C>
struct property_map<CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>, boost::edge_index_t> {
  using type = CGAL::Intrinsic_triangulations::Index_property_map<CGAL::Intrinsic_triangulations::Edge_index>;
  using const_type = type;
};
template <class T, class C>
struct property_map<CGAL::Intrinsic_triangulations::Intrinsic_triangulation<T, C>, boost::face_index_t> {
  using type = CGAL::Intrinsic_triangulations::Index_property_map<CGAL::Intrinsic_triangulations::Face_index>;
  using const_type = type;
};
/// \endcond
} // namespace boost

#endif
