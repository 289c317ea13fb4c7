// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// FlipOut geodesic paths, loops, networks (Geodesics/Flip_geodesic_path.h) and
// Bezier curves (Geodesics/Flip_geodesic_Bezier_curve.h) against independent
// oracles: the straight segment on a flat domain, the perimeter of a prism for
// loops, the plane's de Casteljau subdivision on flat and developable meshes,
// CGAL's exact polyhedral geodesic distances (Surface_mesh_shortest_path) on
// corpus meshes; and invariants: the traced
// polyline lies on the input and has the reported length, every wedge at the
// end is at least pi.

#include <CGAL/Intrinsic_triangulations/Geodesics/Flip_geodesic_Bezier_curve.h>
#include <CGAL/Intrinsic_triangulations/Geodesics/Flip_geodesic_path.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <gtest/gtest.h>

#include "support/generated_meshes.h"
#include "support/plane_Bezier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace fs = std::filesystem;
using Kernel = CGAL::Epick;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = Mesh::Vertex_index;
using Traits = IT::Filtered_intrinsic_traits;
using Tri = IT::Intrinsic_triangulation<Traits, IT::Integer_coordinates<Traits>>;
using Location = IT::Input_location<double>;

Mesh flat_grid(int n, double w, unsigned seed) { return intrinsic_test::jittered_flat_grid<Mesh>(n, w, seed, 0.3); }
Mesh prism(double r, double hgt, int around, int rings) {
  return intrinsic_test::open_cylinder<Mesh>(r, hgt, around, rings);
}

double distance3(const Point& p, const Point& q) { return std::sqrt(CGAL::squared_distance(p, q)); }

// The 3D points of a traced path (input vertex i is the mesh's vertex i).
std::vector<Point> points_of(const Mesh& m, const Tri& t, const std::vector<Location>& polyline) {
  std::vector<Point> out;
  for (const Location& p : polyline)
    out.push_back(IT::point_on_input(t.correspondence().input(), p, [&](std::size_t i) {
      return m.point(vertex_descriptor(static_cast<Mesh::size_type>(i)));
    }));
  return out;
}

double polyline_length(const std::vector<Point>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += distance3(p[i - 1], p[i]);
  return s;
}

// The input faces a location lies in (its closure).
std::set<IT::size_type> faces_holding(const IT::Delta_complex& in, const Location& p) {
  std::set<IT::size_type> f;
  if (p.is_face()) f.insert(p.face.idx());
  else if (p.is_edge()) {
    for (const IT::Halfedge_index h : {p.halfedge, IT::Delta_complex::opposite(p.halfedge)})
      if (!in.is_border(h)) f.insert(in.face(h).idx());
  } else {
    for (const IT::Halfedge_index h : in.halfedges_around_target(p.vertex))
      if (!in.is_border(h)) f.insert(in.face(h).idx());
  }
  return f;
}

// Every segment of the polyline in one input face, each edge point inside its edge.
::testing::AssertionResult lies_on_input(const Tri& t, const std::vector<Location>& polyline) {
  const IT::Delta_complex& in = t.correspondence().input();
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    if (polyline[i].is_edge() && !(polyline[i].t >= 0 && polyline[i].t <= 1))
      return ::testing::AssertionFailure() << "point " << i << " is off its input edge (t = " << polyline[i].t << ")";
    if (i == 0) continue;
    const auto a = faces_holding(in, polyline[i - 1]), b = faces_holding(in, polyline[i]);
    if (std::none_of(a.begin(), a.end(), [&](IT::size_type f) { return b.count(f) > 0; }))
      return ::testing::AssertionFailure() << "segment " << i << " of the polyline is in no input face";
  }
  return ::testing::AssertionSuccess();
}

TEST(FlipGeodesicPathFlat, PathsOnAFlatConvexDomainAreTheStraightSegments) {
  const Mesh m = flat_grid(12, 1.0, 7);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, m.number_of_vertices() - 1);
  for (int k = 0; k < 20; ++k) {
    const std::size_t a = pick(rng), b = pick(rng);
    if (a == b) continue;
    Tri t(m);
    const auto r = IT::flip_geodesic_path(t, IT::Vertex_index(IT::size_type(a)), IT::Vertex_index(IT::size_type(b)));
    const Point pa = m.point(vertex_descriptor(Mesh::size_type(a))), pb = m.point(vertex_descriptor(Mesh::size_type(b)));
    const double straight = distance3(pa, pb);
    EXPECT_TRUE(r.converged) << a << " -> " << b;
    EXPECT_NEAR(r.length, straight, 1e-9 * straight) << a << " -> " << b;
    EXPECT_GE(r.initial_length, r.length);
    // The polyline runs along the segment.
    const auto polyline = IT::trace_path_on_input(t, r.halfedges);
    EXPECT_TRUE(lies_on_input(t, polyline));
    for (const Point& p : points_of(m, t, polyline))
      EXPECT_LT(std::sqrt(CGAL::squared_distance(p, Kernel::Segment_3(pa, pb))), 1e-9) << a << " -> " << b;
  }
}

