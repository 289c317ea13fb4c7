// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Specification tests of the FaceGraph adapter
// (graph_traits_Intrinsic_triangulation.h) and of the genericity of the
// construction: any CGAL FaceGraph (Surface_mesh, Polyhedron_3,
// Face_filtered_graph, Triangulation_2 with Projection_traits_xy_3), any
// kernel (Simple_cartesian<double>, Epick, Epeck), named parameters, and the
// exact traits.
//
// Oracles: CGAL's own validity checks (is_valid_polygon_mesh,
// is_triangle_mesh), brute-force incidence enumeration, Euclidean distances
// from the vertex coordinates, CGAL::Delaunay_triangulation_2 of isometric
// plane coordinates, and exact comparisons (CORE::Expr ==).

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/graph_traits_Intrinsic_triangulation.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Triangulation_2.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/property_map.hpp>

#include <gtest/gtest.h>

#include "support/index_names.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using namespace intrinsic_test::index_names;
using Tri = IT::Intrinsic_triangulation<>;
using Exact_tri = IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>>;
using SC = CGAL::Simple_cartesian<double>;
using Epick = CGAL::Epick;
using Epeck = CGAL::Epeck;
constexpr double pi = std::numbers::pi;

// ---------------------------------------------------------------------------
// Input meshes, built generically through the BGL (Euler::add_face)
// ---------------------------------------------------------------------------

struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> faces;
  double distance(int i, int j) const {
    const double dx = points[i][0] - points[j][0], dy = points[i][1] - points[j][1], dz = points[i][2] - points[j][2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
};

// A grid on [0, n*h]^2, z = height(x, y), diagonals chosen by (i, j).
template <class Height>
Soup grid_soup(int n, double h, const Height& height, bool alternate) {
  Soup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.points.push_back({i * h, j * h, height(i * h, j * h)});
  const auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!alternate || (i + 2 * j) % 3 != 0) {
        s.faces.push_back({a, b, c});
        s.faces.push_back({a, c, d});
      } else {
        s.faces.push_back({a, b, d});
        s.faces.push_back({b, c, d});
      }
    }
  return s;
}

Soup bumpy_soup(int n) {
  return grid_soup(n, 0.25, [](double x, double y) { return 0.3 * std::sin(2 * x) * std::cos(1.5 * y) + 0.1 * x; }, true);
}

Soup flat_grid_soup(int n) { return grid_soup(n, 1.0, [](double, double) { return 0.0; }, false); }

Soup irregular_octahedron_soup() {
  Soup s;
  s.points = {{1.1, 0.05, 0}, {0, 0.9, 0.1}, {-1.2, 0, -0.05}, {0.1, -1, 0}, {0, 0.1, 1.3}, {0.05, 0, -0.8}};
  s.faces = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {1, 0, 5}, {2, 1, 5}, {3, 2, 5}, {0, 3, 5}};
  return s;
}

template <class Mesh>
Mesh make_mesh(const Soup& s) {
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using Point = typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  Mesh m;
  auto vpm = get(CGAL::vertex_point, m);
  std::vector<vertex_descriptor> vs;
  for (const auto& p : s.points) {
    const vertex_descriptor v = add_vertex(m);
    put(vpm, v, Point(p[0], p[1], p[2]));
    vs.push_back(v);
  }
  for (const auto& f : s.faces) {
    const std::array<vertex_descriptor, 3> fv{vs[f[0]], vs[f[1]], vs[f[2]]};
    const auto fd = CGAL::Euler::add_face(fv, m);
    EXPECT_NE(fd, boost::graph_traits<Mesh>::null_face());
  }
  return m;
}

