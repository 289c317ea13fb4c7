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

// Whether the polygons form an oriented manifold polygon mesh: the test of
// `CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()` (at least
// 3 distinct vertices per polygon, no oriented edge twice, at most two
// polygons on an edge, the polygons around each vertex one fan), in linear
// expected time: CGAL's keeps the edges leaving a vertex in a sorted vector,
// whose insertions are quadratic in the valence of a vertex. Here the corners
// at each vertex are joined across the edges they share (union-find), and each
// vertex must have its corners in one class.
inline bool is_oriented_manifold_soup(const std::vector<Soup_polygon>& polygons) {
  std::vector<std::size_t> first(polygons.size() + 1, 0);  // first corner of each polygon
  std::size_t max_id = 0;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3) return false;
    first[f + 1] = first[f] + polygons[f].size();
    for (std::size_t id : polygons[f]) max_id = std::max(max_id, id);
  }
  const std::size_t corners = first.back();
  if (corners == 0) return true;
  std::vector<std::size_t> vertex_of(corners);
  std::unordered_map<std::pair<std::size_t, std::size_t>, std::size_t, Pair_hash> corner_of_edge;  // (a, b) -> corner at a
  corner_of_edge.reserve(corners);
  std::vector<std::size_t> sorted;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const Soup_polygon& poly = polygons[f];
    sorted.assign(poly.begin(), poly.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
    for (std::size_t t = 0; t < poly.size(); ++t) {
      vertex_of[first[f] + t] = poly[t];
      if (!corner_of_edge.emplace(std::make_pair(poly[t], poly[(t + 1) % poly.size()]), first[f] + t).second)
        return false;
    }
  }
  std::vector<std::size_t> parent(corners);
  for (std::size_t c = 0; c < corners; ++c) parent[c] = c;
  const auto find = [&](std::size_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  const auto unite = [&](std::size_t a, std::size_t b) { parent[find(a)] = find(b); };
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const Soup_polygon& poly = polygons[f];
    const std::size_t n = poly.size();
    for (std::size_t t = 0; t < n; ++t) {
      const auto twin = corner_of_edge.find(std::make_pair(poly[(t + 1) % n], poly[t]));
      if (twin == corner_of_edge.end()) continue;
      // the twin runs b -> a in polygon g: its corner at b, and the next one, at a
      const std::size_t at_b = twin->second;
      std::size_t g = static_cast<std::size_t>(std::upper_bound(first.begin(), first.end(), at_b) - first.begin()) - 1;
      const std::size_t at_a = (at_b + 1 == first[g + 1]) ? first[g] : at_b + 1;
      unite(first[f] + t, at_a);
      unite(first[f] + (t + 1) % n, at_b);
    }
  }
  std::vector<std::size_t> class_of_vertex(max_id + 1, corners);
  for (std::size_t c = 0; c < corners; ++c) {
    std::size_t& k = class_of_vertex[vertex_of[c]];
    const std::size_t r = find(c);
    if (k == corners) k = r;
    else if (k != r) return false;
  }
  return true;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_H
