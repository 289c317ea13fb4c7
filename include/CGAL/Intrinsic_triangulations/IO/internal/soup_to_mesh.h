// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_TO_MESH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_TO_MESH_H

// The halfedge structure of an oriented manifold soup, written directly into
// a MutableFaceGraph in time linear in its size. `CGAL::Euler::add_face` looks
// up each side of a new face around its vertices, which is quadratic in the
// valence of a vertex. The result is the one a loop of `add_face` in soup
// order gives: the same vertices, faces and edges in the same order (edge k is
// the k-th distinct side met, its `halfedge(e)` in the direction of the first
// face using it), the same `next`, `halfedge(f)` (the side ending at the first
// corner) and, at border vertices, the incoming border halfedge.

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>

#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

// Precondition: every polygon has distinct vertices in range, and the soup is
// an oriented manifold polygon mesh (`is_polygon_soup_a_polygon_mesh`); a
// violation found on the way is reported, not assumed away. `vds[i]` is the
// vertex of soup point i; the faces are returned in soup order.
template <class Mesh>
std::vector<typename boost::graph_traits<Mesh>::face_descriptor> add_soup_faces(
    const std::string& path, const Soup& soup,
    const std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>& vds, Mesh& g) {
  using GT = boost::graph_traits<Mesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Key = std::pair<std::size_t, std::size_t>;

  std::size_t sides = 0;
  for (const Soup_polygon& poly : soup.polygons) sides += poly.size();
  // per edge: the halfedge in the direction of its first face, and whether each side has a face
  std::unordered_map<Key, std::size_t, Pair_hash> edge_of;
  edge_of.reserve(sides);
  std::vector<halfedge_descriptor> first;
  std::vector<Key> ends;  // (source, target) soup points of `first`
  std::vector<char> has_face[2];
  first.reserve(sides);
  ends.reserve(sides);
  std::vector<face_descriptor> faces_out;
  faces_out.reserve(soup.polygons.size());
  std::vector<halfedge_descriptor> hs;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Soup_polygon& poly = soup.polygons[f];
    const std::size_t n = poly.size();
    hs.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t a = poly[t], c = poly[(t + 1) % n];
      const Key key = a < c ? Key(a, c) : Key(c, a);
      const auto ins = edge_of.emplace(key, first.size());
      if (ins.second) {
        const halfedge_descriptor h = halfedge(add_edge(g), g);
        set_target(h, vds[c], g);
        set_target(opposite(h, g), vds[a], g);
        first.push_back(h);
        ends.emplace_back(a, c);
        has_face[0].push_back(1);
        has_face[1].push_back(0);
        hs[t] = h;
      } else {
        const std::size_t e = ins.first->second;
        if (has_face[1][e] || ends[e].second != a)
          fail<Invalid_connectivity>(path, "face " + std::to_string(soup.polygon_origin[f]) +
                                               " could not be added to the mesh (non-manifold or "
                                               "inconsistently oriented edge)");
        has_face[1][e] = 1;
        hs[t] = opposite(first[e], g);
      }
    }
    const face_descriptor fd = add_face(g);
    for (std::size_t t = 0; t < n; ++t) {
      set_face(hs[t], fd, g);
      set_next(hs[t], hs[(t + 1) % n], g);
      set_halfedge(target(hs[t], g), hs[t], g);
    }
    set_halfedge(fd, hs[n - 1], g);
    faces_out.push_back(fd);
  }
  // border: each border halfedge continues with the border halfedge leaving its target
  std::vector<halfedge_descriptor> border_out(soup.points.size(), GT::null_halfedge());
  std::vector<std::pair<halfedge_descriptor, std::size_t>> border;  // (halfedge, its target point)
  for (std::size_t e = 0; e < first.size(); ++e)
    for (int side = 0; side < 2; ++side) {
      if (has_face[side][e]) continue;
      const halfedge_descriptor h = side == 0 ? first[e] : opposite(first[e], g);
      const std::size_t from = side == 0 ? ends[e].first : ends[e].second;
      set_face(h, GT::null_face(), g);
      if (border_out[from] != GT::null_halfedge())
        fail<Invalid_connectivity>(path, "the faces around a vertex do not form one fan (non-manifold vertex)");
      border_out[from] = h;
      border.emplace_back(h, side == 0 ? ends[e].second : ends[e].first);
    }
  for (const auto& hb : border) {
    set_next(hb.first, border_out[hb.second], g);
    set_halfedge(target(hb.first, g), hb.first, g);
  }
  return faces_out;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_TO_MESH_H