template <class T>
std::pair<long, long> sorted_endpoints(const T& t, Edge_index e) {
  const long a = long(t.source(t.halfedge(e)).idx()), b = long(t.target(t.halfedge(e)).idx());
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

// Edge lengths by vertex pair (the input is simplicial: one edge per pair).
template <class T>
std::map<std::pair<long, long>, double> lengths_by_pair(const T& t) {
  std::map<std::pair<long, long>, double> m;
  for (const Edge_index e : t.edges()) {
    const bool inserted = m.emplace(sorted_endpoints(t, e), T::Traits_type::to_double(t.length(e))).second;
    EXPECT_TRUE(inserted) << "multiple edge";
  }
  return m;
}

template <class T>
Edge_index find_edge(const T& t, long i, long j) {
  for (const Edge_index e : t.edges())
    if (sorted_endpoints(t, e) == (i < j ? std::pair{i, j} : std::pair{j, i})) return e;
  return Edge_index();
}

double relative_difference(double a, double b) { return std::abs(a - b) / (std::max)({std::abs(a), std::abs(b), 1e-300}); }

template <class T>
void scramble(T& t, std::mt19937& rng, int flips) {
  int done = 0;
  for (int k = 0; k < 50 * flips && done < flips; ++k)
    if (t.flip(Edge_index(size_type(rng() % t.complex().edge_capacity()))) == Flip_status::flipped) ++done;
}

// ===========================================================================
// FaceGraph adapter
// ===========================================================================

TEST(FaceGraphAdapter, IsAValidTriangleMeshForCGALBeforeAndAfterLocalOperations) {
  Tri t(make_mesh<CGAL::Surface_mesh<Epick::Point_3>>(bumpy_soup(6)));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(t));
  EXPECT_TRUE(CGAL::is_triangle_mesh(t));
  EXPECT_FALSE(CGAL::is_closed(t));
  EXPECT_GT(t.flip_to_Delaunay(), 0u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(t));
  std::mt19937 rng(2);
  for (int k = 0; k < 10; ++k) t.insert_in_face(Face_index(size_type(rng() % t.complex().face_capacity())), {1.0, 1.0, 1.0});
  t.split_edge(t.halfedge(find_edge(t, 0, 1)), 0.5);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(t));
  EXPECT_TRUE(CGAL::is_triangle_mesh(t));
  EXPECT_TRUE(t.remove_vertex(Vertex_index(t.number_of_input_vertices() + 3)));  // garbage left behind
  EXPECT_TRUE(t.complex().has_garbage());
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(t));
  const Tri closed(make_mesh<CGAL::Surface_mesh<Epick::Point_3>>(irregular_octahedron_soup()));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(closed));
  EXPECT_TRUE(CGAL::is_closed(closed));
  EXPECT_EQ(num_vertices(closed), 6u);
  EXPECT_EQ(num_edges(closed), 12u);
  EXPECT_EQ(num_halfedges(closed), 24u);
  EXPECT_EQ(num_faces(closed), 8u);
}

TEST(FaceGraphAdapter, CirculatorsVisitExactlyTheIncidentHalfedges) {
  Tri t(make_mesh<CGAL::Surface_mesh<Epick::Point_3>>(bumpy_soup(5)));
  t.flip_to_Delaunay();
  for (const Vertex_index v : vertices(t)) {
    std::multiset<size_type> around, brute;
    for (const Halfedge_index h : CGAL::halfedges_around_target(v, t)) around.insert(h);
    for (const Halfedge_index h : halfedges(t))
      if (target(h, t) == v) brute.insert(h);
    EXPECT_EQ(around, brute);
    EXPECT_EQ(around.size(), degree(v, t));
    // out_edges leave v, in_edges enter it.
    std::size_t out = 0;
    for (const Edge_index e : out_edges(v, t)) {
      EXPECT_EQ(source(e, t), v);
      ++out;
    }
    for (const Edge_index e : in_edges(v, t)) EXPECT_EQ(target(e, t), v);
    EXPECT_EQ(out, out_degree(v, t));
  }
  for (const Face_index f : faces(t)) {
    std::multiset<size_type> around, brute;
    for (const Halfedge_index h : CGAL::halfedges_around_face(halfedge(f, t), t)) around.insert(h);
    for (const Halfedge_index h : halfedges(t))
      if (face(h, t) == f) brute.insert(h);
    EXPECT_EQ(around, brute);
    EXPECT_EQ(around.size(), 3u);
    std::set<size_type> corners;
    for (const Vertex_index v : CGAL::vertices_around_face(halfedge(f, t), t)) corners.insert(v);
    EXPECT_EQ(corners.size(), 3u);
  }
  // halfedge(u, v, g) finds the halfedge from u to v.
  for (const Halfedge_index h : halfedges(t)) {
    const auto [g, found] = halfedge(source(h, t), target(h, t), t);
    ASSERT_TRUE(found);
    EXPECT_EQ(source(g, t), source(h, t));
    EXPECT_EQ(target(g, t), target(h, t));
  }
}

TEST(FaceGraphAdapter, CirculatorsWorkOnADeltaComplexWithALoop) {
  // The cone made by folding one triangle: vertex 1 has degree one, vertex 0 carries a loop.
  const Tri t(2, std::vector<std::array<size_type, 3>>{{0, 0, 1}}, std::vector<std::array<size_type, 3>>{{0, 1, 1}},
              std::vector<double>{1.0, 2.0});
  std::size_t n0 = 0, n1 = 0;
  for (const Halfedge_index h : CGAL::halfedges_around_target(Vertex_index(0u), t)) {
    EXPECT_EQ(target(h, t), Vertex_index(0u));
    ++n0;
  }
  for (const Halfedge_index h : CGAL::halfedges_around_target(Vertex_index(1u), t)) {
    EXPECT_EQ(target(h, t), Vertex_index(1u));
    ++n1;
  }
  EXPECT_EQ(n0, 3u);
  EXPECT_EQ(n1, 1u);
  // CGAL's validity checks require target(h) != source(h): a loop is not a polygon mesh, but
  // navigation through the FaceGraph interface still works.
  EXPECT_FALSE(CGAL::is_valid_polygon_mesh(t));
}

