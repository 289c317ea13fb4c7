// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Flat domains with boundary and constraints, and robustness of the number
// traits.
//
// Oracles: CGAL::Constrained_Delaunay_triangulation_2 (exact predicates) with
// the domain boundary and the constrained segments as constraints, restricted
// to the domain by nesting levels; for the robustness tests, the sign of the
// cotangent sum evaluated exactly with CORE::Expr from Heron's formula on the
// stored lengths (an independent formula), next to
// Filtered_intrinsic_traits::delaunay_sign.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/flip_to_Delaunay.h>

#include <CGAL/CORE_Expr.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <boost/property_map/property_map.hpp>

#include <gtest/gtest.h>

#include "support/cdt_nesting_levels.h"
#include "support/edge_set_difference.h"
#include "support/index_names.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <numbers>
#include <random>
#include <set>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using namespace intrinsic_test::index_names;
using intrinsic_test::edge_set_difference;
using Tri = IT::Intrinsic_triangulation<>;
using Double_tri = IT::Intrinsic_triangulation<IT::Double_intrinsic_traits>;
using K = CGAL::Epick;
using Point = K::Point_2;
using Edge_set = std::set<std::pair<long, long>>;
using Faces = std::vector<std::array<unsigned, 3>>;

// Constrained triangulations with vertex info (input index) and face info (nesting level).
using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using CT = CGAL::Constrained_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

std::pair<long, long> upair(long a, long b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

// A constrained triangulation of points and constraint segments (pairs of point indices), with
// its faces' nesting levels: 0 outside, 1 inside the outer boundary, 2 in a hole, ...
template <class T2>
T2 constrained(const std::vector<Point>& pts, const std::vector<std::pair<unsigned, unsigned>>& constraints) {
  T2 t;
  std::vector<typename T2::Vertex_handle> vh;
  for (unsigned i = 0; i < pts.size(); ++i) {
    vh.push_back(t.insert(pts[i]));
    vh.back()->info() = i;
  }
  EXPECT_EQ(t.number_of_vertices(), pts.size());
  for (const auto& [a, b] : constraints) t.insert_constraint(vh[a], vh[b]);
  intrinsic_test::mark_nesting_levels(t);
  return t;
}

template <class T2>
Faces domain_faces(const T2& t) {  // faces of odd nesting level, counterclockwise
  Faces faces;
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    if (f->info() % 2 == 1) faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return faces;
}

Edge_set edges_of(const Faces& faces) {
  Edge_set s;
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) s.insert(upair(f[k], f[(k + 1) % 3]));
  return s;
}

Edge_set edges_of(const Tri& t) {
  Edge_set s;
  for (const Edge_index e : t.edges()) s.insert(upair(t.source(t.halfedge(e)), t.target(t.halfedge(e))));
  return s;
}

Edge_set boundary_edges_of(const Tri& t) {
  Edge_set s;
  for (const Edge_index e : t.edges())
    if (t.is_boundary(e)) s.insert(upair(t.source(t.halfedge(e)), t.target(t.halfedge(e))));
  return s;
}

Tri intrinsic_from(const std::vector<Point>& pts, const Faces& faces) {
  CGAL::Surface_mesh<Point> m;
  for (const Point& p : pts) m.add_vertex(p);
  for (const auto& f : faces) {
    const auto fd = m.add_face(CGAL::SM_Vertex_index(f[0]), CGAL::SM_Vertex_index(f[1]), CGAL::SM_Vertex_index(f[2]));
    EXPECT_TRUE(fd.is_valid());
  }
  return Tri(m);
}

Edge_index find_edge(const Tri& t, long a, long b) {
  for (const Edge_index e : t.edges())
    if (upair(t.source(t.halfedge(e)), t.target(t.halfedge(e))) == upair(a, b)) return e;
  return Edge_index();
}

template <class Fixed>
int scramble(Tri& t, std::mt19937& rng, int flips, const Fixed& fixed) {
  int done = 0;
  for (int k = 0; k < 20 * flips && done < flips; ++k) {
    const Edge_index e(size_type(rng() % t.complex().edge_capacity()));
    if (!fixed(e) && t.flip(e) == Flip_status::flipped) ++done;
  }
  return done;
}
int scramble(Tri& t, std::mt19937& rng, int flips) {
  return scramble(t, rng, flips, [](Edge_index) { return false; });
}

// A non-convex outer polygon (an irregular "C") and a quadrilateral hole, perturbed so that no
// four vertices are cocircular; returns the polygon vertices first, then random interior points.
struct Domain {
  std::vector<Point> points;
  std::vector<std::pair<unsigned, unsigned>> boundary;
  std::size_t number_of_boundary_vertices = 0;
};

Domain c_shaped_domain_with_hole(unsigned seed, int interior_points) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  const std::vector<std::pair<double, double>> outer{{0, 0}, {10, 0.3}, {10.2, 3}, {4, 3.4}, {3.8, 6.6},
                                                     {10.1, 7}, {9.8, 10}, {0.2, 9.7}};
  const std::vector<std::pair<double, double>> hole{{1.2, 1.5}, {2.6, 1.3}, {2.9, 7.9}, {1.4, 8.3}};
  Domain d;
  for (const auto& ring : {outer, hole}) {
    const unsigned first = unsigned(d.points.size());
    for (const auto& [x, y] : ring) d.points.emplace_back(x + jitter(rng), y + jitter(rng));
    const unsigned n = unsigned(ring.size());
    for (unsigned i = 0; i < n; ++i) d.boundary.emplace_back(first + i, first + (i + 1) % n);
  }
  d.number_of_boundary_vertices = d.points.size();
  CGAL::Polygon_2<K> po(d.points.begin(), d.points.begin() + long(outer.size()));
  CGAL::Polygon_2<K> ph(d.points.begin() + long(outer.size()), d.points.end());
  std::uniform_real_distribution<double> u(0.0, 10.3);
  while (int(d.points.size() - d.number_of_boundary_vertices) < interior_points) {
    const Point p(u(rng), u(rng));
    if (po.bounded_side(p) != CGAL::ON_BOUNDED_SIDE || ph.bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE) continue;
    bool near_boundary = false;  // keep interior points off the boundary
    for (const auto& [a, b] : d.boundary)
      if (CGAL::squared_distance(p, K::Segment_2(d.points[a], d.points[b])) < 0.01) near_boundary = true;
    if (!near_boundary) d.points.push_back(p);
  }
  return d;
}

