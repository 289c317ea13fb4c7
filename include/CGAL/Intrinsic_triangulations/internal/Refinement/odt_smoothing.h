// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_ODT_SMOOTHING_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_ODT_SMOOTHING_H

// Intrinsic optimal Delaunay smoothing of inserted vertices: each free
// inserted vertex (flat, off segments) moves to the area-weighted average of
// the circumcenters of its faces, computed in the flat layout of its star. A
// move is a removal followed by an insertion at the new point (located in the
// retriangulated star by the same layout), then local Delaunay flips: every
// change goes through the triangulation's public operations, so the
// correspondence policy hears it. The rounds stop early once they have
// converged: a round in which no vertex moves by more than 1e-6 of its star's size.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Refinement/Refinement_statistics.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/local_Delaunay_flips.h>
#include <CGAL/Intrinsic_triangulations/internal/Refinement/dyadic_steiner_points.h>
#include <CGAL/Intrinsic_triangulations/internal/Refinement/segments.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class Tri>
class Odt_smoother {
  using Traits = typename Tri::Traits_type;
  using P = Vector_2<double>;

public:
  Odt_smoother(Tri& t, Refinement_statistics& st) : t_(t), st_(st), flipper_(t) {}

  // A round in which no vertex moves by more than this fraction of the size
  // of its star (the square root of its area) ends the smoothing: it has converged.
  static constexpr double converged_displacement = 1e-6;

  void run(std::size_t iterations) {
    for (std::size_t it = 0; it < iterations; ++it) {
      std::vector<Vertex_index> movable;
      for (const Vertex_index v : t_.vertices())
        if (!t_.is_input_vertex(v) && !is_segment_vertex(v)) movable.push_back(v);
      if (movable.empty()) break;
      double largest_move = 0;
      for (const Vertex_index v : movable)
        if (!t_.complex().is_removed(v)) largest_move = (std::max)(largest_move, move(v));
      ++st_.odt_iterations;
      if (!(largest_move > converged_displacement)) break;
    }
  }

private:
  double len(Halfedge_index h) const { return Traits::to_double(t_.length(h)); }
  bool is_segment(Edge_index e) const { return internal::is_segment(t_, e); }
  bool is_segment_vertex(Vertex_index v) const { return internal::is_segment_vertex(t_, v); }