TEST(FaceGraphAdapter, DijkstraOnEdgeLengthsBoundsTheEuclideanDistanceAndIsExactAlongGridLines) {
  const int n = 10;
  const Soup s = flat_grid_soup(n);  // every diagonal from (i,j) to (i+1,j+1)
  const Tri t(make_mesh<CGAL::Surface_mesh<Epick::Point_3>>(s));
  std::vector<double> dist(num_vertices(t));
  std::vector<Vertex_index> pred(num_vertices(t));
  const Vertex_index source(0u);  // the corner (0,0)
  boost::dijkstra_shortest_paths(
      t, source,
      boost::weight_map(IT::edge_length_map(t))
          .distance_map(boost::make_iterator_property_map(dist.begin(), get(boost::vertex_index, t)))
          .predecessor_map(boost::make_iterator_property_map(pred.begin(), get(boost::vertex_index, t))));
  int on_lines = 0;
  for (const Vertex_index v : vertices(t)) {
    const double euclid = s.distance(0, int(v));
    EXPECT_GE(dist[v], euclid * (1 - 1e-15));
    const double x = s.points[v][0], y = s.points[v][1];
    if (x == 0 || y == 0 || x == y) {  // the grid lines and the diagonal through the source
      EXPECT_NEAR(dist[v], euclid, 1e-13);
      ++on_lines;
    }
    // Elsewhere the path has one kink: exactly (max - min) + sqrt(2) min.
    EXPECT_NEAR(dist[v], std::abs(x - y) + std::sqrt(2.0) * (std::min)(x, y), 1e-12);
    // The predecessors form a shortest-path tree.
    if (v != source) {
      EXPECT_NEAR(dist[v], dist[pred[v]] + t.length(edge(pred[v], v, t).first), 1e-12);
    }
  }
  EXPECT_EQ(on_lines, 3 * n + 1);
}

TEST(FaceGraphAdapter, DijkstraDistancesOnAnIntrinsicDelaunayTriangulationStayAboveEuclidean) {
  Soup s = flat_grid_soup(8);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  for (auto& p : s.points)
    if (p[0] > 0 && p[0] < 8 && p[1] > 0 && p[1] < 8) {
      p[0] += u(rng);
      p[1] += u(rng);
    }
  Tri t(make_mesh<CGAL::Surface_mesh<Epick::Point_3>>(s));
  scramble(t, rng, 100);
  t.flip_to_Delaunay();
  std::vector<double> dist(num_vertices(t));
  boost::dijkstra_shortest_paths(t, Vertex_index(40u),
                                 boost::weight_map(IT::edge_length_map(t))
                                     .distance_map(boost::make_iterator_property_map(dist.begin(), get(boost::vertex_index, t))));
  for (const Vertex_index v : vertices(t)) {
    EXPECT_GE(dist[v], s.distance(40, int(v)) * (1 - 1e-12));  // lengths after random flips carry rounding
    EXPECT_LE(dist[v], 1.5 * s.distance(40, int(v)) + 1e-12);  // Delaunay triangulations are good spanners
  }
  for (const Edge_index e : edges(t)) EXPECT_EQ(get(IT::edge_length_map(t), e), t.length(e));
}

// ===========================================================================
// Genericity of the construction
// ===========================================================================

template <class Mesh>
std::map<std::pair<long, long>, double> lengths_of(const Soup& s) {
  const Mesh m = make_mesh<Mesh>(s);
  const Tri t(m);
  EXPECT_EQ(t.number_of_vertices(), s.points.size());
  EXPECT_EQ(t.number_of_faces(), s.faces.size());
  return lengths_by_pair(t);
}

