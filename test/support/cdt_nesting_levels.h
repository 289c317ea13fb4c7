// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Nesting levels of the faces of a CGAL constrained triangulation, shared by
// the tests that take a polygonal domain (with holes) from a CDT as their
// independent oracle: faces of odd level are inside the domain.

#ifndef INTRINSIC_TEST_SUPPORT_CDT_NESTING_LEVELS_H
#define INTRINSIC_TEST_SUPPORT_CDT_NESTING_LEVELS_H

#include <deque>
#include <utility>

namespace intrinsic_test {

// Sets `f->info()` of every face of `t` (an int face info) to its nesting
// level: 0 for the infinite face and what it reaches without crossing a
// constraint, one more across each constraint (flooding level by level).
template <class Constrained_triangulation>
void mark_nesting_levels(Constrained_triangulation& t) {
  using Face_handle = typename Constrained_triangulation::Face_handle;
  using Edge = typename Constrained_triangulation::Edge;
  for (auto f = t.all_faces_begin(); f != t.all_faces_end(); ++f) f->info() = -1;
  std::deque<std::pair<Face_handle, int>> queue{{t.infinite_face(), 0}}, next_level;
  while (!queue.empty()) {
    while (!queue.empty()) {
      const auto [f, level] = queue.front();
      queue.pop_front();
      if (f->info() != -1) continue;
      f->info() = level;
      for (int i = 0; i < 3; ++i) {
        const auto g = f->neighbor(i);
        if (g->info() != -1) continue;
        if (t.is_constrained(Edge(f, i))) next_level.emplace_back(g, level + 1);
        else queue.emplace_back(g, level);
      }
    }
    std::swap(queue, next_level);
  }
}

} // namespace intrinsic_test

#endif // INTRINSIC_TEST_SUPPORT_CDT_NESTING_LEVELS_H
