// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the kernel tests share: the three number traits as a GoogleTest type
// list, flat inputs (z = 0) generated from seeds, and their oracles computed
// without the package: CGAL's constrained Delaunay triangulation (exact
// predicates) of a set of points with segments, restricted to the domain by
// nesting levels, and exact arithmetic in the traits' own length type on the
// input coordinates.

#ifndef INTRINSIC_TEST_KERNELS_FLAT_DOMAINS_H
#define INTRINSIC_TEST_KERNELS_FLAT_DOMAINS_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>

#include <CGAL/CORE_Expr.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <gtest/gtest.h>

#include "support/cdt_nesting_levels.h"
#include "support/edge_set_difference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace kernel_tests {

namespace IT = CGAL::Intrinsic_triangulations;
using K = CGAL::Epick;
using Point = K::Point_2;
using Mesh3 = CGAL::Surface_mesh<K::Point_3>;
using Faces = std::vector<std::array<unsigned, 3>>;
using Segments = std::vector<std::pair<unsigned, unsigned>>;
using Edge_set = std::set<std::pair<unsigned, unsigned>>;
using intrinsic_test::edge_set_difference;

using Kernels =
    ::testing::Types<IT::Double_intrinsic_traits, IT::Filtered_intrinsic_traits, IT::Exact_intrinsic_traits<>>;
struct Kernel_name {
  template <class Traits>
  static std::string GetName(int) { return Traits::name(); }
};

inline std::pair<unsigned, unsigned> upair(unsigned a, unsigned b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

// A triangulated planar domain: faces counterclockwise over `points`, the boundary edges, the
// interior constrained segments (edges of the faces) and the loops of the holes.
struct Flat_domain {
  std::string name;
  std::vector<Point> points;
  Faces faces;
  Segments boundary;
  Segments constraints;
  std::vector<std::vector<unsigned>> holes;
};

inline Edge_set edges_of(const Faces& faces) {
  Edge_set s;
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) s.insert(upair(f[k], f[(k + 1) % 3]));
  return s;
}

inline Segments boundary_of(const Faces& faces) {
  std::map<std::pair<unsigned, unsigned>, int> uses;
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) ++uses[upair(f[k], f[(k + 1) % 3])];
  Segments s;
  for (const auto& [e, n] : uses)
    if (n == 1) s.push_back(e);
  return s;
}

// The n x n grid of unit squares, each split by a random diagonal; every point moved by up to
// `jitter` in each coordinate (0: the integer grid, every square a cocircular tie).
inline Flat_domain jittered_grid(int n, unsigned seed, double jitter) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Flat_domain d;
  d.name = "grid " + std::to_string(n) + "x" + std::to_string(n) + " seed " + std::to_string(seed);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) d.points.emplace_back(i + (jitter > 0 ? u(rng) : 0.0), j + (jitter > 0 ? u(rng) : 0.0));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const unsigned a = unsigned(j * (n + 1) + i), b = a + 1, c = a + unsigned(n) + 2, e = a + unsigned(n) + 1;
      if (rng() % 2) {
        d.faces.push_back({a, b, c});
        d.faces.push_back({a, c, e});
      } else {
        d.faces.push_back({a, b, e});
        d.faces.push_back({b, c, e});
      }
    }
  d.boundary = boundary_of(d.faces);
  return d;
}

// Constrained triangulations with vertex info (point index) and face info (nesting level).
using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using CT = CGAL::Constrained_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// The faces inside the domain bounded by `boundary` (odd nesting level) of the constrained
// triangulation T2 of `points` with `boundary` and `constraints` as constraints.
template <class T2>
Faces constrained_domain_faces(const std::vector<Point>& points, const Segments& boundary, const Segments& constraints) {
  T2 t;
  std::vector<typename T2::Vertex_handle> vh;
  for (unsigned i = 0; i < points.size(); ++i) {
    vh.push_back(t.insert(points[i]));
    vh.back()->info() = i;
  }
  EXPECT_EQ(t.number_of_vertices(), points.size());
  for (const auto& [a, b] : boundary) t.insert_constraint(vh[a], vh[b]);
  for (const auto& [a, b] : constraints) t.insert_constraint(vh[a], vh[b]);
  intrinsic_test::mark_nesting_levels(t);
  Faces faces;
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    if (f->info() % 2 == 1) faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return faces;
}