TEST(Genericity, SurfaceMeshAndPolyhedronWithThreeKernelsGiveTheSameLengths) {
  for (const Soup& s : {bumpy_soup(5), irregular_octahedron_soup()}) {
    const auto ref = lengths_of<CGAL::Surface_mesh<SC::Point_3>>(s);
    const std::vector<std::map<std::pair<long, long>, double>> others = {
        lengths_of<CGAL::Surface_mesh<Epick::Point_3>>(s), lengths_of<CGAL::Surface_mesh<Epeck::Point_3>>(s),
        lengths_of<CGAL::Polyhedron_3<SC>>(s), lengths_of<CGAL::Polyhedron_3<Epick>>(s),
        lengths_of<CGAL::Polyhedron_3<Epeck>>(s)};
    for (const auto& o : others) {
      ASSERT_EQ(o.size(), ref.size());
      for (const auto& [pair, l] : ref) {
        ASSERT_TRUE(o.count(pair)) << pair.first << "-" << pair.second;
        EXPECT_LE(relative_difference(o.at(pair), l), 1e-15);
        EXPECT_LE(relative_difference(l, s.distance(int(pair.first), int(pair.second))), 1e-15);
      }
    }
  }
}

TEST(Genericity, DoubleLengthsFromPointsAreTheSquareRootsOfTheRoundedSquaredDistancesBitForBit) {
  // Both double models take every length as std::sqrt of (dx^2 + dy^2) + dz^2 rounded in double
  // (the square roots are taken in packs where the processor allows: the same IEEE roots),
  // whatever the point type; 7 x 7 cells make 161 edges, an odd count: the packs' tail is read too.
  const Soup s = bumpy_soup(7);
  const auto check = [&](const auto& t, const char* what) {
    for (const Edge_index e : t.edges()) {
      const Halfedge_index h = t.halfedge(e);
      const double expected = s.distance(int(t.source(h).idx()), int(t.target(h).idx()));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(double(t.length(e))), std::bit_cast<std::uint64_t>(expected))
          << what << " edge " << e.idx();
    }
  };
  const auto sm = make_mesh<CGAL::Surface_mesh<SC::Point_3>>(s);
  const auto ph = make_mesh<CGAL::Polyhedron_3<Epick>>(s);
  ASSERT_EQ(num_edges(sm), 161u);
  check(Tri(sm), "Surface_mesh, default traits");
  check(IT::Intrinsic_triangulation<IT::Double_intrinsic_traits>(sm), "Surface_mesh, double traits");
  check(Tri(ph), "Polyhedron_3, default traits");
}

TEST(Genericity, SurfaceMeshIndicesCarryOverToTheTriangulation) {
  // Vertex, face and halfedge h of a Surface_mesh without garbage are vertex, face and halfedge h
  // of its triangulation (halfedges 2e and 2e+1 of edge e in both).
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  const Mesh m = make_mesh<Mesh>(bumpy_soup(4));
  const Tri t(m);
  ASSERT_EQ(t.complex().halfedge_capacity(), m.number_of_halfedges());
  for (const auto h : halfedges(m)) {
    const Halfedge_index th(size_type(h.idx()));
    EXPECT_EQ(t.source(th).idx(), source(h, m).idx());
    EXPECT_EQ(t.target(th).idx(), target(h, m).idx());
    EXPECT_EQ(t.complex().is_border(th), is_border(h, m));
    if (!is_border(h, m)) {
      EXPECT_EQ(t.face(th).idx(), face(h, m).idx());
    }
    EXPECT_EQ(t.next(th).idx(), next(h, m).idx());
  }
  for (const auto f : faces(m)) EXPECT_EQ(t.halfedge(Face_index(size_type(f.idx()))).idx(), halfedge(f, m).idx());
}

TEST(Genericity, ExactTraitsReadEpeckAndDoublePointsToTheSameExactLengths) {
  const Soup s = irregular_octahedron_soup();
  const Exact_tri a(make_mesh<CGAL::Surface_mesh<Epeck::Point_3>>(s));
  const Exact_tri b(make_mesh<CGAL::Surface_mesh<SC::Point_3>>(s));
  const Exact_tri c(make_mesh<CGAL::Polyhedron_3<Epick>>(s));
  for (const Edge_index e : a.edges()) {
    const Edge_index eb = find_edge(b, sorted_endpoints(a, e).first, sorted_endpoints(a, e).second);
    const Edge_index ec = find_edge(c, sorted_endpoints(a, e).first, sorted_endpoints(a, e).second);
    ASSERT_TRUE(eb.is_valid() && ec.is_valid());
    EXPECT_TRUE(a.length(e) == b.length(eb));
    EXPECT_TRUE(a.length(e) == c.length(ec));
    // The exact length is the square root of the exact squared distance of the double coordinates.
    const auto [i, j] = sorted_endpoints(a, e);
    CORE::Expr d2(0);
    for (int k = 0; k < 3; ++k) {
      const CORE::Expr d = CORE::Expr(s.points[i][k]) - CORE::Expr(s.points[j][k]);
      d2 = d2 + d * d;
    }
    EXPECT_TRUE((a.length(e) * a.length(e)).expression() == d2);
  }
}