TEST(FlipGeodesicPathFlat, EveryStartGivesTheStraightSegmentAndTheShortestStartIsKept) {
  const Mesh m = flat_grid(9, 1.0, 13);
  const IT::Vertex_index a(0), b(IT::size_type(m.number_of_vertices() - 5));
  const double straight = distance3(m.point(vertex_descriptor(0)), m.point(vertex_descriptor(Mesh::size_type(b.idx()))));
  for (const unsigned k : {0u, 1u, 2u, 5u})
    for (const unsigned starts : {1u, 3u}) {
      Tri t(m);
      const auto r = IT::flip_geodesic_path(t, a, b, IT::parameters::steiner_points_per_edge(k).start_paths(starts));
      EXPECT_TRUE(r.converged) << k << " " << starts;
      EXPECT_NEAR(r.length, straight, 1e-9 * straight) << k << " " << starts;
      EXPECT_TRUE(t.is_valid());
      // The halfedges are those of t (the kept copy): they chain from a to b and trace on the input.
      ASSERT_FALSE(r.halfedges.empty());
      EXPECT_EQ(t.source(r.halfedges.front()), a);
      EXPECT_EQ(t.target(r.halfedges.back()), b);
      for (std::size_t i = 0; i + 1 < r.halfedges.size(); ++i)
        EXPECT_EQ(t.target(r.halfedges[i]), t.source(r.halfedges[i + 1]));
      EXPECT_TRUE(lies_on_input(t, IT::trace_path_on_input(t, r.halfedges)));
    }
  // A start is the shortest edge path inside its corridor: never shorter than the edge graph's shortest path.
  Tri t(m);
  const double dijkstra = [&] {
    double s = 0;
    for (const auto h : IT::shortest_edge_path(t, a, b)) s += t.length(h);
    return s;
  }();
  const auto r = IT::flip_geodesic_path(t, a, b, IT::parameters::steiner_points_per_edge(3).start_paths(1));
  EXPECT_GE(r.initial_length, dijkstra * (1 - 1e-12));
}

TEST(FlipGeodesicPathFlipped, RandomlyFlippedTriangulationsWithBoundaryGiveGeodesicsFromEveryStart) {
  // A prism of 7 vertices around with boundary, its triangulation flipped at random (long thin faces
  // crossing each other's fans): the Steiner graphs and their corridors on a non-Delaunay mesh.
  const Mesh m = prism(1.0, 0.7, 7, 2);
  Tri flipped(m);
  std::mt19937 rng(23);
  std::size_t flips = 0;
  for (int i = 0; i < 400; ++i) {
    const IT::Edge_index e(IT::size_type(rng() % flipped.number_of_edges()));
    try {
      if (flipped.can_flip(e) && flipped.flip(e) == IT::Flip_status::flipped) ++flips;
    } catch (const IT::Invalid_geometry&) {
      // A face too thin for double lengths: the flip changed nothing.
    }
  }
  ASSERT_GT(flips, 100u);
  ASSERT_TRUE(flipped.is_valid());
  for (std::size_t a = 0; a < m.number_of_vertices(); ++a)
    for (std::size_t b = 0; b < m.number_of_vertices(); ++b) {
      if (a == b) continue;
      const double chord = distance3(m.point(vertex_descriptor(Mesh::size_type(a))), m.point(vertex_descriptor(Mesh::size_type(b))));
      for (const unsigned k : {0u, 2u}) {
        Tri t = flipped;
        const auto r = IT::flip_geodesic_path(t, IT::Vertex_index{IT::size_type(a)}, IT::Vertex_index{IT::size_type(b)},
                                              IT::parameters::steiner_points_per_edge(k));
        EXPECT_TRUE(t.is_valid()) << a << " -> " << b;
        EXPECT_TRUE(r.converged) << a << " -> " << b;
        // On the surface, never shorter than the straight line between the ends in space.
        EXPECT_GE(r.length, chord * (1 - 1e-9)) << a << " -> " << b;
        EXPECT_LE(r.length, r.initial_length) << a << " -> " << b;
        EXPECT_TRUE(lies_on_input(t, IT::trace_path_on_input(t, r.halfedges))) << a << " -> " << b;
      }
    }
}

