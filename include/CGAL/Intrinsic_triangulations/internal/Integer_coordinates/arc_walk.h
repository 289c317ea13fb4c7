// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_ARC_WALK_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_ARC_WALK_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/Coordinate_state.h>

#include <cstdint>

// The walk of an input edge through the intrinsic faces, from one of its
// crossings with an intrinsic edge to the vertex where it ends, read from the
// normal coordinates and roundabouts alone (`crossing_input_halfedge()`).

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// Whether an arc walk of `steps` steps can only be an endless one (inconsistent
// coordinates): an input edge passes each crossing once, so a walk is bounded by
// the number of crossings. That number costs a pass over all edges and changes
// with every operation, so it is computed only once a walk gets long: computing
// it for every walk made each insertion with integer coordinates O(E).
template <class FT>
bool walk_too_long(const Integer_coordinates_state<FT>& s, const Delta_complex& dc, std::int64_t steps) {
  if (steps < 1024) return false;
  if (s.crossing_total_ < 0) {
    std::int64_t total = 0;
    for (const Edge_index e : dc.edges()) total += s.npos(e);
    s.crossing_total_ = total;
  }
  return steps >= s.crossing_total_ + 8;
}

// Follows the input edge through crossing p of x into face(x) up to the vertex where it ends.
template <class FT>
Halfedge_index follow_arc(const Integer_coordinates_state<FT>& s, const Delta_complex& dc, Halfedge_index x,
                          std::int64_t p) {
  using Counts = typename Integer_coordinates_state<FT>::Counts;
  if (dc.is_border(x)) {
    const std::int64_t n = s.npos(Delta_complex::edge(x));
    return Delta_complex::opposite(follow_arc(s, dc, Delta_complex::opposite(x), n - 1 - p));
  }
  for (std::int64_t step = 0; !walk_too_long(s, dc, step); ++step) {
    const Counts F = s.counts(dc, x);
    if (p < 0 || p >= F.n[0]) throw Intrinsic_error("Integer_coordinates: crossing index out of range");
    const Halfedge_index nx = dc.next(x), px = dc.next(nx);
    if (p < F.c[0]) {
      x = Delta_complex::opposite(px);
    } else if (p < F.c[0] + F.e[2]) {
      const Vertex_index k = dc.source(px);
      const std::int64_t m = s.wrap(s.r_[px] + s.shared01(px) + (p - F.c[0]), k);
      if (s.nd(k) <= 0) throw Intrinsic_error("Integer_coordinates: an arc ends at a vertex without input directions");
      return Delta_complex::opposite(s.input_direction(k, m));
    } else {
      const std::int64_t from_j = F.n[0] - 1 - p;
      x = Delta_complex::opposite(nx);
      p = F.n[1] - 1 - from_j;
    }
    if (dc.is_border(x)) throw Intrinsic_error("Integer_coordinates: an arc reaches the boundary");
  }
  throw Intrinsic_error("Integer_coordinates: an arc does not end (inconsistent coordinates)");
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_ARC_WALK_H