// The exact sign of cot(alpha) + cot(beta) for the diamond of edge e, from the stored lengths,
// with Heron's formula in CORE::Expr: cot = (b^2 + c^2 - a^2) / (4 area).
CGAL::Sign exact_cotan_sum_sign(double e, double a1, double b1, double a2, double b2) {
  using E = CORE::Expr;
  const auto four_area = [](const E& a, const E& b, const E& c) {
    return CGAL::sqrt((a + b + c) * (b + c - a) * (a - b + c) * (a + b - c));
  };
  const E le(e), x1(a1), y1(b1), x2(a2), y2(b2);
  const E cot1 = (x1 * x1 + y1 * y1 - le * le) / four_area(le, x1, y1);
  const E cot2 = (x2 * x2 + y2 * y2 - le * le) / four_area(le, x2, y2);
  return CGAL::sign(cot1 + cot2);
}

template <class T>
int count_exactly_non_Delaunay(const T& t, bool use_core) {
  int n = 0;
  for (const Edge_index e : t.edges()) {
    if (t.is_boundary(e)) continue;
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const double l = t.length(h), a1 = t.length(t.next(h)), b1 = t.length(t.prev(h)), a2 = t.length(t.next(o)),
                 b2 = t.length(t.prev(o));
    const CGAL::Sign s = use_core ? exact_cotan_sum_sign(l, a1, b1, a2, b2)
                                  : IT::Filtered_intrinsic_traits::delaunay_sign(a1, b1, l, a2, b2);
    if (s == CGAL::NEGATIVE) ++n;
  }
  return n;
}

// ===========================================================================
// Domains with boundary
// ===========================================================================

TEST(FlatConstrained, PolygonWithAHoleMatchesCGALsConstrainedDelaunayTriangulation) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Domain d = c_shaped_domain_with_hole(seed, 150);
    const CDT reference = constrained<CDT>(d.points, d.boundary);
    const Faces expected_faces = domain_faces(reference);
    // Start from a plain (non-Delaunay) constrained triangulation of the same domain.
    const CT start = constrained<CT>(d.points, d.boundary);
    Tri t = intrinsic_from(d.points, domain_faces(start));
    ASSERT_EQ(t.check_validity(), "");
    ASSERT_EQ(t.number_of_faces(), expected_faces.size());
    EXPECT_EQ(long(t.number_of_vertices()) - long(t.number_of_edges()) + long(t.number_of_faces()), 0);  // an annulus
    Edge_set boundary;
    for (const auto& [a, b] : d.boundary) boundary.insert(upair(a, b));
    EXPECT_EQ(boundary_edges_of(t), boundary);
    std::mt19937 rng(seed);
    scramble(t, rng, int(t.number_of_edges()));
    EXPECT_GT(t.number_of_non_Delaunay_edges(), 0u);
    t.flip_to_Delaunay();
    EXPECT_TRUE(t.is_Delaunay());
    // Boundary edges are never flipped, and the rest is the constrained Delaunay triangulation.
    EXPECT_EQ(boundary_edges_of(t), boundary);
    const std::string diff = edge_set_difference(edges_of(t), edges_of(expected_faces));
    EXPECT_TRUE(diff.empty()) << "seed " << seed << ":" << diff;
    double area = 0;
    for (const auto& f : expected_faces) area += K::Triangle_2(d.points[f[0]], d.points[f[1]], d.points[f[2]]).area();
    EXPECT_NEAR(t.total_area(), area, 1e-10);
  }
}

TEST(FlatConstrained, BoundaryEdgesRefuseEveryFlip) {
  const Domain d = c_shaped_domain_with_hole(9, 40);
  Tri t = intrinsic_from(d.points, domain_faces(constrained<CT>(d.points, d.boundary)));
  for (const auto& [a, b] : d.boundary) {
    const Edge_index e = find_edge(t, a, b);
    ASSERT_TRUE(e.is_valid());
    EXPECT_TRUE(t.is_boundary(e));
    EXPECT_EQ(t.flip(e), Flip_status::boundary);
  }
}

// Interior segments: edges of a plain insertion triangulation of random points that are not
// Delaunay edges (so that the constraint matters), pairwise non-crossing since they come from
// one triangulation.
struct Constrained_case {
  std::vector<Point> points;
  Faces start;
  std::vector<std::pair<unsigned, unsigned>> segments;
};

Constrained_case constrained_case(unsigned seed) {
  Constrained_case c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 120; ++i) c.points.emplace_back(u(rng), u(rng));
  const CT plain = constrained<CT>(c.points, {});
  const CDT delaunay = constrained<CDT>(c.points, {});
  Edge_set delaunay_edges;
  for (auto e = delaunay.finite_edges_begin(); e != delaunay.finite_edges_end(); ++e)
    delaunay_edges.insert(upair(e->first->vertex(CDT::cw(e->second))->info(), e->first->vertex(CDT::ccw(e->second))->info()));
  for (auto e = plain.finite_edges_begin(); e != plain.finite_edges_end(); ++e) {
    const unsigned a = e->first->vertex(CT::cw(e->second))->info(), b = e->first->vertex(CT::ccw(e->second))->info();
    if (!delaunay_edges.count(upair(a, b)) && !plain.is_infinite(e->first) && !plain.is_infinite(e->first->neighbor(e->second)) &&
        c.segments.size() < 15 && rng() % 3 == 0)
      c.segments.emplace_back(a, b);
  }
  for (auto f = plain.finite_faces_begin(); f != plain.finite_faces_end(); ++f)
    c.start.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return c;
}