TEST(Genericity, FaceFilteredGraphSelectionBuildsOnlyTheSelectedFacesAndLeavesTheMeshUntouched) {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
  const Soup s = bumpy_soup(8);
  Mesh m = make_mesh<Mesh>(s);
  // Select the faces whose centroid lies in [0.5, 1.5] x [0.25, 1.75].
  std::vector<face_descriptor> selected;
  double area = 0;
  std::set<Mesh::Vertex_index> selected_vertices;
  std::set<std::pair<Mesh::Vertex_index, Mesh::Vertex_index>> selected_edges;
  for (const face_descriptor f : faces(m)) {
    std::vector<Epick::Point_3> p;
    std::vector<Mesh::Vertex_index> vs;
    for (const auto v : CGAL::vertices_around_face(halfedge(f, m), m)) {
      p.push_back(m.point(v));
      vs.push_back(v);
    }
    const Epick::Point_3 c = CGAL::centroid(p[0], p[1], p[2]);
    if (c.x() < 0.5 || c.x() > 1.5 || c.y() < 0.25 || c.y() > 1.75) continue;
    selected.push_back(f);
    area += std::sqrt(Epick::Triangle_3(p[0], p[1], p[2]).squared_area());
    for (int k = 0; k < 3; ++k) {
      selected_vertices.insert(vs[k]);
      selected_edges.insert(std::minmax(vs[k], vs[(k + 1) % 3]));
    }
  }
  ASSERT_GT(selected.size(), 20u);
  const CGAL::Face_filtered_graph<Mesh> ffg(m, selected);
  ASSERT_TRUE(ffg.is_selection_valid());
  const Tri t(ffg);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(t.number_of_faces(), selected.size());
  EXPECT_EQ(t.number_of_vertices(), selected_vertices.size());
  EXPECT_EQ(t.number_of_edges(), selected_edges.size());
  EXPECT_NEAR(t.total_area(), area, 1e-12);
  // Vertex i of the triangulation is the vertex of index i in the filtered graph's index map.
  std::vector<Epick::Point_3> point_of(t.number_of_vertices());
  const auto vim = get(CGAL::vertex_index, ffg);
  for (const auto v : vertices(ffg)) point_of.at(get(vim, v)) = m.point(v);
  for (const Edge_index e : t.edges()) {
    const auto [i, j] = sorted_endpoints(t, e);
    EXPECT_LE(relative_difference(t.length(e), std::sqrt(CGAL::squared_distance(point_of[i], point_of[j]))), 1e-15);
  }
  // The underlying mesh is unchanged.
  EXPECT_EQ(m.number_of_faces(), s.faces.size());
  EXPECT_EQ(m.number_of_vertices(), s.points.size());
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
}

// A Triangulation_2 of a tilted plane z = 0.5 x - 0.25 y + 1 (a flat terrain), vertex info = input index.
using Terrain_traits = CGAL::Projection_traits_xy_3<Epick>;
using Terrain_vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned, Terrain_traits>;
using Terrain_tds = CGAL::Triangulation_data_structure_2<Terrain_vb, CGAL::Triangulation_face_base_2<Terrain_traits>>;
using Terrain = CGAL::Triangulation_2<Terrain_traits, Terrain_tds>;

struct Info_index_map {  // the vertex index named parameter: the stored input index
  using key_type = Terrain::Vertex_handle;
  using value_type = std::size_t;
  using reference = std::size_t;
  using category = boost::readable_property_map_tag;
  friend std::size_t get(Info_index_map, key_type v) { return v->info(); }
};

