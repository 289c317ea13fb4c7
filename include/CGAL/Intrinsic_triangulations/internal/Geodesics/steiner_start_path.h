// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_STEINER_START_PATH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_STEINER_START_PATH_H

// FlipOut's start path from a finer graph. FlipOut finds the geodesic of the
// start path's class (saddle vertices are obstacles it cannot cross), so an
// edge path that passes a saddle on the wrong side ends at a longer geodesic.
// Dijkstra over Steiner points (k per edge, straight segments inside faces)
// is within a fraction of an edge of the geodesic distance, so its path lies
// in the shortest geodesic's corridor of faces, not the edge graph's; the
// start path is then the shortest edge path inside that corridor.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/shortest_edge_path.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// Nodes: vertex v is node v; the Steiner points of edge e (at least one),
// evenly spaced
// along halfedge 2e, are nodes V + first_[e] ... V + first_[e + 1] - 1. An
// edge of the mean length has k of them, others in proportion to their
// length (at least one), so that long edges do not make the graph coarse.
template <class Tri>
class Steiner_graph {
public:
  Steiner_graph(const Tri& t, unsigned k)
      : t_(t), vertices_(t.complex().vertex_capacity()), layouts_(t.complex().face_capacity()),
        first_(std::size_t(t.complex().edge_capacity()) + 1, 0) {
    using Traits = typename Tri::Traits_type;
    for (const Face_index f : t.complex().faces()) {
      const Halfedge_index h0 = t.complex().halfedge(f), h1 = t.next(h0), h2 = t.next(h1);
      layouts_[f.idx()] = face_layout(Traits::to_double(t.length(h0)), Traits::to_double(t.length(h1)),
                                      Traits::to_double(t.length(h2)));
    }
    double sum = 0;
    for (const Edge_index e : t.complex().edges()) sum += Traits::to_double(t.length(e));
    const double per_length = double(k) * double(t.complex().number_of_edges()) / sum;
    for (std::size_t e = 0; e + 1 < first_.size(); ++e) {
      const bool live = !t.complex().is_removed(Edge_index(size_type(e)));
      const double n = live ? std::ceil(per_length * Traits::to_double(t.length(Edge_index(size_type(e))))) : 0.0;
      first_[e + 1] = first_[e] + (live ? std::size_t(std::clamp(n, 1.0, 64.0 * k)) : 0);
    }
    edge_of_.resize(first_.back());
    for (std::size_t e = 0; e + 1 < first_.size(); ++e)
      std::fill(edge_of_.begin() + std::ptrdiff_t(first_[e]), edge_of_.begin() + std::ptrdiff_t(first_[e + 1]),
                size_type(e));
  }

  std::size_t number_of_nodes() const { return vertices_ + edge_of_.size(); }

  // Where a node lies in a face: at corner `corner` (0..2, side i runs from
  // corner i to corner i + 1), or at point `index` from the source of side `side`.
  struct Position {
    int corner = -1, side = -1;
    std::size_t index = 0;
  };

  // Calls relax(node, distance from p, face) for the nodes on the border of
  // the face of halfedge h0 (its first halfedge) that a straight segment from
  // node u at p reaches without passing another node: along u's own sides
  // only the next nodes (the rest lie beyond them on the same line); `at` is
  // where u lies in this face.
  template <class Relax>
  void relax_face(Halfedge_index h0, const Vector_2<double>& p, const Position& at, Relax&& relax) const {
    const auto& c = layout(h0);
    const Face_index f = t_.face(h0);
    const std::array<Halfedge_index, 3> side{h0, t_.next(h0), t_.next(t_.next(h0))};
    const auto node_on = [&](int i, std::size_t j) {  // point j from the source of side i
      const std::size_t e = side[i].idx() / 2, n = count(side[i]);
      return vertices_ + first_[e] + (side[i].idx() % 2 == 0 ? j : n - 1 - j);
    };
    const auto reach = [&](std::size_t node, const Vector_2<double>& q) {
      relax(node, std::sqrt(squared_distance(p, q)), f);
    };
    for (int i = 0; i < 3; ++i) {
      const std::size_t n = count(side[i]);
      if (at.corner == i) {  // the nearest point of the side starting at u
        reach(node_on(i, 0), point_on(c, i, 0, n));
      } else if (at.corner == (i + 1) % 3) {  // ... and of the side ending at u
        reach(node_on(i, n - 1), point_on(c, i, n - 1, n));
      } else if (at.side == i) {  // u's neighbours on its side, points or corners
        if (at.index > 0) reach(node_on(i, at.index - 1), point_on(c, i, at.index - 1, n));
        else reach(t_.source(side[i]).idx(), c[i]);
        if (at.index + 1 < n) reach(node_on(i, at.index + 1), point_on(c, i, at.index + 1, n));
        else reach(t_.source(side[(i + 1) % 3]).idx(), c[(i + 1) % 3]);
      } else {  // a side not holding u: all its points
        for (std::size_t j = 0; j < n; ++j) reach(node_on(i, j), point_on(c, i, j, n));
      }
    }
    // The corner opposite u's side, or opposite u.
    if (at.side >= 0) reach(t_.source(side[(at.side + 2) % 3]).idx(), c[(at.side + 2) % 3]);
  }

