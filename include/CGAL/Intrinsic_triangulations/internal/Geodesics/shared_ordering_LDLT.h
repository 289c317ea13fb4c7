// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_SHARED_ORDERING_LDLT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_SHARED_ORDERING_LDLT_H

// Sparse LDLT factorizations that share one fill-reducing ordering. The heat
// operator M + tL and the Poisson operator L + eps M have one sparsity
// pattern, and the minimum degree ordering depends on the pattern only, so
// it is computed once: the same permutation and factors as each
// SimplicialLDLT<AMDOrdering> would make, without the second ordering (which
// costs about as much as a factorization). The Dirichlet heat operator's
// pattern is a part of theirs: under the same ordering its fill is no larger.

#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The minimum degree ordering of a symmetric matrix (its lower triangle read),
// as SimplicialLDLT computes it.
class Fill_reducing_ordering {
public:
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  explicit Fill_reducing_ordering(const Eigen::SparseMatrix<double>& a) {
    const Eigen::SparseMatrix<double> full = a.selfadjointView<Eigen::Lower>();
    Eigen::AMDOrdering<int>()(full, inverse_);
    p_ = inverse_.inverse();
  }
  const Permutation& permutation() const { return p_; }
  const Permutation& inverse() const { return inverse_; }

private:
  Permutation p_, inverse_;
};

// An LDLT factorization of P A P^T for a given ordering P.
class Ordered_LDLT {
public:
  void compute(const Eigen::SparseMatrix<double>& a, const Fill_reducing_ordering& o) {
    order_ = &o;
    Eigen::SparseMatrix<double> permuted(a.rows(), a.cols());
    permuted.selfadjointView<Eigen::Upper>() = a.selfadjointView<Eigen::Lower>().twistedBy(o.permutation());
    ldlt_.compute(permuted);
  }
  Eigen::ComputationInfo info() const { return ldlt_.info(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
    const Eigen::VectorXd pb = order_->permutation() * b;
    return order_->inverse() * Eigen::VectorXd(ldlt_.solve(pb));
  }

private:
  const Fill_reducing_ordering* order_ = nullptr;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_SHARED_ORDERING_LDLT_H