TEST(Genericity, Triangulation2OfAFlatTerrainIsAFaceGraphWithoutItsInfiniteFaces) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Epick::Point_3> pts;
  Terrain tr;
  for (unsigned i = 0; i < 60; ++i) {
    const double x = u(rng), y = u(rng);
    pts.emplace_back(x, y, 0.5 * x - 0.25 * y + 1);
    tr.insert(pts.back())->info() = i;  // plain (non-Delaunay) insertion triangulation
  }
  ASSERT_EQ(tr.number_of_vertices(), 60u);
  // CGAL's graph traits of Triangulation_2 list finite faces only; the infinite ones are null faces.
  EXPECT_EQ(std::size_t(std::distance(faces(tr).begin(), faces(tr).end())), tr.number_of_faces());
  const std::size_t hull = tr.degree(tr.infinite_vertex());  // convex hull edges

  Tri t(tr, CGAL::parameters::vertex_index_map(Info_index_map()));
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(t.number_of_vertices(), 60u);
  EXPECT_EQ(t.number_of_faces(), tr.number_of_faces());
  std::size_t boundary = 0;
  for (const Edge_index e : t.edges()) boundary += t.is_boundary(e) ? 1 : 0;
  EXPECT_EQ(boundary, hull);
  EXPECT_EQ(long(t.number_of_vertices()) - long(t.number_of_edges()) + long(t.number_of_faces()), 1);
  // Lengths are the 3D distances of the stored points (vertex i = info i).
  for (const Edge_index e : t.edges()) {
    const auto [i, j] = sorted_endpoints(t, e);
    EXPECT_LE(relative_difference(t.length(e), std::sqrt(CGAL::squared_distance(pts[i], pts[j]))), 1e-15);
  }
  // A flat terrain: interior vertices have angle sum 2 pi, the area is the 3D area of the finite faces.
  double area = 0;
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f)
    area += std::sqrt(Epick::Triangle_3(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()).squared_area());
  EXPECT_NEAR(t.total_area(), area, 1e-13);
  double defects = 0;
  for (const Vertex_index v : t.vertices()) {
    if (!t.is_boundary(v)) {
      EXPECT_NEAR(t.angle_sum(v), 2 * pi, 1e-10);  // the insertion triangulation has needles
    }
    defects += t.angle_defect(v);
  }
  EXPECT_NEAR(defects, 2 * pi, 1e-9);

  // The intrinsic Delaunay triangulation of the tilted plane is the Delaunay triangulation of
  // the points in isometric coordinates of that plane (not of their xy projections).
  EXPECT_GT(t.flip_to_Delaunay(), 0u);
  const Epick::Vector_3 e1 = Epick::Vector_3(1, 0, 0.5) / std::sqrt(1.25);
  Epick::Vector_3 e2 = CGAL::cross_product(Epick::Vector_3(-0.5, 0.25, 1), e1);
  e2 = e2 / std::sqrt(e2.squared_length());
  using DT = CGAL::Delaunay_triangulation_2<Epick, CGAL::Triangulation_data_structure_2<
                                                       CGAL::Triangulation_vertex_base_with_info_2<unsigned, Epick>>>;
  std::vector<std::pair<Epick::Point_2, unsigned>> planar;
  for (unsigned i = 0; i < pts.size(); ++i) {
    const Epick::Vector_3 p = pts[i] - CGAL::ORIGIN;
    planar.emplace_back(Epick::Point_2(p * e1, p * e2), i);
  }
  const DT dt(planar.begin(), planar.end());
  std::set<std::pair<long, long>> expected, got;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const long a = e->first->vertex(DT::cw(e->second))->info(), b = e->first->vertex(DT::ccw(e->second))->info();
    expected.insert(a < b ? std::pair{a, b} : std::pair{b, a});
  }
  for (const Edge_index e : t.edges()) got.insert(sorted_endpoints(t, e));
  EXPECT_EQ(got, expected);
}

TEST(Genericity, Triangulation2WithoutIndexMapsUsesTheVertexIterationOrder) {
  using T2 = CGAL::Triangulation_2<Terrain_traits>;
  T2 tr;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 30; ++i) tr.insert(Epick::Point_3(u(rng), u(rng), 0.0));
  const Tri t(tr);
  std::vector<Epick::Point_3> point_of;
  for (const auto v : vertices(tr)) point_of.push_back(v->point());
  ASSERT_EQ(point_of.size(), t.number_of_vertices());
  for (const Edge_index e : t.edges()) {
    const auto [i, j] = sorted_endpoints(t, e);
    EXPECT_LE(relative_difference(t.length(e), std::sqrt(CGAL::squared_distance(point_of[i], point_of[j]))), 1e-15);
  }
  EXPECT_EQ(t.number_of_faces(), tr.number_of_faces());
}