Edge_set reference_edges(const Constrained_case& c) {
  const CDT reference = constrained<CDT>(c.points, c.segments);
  Edge_set s;
  for (auto e = reference.finite_edges_begin(); e != reference.finite_edges_end(); ++e)
    s.insert(upair(e->first->vertex(CDT::cw(e->second))->info(), e->first->vertex(CDT::ccw(e->second))->info()));
  return s;
}

TEST(FlatConstrained, SegmentsMarkedWithSetConstrainedMatchCGALsConstrainedDelaunayTriangulation) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Constrained_case c = constrained_case(seed);
    ASSERT_GE(c.segments.size(), 5u);
    Tri t = intrinsic_from(c.points, c.start);
    for (const auto& [a, b] : c.segments) {
      const Edge_index e = find_edge(t, a, b);
      ASSERT_TRUE(e.is_valid());
      t.set_constrained(e, true);
    }
    std::mt19937 rng(seed);
    scramble(t, rng, 300);  // flip() refuses the constrained edges
    t.flip_to_Delaunay();
    EXPECT_EQ(t.number_of_non_Delaunay_edges(), 0u);
    int non_Delaunay_constraints = 0;
    for (const auto& [a, b] : c.segments) {
      const Edge_index e = find_edge(t, a, b);
      ASSERT_TRUE(e.is_valid()) << "constrained edge " << a << "-" << b << " was flipped";
      EXPECT_TRUE(t.is_constrained(e));
      non_Delaunay_constraints += t.is_Delaunay(e) ? 0 : 1;
    }
    EXPECT_GT(non_Delaunay_constraints, 0);  // the constraints matter
    const std::string diff = edge_set_difference(edges_of(t), reference_edges(c));
    EXPECT_TRUE(diff.empty()) << "seed " << seed << ":" << diff;
  }
}

// A readable property map Edge_index -> bool over a vector of flags indexed by edge index.
struct Edge_flags_map {
  using key_type = Edge_index;
  using value_type = bool;
  using reference = bool;
  using category = boost::readable_property_map_tag;
  const std::vector<char>* flags = nullptr;
  friend bool get(const Edge_flags_map& m, Edge_index e) { return (*m.flags)[e.idx()] != 0; }
};

TEST(FlatConstrained, SegmentsGivenByTheEdgeIsConstrainedMapNamedParameterMatchCGALsConstrainedDelaunayTriangulation) {
  for (unsigned seed = 5; seed <= 8; ++seed) {
    const Constrained_case c = constrained_case(seed);
    ASSERT_GE(c.segments.size(), 5u);
    Tri t = intrinsic_from(c.points, c.start);
    std::vector<char> flags(t.complex().edge_capacity(), 0);
    for (const auto& [a, b] : c.segments) {
      const Edge_index e = find_edge(t, a, b);
      ASSERT_TRUE(e.is_valid() && e.idx() < flags.size());
      flags[e.idx()] = 1;
    }
    std::mt19937 rng(seed);
    scramble(t, rng, 300, [&](Edge_index e) { return flags[e.idx()] != 0; });  // flips keep edge indices
    const Edge_flags_map map{&flags};
    if (seed % 2) {
      t.flip_to_Delaunay(CGAL::parameters::edge_is_constrained_map(map));
    } else {
      IT::flip_to_Delaunay(t, CGAL::parameters::edge_is_constrained_map(map));  // the free function
    }
    for (const auto& [a, b] : c.segments) {
      const Edge_index e = find_edge(t, a, b);
      ASSERT_TRUE(e.is_valid()) << "constrained edge " << a << "-" << b << " was flipped";
      EXPECT_FALSE(t.is_constrained(e));  // the map does not change the triangulation's own flags
    }
    const std::string diff = edge_set_difference(edges_of(t), reference_edges(c));
    EXPECT_TRUE(diff.empty()) << "seed " << seed << ":" << diff;
    // Without the map, the same triangulation continues to the unconstrained Delaunay triangulation.
    EXPECT_GT(t.flip_to_Delaunay(), 0u);
    const CDT plain_delaunay = constrained<CDT>(c.points, {});
    Edge_set dt;
    for (auto e = plain_delaunay.finite_edges_begin(); e != plain_delaunay.finite_edges_end(); ++e)
      dt.insert(upair(e->first->vertex(CDT::cw(e->second))->info(), e->first->vertex(CDT::ccw(e->second))->info()));
    EXPECT_TRUE(edge_set_difference(edges_of(t), dt).empty());
  }
}

// ===========================================================================
// Robustness: plain double predicates against the default (exact) ones
// ===========================================================================

// Four points on the unit circle, at 86, 117, 243 and 275 degrees (cos and sin rounded to
// double), triangulated by the diagonal 0-2. Found by the search below (seed 24).
const std::array<Point, 4> nearly_cocircular = {Point(0x1.1db8f6d6a5133p-4, 0x1.fec0b7170fff6p-1),
                                                Point(-0x1.d0e2e2b44ddffp-2, 0x1.c83201d3d2c6dp-1),
                                                Point(-0x1.d0e2e2b44de03p-2, -0x1.c83201d3d2c6cp-1),
                                                Point(0x1.64fd6b8c280eep-4, -0x1.fe0d3b41815a2p-1)};

template <class T>
T diamond(const std::array<Point, 4>& p) {
  const auto d = [&](int i, int j) {
    const double dx = p[i].x() - p[j].x(), dy = p[i].y() - p[j].y();
    return std::sqrt(dx * dx + dy * dy);
  };
  return T(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
           std::vector<std::array<double, 3>>{{d(0, 1), d(1, 2), d(2, 0)}, {d(0, 2), d(2, 3), d(3, 0)}});
}

