// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The difference of two sets of edges (vertex pairs) as a short message, shared
// by the tests that compare a triangulation's edges with an oracle's (CGAL's
// Delaunay and constrained Delaunay triangulations): a failure names the edges.

#ifndef INTRINSIC_TEST_SUPPORT_EDGE_SET_DIFFERENCE_H
#define INTRINSIC_TEST_SUPPORT_EDGE_SET_DIFFERENCE_H

#include <cstddef>
#include <sstream>
#include <string>

namespace intrinsic_test {

// Empty when the sets are equal; else the first five edges of `got` not in
// `expected` ("extra") and of `expected` not in `got` ("missing"), and how many
// of each. `Edge_set` is a set of pairs of vertex numbers.
template <class Edge_set>
std::string edge_set_difference(const Edge_set& got, const Edge_set& expected) {
  std::ostringstream os;
  std::size_t extra = 0, missing = 0;
  for (const auto& e : got)
    if (!expected.count(e) && extra++ < 5) os << " extra " << e.first << "-" << e.second;
  for (const auto& e : expected)
    if (!got.count(e) && missing++ < 5) os << " missing " << e.first << "-" << e.second;
  if (extra + missing == 0) return {};
  os << " (" << extra << " extra, " << missing << " missing)";
  return os.str();
}

} // namespace intrinsic_test

#endif // INTRINSIC_TEST_SUPPORT_EDGE_SET_DIFFERENCE_H
