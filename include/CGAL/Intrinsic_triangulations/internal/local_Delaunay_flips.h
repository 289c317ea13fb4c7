// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_LOCAL_DELAUNAY_FLIPS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_LOCAL_DELAUNAY_FLIPS_H

// Lawson flipping seeded with a few edges (those around a local change),
// through the triangulation's public operations only, so that every flip is
// heard by the correspondence policy. `flip_to_Delaunay()` seeds with every
// edge, which costs O(E) per call: too much after each of thousands of
// insertions.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class Tri>
class Local_Delaunay_flipper {
public:
  explicit Local_Delaunay_flipper(Tri& t) : t_(t) {}

  // Queues edge e (if live).
  void push(Edge_index e) {
    if (e.is_valid() && !t_.complex().is_removed(e)) stack_.push_back(e);
  }
  // Queues every edge with an end at v.
  void push_edges_around(Vertex_index v) {
    if (t_.complex().is_removed(v)) return;
    const Halfedge_index h0 = t_.halfedge(v);
    Halfedge_index h = h0;
    do {
      push(Tri::edge(h));
      h = t_.complex().next_around_target(h);
    } while (h != h0);
  }
  // Queues the sides opposite v in the faces around v (its link).
  void push_link_of(Vertex_index v) {
    if (t_.complex().is_removed(v)) return;
    const Halfedge_index h0 = t_.halfedge(v);
    Halfedge_index h = h0;
    do {
      if (t_.face(h).is_valid()) push(Tri::edge(t_.prev(h)));
      h = t_.complex().next_around_target(h);
    } while (h != h0);
  }

  // Flips queued non-Delaunay edges (boundary and constrained ones never)
  // until the queue is empty; the faces of every flipped edge are appended to
  // `touched`. Returns the number of flips.
  std::size_t run(std::vector<Face_index>& touched) {
    std::size_t flips = 0;
    const std::size_t bound = 1000 * (std::size_t(t_.number_of_edges()) + 10);
    while (!stack_.empty()) {
      const Edge_index e = stack_.back();
      stack_.pop_back();
      if (t_.complex().is_removed(e) || t_.is_boundary(e) || t_.is_constrained(e) || t_.is_Delaunay(e)) continue;
      if (!t_.can_flip(e)) continue;  // only with inexact predicates: a non-Delaunay edge's diamond is convex
      t_.flip_unchecked(e);
      t_.make_flipped_edge_Delaunay(e);
      if (++flips > bound) throw Non_termination("local Delaunay flipping exceeded " + std::to_string(bound) + " flips");
      const Halfedge_index h = Tri::halfedge(e), o = Tri::opposite(h);
      touched.push_back(t_.face(h));
      touched.push_back(t_.face(o));
      for (const Halfedge_index g : {t_.next(h), t_.prev(h), t_.next(o), t_.prev(o)}) stack_.push_back(Tri::edge(g));
    }
    return flips;
  }

private:
  Tri& t_;
  std::vector<Edge_index> stack_;
};

// Removes the flat interior vertex v (an inserted one). Its degree is first
// brought down to three by flipping spokes, always the flippable spoke whose
// far end has the smallest diamond angle: the core remove_vertex() flips the
// first flippable spoke, which next to a straight vertex (a boundary vertex
// of angle pi, convex only by rounding) makes a face of nearly zero area
// whose area the lengths no longer resolve. Returns whether v was removed;
// counts the flips.
template <class Tri>
bool remove_flat_vertex(Tri& t, Vertex_index v, std::size_t& flips) {
  if (t.is_boundary(v)) return false;
  for (std::size_t guard = 0; t.degree(v) > 3; ++guard) {
    if (guard > 4 * std::size_t(t.number_of_edges())) return false;
    Edge_index best;
    double best_angle = 0;
    const Halfedge_index h0 = t.halfedge(v);
    Halfedge_index h = h0;
    do {
      // h runs p -> v; the diamond angle at p is the sum of the corners at p of face(h) and face(opposite(h)).
      const Edge_index e = Tri::edge(h);
      if (t.source(h) != v && !t.is_constrained(e) && t.can_flip(e)) {
        const Halfedge_index o = Tri::opposite(h);
        const double angle_p = t.corner_angle(t.prev(h)) + t.corner_angle(o);
        if (!best.is_valid() || angle_p < best_angle) { best = e; best_angle = angle_p; }
      }
      h = t.complex().next_around_target(h);
    } while (h != h0);
    if (!best.is_valid()) return false;
    t.flip_unchecked(best);
    ++flips;
  }
  return t.remove_vertex(v);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
