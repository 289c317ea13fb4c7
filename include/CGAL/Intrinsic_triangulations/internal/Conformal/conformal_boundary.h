// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_CONFORMAL_BOUNDARY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_CONFORMAL_BOUNDARY_H

// The topology the conformal targets need (components, Euler characteristic,
// border loops) and the boundary angle targets of a disk whose boundary
// vertices lie on a circle.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

struct Surface_topology {
  long euler_characteristic = 0;
  std::size_t components = 0;
  std::vector<std::vector<Halfedge_index>> border_loops;  // each loop's border halfedges in `next` order
  long genus() const {  // of a connected surface
    return (2 - euler_characteristic - long(border_loops.size())) / 2;
  }
};

inline Surface_topology surface_topology(const Delta_complex& dc) {
  Surface_topology s;
  s.euler_characteristic =
      long(dc.number_of_vertices()) - long(dc.number_of_edges()) + long(dc.number_of_faces());
  std::vector<unsigned char> seen(dc.vertex_capacity(), 0);
  std::vector<Vertex_index> stack;
  for (const Vertex_index v : dc.vertices()) {
    if (seen[v.idx()]) continue;
    ++s.components;
    seen[v.idx()] = 1;
    stack.push_back(v);
    while (!stack.empty()) {
      const Vertex_index w = stack.back();
      stack.pop_back();
      for (const Vertex_index x : dc.vertices_around_target(w))
        if (!seen[x.idx()]) {
          seen[x.idx()] = 1;
          stack.push_back(x);
        }
    }
  }
  std::vector<unsigned char> walked(dc.halfedge_capacity(), 0);
  for (const Halfedge_index h : dc.halfedges()) {
    if (!dc.is_border(h) || walked[h.idx()]) continue;
    std::vector<Halfedge_index> loop;
    Halfedge_index g = h;
    do {
      walked[g.idx()] = 1;
      loop.push_back(g);
      g = dc.next(g);
    } while (g != h);
    s.border_loops.push_back(std::move(loop));
  }
  return s;
}

// The central angles theta_i of the polygon with the side lengths
// exp(log_l[i]) inscribed in a circle (and, with `tau`, their derivatives).
template <class Real>
std::vector<Real> inscribed_polygon_angles(const std::vector<Real>& log_l, std::vector<Real>* tau = nullptr) {
  using std::asin;
  using std::exp;
  const Real pi = boost::math::constants::pi<Real>();
  const std::size_t n = log_l.size();
  if (n < 3)
    throw Invalid_argument("conformal_equivalence: the circle boundary needs at least 3 boundary edges; use the "
                           "fixed boundary lengths");
  std::size_t longest = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (log_l[i] > log_l[longest]) longest = i;
  std::vector<Real> r(n);  // lengths relative to the longest
  Real others(0);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = exp(log_l[i] - log_l[longest]);
    if (i != longest) others += r[i];
  }
  if (!(others > Real(1)))
    throw Invalid_geometry("conformal_equivalence: a boundary edge is at least as long as the rest of the boundary; "
                           "no inscribed polygon has these lengths");
  // rho = l_longest / 2R in (0, 1]. Either the centre is inside (sum of all
  // 2 asin(rho r_i) = 2 pi, increasing in rho) or beyond the longest chord
  // (sum over the others of asin(rho r_i) = asin(rho)).
  Real all_at_one(0);
  for (std::size_t i = 0; i < n; ++i) all_at_one += Real(2) * asin(r[i]);
  const bool centre_inside = !(all_at_one < Real(2) * pi);
  const auto excess = [&](const Real& rho) -> Real {  // increasing in rho in either case, root in (0, 1]
    Real s(0);
    if (centre_inside) {
      for (std::size_t i = 0; i < n; ++i) s += Real(2) * asin(rho * r[i]);
      return s - Real(2) * pi;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (i != longest) s += asin(rho * r[i]);
    return asin(rho) - s;
  };
  Real lo(0), hi(1);
  for (int it = 0; it < std::numeric_limits<Real>::digits + 8; ++it) {
    const Real mid = (lo + hi) / Real(2);
    if (excess(mid) < Real(0))
      lo = mid;
    else
      hi = mid;
  }
  const Real rho = (lo + hi) / Real(2);
  std::vector<Real> theta(n);
  for (std::size_t i = 0; i < n; ++i) theta[i] = Real(2) * asin(rho * r[i]);
  if (tau) {
    using std::sqrt;
    tau->resize(n);
    for (std::size_t i = 0; i < n; ++i) {  // d(2 asin x) / d log x = 2 x / sqrt(1 - x^2)
      const Real x = rho * r[i];
      (*tau)[i] = Real(2) * x / sqrt((Real(1) - x) * (Real(1) + x));
    }
    if (!centre_inside) (*tau)[longest] = -(*tau)[longest];
  }
  if (!centre_inside) theta[longest] = Real(2) * pi - theta[longest];
  return theta;
}

// The target angle sums of the boundary vertices of a disk whose boundary
// polygon, with the current lengths of the border halfedges of `loop`, is
// inscribed in a circle: pi minus the polygon's turning angle, that is
// pi - (theta_1 + theta_2) / 2 at a vertex between chords of central angles
// theta_1, theta_2 (theta = 2 asin(l / 2R), the radius R making them sum to
// 2 pi; when the centre lies beyond the longest chord, its angle is
// 2 pi - 2 asin(l / 2R)). They sum to (n - 2) pi, as Gauss-Bonnet asks of a
// flat disk. Written into target[v] at each target of the loop.
// With `tau`, also the derivatives tau_i = d theta_i / d log l_i at a fixed
// radius, so that d theta = diag(tau) dL - tau (tau . dL) / sum(tau) (the
// radius follows from sum theta = 2 pi): the targets' Jacobian.
template <class Real>
void inscribed_polygon_targets(const Penner_triangulation<Real>& P, const std::vector<Halfedge_index>& loop,
                               std::vector<Real>& target, std::vector<Real>* tau = nullptr) {
  const Real pi = boost::math::constants::pi<Real>();
  const std::size_t n = loop.size();
  std::vector<Real> log_l(n);
  for (std::size_t i = 0; i < n; ++i) log_l[i] = P.current_log_length(loop[i]);
  const std::vector<Real> theta = inscribed_polygon_angles(log_l, tau);
  const Delta_complex& dc = P.complex();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;  // loop[j] = next(loop[i]) leaves target(loop[i])
    target[dc.target(loop[i]).idx()] = pi - (theta[i] + theta[j]) / Real(2);
  }
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