TEST(FlipGeodesicPathFlat, TheFreeFunctionGivesThePolylineOnTheMesh) {
  const Mesh m = flat_grid(6, 2.0, 11);
  std::vector<Point> points;
  const vertex_descriptor a(0), b(static_cast<Mesh::size_type>(m.number_of_vertices() - 1));
  const auto r = IT::geodesic_path(m, a, b, std::back_inserter(points));
  ASSERT_GE(points.size(), 2u);
  EXPECT_EQ(points.front(), m.point(a));
  EXPECT_EQ(points.back(), m.point(b));
  EXPECT_NEAR(r.length, distance3(m.point(a), m.point(b)), 1e-12);
  EXPECT_NEAR(polyline_length(points), r.length, 1e-9 * r.length);
}

TEST(FlipGeodesicPathErrors, BadEndpointsAreTypedErrors) {
  Mesh m = flat_grid(2, 1.0, 1);
  // A second component: one triangle, unreachable from the grid.
  const auto p = m.add_vertex(Point(5, 5, 0)), q = m.add_vertex(Point(6, 5, 0)), s = m.add_vertex(Point(5, 6, 0));
  m.add_face(p, q, s);
  Tri t(m);
  using V = IT::Vertex_index;
  EXPECT_THROW(IT::flip_geodesic_path(t, V(0), V(0)), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_path(t, V(0), V(1000)), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_path(t, V(0), V(IT::size_type(p.idx()))), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_path(t, std::vector<IT::Halfedge_index>{}), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_loop(t, std::vector<IT::Halfedge_index>{IT::Halfedge_index(0)}), IT::Invalid_argument);
}

TEST(FlipGeodesicPathConstraints, ThePathSurvivesLaterDelaunayFlips) {
  const Mesh m = flat_grid(10, 1.0, 5);
  Tri t(m);
  const auto r = IT::flip_geodesic_path(t, IT::Vertex_index(0), IT::Vertex_index(IT::size_type(m.number_of_vertices() - 1)));
  std::vector<std::pair<IT::Vertex_index, IT::Vertex_index>> ends;
  for (const auto h : r.halfedges) {
    EXPECT_TRUE(t.is_constrained(t.edge(h)));
    ends.emplace_back(t.source(h), t.target(h));
  }
  t.flip_to_Delaunay();
  for (std::size_t i = 0; i < r.halfedges.size(); ++i) {
    EXPECT_EQ(t.source(r.halfedges[i]), ends[i].first);
    EXPECT_EQ(t.target(r.halfedges[i]), ends[i].second);
  }
  // Without the constraint the path's edges are released.
  Tri u(m);
  const auto s = IT::flip_geodesic_path(u, IT::Vertex_index(0), IT::Vertex_index(IT::size_type(m.number_of_vertices() - 1)),
                                        IT::parameters::constrain_path(false));
  for (const auto h : s.halfedges) EXPECT_FALSE(u.is_constrained(u.edge(h)));
}

TEST(FlipGeodesicPathExact, TheExactKernelFindsTheSameLength) {
  const Mesh m = prism(1.0, 2.0, 8, 5);
  using ETraits = IT::Exact_intrinsic_traits<>;
  IT::Intrinsic_triangulation<ETraits> e(m);
  Tri t(m);
  const IT::Vertex_index a(1), b(IT::size_type(m.number_of_vertices() - 3));
  const auto re = IT::flip_geodesic_path(e, a, b);
  const auto rf = IT::flip_geodesic_path(t, a, b);
  EXPECT_TRUE(re.converged);
  EXPECT_TRUE(rf.converged);
  EXPECT_NEAR(CGAL::to_double(re.length), rf.length, 1e-9 * rf.length);
  EXPECT_GE(re.smallest_wedge_angle, std::numbers::pi - 1e-9);
}

