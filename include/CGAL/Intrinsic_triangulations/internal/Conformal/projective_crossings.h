// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_PROJECTIVE_CROSSINGS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_PROJECTIVE_CROSSINGS_H

// The crossings of an ideal arc with the edges of a strip of decorated ideal
// triangles, in the hyperbolic metric (the conformal correspondence).
//
// Model: the light cone of R^{2,1}, <x,y> = x0 y0 + x1 y1 - x2 y2. A decorated
// ideal vertex is a future light-cone vector p; the Penner length of the
// decorated edge ij is l_ij with l_ij^2 = -<p_i, p_j> (any constant factor
// scales every p alike and drops out of every result below). A point of a face
// with homogeneous barycentric coordinates (b_i) is the ray of sum b_i p_i
// (projective interpolation); rescaling the decoration by e^{u_i} rescales p_i
// by e^{u_i}, so the same point has coordinates b_i e^{-u_i} in the new one.
//
// Nothing is laid out in coordinates: for the fixed end s of the arc, the
// products W_x = -<p_s, p_x> = l_sx^2 with the corners x of each face of the
// strip follow from face to face by one linear relation (the next vertex d
// across edge ab of face abc is p_d = alpha p_a + beta p_b + gamma p_c, whose
// coefficients are closed forms in the six Penner lengths of the two faces,
// gamma < 0), renormalized per face with the scale kept as a log. Where the
// arc from s to e crosses edge ab, with S = W from s and E = W from e:
//   t along a -> b     = sqrt(S_a E_a) / (sqrt(S_a E_a) + sqrt(S_b E_b)),
//   (b_s, b_e) on s-e  proportional to (sqrt(E_a E_b), sqrt(S_a S_b)),
// both sums of positive terms (derived from the dependency of the four vectors
// p_s, p_e, p_a, p_b written in a frame where p_a, p_b are fixed). The only
// subtraction is the gamma term of the recurrence (doc/conformal_correspondence.md).

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

// The squared Penner lengths from the arc's start to the ends of one crossed
// edge: exp(log_scale) * (at_source, at_target).
struct Strip_products {
  long double log_scale = 0;
  long double at_source = 0, at_target = 0;
};

// W_d of the vertex d across edge ab of face abc from W_a, W_b, W_c: the six
// Penner lengths of the two faces (ab shared, d the far apex).
inline long double next_strip_product(long double Wa, long double Wb, long double Wc, long double lab,
                                      long double lac, long double lbc, long double lad, long double lbd) {
  const long double lcd = (lac * lbd + lad * lbc) / lab;  // Ptolemy: the other diagonal of acbd
  const long double alpha = lbd * lcd / (lac * lab), beta = lad * lcd / (lbc * lab), gamma = lad * lbd / (lac * lbc);
  return alpha * Wa + beta * Wb - gamma * Wc;
}

// Along the strip of input faces crossed by an arc: g[k] is the k-th input
// halfedge crossed, oriented from the right of the arc to its left (so the arc
// goes from face(g[k]) into face(opposite(g[k])), and face(g[0]) holds its
// start as the corner opposite g[0]). `length(h)` is the Penner length of the
// edge of input halfedge h. Returns the products at the ends of each g[k];
// `log_end` receives log W at the corner opposite opposite(g.back()) (the
// arc's end: there W is the squared Penner length of the arc itself).
template <class Length>
std::vector<Strip_products> strip_products(const Delta_complex& in, std::span<const Halfedge_index> g,
                                           const Length& length, long double& log_end) {
  std::vector<Strip_products> out;
  out.reserve(g.size());
  if (g.empty()) return out;
  const auto L = [&](Halfedge_index h) { return static_cast<long double>(length(h)); };
  long double A = L(in.prev(g[0])) * L(in.prev(g[0])), B = L(in.next(g[0])) * L(in.next(g[0])), C = 0, scale = 0;
  for (std::size_t k = 0;; ++k) {
    const long double m = std::max({A, B, C});
    if (!(m > 0) || !std::isfinite(m))
      throw Intrinsic_error("conformal correspondence: a strip product is not positive and finite (crossing " +
                            std::to_string(k) + ")");
    A /= m, B /= m, C /= m;
    scale += std::log(m);
    out.push_back({scale, A, B});
    const Halfedge_index o = Delta_complex::opposite(g[k]);
    const long double D = next_strip_product(A, B, C, L(g[k]), L(in.prev(g[k])), L(in.next(g[k])), L(in.next(o)),
                                             L(in.prev(o)));
    if (k + 1 == g.size()) {
      if (!(D > 0)) throw Intrinsic_error("conformal correspondence: the end of a strip has no positive product");
      log_end = scale + std::log(D);
      return out;
    }
    // Corners of face(o): source(o) = target(g[k]) (B), target(o) = source(g[k]) (A), apex D.
    if (g[k + 1] == in.next(o)) {
      C = B, B = D;  // source A, target D, apex B
    } else if (g[k + 1] == in.prev(o)) {
      C = A, A = D;  // source D, target B, apex A
    } else {
      throw Intrinsic_error("conformal correspondence: crossings " + std::to_string(k) + " and " +
                            std::to_string(k + 1) + " of an arc do not share an input face");
    }
  }
}

// One crossing of an arc s -> e with an input edge, in the hyperbolic metric.
struct Projective_crossing {
  double t_input = 0;     // Euclidean parameter along the crossed input halfedge (homogeneous coordinates normalized)
  long double log_b_source = 0, log_b_target = 0;  // log homogeneous coordinates on the arc w.r.t. p_s, p_e (u = 0)
};

// The crossings of the arc through the input halfedges g (as in strip_products);
// `log_length_squared` receives log of the arc's own squared Penner length, as
// the strip from s measures it, and `log_length_squared_back` as the strip from e does.
template <class Length>
std::vector<Projective_crossing> projective_crossings(const Delta_complex& in, std::span<const Halfedge_index> g,
                                                      const Length& length, long double& log_length_squared,
                                                      long double& log_length_squared_back) {
  const std::size_t n = g.size();
  std::vector<Halfedge_index> back;
  back.reserve(n);
  for (std::size_t j = 0; j < n; ++j) back.push_back(Delta_complex::opposite(g[n - 1 - j]));
  const std::vector<Strip_products> S = strip_products(in, g, length, log_length_squared);
  const std::vector<Strip_products> E =
      strip_products(in, std::span<const Halfedge_index>(back), length, log_length_squared_back);
  std::vector<Projective_crossing> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Strip_products& s = S[k];
    const Strip_products& e = E[n - 1 - k];  // back[n-1-k] = opposite(g[k]): its target is source(g[k])
    const long double Sa = s.at_source, Sb = s.at_target, Ea = e.at_target, Eb = e.at_source;
    const long double pa = std::sqrt(Sa * Ea), pb = std::sqrt(Sb * Eb);
    out[k].t_input = double(pa / (pa + pb));
    out[k].log_b_source = e.log_scale + (std::log(Ea) + std::log(Eb)) / 2;
    out[k].log_b_target = s.log_scale + (std::log(Sa) + std::log(Sb)) / 2;
  }
  return out;
}

// The parameter along s -> e of a crossing for the decoration scaled by
// e^{u_s}, e^{u_e} at the ends: coordinates b_i e^{-u_i}, normalized.
inline double arc_parameter(const Projective_crossing& x, long double u_s, long double u_e) {
  const long double r = (x.log_b_source - u_s) - (x.log_b_target - u_e);  // log(b_s / b_e)
  return double(1.0L / (1.0L + std::exp(r)));
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
