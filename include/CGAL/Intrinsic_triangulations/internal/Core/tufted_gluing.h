// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_TUFTED_GLUING_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_TUFTED_GLUING_H

// The connectivity of the tufted cover of a triangle soup (Sharp & Crane
// 2020): every triangle gives two faces, its front (the triangle's vertex
// order) and its back (reversed); around each input edge the triangles on it
// are taken in their cyclic order about the edge, and the side of each that
// faces the next one is glued to the side of the next one that faces back.
// The geometry (that cyclic order) comes from the caller; here only indices.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// A triangle on an input edge (a, b), a < b: the triangle, its side there,
// its third vertex and whether it runs from a to b on that side.
struct Tufted_fin {
  size_type triangle;
  int side;
  size_type apex;
  bool runs_a_to_b;
};

struct Tufted_gluing {
  size_type number_of_cover_vertices = 0;
  std::vector<std::array<size_type, 3>> face_vertices;  // cover vertices; face 2t: front of t, 2t+1: back
  std::vector<std::array<size_type, 3>> face_edges;
  std::vector<size_type> edge_input_edge;   // per cover edge, the input edge it covers
  std::vector<size_type> cover_to_input;    // per cover vertex
  std::vector<std::array<size_type, 2>> input_edges;  // (a, b), a < b
  std::vector<size_type> input_edge_faces;  // triangles on each input edge
  size_type non_manifold_vertices = 0;      // input vertices whose link is not one path or one cycle
};

// The vertex of corner k of the cover face `face` of triangle `t`
// (front: the triangle's order; back: the order 0, 2, 1).
inline int tufted_corner(bool back, int k) { return back ? (3 - k) % 3 : k; }

class Tufted_union_find {
public:
  explicit Tufted_union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t c) {
    while (parent_[c] != c) c = parent_[c] = parent_[parent_[c]];
    return c;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

private:
  std::vector<std::size_t> parent_;
};

