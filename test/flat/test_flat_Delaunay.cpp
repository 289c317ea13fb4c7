// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Flat inputs: the intrinsic Delaunay triangulation of a triangulated convex
// planar domain is the (extrinsic) Delaunay triangulation of its vertices.
// Oracle: CGAL::Delaunay_triangulation_2 with exact predicates (Epick), and
// for cocircular configurations CGAL's exact in-circle test on the original
// coordinates. The starting triangulations come from CGAL::Triangulation_2
// (plain insertion, not Delaunay) scrambled by random intrinsic flips.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <gtest/gtest.h>

#include "support/edge_set_difference.h"
#include "support/index_names.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using namespace intrinsic_test::index_names;
using intrinsic_test::edge_set_difference;
using Tri = IT::Intrinsic_triangulation<>;
using K = CGAL::Epick;
using Point = K::Point_2;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Plain_triangulation = CGAL::Triangulation_2<K, Tds>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
using Edge_set = std::set<std::pair<long, long>>;
using Faces = std::vector<std::array<unsigned, 3>>;

std::pair<long, long> upair(long a, long b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

// Finite faces of a CGAL 2D triangulation as (counterclockwise) triples of vertex infos.
template <class T2>
Faces faces_of(const T2& t) {
  Faces f;
  for (auto it = t.finite_faces_begin(); it != t.finite_faces_end(); ++it)
    f.push_back({it->vertex(0)->info(), it->vertex(1)->info(), it->vertex(2)->info()});
  return f;
}

template <class T2>
Edge_set edges_of(const T2& t) {
  Edge_set s;
  for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e)
    s.insert(upair(e->first->vertex(T2::cw(e->second))->info(), e->first->vertex(T2::ccw(e->second))->info()));
  return s;
}

template <class T2>
T2 triangulate(const std::vector<Point>& pts) {
  std::vector<std::pair<Point, unsigned>> with_info;
  for (unsigned i = 0; i < pts.size(); ++i) with_info.emplace_back(pts[i], i);
  T2 t;
  for (const auto& p : with_info) t.insert(p.first)->info() = p.second;  // in order: not spatially sorted
  EXPECT_EQ(t.number_of_vertices(), pts.size());
  return t;
}

// The intrinsic triangulation of a flat triangulated domain, read from a Surface_mesh of 2D
// points (or of 3D points at z = 0), vertex i being point i.
template <class P>
Tri intrinsic_from(const std::vector<Point>& pts, const Faces& faces) {
  CGAL::Surface_mesh<P> m;
  for (const Point& p : pts) {
    if constexpr (std::is_same_v<P, K::Point_2>) m.add_vertex(p);
    else m.add_vertex(P(p.x(), p.y(), 0.0));
  }
  for (const auto& f : faces) {
    const auto fd = m.add_face(CGAL::SM_Vertex_index(f[0]), CGAL::SM_Vertex_index(f[1]), CGAL::SM_Vertex_index(f[2]));
    EXPECT_TRUE(fd.is_valid());
  }
  return Tri(m);
}

Edge_set edges_of(const Tri& t) {
  Edge_set s;
  for (const Edge_index e : t.edges()) {
    const long a = t.source(t.halfedge(e)), b = t.target(t.halfedge(e));
    EXPECT_NE(a, b) << "a loop in a flat simplicial domain";
    const bool inserted = s.insert(upair(a, b)).second;
    EXPECT_TRUE(inserted) << "a multiple edge " << a << "-" << b;
  }
  return s;
}

// Random legal flips; returns the number done.
int scramble(Tri& t, std::mt19937& rng, int flips) {
  int done = 0;
  for (int k = 0; k < 20 * flips && done < flips; ++k)
    if (t.flip(Edge_index(size_type(rng() % t.complex().edge_capacity()))) == Flip_status::flipped) ++done;
  return done;
}

std::vector<Point> random_points(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng));
  return pts;
}

double hull_area(const Delaunay& dt) {
  double a = 0;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) a += dt.triangle(f).area();
  return a;
}

// Every edge of t joins two input points and its length is their distance (it is a straight
// segment), up to tol relative to the larger of that distance and the domain's scale.
void expect_lengths_are_distances(const Tri& t, const std::vector<Point>& pts, double tol, double scale = 0) {
  for (const Edge_index e : t.edges()) {
    const Point &p = pts[t.source(t.halfedge(e))], &q = pts[t.target(t.halfedge(e))];
    const double d = std::sqrt(CGAL::squared_distance(p, q));
    EXPECT_LE(std::abs(t.length(e) - d), tol * (std::max)(d, scale));
  }
}