TEST(FlipGeodesicLoop, AZigzagAroundAPrismBecomesItsPerimeter) {
  const int around = 10;
  const Mesh m = prism(1.0, 1.0, around, 3);
  Tri t(m);
  // Alternate between ring 0 and ring 1: a closed edge path winding once around.
  std::vector<IT::Halfedge_index> loop;
  const auto edge_between = [&](IT::size_type a, IT::size_type b) {
    for (const auto h : t.halfedges_around_target(IT::Vertex_index(b)))
      if (t.source(h) == IT::Vertex_index(a)) return h;
    ADD_FAILURE() << "no edge " << a << " - " << b;
    return IT::Halfedge_index();
  };
  // Ring 0 is vertices 0..around-1, ring 1 the next ones; each square's diagonal joins (i, 0) to (i+1, 1).
  for (int i = 0; i < around; ++i) {
    const IT::size_type up = IT::size_type(around + (i + 1) % around);
    loop.push_back(edge_between(IT::size_type(i), up));
    loop.push_back(edge_between(up, IT::size_type((i + 1) % around)));
  }
  const double perimeter = around * 2 * std::sin(std::numbers::pi / around);
  const auto r = IT::flip_geodesic_loop(t, loop);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.initial_length, perimeter * 1.05);
  EXPECT_NEAR(r.length, perimeter, 1e-9 * perimeter);
  EXPECT_GE(r.smallest_wedge_angle, std::numbers::pi - 1e-9);
  const auto polyline = IT::trace_path_on_input(t, r.halfedges);
  EXPECT_TRUE(lies_on_input(t, polyline));
  EXPECT_NEAR(polyline_length(points_of(m, t, polyline)), r.length, 1e-9 * r.length);
}

// ---------------------------------------------------------------------------
// Networks of paths, and Bezier curves.

// The vertex of a 2D point of the flat grid's mesh nearest to (x, y).
IT::Vertex_index nearest_vertex(const Mesh& m, double x, double y) {
  std::size_t best = 0;
  double d = 1e300;
  for (const vertex_descriptor v : m.vertices()) {
    const double e = CGAL::squared_distance(m.point(v), Point(x, y, 0));
    if (e < d) {
      d = e;
      best = v.idx();
    }
  }
  return IT::Vertex_index(IT::size_type(best));
}

Point point_of_vertex(const Mesh& m, const Tri& t, IT::Vertex_index v) {
  return points_of(m, t, {t.correspondence().vertex_location(v)}).front();
}

TEST(FlipGeodesicNetworkFlat, PathsThatOnlyShareEndsAreTheStraightSegments) {
  const Mesh m = flat_grid(12, 1.0, 11);
  Tri t(m);
  const IT::Vertex_index centre = nearest_vertex(m, 0.5, 0.5);
  std::vector<std::pair<IT::Vertex_index, IT::Vertex_index>> ends;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {1, 0.3}, {0.8, 1}, {0, 0.7}})
    ends.emplace_back(centre, nearest_vertex(m, x, y));
  ends.emplace_back(nearest_vertex(m, 0.1, 0.9), nearest_vertex(m, 0.3, 1.0));  // apart from the star
  const auto n = IT::flip_geodesic_network(t, ends);
  ASSERT_EQ(n.paths.size(), ends.size());
  EXPECT_TRUE(n.converged);
  std::size_t flips = 0;
  for (std::size_t p = 0; p < ends.size(); ++p) {
    const auto& r = n.paths[p];
    ASSERT_FALSE(r.halfedges.empty());
    EXPECT_EQ(t.source(r.halfedges.front()), ends[p].first);
    EXPECT_EQ(t.target(r.halfedges.back()), ends[p].second);
    const double straight = distance3(m.point(vertex_descriptor(ends[p].first.idx())),
                                      m.point(vertex_descriptor(ends[p].second.idx())));
    EXPECT_NEAR(r.length, straight, 1e-9 * straight) << "path " << p;
    for (const auto h : r.halfedges) EXPECT_TRUE(t.is_constrained(t.edge(h)));
    flips += r.flips;
  }
  EXPECT_EQ(flips, n.flips);
}

