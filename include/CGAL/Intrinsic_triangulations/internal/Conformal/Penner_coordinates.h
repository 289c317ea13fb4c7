// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_PENNER_COORDINATES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_PENNER_COORDINATES_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/Index_range.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

// A decorated triangulation in Penner coordinates (Gillespie, Springborn &
// Crane 2021): a Delta-complex, per edge the log of its Penner length without
// the scale factors (`log_length`), per vertex a log scale factor `u`. The
// current length of edge ij is exp(log_length + (u_i + u_j) / 2). A Ptolemy
// flip changes `log_length` only, and commutes with the scale factors, so the
// conformal class (the hyperbolic surface with cusps) never changes. The
// decorated Delaunay condition is defined whether or not the current lengths
// satisfy the triangle inequality; a Delaunay decorated triangulation does.
// Everything is computed in logs (the lengths of a conformal map span hundreds
// of orders of magnitude). `Real` is a floating type: double, long double,
// or a multiprecision one found by argument-dependent lookup of exp and log.
template <class Real>
class Penner_triangulation {
public:
  Penner_triangulation() = default;
  // The Delta-complex `dc` with the log lengths `log_length` (per edge index)
  // and zero scale factors.
  Penner_triangulation(Delta_complex dc, std::vector<Real> log_length)
      : dc_(std::move(dc)), log_length_(std::move(log_length)), u_(dc_.vertex_capacity(), Real(0)) {}

  const Delta_complex& complex() const { return dc_; }
  const std::vector<Real>& log_lengths() const { return log_length_; }
  const std::vector<Real>& scale_factors() const { return u_; }
  std::vector<Real>& scale_factors() { return u_; }
  const Real& scale_factor(Vertex_index v) const { return u_[v.idx()]; }
  void set_scale_factor(Vertex_index v, const Real& u) { u_[v.idx()] = u; }

  // The log of the current length of the edge of h.
  Real current_log_length(Halfedge_index h) const {
    return log_length_[dc_.edge(h).idx()] + (u_[dc_.source(h).idx()] + u_[dc_.target(h).idx()]) / Real(2);
  }
  Real current_length(Halfedge_index h) const {
    using std::exp;
    return exp(current_log_length(h));
  }

  // The sign of the decorated Delaunay condition of e: the sum, over its two
  // faces, of (a^2 + b^2 - e^2) / (a b), a and b the face's other sides
  // (twice the cosines of the opposite angles when the triangles exist).
  // Positive or zero: Delaunay. Each term is exp(x - y) + exp(y - x) -
  // exp(2 log e - x - y) in the logs x, y of a and b, summed after
  // subtracting the largest exponent. Border edges are Delaunay.
  bool is_Delaunay(Edge_index e) const {
    const Halfedge_index h = dc_.halfedge(e), t = dc_.opposite(h);
    if (dc_.is_border(h) || dc_.is_border(t)) return true;
    const Real le = current_log_length(h);
    const Real a = current_log_length(dc_.next(h)), b = current_log_length(dc_.prev(h));
    const Real c = current_log_length(dc_.next(t)), d = current_log_length(dc_.prev(t));
    const std::array<Real, 6> x{a - b, b - a, c - d, d - c, Real(2) * le - a - b, Real(2) * le - c - d};
    const Real m = *std::max_element(x.begin(), x.end());
    using std::exp;
    const Real s = exp(x[0] - m) + exp(x[1] - m) + exp(x[2] - m) + exp(x[3] - m) - exp(x[4] - m) - exp(x[5] - m);
    return !(s < Real(0));
  }

  // The Ptolemy flip of e (interior, in two distinct faces): the new diagonal
  // l' = (l_a l_c + l_b l_d) / l_e, a, b the sides next(h), prev(h) and c, d
  // next(t), prev(t) (h = halfedge(e), t its opposite: a and c, b and d are
  // opposite sides of the quadrilateral), in logs without the scale factors.
  // The Delta-complex flips as `Delta_complex::flip`.
  void Ptolemy_flip(Edge_index e) {
    const Halfedge_index h = dc_.halfedge(e), t = dc_.opposite(h);
    const Real a = log_length_[dc_.edge(dc_.next(h)).idx()], b = log_length_[dc_.edge(dc_.prev(h)).idx()];
    const Real c = log_length_[dc_.edge(dc_.next(t)).idx()], d = log_length_[dc_.edge(dc_.prev(t)).idx()];
    const Real p = a + c, q = b + d, m = std::max(p, q);
    using std::exp;
    using std::log;
    log_length_[e.idx()] = m + log(exp(p - m) + exp(q - m)) - log_length_[e.idx()];
    dc_.flip(e);
  }

  // Ptolemy flips until every edge is decorated Delaunay (Lawson's algorithm
  // terminates for the decorated condition as for the Euclidean one), calling
  // on_flip(e) after each flip. Edges that cannot flip (a vertex of degree
  // one) stay. Returns the number of flips.
  template <class OnFlip>
  std::size_t make_Delaunay(OnFlip&& on_flip) {
    std::vector<Edge_index> stack;
    std::vector<unsigned char> queued(dc_.edge_capacity(), 0);
    for (const Edge_index e : dc_.edges()) {
      stack.push_back(e);
      queued[e.idx()] = 1;
    }
    std::size_t flips = 0;
    while (!stack.empty()) {
      const Edge_index e = stack.back();
      stack.pop_back();
      const std::size_t i = e.idx();
      if (i >= queued.size()) continue;  // never: only live edges are queued (tells GCC the index is in range)
      queued[i] = 0;
      if (!dc_.is_flippable(e) || is_Delaunay(e)) continue;
      const Halfedge_index h = dc_.halfedge(e), t = dc_.opposite(h);
      const std::array<Halfedge_index, 4> side{dc_.next(h), dc_.prev(h), dc_.next(t), dc_.prev(t)};
      Ptolemy_flip(e);
      ++flips;
      on_flip(e);
      for (const Halfedge_index s : side) {
        const std::size_t j = dc_.edge(s).idx();
        const Edge_index f(static_cast<size_type>(j));
        if (j < queued.size() && !queued[j]) {
          queued[j] = 1;
          stack.push_back(f);
        }
      }
    }
    return flips;
  }
  std::size_t make_Delaunay() {
    return make_Delaunay([](Edge_index) {});
  }

private:
  Delta_complex dc_;
  std::vector<Real> log_length_;
  std::vector<Real> u_;
};

// The current edge lengths in double (NaN at removed edges), each divided by exp(log_scale): log_scale is the
// mid-range of the log lengths when one of them lies beyond +-600, where exp would leave double's range, else 0.
template <class Real>
std::vector<double> lengths_in_double(const Penner_triangulation<Real>& T, double& log_scale) {
  using std::exp;
  const Delta_complex& dc = T.complex();
  Real lo(0), hi(0);
  bool first = true;
  for (const Edge_index e : dc.edges()) {
    const Real L = T.current_log_length(Delta_complex::halfedge(e));
    if (first || L < lo) lo = L;
    if (first || L > hi) hi = L;
    first = false;
  }
  const Real shift = (hi > Real(600) || lo < Real(-600)) ? (lo + hi) / Real(2) : Real(0);
  log_scale = static_cast<double>(shift);
  std::vector<double> length(dc.edge_capacity(), std::numeric_limits<double>::quiet_NaN());
  for (const Edge_index e : dc.edges())
    length[e.idx()] = static_cast<double>(exp(T.current_log_length(Delta_complex::halfedge(e)) - shift));
  return length;
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