// ===========================================================================

TEST(FlatDelaunay, RandomPointsInGeneralPositionGiveCGALsDelaunayTriangulation) {
  int cases = 0;
  for (const int n : {20, 100, 400}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const std::vector<Point> pts = random_points(seed * 1000 + unsigned(n), n);
      const Delaunay dt = triangulate<Delaunay>(pts);
      const Plain_triangulation start = triangulate<Plain_triangulation>(pts);
      Tri t = intrinsic_from<K::Point_2>(pts, faces_of(start));
      ASSERT_EQ(t.check_validity(), "");
      EXPECT_GT(t.number_of_non_Delaunay_edges(), 0u);  // the insertion triangulation is not Delaunay
      std::mt19937 rng(seed);
      EXPECT_GT(scramble(t, rng, int(2 * t.number_of_edges())), 0);
      EXPECT_GT(t.flip_to_Delaunay(), 0u);
      EXPECT_TRUE(t.is_Delaunay());
      const std::string diff = edge_set_difference(edges_of(t), edges_of(dt));
      EXPECT_TRUE(diff.empty()) << "n = " << n << ", seed " << seed << ":" << diff;
      // Thousands of random flips through skinny diamonds accumulate rounding (absolute errors of
      // about 1e-13 on the unit square).
      EXPECT_NEAR(t.total_area(), hull_area(dt), 1e-10);
      expect_lengths_are_distances(t, pts, 1e-11, 1.0);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 12);
}

TEST(FlatDelaunay, PointsAtZeroHeightIn3DGiveTheSameResultAs2DPoints) {
  const std::vector<Point> pts = random_points(77, 150);
  const Delaunay dt = triangulate<Delaunay>(pts);
  const Faces start = faces_of(triangulate<Plain_triangulation>(pts));
  Tri t2 = intrinsic_from<K::Point_2>(pts, start);
  Tri t3 = intrinsic_from<K::Point_3>(pts, start);
  EXPECT_EQ(t2.lengths(), t3.lengths());
  t2.flip_to_Delaunay();
  t3.flip_to_Delaunay();
  EXPECT_EQ(edges_of(t3), edges_of(dt));
  EXPECT_EQ(edges_of(t2), edges_of(t3));
}

TEST(FlatDelaunay, AScrambledDelaunayTriangulationFlipsBackToItself) {
  const std::vector<Point> pts = random_points(5, 200);
  const Delaunay dt = triangulate<Delaunay>(pts);
  Tri t = intrinsic_from<K::Point_2>(pts, faces_of(dt));
  EXPECT_EQ(t.number_of_non_Delaunay_edges(), 0u);
  EXPECT_EQ(t.flip_to_Delaunay(), 0u);  // already Delaunay: nothing to do
  std::mt19937 rng(6);
  for (int round = 0; round < 3; ++round) {
    EXPECT_GT(scramble(t, rng, 300), 100);
    EXPECT_FALSE(t.is_Delaunay());
    t.flip_to_Delaunay();
    const std::string diff = edge_set_difference(edges_of(t), edges_of(dt));
    EXPECT_TRUE(diff.empty()) << "round " << round << ":" << diff;
  }
  expect_lengths_are_distances(t, pts, 1e-11, 1.0);
}

// Checks that t is a triangulation of the points and that every interior edge is Delaunay in the
// exact sense on the original coordinates: each face is counterclockwise in the plane, and the
// apex of the other face is not strictly inside the circle through a face (CGAL's exact in-circle).
void expect_exactly_Delaunay_on_coordinates(const Tri& t, const std::vector<Point>& pts, int& cocircular) {
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    EXPECT_EQ(CGAL::orientation(pts[t.source(h)], pts[t.target(h)], pts[t.target(t.next(h))]), CGAL::LEFT_TURN);
  }
  for (const Edge_index e : t.edges()) {
    if (t.is_boundary(e)) continue;
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const Point &a = pts[t.source(h)], &b = pts[t.target(h)], &c = pts[t.target(t.next(h))],
                &d = pts[t.target(t.next(o))];
    const CGAL::Oriented_side s = CGAL::side_of_oriented_circle(a, b, c, d);
    EXPECT_NE(s, CGAL::ON_POSITIVE_SIDE) << "edge " << t.source(h) << "-" << t.target(h) << " is not Delaunay";
    if (s == CGAL::ON_ORIENTED_BOUNDARY) ++cocircular;
  }
}