TEST(FlipGeodesicNetworkFlat, CrossingPathsAreNotFlippedAcrossEachOther) {
  // The two diagonals of the square cross at its centre, which is no vertex
  // (the interior vertices are jittered): edge paths meet only at vertices,
  // and neither may be flipped across the other, so one stays bent there.
  const Mesh m = flat_grid(12, 1.0, 13);
  ASSERT_GT(CGAL::squared_distance(m.point(vertex_descriptor(nearest_vertex(m, 0.5, 0.5).idx())), Point(0.5, 0.5, 0)),
            1e-6);
  Tri t(m);
  const std::vector<std::pair<IT::Vertex_index, IT::Vertex_index>> ends{
      {nearest_vertex(m, 0, 0), nearest_vertex(m, 1, 1)}, {nearest_vertex(m, 1, 0), nearest_vertex(m, 0, 1)}};
  const auto n = IT::flip_geodesic_network(t, ends);
  EXPECT_FALSE(n.converged);
  const double diagonal = std::sqrt(2.0);
  std::set<IT::Vertex_index> first;
  for (const auto h : n.paths[0].halfedges) first.insert(t.target(h));
  bool meet = false;
  for (const auto h : n.paths[1].halfedges) meet = meet || first.count(t.target(h)) > 0;
  EXPECT_TRUE(meet) << "the two paths must still cross at a common vertex";
  int bent = 0;
  for (const auto& r : n.paths) {
    EXPECT_GE(r.length, diagonal * (1 - 1e-12));
    if (r.length > diagonal * (1 + 1e-9)) ++bent;
  }
  EXPECT_GE(bent, 1);
  // Alone, each is the straight diagonal.
  for (const auto& [a, b] : ends) {
    Tri u(m);
    EXPECT_NEAR(IT::flip_geodesic_path(u, a, b).length, diagonal, 1e-9);
  }
}

TEST(FlipGeodesicNetworkErrors, BadPathsAreTypedErrors) {
  const Mesh m = flat_grid(3, 1.0, 2);
  Tri t(m);
  using H = IT::Halfedge_index;
  using V = IT::Vertex_index;
  EXPECT_THROW(IT::flip_geodesic_network(t, std::vector<std::vector<H>>{{}}), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_network(t, std::vector<std::vector<H>>{{H(100000)}}), IT::Invalid_argument);
  const H h = t.halfedge(V(0));
  EXPECT_THROW(IT::flip_geodesic_network(t, std::vector<std::vector<H>>{{h, h}}), IT::Invalid_argument);
  using Pairs = std::vector<std::pair<V, V>>;
  EXPECT_THROW(IT::flip_geodesic_network(t, Pairs{{V(1), V(1)}}), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_network(t, Pairs{{V(1), V(100000)}}), IT::Invalid_argument);
  EXPECT_NO_THROW(IT::flip_geodesic_network(t, Pairs{}));
}

// Checks the curve against the plane's subdivided polygon, given each vertex's
// 2D coordinates on a developable surface (`unroll`).
template <class Unroll>
void expect_plane_Bezier(const Mesh& m, const Tri& t, const IT::Geodesic_Bezier_curve<double>& c,
                         const std::vector<IT::Vertex_index>& control, unsigned rounds, const Unroll& unroll) {
  std::vector<std::array<double, 2>> plane_control;
  for (const IT::Vertex_index v : control) plane_control.push_back(unroll(point_of_vertex(m, t, v)));
  const auto expected = intrinsic_test::plane_Bezier_polygon(plane_control, rounds);
  ASSERT_EQ(c.polygon.size(), expected.size());
  double polygon_length = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto q = unroll(point_of_vertex(m, t, c.polygon[i]));
    EXPECT_NEAR(q[0], expected[i][0], 1e-6) << "polygon vertex " << i;
    EXPECT_NEAR(q[1], expected[i][1], 1e-6) << "polygon vertex " << i;
    if (i > 0) {
      const auto p = unroll(point_of_vertex(m, t, c.polygon[i - 1]));
      polygon_length += std::hypot(q[0] - p[0], q[1] - p[1]);
    }
  }
  EXPECT_TRUE(c.converged);
  EXPECT_NEAR(c.length, polygon_length, 1e-9 * polygon_length);
  // The curve is one edge path through the polygon, and its trace lies on the input with its length.
  ASSERT_FALSE(c.halfedges.empty());
  EXPECT_EQ(t.source(c.halfedges.front()), control.front());
  EXPECT_EQ(t.target(c.halfedges.back()), control.back());
  for (std::size_t i = 0; i + 1 < c.halfedges.size(); ++i) EXPECT_EQ(t.target(c.halfedges[i]), t.source(c.halfedges[i + 1]));
  const auto polyline = IT::trace_path_on_input(t, c.halfedges);
  EXPECT_TRUE(lies_on_input(t, polyline));
  EXPECT_NEAR(polyline_length(points_of(m, t, polyline)), c.length, 1e-9 * c.length);
}