// The exact sign of cot(alpha1) + cot(alpha2), alpha_k the angle opposite o_k in the triangle
// (a_k, b_k, o_k), in CORE::Expr from Heron's formula. It is also the sign of sin(alpha1 + alpha2),
// so it decides the convexity of a corner made of the two angles.
CGAL::Sign exact_two_angle_cotan_sum_sign(double a1, double b1, double o1, double a2, double b2, double o2) {
  // cot = X / (4 area) with X = a^2 + b^2 - o^2: the sign of X1 (4 area2) + X2 (4 area1), free of
  // divisions (CORE's division can fail on a divisor it cannot bound away from zero).
  using E = CORE::Expr;
  const auto x = [](const E& a, const E& b, const E& o) { return a * a + b * b - o * o; };
  const auto four_area = [](const E& a, const E& b, const E& o) {
    return CGAL::sqrt((a + b + o) * (a + b - o) * (a - b + o) * (b + o - a));
  };
  const E A1(a1), B1(b1), O1(o1), A2(a2), B2(b2), O2(o2);
  return CGAL::sign(x(A1, B1, O1) * four_area(A2, B2, O2) + x(A2, B2, O2) * four_area(A1, B1, O1));
}

double distance(const Point& p, const Point& q) {
  const double dx = p.x() - q.x(), dy = p.y() - q.y();
  return std::sqrt(dx * dx + dy * dy);
}

TEST(Robustness, DefaultDelaunayAndConvexityPredicatesEqualTheExactSignOnRightAngledCocircularAndTiedDiamonds) {
  // Diamonds (p0, p1, p2) + (p0, p2, p3) with the diagonal p0 p2, in the families whose signs
  // are hardest in floating point: rotated rectangles (both opposite angles nearly right: the
  // accurate-squares stage), points rounded onto a circle and isosceles trapezoids (opposite
  // signs, nearly equal magnitudes: the double-double stage), integer rectangles with integer
  // diagonals (exact ties: the exact stage) and all of them scaled far out of the filters' range.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> side(0.1, 10), turn(0, 2 * std::numbers::pi), unit(0.05, 0.95);
  std::vector<std::pair<std::string, std::array<Point, 4>>> cases;
  for (int k = 0; k < 150; ++k) {
    const double w = side(rng), h = side(rng), t = turn(rng), c = std::cos(t), s = std::sin(t);
    const auto at = [&](double x, double y) { return Point(c * x - s * y, s * x + c * y); };
    cases.push_back({"rectangle", {at(0, 0), at(w, 0), at(w, h), at(0, h)}});
  }
  for (int k = 0; k < 150; ++k) {
    std::array<Point, 4> p;
    for (int q = 0; q < 4; ++q) {
      const double a = (q + unit(rng)) * std::numbers::pi / 2;
      p[q] = Point(std::cos(a), std::sin(a));
    }
    cases.push_back({"circle", p});
  }
  for (int k = 0; k < 150; ++k) {
    const double a = side(rng), b = side(rng), h = side(rng);
    cases.push_back({"trapezoid", {Point(-a, 0), Point(a, 0), Point(b, h), Point(-b, h)}});
  }
  for (const auto& [w, h] : std::vector<std::pair<double, double>>{{3, 4}, {5, 12}, {8, 15}, {20, 21}, {7, 24}})
    cases.push_back({"integer rectangle", {Point(0, 0), Point(w, 0), Point(w, h), Point(0, h)}});

  std::map<std::string, std::array<int, 3>> signs_seen;  // per family: negative, zero, positive
  for (const auto& [family, p] : cases) {
    for (const double scale : {1.0, 0x1p-60, 1e-35, 1e35}) {
      const double e = scale * distance(p[0], p[2]), a1 = scale * distance(p[0], p[1]),
                   b1 = scale * distance(p[1], p[2]), a2 = scale * distance(p[2], p[3]),
                   b2 = scale * distance(p[3], p[0]);
      ASSERT_TRUE(IT::Filtered_intrinsic_traits::strict_triangle_inequality(a1, b1, e)) << family;
      ASSERT_TRUE(IT::Filtered_intrinsic_traits::strict_triangle_inequality(a2, b2, e)) << family;
      const CGAL::Sign exact = exact_two_angle_cotan_sum_sign(a1, b1, e, a2, b2, e);
      ASSERT_EQ(IT::Filtered_intrinsic_traits::delaunay_sign(a1, b1, e, a2, b2), exact)
          << family << " scale " << scale << std::hexfloat << ": " << a1 << " " << b1 << " " << e << " " << a2
          << " " << b2;
      if (scale == 1.0) ++signs_seen[family][exact + 1];
      // The corner at p0 is made of the angles (p1 p0 p2), opposite b1, and (p2 p0 p3), opposite a2.
      ASSERT_EQ(IT::Filtered_intrinsic_traits::convex_corner_sign(e, a1, b1, b2, a2),
                exact_two_angle_cotan_sum_sign(a1, e, b1, e, b2, a2))
          << family << " scale " << scale;
    }
  }
  // The rounded rectangles and circles fall on both sides of the tie; the integer ones are ties.
  for (const char* family : {"rectangle", "circle"}) {
    EXPECT_GT(signs_seen[family][0], 10) << family;
    EXPECT_GT(signs_seen[family][2], 10) << family;
  }
  EXPECT_EQ(signs_seen["integer rectangle"][1], 5);
}

