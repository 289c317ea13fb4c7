// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_DOUBLE_SEAM_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_DOUBLE_SEAM_H

// The lengths of the seam of a disk's double in the current flat metric. The
// seam is the fixed set of the swap of the copies; in a triangulation the
// swap maps to itself, a seam segment from boundary vertex a to the next, b,
// is either an edge a-b whose two faces are mirror images, or leaves a
// through a face (a, p, p'), p' the mirror of p, bisecting its angle at a: a
// face the seam enters at a is mapped to itself. From there it is a straight
// line (a tie of the Delaunay condition may have made the faces beyond
// asymmetric).

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/disk_double.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

template <class Real>
struct Seam_point {
  Real x, y;
  Seam_point operator-(const Seam_point& q) const { return {x - q.x, y - q.y}; }
};
template <class Real>
Real cross(const Seam_point<Real>& a, const Seam_point<Real>& b) {
  return a.x * b.y - a.y * b.x;
}
// The third corner of a triangle on segment S-T (of length e) with the
// distances a from S and c from T: to the left of S -> T, or to the right.
template <class Real>
Seam_point<Real> apex(const Seam_point<Real>& S, const Seam_point<Real>& T, const Real& e, const Real& a,
                      const Real& c, bool right) {
  using std::sqrt;
  const Real ux = (T.x - S.x) / e, uy = (T.y - S.y) / e;
  const Real along = (a * a - c * c + e * e) / (Real(2) * e);
  const Real h2 = a * a - along * along;
  const Real h = h2 > Real(0) ? sqrt(h2) : Real(0);
  const Real nx = right ? uy : -uy, ny = right ? -ux : ux;
  return {S.x + along * ux + h * nx, S.y + along * uy + h * ny};
}

// The log of the length of each seam segment of `D` in the current metric of
// `P` (a triangulation of the double), in the order of `D.seam_edges`.
// Returns false, leaving `log_L` partly written, if a segment is neither an
// edge nor a crossing of one mirror edge (a triangulation not symmetric under
// the swap).
template <class Real>
bool seam_log_lengths(const Penner_triangulation<Real>& P, const Disk_double& D, std::vector<Real>& log_L) {
  using std::log;
  using std::sqrt;
  using std::exp;
  using std::abs;
  using Point = Seam_point<Real>;
  const Delta_complex& dc = P.complex();
  const std::size_t n = D.seam_vertices.size();
  log_L.assign(n, Real(0));
  const auto third = [&](Halfedge_index g) { return dc.target(dc.next(g)); };
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex_index a = D.seam_vertices[i], b = D.seam_vertices[(i + 1) % n];
    bool found = false;
    for (const Halfedge_index in : dc.halfedges_around_target(a)) {
      const Halfedge_index g = Delta_complex::opposite(in);  // leaves a
      if (dc.target(g) != b) continue;
      if (D.mirror_vertex[third(g).idx()] == third(Delta_complex::opposite(g))) {
        log_L[i] = P.current_log_length(g);
        found = true;
        break;
      }
    }
    for (const Halfedge_index in : dc.halfedges_around_target(a)) {
      if (found) break;
      const Halfedge_index g = Delta_complex::opposite(in);  // a -> p in face (a, p, q)
      const Halfedge_index pq = dc.next(g);
      if (D.mirror_vertex[dc.target(g).idx()] != dc.target(pq)) continue;
      const Real s = P.current_log_length(pq);
      const auto len = [&](Halfedge_index h) { return exp(P.current_log_length(h) - s); };
      // The seam bisects the angle of (a, p, p') at a: from a to the middle of
      // p-p', then straight on, unfolding the faces it crosses, until a vertex.
      const Point S0{Real(0), Real(0)}, T0{Real(1), Real(0)};
      const Point A = apex(S0, T0, Real(1), len(g), len(dc.prev(g)), false);
      const Point dir{Real(1) / Real(2) - A.x, -A.y};
      Halfedge_index h = pq;
      Point S = S0, T = T0;
      for (std::size_t step = 0; step < dc.number_of_faces() && !found; ++step) {
        const Halfedge_index o = Delta_complex::opposite(h);
        const Vertex_index x = dc.target(dc.next(o));
        const Point X = apex(S, T, len(h), len(dc.next(o)), len(dc.prev(o)), true);
        const Real cx = cross(dir, X - A), cs = cross(dir, S - A);
        const Real dx = X.x - A.x, dy = X.y - A.y;
        if (abs(cx) <= Real(1e-9) * sqrt(dx * dx + dy * dy) * sqrt(dir.x * dir.x + dir.y * dir.y)) {
          if (x != b) break;
          log_L[i] = s + log(dx * dx + dy * dy) / Real(2);
          found = true;
        } else if ((cx > Real(0)) == (cs > Real(0))) {
          h = dc.prev(o);  // x -> T
          S = X;
        } else {
          h = dc.next(o);  // S -> x
          T = X;
        }
      }
    }
    if (!found) return false;
  }
  return true;
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
