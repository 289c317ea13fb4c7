// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The check that a prolongation matrix interpolates: each row holds
// barycentric coordinates. Shared by the simplification tests, under every
// kernel, so that they all hold P to the same tolerance.

#ifndef INTRINSIC_TEST_SUPPORT_PROLONGATION_ROWS_H
#define INTRINSIC_TEST_SUPPORT_PROLONGATION_ROWS_H

#include <Eigen/SparseCore>

#include <cmath>
#include <string>

namespace intrinsic_test {

// Empty when every row of P is nonnegative and sums to 1 (within 1e-12); else
// the first row that is not.
inline std::string check_prolongation(const Eigen::SparseMatrix<double>& P) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> R = P;
  for (Eigen::Index i = 0; i < R.rows(); ++i) {
    double s = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, i); it; ++it) {
      if (!(it.value() >= 0)) return "row " + std::to_string(i) + " has a negative entry";
      s += it.value();
    }
    if (std::abs(s - 1) > 1e-12) return "row " + std::to_string(i) + " sums to " + std::to_string(s);
  }
  return {};
}

} // namespace intrinsic_test

#endif // INTRINSIC_TEST_SUPPORT_PROLONGATION_ROWS_H
