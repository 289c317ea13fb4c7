// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_FACE_UNFOLDING_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_FACE_UNFOLDING_H

// Faces of a Delta_complex with lengths per edge laid out in the plane and
// unfolded across their edges, in the number type of the lengths (exact with
// exact types): the layouts along the traces of the integer coordinates.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>

#include <array>
#include <deque>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// A face laid out in the plane: its corners in the face's order
// source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f))).
template <class FT>
struct Laid_out_face {
  Face_index face{};
  std::array<Vector_2<FT>, 3> corner{};
  std::array<Halfedge_index, 3> side{};  // side[k] runs corner[k] -> corner[k+1]

  int index_of(Halfedge_index h) const {
    for (int k = 0; k < 3; ++k)
      if (side[k] == h) return k;
    return -1;
  }
  // Barycentric coordinates of X (unnormalized areas, then normalized).
  std::array<FT, 3> barycentric(const Vector_2<FT>& X) const {
    return internal::barycentric<Barycentric_formula::areas_at_point_over_their_sum>(corner, X);
  }
};

// Face f laid out with source(halfedge(f)) at the origin and its target on the
// positive x axis; `len` gives the length of each edge by its index.
template <class FT, class Lengths>
Laid_out_face<FT> lay_out_face(const Delta_complex& dc, const Lengths& len, Face_index f) {
  Laid_out_face<FT> L;
  L.face = f;
  L.side[0] = dc.halfedge(f);
  L.side[1] = dc.next(L.side[0]);
  L.side[2] = dc.next(L.side[1]);
  const FT& l0 = len[L.side[0].idx() / 2];
  L.corner[0] = Vector_2<FT>{FT(0), FT(0)};
  L.corner[1] = Vector_2<FT>{l0, FT(0)};
  L.corner[2] = apex_left_of<Base_frame::stored_length>(L.corner[0], L.corner[1], l0, len[L.side[2].idx() / 2],
                                                        len[L.side[1].idx() / 2]);
  return L;
}

// The face across side g of `cur` (g a halfedge of cur.face, its side k),
// laid out so that it shares the side with `cur`.
template <class FT, class Lengths>
Laid_out_face<FT> unfold_across(const Delta_complex& dc, const Lengths& len, const Laid_out_face<FT>& cur,
                                Halfedge_index g, int k) {
  const Halfedge_index o = Delta_complex::opposite(g);
  Laid_out_face<FT> L;
  L.face = dc.face(o);
  L.side[0] = dc.halfedge(L.face);
  L.side[1] = dc.next(L.side[0]);
  L.side[2] = dc.next(L.side[1]);
  const int j = L.index_of(o);
  const Vector_2<FT> B = cur.corner[(k + 1) % 3], A = cur.corner[k];  // o runs B -> A
  L.corner[j] = B;
  L.corner[(j + 1) % 3] = A;
  L.corner[(j + 2) % 3] = apex_left_of<Base_frame::stored_length>(B, A, len[o.idx() / 2],
                                                                  len[L.side[(j + 2) % 3].idx() / 2],
                                                                  len[L.side[(j + 1) % 3].idx() / 2]);
  return L;
}

// The faces reached from `start` laid out breadth first: `start` by lay_out_face(), then across side k of each
// laid-out face into the face of its opposite o, if that face is not laid out yet and `may_cross(o)`; `record(L)`
// sees every face laid out, in that order.
template <class FT, class Lengths, class MayCross, class Record>
void unfold_breadth_first(const Delta_complex& dc, const Lengths& len, Face_index start, MayCross&& may_cross,
                          Record&& record) {
  std::vector<unsigned char> done(dc.face_capacity(), 0);
  std::deque<Laid_out_face<FT>> queue;
  queue.push_back(lay_out_face<FT>(dc, len, start));
  done[start.idx()] = 1;
  record(queue.back());
  while (!queue.empty()) {
    const Laid_out_face<FT> cur = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k) {
      const Halfedge_index o = Delta_complex::opposite(cur.side[k]);
      if (dc.is_border(o) || done[dc.face(o).idx()] || !may_cross(o)) continue;
      done[dc.face(o).idx()] = 1;
      queue.push_back(unfold_across<FT>(dc, len, cur, cur.side[k], k));
      record(queue.back());
    }
  }
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEOMETRY_FACE_UNFOLDING_H