TEST(Robustness, DefaultPredicatesEqualTheExactSignOnRandomDiamondsWithOppositeAnglesOfBothKindsAtAllScales) {
  // Diamonds over the edge (0,0)-(1,0): an apex C above, an apex D below,
  // generic (one opposite angle obtuse and the other acute, both acute, both
  // obtuse), with D nearly on the circle through (0,0), (1,0), C (relative
  // offsets 1e-18..1e-6, down to below the rounding of the lengths), or with flat triangles (heights down to 1e-7); all
  // scaled by 2^k, k in [-120, 120], in and out of the filters' ranges. The
  // oracle is the sign of cot + cot in CORE::Expr; the families must reach
  // both signs, and opposite signs of X = a^2 + b^2 - e^2 (decided by
  // rationals), where the default traits compare X1 u2 v2 with -X2 u1 v1.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  using Q = CGAL::Exact_rational;
  const auto x_sign = [](double a, double b, double e) {
    return CGAL::sign(Q(a) * Q(a) + Q(b) * Q(b) - Q(e) * Q(e));
  };
  std::array<int, 3> seen{};  // exact Delaunay signs
  int opposite_x = 0, tested = 0;
  for (int k = 0; k < 6000; ++k) {
    const int family = k % 3;
    const double height = family == 2 ? std::pow(10.0, -7 * unit(rng)) : 0.05 + 2 * unit(rng);
    const double cx = 3 * unit(rng) - 1, cy = height;
    double dx = 3 * unit(rng) - 1, dy = -(family == 2 ? std::pow(10.0, -7 * unit(rng)) : 0.05 + 2 * unit(rng));
    if (family == 1) {  // onto the circle through (0,0), (1,0), C, then off it
      const double my = (cx * cx - cx + cy * cy) / (2 * cy), r = std::hypot(0.5, my);
      const double t = -std::numbers::pi * (0.02 + 0.96 * unit(rng));
      const double off = 1 + (unit(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -6 - 12 * unit(rng));
      dx = 0.5 + off * r * std::cos(t);
      dy = my + off * r * std::sin(t);
      if (!(dy < 0)) continue;
    }
    const double scale = std::ldexp(1.0, int(std::floor(241 * unit(rng))) - 120);
    const double e = scale, a1 = scale * std::hypot(cx, cy), b1 = scale * std::hypot(cx - 1, cy),
                 a2 = scale * std::hypot(dx - 1, dy), b2 = scale * std::hypot(dx, dy);
    if (!IT::Filtered_intrinsic_traits::strict_triangle_inequality(a1, b1, e) ||
        !IT::Filtered_intrinsic_traits::strict_triangle_inequality(a2, b2, e))
      continue;
    ++tested;
    const CGAL::Sign exact = exact_two_angle_cotan_sum_sign(a1, b1, e, a2, b2, e);
    ASSERT_EQ(IT::Filtered_intrinsic_traits::delaunay_sign(a1, b1, e, a2, b2), exact)
        << "family " << family << std::hexfloat << ": " << a1 << " " << b1 << " " << e << " " << a2 << " " << b2;
    ASSERT_EQ(IT::Filtered_intrinsic_traits::convex_corner_sign(e, a1, b1, b2, a2),
              exact_two_angle_cotan_sum_sign(a1, e, b1, e, b2, a2))
        << "family " << family << std::hexfloat << ": " << a1 << " " << b1 << " " << e << " " << a2 << " " << b2;
    ++seen[exact + 1];
    if (x_sign(a1, b1, e) * x_sign(a2, b2, e) < 0) ++opposite_x;
  }
  EXPECT_GT(tested, 4500);
  EXPECT_GT(seen[0], 1000);  // non-Delaunay
  EXPECT_GT(seen[2], 1000);  // Delaunay
  EXPECT_GT(opposite_x, 1500) << "tested " << tested << ", signs " << seen[0] << " " << seen[1] << " " << seen[2];
}

TEST(Robustness, ErrorFreeProductsAndAccurateDifferencesOfSquaresAreExactOrBoundedWithAndWithoutHardwareFma) {
  // The default traits' accurate stage computes X = u^2 + v^2 - w^2 from error-free squares, by the
  // fma instruction where the processor has it and by Dekker's product otherwise: both must be
  // exact, give the same bits, and the error bound must hold against exact rationals. Nearly right
  // corners (w the rounded hypotenuse: the Sterbenz path) and ordinary ones (the compensated sum).
  namespace I = IT::internal;
  using Q = CGAL::Exact_rational;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> side(0.1, 10);
  int right_corners = 0;
  for (int k = 0; k < 2000; ++k) {
    const double scale = std::ldexp(1.0, int(k % 41) * 4 - 80);  // 2^-80 .. 2^80
    const double u = scale * side(rng), v = scale * side(rng);
    const bool right = k % 2 == 0;
    const double w = right ? std::sqrt(u * u + v * v) : scale * side(rng) * 0.5 + std::abs(u - v);
    for (const double a : {u, v, w}) {
      double h0, l0, h1, l1;
      I::exact_product<false>(a, a * 0.75, h0, l0);
      I::exact_product<true>(a, a * 0.75, h1, l1);
      ASSERT_EQ(Q(h0) + Q(l0), Q(a) * Q(a * 0.75)) << std::hexfloat << a;
      ASSERT_EQ(h0, h1);
      ASSERT_EQ(l0, l1);
    }
    const I::Approximate_value by_dekker = I::accurate_difference_of_squares_with<false>(u, v, w);
    const I::Approximate_value by_fma = I::accurate_difference_of_squares_with<true>(u, v, w);
    const I::Approximate_value chosen = I::accurate_difference_of_squares(u, v, w);
    ASSERT_EQ(by_dekker.value, by_fma.value);
    ASSERT_EQ(by_dekker.error, by_fma.error);
    ASSERT_EQ(chosen.value, by_fma.value);
    const Q exact = Q(u) * Q(u) + Q(v) * Q(v) - Q(w) * Q(w);
    const Q deviation = Q(by_fma.value) - exact;
    ASSERT_LE(CGAL::abs(deviation), Q(by_fma.error)) << std::hexfloat << u << " " << v << " " << w;
    if (right && CGAL::abs(exact) < Q(1e-12) * Q(w) * Q(w)) ++right_corners;
  }
  EXPECT_GT(right_corners, 900);  // the nearly right corners were nearly right
}

TEST(Robustness, FlippedDiagonalInDoubleIsWithinItsConditionBoundOfTheExactDiagonalOfTheSameLengths) {
  // The new length of a flip, computed in double (shared by the default and the double traits),
  // against the exact diagonal of the same five stored lengths (CORE::Expr, nested square roots):
  // the relative error stays within a few units of roundoff times (1 + the condition number that
  // decides when a flip takes its length from the input instead). Diamonds from regular to needles
  // and flat triangles of aspect 1e6, at scales 2^-40 .. 2^40.
  namespace I = IT::internal;
  using Exact = IT::Exact_intrinsic_traits<>;
  using E = Exact::FT;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int needles = 0;
  for (int k = 0; k < 1500; ++k) {
    const double aspect = std::pow(10.0, 6 * std::abs(unit(rng)));
    const double scale = std::ldexp(1.0, int(k % 21) * 4 - 40);
    // Tall needles (apices far from AB) and flat triangles (an apex close to the line AB).
    const double height = k % 2 ? aspect : 1 / aspect;
    const double cx = 1.5 * unit(rng) + 0.5, cy = std::abs(unit(rng)) * height + 1e-12;
    const double dx = 1.5 * unit(rng) + 0.5, dy = -(std::abs(unit(rng)) * (k % 3 ? height : 1) + 1e-12);
    const auto dist = [&](double x0, double y0, double x1, double y1) {
      return scale * std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
    };
    // A = (0,0), B = (1,0), C above AB, D below: sides AB, BC, CA of (A,B,C), AD, DB of (B,A,D).
    const double ab = scale, bc = dist(1, 0, cx, cy), ca = dist(0, 0, cx, cy), ad = dist(0, 0, dx, dy),
                 db = dist(1, 0, dx, dy);
    if (!IT::Filtered_intrinsic_traits::strict_triangle_inequality(ab, bc, ca) ||
        !IT::Filtered_intrinsic_traits::strict_triangle_inequality(ab, ad, db))
      continue;
    const double condition = I::flipped_diagonal_condition(ab, bc, ca, ad, db);
    if (!std::isfinite(condition)) continue;
    if (condition > 1e3) ++needles;
    const double l = IT::Filtered_intrinsic_traits::flipped_length(ab, bc, ca, ad, db);
    ASSERT_EQ(l, IT::Double_intrinsic_traits::flipped_length(ab, bc, ca, ad, db));
    const E exact = Exact::flipped_length(E(ab), E(bc), E(ca), E(ad), E(db));
    const double bound = 8 * I::unit_roundoff * (1 + condition);
    ASSERT_LE(CGAL::abs(E(l) - exact), E(bound) * exact)
        << std::hexfloat << ab << " " << bc << " " << ca << " " << ad << " " << db << std::defaultfloat
        << " condition " << condition;
  }
  EXPECT_GT(needles, 100);  // the ill-conditioned diamonds were there
}

TEST(Robustness, FlippedDiagonalOfAParallelogramIsWithinItsConditionBoundOfTheExactDiagonal) {
  // Parallelograms (two triangles with the same sides, as a rectangle's halves) take the
  // parallelogram law in double: the same bound as the general formula against the exact diagonal
  // (CORE::Expr), for nearly rectangular ones (the new diagonal about as long as the old) and for
  // flat ones (the new diagonal much shorter: the general formula), at scales 2^-40 .. 2^40.
  namespace I = IT::internal;
  using Exact = IT::Exact_intrinsic_traits<>;
  using E = Exact::FT;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  int nearly_rectangular = 0, flat = 0;
  for (int k = 0; k < 1200; ++k) {
    const double scale = std::ldexp(1.0, int(k % 21) * 4 - 40);
    // Corner C of the triangle (A, B, C) at angle theta, with sides CA and CB.
    const double ca = scale * (0.1 + unit(rng)), bc = scale * (0.1 + unit(rng));
    const double theta = k % 3 == 0 ? std::numbers::pi / 2 * (1 + 1e-9 * (unit(rng) - 0.5))
                                    : std::numbers::pi * (0.05 + 0.9 * unit(rng));
    const double ab = std::sqrt(ca * ca + bc * bc - 2 * ca * bc * std::cos(theta));
    if (!IT::Filtered_intrinsic_traits::strict_triangle_inequality(ab, bc, ca)) continue;
    // The mirror triangle (B, A, D): AD = BC, DB = CA.
    const double condition = I::flipped_diagonal_condition(ab, bc, ca, bc, ca);
    if (!std::isfinite(condition)) continue;
    const double l = IT::Filtered_intrinsic_traits::flipped_length(ab, bc, ca, bc, ca);
    const E exact = Exact::flipped_length(E(ab), E(bc), E(ca), E(bc), E(ca));
    if (2 * l * l >= ab * ab) ++nearly_rectangular;
    else ++flat;
    ASSERT_LE(CGAL::abs(E(l) - exact), E(8 * I::unit_roundoff * (1 + condition)) * exact)
        << std::hexfloat << ab << " " << bc << " " << ca << std::defaultfloat << " condition " << condition;
  }
  EXPECT_GT(nearly_rectangular, 500);
  EXPECT_GT(flat, 100);
}

TEST(Robustness, ALengthBelowTheHypotenuseHasASquareBelowTheSumOfSquaresAndIsWithinAFewUlpsOfIt) {
  // internal::double_below_hypotenuse(a, b): l^2 < a^2 + b^2 exactly (rationals), and
  // l >= sqrt(a^2 + b^2) (1 - 4 epsilon), over lengths 1e-100 .. 1e100 and ratios up to 1e8.
  using Q = CGAL::Exact_rational;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0, 1);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int k = 0; k < 3000; ++k) {
    const double a = std::pow(10.0, -99.0 + 198.0 * unit(rng)) ;
    const double b = a * std::pow(10.0, 8 * (unit(rng) - 0.5));
    if (!(b > 1e-100 && b < 1e100)) continue;
    const double l = IT::internal::double_below_hypotenuse(a, b);
    const Q sum = Q(a) * Q(a) + Q(b) * Q(b);
    ASSERT_LT(Q(l) * Q(l), sum) << std::hexfloat << a << " " << b;
    ASSERT_GE(Q(l) * Q(l), Q((1 - 4 * eps) * (1 - 4 * eps)) * sum) << std::hexfloat << a << " " << b;
  }
}

