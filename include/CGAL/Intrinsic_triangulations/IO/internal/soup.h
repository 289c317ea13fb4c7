// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_H

// The polygon soup handed from step to step of `read_surface_mesh()`, with the
// file origin of every point and polygon. Every step keeps these origins up to
// date, which is what makes `Read_report::vertex_to_file_vertex` and
// `Read_report::face_to_file_face` exact after repair and triangulation.

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

using Soup_kernel = CGAL::Epick;
using Soup_point = Soup_kernel::Point_3;
using Soup_polygon = std::vector<std::size_t>;

struct Soup {
  std::vector<Soup_point> points;
  std::vector<Soup_polygon> polygons;
  std::vector<std::size_t> point_origin;    // file vertex of each point
  std::vector<std::size_t> polygon_origin;  // file face of each polygon
};

// ---------------------------------------------------------------------------
// Soup validation
// The invariants every later step relies on (at least one face, indices in
// range, at least 3 vertices per face, finite points), checked on what CGAL's
// reader returned, whatever the format.
inline void validate_soup(const std::string& path, const Soup& soup) {
  if (soup.points.empty()) fail<Input_error>(path, "the file contains no vertex");
  if (soup.polygons.empty()) fail<Input_error>(path, "the file contains no face (point cloud?)");
  const std::size_t n = soup.points.size();
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Soup_polygon& poly = soup.polygons[f];
    if (poly.size() < 3)
      fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " has " + std::to_string(poly.size()) +
                                           " vertices; at least 3 are required");
    for (std::size_t id : poly)
      if (id >= n)
        // a negative index of the file arrives here wrapped around: print it as written
        fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " references vertex " +
                                             (id > std::size_t(-1) / 2 ? std::to_string(static_cast<long long>(id))
                                                                        : std::to_string(id)) +
                                             ", but the file has " +
                                             std::to_string(n) + " vertices (valid indices 0.." +
                                             std::to_string(n - 1) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Soup_point& q = soup.points[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
      fail<Invalid_geometry>(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
}

// Hash of a vertex pair (callers store edges as (min, max)), for edge sets and maps.
struct Pair_hash {
  std::size_t operator()(const std::pair<std::size_t, std::size_t>& e) const {
    return std::hash<std::size_t>()(e.first * 0x9E3779B97F4A7C15ull ^ (e.second + 0x632BE59BD9B4E019ull));
  }
};

// The corners of a soup's polygons grouped by vertex (compressed rows): corner
// `c` of polygon `f` at position `t` is `first[f] + t`, at vertex `vertex[c]`,
// with the side from it to the polygon's next corner `next[c]`. The sides
// leaving each vertex are sorted by their other end, so that the side a -> b is
// found by a binary search among a's: linear time and memory in the soup,
// without the node allocations and cache misses of a hash map of edges.
struct Soup_corners {
  static constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> first;   // first corner of each polygon, and the total
  std::vector<std::size_t> vertex;  // vertex of each corner
  std::vector<std::size_t> next;    // the next corner of the same polygon
  std::vector<std::size_t> row;     // row[v] .. row[v + 1]: the sides leaving v
  std::vector<std::pair<std::size_t, std::size_t>> leaving;  // (other end, corner), sorted per row
  std::vector<std::size_t> twin;    // after find_twins(): the corner of the opposite side, or `none`

  explicit Soup_corners(const std::vector<Soup_polygon>& polygons) {
    first.assign(polygons.size() + 1, 0);
    std::size_t max_id = 0;
    for (std::size_t f = 0; f < polygons.size(); ++f) {
      first[f + 1] = first[f] + polygons[f].size();
      for (std::size_t id : polygons[f]) max_id = std::max(max_id, id);
    }
    const std::size_t corners = first.back();
    vertex.resize(corners);
    next.resize(corners);
    row.assign(corners == 0 ? 1 : max_id + 2, 0);
    for (std::size_t f = 0; f < polygons.size(); ++f) {
      const std::size_t c0 = first[f], n = polygons[f].size();
      for (std::size_t t = 0; t < n; ++t) {
        vertex[c0 + t] = polygons[f][t];
        next[c0 + t] = t + 1 == n ? c0 : c0 + t + 1;
        ++row[polygons[f][t] + 1];
      }
    }
    for (std::size_t v = 1; v < row.size(); ++v) row[v] += row[v - 1];
    leaving.resize(corners);
    std::vector<std::size_t> fill(row.begin(), row.end() - 1);
    for (std::size_t c = 0; c < corners; ++c) leaving[fill[vertex[c]]++] = {vertex[next[c]], c};
    for (std::size_t v = 0; v + 1 < row.size(); ++v)
      if (row[v + 1] - row[v] > 1) std::sort(leaving.begin() + row[v], leaving.begin() + row[v + 1]);
  }
  std::size_t size() const { return vertex.size(); }
  // the corner at a of a side a -> b (the first in soup order if several), or `none`
  std::size_t side(std::size_t a, std::size_t b) const {
    if (a + 1 >= row.size()) return none;
    const auto lo = leaving.begin() + row[a], hi = leaving.begin() + row[a + 1];
    const auto it = std::lower_bound(lo, hi, std::make_pair(b, std::size_t(0)));
    return it != hi && it->first == b ? it->second : none;
  }
  // whether some side a -> b appears twice
  bool has_repeated_side() const {
    for (std::size_t k = 0; k + 1 < leaving.size(); ++k)
      if (leaving[k].first == leaving[k + 1].first && vertex[leaving[k].second] == vertex[leaving[k + 1].second])
        return true;
    return false;
  }
  void find_twins() {
    twin.resize(size());
    for (std::size_t c = 0; c < size(); ++c) twin[c] = side(vertex[next[c]], vertex[c]);
  }
};

// Whether the polygons form an oriented manifold polygon mesh: the test of
// `CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()` (at least
// 3 distinct vertices per polygon, no oriented edge twice, at most two
// polygons on an edge, the polygons around each vertex one fan), in linear
// time: CGAL's keeps the edges leaving a vertex in a sorted vector, whose
// insertions are quadratic in the valence of a vertex. Here the corners at
// each vertex are joined across the edges they share (union-find), and each
// vertex must have its corners in one class. `corners` are those of
// `polygons`; their twins are found on the way (unless the test fails early).
inline bool is_oriented_manifold_soup(const std::vector<Soup_polygon>& polygons, Soup_corners& corners) {
  std::vector<std::size_t> sorted;
  for (const Soup_polygon& poly : polygons) {
    if (poly.size() < 3) return false;
    sorted.assign(poly.begin(), poly.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
  }
  const std::size_t n = corners.size();
  if (n == 0) return true;
  if (corners.has_repeated_side()) return false;
  corners.find_twins();
  std::vector<std::size_t> parent(n);
  for (std::size_t c = 0; c < n; ++c) parent[c] = c;
  const auto find = [&](std::size_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  const auto unite = [&](std::size_t a, std::size_t b) { parent[find(a)] = find(b); };
  for (std::size_t c = 0; c < n; ++c) {
    // the twin runs b -> a: its corner at b, and the next one, at a
    const std::size_t at_b = corners.twin[c];
    if (at_b == Soup_corners::none) continue;
    unite(c, corners.next[at_b]);
    unite(corners.next[c], at_b);
  }
  std::vector<std::size_t> class_of_vertex(corners.row.size(), n);
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t& k = class_of_vertex[corners.vertex[c]];
    const std::size_t r = find(c);
    if (k == n) k = r;
    else if (k != r) return false;
  }
  return true;
}

inline bool is_oriented_manifold_soup(const std::vector<Soup_polygon>& polygons) {
  Soup_corners corners(polygons);
  return is_oriented_manifold_soup(polygons, corners);
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_H
