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

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