TEST(FlipGeodesicBezierFlat, TheCurveIsThePlaneControlPolygonSubdividedAsOften) {
  const Mesh m = flat_grid(16, 1.0, 17);
  for (const unsigned rounds : {0u, 1u, 3u}) {
    Tri t(m);
    const std::vector<IT::Vertex_index> control{nearest_vertex(m, 0.1, 0.1), nearest_vertex(m, 0.2, 0.9),
                                                nearest_vertex(m, 0.8, 0.1), nearest_vertex(m, 0.9, 0.8)};
    const auto c = IT::flip_geodesic_Bezier_curve(t, control, IT::parameters::subdivision_rounds(rounds));
    EXPECT_EQ(c.polygon.size(), 3 * (std::size_t(1) << rounds) + 1);
    expect_plane_Bezier(m, t, c, control, rounds, [](const Point& p) { return std::array<double, 2>{p.x(), p.y()}; });
  }
}

TEST(FlipGeodesicBezierCylinder, OnADevelopablePrismTheCurveIsTheUnrolledPlaneOne) {
  // A prism is flat away from its rims: unrolled along its sides it is a strip
  // of the plane, where the curve must be the plane's.
  const int around = 24;
  const double r = 1.0, side = 2 * r * std::sin(std::numbers::pi / around);
  const Mesh m = prism(r, 2.0, around, 9);
  const auto corner = [&](int i) {
    const double a = 2 * std::numbers::pi * i / around;
    return Point(r * std::cos(a), r * std::sin(a), 0);
  };
  const auto unroll = [&](const Point& p) {
    double a = std::atan2(p.y(), p.x());
    if (a < 0) a += 2 * std::numbers::pi;
    const int i = std::min(around - 1, int(std::floor(a / (2 * std::numbers::pi / around) + 1e-12)));
    const Point c = corner(i);
    return std::array<double, 2>{i * side + std::hypot(p.x() - c.x(), p.y() - c.y()), p.z()};
  };
  // Control points on a quarter of the way round, away from the rims (vertex j * around + i is at ring j, side i).
  const auto v = [&](int i, int j) { return IT::Vertex_index(IT::size_type(j * around + i)); };
  Tri t(m);
  const std::vector<IT::Vertex_index> control{v(1, 1), v(3, 7), v(5, 2)};
  const auto c = IT::flip_geodesic_Bezier_curve(t, control, IT::parameters::subdivision_rounds(3));
  EXPECT_GT(c.inserted_vertices, 0u);
  expect_plane_Bezier(m, t, c, control, 3, unroll);
}

TEST(FlipGeodesicBezierErrors, BadControlPointsAreTypedErrors) {
  const Mesh m = flat_grid(3, 1.0, 2);
  Tri t(m);
  using V = IT::Vertex_index;
  EXPECT_THROW(IT::flip_geodesic_Bezier_curve(t, {V(1)}), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_Bezier_curve(t, {V(1), V(100000)}), IT::Invalid_argument);
  EXPECT_THROW(IT::flip_geodesic_Bezier_curve(t, {V(1), V(2)}, IT::parameters::subdivision_rounds(13)),
               IT::Invalid_argument);
  // Equal control points make a curve of no length.
  const auto c = IT::flip_geodesic_Bezier_curve(t, {V(5), V(5)});
  EXPECT_TRUE(c.halfedges.empty());
  EXPECT_EQ(c.polygon, std::vector<V>{V(5)});
}

// ---------------------------------------------------------------------------
// Corpus meshes against CGAL's exact polyhedral geodesics.

