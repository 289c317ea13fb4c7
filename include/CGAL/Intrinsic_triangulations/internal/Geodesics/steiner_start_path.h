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

// Nodes: vertex v is node v; the Steiner points of edge e, evenly spaced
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
      first_[e + 1] = first_[e] + std::size_t(std::clamp(n, 0.0, 64.0 * k));
    }
    edge_of_.resize(first_.back());
    for (std::size_t e = 0; e + 1 < first_.size(); ++e)
      std::fill(edge_of_.begin() + std::ptrdiff_t(first_[e]), edge_of_.begin() + std::ptrdiff_t(first_[e + 1]),
                size_type(e));
  }

  std::size_t number_of_nodes() const { return vertices_ + edge_of_.size(); }

  // Calls relax(node, distance from p, face) for every node on the border of
  // the face of halfedge h0 (its first halfedge), p a point of that face.
  template <class Relax>
  void relax_face(Halfedge_index h0, const Vector_2<double>& p, std::size_t from_node, Relax&& relax) const {
    const auto& c = layout(h0);
    Halfedge_index h = h0;
    const Face_index f = t_.face(h0);
    for (int i = 0; i < 3; ++i, h = t_.next(h)) {
      const std::size_t corner = t_.source(h).idx();
      if (corner != from_node) relax(corner, std::sqrt(squared_distance(p, c[i])), f);
      const std::size_t e = h.idx() / 2, n = first_[e + 1] - first_[e];
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t node = vertices_ + first_[e] + (h.idx() % 2 == 0 ? j : n - 1 - j);
        if (node != from_node) relax(node, std::sqrt(squared_distance(p, point_on(c, i, j, n))), f);
      }
    }
  }

  // Every (first halfedge of a face, position in its layout) where node u lies.
  template <class Visit>
  void for_each_incidence(std::size_t u, Visit&& visit) const {
    if (u < vertices_) {
      for (const Halfedge_index h : t_.halfedges_around_target(Vertex_index(size_type(u)))) {
        if (t_.complex().is_border(h)) continue;
        const Halfedge_index h0 = t_.complex().halfedge(t_.face(h));
        const int i = side_of(h0, h);
        visit(h0, layout(h0)[(i + 1) % 3]);
      }
      return;
    }
    const std::size_t e = edge_of_[u - vertices_], n = first_[e + 1] - first_[e], j = u - vertices_ - first_[e];
    for (const Halfedge_index g : {Halfedge_index(size_type(2 * e)), Halfedge_index(size_type(2 * e + 1))}) {
      if (t_.complex().is_border(g)) continue;
      const Halfedge_index h0 = t_.complex().halfedge(t_.face(g));
      visit(h0, point_on(layout(h0), side_of(h0, g), g.idx() % 2 == 0 ? j : n - 1 - j, n));
    }
  }

private:
  // Face f laid out from its first halfedge: corner i is the source of side i.
  const std::array<Vector_2<double>, 3>& layout(Halfedge_index h0) const { return layouts_[t_.face(h0).idx()]; }
  int side_of(Halfedge_index h0, Halfedge_index h) const { return h == h0 ? 0 : (h == t_.next(h0) ? 1 : 2); }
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

// The shortest edge path from `from` to `to` among the edges of the faces that
// the Steiner graph's shortest path crosses; the plain shortest edge path
// when k is 0. Empty when `to` cannot be reached.
template <class Tri>
std::vector<Halfedge_index> steiner_start_path(const Tri& t, Vertex_index from, Vertex_index to, unsigned k) {
  if (k == 0) return shortest_edge_path(t, from, to);
  const Steiner_graph<Tri> g(t, k);
  const std::size_t n = g.number_of_nodes();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n, std::size_t(-1));
  std::vector<Face_index> through(n);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[from.idx()] = 0;
  queue.emplace(0.0, std::size_t(from.idx()));
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == to.idx()) break;
    g.for_each_incidence(u, [&](Halfedge_index h0, const Vector_2<double>& p) {
      g.relax_face(h0, p, u, [&](std::size_t w, double length, Face_index f) {
        const double dw = d + length;
        if (dw < dist[w]) {
          dist[w] = dw;
          previous[w] = u;
          through[w] = f;
          queue.emplace(dw, w);
        }
      });
    });
  }
  if (!(dist[to.idx()] < std::numeric_limits<double>::infinity())) return {};
  std::vector<char> allowed(t.complex().edge_capacity(), 0);
  for (std::size_t v = to.idx(); v != from.idx(); v = previous[v]) {
    const Halfedge_index h0 = t.complex().halfedge(through[v]);
    for (const Halfedge_index h : {h0, t.next(h0), t.next(t.next(h0))}) allowed[h.idx() / 2] = 1;
  }
  std::vector<Halfedge_index> path = shortest_edge_path(t, from, to, &allowed);
  return path.empty() ? shortest_edge_path(t, from, to) : path;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_STEINER_START_PATH_H