  // Every (first halfedge of a face, position in its layout) where node u lies.
  template <class Visit>
  void for_each_incidence(std::size_t u, Visit&& visit) const {
    if (u < vertices_) {
      for (const Halfedge_index h : t_.halfedges_around_target(Vertex_index(size_type(u)))) {
        if (t_.complex().is_border(h)) continue;
        const Halfedge_index h0 = t_.complex().halfedge(t_.face(h));
        const int i = side_of(h0, h);
        visit(h0, layout(h0)[(i + 1) % 3], Position{(i + 1) % 3, -1, 0});
      }
      return;
    }
    const std::size_t e = edge_of_[u - vertices_], n = first_[e + 1] - first_[e], j = u - vertices_ - first_[e];
    for (const Halfedge_index g : {Halfedge_index(size_type(2 * e)), Halfedge_index(size_type(2 * e + 1))}) {
      if (t_.complex().is_border(g)) continue;
      const Halfedge_index h0 = t_.complex().halfedge(t_.face(g));
      const int i = side_of(h0, g);
      const std::size_t along = g.idx() % 2 == 0 ? j : n - 1 - j;
      visit(h0, point_on(layout(h0), i, along, n), Position{-1, i, along});
    }
  }

private:
  // Face f laid out from its first halfedge: corner i is the source of side i.
  const std::array<Vector_2<double>, 3>& layout(Halfedge_index h0) const { return layouts_[t_.face(h0).idx()]; }
  int side_of(Halfedge_index h0, Halfedge_index h) const { return h == h0 ? 0 : (h == t_.next(h0) ? 1 : 2); }
  std::size_t count(Halfedge_index h) const { return first_[h.idx() / 2 + 1] - first_[h.idx() / 2]; }
  // Point j (from the side's source) of the n on side i of a face laid out as c.
  static Vector_2<double> point_on(const std::array<Vector_2<double>, 3>& c, int i, std::size_t j, std::size_t n) {
    const double s = double(j + 1) / double(n + 1);
    return c[i] + s * (c[(i + 1) % 3] - c[i]);
  }

  const Tri& t_;
  std::size_t vertices_;
  std::vector<std::array<Vector_2<double>, 3>> layouts_;
  std::vector<std::size_t> first_;
  std::vector<size_type> edge_of_;
};

// One side of a bidirectional Dijkstra over a Steiner graph: distances from
// its root, and per node the node and face it was reached from.
struct Steiner_search {
  using Item = std::pair<double, std::size_t>;
  std::vector<double> dist;
  std::vector<std::size_t> previous;
  std::vector<Face_index> through;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;

  Steiner_search(std::size_t nodes, std::size_t root)
      : dist(nodes, std::numeric_limits<double>::infinity()), previous(nodes, std::size_t(-1)), through(nodes) {
    dist[root] = 0;
    queue.emplace(0.0, root);
  }
  // The smallest distance not settled yet (infinity when done).
  double frontier() {
    while (!queue.empty() && queue.top().first > dist[queue.top().second]) queue.pop();
    return queue.empty() ? std::numeric_limits<double>::infinity() : queue.top().first;
  }
};