TEST(Robustness, OnGridsOfRectanglesWithRandomDiagonalsTheDefaultTraitsEndExactlyDelaunayWithLengthsWithinAFewUlps) {
  // A grid of rectangles (random column widths and row heights), each split by a random diagonal,
  // lengths rounded from the coordinates: every diagonal is a tie of four cocircular points that
  // the rounding decides, the case of CAD tessellations. After flip_to_Delaunay every edge passes
  // the exact test, and every edge (flipped ones included) has the length of the segment between
  // its two vertices within 32 units of roundoff (exact rationals), whatever the nudges did.
  using Q = CGAL::Exact_rational;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0, 1);
  int flips = 0;
  for (int g = 0; g < 4; ++g) {
    const int n = 12;
    std::vector<double> xs{0}, ys{0};
    for (int i = 0; i < n; ++i) {
      xs.push_back(xs.back() + 0.3 + unit(rng));
      ys.push_back(ys.back() + 0.3 + unit(rng));
    }
    std::vector<Point> p;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) p.emplace_back(xs[i], ys[j]);
    const auto id = [&](int i, int j) { return j * (n + 1) + i; };
    const auto d = [&](int u, int v) {
      const double dx = p[u].x() - p[v].x(), dy = p[u].y() - p[v].y();
      return std::sqrt(dx * dx + dy * dy);
    };
    std::vector<std::array<int, 3>> faces;
    std::vector<std::array<double, 3>> lengths;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), e = id(i, j + 1);
        const std::array<std::array<int, 3>, 2> two =
            unit(rng) < 0.5 ? std::array<std::array<int, 3>, 2>{{{a, b, c}, {a, c, e}}}
                            : std::array<std::array<int, 3>, 2>{{{a, b, e}, {b, c, e}}};
        for (const auto& f : two) {
          faces.push_back(f);
          lengths.push_back({d(f[0], f[1]), d(f[1], f[2]), d(f[2], f[0])});
        }
      }
    Tri t(faces, lengths);
    flips += int(t.flip_to_Delaunay());
    EXPECT_EQ(count_exactly_non_Delaunay(t, true), 0) << "grid " << g;
    for (const Edge_index e : t.edges()) {
      const Halfedge_index h = t.halfedge(e);
      const Point& u = p[t.source(h).idx()];
      const Point& v = p[t.target(h).idx()];
      const Q dx = Q(u.x()) - Q(v.x()), dy = Q(u.y()) - Q(v.y()), exact2 = dx * dx + dy * dy;
      const Q l2 = Q(t.length(e)) * Q(t.length(e));
      ASSERT_LE(CGAL::abs(l2 - exact2), Q(64 * IT::internal::unit_roundoff) * exact2) << "grid " << g;
    }
  }
  EXPECT_GT(flips, 50);  // the rounding made about half of the diagonals non-Delaunay
}

