// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_LAPLACIAN_H
#define CGAL_INTRINSIC_TRIANGULATIONS_LAPLACIAN_H

/// \file Laplacian.h
/// The intrinsic cotan Laplacian and mass matrices, as Eigen sparse matrices.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <Eigen/Sparse>

#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The cotan Laplacian of `t` as a symmetric positive semi-definite matrix
/// `L` (the weak form: `L(i,j) = -w_ij` summed over the edges joining `i`
/// and `j`, `L(i,i) = sum of w_ij`, with `w_ij = (cot a + cot b) / 2`), so
/// that `u^T L u` is the Dirichlet energy. Rows and columns are indexed by
/// vertex index (size `complex().vertex_capacity()`; rows of removed vertices
/// are empty). On an intrinsic Delaunay triangulation every `w_ij >= 0`.
template <class T, class C>
Eigen::SparseMatrix<double> cotan_Laplacian(const Intrinsic_triangulation<T, C>& t) {
  const Eigen::Index n = t.complex().vertex_capacity();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(4 * std::size_t(t.number_of_edges()));
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const Eigen::Index i = t.source(h).idx(), j = t.target(h).idx();
    if (i == j) continue;  // a loop contributes nothing to the Dirichlet energy
    const double w = T::to_double(t.cotan_weight(e));
    trip.emplace_back(i, j, -w);
    trip.emplace_back(j, i, -w);
    trip.emplace_back(i, i, w);
    trip.emplace_back(j, j, w);
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The lumped (diagonal) mass matrix: one third of the area of the faces
/// around each vertex (counted once per corner).
template <class T, class C>
Eigen::SparseMatrix<double> lumped_mass_matrix(const Intrinsic_triangulation<T, C>& t) {
  const Eigen::Index n = t.complex().vertex_capacity();
  std::vector<double> m(n, 0.0);
  for (const Face_index f : t.faces()) {
    const double a = T::to_double(t.face_area(f)) / 3.0;
    const Halfedge_index h = t.halfedge(f);
    for (const Halfedge_index g : {h, t.next(h), t.prev(h)}) m[t.target(g).idx()] += a;
  }
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (m[i] != 0.0) trip.emplace_back(i, i, m[i]);
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The Galerkin (consistent) mass matrix of piecewise-linear functions:
/// per face of area `A`, `A/6` on the diagonal and `A/12` off it.
template <class T, class C>
Eigen::SparseMatrix<double> Galerkin_mass_matrix(const Intrinsic_triangulation<T, C>& t) {
  const Eigen::Index n = t.complex().vertex_capacity();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(9 * std::size_t(t.number_of_faces()));
  for (const Face_index f : t.faces()) {
    const double a = T::to_double(t.face_area(f));
    const Halfedge_index h = t.halfedge(f);
    const Eigen::Index v[3] = {t.source(h).idx(), t.target(h).idx(), t.target(t.next(h)).idx()};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) trip.emplace_back(v[i], v[j], i == j ? a / 6.0 : a / 12.0);
  }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