// The oracle of the flips: the edges of CGAL's constrained Delaunay triangulation of the domain.
inline Edge_set constrained_Delaunay_edges(const std::vector<Point>& points, const Segments& boundary,
                                           const Segments& constraints) {
  return edges_of(constrained_domain_faces<CDT>(points, boundary, constraints));
}

inline void add_loop(Flat_domain& d, const std::vector<Point>& loop) {
  const unsigned first = unsigned(d.points.size()), n = unsigned(loop.size());
  for (const Point& p : loop) d.points.push_back(p);
  for (unsigned i = 0; i < n; ++i) d.boundary.emplace_back(first + i, first + (i + 1) % n);
}

// A non-convex outer boundary (an L with right angles) with a square hole, a dangling
// constrained segment and a constrained right-angled V, every corner moved by up to 0.02 (no
// four points cocircular, no input angle below 60 degrees); two points beside each constrained
// segment and `interior` random points kept away from the segments; triangulated by a plain (not Delaunay) constrained triangulation.
inline Flat_domain L_domain_with_hole_and_constraints(unsigned seed, int interior) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  const auto moved = [&](double x, double y) { return Point(x + jitter(rng), y + jitter(rng)); };
  Flat_domain d;
  d.name = "L with a hole and constraints, seed " + std::to_string(seed);
  add_loop(d, {moved(0, 0), moved(6, 0), moved(6, 2.5), moved(2.5, 2.5), moved(2.5, 6), moved(0, 6)});
  const unsigned hole_first = unsigned(d.points.size());
  add_loop(d, {moved(0.8, 0.8), moved(0.8, 1.7), moved(1.7, 1.7), moved(1.7, 0.8)});  // clockwise
  d.holes.push_back({hole_first, hole_first + 1, hole_first + 2, hole_first + 3});
  const unsigned c = unsigned(d.points.size());
  d.points.insert(d.points.end(), {moved(3.2, 0.7), moved(5.2, 1.1)});  // a dangling segment
  d.points.insert(d.points.end(), {moved(0.4, 4.7), moved(1.3, 3.8), moved(2.2, 4.7)});  // a right-angled V
  d.constraints = {{c, c + 1}, {c + 2, c + 3}, {c + 3, c + 4}};
  const CGAL::Polygon_2<K> outer(d.points.begin(), d.points.begin() + 6);
  const CGAL::Polygon_2<K> hole(d.points.begin() + 6, d.points.begin() + 10);
  // Points on both sides of each constrained segment near its middle, inside its diametral
  // circle: the segments are not Delaunay edges, so the constraints matter.
  for (const auto& [a, b] : d.constraints) {
    const Point &p = d.points[a], &q = d.points[b];
    const double mx = (p.x() + q.x()) / 2, my = (p.y() + q.y()) / 2, dx = q.x() - p.x(), dy = q.y() - p.y();
    const double s = 0.3 / std::sqrt(dx * dx + dy * dy);
    d.points.emplace_back(mx - s * dy + 0.1 * dx, my + s * dx + 0.1 * dy);
    d.points.emplace_back(mx + s * dy - 0.1 * dx, my - s * dx - 0.1 * dy);
  }
  std::uniform_real_distribution<double> u(0.0, 6.0);
  Segments all = d.boundary;
  all.insert(all.end(), d.constraints.begin(), d.constraints.end());
  while (int(d.points.size()) < int(c) + 11 + interior) {
    const Point p(u(rng), u(rng));
    if (outer.bounded_side(p) != CGAL::ON_BOUNDED_SIDE || hole.bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE) continue;
    bool near = false;
    for (const auto& [a, b] : all)
      near = near || CGAL::squared_distance(p, K::Segment_2(d.points[a], d.points[b])) < 0.04;
    for (const Point& q : d.points) near = near || CGAL::squared_distance(p, q) < 0.04;
    if (!near) d.points.push_back(p);
  }
  d.faces = constrained_domain_faces<CT>(d.points, d.boundary, d.constraints);
  return d;
}

inline Mesh3 mesh_of(const Flat_domain& d) {
  Mesh3 m;
  for (const Point& p : d.points) m.add_vertex(K::Point_3(p.x(), p.y(), 0));
  for (const auto& f : d.faces) {
    const auto fd = m.add_face(Mesh3::Vertex_index(f[0]), Mesh3::Vertex_index(f[1]), Mesh3::Vertex_index(f[2]));
    EXPECT_TRUE(fd.is_valid()) << "face " << f[0] << " " << f[1] << " " << f[2];
  }
  return m;
}

