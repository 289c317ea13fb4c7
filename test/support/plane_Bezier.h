// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef INTRINSIC_TEST_SUPPORT_PLANE_BEZIER_H
#define INTRINSIC_TEST_SUPPORT_PLANE_BEZIER_H

// The oracle of the Bezier-curve tests: de Casteljau's subdivision at one half
// in the plane, `rounds` times, of a control polygon; the refined polygon with
// each joint once.

#include <algorithm>
#include <array>
#include <vector>

namespace intrinsic_test {

inline std::vector<std::array<double, 2>> plane_Bezier_polygon(const std::vector<std::array<double, 2>>& control,
                                                               unsigned rounds) {
  std::vector<std::vector<std::array<double, 2>>> pieces{control};
  for (unsigned r = 0; r < rounds; ++r) {
    std::vector<std::vector<std::array<double, 2>>> next;
    for (const auto& q : pieces) {
      std::vector<std::array<double, 2>> level = q, left{q.front()}, right{q.back()};
      while (level.size() > 1) {
        std::vector<std::array<double, 2>> mid;
        for (std::size_t i = 0; i + 1 < level.size(); ++i)
          mid.push_back({(level[i][0] + level[i + 1][0]) / 2, (level[i][1] + level[i + 1][1]) / 2});
        left.push_back(mid.front());
        right.push_back(mid.back());
        level = mid;
      }
      std::reverse(right.begin(), right.end());
      next.push_back(left);
      next.push_back(right);
    }
    pieces = next;
  }
  std::vector<std::array<double, 2>> out;
  for (const auto& q : pieces)
    for (const auto& p : q)
      if (out.empty() || out.back() != p) out.push_back(p);
  return out;
}

}  // namespace intrinsic_test

#endif  // INTRINSIC_TEST_SUPPORT_PLANE_BEZIER_H
