// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_NORMAL_COORDINATES_GEOMETRY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_NORMAL_COORDINATES_GEOMETRY_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/length_formulas.h>

#include <array>
#include <utility>
#include <vector>

// Plane geometry of traces: input faces laid out (unfolded) along an intrinsic
// edge, in the number type of the traits.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class FT>
struct Vec2 {
  FT x{0}, y{0};
  friend Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(const FT& s, const Vec2& a) { return {s * a.x, s * a.y}; }
};
template <class FT> FT cross(const Vec2<FT>& a, const Vec2<FT>& b) { return a.x * b.y - a.y * b.x; }
template <class FT> FT dot(const Vec2<FT>& a, const Vec2<FT>& b) { return a.x * b.x + a.y * b.y; }
template <class FT> Vec2<FT> perp(const Vec2<FT>& a) { return {-a.y, a.x}; }  // counterclockwise quarter turn

// The apex C on the left of P->Q with |PC| = to_p, |QC| = to_q; |PQ| = base.
template <class FT>
Vec2<FT> apex_left(const Vec2<FT>& P, const Vec2<FT>& Q, const FT& base, const FT& to_p, const FT& to_q) {
  const std::pair<FT, FT> xy = apex_position(base, to_p, to_q, true);
  const Vec2<FT> ex = (FT(1) / base) * (Q - P);
  return P + xy.first * ex + xy.second * perp(ex);
}

// An input face laid out in the plane: its corners in the face's order
// source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f))).
template <class FT>
struct Laid_out_face {
  Face_index face{};
  std::array<Vec2<FT>, 3> corner{};
  std::array<Halfedge_index, 3> side{};  // side[k] runs corner[k] -> corner[k+1]

  int index_of(Halfedge_index h) const {
    for (int k = 0; k < 3; ++k)
      if (side[k] == h) return k;
    return -1;
  }
  // Barycentric coordinates of X (unnormalized areas, then normalized).
  std::array<FT, 3> barycentric(const Vec2<FT>& X) const {
    const FT a0 = cross(corner[1] - X, corner[2] - X), a1 = cross(corner[2] - X, corner[0] - X),
             a2 = cross(corner[0] - X, corner[1] - X);
    const FT s = a0 + a1 + a2;
    return {a0 / s, a1 / s, a2 / s};
  }
};

template <class FT, class Lengths>
Laid_out_face<FT> lay_out_face(const Delta_complex& dc, const Lengths& len, Face_index f) {
  Laid_out_face<FT> L;
  L.face = f;
  L.side[0] = dc.halfedge(f);
  L.side[1] = dc.next(L.side[0]);
  L.side[2] = dc.next(L.side[1]);
  const FT& l0 = len[L.side[0].idx() / 2];
  L.corner[0] = Vec2<FT>{FT(0), FT(0)};
  L.corner[1] = Vec2<FT>{l0, FT(0)};
  L.corner[2] = apex_left(L.corner[0], L.corner[1], l0, len[L.side[2].idx() / 2], len[L.side[1].idx() / 2]);
  return L;
}

// The face across side g of `cur` (g a halfedge of cur.face), laid out so that
// it shares the side with `cur`.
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
  const Vec2<FT> B = cur.corner[(k + 1) % 3], A = cur.corner[k];  // o runs B -> A
  L.corner[j] = B;
  L.corner[(j + 1) % 3] = A;
  L.corner[(j + 2) % 3] = apex_left(B, A, len[o.idx() / 2], len[L.side[(j + 2) % 3].idx() / 2],
                                    len[L.side[(j + 1) % 3].idx() / 2]);
  return L;
}

// The layout along one trace: the input faces between consecutive crossings
// (faces[p] holds the piece before crossing p, faces.back() the last piece),
// the ends S and T of the straight segment.
template <class FT>
struct Trace_geometry {
  std::vector<Laid_out_face<FT>> faces;
  Vec2<FT> S, T;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_NORMAL_COORDINATES_GEOMETRY_H