TEST(Robustness, DefaultStrictTriangleInequalityIsExactWhenASideEqualsOrNearlyEqualsTheRoundedSumOfTheOthers) {
  // Lengths whose sum rounds onto the third side (or one unit in the last place off it), across
  // binades down to subnormals: the default traits must answer as exact rationals do.
  using Q = CGAL::Exact_rational;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> mantissa(0.5, 2);
  int rounded_onto = 0, checked = 0;
  for (int k = 0; k < 40000; ++k) {
    const bool tiny = k % 10 == 0;
    double y = std::ldexp(mantissa(rng), tiny ? -1060 + int(rng() % 40) : int(rng() % 200) - 100);
    double z = tiny ? std::ldexp(mantissa(rng), -1070 + int(rng() % 60))
                    : (k % 3 == 0 ? std::ldexp(mantissa(rng), int(rng() % 200) - 100)
                                  : y * mantissa(rng) * std::ldexp(1.0, -int(rng() % 60)));
    if (k % 2) std::swap(y, z);
    const double s = y + z;
    const double x = k % 4 == 0   ? s
                     : k % 4 == 1 ? std::nextafter(s, 0.0)
                     : k % 4 == 2 ? std::nextafter(s, 1e300)
                                  : s * mantissa(rng);
    if (!(x > 0)) continue;
    if (x == s && Q(x) != Q(y) + Q(z)) ++rounded_onto;
    const Q qx(x), qy(y), qz(z);
    const bool exact = qx < qy + qz && qy < qz + qx && qz < qx + qy;
    // Every rotation of the arguments.
    using Traits = IT::Filtered_intrinsic_traits;
    ASSERT_EQ(Traits::strict_triangle_inequality(x, y, z), exact) << std::hexfloat << x << " " << y << " " << z;
    ASSERT_EQ(Traits::strict_triangle_inequality(y, z, x), exact) << std::hexfloat << x << " " << y << " " << z;
    ASSERT_EQ(Traits::strict_triangle_inequality(z, x, y), exact) << std::hexfloat << x << " " << y << " " << z;
    ++checked;
  }
  EXPECT_GT(rounded_onto, 3000);  // sums that round onto the side, decided by the rounding error's sign
  EXPECT_GT(checked, 35000);
}

