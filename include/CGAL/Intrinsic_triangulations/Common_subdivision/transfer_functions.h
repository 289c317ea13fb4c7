// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TRANSFER_FUNCTIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_TRANSFER_FUNCTIONS_H

/// \file Common_subdivision/transfer_functions.h
/// Transfer of piecewise-linear vertex functions between the input surface,
/// an intrinsic triangulation tracked with integer coordinates and their
/// common subdivision: interpolation, sampling and L2-optimal transfer.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// Weights of a location of the input on its input vertices.
template <class Traits, class FT>
void input_location_weights(const Delta_complex& in, const Surface_point<FT>& l, Eigen::Index row,
                            std::vector<Eigen::Triplet<double>>& out) {
  if (l.is_vertex()) {
    out.emplace_back(row, Eigen::Index(l.vertex.idx()), 1.0);
  } else if (l.is_edge()) {
    const double t = Traits::to_double(l.t);
    out.emplace_back(row, Eigen::Index(in.source(l.halfedge).idx()), 1.0 - t);
    out.emplace_back(row, Eigen::Index(in.target(l.halfedge).idx()), t);
  } else {
    const Halfedge_index h0 = in.halfedge(l.face), h1 = in.next(h0);
    const Vertex_index c[3] = {in.source(h0), in.target(h0), in.target(h1)};
    for (int k = 0; k < 3; ++k) out.emplace_back(row, Eigen::Index(c[k].idx()), Traits::to_double(l.barycentric[k]));
  }
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// Interpolation of intrinsic vertex functions onto the common subdivision: the
/// matrix `P` (rows: subdivision vertices; columns: intrinsic vertex indices,
/// `tri.complex().vertex_capacity()` of them) such that `P u` holds the values
/// at the subdivision vertices of the piecewise-linear function of the
/// intrinsic triangulation with vertex values `u`.
template <class Tri>
Eigen::SparseMatrix<double> intrinsic_to_subdivision_matrix(const Tri& tri, const Common_subdivision<Tri>& sub) {
  using Traits = typename Tri::Traits_type;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(2 * sub.number_of_vertices());
  for (std::size_t i = 0; i < sub.number_of_vertices(); ++i) {
    if (sub.kind(i) != Common_subdivision<Tri>::Vertex_kind::crossing) {
      t.emplace_back(Eigen::Index(i), Eigen::Index(sub.intrinsic_vertex(i).idx()), 1.0);
    } else {
      const Halfedge_index h = tri.halfedge(sub.crossing_intrinsic_edge(i));
      const double s = Traits::to_double(sub.crossing_t_intrinsic(i));
      t.emplace_back(Eigen::Index(i), Eigen::Index(tri.source(h).idx()), 1.0 - s);
      t.emplace_back(Eigen::Index(i), Eigen::Index(tri.target(h).idx()), s);
    }
  }
  Eigen::SparseMatrix<double> P(Eigen::Index(sub.number_of_vertices()), Eigen::Index(tri.complex().vertex_capacity()));
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

/// \ingroup PkgIntrinsicTriangulationsRef
/// Interpolation of input vertex functions onto the common subdivision
/// (rows: subdivision vertices; columns: input vertices).
template <class Tri>
Eigen::SparseMatrix<double> input_to_subdivision_matrix(const Common_subdivision<Tri>& sub) {
  using Traits = typename Tri::Traits_type;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(2 * sub.number_of_vertices());
  for (std::size_t i = 0; i < sub.number_of_vertices(); ++i)
    internal::input_location_weights<Traits>(sub.input(), sub.input_location(i), Eigen::Index(i), t);
  Eigen::SparseMatrix<double> P(Eigen::Index(sub.number_of_vertices()), Eigen::Index(sub.input().vertex_capacity()));
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

/// \ingroup PkgIntrinsicTriangulationsRef
/// Interpolation of intrinsic vertex functions onto the input vertices (rows:
/// input vertices; columns: intrinsic vertex indices). Every input vertex is an
/// intrinsic vertex with the same index, so this is a selection.
template <class Tri>
Eigen::SparseMatrix<double> intrinsic_to_input_matrix(const Tri& tri) {
  const auto& in = tri.correspondence().input();
  std::vector<Eigen::Triplet<double>> t;
  for (const Vertex_index v : in.vertices()) t.emplace_back(Eigen::Index(v.idx()), Eigen::Index(v.idx()), 1.0);
  Eigen::SparseMatrix<double> P(Eigen::Index(in.vertex_capacity()), Eigen::Index(tri.complex().vertex_capacity()));
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

/// \ingroup PkgIntrinsicTriangulationsRef
/// Sampling of input vertex functions at the intrinsic vertices (rows:
/// intrinsic vertex indices; columns: input vertices): the input function's
/// piecewise-linear interpolant evaluated at each intrinsic vertex's location on the input.
template <class Tri>
Eigen::SparseMatrix<double> input_to_intrinsic_sampling_matrix(const Tri& tri) {
  using Traits = typename Tri::Traits_type;
  const auto& corr = tri.correspondence();
  std::vector<Eigen::Triplet<double>> t;
  for (const Vertex_index v : tri.vertices())
    internal::input_location_weights<Traits>(corr.input(), corr.vertex_location(v), Eigen::Index(v.idx()), t);
  Eigen::SparseMatrix<double> P(Eigen::Index(tri.complex().vertex_capacity()),
                                Eigen::Index(corr.input().vertex_capacity()));
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The Galerkin mass matrix of the piecewise-linear functions on the common
/// subdivision, each face split into a fan of triangles (rows and columns:
/// subdivision vertices). Triangle areas are the intrinsic face's area times
/// the triangle's barycentric area ratio, so that `P^T M P` with
/// `P = intrinsic_to_subdivision_matrix()` is the intrinsic Galerkin mass matrix.
template <class Tri>
Eigen::SparseMatrix<double> common_subdivision_mass_matrix(const Tri& tri, const Common_subdivision<Tri>& sub) {
  using Traits = typename Tri::Traits_type;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(9 * sub.number_of_faces());
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    const double A = Traits::to_double(tri.face_area(sub.intrinsic_face(f)));
    const auto fv = sub.face_vertices(f);
    const auto& b0 = sub.intrinsic_barycentric(f, 0);
    for (std::size_t k = 1; k + 1 < fv.size(); ++k) {
      const auto& b1 = sub.intrinsic_barycentric(f, k);
      const auto& b2 = sub.intrinsic_barycentric(f, k + 1);
      // Area ratio: the determinant of the barycentric coordinates (rows sum to one).
      const auto d = [](const auto& x) { return Traits::to_double(x); };
      const double det = d(b0[0]) * (d(b1[1]) * d(b2[2]) - d(b1[2]) * d(b2[1])) -
                         d(b0[1]) * (d(b1[0]) * d(b2[2]) - d(b1[2]) * d(b2[0])) +
                         d(b0[2]) * (d(b1[0]) * d(b2[1]) - d(b1[1]) * d(b2[0]));
      const double a = std::abs(det) * A;
      const Eigen::Index v[3] = {Eigen::Index(fv[0]), Eigen::Index(fv[k]), Eigen::Index(fv[k + 1])};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.emplace_back(v[i], v[j], i == j ? a / 6.0 : a / 12.0);
    }
  }
  Eigen::SparseMatrix<double> M(Eigen::Index(sub.number_of_vertices()), Eigen::Index(sub.number_of_vertices()));
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// Transfer of piecewise-linear vertex functions between the input and the
/// intrinsic triangulation through their common subdivision, where both are
/// linear on every face.
///
/// - `interpolate_to_input(u)`, `sample_to_intrinsic(f)`: pointwise
///   (intrinsic values at the input vertices; input interpolant at the intrinsic vertices).
/// - `L2_to_intrinsic(f)`: the intrinsic function `u` closest to the input function
///   `f` in L2, `M_i u = B f` with `M_i = P_i^T M P_i`, `B = P_i^T M P_0`, `M`
///   the subdivision's Galerkin mass matrix, `P_i`, `P_0` the interpolation
///   matrices of both; `L2_to_input(u)` the converse. Both solved with
///   `Eigen::SimplicialLDLT`, factored once at construction.
///
/// Vectors are indexed by vertex index: `tri.complex().vertex_capacity()` entries
/// for intrinsic functions (entries of removed vertices are ignored and returned as 0),
/// the number of input vertices for input functions.
template <class Tri>
class Function_transfer {
public:
  /// Builds the matrices and factors both mass matrices.
  /// \throws Invalid_argument if a mass matrix cannot be factored.
  Function_transfer(const Tri& tri, const Common_subdivision<Tri>& sub)
      : P_intrinsic_(intrinsic_to_subdivision_matrix(tri, sub)), P_input_(input_to_subdivision_matrix(sub)),
        M_(common_subdivision_mass_matrix(tri, sub)), to_input_(intrinsic_to_input_matrix(tri)),
        sample_(input_to_intrinsic_sampling_matrix(tri)) {
    M_intrinsic_ = P_intrinsic_.transpose() * M_ * P_intrinsic_;
    M_input_ = P_input_.transpose() * M_ * P_input_;
    B_ = P_intrinsic_.transpose() * M_ * P_input_;
    // Removed intrinsic vertices have empty rows: pin them to zero.
    std::vector<Eigen::Triplet<double>> pin;
    for (Eigen::Index i = 0; i < M_intrinsic_.rows(); ++i)
      if (tri.complex().is_removed(Vertex_index(size_type(i)))) pin.emplace_back(i, i, 1.0);
    if (!pin.empty()) {
      Eigen::SparseMatrix<double> I(M_intrinsic_.rows(), M_intrinsic_.cols());
      I.setFromTriplets(pin.begin(), pin.end());
      M_intrinsic_ += I;
    }
    intrinsic_solver_.compute(M_intrinsic_);
    input_solver_.compute(M_input_);
    if (intrinsic_solver_.info() != Eigen::Success || input_solver_.info() != Eigen::Success)
      throw Invalid_argument("Function_transfer: a mass matrix could not be factored");
  }

  /// The intrinsic function's values at the input vertices.
  Eigen::VectorXd interpolate_to_input(const Eigen::VectorXd& u) const { return to_input_ * check(u, P_intrinsic_.cols()); }
  /// The input function's interpolant at the intrinsic vertices.
  Eigen::VectorXd sample_to_intrinsic(const Eigen::VectorXd& f) const { return sample_ * check(f, P_input_.cols()); }
  /// The intrinsic function's values at the subdivision vertices.
  Eigen::VectorXd intrinsic_on_subdivision(const Eigen::VectorXd& u) const { return P_intrinsic_ * check(u, P_intrinsic_.cols()); }
  /// The input function's values at the subdivision vertices.
  Eigen::VectorXd input_on_subdivision(const Eigen::VectorXd& f) const { return P_input_ * check(f, P_input_.cols()); }
  /// The L2-closest intrinsic function to the input function `f`.
  Eigen::VectorXd L2_to_intrinsic(const Eigen::VectorXd& f) const {
    return intrinsic_solver_.solve(B_ * check(f, P_input_.cols()));
  }
  /// The L2-closest input function to the intrinsic function `u`.
  Eigen::VectorXd L2_to_input(const Eigen::VectorXd& u) const {
    return input_solver_.solve(B_.transpose() * check(u, P_intrinsic_.cols()));
  }

  /// Interpolation matrix from intrinsic vertex values to subdivision vertices.
  const Eigen::SparseMatrix<double>& intrinsic_to_subdivision() const { return P_intrinsic_; }
  /// Interpolation matrix from input vertex values to subdivision vertices.
  const Eigen::SparseMatrix<double>& input_to_subdivision() const { return P_input_; }
  /// The subdivision's Galerkin mass matrix.
  const Eigen::SparseMatrix<double>& subdivision_mass_matrix() const { return M_; }
  /// The intrinsic Galerkin mass matrix computed on the subdivision, `P_i^T M P_i`.
  const Eigen::SparseMatrix<double>& intrinsic_mass_matrix() const { return M_intrinsic_; }
  /// The input Galerkin mass matrix computed on the subdivision, `P_0^T M P_0`.
  const Eigen::SparseMatrix<double>& input_mass_matrix() const { return M_input_; }
  /// The mixed mass matrix `P_i^T M P_0`: integrals of products of intrinsic and input hat functions.
  const Eigen::SparseMatrix<double>& mixed_mass_matrix() const { return B_; }

private:
  static const Eigen::VectorXd& check(const Eigen::VectorXd& x, Eigen::Index n) {
    if (x.size() != n)
      throw Invalid_argument("Function_transfer: a vector of size " + std::to_string(x.size()) + " where " +
                             std::to_string(n) + " values are needed");
    return x;
  }
  Eigen::SparseMatrix<double> P_intrinsic_, P_input_, M_, to_input_, sample_;
  Eigen::SparseMatrix<double> M_intrinsic_, M_input_, B_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> intrinsic_solver_, input_solver_;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
