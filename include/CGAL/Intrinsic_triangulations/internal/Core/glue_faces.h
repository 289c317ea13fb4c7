// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_GLUE_FACES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_GLUE_FACES_H

// The gluing of the constructor from faces given by vertex indices and side
// lengths: faces sharing a vertex pair share an edge.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class FT>
struct Glued_faces {
  size_type number_of_vertices = 0;
  std::vector<std::array<size_type, 3>> face_vertices, face_edges;
  std::vector<FT> lengths;  // per edge
};

// Numbers the edges in the order of their first side; `to_FT` converts a side length.
// \throws Invalid_connectivity, Invalid_geometry (see the constructor).
template <class FT, class Index, class Length, class ToFT>
Glued_faces<FT> glue_faces_at_vertex_pairs(const std::vector<std::array<Index, 3>>& faces,
                                           const std::vector<std::array<Length, 3>>& side_lengths,
                                           const ToFT& to_FT) {
  if (faces.size() != side_lengths.size()) throw Invalid_argument("face list and side-length list differ in size");
  std::map<std::pair<std::size_t, std::size_t>, size_type> edge_of;
  Glued_faces<FT> g;
  g.face_vertices.resize(faces.size());
  g.face_edges.resize(faces.size());
  std::size_t nv = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto sa = static_cast<long long>(faces[f][k]);
      if (sa < 0 || static_cast<unsigned long long>(sa) >= null_index)
        throw Invalid_connectivity("face " + std::to_string(f) + " has a negative or too large vertex index");
      nv = (std::max)(nv, std::size_t(sa) + 1);
    }
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = std::size_t(faces[f][k]), b = std::size_t(faces[f][(k + 1) % 3]);
      if (a == b) throw Invalid_connectivity("face " + std::to_string(f) + " repeats a vertex");
      const auto key = std::minmax(a, b);
      const FT l = to_FT(side_lengths[f][k]);
      auto [it, inserted] = edge_of.emplace(key, static_cast<size_type>(g.lengths.size()));
      if (inserted) {
        g.lengths.push_back(l);
      } else if (!(g.lengths[it->second] == l)) {
        // NaN equals nothing, itself included: name it rather than call the sides different.
        if (!(l == l) || !(g.lengths[it->second] == g.lengths[it->second]))
          throw Invalid_geometry("edge (" + std::to_string(a) + ", " + std::to_string(b) + ") has a NaN length");
        throw Invalid_geometry("the two sides of edge (" + std::to_string(a) + ", " + std::to_string(b) +
                               ") have different lengths");
      }
      g.face_vertices[f][k] = static_cast<size_type>(a);
      g.face_edges[f][k] = it->second;
    }
  }
  g.number_of_vertices = static_cast<size_type>(nv);
  return g;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