  // Moves v; returns the distance moved relative to the size of its star (0 if it stays).
  double move(Vertex_index v) {
    // The star, laid out flat around the origin: p[i] = source(in[i]); face i is (p[i], v, p[i+1]).
    std::vector<Halfedge_index> in;
    const Halfedge_index h0 = t_.halfedge(v);
    Halfedge_index h = h0;
    do {
      if (!t_.face(h).is_valid()) return 0;
      in.push_back(h);
      h = t_.complex().next_around_target(h);
    } while (h != h0 && in.size() < 4096);
    const std::size_t n = in.size();
    if (n < 3 || h != h0) return 0;
    std::unordered_map<size_type, P> position;
    std::vector<P> p(n);
    double beta = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vertex_index u = t_.source(in[i]);
      if (u == v || position.count(u.idx())) return 0;  // a loop or a repeated neighbour: no flat polygon
      p[i] = P{len(in[i]) * std::cos(beta), len(in[i]) * std::sin(beta)};
      position[u.idx()] = p[i];
      beta -= t_.corner_angle(in[i]);
    }
    if (std::abs(-beta - 2 * std::numbers::pi) > 1e-9) return 0;  // not flat
    // The area-weighted mean of the circumcenters.
    P x{0, 0};
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const P& a = p[i];
      const P& b = p[(i + 1) % n];
      const double area = -0.5 * cross(a, b);  // (a, 0, b) is counterclockwise
      if (!(area > 0)) return 0;
      const std::optional<P> c = circumcenter_with_origin(a, b);
      if (!c) return 0;
      x = x + area * *c;
      total += area;
    }
    x = x / total;
    // The new point must see every side of the star (its kernel), with a margin.
    for (std::size_t i = 0; i < n; ++i) {
      const P& a = p[i];
      const P& b = p[(i + 1) % n];
      if (!(twice_signed_area(a, x, b) > 1e-6 * squared_distance(b, a))) return 0;
    }
    if (std::hypot(x.x, x.y) < 1e-9 * std::sqrt(total)) return 0;  // already there
    const double displacement = std::hypot(x.x, x.y) / std::sqrt(total);
    std::vector<Halfedge_index> link(n);
    for (std::size_t i = 0; i < n; ++i) link[i] = t_.prev(in[i]);  // p[i+1] -> p[i]
    std::vector<Vertex_index> ring;
    for (std::size_t i = 0; i < n; ++i) ring.push_back(t_.source(in[i]));
    if (!remove_flat_vertex(t_, v, st_.flips)) {
      for (const Vertex_index u : ring) flipper_.push_edges_around(u);
      st_.flips += flipper_.run(touched_);
      return 0;
    }
    // With exact lengths the new point is rounded (dyadic_steiner_points.h) by less than a quarter of
    // the move that counts as converged, so that the rounding alone never keeps the rounds going.
    const double tolerance = converged_displacement / 4 * std::sqrt(total);
    Vertex_index w = insert_in_star(link, position, x, tolerance);
    if (!w.is_valid()) w = insert_in_star(link, position, P{0, 0}, tolerance);  // back where it was
    if (!w.is_valid()) {
      ++st_.odt_lost_vertices;
      for (const Vertex_index u : ring) flipper_.push_edges_around(u);
    } else {
      ++st_.odt_moves;
      flipper_.push_link_of(w);
    }
    st_.flips += flipper_.run(touched_);
    touched_.clear();
    return displacement;
  }

  // Inserts the point x of the star's layout in the face of the
  // retriangulated star holding it (with exact lengths, within `tolerance` of x).
  Vertex_index insert_in_star(const std::vector<Halfedge_index>& link,
                              const std::unordered_map<size_type, P>& position, const P& x, double tolerance) {
    std::vector<Face_index> faces;
    std::vector<unsigned char> is_link_edge;
    const auto mark = [&](Edge_index e) {
      if (is_link_edge.size() <= e.idx()) is_link_edge.resize(std::size_t(e.idx()) + 1, 0);
      is_link_edge[e.idx()] = 1;
    };
    for (const Halfedge_index l : link) mark(Tri::edge(l));
    for (const Halfedge_index l : link) {
      const Face_index f = t_.face(l);
      if (f.is_valid() && std::find(faces.begin(), faces.end(), f) == faces.end()) faces.push_back(f);
    }
    for (std::size_t i = 0; i < faces.size() && faces.size() < 8192; ++i) {
      const Halfedge_index fh = t_.halfedge(faces[i]);
      for (const Halfedge_index s : {fh, t_.next(fh), t_.prev(fh)}) {
        const Edge_index e = Tri::edge(s);
        if (e.idx() < is_link_edge.size() && is_link_edge[e.idx()]) continue;
        const Face_index g = t_.face(Tri::opposite(s));
        if (g.is_valid() && std::find(faces.begin(), faces.end(), g) == faces.end()) faces.push_back(g);
      }
    }
    Face_index best;
    std::array<double, 3> best_b{0, 0, 0};
    std::array<P, 3> best_c{};
    double best_min = -1e-12;
    for (const Face_index f : faces) {
      const Halfedge_index fh = t_.halfedge(f);
      std::array<P, 3> c;
      bool ok = true;
      const std::array<Halfedge_index, 3> s{fh, t_.next(fh), t_.prev(fh)};
      for (int k = 0; k < 3; ++k) {
        const auto it = position.find(t_.source(s[k]).idx());
        if (it == position.end()) { ok = false; break; }
        c[k] = it->second;
      }
      if (!ok) continue;
      if (!(twice_signed_area(c[0], c[1], c[2]) > 0)) continue;
      const auto b = barycentric<Barycentric_formula::point_in_place_of_corner_over_face>(c, x);
      const double m = (std::min)({b[0], b[1], b[2]});
      if (m > best_min) {
        best_min = m;
        best = f;
        best_b = b;
        best_c = c;
      }
    }
    if (!best.is_valid() || !(best_min > 1e-4)) return Vertex_index();  // near a side: see Delaunay_refiner
    if constexpr (rounds_steiner_points_v<Traits>) {
      const double longest = std::sqrt((std::max)({squared_distance(best_c[0], best_c[1]),
                                                   squared_distance(best_c[1], best_c[2]),
                                                   squared_distance(best_c[2], best_c[0])}));
      best_b = dyadic_barycentric(best_b, longest, tolerance, 1e-4);
    }
    try {
      return t_.insert_in_face(best, {Traits::from_double(best_b[0]), Traits::from_double(best_b[1]),
                                      Traits::from_double(best_b[2])});
    } catch (const Invalid_argument&) {
      return Vertex_index();
    }
  }

  Tri& t_;
  Refinement_statistics& st_;
  Local_Delaunay_flipper<Tri> flipper_;
  std::vector<Face_index> touched_;
};

// Runs at most `iterations` rounds of smoothing over the free inserted
// vertices of t, fewer once a round moves no vertex noticeably.
template <class Tri>
void optimal_Delaunay_smoothing(Tri& t, std::size_t iterations, Refinement_statistics& st) {
  Odt_smoother<Tri>(t, st).run(iterations);
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