// The edges of an intrinsic triangulation of a flat simplicial domain as vertex pairs.
template <class Tri>
Edge_set edges_of(const Tri& t) {
  Edge_set s;
  for (const auto e : t.edges()) {
    const auto h = t.halfedge(e);
    const bool inserted = s.insert(upair(t.source(h).idx(), t.target(h).idx())).second;
    EXPECT_TRUE(inserted) << "a multiple edge";
  }
  return s;
}

// A point of the plane in the traits' length type, and exact arithmetic on it (exact for the
// exact traits, rounded for the double ones).
template <class Traits>
using Position = std::array<typename Traits::FT, 2>;

template <class Traits>
Position<Traits> position_of(const Point& p) {
  return {Traits::from_double(p.x()), Traits::from_double(p.y())};
}

template <class Traits>
typename Traits::FT squared_distance(const Position<Traits>& p, const Position<Traits>& q) {
  const typename Traits::FT dx = p[0] - q[0], dy = p[1] - q[1];
  return dx * dx + dy * dy;
}

// Twice the signed area of the triangle (a, b, c).
template <class Traits>
typename Traits::FT twice_signed_area(const Position<Traits>& a, const Position<Traits>& b, const Position<Traits>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Whether two values agree: exactly with exact constructions, else within `tolerance` of the
// larger of `scale` and their magnitudes. With CORE::Expr an equality is a zero test at the full
// depth of the expressions, which after a few dozen flips takes minutes: its values are
// compared rounded, within four units of roundoff; so are two Exact_real expressions (made by
// insertions and splits, or one of them), while two rationals or roots of rationals compare exactly.
template <class Traits>
bool agree(const typename Traits::FT& x, const typename Traits::FT& y, double tolerance, double scale) {
  bool exactly = Traits::has_exact_constructions && !std::is_same_v<typename Traits::FT, CORE::Expr>;
  if constexpr (std::is_same_v<typename Traits::FT, IT::Exact_real>)
    exactly = x.has_rational_square() && y.has_rational_square();
  if (exactly) {
    return x == y;
  } else {
    const double a = Traits::to_double(x), b = Traits::to_double(y);
    const double tol = Traits::has_exact_constructions ? 4 * std::numeric_limits<double>::epsilon() : tolerance;
    return std::abs(a - b) <= tol * (std::max)({scale, std::abs(a), std::abs(b)});
  }
}

// The position in the plane of a location on the flat input (vertex indices = point indices).
template <class Traits>
Position<Traits> position_on_input(const IT::Surface_point<typename Traits::FT>& l, const IT::Delta_complex& in,
                                   const std::vector<Point>& points) {
  using FT = typename Traits::FT;
  const auto P = [&](IT::Vertex_index v) { return position_of<Traits>(points[v.idx()]); };
  if (l.is_vertex()) return P(l.vertex);
  if (l.is_edge()) {
    const Position<Traits> a = P(in.source(l.halfedge)), b = P(in.target(l.halfedge));
    return {(FT(1) - l.t) * a[0] + l.t * b[0], (FT(1) - l.t) * a[1] + l.t * b[1]};
  }
  const IT::Halfedge_index h = in.halfedge(l.face);
  const Position<Traits> a = P(in.source(h)), b = P(in.target(h)), c = P(in.target(in.next(h)));
  const auto& w = l.barycentric;
  const FT s = w[0] + w[1] + w[2];
  return {(w[0] * a[0] + w[1] * b[0] + w[2] * c[0]) / s, (w[0] * a[1] + w[1] * b[1] + w[2] * c[1]) / s};
}

// The edge of t joining a and b, or a null index.
template <class Tri>
typename Tri::Edge_index find_edge(const Tri& t, unsigned a, unsigned b) {
  for (const auto e : t.edges())
    if (upair(t.source(t.halfedge(e)).idx(), t.target(t.halfedge(e)).idx()) == upair(a, b)) return e;
  return typename Tri::Edge_index();
}

} // namespace kernel_tests

#endif // INTRINSIC_TEST_KERNELS_FLAT_DOMAINS_H
