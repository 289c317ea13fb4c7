// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The least-squares circle through plane points (Kasa's fit: minimize the sum of
// (x^2 + y^2 + D x + E y + F)^2, a 3x3 linear system) and the largest relative
// deviation of the points' distances to its centre from its radius: the oracle
// of the tests that a map's boundary lies on a circle.

#ifndef INTRINSIC_TEST_SUPPORT_CIRCLE_FIT_H
#define INTRINSIC_TEST_SUPPORT_CIRCLE_FIT_H

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace intrinsic_test {

inline double circle_deviation(const std::vector<std::array<double, 2>>& p) {
  double A[3][4] = {};
  for (const auto& q : p) {
    const double row[3] = {q[0], q[1], 1}, rhs = -(q[0] * q[0] + q[1] * q[1]);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) A[i][j] += row[i] * row[j];
      A[i][3] += row[i] * rhs;
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int k = i + 1; k < 3; ++k) {
      const double f = A[k][i] / A[i][i];
      for (int j = i; j < 4; ++j) A[k][j] -= f * A[i][j];
    }
  double x[3];
  for (int i = 2; i >= 0; --i) {
    x[i] = A[i][3];
    for (int j = i + 1; j < 3; ++j) x[i] -= A[i][j] * x[j];
    x[i] /= A[i][i];
  }
  const double cx = -x[0] / 2, cy = -x[1] / 2, R = std::sqrt(cx * cx + cy * cy - x[2]);
  double worst = 0;
  for (const auto& q : p) worst = std::max(worst, std::abs(std::hypot(q[0] - cx, q[1] - cy) - R) / R);
  return worst;
}

} // namespace intrinsic_test

#endif