TEST(FlatDelaunay, CocircularIntegerGridEndsWithEdgesPassingTheExactInCircleTest) {
  // Integer points of [0,9] x [0,6]: every unit square has four cocircular corners, so the
  // Delaunay triangulation is not unique; every result must still be Delaunay exactly.
  const int nx = 9, ny = 6;
  std::vector<Point> pts;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) pts.emplace_back(i, j);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    Faces faces;  // random diagonals
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const unsigned a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
        if (rng() % 2) {
          faces.push_back({a, b, c});
          faces.push_back({a, c, d});
        } else {
          faces.push_back({a, b, d});
          faces.push_back({b, c, d});
        }
      }
    for (const bool scrambled : {false, true}) {
      Tri t = intrinsic_from<K::Point_2>(pts, faces);
      if (scrambled) {
        scramble(t, rng, 400);  // creates long thin non-Delaunay edges
        EXPECT_FALSE(t.is_Delaunay());
      }
      t.flip_to_Delaunay();
      EXPECT_TRUE(t.is_Delaunay());
      EXPECT_EQ(t.check_validity(), "");
      int cocircular = 0;
      expect_exactly_Delaunay_on_coordinates(t, pts, cocircular);
      EXPECT_EQ(cocircular, nx * ny);  // one diagonal per unit square, each a cocircular tie
      EXPECT_EQ(t.number_of_faces(), unsigned(2 * nx * ny));
      // Lawson's flips never pass through a straight corner (such an edge is strictly Delaunay),
      // so from a triangulation of the grid the lengths stay exact to a few ulps. Random flips do
      // pass through corners that are straight in the plane but convex by an ulp on the rounded
      // lengths: the slivers they create perturb the lengths by O(sqrt(epsilon)).
      const double tol = scrambled ? 1e-6 : 1e-14;
      EXPECT_NEAR(t.total_area(), double(nx * ny), double(nx * ny) * tol);
      expect_lengths_are_distances(t, pts, tol);
    }
  }
}

TEST(FlatDelaunay, CocircularPointsAroundACenterGiveTheUniqueFan) {
  // The twelve integer points of the circle of radius 5 and its center: every triangle of three
  // circle points has the center strictly inside its circumcircle, so the fan is the unique
  // Delaunay triangulation although the twelve points are cocircular.
  std::vector<Point> pts{{0, 0}};
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0},
                                                             {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}})
    pts.emplace_back(x, y);
  // Add a second ring of cocircular points (radius 5 * sqrt 2 ~ 7.07: (7,1), (5,5), (1,7), ...) for more ties.
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{7, 1}, {5, 5}, {1, 7}, {-1, 7}, {-5, 5}, {-7, 1},
                                                             {-7, -1}, {-5, -5}, {-1, -7}, {1, -7}, {5, -5}, {7, -1}})
    pts.emplace_back(x, y);
  const Delaunay dt = triangulate<Delaunay>(pts);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    // Different insertion orders, different starting triangulations.
    std::mt19937 rng(seed);
    Plain_triangulation start;
    std::vector<unsigned> order(pts.size());
    for (unsigned i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (const unsigned i : order) start.insert(pts[i])->info() = i;
    for (const bool scrambled : {false, true}) {
      Tri t = intrinsic_from<K::Point_2>(pts, faces_of(start));
      if (scrambled) scramble(t, rng, 100);
      t.flip_to_Delaunay();
      int cocircular = 0;
      expect_exactly_Delaunay_on_coordinates(t, pts, cocircular);
      // The center is joined to all twelve inner ring points.
      std::size_t center_degree = 0;
      for (const auto& [a, b] : edges_of(t)) center_degree += (a == 0 || b == 0) ? 1 : 0;
      EXPECT_EQ(center_degree, 12u);
      EXPECT_EQ(t.degree(Vertex_index(0u)), 12u);
      const double tol = scrambled ? 1e-6 : 1e-14;  // see the grid test
      EXPECT_NEAR(t.total_area(), hull_area(dt), hull_area(dt) * tol);
      expect_lengths_are_distances(t, pts, tol);
    }
  }
}

} // namespace
