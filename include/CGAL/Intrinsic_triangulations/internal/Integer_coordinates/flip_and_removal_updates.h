// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_FLIP_AND_REMOVAL_UPDATES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_FLIP_AND_REMOVAL_UPDATES_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/Coordinate_state.h>

#include <algorithm>
#include <cstdint>
#include <limits>

// The closed-form updates of the integer coordinates by a flip
// (`Integer_coordinates::before_flip()`) and by the removal of a vertex
// (`before_remove_vertex()`). Insertions and splits are in
// `internal/Integer_coordinates_operations.h`.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The closed-form flip: T1 = (i,j,k) = face(h), T2 = (j,i,l) = face(twin).
template <class FT>
void update_flip(Integer_coordinates_state<FT>& s, const Delta_complex& dc, Edge_index e) {
  using Counts = typename Integer_coordinates_state<FT>::Counts;
  const Halfedge_index h = Delta_complex::halfedge(e), t = Delta_complex::opposite(h);
  const Halfedge_index h2 = dc.next(dc.next(h)), t2 = dc.next(dc.next(t));
  const Counts A = s.counts(dc, h), B = s.counts(dc, t);
  // Along ij from i: T1 has c_i = A.c[0], then A.e[2] fans from k; T2 has B.c[1], then B.e[2] fans from l.
  const std::int64_t a1 = A.c[0], ek = A.e[2], a2 = B.c[1], el = B.e[2];
  const std::int64_t overlap = (std::min)(a1 + ek, a2 + el) - (std::max)(a1, a2);
  std::int64_t nkl;
  if (overlap > 0) {
    nkl = -1;
  } else {
    nkl = A.c[2] + A.e[0] + A.e[1] + B.c[2] + B.e[0] + B.e[1] + (std::max)(std::int64_t(0), a1 - a2 - el) +
          (std::max)(std::int64_t(0), a2 - a1 - ek) + (s.n_[e.idx()] < 0 ? 1 : 0);
  }
  const Vertex_index k = dc.source(h2), l = dc.source(t2);
  // k -> l: after k -> i (h2), the k-fans reaching ij before the l-part (positions < a2).
  const std::int64_t r_kl =
      s.advance(s.r_[h2], s.shared01(h2) + (std::max)(std::int64_t(0), (std::min)(a1 + ek, a2) - a1), k);
  // l -> k: after l -> j (t2), the l-fans reaching ij beyond the k-part (positions >= a1 + ek).
  const std::int64_t r_lk =
      s.advance(s.r_[t2], s.shared01(t2) + (std::max)(std::int64_t(0), a2 + el - (std::max)(a2, a1 + ek)), l);
  if (nkl > std::numeric_limits<std::int32_t>::max())
    throw Intrinsic_error("Integer_coordinates: a normal coordinate exceeds 2^31 - 1");
  s.n_[e.idx()] = static_cast<std::int32_t>(nkl);
  s.crossing_total_ = -1;
  // After the flip, halfedge h runs l -> k and t runs k -> l.
  s.r_[h] = static_cast<std::int32_t>(r_lk);
  s.r_[t] = static_cast<std::int32_t>(r_kl);
  s.shared_[e.idx()] = nkl < 0 ? (s.input_direction(k, r_kl) ^ 1u) : null_index;
}

// Keeps the coordinates valid across the removal of vertex x (degree three, or a
// boundary vertex), before the complex changes.
template <class FT>
void update_before_remove_vertex(Integer_coordinates_state<FT>& s, const Delta_complex& dc, Vertex_index x) {
  s.crossing_total_ = -1;
  if (dc.is_border(x)) {
    if (dc.degree(x) == 2) {
      // An ear (x, v, y): with v inserted on the boundary, x, v and y are aligned
      // (flat up to rounding) and the side x -> y, which becomes a boundary edge,
      // runs along the input boundary edge that x -> v and v -> y ran along.
      const Halfedge_index b_in = dc.halfedge(x), b_out = dc.next(b_in);
      const Halfedge_index side = dc.next(Delta_complex::opposite(b_in));
      const Halfedge_index along = s.shared_input_halfedge(b_in);
      s.n_[side.idx() / 2] = -1;
      s.shared_[side.idx() / 2] = (side.idx() & 1u) ? (along.idx() ^ 1u) : along.idx();
      s.r_[side] = s.r_[b_in];
      s.r_[Delta_complex::opposite(side)] = s.r_[Delta_complex::opposite(b_out)];
      return;
    }
    // The boundary edges x-v and v-y merge into the edge of halfedge(v): the
    // interior halfedge v->x becomes y->x and takes the roundabout of y->v.
    const Halfedge_index b_in = dc.halfedge(x), b_out = dc.next(b_in);
    const Halfedge_index i_in = Delta_complex::opposite(b_out);
    const Halfedge_index a2 = Delta_complex::opposite(dc.next(i_in));
    const Halfedge_index o_in = dc.next(a2);
    s.r_[o_in] = s.r_[i_in];
    return;
  }
  // An interior vertex on an input edge whose two directions run along two
  // edges of one of its faces (v -> a and v -> b): then a, v, b are aligned
  // (the face is flat, only possible through rounded lengths) and after the
  // removal the input edge runs along the side a -> b, which becomes shared.
  if (s.nd(x) != 2) return;
  for (const Halfedge_index in : dc.halfedges_around_target(x)) {
    const Halfedge_index o = dc.next(in);               // v -> a
    const Halfedge_index back = dc.next(dc.next(o));    // b -> v
    if (s.n_[o.idx() / 2] < 0 && s.n_[back.idx() / 2] < 0) {
      const Halfedge_index side = dc.next(o);           // a -> b
      const Halfedge_index along = Delta_complex::opposite(s.shared_input_halfedge(o));  // a -> v direction
      s.n_[side.idx() / 2] = -1;
      s.shared_[side.idx() / 2] = (side.idx() & 1u) ? (along.idx() ^ 1u) : along.idx();
      s.r_[side] = s.r_[Delta_complex::opposite(o)];
      s.r_[Delta_complex::opposite(side)] = s.r_[back];
      return;
    }
  }
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_FLIP_AND_REMOVAL_UPDATES_H
