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
#include <optional>
#include <string>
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
    const std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>& vds, Mesh& g,
    const Soup_corners* checked = nullptr) {
  using GT = boost::graph_traits<Mesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;

  // the corners of a soup that passed is_oriented_manifold_soup() (with their twins), or made here
  std::optional<Soup_corners> own;
  if (checked == nullptr) {
    own.emplace(soup.polygons);
    own->find_twins();
  }
  const Soup_corners& corners = checked != nullptr ? *checked : *own;
  // per corner, the halfedge of its side; an edge is made at the first of its two sides in soup order
  std::vector<halfedge_descriptor> side_halfedge(corners.size(), GT::null_halfedge());
  struct Made_edge {
    halfedge_descriptor h;  // in the direction of its first face
    std::size_t corner;     // the corner of that face at its source
  };
  std::vector<Made_edge> made;
  made.reserve(corners.size() / 2 + 1);
  std::vector<face_descriptor> faces_out;
  faces_out.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::size_t n = soup.polygons[f].size();
    for (std::size_t c = corners.first[f]; c < corners.first[f + 1]; ++c) {
      const std::size_t a = corners.vertex[c], b = corners.vertex[corners.next[c]];
      const std::size_t twin = corners.twin[c];
      if (checked == nullptr && corners.side(a, b) != c)  // a side a -> b met twice
        fail<Invalid_connectivity>(path, "face " + std::to_string(soup.polygon_origin[f]) +
                                             " could not be added to the mesh (non-manifold or "
                                             "inconsistently oriented edge)");
      if (twin != Soup_corners::none && side_halfedge[twin] != GT::null_halfedge()) {
        side_halfedge[c] = opposite(side_halfedge[twin], g);
      } else {
        const halfedge_descriptor h = halfedge(add_edge(g), g);
        set_target(h, vds[b], g);
        set_target(opposite(h, g), vds[a], g);
        made.push_back({h, c});
        side_halfedge[c] = h;
      }
    }
    const face_descriptor fd = add_face(g);
    const std::size_t c0 = corners.first[f];
    for (std::size_t t = 0; t < n; ++t) {
      const halfedge_descriptor h = side_halfedge[c0 + t];
      set_face(h, fd, g);
      set_next(h, side_halfedge[c0 + (t + 1) % n], g);
      set_halfedge(target(h, g), h, g);
    }
    set_halfedge(fd, side_halfedge[c0 + n - 1], g);
    faces_out.push_back(fd);
  }
  // border: each border halfedge continues with the border halfedge leaving its target
  std::vector<halfedge_descriptor> border_out(soup.points.size(), GT::null_halfedge());
  std::vector<std::pair<halfedge_descriptor, std::size_t>> border;  // (halfedge, its target point)
  for (const Made_edge& e : made) {
    if (corners.twin[e.corner] != Soup_corners::none) continue;  // a face on both sides
    const std::size_t source = corners.vertex[e.corner], target = corners.vertex[corners.next[e.corner]];
    const halfedge_descriptor h = opposite(e.h, g);
    set_face(h, GT::null_face(), g);
    if (border_out[target] != GT::null_halfedge())
      fail<Invalid_connectivity>(path, "the faces around a vertex do not form one fan (non-manifold vertex)");
    border_out[target] = h;
    border.emplace_back(h, source);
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
