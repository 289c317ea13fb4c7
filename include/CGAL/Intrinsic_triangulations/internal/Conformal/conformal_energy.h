// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_CONFORMAL_ENERGY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_CONFORMAL_ENERGY_H

// The geometry of a Penner triangulation at its current scale factors: the
// corner angles and cotangents from the log lengths, the angle sums, and
// Springborn's convex energy of the log scale factors (Springborn 2020;
// Gillespie, Springborn & Crane 2021), whose gradient is the target minus the
// angle sums and whose Hessian is the cotan Laplacian of the current metric.

#include <CGAL/Intrinsic_triangulations/internal/Conformal/Lobachevsky.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

// The corners of one triangle: angle[k] and cot[k] opposite side k.
template <class Real>
struct Triangle_corners {
  std::array<Real, 3> angle;
  std::array<Real, 3> cot;
};

// The corners of the triangle with sides exp(L[0]), exp(L[1]), exp(L[2]), or
// false when it fails the strict triangle inequality. The sides are scaled by
// the largest (logs may be far beyond the range of exp) and sorted, so that
// Kahan's products (a+(b+c)) (c-(a-b)) (c+(a-b)) (a+(b-c)), a >= b >= c, give
// each of 2s, 2(s-a), 2(s-b), 2(s-c) to a few ulps; the half-angle formula
// tan(alpha/2) = sqrt((s-b)(s-c) / (s(s-a))) then gives every angle with a
// small relative error, even on needles.
template <class Real>
bool triangle_corners_from_logs(const std::array<Real, 3>& L, Triangle_corners<Real>& out) {
  using std::atan2;
  using std::exp;
  using std::sqrt;
  std::array<int, 3> k{0, 1, 2};
  std::sort(k.begin(), k.end(), [&](int i, int j) { return L[i] > L[j]; });
  const Real a = Real(1), b = exp(L[k[1]] - L[k[0]]), c = exp(L[k[2]] - L[k[0]]);
  std::array<Real, 3> P;  // P[i]: twice s minus the side k[i]
  const Real Ps = a + (b + c);
  P[0] = c - (a - b);
  P[1] = c + (a - b);
  P[2] = a + (b - c);
  if (!(P[0] > Real(0))) return false;
  const Real root = sqrt(Ps * P[0] * P[1] * P[2]);  // 4 times the area of the scaled triangle
  for (int i = 0; i < 3; ++i) {
    const Real& Pi = P[i];
    const Real& Pj = P[(i + 1) % 3];
    const Real& Pk = P[(i + 2) % 3];
    out.angle[k[i]] = Real(2) * atan2(sqrt(Pj * Pk), sqrt(Ps * Pi));
    out.cot[k[i]] = (Ps * Pi - Pj * Pk) / (Real(2) * root);
  }
  return true;
}

// The corners of face f (sides halfedge(f), next, prev) at the current scale
// factors. A face failing the triangle inequality gets the angles of its
// degenerate limit, pi opposite the longest side and 0 at the others, and zero
// cotangent weights: Bobenko, Pinkall & Springborn's extension, with which the
// energy stays convex and C^1 (a decorated Delaunay face may fail the triangle
// inequality far from the solution; the facade checks the final faces).
template <class Real>
Triangle_corners<Real> face_corners(const Penner_triangulation<Real>& P, Face_index f) {
  const Delta_complex& dc = P.complex();
  const Halfedge_index h0 = dc.halfedge(f), h1 = dc.next(h0), h2 = dc.next(h1);
  const std::array<Real, 3> L{P.current_log_length(h0), P.current_log_length(h1), P.current_log_length(h2)};
  Triangle_corners<Real> c;
  if (!triangle_corners_from_logs(L, c)) {
    const int longest = L[0] >= L[1] && L[0] >= L[2] ? 0 : (L[1] >= L[2] ? 1 : 2);
    for (int k = 0; k < 3; ++k) {
      c.angle[k] = k == longest ? boost::math::constants::pi<Real>() : Real(0);
      c.cot[k] = Real(0);
    }
  }
  return c;
}

