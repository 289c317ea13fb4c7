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

#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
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
        fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " references vertex " +
                                             std::to_string(id) + ", but the file has " +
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

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_H
