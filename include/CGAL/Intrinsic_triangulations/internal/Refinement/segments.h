// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_SEGMENTS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_SEGMENTS_H

// The segments of a refinement: the edges it must keep (boundary and
// constrained ones), which it splits instead of crossing, and their vertices,
// which neither refinement nor smoothing moves.

#include <CGAL/Intrinsic_triangulations/Index_types.h>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class Tri>
bool is_segment(const Tri& t, Edge_index e) {
  return t.is_boundary(e) || t.is_constrained(e);
}

template <class Tri>
bool is_segment_vertex(const Tri& t, Vertex_index v) {
  if (t.is_boundary(v)) return true;
  for (const Halfedge_index h : t.halfedges_around_target(v))
    if (t.is_constrained(Tri::edge(h))) return true;
  return false;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_SEGMENTS_H
