// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_TUFTED_COVER_H
#define CGAL_INTRINSIC_TRIANGULATIONS_TUFTED_COVER_H

/// \file Tufted_cover.h
/// The tufted cover of a triangle soup and its Laplacian (Sharp and Crane
/// 2020, "A Laplacian for Nonmanifold Triangle Meshes"): non-manifold edges
/// and vertices are kept, not cut apart.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/build_from_face_graph.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/tufted_gluing.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// Sorts the fins of the input edge (pa, pb) counterclockwise about the
// direction from pa to pb, with the kernel's exact predicates: each fin is
// placed relative to the first one (same direction, the open half-turn after
// it, the opposite direction, the half-turn before it), then by orientation
// within a half-turn; fins in one direction keep the order of their triangles.
template <class Point, class Fins>
void sort_fins_about_edge(const Point& pa, const Point& pb, const std::vector<Point>& points, Fins& fins) {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const K k;
  const auto orientation = k.orientation_3_object();
  const auto coplanar_orientation = k.coplanar_orientation_3_object();
  const auto collinear = k.collinear_3_object();
  for (const auto& f : fins)
    if (collinear(pa, pb, points[f.apex]))
      throw Invalid_geometry("triangle " + std::to_string(f.triangle) +
                             " is degenerate (collinear corners) on an edge of three triangles or more: "
                             "its place around the edge is undefined");
  const Point& reference = points[fins.front().apex];
  const auto quarter = [&](const Point& p) {
    switch (orientation(pa, pb, reference, p)) {
      case CGAL::POSITIVE: return 1;
      case CGAL::NEGATIVE: return 3;
      default: return coplanar_orientation(pa, pb, reference, p) == CGAL::POSITIVE ? 0 : 2;
    }
  };
  using Fin = typename Fins::value_type;
  std::vector<std::pair<int, Fin>> keyed;
  keyed.reserve(fins.size());
  for (const Fin& f : fins) keyed.emplace_back(quarter(points[f.apex]), f);
  std::sort(keyed.begin(), keyed.end(), [&](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first < y.first;
    if (x.first == 1 || x.first == 3) {
      const CGAL::Orientation o = orientation(pa, pb, points[x.second.apex], points[y.second.apex]);
      if (o != CGAL::COPLANAR) return o == CGAL::POSITIVE;
    }
    return x.second.triangle < y.second.triangle;
  });
  for (std::size_t i = 0; i < fins.size(); ++i) fins[i] = keyed[i].second;
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The tufted cover of a triangle soup (Sharp and Crane 2020) as an intrinsic
/// triangulation: each input triangle `t` gives two faces, its front `2t`
/// (the triangle's vertex order) and its back `2t+1` (reversed), and around
/// each input edge the triangles on it are glued in their cyclic order about
/// the edge, the side of each facing the next glued to the side of the next
/// facing back. An edge of one triangle glues its front to its back; an
/// interior manifold edge gives two edges, one of each sheet; an edge of `k`
/// triangles gives `k` edges. The cover is a closed surface (no boundary),
/// whatever the soup: non-manifold edges and vertices, boundaries and
/// non-orientable parts are all covered without cutting. Its vertices are the
/// fans of corners around the input vertices (a vertex whose faces form
/// several fans in the cover becomes several cover vertices), each mapped to
/// its input vertex by `input_vertex()`.
///
/// The cover is built with the input lengths and is not yet Delaunay: call
/// `triangulation().flip_to_Delaunay()` (or `tufted_Laplacian()` with the
/// soup, which does it) before assembling a Laplacian.
///
/// \tparam Traits a model of `IntrinsicTriangulationTraits`.
template <class Traits = Filtered_intrinsic_traits>
class Tufted_cover {
public:
  /// The triangulation of the cover.
  using Triangulation = Intrinsic_triangulation<Traits>;

  /// Builds the tufted cover of the triangles `triangles` (a range of ranges
  /// of three vertex indices into `points`). Named parameter: CGAL's
  /// `point_map`, from the value type of `points` to a CGAL kernel's
  /// `Point_3` (default: the identity). Lengths are computed in the traits'
  /// number type from the coordinates; triangles around an edge of three
  /// or more are ordered with the kernel's exact predicates.
  /// \throws Invalid_connectivity no triangle, an index out of range, a
  ///         triangle repeating a vertex.
  /// \throws Invalid_geometry a zero-length edge, a triangle of collinear
  ///         corners on an edge of three triangles or more, and (with
  ///         `Geometry_check::strict`) a triangle violating the strict
  ///         triangle inequality.
  template <class PointRange, class TriangleRange, class NamedParameters = parameters::Default_named_parameters>
  Tufted_cover(const PointRange& points, const TriangleRange& triangles,
               const NamedParameters& np = parameters::default_values(), Geometry_check check = Geometry_check::strict)
      : Tufted_cover(build(points, triangles, np), check) {}

  /// The intrinsic triangulation of the cover.
  const Triangulation& triangulation() const { return tri_; }
  /// The intrinsic triangulation of the cover, e.g. to flip it to Delaunay or mollify it.
  Triangulation& triangulation() { return tri_; }

  /// The input vertex that cover vertex `v` covers.
  size_type input_vertex(Vertex_index v) const { return gluing_.cover_to_input[v.idx()]; }
  /// `input_vertex()` of every cover vertex, by index.
  const std::vector<size_type>& input_vertices() const { return gluing_.cover_to_input; }
  /// The number of input points (vertices of the soup, used by a triangle or not).
  size_type number_of_input_vertices() const { return input_vertices_; }
  /// The number of input edges (vertex pairs joined by a triangle side).
  size_type number_of_input_edges() const { return static_cast<size_type>(gluing_.input_edges.size()); }
  /// The number of input edges of exactly one triangle.
  size_type number_of_input_boundary_edges() const { return count_edges([](size_type k) { return k == 1; }); }
  /// The number of input edges of three triangles or more.
  size_type number_of_non_manifold_edges() const { return count_edges([](size_type k) { return k >= 3; }); }
  /// The number of input vertices whose link is neither one path nor one
  /// cycle: on an edge of three triangles or more, or where fans of
  /// triangles meet only at the vertex.
  size_type number_of_non_manifold_vertices() const { return gluing_.non_manifold_vertices; }
  /// The input edge (its two vertices, the smaller first) that cover edge `e`
  /// of the unflipped cover covers; meaningless after flips.
  std::array<size_type, 2> input_edge_of_built_edge(Edge_index e) const {
    return gluing_.input_edges[gluing_.edge_input_edge[e.idx()]];
  }

private:
  struct Built {
    internal::Tufted_gluing gluing;
    std::vector<typename Traits::FT> lengths;
    size_type input_vertices;
  };

  Tufted_cover(Built&& b, Geometry_check check)
      : tri_(b.gluing.number_of_cover_vertices, b.gluing.face_vertices, b.gluing.face_edges, std::move(b.lengths),
             check),
        gluing_(std::move(b.gluing)), input_vertices_(b.input_vertices) {}

  template <class PointRange, class TriangleRange, class NamedParameters>
  static Built build(const PointRange& point_range, const TriangleRange& triangles, const NamedParameters& np) {
    using Value = typename std::iterator_traits<decltype(std::begin(point_range))>::value_type;
    using Point_map = typename CGAL::GetPointMap<std::vector<Value>, NamedParameters>::const_type;
    const Point_map pm = CGAL::parameters::choose_parameter<Point_map>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::point_map));
    using Point = typename boost::property_traits<Point_map>::value_type;
    std::vector<Point> points;
    for (const auto& v : point_range) points.push_back(get(pm, v));
    if (points.size() >= null_index) throw Invalid_argument("too many points");
    Built b;
    b.input_vertices = static_cast<size_type>(points.size());
    b.gluing = internal::glue_tufted_cover(b.input_vertices, triangles, [&](size_type a, size_type c, auto& fins) {
      internal::sort_fins_about_edge(points[a], points[c], points, fins);
    });
    using FT = typename Traits::FT;
    std::vector<FT> input_length;
    input_length.reserve(b.gluing.input_edges.size());
    for (const auto& ab : b.gluing.input_edges)
      input_length.push_back(Traits::sqrt(internal::squared_point_distance<FT>(points[ab[0]], points[ab[1]])));
    b.lengths.reserve(b.gluing.edge_input_edge.size());
    for (const size_type ie : b.gluing.edge_input_edge) b.lengths.push_back(input_length[ie]);
    return b;
  }

  template <class Pred>
  size_type count_edges(Pred pred) const {
    return static_cast<size_type>(
        std::count_if(gluing_.input_edge_faces.begin(), gluing_.input_edge_faces.end(), pred));
  }

  Triangulation tri_;
  internal::Tufted_gluing gluing_;
  size_type input_vertices_ = 0;
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The cotan Laplacian `L` and the lumped mass matrix `M` of a tufted cover,
/// over the input vertices.
struct Tufted_Laplacian_matrices {
  Eigen::SparseMatrix<double> L;  ///< symmetric, positive semi-definite, `L * 1 = 0`
  Eigen::SparseMatrix<double> M;  ///< diagonal; its sum is the total area of the soup
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The Laplacian of the tufted cover `cover` as it is (flip it to Delaunay
/// first for non-negative weights), over the input vertices: with `S` the map
/// from the cover vertices to the input vertices (`S(c, input_vertex(c)) = 1`),
/// `L = S^T L_c S / 2` and `M = S^T M_c S / 2` for the cover's `cotan_Laplacian()`
/// `L_c` and `lumped_mass_matrix()` `M_c`. The halves: every triangle is covered
/// twice, so on a manifold mesh without boundary these are the intrinsic
/// Delaunay Laplacian and mass matrix of the mesh, and the mass is the area
/// of the soup. Rows of input vertices in no triangle are empty.
template <class Traits>
Tufted_Laplacian_matrices tufted_Laplacian(const Tufted_cover<Traits>& cover) {
  const Eigen::Index n = cover.number_of_input_vertices();
  const std::vector<size_type>& to_input = cover.input_vertices();
  const auto sum_over_input = [&](const Eigen::SparseMatrix<double>& A) {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(std::size_t(A.nonZeros()));
    for (Eigen::Index col = 0; col < A.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
        trip.emplace_back(to_input[it.row()], to_input[it.col()], it.value() / 2);
    Eigen::SparseMatrix<double> B(n, n);
    B.setFromTriplets(trip.begin(), trip.end());
    return B;
  };
  return {sum_over_input(cotan_Laplacian(cover.triangulation())),
          sum_over_input(lumped_mass_matrix(cover.triangulation()))};
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The tufted Laplacian of a triangle soup (Sharp and Crane 2020): builds the
/// `Tufted_cover` of `points` and `triangles` (named parameter `point_map`, see
/// the constructor), flips it to the intrinsic Delaunay triangulation and
/// returns `tufted_Laplacian(cover)`: every off-diagonal entry of `L` is
/// non-positive, whatever the soup's non-manifold edges and vertices.
/// For degenerate triangles, build the cover with
/// `Geometry_check::allow_degenerate_faces`, `mollify()` its triangulation,
/// flip it and call `tufted_Laplacian(cover)`.
/// \throws the exceptions of the `Tufted_cover` constructor and of `flip_to_Delaunay()`.
template <class Traits = Filtered_intrinsic_traits, class PointRange, class TriangleRange,
          class NamedParameters = parameters::Default_named_parameters>
Tufted_Laplacian_matrices tufted_Laplacian(const PointRange& points, const TriangleRange& triangles,
                                           const NamedParameters& np = parameters::default_values()) {
  Tufted_cover<Traits> cover(points, triangles, np);
  cover.triangulation().flip_to_Delaunay();
  return tufted_Laplacian(cover);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_TUFTED_COVER_H
