// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_TRACE_OVER_INPUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_TRACE_OVER_INPUT_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/Coordinate_state.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/arc_walk.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/normal_coordinates_geometry.h>

#include <cstddef>
#include <cstdint>

// The trace of an intrinsic edge over the input (`Integer_coordinates::trace()`,
// `length_on_input()`): the input edges it crosses, from the arc walks, and the
// input faces between them laid out in the plane with the input lengths, in
// which the straight segment between its ends gives the crossing parameters.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The input face of the wedge right after intrinsic halfedge h at its source (h not shared),
// as the input halfedge leaving the source vertex into that face (null for a face location).
template <class FT>
Halfedge_index wedge_halfedge(const Integer_coordinates_state<FT>& s, const Delta_complex& dc, Halfedge_index h) {
  const Vertex_index v = dc.source(h);
  const std::int64_t d = s.nd(v);
  if (d == 0) return Halfedge_index();
  return s.input_direction(v, s.wrap(s.r_[h] - 1, v));
}

// Position of intrinsic vertex v (source of h if at_source, else target) in the laid-out input face L.
template <class FT>
Vector_2<FT> vertex_position(const Integer_coordinates_state<FT>& s, const Delta_complex& dc, Halfedge_index h,
                         bool at_source, const Laid_out_face<FT>& L) {
  using Location = typename Integer_coordinates_state<FT>::Location;
  const Halfedge_index hv = at_source ? h : Delta_complex::opposite(h);
  const Vertex_index v = dc.source(hv);
  const Location& l = s.loc_[v.idx()];
  if (l.is_face()) {
    if (l.face != L.face) throw Intrinsic_error("Integer_coordinates: a vertex location is not in the traced face");
    return l.barycentric[0] * L.corner[0] + l.barycentric[1] * L.corner[1] + l.barycentric[2] * L.corner[2];
  }
  // The input direction that opens the wedge of hv: a side of L leaving v.
  const Halfedge_index w = wedge_halfedge(s, dc, hv);
  const int k = L.index_of(w);
  if (k < 0) throw Intrinsic_error("Integer_coordinates: a vertex is not on the traced face");
  if (l.is_vertex()) return L.corner[k];
  // On an input edge: w is g or opposite(g); the point at its parameter along w.
  const FT tw = (w == l.halfedge) ? l.t : FT(1) - l.t;
  return (FT(1) - tw) * L.corner[k] + tw * L.corner[(k + 1) % 3];
}

// The input face where the intrinsic halfedge h starts (h not shared, no crossing needed).
template <class FT>
Face_index start_face(const Integer_coordinates_state<FT>& s, const Delta_complex& dc, Halfedge_index h) {
  using Location = typename Integer_coordinates_state<FT>::Location;
  const Vertex_index v = dc.source(h);
  const Location& l = s.loc_[v.idx()];
  if (l.is_face()) return l.face;
  return s.in().complex.face(wedge_halfedge(s, dc, h));
}

template <class FT> FT clamp01(const FT& x) { return x < FT(0) ? FT(0) : (x > FT(1) ? FT(1) : x); }

// Fills `tr` (an `Integer_coordinates::Intrinsic_edge_trace`) with the trace of
// intrinsic halfedge h and `geo` with its layout.
template <class FT, class Tri, class Trace>
void trace_with_layout(const Integer_coordinates_state<FT>& s, const Tri& t, Halfedge_index h, Trace& tr,
                       Trace_geometry<FT>& geo) {
  using Vec = Vector_2<FT>;
  using Face_layout = Laid_out_face<FT>;
  const Delta_complex& dc = t.complex();
  tr.halfedge = h;
  tr.source = s.loc_[dc.source(h).idx()];
  tr.target = s.loc_[dc.target(h).idx()];
  tr.crossings.clear();
  geo.faces.clear();
  const std::int64_t n = s.n_[h.idx() / 2];
  if (n < 0) {
    tr.shared_input_halfedge = s.shared_input_halfedge(h);
    return;
  }
  tr.crossings.resize(std::size_t(n));
  for (std::int64_t p = 0; p < n; ++p) tr.crossings[p].input_halfedge = follow_arc(s, dc, h, p);
  Face_layout L = internal::lay_out_face<FT>(s.in().complex, s.in().length, start_face(s, dc, h));
  if (n > 0 && s.in().complex.face(tr.crossings[0].input_halfedge) != L.face)
    throw Intrinsic_error("Integer_coordinates: the first crossing is not on the start face");
  geo.S = vertex_position(s, dc, h, true, L);
  geo.faces.push_back(L);
  for (std::int64_t p = 0; p < n; ++p) {
    const Halfedge_index g = tr.crossings[p].input_halfedge;
    const int k = geo.faces.back().index_of(g);
    if (k < 0) throw Intrinsic_error("Integer_coordinates: consecutive crossings do not share an input face");
    geo.faces.push_back(internal::unfold_across<FT>(s.in().complex, s.in().length, geo.faces.back(), g, k));
  }
  geo.T = vertex_position(s, dc, h, false, geo.faces.back());
  const Vec d = geo.T - geo.S;
  for (std::int64_t p = 0; p < n; ++p) {
    const Face_layout& F = geo.faces[std::size_t(p)];
    const int k = F.index_of(tr.crossings[p].input_halfedge);
    const Vec A = F.corner[k], B = F.corner[(k + 1) % 3];
    const Vec ab = B - A;
    const FT den = cross(d, ab);
    FT u = den == FT(0) ? FT(0) : cross(A - geo.S, ab) / den;
    FT w = den == FT(0) ? FT(0) : cross(A - geo.S, d) / den;
    tr.crossings[p].t_intrinsic = clamp01(u);
    tr.crossings[p].t_input = clamp01(w);
  }
}

// The trace of intrinsic halfedge h, without its layout.
template <class Trace, class FT, class Tri>
Trace trace_over_input(const Integer_coordinates_state<FT>& s, const Tri& t, Halfedge_index h) {
  Trace tr;
  Trace_geometry<FT> g;
  trace_with_layout(s, t, h, tr, g);
  return tr;
}

// The parameter along input halfedge g of intrinsic vertex v lying on g's edge (or at an
// end: the source end when at_source, which decides for a loop).
template <class FT>
FT param_along(const Integer_coordinates_state<FT>& s, Vertex_index v, Halfedge_index g, bool at_source) {
  using Location = typename Integer_coordinates_state<FT>::Location;
  const Location& l = s.loc_[v.idx()];
  if (l.is_edge()) return l.halfedge == g ? l.t : FT(1) - l.t;
  if (s.in().complex.source(g) == s.in().complex.target(g)) return at_source ? FT(0) : FT(1);
  return l.vertex == s.in().complex.source(g) ? FT(0) : FT(1);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_TRACE_OVER_INPUT_H
