// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef INTRINSIC_TEST_SUPPORT_GEODESIC_ERRORS_H
#define INTRINSIC_TEST_SUPPORT_GEODESIC_ERRORS_H

// The error measure of geodesic distances that the tests and bench_geodesics share (issue 23's).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace intrinsic_test {

// The mean relative error of `d` against `exact` over the vertices farther than 1% of the largest
// exact distance.
inline double mean_relative_error(const std::vector<double>& d, const std::vector<double>& exact) {
  const double far = 0.01 * *std::max_element(exact.begin(), exact.end());
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (exact[i] > far) {
      sum += std::abs(d[i] - exact[i]) / exact[i];
      ++n;
    }
  return n > 0 ? sum / double(n) : 0;
}

} // namespace intrinsic_test

#endif