TEST(Robustness, ConstructionAcceptsAFaceExactlyWhenItsLengthsPassTheStrictTriangleInequality) {
  // The constructor's check of every face (a pass over the faces from the rounded sums, then the
  // traits' exact test where it was not certain): a face whose side equals, or is one unit in the
  // last place off, the rounded sum of the other two is accepted exactly when the exact rational
  // inequalities hold, in a strip of good faces (the failing face is the one named).
  using Q = CGAL::Exact_rational;
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> mantissa(0.5, 2);
  int accepted = 0, rejected = 0;
  for (int k = 0; k < 4000; ++k) {
    const double y = std::ldexp(mantissa(rng), int(rng() % 80) - 40);
    const double z = k % 2 ? std::ldexp(mantissa(rng), int(rng() % 80) - 40) : y * std::ldexp(mantissa(rng), -int(rng() % 60));
    const double sum = y + z;
    const double x = k % 3 == 0 ? sum : std::nextafter(sum, k % 3 == 1 ? 0.0 : 1e300);
    const bool exact = Q(x) < Q(y) + Q(z) && Q(y) < Q(z) + Q(x) && Q(z) < Q(x) + Q(y);
    // Three faces in a strip, the middle one (face 1) with the tested sides; its neighbours are
    // equilateral-ish on the shared sides y and z.
    const std::vector<std::array<int, 3>> faces{{0, 1, 2}, {1, 3, 2}, {3, 4, 2}};
    const std::vector<std::array<double, 3>> lengths{{y, y, y}, {x, z, y}, {z, z, z}};
    // Face 1 = (1, 3, 2): sides 1-3 = x, 3-2 = z, 2-1 = y; face 0 shares 1-2 (y), face 2 shares 3-2 (z).
    try {
      const Tri t(faces, lengths);
      EXPECT_TRUE(exact) << std::hexfloat << x << " " << y << " " << z;
      EXPECT_EQ(t.number_of_faces(), 3u);
      ++accepted;
    } catch (const IT::Invalid_geometry& error) {
      EXPECT_FALSE(exact) << std::hexfloat << x << " " << y << " " << z;
      EXPECT_NE(std::string(error.what()).find("face 1 "), std::string::npos) << error.what();
      ++rejected;
    }
  }
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(rejected, 1000);
}

TEST(Robustness, DoublePredicatesLeaveANonDelaunayEdgeThatTheDefaultTraitsFlip) {
  Double_tri dbl = diamond<Double_tri>(nearly_cocircular);
  Tri flt = diamond<Tri>(nearly_cocircular);
  ASSERT_EQ(dbl.lengths(), flt.lengths());  // the same stored lengths
  // By the exact sign on the stored lengths, the diagonal 0-2 is not Delaunay...
  EXPECT_EQ(count_exactly_non_Delaunay(flt, true), 1);
  EXPECT_EQ(count_exactly_non_Delaunay(flt, false), 1);
  // ... but double arithmetic rounds its (tiny, negative) cotangent sum to a non-negative value.
  const Edge_index diagonal(2u);
  ASSERT_EQ(upair(dbl.source(dbl.halfedge(diagonal)), dbl.target(dbl.halfedge(diagonal))), upair(0, 2));
  EXPECT_TRUE(dbl.is_Delaunay(diagonal));
  EXPECT_FALSE(flt.is_Delaunay(diagonal));
  EXPECT_EQ(dbl.flip_to_Delaunay(), 0u);
  EXPECT_EQ(count_exactly_non_Delaunay(dbl, true), 1);  // left non-Delaunay
  EXPECT_EQ(count_exactly_non_Delaunay(dbl, false), 1);
  EXPECT_EQ(flt.flip_to_Delaunay(), 1u);
  EXPECT_EQ(count_exactly_non_Delaunay(flt, true), 0);  // the default model is Delaunay exactly
  EXPECT_EQ(count_exactly_non_Delaunay(flt, false), 0);
  EXPECT_EQ(upair(flt.source(flt.halfedge(diagonal)), flt.target(flt.halfedge(diagonal))), upair(1, 3));
}

TEST(Robustness, ADeterministicSearchFindsNearlyCocircularDiamondsWhereDoubleFails) {
  // Four points on the unit circle at integer degrees, one per quadrant (seeded).
  int double_fails = 0, tried = 0;
  bool fixed_case_found = false;
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> deg(1, 89);
    std::array<Point, 4> p;
    for (int k = 0; k < 4; ++k) {
      const double a = (90 * k + deg(rng)) * std::numbers::pi / 180;
      p[k] = Point(std::cos(a), std::sin(a));
    }
    ++tried;
    Double_tri dbl = diamond<Double_tri>(p);
    Tri flt = diamond<Tri>(p);
    dbl.flip_to_Delaunay();
    flt.flip_to_Delaunay();
    EXPECT_EQ(count_exactly_non_Delaunay(flt, true), 0) << "seed " << seed;
    if (count_exactly_non_Delaunay(dbl, true) > 0) {
      ++double_fails;
      if (p == nearly_cocircular) fixed_case_found = true;
    }
  }
  EXPECT_EQ(tried, 300);
  EXPECT_GE(double_fails, 3);
  EXPECT_TRUE(fixed_case_found);  // seed 24 gives the fixed configuration above (with this libm)
}

TEST(Robustness, OnAScrambledNearlyCocircularPolygonTheDefaultTraitsEndExactlyDelaunay) {
  // 24 points on the unit circle (rounded), fan-triangulated then scrambled: every diamond is
  // nearly cocircular, so double predicates decide many of them wrongly.
  int double_left_bad = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 2 * std::numbers::pi);
    std::vector<double> angles(24);
    for (double& a : angles) a = u(rng);
    std::sort(angles.begin(), angles.end());
    std::vector<Point> p;
    for (const double a : angles) p.emplace_back(std::cos(a), std::sin(a));
    std::vector<std::array<int, 3>> faces;
    std::vector<std::array<double, 3>> lengths;
    const auto d = [&](int i, int j) {
      const double dx = p[i].x() - p[j].x(), dy = p[i].y() - p[j].y();
      return std::sqrt(dx * dx + dy * dy);
    };
    for (int i = 1; i + 1 < 24; ++i) {
      faces.push_back({0, i, i + 1});
      lengths.push_back({d(0, i), d(i, i + 1), d(i + 1, 0)});
    }
    Tri flt(faces, lengths);
    Double_tri dbl(faces, lengths);
    std::mt19937 r2(seed + 100);
    scramble(flt, r2, 60);
    flt.flip_to_Delaunay();
    EXPECT_EQ(count_exactly_non_Delaunay(flt, true), 0) << "seed " << seed;
    EXPECT_EQ(count_exactly_non_Delaunay(flt, false), 0) << "seed " << seed;
    try {
      dbl.flip_to_Delaunay();
      double_left_bad += count_exactly_non_Delaunay(dbl, true);
    } catch (const IT::Non_termination&) {
      ++double_left_bad;  // cycling is the other failure mode of inexact predicates
    }
  }
  EXPECT_GT(double_left_bad, 0);
}

} // namespace