// The first face of P failing the strict triangle inequality at the current
// scale factors, or a null face.
template <class Real>
Face_index first_face_failing_triangle_inequality(const Penner_triangulation<Real>& P) {
  const Delta_complex& dc = P.complex();
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h0 = dc.halfedge(f), h1 = dc.next(h0), h2 = dc.next(h1);
    Triangle_corners<Real> c;
    if (!triangle_corners_from_logs(
            std::array<Real, 3>{P.current_log_length(h0), P.current_log_length(h1), P.current_log_length(h2)}, c))
      return f;
  }
  return Face_index();
}

// The angle sum at every vertex (indexed by vertex index) at the current
// scale factors. The angle opposite side h of a face is at target(next(h)).
template <class Real>
std::vector<Real> angle_sums(const Penner_triangulation<Real>& P) {
  const Delta_complex& dc = P.complex();
  std::vector<Real> sum(dc.vertex_capacity(), Real(0));
  for (const Face_index f : dc.faces()) {
    const Triangle_corners<Real> c = face_corners(P, f);
    Halfedge_index h = dc.halfedge(f);
    for (int k = 0; k < 3; ++k, h = dc.next(h)) sum[dc.target(dc.next(h)).idx()] += c.angle[k];
  }
  return sum;
}

// Springborn's energy, doubled so that its gradient in u_v is
// target[v] - (angle sum at v) for the vertices with is_free[v]:
//   sum over faces, corners k: 2 (alpha_k lambda_k + L(alpha_k))
//   - sum over edges: 2 pi lambda_e (interior) or pi lambda_e (border)
//   + sum over free vertices: target_v u_v,
// lambda the current log lengths, L Lobachevsky's function. With the
// decorated Delaunay triangulation of u it is a convex C^1 function of u
// (a Ptolemy flip of an inscribed quadrilateral does not change it). The free
// vertices' terms of the others are constants and left out.
// `magnitude`, if given, receives the sum of the terms' absolute values: the
// scale of the rounding error of the value.
template <class Real>
Real conformal_energy(const Penner_triangulation<Real>& P, const std::vector<Real>& target,
                      const std::vector<unsigned char>& is_free, Real* magnitude = nullptr) {
  using std::abs;
  const Delta_complex& dc = P.complex();
  const Real pi = boost::math::constants::pi<Real>();
  Real E(0), M(0);
  const auto add = [&](const Real& x) {
    E += x;
    M += abs(x);
  };
  for (const Face_index f : dc.faces()) {
    const Triangle_corners<Real> c = face_corners(P, f);
    Halfedge_index h = dc.halfedge(f);
    for (int k = 0; k < 3; ++k, h = dc.next(h))
      add(Real(2) * (c.angle[k] * P.current_log_length(h) + Lobachevsky<Real>(c.angle[k])));
  }
  for (const Edge_index e : dc.edges())
    add(-(dc.is_border(e) ? pi : Real(2) * pi) * P.current_log_length(Delta_complex::halfedge(e)));
  for (const Vertex_index v : dc.vertices())
    if (is_free[v.idx()]) add(target[v.idx()] * P.scale_factor(v));
  if (magnitude) *magnitude = M;
  return E;
}

// The entries of the energy's Hessian among the free vertices (column[v] their
// numbers, -1 for the others): the cotan Laplacian, weight cot(alpha) / 2 per
// corner opposite an edge, written as (row, column, value) by `add`. With
// `clamp_border`, a border edge's weight is at least 0: its one cotangent is
// negative when the angle opposite is obtuse, and the matrix then indefinite
// (the disk is not its own double, whose flips would remove such corners).
template <class Real, class Add>
void conformal_Hessian(const Penner_triangulation<Real>& P, const std::vector<long>& column, Add&& add,
                       bool clamp_border = false) {
  const Delta_complex& dc = P.complex();
  for (const Face_index f : dc.faces()) {
    const Triangle_corners<Real> c = face_corners(P, f);
    Halfedge_index h = dc.halfedge(f);
    for (int k = 0; k < 3; ++k, h = dc.next(h)) {
      Real w = c.cot[k] / Real(2);
      if (clamp_border && w < Real(0) && dc.is_border(Delta_complex::opposite(h))) w = Real(0);
      const long i = column[dc.source(h).idx()], j = column[dc.target(h).idx()];
      if (i >= 0) add(i, i, w);
      if (j >= 0) add(j, j, w);
      if (i >= 0 && j >= 0) {
        add(i, j, -w);
        add(j, i, -w);
      }
    }
  }
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