TEST(FlipGeodesicPathCorpusSlow, LengthsMatchExactGeodesicDistances) {
  const fs::path dir = INTRINSIC_CGAL_MESHES_DIR;
  using SP_traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
  std::size_t pairs = 0, equal = 0, equal_from_edge_paths = 0, ran = 0;
  double worst = 0;
  for (const char* name : {"elephant", "cow"}) {
    const fs::path path = dir / (std::string(name) + ".off");
    if (!fs::exists(path)) continue;
    ++ran;
    Mesh m;
    IT::IO::read_surface_mesh(path.string(), m);
    const Tri input(m);
    std::mt19937 rng(17);
    std::uniform_int_distribution<std::size_t> pick(0, m.number_of_vertices() - 1);
    for (int s = 0; s < 3; ++s) {
      const std::size_t a = pick(rng);
      CGAL::Surface_mesh_shortest_path<SP_traits> sp(m);
      sp.add_source_point(vertex_descriptor(Mesh::size_type(a)));
      sp.build_sequence_tree();
      for (int k = 0; k < 10; ++k) {
        const std::size_t b = pick(rng);
        if (a == b) continue;
        const double exact = sp.shortest_distance_to_source_points(vertex_descriptor(Mesh::size_type(b))).first;
        // From the input's own edges: FlipOut keeps its start's side of every saddle vertex.
        const IT::Vertex_index va{IT::size_type(a)}, vb{IT::size_type(b)};
        Tri t = input;
        const auto r = IT::flip_geodesic_path(t, va, vb);
        // The paper's start (the shortest edge path) is one of the defaults' three starts.
        Tri u = input;
        const auto plain = IT::flip_geodesic_path(u, va, vb, IT::parameters::steiner_points_per_edge(0));
        EXPECT_LE(r.length, plain.length * (1 + 1e-12)) << name << " " << a << " -> " << b;
        EXPECT_GE(plain.length, exact * (1 - 1e-9)) << name << " " << a << " -> " << b;
        equal_from_edge_paths += std::abs(plain.length - exact) <= 1e-6 * exact;
        EXPECT_TRUE(r.converged) << name << " " << a << " -> " << b;
        EXPECT_GE(r.smallest_wedge_angle, std::numbers::pi - 1e-9) << name << " " << a << " -> " << b;
        EXPECT_GE(r.length, exact * (1 - 1e-9)) << name << " " << a << " -> " << b;
        const auto polyline = IT::trace_path_on_input(t, r.halfedges);
        EXPECT_TRUE(lies_on_input(t, polyline)) << name << " " << a << " -> " << b;
        EXPECT_NEAR(polyline_length(points_of(m, t, polyline)), r.length, 1e-9 * r.length) << name;
        EXPECT_LE(r.length, r.initial_length) << name;
        worst = std::max(worst, r.length / exact - 1);
        ++pairs;
        equal += std::abs(r.length - exact) <= 1e-6 * exact;
      }
    }
  }
  if (ran == 0) GTEST_SKIP() << "CGAL data meshes not found in " << INTRINSIC_CGAL_MESHES_DIR;
  std::cout << "FlipOut equals the exact geodesic distance within 1e-6 on " << equal << " of " << pairs
            << " pairs (" << equal_from_edge_paths << " from the shortest edge path alone); the largest relative excess is "
            << worst << "\n";
  // FlipOut finds the shortest path on the same side of every saddle vertex as its start: on these
  // coarse, bumpy meshes the shortest edge path is on the wrong side of one in about a quarter of the
  // pairs (a geodesic, slightly longer than the shortest); the Steiner corridors are right far more often.
  EXPECT_GE(double(equal), 0.8 * double(pairs));
  EXPECT_GT(equal, equal_from_edge_paths);
  EXPECT_LT(worst, 0.01);
}

TEST(FlipGeodesicPathCorpusSlow, FlatCADRegionsWithCornersWithinRoundingOfPiDoNotStopIt) {
  // fandisk's flat faces hold nearly collinear vertices: some flips inside a wedge would make a face
  // thinner than double lengths represent; the path goes on without them.
  const fs::path path = fs::path(INTRINSIC_CGAL_MESHES_DIR) / "fandisk.off";
  if (!fs::exists(path)) GTEST_SKIP() << "CGAL data meshes not found in " << INTRINSIC_CGAL_MESHES_DIR;
  Mesh m;
  IT::IO::read_surface_mesh(path.string(), m);
  const Tri input(m);
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::size_t> pick(1, m.number_of_vertices() - 1);
  for (int k = 0; k < 100; ++k) {
    const std::size_t b = pick(rng);
    Tri t = input;
    const auto r = IT::flip_geodesic_path(t, IT::Vertex_index(0), IT::Vertex_index(IT::size_type(b)));
    EXPECT_LE(r.length, r.initial_length) << b;
    EXPECT_FALSE(r.limit_reached) << b;
    EXPECT_GE(r.smallest_wedge_angle, std::numbers::pi - 1e-9) << b;
    EXPECT_TRUE(t.is_valid()) << b;
  }
}

} // namespace