// The shortest edge path from `from` to `to` among the edges of the faces that
// the Steiner graph's shortest path crosses; the plain shortest edge path
// when k is 0. Empty when `to` cannot be reached. The graph's path comes from
// a bidirectional search (the graph is symmetric): two disks of half the
// radius instead of one.
//
// With `avoid` (a flag per vertex), the path passes through no flagged vertex
// but its ends (the edges of other paths it must not touch), unless that
// leaves `to` unreachable.
template <class Tri>
std::vector<Halfedge_index> steiner_start_path(const Tri& t, Vertex_index from, Vertex_index to, unsigned k,
                                               const std::vector<char>* avoid = nullptr) {
  const auto avoided = [&](std::size_t v) {
    return avoid != nullptr && v < avoid->size() && (*avoid)[v] != 0 && v != from.idx() && v != to.idx();
  };
  const auto avoiding_mask = [&] {
    std::vector<char> allowed(t.complex().edge_capacity(), 1);
    for (const Edge_index e : t.complex().edges()) {
      const Halfedge_index h = Delta_complex::halfedge(e);
      if (avoided(t.source(h).idx()) || avoided(t.target(h).idx())) allowed[e.idx()] = 0;
    }
    return allowed;
  };
  if (k == 0) {
    if (avoid != nullptr) {
      const std::vector<char> allowed = avoiding_mask();
      std::vector<Halfedge_index> path = shortest_edge_path(t, from, to, &allowed);
      if (!path.empty()) return path;
    }
    return shortest_edge_path(t, from, to);
  }
  const Steiner_graph<Tri> g(t, k);
  const std::size_t n = g.number_of_nodes();
  std::array<Steiner_search, 2> side{Steiner_search(n, from.idx()), Steiner_search(n, to.idx())};
  double best = std::numeric_limits<double>::infinity();
  std::size_t meet = std::size_t(-1);
  for (;;) {
    const double f0 = side[0].frontier(), f1 = side[1].frontier();
    // No path through an unsettled node can be shorter than the best meeting.
    if (!(f0 + f1 < best)) break;
    const int s = f0 <= f1 ? 0 : 1;
    Steiner_search& here = side[s];
    const Steiner_search& there = side[1 - s];
    const auto [d, u] = here.queue.top();
    here.queue.pop();
    g.for_each_incidence(u, [&](Halfedge_index h0, const Vector_2<double>& p, const auto& at) {
      g.relax_face(h0, p, at, [&](std::size_t w, double length, Face_index f) {
        if (w < t.complex().vertex_capacity() && avoided(w)) return;
        const double dw = d + length;
        if (dw < here.dist[w]) {
          here.dist[w] = dw;
          here.previous[w] = u;
          here.through[w] = f;
          here.queue.emplace(dw, w);
          if (dw + there.dist[w] < best) {
            best = dw + there.dist[w];
            meet = w;
          }
        }
      });
    });
  }
  if (meet == std::size_t(-1)) return avoid != nullptr ? steiner_start_path(t, from, to, k) : std::vector<Halfedge_index>{};
  std::vector<char> allowed(t.complex().edge_capacity(), 0);
  for (int s = 0; s < 2; ++s)
    for (std::size_t v = meet; v != std::size_t(s == 0 ? from.idx() : to.idx()); v = side[s].previous[v]) {
      const Halfedge_index h0 = t.complex().halfedge(side[s].through[v]);
      for (const Halfedge_index h : {h0, t.next(h0), t.next(t.next(h0))}) allowed[h.idx() / 2] = 1;
    }
  std::vector<char> keep;
  if (avoid != nullptr) {
    keep = avoiding_mask();
    for (std::size_t e = 0; e < allowed.size(); ++e) allowed[e] = allowed[e] && keep[e];
  }
  std::vector<Halfedge_index> path = shortest_edge_path(t, from, to, &allowed);
  if (path.empty() && avoid != nullptr) path = shortest_edge_path(t, from, to, &keep);
  return path.empty() ? shortest_edge_path(t, from, to) : path;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_STEINER_START_PATH_H
