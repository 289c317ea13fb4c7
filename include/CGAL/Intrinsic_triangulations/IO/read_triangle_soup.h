// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_TRIANGLE_SOUP_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_TRIANGLE_SOUP_H

/// \file read_triangle_soup.h
/// Reading an OFF / OBJ / PLY / STL file as a triangle soup that keeps its
/// non-manifold edges and vertices (the input of `Tufted_cover`).

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <CGAL/Kernel_traits.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {

/// \ingroup PkgIntrinsicTriangulationsIO
///
/// Reads an OFF, OBJ, PLY or STL file as `read_surface_mesh()` does, but
/// without making it a manifold: duplicate points are merged, polygons with
/// fewer than three distinct vertices and duplicate polygons are removed,
/// pinched polygons split, points in no face dropped and polygons
/// triangulated, and nothing else: edges of three faces or more, vertices
/// where fans of faces meet and inconsistent orientations are kept as in the
/// file. `points` and `triangles` are cleared first; `triangles[t]` indexes
/// `points`. The report's `vertex_to_file_vertex` and `face_to_file_face` map
/// them to the file; `repaired` says whether a point or polygon was merged,
/// removed or split, and its orientation counts stay zero.
///
/// \tparam Point a CGAL kernel's `Point_3`.
/// \throws the exceptions of `read_surface_mesh()` for reading the file and
///         for the soup (no face, an index out of range, a non-finite coordinate).
template <class Point>
Read_report read_triangle_soup(const std::string& path, std::vector<Point>& points,
                               std::vector<std::array<std::size_t, 3>>& triangles) {
  Read_report rep;
  rep.path = path;
  internal::Soup soup;
  internal::read_soup(path, soup, rep);
  internal::validate_soup(path, soup);
  const internal::Repair_counts c = internal::repair_soup(path, soup, true, /*orient=*/false);
  internal::record(c, rep);
  rep.repaired = c.merged_duplicate_points + c.simplified_polygons + c.split_pinched_polygons +
                     c.removed_degenerate_polygons + c.removed_duplicate_polygons > 0;
  rep.removed_isolated_vertices = internal::remove_isolated_points(soup);
  internal::record(internal::triangulate_soup(path, soup), rep);

  internal::Point_converter<Point> convert;
  points.clear();
  points.reserve(soup.points.size());
  for (const internal::Soup_point& p : soup.points) points.push_back(convert(p));
  rep.vertex_to_file_vertex = soup.point_origin;
  rep.face_to_file_face = soup.polygon_origin;
  triangles.clear();
  triangles.reserve(soup.polygons.size());
  const auto collinear = typename CGAL::Kernel_traits<Point>::Kernel().collinear_3_object();
  for (const internal::Soup_polygon& poly : soup.polygons) {
    if (poly.size() != 3) internal::fail<Invalid_connectivity>(path, "a face was not triangulated");
    triangles.push_back({poly[0], poly[1], poly[2]});
    if (collinear(points[poly[0]], points[poly[1]], points[poly[2]])) ++rep.degenerate_triangles;
  }
  return rep;
}

}  // namespace IO

using IO::read_triangle_soup;

}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_TRIANGLE_SOUP_H