TEST(Genericity, ExactTraitsKeepTheTotalAreaExactlyThroughScramblingAndFlipToDelaunay) {
  // Integer coordinates, non-flat: every flip is an exact operation on algebraic lengths. With
  // CORE::Expr lengths (the former exact model, whose areas share the edges' square roots), CORE
  // decides the equality of the two sums quickly; with Exact_real lengths the same tie is a sum of
  // the faces' own square roots, beyond CORE's separation bounds in reasonable time (the flat case,
  // where the areas are rational, is ExactTraits.FlipsOfAFlatInputStayRational).
  using Exact_tri = IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<CORE::Expr>>;
  Soup s;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> jitter(-3, 3);
  const int n = 4;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.points.push_back({double(10 * i + jitter(rng)), double(10 * j + jitter(rng) + 4 * (i % 2)), double(jitter(rng))});
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      if ((i + j) % 2) {
        s.faces.push_back({a, b, c});
        s.faces.push_back({a, c, d});
      } else {
        s.faces.push_back({a, b, d});
        s.faces.push_back({b, c, d});
      }
    }
  Exact_tri t(make_mesh<CGAL::Surface_mesh<Epeck::Point_3>>(s));
  CORE::Expr before(0);
  for (const Face_index f : t.faces()) before = before + t.face_area(f);
  // A few random flips: the cost of exact comparisons grows quickly with the nesting of the
  // square roots that every flip adds.
  scramble(t, rng, 2);
  const std::size_t flips = t.flip_to_Delaunay();
  EXPECT_GT(flips, 0u);
  EXPECT_TRUE(t.is_Delaunay());
  CORE::Expr after(0);
  for (const Face_index f : t.faces()) after = after + t.face_area(f);
  EXPECT_TRUE(after == before) << CGAL::to_double(after) << " vs " << CGAL::to_double(before);
}

TEST(Genericity, ExactFlipsOfAFlatMeshRecoverTheExactEuclideanLengths) {
  // On a flat mesh with integer coordinates, every edge after any sequence of exact flips is a
  // straight segment: its squared length is exactly the squared distance of its endpoints.
  Soup s = flat_grid_soup(3);
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> jitter(-3, 3);
  for (auto& p : s.points) {
    p[0] = 10 * p[0] + ((p[0] > 0 && p[0] < 3) ? jitter(rng) : 0);
    p[1] = 10 * p[1] + ((p[1] > 0 && p[1] < 3) ? jitter(rng) : 0);
  }
  Exact_tri t(make_mesh<CGAL::Surface_mesh<Epeck::Point_3>>(s));
  EXPECT_GT(t.flip_to_Delaunay(), 0u);
  for (const Edge_index e : t.edges()) {
    const auto [i, j] = sorted_endpoints(t, e);
    const double dx = s.points[i][0] - s.points[j][0], dy = s.points[i][1] - s.points[j][1];
    EXPECT_TRUE(t.length(e) * t.length(e) == Exact_tri::FT(dx * dx + dy * dy)) << i << "-" << j;
  }
  EXPECT_TRUE(t.is_Delaunay());
}

// A vertex point map: the mesh's points scaled by 3 and translated.
struct Scaled_point_map {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  using key_type = Mesh::Vertex_index;
  using value_type = Epick::Point_3;
  using reference = Epick::Point_3;
  using category = boost::readable_property_map_tag;
  const Mesh* mesh = nullptr;
  friend Epick::Point_3 get(const Scaled_point_map& m, key_type v) {
    const Epick::Point_3& p = m.mesh->point(v);
    return Epick::Point_3(3 * p.x() + 1, 3 * p.y() - 2, 3 * p.z() + 0.5);
  }
};

// A vertex point map giving the mesh's points in another kernel.
struct Epeck_point_map {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  using key_type = Mesh::Vertex_index;
  using value_type = Epeck::Point_3;
  using reference = Epeck::Point_3;
  using category = boost::readable_property_map_tag;
  const Mesh* mesh = nullptr;
  friend Epeck::Point_3 get(const Epeck_point_map& map, key_type v) {
    const Epick::Point_3& p = map.mesh->point(v);
    return Epeck::Point_3(p.x(), p.y(), p.z());
  }
};

TEST(Genericity, VertexPointMapNamedParameterProvidesThePoints) {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  const Mesh m = make_mesh<Mesh>(bumpy_soup(4));
  const Tri plain(m);
  const Tri scaled(m, CGAL::parameters::vertex_point_map(Scaled_point_map{&m}));
  ASSERT_EQ(plain.number_of_edges(), scaled.number_of_edges());
  for (const Edge_index e : plain.edges()) {
    EXPECT_EQ(sorted_endpoints(plain, e), sorted_endpoints(scaled, e));
    EXPECT_LE(relative_difference(scaled.length(e), 3 * plain.length(e)), 1e-14);
  }
  EXPECT_LE(relative_difference(scaled.total_area(), 9 * plain.total_area()), 1e-14);
  // Points of a different kernel through the map (Epeck points read by the double traits).
  const Tri from_epeck(m, CGAL::parameters::vertex_point_map(Epeck_point_map{&m}));
  for (const Edge_index e : plain.edges()) EXPECT_EQ(from_epeck.length(e), plain.length(e));
}

