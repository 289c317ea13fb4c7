// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The oracle of the common subdivision of a flat input: CGAL's exact
// Arrangement_2 of the input edges and the intrinsic edges (straight segments
// in the plane between the vertices' exact positions). Shared by the tests of
// both correspondences (integer coordinates, signposts).
#ifndef INTRINSIC_TEST_SUPPORT_ARRANGEMENT_OVERLAY_H
#define INTRINSIC_TEST_SUPPORT_ARRANGEMENT_OVERLAY_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <vector>

namespace intrinsic_test {

using Overlay_mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

// The planar position of an intrinsic vertex of a flat triangulation, in kernel K
// (exactly, with an exact kernel, so that a vertex inserted on an input edge
// lies exactly on it).
template <class K, class T>
typename K::Point_2 planar_position(const T& tri, const Overlay_mesh& m,
                                    CGAL::Intrinsic_triangulations::Vertex_index v) {
  using FT = typename K::FT;
  const auto& in = tri.correspondence().input();
  const auto l = tri.correspondence().vertex_location(v);
  const auto P = [&](CGAL::Intrinsic_triangulations::Vertex_index w) {
    const auto& p = m.point(Overlay_mesh::Vertex_index(w.idx()));
    return typename K::Point_2(p.x(), p.y());
  };
  if (l.is_vertex()) return P(l.vertex);
  if (l.is_edge()) return P(in.source(l.halfedge)) + (P(in.target(l.halfedge)) - P(in.source(l.halfedge))) * FT(l.t);
  const auto h0 = in.halfedge(l.face), h1 = in.next(h0);
  const FT s = FT(l.barycentric[0]) + FT(l.barycentric[1]) + FT(l.barycentric[2]);
  return P(in.source(h0)) + (P(in.target(h0)) - P(in.source(h0))) * (FT(l.barycentric[1]) / s) +
         (P(in.target(h1)) - P(in.source(h0))) * (FT(l.barycentric[2]) / s);
}

// The exact overlay of the input edges and the intrinsic edges (straight in the plane).
struct Overlay_counts { std::size_t vertices, edges, bounded_faces; };
template <class T>
Overlay_counts arrangement_overlay(const T& tri, const Overlay_mesh& m) {
  using K = CGAL::Epeck;
  using Traits = CGAL::Arr_segment_traits_2<K>;
  CGAL::Arrangement_2<Traits> arr;
  std::vector<Traits::X_monotone_curve_2> segs;
  for (const auto e : edges(m)) {
    const auto& p = m.point(source(e, m)); const auto& q = m.point(target(e, m));
    segs.emplace_back(K::Point_2(p.x(), p.y()), K::Point_2(q.x(), q.y()));
  }
  for (const auto e : tri.edges()) {
    const auto h = tri.halfedge(e);
    segs.emplace_back(planar_position<K>(tri, m, tri.source(h)), planar_position<K>(tri, m, tri.target(h)));
  }
  CGAL::insert(arr, segs.begin(), segs.end());
  return {arr.number_of_vertices(), arr.number_of_edges(), arr.number_of_faces() - 1};
}

} // namespace intrinsic_test

#endif