// Glues the cover. `triangles[t]` are input vertex indices (checked: in range
// [0, number_of_vertices), pairwise distinct); `order_fins(a, b, fins)` sorts
// the fins of an input edge with at least three triangles counterclockwise
// about the direction from a to b (seen from b). Input vertices in no
// triangle get no cover vertex.
// \throws Invalid_connectivity for a bad index or a repeated vertex.
template <class Triangles, class OrderFins>
Tufted_gluing glue_tufted_cover(size_type number_of_vertices, const Triangles& triangles, OrderFins&& order_fins) {
  Tufted_gluing g;
  const std::size_t nt = triangles.size();
  if (nt == 0) throw Invalid_connectivity("the triangle soup has no triangle");
  if (2 * nt >= null_index / 3) throw Invalid_argument("too many triangles");
  std::vector<std::array<size_type, 3>> tri(nt);
  std::vector<std::tuple<size_type, size_type, size_type, int>> sides;  // (a, b, triangle, side), a < b
  sides.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    std::size_t k = 0;
    for (const auto& v : triangles[t]) {
      if (k == 3) throw Invalid_connectivity("triangle " + std::to_string(t) + " has more than three vertices");
      const auto i = static_cast<long long>(v);
      if (i < 0 || static_cast<unsigned long long>(i) >= number_of_vertices)
        throw Invalid_connectivity("triangle " + std::to_string(t) + " has a vertex index out of range");
      tri[t][k++] = static_cast<size_type>(i);
    }
    if (k != 3) throw Invalid_connectivity("triangle " + std::to_string(t) + " has fewer than three vertices");
    const auto& x = tri[t];
    if (x[0] == x[1] || x[1] == x[2] || x[2] == x[0])
      throw Invalid_connectivity("triangle " + std::to_string(t) + " repeats a vertex");
    for (int s = 0; s < 3; ++s)
      sides.emplace_back((std::min)(x[s], x[(s + 1) % 3]), (std::max)(x[s], x[(s + 1) % 3]), size_type(t), s);
  }
  std::sort(sides.begin(), sides.end());

  g.face_vertices.resize(2 * nt);
  g.face_edges.resize(2 * nt);
  // Corners 3f + k of the cover faces, joined across the cover edges: the
  // classes are the cover vertices. Input corners 3t + k, joined across
  // input edges of two triangles: the fans of the input vertices.
  Tufted_union_find cover_corners(6 * nt), input_corners(3 * nt);
  std::vector<unsigned char> on_non_manifold_edge(number_of_vertices, 0);
  std::vector<Tufted_fin> fins;
  for (std::size_t i = 0; i < sides.size();) {
    const size_type a = std::get<0>(sides[i]), b = std::get<1>(sides[i]);
    fins.clear();
    for (; i < sides.size() && std::get<0>(sides[i]) == a && std::get<1>(sides[i]) == b; ++i) {
      const size_type t = std::get<2>(sides[i]);
      const int s = std::get<3>(sides[i]);
      fins.push_back({t, s, tri[t][(s + 2) % 3], tri[t][s] == a});
    }
    const size_type input_edge = static_cast<size_type>(g.input_edges.size());
    g.input_edges.push_back({a, b});
    g.input_edge_faces.push_back(static_cast<size_type>(fins.size()));
    if (fins.size() >= 3) {
      order_fins(a, b, fins);
      on_non_manifold_edge[a] = on_non_manifold_edge[b] = 1;
    }
    if (fins.size() == 2) {
      // The input corners at a (and at b) of the two triangles are in one fan.
      const auto corner_at = [&](const Tufted_fin& f, size_type v) {
        return 3 * std::size_t(f.triangle) + std::size_t(tri[f.triangle][f.side] == v ? f.side : (f.side + 1) % 3);
      };
      input_corners.unite(corner_at(fins[0], a), corner_at(fins[1], a));
      input_corners.unite(corner_at(fins[0], b), corner_at(fins[1], b));
    }
    // Fin j faces fin j+1 with its side running a -> b: the front if the
    // triangle runs a -> b, else the back; fin j+1 faces back with its side
    // running b -> a.
    for (std::size_t j = 0; j < fins.size(); ++j) {
      const Tufted_fin& f = fins[j];
      const Tufted_fin& h = fins[(j + 1) % fins.size()];
      const bool f_back = !f.runs_a_to_b, h_back = h.runs_a_to_b;
      const std::size_t F = 2 * std::size_t(f.triangle) + f_back, H = 2 * std::size_t(h.triangle) + h_back;
      // The side of a back face joining the triangle's corners s and s+1 is its side (2 - s) (order 0, 2, 1).
      const int kf = f_back ? (2 - f.side + 3) % 3 : f.side, kh = h_back ? (2 - h.side + 3) % 3 : h.side;
      const size_type e = static_cast<size_type>(g.edge_input_edge.size());
      g.edge_input_edge.push_back(input_edge);
      g.face_edges[F][kf] = e;
      g.face_edges[H][kh] = e;
      // F's side kf runs a -> b, H's side kh runs b -> a.
      cover_corners.unite(3 * F + kf, 3 * H + (kh + 1) % 3);
      cover_corners.unite(3 * F + (kf + 1) % 3, 3 * H + kh);
    }
  }
  if (g.edge_input_edge.size() >= null_index / 2) throw Invalid_argument("too many edges");

  std::vector<size_type> id(6 * nt, null_index);
  for (std::size_t f = 0; f < 2 * nt; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::size_t r = cover_corners.find(3 * f + k);
      if (id[r] == null_index) {
        id[r] = g.number_of_cover_vertices++;
        g.cover_to_input.push_back(tri[f / 2][tufted_corner(f % 2 == 1, k)]);
      }
      g.face_vertices[f][k] = id[r];
    }

  // An input vertex is manifold iff it is on no edge of three triangles or
  // more and its corners form one fan.
  std::vector<std::size_t> fan(number_of_vertices, null_index);
  std::vector<unsigned char> several(number_of_vertices, 0);
  for (std::size_t c = 0; c < 3 * nt; ++c) {
    const size_type v = tri[c / 3][c % 3];
    const std::size_t r = input_corners.find(c);
    if (fan[v] == null_index) fan[v] = r;
    else if (fan[v] != r) several[v] = 1;
  }
  for (size_type v = 0; v < number_of_vertices; ++v)
    if (several[v] || on_non_manifold_edge[v]) ++g.non_manifold_vertices;
  return g;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
