// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_PROLONGATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_PROLONGATION_H

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>

#include <Eigen/Sparse>

#include <vector>

/// \file Simplification/Prolongation.h
/// The prolongation matrix from a coarse (simplified) triangulation to the
/// vertices of the input it was built from, through `Tracked_points`.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// How the columns of `prolongation_matrix()` are numbered.
enum class Prolongation_columns {
  /// Column `k` is the `k`-th live vertex in index order: the numbering of
  /// `write_itri()`.
  live_vertices,
  /// Column `i` is vertex index `i` (`complex().vertex_capacity()` columns,
  /// those of removed vertices empty): the numbering of `cotan_Laplacian()`.
  vertex_indices
};

namespace internal {

// The column of each vertex index in a prolongation matrix numbered by
// `columns` (-1 for removed vertices); `ncols` receives the number of columns.
// Shared by prolongation_matrix() and tangent_prolongation_matrix(), whose
// columns must agree.
template <class Tri>
std::vector<Eigen::Index> prolongation_column_of_vertex(const Tri& t, Prolongation_columns columns,
                                                        Eigen::Index& ncols) {
  const size_type cap = t.complex().vertex_capacity();
  std::vector<Eigen::Index> col(cap, -1);
  ncols = 0;
  if (columns == Prolongation_columns::live_vertices) {
    for (const Vertex_index v : t.vertices()) col[v.idx()] = ncols++;
  } else {
    for (size_type i = 0; i < cap; ++i) col[i] = Eigen::Index(i);
    ncols = Eigen::Index(cap);
  }
  return col;
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// The prolongation `P` (input vertices x coarse vertices): row `i` holds the
/// barycentric coordinates of input vertex `i` in the face of `t` that now
/// contains it (or a single 1 if the vertex is still a vertex of `t`), so
/// `P * u` interpolates linearly a function `u` given at the coarse vertices.
/// Rows are nonnegative and sum to 1.
template <class Traits>
Eigen::SparseMatrix<double> prolongation_matrix(const Intrinsic_triangulation<Traits, Tracked_points>& t,
                                                Prolongation_columns columns = Prolongation_columns::live_vertices) {
  const Tracked_points& tp = t.correspondence();
  Eigen::Index ncols = 0;
  const std::vector<Eigen::Index> col = internal::prolongation_column_of_vertex(t, columns, ncols);
  const Eigen::Index rows = Eigen::Index(tp.number_of_input_vertices());
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(3 * std::size_t(rows));
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Surface_location l = tp.location(std::size_t(i));
    if (l.vertex.is_valid()) {
      trip.emplace_back(i, col[l.vertex.idx()], 1.0);
      continue;
    }
    const Halfedge_index h = t.halfedge(l.face);
    const Vertex_index c[3] = {t.source(h), t.target(h), t.target(t.next(h))};
    for (int k = 0; k < 3; ++k)
      if (l.bary[k] > 0) trip.emplace_back(i, col[c[k].idx()], l.bary[k]);
  }
  Eigen::SparseMatrix<double> P(rows, ncols);
  P.setFromTriplets(trip.begin(), trip.end());
  return P;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
