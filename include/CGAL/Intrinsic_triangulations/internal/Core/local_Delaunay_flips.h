// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LOCAL_DELAUNAY_FLIPS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LOCAL_DELAUNAY_FLIPS_H

// Lawson flipping seeded with a few edges (those around a local change),
// through the engine of internal/Core/Lawson_flips.h. `flip_to_Delaunay()`
// seeds with every edge, which costs O(E) per call: too much after each of
// thousands of insertions.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/Lawson_flips.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/reduce_vertex_degree.h>

#include <array>
#include <cstddef>
#include <optional>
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
    for (const Halfedge_index h : t_.halfedges_around_target(v)) push(Tri::edge(h));
  }
  // Queues the sides opposite v in the faces around v (its link).
  void push_link_of(Vertex_index v) {
    if (t_.complex().is_removed(v)) return;
    for (const Halfedge_index h : t_.halfedges_around_target(v))
      if (t_.face(h).is_valid()) push(Tri::edge(t_.prev(h)));
  }

  // Flips queued non-Delaunay edges (boundary and constrained ones never)
  // until the queue is empty; the faces of every flipped edge are appended to
  // `touched`. Returns the number of flips. An edge queued several times is
  // tested each time.
  std::size_t run(std::vector<Face_index>& touched) {
    const Delta_complex& dc = t_.complex();
    const auto is_fixed = [&](Edge_index e) {
      return dc.is_removed(e) || t_.is_boundary(e) || t_.is_constrained(e);
    };
    Edge_stack queue(stack_);
    const Flip_bound bound = Flip_bound::for_candidates(std::size_t(t_.number_of_edges()), "local Delaunay flipping");
    return run_Lawson_flips(t_, queue, is_fixed, bound,
                            [&](Halfedge_index h, Halfedge_index o, const std::array<Halfedge_index, 4>&) {
                              touched.push_back(t_.face(h));
                              touched.push_back(t_.face(o));
                            })
        .flips;
  }

private:
  Tri& t_;
  std::vector<Edge_index> stack_;
};

// Removes the flat interior vertex v (an inserted one). Its degree is first
// brought down to three by flipping spokes, always the flippable spoke whose
// far end has the smallest angle of the link (remove_vertex(), which then
// finds degree three, would rank them by spoke_flip_quality()): cutting the
// sharpest ear of the link first keeps the new faces away from slivers, whose
// areas the lengths no longer resolve, next to a straight vertex (a boundary
// vertex of angle pi, convex only by rounding). Returns whether v was
// removed; counts the flips.
template <class Tri>
bool remove_flat_vertex(Tri& t, Vertex_index v, std::size_t& flips) {
  if (t.is_boundary(v)) return false;
  const auto smallest_link_angle = [&t, v](Halfedge_index h, size_type) -> std::optional<double> {
    const Edge_index e = Tri::edge(h);
    if (t.source(h) == v || t.is_constrained(e) || !t.can_flip(e)) return std::nullopt;
    return -link_angle_at_source(t, h);
  };
  const Degree_reduction r = reduce_vertex_degree(t, v, 3, 4 * std::size_t(t.number_of_edges()) + 1,
                                                  smallest_link_angle, [&flips](Edge_index) { ++flips; });
  return r == Degree_reduction::reached && t.remove_vertex(v);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
