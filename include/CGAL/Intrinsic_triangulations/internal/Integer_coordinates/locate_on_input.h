// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_LOCATE_ON_INPUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_LOCATE_ON_INPUT_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/Coordinate_state.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/trace_over_input.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/normal_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/normal_coordinates_geometry.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

// Where a point of an intrinsic face lies on the input (`Integer_coordinates::
// to_input()`, and the location of a vertex to insert): the region of the face's
// arc arrangement that contains it, then the input face of that region, from
// the trace of a side of the region.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// A point of an intrinsic face: its input location, the region of the face's
// arcs that contains it, and the arc counts of the face.
template <class FT>
struct Face_point_data {
  Input_location<FT> location;
  Face_region region;
  Face_counts counts;
};

// The input face and position of a point given in the frame of the intrinsic halfedge
// `side` (X = S + alpha (T - S) + beta perp(T - S)), in the piece of its trace after m crossings.
template <class Trace, class FT, class Tri>
Input_location<FT> locate_near_side(const Integer_coordinates_state<FT>& st, const Tri& t, Halfedge_index side,
                                    std::int64_t m, const FT& alpha, const FT& beta) {
  using Location = Input_location<FT>;
  using Vec = Vector_2<FT>;
  using Face_layout = Laid_out_face<FT>;
  Trace tr;
  internal::Trace_geometry<FT> geo;
  trace_with_layout(st, t, side, tr, geo);
  Face_layout L;
  if (tr.shared_input_halfedge.is_valid()) {
    const Halfedge_index g = tr.shared_input_halfedge;
    L = internal::lay_out_face<FT>(st.in().complex, st.in().length, st.in().complex.face(g));
    const int k = L.index_of(g);
    const FT t0 = param_along(st, t.complex().source(side), g, true);
    const FT t1 = param_along(st, t.complex().target(side), g, false);
    geo.S = (FT(1) - t0) * L.corner[k] + t0 * L.corner[(k + 1) % 3];
    geo.T = (FT(1) - t1) * L.corner[k] + t1 * L.corner[(k + 1) % 3];
  } else {
    L = geo.faces[std::size_t(m)];
  }
  const Vec d = geo.T - geo.S;
  const Vec X = geo.S + alpha * d + beta * perp(d);
  return Location::in_face(L.face, clamp_to_simplex(L.barycentric(X)));
}

// Region of the point of normalized barycentric coordinates b in intrinsic face f, and its input location.
template <class Trace, class FT, class Tri>
Face_point_data<FT> locate_in_face(const Integer_coordinates_state<FT>& st, const Tri& t, Face_index f,
                                   std::array<FT, 3> b) {
  using Vec = Vector_2<FT>;
  using Counts = Face_counts;
  using Region = Face_region;
  using Crossing = Input_edge_crossing<FT>;
  const Delta_complex& dc = t.complex();
  const FT s = b[0] + b[1] + b[2];
  for (FT& x : b) x = x / s;
  const std::array<Halfedge_index, 3> hs{dc.halfedge(f), dc.next(dc.halfedge(f)), dc.next(dc.next(dc.halfedge(f)))};
  Face_point_data<FT> out;
  out.counts = st.counts(dc, hs[0]);
  const Counts& F = out.counts;
  // The intrinsic layout of f and the point.
  const FT l0 = t.length(hs[0]);
  std::array<Vec, 3> P{Vec{FT(0), FT(0)}, Vec{l0, FT(0)}, Vec{}};
  P[2] = internal::apex_left_of<internal::Base_frame::stored_length>(P[0], P[1], l0, t.length(hs[2]), t.length(hs[1]));
  const Vec X = point_at(P, b);
  for (int k = 0; k < 3; ++k)
    if (b[k] == FT(1)) { out.location = st.loc_[dc.source(hs[k]).idx()]; out.region.corner = -2; return out; }
  // Crossing points of the sides, from their traces.
  std::array<std::vector<Vec>, 3> Q;
  for (int k = 0; k < 3; ++k) {
    if (F.n[k] == 0) continue;
    const Trace tr = trace_over_input<Trace>(st, t, hs[k]);
    for (const Crossing& c : tr.crossings)
      Q[k].push_back((FT(1) - c.t_intrinsic) * P[k] + c.t_intrinsic * P[(k + 1) % 3]);
  }
  const auto sgn = [](const FT& x) { return x > FT(0) ? 1 : (x < FT(0) ? -1 : 0); };
  Region r;
  for (int k = 0; k < 3 && r.corner < 0; ++k) {
    std::int64_t beyond = 0;
    for (std::int64_t a = 0; a < F.c[k]; ++a) {
      const Vec A = Q[k][std::size_t(a)], B = Q[(k + 2) % 3][std::size_t(F.n[(k + 2) % 3] - 1 - a)];
      const int sx = sgn(cross(B - A, X - A)), sc = sgn(cross(B - A, P[k] - A));
      if (sx != sc) ++beyond;
    }
    if (beyond < F.c[k]) { r.corner = k; r.level = beyond; }
  }
  if (r.corner < 0 && F.fan >= 0) {
    const int k = F.fan, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    std::int64_t sub = 0;
    for (std::int64_t q = 0; q < F.e[k]; ++q) {
      const Vec A = Q[k1][std::size_t(F.c[k1] + q)];
      const int sx = sgn(cross(A - P[k], X - P[k])), s2 = sgn(cross(A - P[k], P[k2] - P[k]));
      if (sx == s2) ++sub;
    }
    r.sub = sub;
  }
  out.region = r;
  // The side and interval of that region; X in the frame of the side.
  int side = 0;
  std::int64_t m = F.c[0];
  if (r.corner >= 0) { side = r.corner; m = r.level; }
  else if (F.fan >= 0) { side = (F.fan + 1) % 3; m = F.c[side] + r.sub; }
  const Vec A = P[side], B = P[(side + 1) % 3], ab = B - A;
  const FT ab2 = dot(ab, ab);
  const FT alpha = dot(X - A, ab) / ab2, beta = cross(ab, X - A) / ab2;
  out.location = locate_near_side<Trace>(st, t, hs[side], m, alpha, beta);
  return out;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_LOCATE_ON_INPUT_H
