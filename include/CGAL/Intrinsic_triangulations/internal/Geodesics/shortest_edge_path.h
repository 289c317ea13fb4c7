// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_SHORTEST_EDGE_PATH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_SHORTEST_EDGE_PATH_H

// The shortest path along the edges of an intrinsic triangulation between
// two vertices (Dijkstra over the edge lengths, in double): FlipOut's start.

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The halfedges of a shortest edge path from `from` to `to`, empty if `to`
// cannot be reached. Loops are never used, nor, when `allowed` is given, the
// edges e with allowed[e] zero. \pre from != to, both live.
template <class Tri>
std::vector<Halfedge_index> shortest_edge_path(const Tri& t, Vertex_index from, Vertex_index to,
                                               const std::vector<char>* allowed = nullptr) {
  using Traits = typename Tri::Traits_type;
  const std::size_t n = t.complex().vertex_capacity();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<Halfedge_index> reached_by(n);  // the path's last halfedge into each vertex
  using Item = std::pair<double, size_type>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[from.idx()] = 0;
  queue.emplace(0.0, from.idx());
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == to.idx()) break;
    for (const Halfedge_index h : t.halfedges_around_target(Vertex_index(u))) {
      const Vertex_index w = t.source(h);
      if (w.idx() == u || (allowed && !(*allowed)[h.idx() / 2])) continue;
      const double dw = d + Traits::to_double(t.length(h));
      if (dw < dist[w.idx()]) {
        dist[w.idx()] = dw;
        reached_by[w.idx()] = Tri::opposite(h);
        queue.emplace(dw, w.idx());
      }
    }
  }
  std::vector<Halfedge_index> path;
  if (!(dist[to.idx()] < std::numeric_limits<double>::infinity())) return path;
  for (Vertex_index v = to; v != from; v = t.source(reached_by[v.idx()])) path.push_back(reached_by[v.idx()]);
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_SHORTEST_EDGE_PATH_H
