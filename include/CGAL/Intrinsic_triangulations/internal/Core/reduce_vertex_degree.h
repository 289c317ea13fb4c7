// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_REDUCE_VERTEX_DEGREE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_REDUCE_VERTEX_DEGREE_H

// The first step of a vertex removal: flipping spokes of the vertex until it
// has degree three (a degree-three vertex is removed by merging its faces) or,
// on the boundary, two (an ear). The loop is one; which spoke to flip is the
// caller's: Intrinsic_triangulation::remove_vertex() ranks by
// spoke_flip_quality(), the flat-vertex removal of refinement and the
// simplifier take the smallest angle of the link at the spoke's far end.

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

enum class Degree_reduction {
  reached,             // v has the target degree (or less)
  no_flippable_spoke,  // the ranking found no spoke to flip
  out_of_flips         // max_flips flips did not reach it
};

// Flips spokes of v until its degree is at most target_degree, at most
// max_flips of them. Before each flip, `rank(h, degree)` is asked of every
// halfedge h (p -> v) around v (of degree `degree`), from halfedge(v): it
// gives a key (the largest wins, the first of equal keys) or nothing for a
// spoke not to flip. `on_flip(e)` is told of each flipped spoke.
template <class Tri, class Rank, class OnFlip>
Degree_reduction reduce_vertex_degree(Tri& t, Vertex_index v, size_type target_degree, std::size_t max_flips,
                                      const Rank& rank, const OnFlip& on_flip) {
  for (std::size_t flips = 0;; ++flips) {
    const size_type degree = t.degree(v);
    if (degree <= target_degree) return Degree_reduction::reached;
    if (flips == max_flips) return Degree_reduction::out_of_flips;
    Edge_index best;
    double best_key = 0;
    for (const Halfedge_index h : t.halfedges_around_target(v)) {
      const std::optional<double> key = rank(h, degree);
      if (key && (!best.is_valid() || *key > best_key)) {
        best = Tri::edge(h);
        best_key = *key;
      }
    }
    if (!best.is_valid()) return Degree_reduction::no_flippable_spoke;
    t.flip_unchecked(best);
    on_flip(best);
  }
}

// The angle of v's link at p = source(h), for the spoke h (p -> v): the
// corners at p of face(h) and face(opposite(h)). Cutting off the link's
// smallest angle first keeps the new triangles away from slivers.
template <class Tri>
double link_angle_at_source(const Tri& t, Halfedge_index h) {
  return t.corner_angle(t.prev(h)) + t.corner_angle(Tri::opposite(h));
}

// Shape quality in [0, 1] of a triangle of sides a, b, c (1: equilateral),
// 0 if it fails the strict triangle inequality.
template <class Traits, class FT>
double triangle_quality(const FT& a, const FT& b, const FT& c) {
  if (!Traits::strict_triangle_inequality(a, b, c)) return 0;
  const double da = Traits::to_double(a), db = Traits::to_double(b), dc = Traits::to_double(c);
  const double q = 4 * std::sqrt(3.0) * Traits::to_double(Traits::area(a, b, c)) / (da * da + db * db + dc * dc);
  return q > 0 ? q : std::numeric_limits<double>::min();
}

// remove_vertex()'s score for flipping the spoke h (p -> v) of v, flippable:
// 0 when the ear (x, p, y) it cuts off (x, y: p's neighbours in the link)
// would be invalid, or when `last` (v interior of degree four) and the
// triangle (x, y, w) v's removal then leaves (w: the fourth link vertex) would
// be; otherwise the worst quality of the faces that outlive v (the ear, and
// the last triangle), plus 1 when the face (y, v, x) is valid too. Faces at v
// disappear with v, so a flat one is allowed (v may lie on the segment x y),
// but ranked after the flips that keep every face valid.
template <class Tri>
double spoke_flip_quality(const Tri& t, Halfedge_index h, bool last) {
  using Traits = typename Tri::Traits_type;
  using FT = typename Tri::FT;
  const Halfedge_index o = Tri::opposite(h);
  const FT l = Traits::flipped_length(t.length(h), t.length(t.next(h)), t.length(t.prev(h)), t.length(t.next(o)),
                                      t.length(t.prev(o)));
  double q = triangle_quality<Traits>(l, t.length(t.prev(h)), t.length(t.next(o)));
  if (q == 0) return 0;
  if (last) {
    const Halfedge_index wx = t.prev(Tri::opposite(t.next(h))), yw = t.next(Tri::opposite(t.prev(o)));
    q = (std::min)(q, triangle_quality<Traits>(l, t.length(wx), t.length(yw)));
    if (q == 0) return 0;
  }
  const double at_v = triangle_quality<Traits>(l, t.length(t.prev(o)), t.length(t.next(h)));
  return at_v > 0 ? 1 + (std::min)(q, at_v) : q;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