// Two triangles that meet only at vertex o form a valid halfedge graph when
// their border loops are joined through o (Surface_mesh::add_face() does so,
// and so does a Face_filtered_graph selecting two faces of a fan that touch
// only at its centre): one orbit of halfedges around o, but not a surface
// there. Both are rejected, naming the vertex.
TEST(Genericity, ABowtieVertexOfAValidHalfedgeGraphIsRejectedAsNonManifold) {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  const auto expect_non_manifold_vertex_0 = [](const auto& graph, const char* what) {
    EXPECT_TRUE(CGAL::is_valid_halfedge_graph(graph)) << what;
    try {
      const Tri t(graph);
      ADD_FAILURE() << what << ": the bowtie was accepted";
    } catch (const IT::Invalid_connectivity& e) {
      EXPECT_NE(std::string(e.what()).find("non-manifold vertex 0"), std::string::npos) << what << ": " << e.what();
    }
  };
  {
    Mesh m;
    const auto o = m.add_vertex({0, 0, 0}), a = m.add_vertex({1, 0, 0}), b = m.add_vertex({1, 1, 0}),
               c = m.add_vertex({-1, 0, 0}), d = m.add_vertex({-1, -1, 0});
    ASSERT_NE(m.add_face(o, a, b), Mesh::null_face());
    ASSERT_NE(m.add_face(o, c, d), Mesh::null_face());
    expect_non_manifold_vertex_0(m, "Surface_mesh");
  }
  {
    Mesh m;
    const auto o = m.add_vertex({0, 0, 0}), a = m.add_vertex({1, 0, 0}), b = m.add_vertex({0, 1, 0}),
               c = m.add_vertex({-1, 0, 0}), d = m.add_vertex({0, -1, 0});
    const std::vector<Mesh::Face_index> fan{m.add_face(o, a, b), m.add_face(o, b, c), m.add_face(o, c, d),
                                            m.add_face(o, d, a)};
    const std::vector<Mesh::Face_index> opposite_faces{fan[0], fan[2]};
    const CGAL::Face_filtered_graph<Mesh> ffg(m, opposite_faces);
    expect_non_manifold_vertex_0(ffg, "Face_filtered_graph");
    // The whole fan, and two adjacent faces of it, are surfaces.
    EXPECT_NO_THROW(Tri{m});
    const std::vector<Mesh::Face_index> adjacent_faces{fan[0], fan[1]};
    EXPECT_NO_THROW(Tri{CGAL::Face_filtered_graph<Mesh>(m, adjacent_faces)});
  }
}

TEST(Genericity, InvalidFaceGraphInputsThrowTypedErrors) {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  {  // a quad
    Mesh m;
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({1, 1, 0}),
               d = m.add_vertex({0, 1, 0});
    m.add_face(a, b, c, d);
    EXPECT_THROW(Tri{m}, IT::Invalid_connectivity);
    try {
      const Tri t{m};
      ADD_FAILURE() << "a quad was accepted";
    } catch (const IT::Invalid_connectivity& e) {
      EXPECT_NE(std::string(e.what()).find("face 0 is not a triangle (4 sides)"), std::string::npos) << e.what();
    }
  }
  {  // a collinear triangle: rejected by the strict check, accepted and mollified otherwise
    Mesh m;
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({2, 0, 0});
    m.add_face(a, b, c);
    EXPECT_THROW(Tri{m}, IT::Invalid_geometry);
    Tri t(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    EXPECT_FALSE(t.is_valid());
    EXPECT_GT(t.mollify(), 0.0);
    EXPECT_TRUE(t.is_valid());
  }
  {  // a NaN coordinate
    Mesh m;
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}),
               c = m.add_vertex({std::numeric_limits<double>::quiet_NaN(), 1, 0});
    m.add_face(a, b, c);
    EXPECT_THROW(Tri{m}, IT::Invalid_geometry);
  }
  {  // a repeated point: a zero-length edge
    Mesh m;
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({1, 0, 0});
    m.add_face(a, b, c);
    EXPECT_THROW((Tri(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces)),
                 IT::Invalid_geometry);
  }
  {  // an isolated vertex (index 0), then garbage
    Mesh m;
    const auto iso = m.add_vertex({5, 5, 5});
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({0, 1, 0});
    m.add_face(a, b, c);
    EXPECT_THROW(Tri{m}, IT::Invalid_connectivity);
    m.remove_vertex(iso);
    EXPECT_THROW(Tri{m}, IT::Invalid_argument);  // indices are not contiguous: collect the garbage first
    m.collect_garbage();
    EXPECT_NO_THROW(Tri{m});
  }
  {  // an empty mesh
    EXPECT_THROW(Tri{Mesh()}, IT::Invalid_connectivity);
  }
}

} // namespace
