// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Specification tests of the connectivity (Delta_complex.h), the geometry
// from lengths and the local operations (Intrinsic_triangulation.h), the
// input checks and mollification, and the Laplacian (Laplacian.h).
//
// Every oracle is independent of the code under test: counts and invariants
// of the Delta-complex (V - E + F, degrees, prev/next inverses), vertex
// coordinates of flat meshes (angles, cotangents, circumcenters and new edge
// lengths computed from the points with CGAL's Simple_cartesian kernel),
// exact arithmetic (CORE::Expr) for needle areas, and Gauss-Bonnet.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/sqrt_in_place.h>

#include <CGAL/CORE_Expr.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>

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
using IT::Delta_complex;
using IT::Edge_index;
using IT::Face_index;
using IT::Flip_status;
using IT::Geometry_check;
using IT::Halfedge_index;
using IT::size_type;
using IT::Vertex_index;
using Tri = IT::Intrinsic_triangulation<>;
using Exact_tri = IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>>;
using Faces = std::vector<std::array<size_type, 3>>;
using SC = CGAL::Simple_cartesian<double>;
using P2 = SC::Point_2;
using P3 = SC::Point_3;
using V3 = SC::Vector_3;
constexpr double pi = std::numbers::pi;

// ---------------------------------------------------------------------------
// Helpers (independent of the code under test)
// ---------------------------------------------------------------------------

long euler_characteristic(const Delta_complex& c) {
  return long(c.number_of_vertices()) - long(c.number_of_edges()) + long(c.number_of_faces());
}

std::size_t count_border_halfedges(const Delta_complex& c) {
  std::size_t n = 0;
  for (const Halfedge_index h : c.halfedges())
    if (c.is_border(h)) ++n;
  return n;
}

// The sum of the degrees equals twice the number of edges (handshake lemma),
// and next/prev are inverse permutations: two invariants checked by brute force.
void expect_handshake_and_prev_next(const Delta_complex& c) {
  std::size_t degree_sum = 0;
  for (const Vertex_index v : c.vertices()) degree_sum += c.degree(v);
  EXPECT_EQ(degree_sum, 2 * std::size_t(c.number_of_edges()));
  for (const Halfedge_index h : c.halfedges()) {
    EXPECT_EQ(c.prev(c.next(h)), h);
    EXPECT_EQ(c.next(c.prev(h)), h);
    EXPECT_EQ(c.source(c.next(h)), c.target(h));
  }
}

// A mesh given by vertex positions and counterclockwise faces.
struct Mesh_data {
  std::vector<P3> points;
  std::vector<std::array<int, 3>> faces;

  double length(int i, int j) const { return std::sqrt(CGAL::squared_distance(points[i], points[j])); }
  std::vector<std::array<double, 3>> side_lengths() const {
    std::vector<std::array<double, 3>> l;
    for (const auto& f : faces) l.push_back({length(f[0], f[1]), length(f[1], f[2]), length(f[2], f[0])});
    return l;
  }
  double area() const {  // from the coordinates
    double a = 0;
    for (const auto& f : faces) a += std::sqrt(SC::Triangle_3(points[f[0]], points[f[1]], points[f[2]]).squared_area());
    return a;
  }
  template <class Triangulation = Tri>
  Triangulation triangulation() const { return Triangulation(faces, side_lengths()); }
};

// An (nx+1) x (ny+1) grid on [0,nx*h] x [0,ny*h] with z = height(x, y); the
// diagonal of each square is chosen by `diagonal(i, j)` (true: (i,j)-(i+1,j+1)).
template <class Height, class Diagonal>
Mesh_data grid(int nx, int ny, double h, const Height& height, const Diagonal& diagonal) {
  Mesh_data m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.points.emplace_back(i * h, j * h, height(i * h, j * h));
  const auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (diagonal(i, j)) {
        m.faces.push_back({a, b, c});
        m.faces.push_back({a, c, d});
      } else {
        m.faces.push_back({a, b, d});
        m.faces.push_back({b, c, d});
      }
    }
  return m;
}

Mesh_data flat_grid(int nx, int ny, double h = 1.0) {
  return grid(nx, ny, h, [](double, double) { return 0.0; }, [](int i, int j) { return (i + j) % 2 == 0; });
}

// A flat grid whose interior vertices are jittered in the plane (seeded), so that
// no four points are cocircular and the initial diagonals are not Delaunay.
Mesh_data jittered_flat_grid(int n, unsigned seed) {
  Mesh_data m = grid(n, n, 1.0, [](double, double) { return 0.0; }, [](int i, int j) { return (i * 7 + j * 3) % 5 < 2; });
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      P3& p = m.points[j * (n + 1) + i];
      p = P3(p.x() + u(rng), p.y() + u(rng), 0.0);
    }
  return m;
}

Mesh_data bumpy_grid(int n) {
  return grid(n, n, 0.5, [](double x, double y) { return 0.4 * std::sin(1.3 * x) * std::cos(0.9 * y) + 0.05 * x * y; },
              [](int i, int j) { return (i * 5 + j) % 3 != 0; });
}

// The octahedron with vertices perturbed (closed, genus 0).
Mesh_data irregular_octahedron() {
  Mesh_data m;
  m.points = {P3(1.1, 0.05, 0), P3(0, 0.9, 0.1), P3(-1.2, 0, -0.05), P3(0.1, -1, 0), P3(0, 0.1, 1.3), P3(0.05, 0, -0.8)};
  m.faces = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {1, 0, 5}, {2, 1, 5}, {3, 2, 5}, {0, 3, 5}};
  return m;
}

// A torus of revolution sampled on an n x m grid (closed, genus 1).
Mesh_data torus(int n, int m) {
  Mesh_data t;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      t.points.emplace_back((2 + 0.7 * std::cos(v)) * std::cos(u), (2 + 0.7 * std::cos(v)) * std::sin(u), 0.7 * std::sin(v));
    }
  const auto id = [&](int i, int j) { return ((j + m) % m) * n + (i + n) % n; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      t.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return t;
}

template <class T>
std::pair<int, int> endpoints(const T& t, Edge_index e) {
  const Halfedge_index h = t.halfedge(e);
  return {int(t.source(h).idx()), int(t.target(h).idx())};
}

template <class T>
Edge_index find_edge(const T& t, int i, int j) {
  for (const Edge_index e : t.edges()) {
    const auto [a, b] = endpoints(t, e);
    if ((a == i && b == j) || (a == j && b == i)) return e;
  }
  return Edge_index();
}

// The angle at p between the directions to q and r, from coordinates.
double coordinate_angle(const P3& p, const P3& q, const P3& r) {
  const V3 u = q - p, w = r - p;
  return std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
}

double coordinate_cot(const P3& p, const P3& q, const P3& r) {
  const V3 u = q - p, w = r - p;
  return (u * w) / std::sqrt(CGAL::cross_product(u, w).squared_length());
}

// The unordered pair {a, b}, by value.
template <class I>
std::pair<long, long> upair(I a, I b) {
  return long(a) < long(b) ? std::pair<long, long>(long(a), long(b)) : std::pair<long, long>(long(b), long(a));
}

template <class T>
std::pair<long, long> sorted_endpoints(const T& t, Edge_index e) {
  const Halfedge_index h = t.halfedge(e);
  return upair(t.source(h).idx(), t.target(h).idx());
}

double relative_difference(double a, double b) { return std::abs(a - b) / (std::max)({std::abs(a), std::abs(b), 1e-300}); }

// A single-triangle triangulation with the given side lengths.
Tri triangle(double a, double b, double c, Geometry_check check = Geometry_check::strict) {
  return Tri(3, Faces{{0, 1, 2}}, Faces{{0, 1, 2}}, std::vector<double>{a, b, c}, check);
}

// ===========================================================================
// Delta_complex: construction
// ===========================================================================

// Two triangles (0,1,2) and (0,2,3) sharing the diagonal 0-2: edges e0=01, e1=12, e2=20, e3=23, e4=30.
Delta_complex square_complex() { return Delta_complex(4, {{0, 1, 2}, {0, 2, 3}}, {{0, 1, 2}, {2, 3, 4}}, 5); }

TEST(DeltaComplex, BuildsASquareFromFaceAndEdgeLists) {
  const Delta_complex c = square_complex();
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(c.number_of_vertices(), 4u);
  EXPECT_EQ(c.number_of_edges(), 5u);
  EXPECT_EQ(c.number_of_halfedges(), 10u);
  EXPECT_EQ(c.number_of_faces(), 2u);
  EXPECT_EQ(euler_characteristic(c), 1);
  EXPECT_EQ(count_border_halfedges(c), 4u);
  std::size_t border_edges = 0;
  for (const Edge_index e : c.edges()) border_edges += c.is_border(e) ? 1 : 0;
  EXPECT_EQ(border_edges, 4u);
  EXPECT_FALSE(c.is_border(Edge_index(2u)));
  // Face f is faces[f], with halfedge(f) the side v0 -> v1.
  EXPECT_EQ(c.source(c.halfedge(Face_index(0u))), Vertex_index(0u));
  EXPECT_EQ(c.target(c.halfedge(Face_index(0u))), Vertex_index(1u));
  EXPECT_EQ(c.source(c.halfedge(Face_index(1u))), Vertex_index(0u));
  EXPECT_EQ(c.target(c.halfedge(Face_index(1u))), Vertex_index(2u));
  // Halfedge 2e and 2e+1 form edge e.
  for (const Halfedge_index h : c.halfedges()) {
    EXPECT_EQ(Delta_complex::opposite(Delta_complex::opposite(h)), h);
    EXPECT_EQ(Delta_complex::edge(h).idx(), h.idx() / 2);
    EXPECT_EQ(c.source(Delta_complex::opposite(h)), c.target(h));
  }
  // Every vertex is on the boundary and its halfedge is a border halfedge ending at it.
  for (const Vertex_index v : c.vertices()) {
    EXPECT_TRUE(c.is_border(v));
    EXPECT_TRUE(c.is_border(c.halfedge(v)));
    EXPECT_EQ(c.target(c.halfedge(v)), v);
  }
  EXPECT_EQ(c.degree(Vertex_index(0u)), 3u);
  EXPECT_EQ(c.degree(Vertex_index(1u)), 2u);
  EXPECT_EQ(c.degree(Vertex_index(2u)), 3u);
  EXPECT_EQ(c.degree(Vertex_index(3u)), 2u);
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, RejectsAVertexIndexOutOfRange) {
  EXPECT_THROW(Delta_complex(3, {{0, 1, 3}}, {{0, 1, 2}}, 3), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsAnEdgeIndexOutOfRange) {
  EXPECT_THROW(Delta_complex(3, {{0, 1, 2}}, {{0, 1, 3}}, 3), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsAnEdgeUsedByThreeFaces) {
  // Edge 0 (vertices 0-1) would be a side of three triangles.
  EXPECT_THROW(Delta_complex(5, {{0, 1, 2}, {1, 0, 3}, {1, 0, 4}}, {{0, 1, 2}, {0, 3, 4}, {0, 5, 6}}, 7),
               IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsInconsistentOrientation) {
  // Both faces run 0 -> 1 along the shared edge 0.
  EXPECT_THROW(Delta_complex(4, {{0, 1, 2}, {0, 1, 3}}, {{0, 1, 2}, {0, 3, 4}}, 5), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsAnEdgeGluedToSidesWithDifferentEndpoints) {
  // Side 1->2 of face 0 and side 0->3 of face 1 claim the same edge.
  EXPECT_THROW(Delta_complex(4, {{0, 1, 2}, {0, 3, 1}}, {{0, 1, 2}, {1, 3, 0}}, 4), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsAnIsolatedVertex) {
  EXPECT_THROW(Delta_complex(4, {{0, 1, 2}}, {{0, 1, 2}}, 3), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsAnEmptyFaceList) {
  EXPECT_THROW(Delta_complex(0, {}, {}, 0), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsAnEdgeUsedByNoFace) {
  EXPECT_THROW(Delta_complex(3, {{0, 1, 2}}, {{0, 1, 2}}, 4), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsFaceAndEdgeListsOfDifferentSizes) {
  EXPECT_THROW(Delta_complex(3, {{0, 1, 2}}, {}, 3), IT::Invalid_connectivity);
}

TEST(DeltaComplex, RejectsANonManifoldVertexJoiningTwoFans) {
  // Two triangles sharing only vertex 0 (a bowtie).
  EXPECT_THROW(Delta_complex(5, {{0, 1, 2}, {0, 3, 4}}, {{0, 1, 2}, {3, 4, 5}}, 6), IT::Invalid_connectivity);
}

// Halfedge arrays of the bowtie above: faces (0,1,2) and (0,3,4); edge k has
// its face's side 2k and the border twin 2k+1; the border loops are
// 1 -> 5 -> 3 -> 1 and 7 -> 11 -> 9 -> 7.
struct Bowtie_halfedges {
  std::vector<IT::size_type> next{2, 5, 4, 1, 0, 3, 8, 11, 10, 7, 6, 9};
  std::vector<IT::size_type> target{1, 0, 2, 1, 0, 2, 3, 0, 4, 3, 0, 4};
  std::vector<IT::size_type> face;
  Bowtie_halfedges() {
    const IT::size_type n = IT::null_index;
    face = {0, n, 0, n, 0, n, 1, n, 1, n, 1, n};
  }
};

TEST(DeltaComplex, FromHalfedgesReportsANonManifoldVertexOfAValidHalfedgeStructure) {
  Bowtie_halfedges b;
  try {
    (void)Delta_complex::from_halfedges(5, 2, b.next, b.target, b.face);
    FAIL() << "the bowtie was accepted";
  } catch (const IT::Invalid_connectivity& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold vertex 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)Delta_complex::from_consistent_halfedges(5, 2, b.next, b.target, b.face),
               IT::Invalid_connectivity);
  // One of its triangles alone (vertices 0, 1, 2; edges 0, 1, 2) is accepted by both.
  const std::vector<IT::size_type> next{2, 5, 4, 1, 0, 3}, target{1, 0, 2, 1, 0, 2};
  const std::vector<IT::size_type> face{0, IT::null_index, 0, IT::null_index, 0, IT::null_index};
  EXPECT_TRUE(Delta_complex::from_halfedges(3, 1, next, target, face).check_validity().empty());
  EXPECT_TRUE(Delta_complex::from_consistent_halfedges(3, 1, next, target, face).check_validity().empty());
}

TEST(DeltaComplex, FromHalfedgesReportsTwoHalfedgesWithTheSameNextInsteadOfWalkingForever) {
  // Two triangles glued along their three edges (vertices 0, 1, 2; face 0 is
  // 0 -> 2 -> 4, face 1 is 1 -> 5 -> 3), with halfedge 1 (1 -> 0) given next 2
  // (1 -> 2), which halfedge 0 also has: no border, every index in range, but
  // the walk around vertex 0 from halfedge 1 enters the cycle 3, 0 and never
  // comes back. from_consistent_halfedges() does not check `next` locally:
  // its walk must end with an error.
  const std::vector<IT::size_type> next{2, 2, 4, 1, 0, 3}, target{1, 0, 2, 1, 0, 2}, face{0, 1, 0, 1, 0, 1};
  EXPECT_THROW((void)Delta_complex::from_halfedges(3, 2, next, target, face), IT::Invalid_connectivity);
  EXPECT_THROW((void)Delta_complex::from_consistent_halfedges(3, 2, next, target, face), IT::Invalid_connectivity);
  // With the proper next of halfedge 1 (5), the same arrays are a valid sphere.
  std::vector<IT::size_type> fixed = next;
  fixed[1] = 5;
  EXPECT_TRUE(Delta_complex::from_consistent_halfedges(3, 2, fixed, target, face).check_validity().empty());
}

// The bowtie of Bowtie_halfedges with its two border loops joined into one
// that passes vertex 0 twice, 1 -> 11 -> 9 -> 7 -> 5 -> 3 -> 1 (as a
// Surface_mesh built with add_face() links them), by exchanging the next
// halfedges of 1 and 7, the border halfedges ending at vertex 0: the halfedges
// ending there (1, 10, 7, 4) are then one orbit of h -> opposite(next(h)),
// every local check passes, yet the two faces meet only at vertex 0.
struct Joined_bowtie_halfedges : Bowtie_halfedges {
  Joined_bowtie_halfedges() { std::swap(next[1], next[7]); }
};

TEST(DeltaComplex, ABoundaryVertexWhereTwoBorderHalfedgesEndIsRejectedAsNonManifoldEvenInOneOrbit) {
  const Joined_bowtie_halfedges b;
  // The orbit of halfedge 1 covers every halfedge ending at vertex 0.
  std::vector<IT::size_type> orbit;
  IT::size_type h = 1;
  do {
    orbit.push_back(h);
    h = b.next[h] ^ 1u;
  } while (h != 1 && orbit.size() < 12);
  EXPECT_EQ(orbit, (std::vector<IT::size_type>{1, 10, 7, 4}));
  for (const bool checked : {true, false}) {
    try {
      (void)(checked ? Delta_complex::from_halfedges(5, 2, b.next, b.target, b.face)
                     : Delta_complex::from_consistent_halfedges(5, 2, b.next, b.target, b.face));
      ADD_FAILURE() << "the joined bowtie was accepted";
    } catch (const IT::Invalid_connectivity& e) {
      EXPECT_NE(std::string(e.what()).find("non-manifold vertex 0"), std::string::npos) << e.what();
    }
  }
}

TEST(DeltaComplex, FromHalfedgesRejectsAnEdgeWhoseTwoHalfedgesAreBorder) {
  // A triangle (edges 0-2) and edge 3 joining vertices 3 and 4 by itself: its
  // two halfedges form a border loop of their own and every local check
  // passes, but an edge in no face has no place in a triangulation (and the
  // triangulation's geometry check, face by face, would not see its length).
  const IT::size_type n = IT::null_index;
  const std::vector<IT::size_type> next{2, 5, 4, 1, 0, 3, 7, 6}, target{1, 0, 2, 1, 0, 2, 4, 3};
  const std::vector<IT::size_type> face{0, n, 0, n, 0, n, n, n};
  for (const bool checked : {true, false}) {
    try {
      (void)(checked ? Delta_complex::from_halfedges(5, 1, next, target, face)
                     : Delta_complex::from_consistent_halfedges(5, 1, next, target, face));
      FAIL() << "an edge in no face was accepted";
    } catch (const IT::Invalid_connectivity& e) {
      EXPECT_NE(std::string(e.what()).find("edge 3 is in no face"), std::string::npos) << e.what();
    }
  }
}

TEST(DeltaComplex, AcceptsTwoTrianglesGluedAlongAllThreeEdgesAsASphere) {
  // Face (0,1,2) and face (0,2,1) glued along e0 = 01, e1 = 12, e2 = 20.
  const Delta_complex c(3, {{0, 1, 2}, {0, 2, 1}}, {{0, 1, 2}, {2, 1, 0}}, 3);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(euler_characteristic(c), 2);
  EXPECT_EQ(count_border_halfedges(c), 0u);
  for (const Vertex_index v : c.vertices()) {
    EXPECT_FALSE(c.is_border(v));
    EXPECT_EQ(c.degree(v), 2u);  // degree-2 vertices are legal
  }
  for (const Edge_index e : c.edges()) EXPECT_TRUE(c.is_flippable(e));
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, AcceptsATriangleFoldedAlongTwoSidesWithALoopAndADegreeOneVertex) {
  // Face (0,0,1): side 0->0 is the loop e0 (a boundary edge), sides 0->1 and 1->0 are both e1.
  const Delta_complex c(2, {{0, 0, 1}}, {{0, 1, 1}}, 2);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(euler_characteristic(c), 1);  // a disk (a cone)
  EXPECT_EQ(c.degree(Vertex_index(1u)), 1u);
  EXPECT_FALSE(c.is_border(Vertex_index(1u)));
  EXPECT_EQ(c.degree(Vertex_index(0u)), 3u);  // the loop counts twice
  EXPECT_TRUE(c.is_border(Vertex_index(0u)));
  EXPECT_TRUE(c.is_border(Edge_index(0u)));
  EXPECT_FALSE(c.is_border(Edge_index(1u)));
  EXPECT_EQ(c.source(Delta_complex::halfedge(Edge_index(0u))), c.target(Delta_complex::halfedge(Edge_index(0u))));
  // Both sides of e1 are in the same face: not flippable.
  EXPECT_FALSE(c.is_flippable(Edge_index(1u)));
  EXPECT_FALSE(c.is_flippable(Edge_index(0u)));
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, AcceptsASphereOfTwoFoldedTrianglesGluedAlongALoop) {
  // Faces (0,0,1) and (0,0,2) glued along the loop e0; vertices 1 and 2 have degree one.
  const Delta_complex c(3, {{0, 0, 1}, {0, 0, 2}}, {{0, 1, 1}, {0, 2, 2}}, 3);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(euler_characteristic(c), 2);
  EXPECT_EQ(count_border_halfedges(c), 0u);
  EXPECT_EQ(c.degree(Vertex_index(1u)), 1u);
  EXPECT_EQ(c.degree(Vertex_index(2u)), 1u);
  EXPECT_EQ(c.degree(Vertex_index(0u)), 4u);
  EXPECT_TRUE(c.is_flippable(Edge_index(0u)));
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, AcceptsMultipleEdgesAndAnInteriorDegreeTwoVertex) {
  // Faces (0,1,2) and (0,2,1) share e0 = 01 and e2 = 20; e1 and e3 both join 1 and 2.
  const Delta_complex c(3, {{0, 1, 2}, {0, 2, 1}}, {{0, 1, 2}, {2, 3, 0}}, 4);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(euler_characteristic(c), 1);
  EXPECT_EQ(count_border_halfedges(c), 2u);  // a boundary loop of two edges
  EXPECT_FALSE(c.is_border(Vertex_index(0u)));
  EXPECT_EQ(c.degree(Vertex_index(0u)), 2u);
  EXPECT_EQ(c.degree(Vertex_index(1u)), 3u);
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, TheRangesAroundAVertexFollowNextAroundTargetOnceAroundAndMeetALoopTwice) {
  // The folded triangle (0,0,1): vertex 0 carries the boundary loop e0 and the doubled side e1.
  const Delta_complex c(2, {{0, 0, 1}}, {{0, 1, 1}}, 2);
  for (const Vertex_index v : c.vertices()) {
    std::vector<Halfedge_index> walked;  // the oracle: the plain walk by next_around_target
    Halfedge_index h = c.halfedge(v);
    do { walked.push_back(h); h = c.next_around_target(h); } while (h != c.halfedge(v));
    std::vector<Halfedge_index> ranged;
    for (const Halfedge_index g : c.halfedges_around_target(v)) ranged.push_back(g);
    EXPECT_EQ(ranged, walked);
    EXPECT_EQ(ranged.size(), c.degree(v));
    std::size_t k = 0;
    for (const Vertex_index u : c.vertices_around_target(v)) EXPECT_EQ(u, c.source(walked[k++]));
    EXPECT_EQ(k, walked.size());
    k = 0;
    for (const Face_index f : c.faces_around_target(v)) EXPECT_EQ(f, c.face(walked[k++]));
    EXPECT_EQ(k, walked.size());
    for (const Halfedge_index g : c.halfedges_around_target(v)) EXPECT_EQ(c.target(g), v);
  }
  // Vertex 0: its border halfedge first, and the loop e0 met at both of its ends.
  std::vector<Halfedge_index> at0;
  for (const Halfedge_index g : c.halfedges_around_target(Vertex_index(0u))) at0.push_back(g);
  EXPECT_TRUE(c.is_border(at0.front()));
  EXPECT_EQ(std::count_if(at0.begin(), at0.end(), [](Halfedge_index g) { return Delta_complex::edge(g) == Edge_index(0u); }),
            2);
  std::size_t null_faces = 0;
  for (const Face_index f : c.faces_around_target(Vertex_index(0u))) null_faces += !f.is_valid();
  EXPECT_EQ(null_faces, 1u);
  // From any incoming halfedge, the same cycle rotated.
  for (const Halfedge_index start : at0) {
    std::vector<Halfedge_index> from;
    for (const Halfedge_index g : c.halfedges_around_target(start)) from.push_back(g);
    std::vector<Halfedge_index> rotated = at0;
    std::rotate(rotated.begin(), std::find(rotated.begin(), rotated.end(), start), rotated.end());
    EXPECT_EQ(from, rotated);
  }
}

// ===========================================================================
// Delta_complex: local operations
// ===========================================================================

TEST(DeltaComplex, FlipInASquareReplacesTheDiagonalAndKeepsTheCounts) {
  Delta_complex c = square_complex();
  ASSERT_TRUE(c.is_flippable(Edge_index(2u)));
  EXPECT_FALSE(c.is_flippable(Edge_index(0u)));
  c.flip(Edge_index(2u));
  EXPECT_EQ(c.check_validity(), "");
  const Halfedge_index h = Delta_complex::halfedge(Edge_index(2u));
  EXPECT_EQ(upair(c.source(h).idx(), c.target(h).idx()), upair(1, 3));
  EXPECT_EQ(c.number_of_vertices(), 4u);
  EXPECT_EQ(c.number_of_edges(), 5u);
  EXPECT_EQ(c.number_of_faces(), 2u);
  EXPECT_EQ(c.degree(Vertex_index(0u)), 2u);
  EXPECT_EQ(c.degree(Vertex_index(1u)), 3u);
  // Each face is still a triangle made of three distinct vertices.
  for (const Face_index f : c.faces()) {
    const Halfedge_index g = c.halfedge(f);
    std::set<size_type> vs{c.target(g), c.target(c.next(g)), c.target(c.next(c.next(g)))};
    EXPECT_EQ(vs.size(), 3u);
  }
  expect_handshake_and_prev_next(c);
}

Delta_complex tetrahedron_complex() {
  // Faces (0,2,1), (0,1,3), (1,2,3), (0,3,2); edges 01:0, 12:1, 20:2, 03:3, 13:4, 23:5.
  return Delta_complex(4, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}, {{2, 1, 0}, {0, 4, 3}, {1, 5, 4}, {3, 5, 2}}, 6);
}

TEST(DeltaComplex, FlipOnATetrahedronCreatesAMultipleEdgeAndStaysValid) {
  Delta_complex c = tetrahedron_complex();
  ASSERT_EQ(c.check_validity(), "");
  ASSERT_EQ(euler_characteristic(c), 2);
  c.flip(Edge_index(0u));  // 0-1 becomes 2-3, doubling the existing edge 2-3
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(euler_characteristic(c), 2);
  int edges_23 = 0;
  for (const Edge_index e : c.edges()) {
    const Halfedge_index h = Delta_complex::halfedge(e);
    if (upair(c.source(h).idx(), c.target(h).idx()) == upair(2, 3)) ++edges_23;
  }
  EXPECT_EQ(edges_23, 2);
  EXPECT_EQ(c.degree(Vertex_index(0u)), 2u);
  EXPECT_EQ(c.degree(Vertex_index(1u)), 2u);
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, FlipInTheTwoTriangleSphereTurnsAnEdgeIntoALoop) {
  Delta_complex c(3, {{0, 1, 2}, {0, 2, 1}}, {{0, 1, 2}, {2, 1, 0}}, 3);
  c.flip(Edge_index(0u));  // both apices are vertex 2
  EXPECT_EQ(c.check_validity(), "");
  const Halfedge_index h = Delta_complex::halfedge(Edge_index(0u));
  EXPECT_EQ(c.source(h), Vertex_index(2u));
  EXPECT_EQ(c.target(h), Vertex_index(2u));
  EXPECT_EQ(c.degree(Vertex_index(0u)), 1u);
  EXPECT_EQ(c.degree(Vertex_index(1u)), 1u);
  EXPECT_EQ(c.degree(Vertex_index(2u)), 4u);
  EXPECT_EQ(euler_characteristic(c), 2);
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, InsertInFaceAddsOneVertexThreeEdgesAndTwoFaces) {
  for (Delta_complex c : {square_complex(), tetrahedron_complex(),
                          Delta_complex(3, {{0, 1, 2}, {0, 2, 1}}, {{0, 1, 2}, {2, 1, 0}}, 3),
                          Delta_complex(2, {{0, 0, 1}}, {{0, 1, 1}}, 2)}) {
    const long chi = euler_characteristic(c);
    const size_type nv = c.number_of_vertices(), ne = c.number_of_edges(), nf = c.number_of_faces();
    const std::size_t border = count_border_halfedges(c);
    const Halfedge_index kept = c.halfedge(Face_index(0u));
    const Vertex_index v = c.insert_in_face(Face_index(0u));
    EXPECT_EQ(c.check_validity(), "");
    EXPECT_EQ(c.number_of_vertices(), nv + 1);
    EXPECT_EQ(c.number_of_edges(), ne + 3);
    EXPECT_EQ(c.number_of_faces(), nf + 2);
    EXPECT_EQ(euler_characteristic(c), chi);
    EXPECT_EQ(count_border_halfedges(c), border);
    EXPECT_EQ(c.degree(v), 3u);
    EXPECT_FALSE(c.is_border(v));
    EXPECT_EQ(c.halfedge(Face_index(0u)), kept);  // f keeps its side halfedge(f)
    EXPECT_EQ(c.target(c.next(kept)), v);
    expect_handshake_and_prev_next(c);
  }
}

TEST(DeltaComplex, SplittingAnInteriorEdgeAddsOneVertexThreeEdgesAndTwoFaces) {
  for (Delta_complex c : {square_complex(), tetrahedron_complex()}) {
    const long chi = euler_characteristic(c);
    const size_type nv = c.number_of_vertices(), ne = c.number_of_edges(), nf = c.number_of_faces();
    const Edge_index e = square_complex().number_of_edges() == c.number_of_edges() ? Edge_index(2u) : Edge_index(4u);
    const Halfedge_index h = Delta_complex::halfedge(e);
    const Vertex_index a = c.source(h), b = c.target(h);
    const auto [v, cont] = c.split_edge(h);
    EXPECT_EQ(c.check_validity(), "");
    EXPECT_EQ(c.number_of_vertices(), nv + 1);
    EXPECT_EQ(c.number_of_edges(), ne + 3);
    EXPECT_EQ(c.number_of_faces(), nf + 2);
    EXPECT_EQ(euler_characteristic(c), chi);
    EXPECT_EQ(c.degree(v), 4u);
    EXPECT_FALSE(c.is_border(v));
    // h now runs from its old source to v, and 2e' from v to h's old target.
    EXPECT_EQ(c.source(h), a);
    EXPECT_EQ(c.target(h), v);
    EXPECT_EQ(c.source(Delta_complex::halfedge(cont)), v);
    EXPECT_EQ(c.target(Delta_complex::halfedge(cont)), b);
    expect_handshake_and_prev_next(c);
  }
}

TEST(DeltaComplex, SplittingABoundaryEdgeAddsOneVertexTwoEdgesOneFaceAndOneBorderHalfedge) {
  for (const bool from_border_side : {false, true}) {
    Delta_complex c = square_complex();
    Halfedge_index side = Delta_complex::halfedge(Edge_index(0u));  // interior side 0 -> 1
    if (from_border_side) side = Delta_complex::opposite(side);
    const auto [v, cont] = c.split_edge(side);
    EXPECT_EQ(c.check_validity(), "");
    EXPECT_EQ(c.number_of_vertices(), 5u);
    EXPECT_EQ(c.number_of_edges(), 7u);
    EXPECT_EQ(c.number_of_faces(), 3u);
    EXPECT_EQ(euler_characteristic(c), 1);
    EXPECT_EQ(count_border_halfedges(c), 5u);
    EXPECT_TRUE(c.is_border(v));
    EXPECT_TRUE(c.is_border(c.halfedge(v)));
    EXPECT_EQ(c.degree(v), 3u);
    EXPECT_TRUE(c.is_border(cont));
    // The border loop is a single cycle through all five boundary vertices.
    const Halfedge_index b0 = c.halfedge(v);
    Halfedge_index b = b0;
    std::set<size_type> loop;
    do {
      ASSERT_TRUE(c.is_border(b));
      loop.insert(c.target(b));
      b = c.next(b);
    } while (b != b0 && loop.size() < 10);
    EXPECT_EQ(loop.size(), 5u);
    expect_handshake_and_prev_next(c);
  }
}

TEST(DeltaComplex, RemovingADegreeThreeVertexUndoesInsertInFace) {
  Delta_complex c = tetrahedron_complex();
  const Vertex_index v = c.insert_in_face(Face_index(2u));
  ASSERT_TRUE(c.is_removable_degree_3(v));
  const Face_index f = c.remove_degree_3_vertex(v);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_FALSE(c.is_removed(f));
  EXPECT_TRUE(c.is_removed(v));
  EXPECT_TRUE(c.has_garbage());
  EXPECT_EQ(c.number_of_vertices(), 4u);
  EXPECT_EQ(c.number_of_edges(), 6u);
  EXPECT_EQ(c.number_of_faces(), 4u);
  EXPECT_EQ(euler_characteristic(c), 2);
  // Ranges skip the tombstones while capacities keep them.
  EXPECT_EQ(std::distance(c.vertices().begin(), c.vertices().end()), 4);
  EXPECT_EQ(std::distance(c.edges().begin(), c.edges().end()), 6);
  EXPECT_EQ(std::distance(c.faces().begin(), c.faces().end()), 4);
  EXPECT_EQ(c.vertex_capacity(), 5u);
  EXPECT_EQ(c.edge_capacity(), 9u);
  EXPECT_EQ(c.face_capacity(), 6u);
  for (const Vertex_index w : c.vertices()) EXPECT_EQ(c.degree(w), 3u);
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, OnlyInteriorDegreeThreeVerticesWithThreeDistinctFacesAreRemovable) {
  // The folded triangle: vertex 1 has degree one, vertex 0 is on the boundary; a vertex inserted
  // in its (self-glued) face has three distinct faces and is removable again.
  Delta_complex c(2, {{0, 0, 1}}, {{0, 1, 1}}, 2);
  EXPECT_FALSE(c.is_removable_degree_3(Vertex_index(1u)));  // degree one
  EXPECT_FALSE(c.is_removable_degree_3(Vertex_index(0u)));  // on the boundary
  const Vertex_index v = c.insert_in_face(Face_index(0u));
  EXPECT_TRUE(c.is_removable_degree_3(v));
  c.remove_degree_3_vertex(v);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(c.degree(Vertex_index(1u)), 1u);
}

TEST(DeltaComplex, RemovingABoundaryDegreeThreeVertexUndoesABoundarySplit) {
  Delta_complex c = square_complex();
  // Vertex 0 of the square has degree three with faces (0,1,2) and (0,2,3): removable.
  EXPECT_TRUE(c.is_removable_boundary_degree_3(Vertex_index(0u)));
  EXPECT_FALSE(c.is_removable_boundary_degree_3(Vertex_index(1u)));  // degree two
  const auto [v, cont] = c.split_edge(Delta_complex::halfedge(Edge_index(0u)));
  ASSERT_TRUE(c.is_removable_boundary_degree_3(v));
  EXPECT_FALSE(c.is_removable_degree_3(v));
  const Face_index f = c.remove_boundary_degree_3_vertex(v);
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_FALSE(c.is_removed(f));
  // Of the two halves of the split edge, the one of halfedge(v) survives and joins 0 and 1 again.
  EXPECT_NE(c.is_removed(cont), c.is_removed(Edge_index(0u)));
  const Edge_index kept = c.is_removed(cont) ? Edge_index(0u) : cont;
  EXPECT_TRUE(c.is_border(kept));
  EXPECT_EQ(c.number_of_vertices(), 4u);
  EXPECT_EQ(c.number_of_edges(), 5u);
  EXPECT_EQ(c.number_of_faces(), 2u);
  EXPECT_EQ(count_border_halfedges(c), 4u);
  const Halfedge_index h = Delta_complex::halfedge(kept);
  EXPECT_EQ(upair(c.source(h).idx(), c.target(h).idx()), upair(0, 1));
  expect_handshake_and_prev_next(c);
  // A triangle's corner has degree two, and in a single triangle no vertex is removable.
  const Delta_complex one(3, {{0, 1, 2}}, {{0, 1, 2}}, 3);
  for (const Vertex_index u : one.vertices()) EXPECT_FALSE(one.is_removable_boundary_degree_3(u));
}

TEST(DeltaComplex, RemovingAnEarVertexDeletesItsFaceAndTwoBoundaryEdges) {
  Delta_complex c = square_complex();
  ASSERT_TRUE(c.is_removable_ear(Vertex_index(1u)));
  EXPECT_FALSE(c.is_removable_ear(Vertex_index(0u)));  // degree three
  c.remove_ear_vertex(Vertex_index(1u));
  EXPECT_EQ(c.check_validity(), "");
  EXPECT_EQ(c.number_of_vertices(), 3u);
  EXPECT_EQ(c.number_of_edges(), 3u);
  EXPECT_EQ(c.number_of_faces(), 1u);
  EXPECT_EQ(euler_characteristic(c), 1);
  EXPECT_EQ(count_border_halfedges(c), 3u);
  EXPECT_TRUE(c.is_border(Edge_index(2u)));  // the former diagonal is now on the boundary
  // A single triangle has no removable ear: it would leave no face.
  for (const Vertex_index v : c.vertices()) EXPECT_FALSE(c.is_removable_ear(v));
  expect_handshake_and_prev_next(c);
}

TEST(DeltaComplex, RandomOperationSequencesKeepTheComplexValidAndTheEulerCharacteristic) {
  std::mt19937 rng(12345);
  const Mesh_data m = torus(6, 5);
  Faces fv;
  for (const auto& f : m.faces) fv.push_back({size_type(f[0]), size_type(f[1]), size_type(f[2])});
  // Edges by vertex pair.
  std::map<std::pair<int, int>, size_type> edge_of;
  Faces fe;
  for (const auto& f : m.faces) {
    std::array<size_type, 3> es{};
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(f[k], f[(k + 1) % 3]);
      es[k] = edge_of.emplace(key, size_type(edge_of.size())).first->second;
    }
    fe.push_back(es);
  }
  Delta_complex c(size_type(m.points.size()), fv, fe, size_type(edge_of.size()));
  ASSERT_EQ(euler_characteristic(c), 0);
  int flips = 0, inserts = 0, splits = 0, removals = 0;
  for (int step = 0; step < 400; ++step) {
    const int op = int(rng() % 4);
    if (op == 0) {
      const Edge_index e(size_type(rng() % c.edge_capacity()));
      if (c.is_removed(e) || !c.is_flippable(e)) continue;
      c.flip(e);
      ++flips;
    } else if (op == 1) {
      const Face_index f(size_type(rng() % c.face_capacity()));
      if (c.is_removed(f)) continue;
      c.insert_in_face(f);
      ++inserts;
    } else if (op == 2) {
      const Halfedge_index h(size_type(rng() % c.halfedge_capacity()));
      if (c.is_removed(h) || c.face(h) == c.face(Delta_complex::opposite(h))) continue;
      c.split_edge(h);
      ++splits;
    } else {
      const Vertex_index v(size_type(rng() % c.vertex_capacity()));
      if (c.is_removed(v) || !c.is_removable_degree_3(v)) continue;
      c.remove_degree_3_vertex(v);
      ++removals;
    }
    ASSERT_EQ(c.check_validity(), "") << "after step " << step << " (operation " << op << ")";
    ASSERT_EQ(euler_characteristic(c), 0);
    ASSERT_EQ(count_border_halfedges(c), 0u);
  }
  expect_handshake_and_prev_next(c);
  EXPECT_GT(flips, 20);
  EXPECT_GT(inserts, 20);
  EXPECT_GT(splits, 20);
  EXPECT_GT(removals, 5);
}

// ===========================================================================
// Intrinsic_triangulation: geometry from lengths
// ===========================================================================

TEST(IntrinsicGeometry, PackedSquareRootsEqualStdSqrtBitForBit) {
  // internal::sqrt_in_place (packed instructions where the processor has them, for the lengths
  // of a new triangulation) against std::sqrt one value at a time: every count 0..19 (the packs'
  // tails), aligned and unaligned starts, random magnitudes 2^-1000..2^1000, zero, subnormals,
  // the largest double, infinity and NaN.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(1, 2);
  int values = 0;
  for (std::size_t n = 0; n < 20; ++n)
    for (std::size_t offset = 0; offset < 2; ++offset)
      for (int rep = 0; rep < 40; ++rep) {
        std::vector<double> x(n + offset);
        for (double& v : x) switch (rng() % 8) {
            case 0: v = 0; break;
            case 1: v = std::numeric_limits<double>::denorm_min() * double(rng() % 100000 + 1); break;
            case 2: v = std::numeric_limits<double>::max(); break;
            case 3: v = std::numeric_limits<double>::infinity(); break;
            case 4: v = std::numeric_limits<double>::quiet_NaN(); break;
            default: v = std::ldexp(mantissa(rng), int(rng() % 2001) - 1000);
          }
        std::vector<double> y = x;
        IT::internal::sqrt_in_place(y.data() + offset, n);
        for (std::size_t i = 0; i < x.size(); ++i) {
          const double expected = i < offset ? x[i] : std::sqrt(x[i]);
          if (std::isnan(expected)) {
            ASSERT_TRUE(std::isnan(y[i])) << "n " << n << " i " << i;
          } else {
            ASSERT_EQ(std::bit_cast<std::uint64_t>(y[i]), std::bit_cast<std::uint64_t>(expected))
                << std::hexfloat << x[i] << " n " << n << " i " << i;
          }
          ++values;
        }
      }
  EXPECT_GT(values, 15000);
}

TEST(IntrinsicGeometry, NeedleTriangleAreasMatchAnExactComputation) {
  // Kahan's formula against the exact area sqrt((a+b+c)(-a+b+c)(a-b+c)(a+b-c))/4 in CORE::Expr.
  const std::vector<std::array<double, 3>> needles = {
      {1.0, 1.0, 1e-7},
      {1.0, 1.0, 0x1p-40},
      {1.0, 0.5, 0.5 + 0x1p-30},          // almost flat: b + c - a = 2^-30
      {1e8, 1e8 - 1.0, 1.5},               // long thin
      {3.0, 2.0 + 0x1p-40, 1.0 + 0x1p-40}, // almost flat
      {12345.678, 12345.677, 0.002},
      {1.0, 1.0 - 0x1p-30, 0x1p-29},       // b + c - a = 2^-30
  };
  double worst_kahan = 0, worst_naive = 0;
  for (const auto& l : needles) {
    const CORE::Expr a(l[0]), b(l[1]), c(l[2]);
    const CORE::Expr p = (a + b + c) * (b + c - a) * (a - b + c) * (a + b - c);
    ASSERT_TRUE(p > 0) << l[0] << " " << l[1] << " " << l[2];
    const double exact = CGAL::to_double(CGAL::sqrt(p) / CORE::Expr(4));
    const Tri t = triangle(l[0], l[1], l[2]);
    const double kahan = t.face_area(Face_index(0u));
    const double s = (l[0] + l[1] + l[2]) / 2;
    const double naive = std::sqrt((std::max)(0.0, s * (s - l[0]) * (s - l[1]) * (s - l[2])));
    EXPECT_LE(relative_difference(kahan, exact), 1e-14) << l[0] << " " << l[1] << " " << l[2];
    EXPECT_DOUBLE_EQ(t.total_area(), kahan);
    worst_kahan = (std::max)(worst_kahan, relative_difference(kahan, exact));
    worst_naive = (std::max)(worst_naive, relative_difference(naive, exact));
  }
  // The exact oracle is sharp enough to see that naive Heron would fail on these inputs.
  EXPECT_GT(worst_naive, 1e-10);
  EXPECT_LT(worst_kahan, 1e-14);
}

TEST(IntrinsicGeometry, AreasOfAFlatMeshSumToTheCoordinateArea) {
  const Mesh_data m = jittered_flat_grid(6, 3);
  const Tri t = m.triangulation();
  EXPECT_NEAR(t.total_area(), 36.0, 1e-12);
  EXPECT_NEAR(t.total_area(), m.area(), 1e-12);
  const Mesh_data b = bumpy_grid(6);
  EXPECT_NEAR(b.triangulation().total_area(), b.area(), 1e-12);
}

TEST(IntrinsicGeometry, CornerAnglesOfEveryFaceSumToPi) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    // Random triangles including needles: a, b random, c strictly between |a-b| and a+b.
    const double a = std::exp(6 * u(rng) - 3), b = std::exp(6 * u(rng) - 3);
    const double s = u(rng);
    const double w = k % 3 == 0 ? 1e-9 : 1.0;  // some nearly flat ones
    const double c = std::abs(a - b) + (a + b - std::abs(a - b)) * (k % 2 ? w * s : 1 - w * s);
    if (!(c > std::abs(a - b) && c < a + b) || !IT::Filtered_intrinsic_traits::strict_triangle_inequality(a, b, c))
      continue;
    const Tri t = triangle(a, b, c);
    const Halfedge_index h = t.halfedge(Face_index(0u));
    const double sum = t.corner_angle(h) + t.corner_angle(t.next(h)) + t.corner_angle(t.prev(h));
    EXPECT_NEAR(sum, pi, 1e-13) << a << " " << b << " " << c;
    for (const Halfedge_index g : {h, t.next(h), t.prev(h)}) {
      EXPECT_GE(t.corner_angle(g), 0.0);
      EXPECT_DOUBLE_EQ(t.opposite_angle(g), t.corner_angle(t.next(g)));
    }
  }
}

TEST(IntrinsicGeometry, CornerAnglesAndCotanWeightsMatchTheCoordinates) {
  const Mesh_data m = bumpy_grid(5);
  const Tri t = m.triangulation();
  for (const Halfedge_index h : t.halfedges()) {
    if (t.complex().is_border(h)) {
      EXPECT_EQ(t.cotan(h), 0.0);
      continue;
    }
    const P3& p = m.points[t.target(h)];
    const P3& q = m.points[t.source(h)];
    const P3& r = m.points[t.target(t.next(h))];
    EXPECT_NEAR(t.corner_angle(h), coordinate_angle(p, q, r), 1e-12);
    // cot of the angle opposite h, at the apex r.
    EXPECT_NEAR(t.cotan(h), coordinate_cot(r, q, p), 1e-11);
  }
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    double expected = 0;
    for (const Halfedge_index g : {h, o})
      if (!t.complex().is_border(g))
        expected += coordinate_cot(m.points[t.target(t.next(g))], m.points[t.source(g)], m.points[t.target(g)]);
    EXPECT_NEAR(t.cotan_weight(e), expected / 2, 1e-11);
  }
}

TEST(IntrinsicGeometry, CircumradiusIsTheDistanceToCGALsCircumcenter) {
  const Mesh_data m = bumpy_grid(4);
  const Tri t = m.triangulation();
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    const P3 &a = m.points[t.source(h)], &b = m.points[t.target(h)], &c = m.points[t.target(t.next(h))];
    const double r = std::sqrt(CGAL::squared_distance(CGAL::circumcenter(a, b, c), a));
    EXPECT_LE(relative_difference(t.circumradius(f), r), 1e-12);
  }
}

TEST(IntrinsicGeometry, LayoutFaceReproducesTheSideLengthsCounterclockwise) {
  const Mesh_data m = bumpy_grid(4);
  const Tri t = m.triangulation();
  for (const Face_index f : t.faces()) {
    const auto p = t.layout_face(f);
    const auto l = t.side_lengths(f);
    EXPECT_EQ(p[0], P2(0, 0));
    EXPECT_EQ(p[1].y(), 0.0);
    EXPECT_GT(p[1].x(), 0.0);
    EXPECT_EQ(CGAL::orientation(p[0], p[1], p[2]), CGAL::LEFT_TURN);
    for (int k = 0; k < 3; ++k)
      EXPECT_LE(relative_difference(std::sqrt(CGAL::squared_distance(p[k], p[(k + 1) % 3])), l[k]), 1e-14);
    const Halfedge_index h = t.halfedge(f);
    EXPECT_DOUBLE_EQ(l[0], t.length(h));
    EXPECT_DOUBLE_EQ(l[1], t.length(t.next(h)));
    EXPECT_DOUBLE_EQ(l[2], t.length(t.prev(h)));
  }
}

TEST(IntrinsicGeometry, LayoutDiamondReproducesItsFiveLengths) {
  const Mesh_data m = bumpy_grid(4);
  const Tri t = m.triangulation();
  int diamonds = 0;
  for (const Edge_index e : t.edges()) {
    if (t.is_boundary(e)) continue;
    ++diamonds;
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const auto p = t.layout_diamond(e);
    const auto d = [&](int i, int j) { return std::sqrt(CGAL::squared_distance(p[i], p[j])); };
    EXPECT_EQ(p[0], P2(0, 0));
    EXPECT_EQ(p[1].y(), 0.0);
    EXPECT_GT(p[2].y(), 0.0);  // apex of face(halfedge(e)) above
    EXPECT_LT(p[3].y(), 0.0);  // the other apex below
    EXPECT_LE(relative_difference(d(0, 1), t.length(h)), 1e-14);
    EXPECT_LE(relative_difference(d(1, 2), t.length(t.next(h))), 1e-13);
    EXPECT_LE(relative_difference(d(2, 0), t.length(t.prev(h))), 1e-13);
    EXPECT_LE(relative_difference(d(0, 3), t.length(t.next(o))), 1e-13);
    EXPECT_LE(relative_difference(d(3, 1), t.length(t.prev(o))), 1e-13);
  }
  EXPECT_GT(diamonds, 20);
}

TEST(IntrinsicGeometry, AngleDefectsSumToTwoPiTimesEulerCharacteristicOnClosedSurfaces) {
  struct Case { Mesh_data m; long chi; };
  const std::vector<Case> cases = {{irregular_octahedron(), 2}, {torus(9, 7), 0}};
  for (const auto& c : cases) {
    const Tri t = c.m.triangulation();
    ASSERT_EQ(euler_characteristic(t.complex()), c.chi);
    double defects = 0;
    for (const Vertex_index v : t.vertices()) {
      EXPECT_FALSE(t.is_boundary(v));
      EXPECT_NEAR(t.angle_defect(v), 2 * pi - t.angle_sum(v), 1e-15);
      defects += t.angle_defect(v);
    }
    EXPECT_NEAR(defects, 2 * pi * double(c.chi), 1e-10);
  }
  // The torus has vertices of positive and of negative curvature.
  const Tri t = torus(9, 7).triangulation();
  double lo = 1, hi = -1;
  for (const Vertex_index v : t.vertices()) {
    lo = (std::min)(lo, t.angle_defect(v));
    hi = (std::max)(hi, t.angle_defect(v));
  }
  EXPECT_LT(lo, -0.01);
  EXPECT_GT(hi, 0.01);
  // The sphere of two triangles glued along all three edges (a Delta-complex).
  const Tri s(3, Faces{{0, 1, 2}, {0, 2, 1}}, Faces{{0, 1, 2}, {2, 1, 0}}, std::vector<double>{3.0, 4.0, 5.0});
  double sd = 0;
  for (const Vertex_index v : s.vertices()) sd += s.angle_defect(v);
  EXPECT_NEAR(sd, 4 * pi, 1e-12);
  // Edges 01 = 3, 12 = 4, 20 = 5: the right angle is at vertex 1, twice.
  EXPECT_NEAR(s.angle_sum(Vertex_index(1u)), pi, 1e-12);
}

TEST(IntrinsicGeometry, AngleDefectsOfADiskSumToTwoPiWithBoundaryTurningAngles) {
  for (const Mesh_data& m : {bumpy_grid(6), jittered_flat_grid(5, 1)}) {
    const Tri t = m.triangulation();
    double defects = 0;
    for (const Vertex_index v : t.vertices()) {
      if (t.is_boundary(v)) {
        EXPECT_NEAR(t.angle_defect(v), pi - t.angle_sum(v), 1e-15);
      }
      defects += t.angle_defect(v);
    }
    EXPECT_NEAR(defects, 2 * pi, 1e-10);
  }
}

TEST(IntrinsicGeometry, InteriorVerticesOfAFlatMeshHaveAngleSumTwoPi) {
  const Tri t = jittered_flat_grid(6, 5).triangulation();
  int corners = 0;
  for (const Vertex_index v : t.vertices()) {
    if (!t.is_boundary(v)) {
      EXPECT_NEAR(t.angle_sum(v), 2 * pi, 1e-12);
    } else if (std::abs(t.angle_sum(v) - pi / 2) < 1e-12) {
      ++corners;
    } else {
      EXPECT_NEAR(t.angle_sum(v), pi, 1e-12);  // straight boundary
    }
  }
  EXPECT_EQ(corners, 4);
}

// ===========================================================================
// Intrinsic_triangulation: flips
// ===========================================================================

TEST(IntrinsicFlip, FlipKeepsTheDiamondAreaAndTheNewLengthIsTheDistanceBetweenTheApices) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int flipped = 0;
  for (int k = 0; k < 200; ++k) {
    // A random quadrilateral 0, 1, 2, 3 counterclockwise around the origin, cut by the diagonal 0-2.
    const double r[4] = {1 + 0.9 * u(rng), 1 + 0.9 * u(rng), 1 + 0.9 * u(rng), 1 + 0.9 * u(rng)};
    const double t0 = 0.2 * u(rng);
    Mesh_data m;
    for (int i = 0; i < 4; ++i) {
      const double ang = t0 + i * pi / 2 + 0.4 * u(rng);
      m.points.emplace_back(r[i] * std::cos(ang), r[i] * std::sin(ang), 0.0);
    }
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    Tri t = m.triangulation();
    const Edge_index e = find_edge(t, 0, 2);
    ASSERT_TRUE(e.is_valid());
    const double area = t.total_area();
    const auto left = [&](int i, int j, int k) {
      return CGAL::orientation(P2(m.points[i].x(), m.points[i].y()), P2(m.points[j].x(), m.points[j].y()),
                               P2(m.points[k].x(), m.points[k].y())) == CGAL::LEFT_TURN;
    };
    if (!left(0, 1, 2) || !left(0, 2, 3)) continue;  // the two faces must be a flat, unfolded diamond
    const bool convex = left(1, 2, 3) && left(3, 0, 1);  // corners at the ends of the diagonal 0-2
    if (!convex) {
      EXPECT_EQ(t.flip(e), Flip_status::not_strictly_convex);
      continue;
    }
    ASSERT_EQ(t.flip(e), Flip_status::flipped);
    ++flipped;
    EXPECT_EQ(t.check_validity(), "");
    EXPECT_EQ(sorted_endpoints(t, e), upair(1, 3));
    EXPECT_LE(relative_difference(t.length(e), m.length(1, 3)), 1e-14);
    EXPECT_LE(relative_difference(t.total_area(), area), 1e-14);
    // The four sides are untouched.
    for (const auto& [i, j] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}})
      EXPECT_EQ(t.length(find_edge(t, i, j)), m.length(i, j));
  }
  EXPECT_GT(flipped, 100);
}

// The angle opposite side a in a triangle of sides a, b, c (law of cosines, independent of the code).
double law_of_cosines_angle(double a, double b, double c) { return std::acos((b * b + c * c - a * a) / (2 * b * c)); }

TEST(IntrinsicFlip, FlippingTwiceRestoresTheDiagonalOfAWellConditionedDiamond) {
  // Flipping back recomputes the old diagonal from the rounded new one. When a corner of the
  // diamond at an end of the old diagonal is close to pi, the new diagonal passes close to that
  // vertex and recovering the old one is ill-conditioned; those diamonds are skipped.
  const Mesh_data m = bumpy_grid(5);
  Tri t = m.triangulation();
  int n = 0, ill_conditioned = 0;
  for (const Edge_index e : t.edges()) {
    const auto before = endpoints(t, e);
    const double l = t.length(e);
    if (t.is_boundary(e)) continue;
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const double ab = l, bc = t.length(t.next(h)), ca = t.length(t.prev(h)), ad = t.length(t.next(o)),
                 db = t.length(t.prev(o));
    const double corner_a = law_of_cosines_angle(bc, ab, ca) + law_of_cosines_angle(db, ab, ad);
    const double corner_b = law_of_cosines_angle(ca, ab, bc) + law_of_cosines_angle(ad, ab, db);
    if ((std::max)(corner_a, corner_b) > pi - 0.01) {
      ++ill_conditioned;
      continue;
    }
    if (t.flip(e) != Flip_status::flipped) continue;
    ++n;
    ASSERT_EQ(t.flip(e), Flip_status::flipped);
    const auto after = endpoints(t, e);
    EXPECT_EQ(upair(before.first, before.second), upair(after.first, after.second));
    EXPECT_LE(relative_difference(t.length(e), l), 1e-13);
  }
  EXPECT_GT(n, 30);
  EXPECT_GT(ill_conditioned, 0);
  EXPECT_EQ(t.check_validity(), "");
}

TEST(IntrinsicFlip, RefusesABoundaryEdge) {
  Tri t = flat_grid(2, 2).triangulation();
  for (const Edge_index e : t.edges()) {
    if (!t.is_boundary(e)) continue;
    EXPECT_EQ(t.flip_status(e), Flip_status::boundary);
    EXPECT_FALSE(t.can_flip(e));
    const auto before = endpoints(t, e);
    EXPECT_EQ(t.flip(e), Flip_status::boundary);
    EXPECT_EQ(endpoints(t, e), before);
  }
}

TEST(IntrinsicFlip, RefusesAConstrainedEdge) {
  Tri t = flat_grid(2, 2).triangulation();
  const Edge_index e = find_edge(t, 0, 4);  // a diagonal of the first square
  ASSERT_TRUE(e.is_valid());
  ASSERT_TRUE(t.can_flip(e));
  t.set_constrained(e, true);
  EXPECT_TRUE(t.is_constrained(e));
  EXPECT_EQ(t.flip(e), Flip_status::constrained);
  EXPECT_EQ(sorted_endpoints(t, e), upair(0, 4));
  t.set_constrained(e, false);
  EXPECT_EQ(t.flip(e), Flip_status::flipped);
}

TEST(IntrinsicFlip, RefusesAnEdgeWhoseTwoSidesAreInOneFace) {
  // The folded triangle (0,0,1): e1 joins the degree-one vertex 1 to 0, both sides in face 0.
  Tri t(2, Faces{{0, 0, 1}}, Faces{{0, 1, 1}}, std::vector<double>{1.0, 2.0});
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_FALSE(t.is_boundary(Edge_index(1u)));
  EXPECT_EQ(t.flip(Edge_index(1u)), Flip_status::degree_one);
  EXPECT_EQ(t.flip(Edge_index(0u)), Flip_status::boundary);
  EXPECT_STREQ(IT::to_string(Flip_status::degree_one), "an endpoint has degree one");
  // The cone is flat except at its apex: area of the 1-2-2 triangle.
  EXPECT_NEAR(t.total_area(), std::sqrt(15.0) / 4, 1e-15);
}

TEST(IntrinsicFlip, RefusesANonConvexDiamond) {
  Mesh_data m;
  m.points = {P3(0, 0, 0), P3(1, 0, 0), P3(0.5, 1, 0), P3(-1, -0.1, 0)};  // reflex at vertex 0
  m.faces = {{0, 1, 2}, {1, 0, 3}};
  Tri t = m.triangulation();
  const Edge_index e = find_edge(t, 0, 1);
  EXPECT_FALSE(t.is_strictly_convex(e));
  EXPECT_EQ(t.flip(e), Flip_status::not_strictly_convex);
  EXPECT_EQ(sorted_endpoints(t, e), upair(0, 1));
  EXPECT_STREQ(IT::to_string(Flip_status::not_strictly_convex), "the diamond is not strictly convex");
}

TEST(IntrinsicFlip, ExactTraitsRefuseADiamondWithAStraightCorner) {
  // a=(0,0), b=(2,0), c=(1,1), d=(-1,-1): c, a and d are collinear, the corner at a is exactly pi.
  // Faces (a,b,c) with sides 2, sqrt 2, sqrt 2 and (b,a,d) with sides 2, sqrt 2, sqrt 10.
  const Exact_tri::FT s2 = CGAL::sqrt(Exact_tri::FT(2));
  Exact_tri t(std::vector<std::array<int, 3>>{{0, 1, 2}, {1, 0, 3}},
              std::vector<std::array<Exact_tri::FT, 3>>{{Exact_tri::FT(2), s2, s2}, {Exact_tri::FT(2), s2, CGAL::sqrt(Exact_tri::FT(10))}});
  const Edge_index e = find_edge(t, 0, 1);
  EXPECT_FALSE(t.is_strictly_convex(e));
  EXPECT_EQ(t.flip(e), Flip_status::not_strictly_convex);
  // Moving d to (-1,-1.1) makes the diamond strictly convex: |ad|^2 = 2.21, |bd|^2 = 10.21.
  Exact_tri u(std::vector<std::array<int, 3>>{{0, 1, 2}, {1, 0, 3}},
              std::vector<std::array<Exact_tri::FT, 3>>{{Exact_tri::FT(2), s2, s2},
                                                     {Exact_tri::FT(2), CGAL::sqrt(Exact_tri::FT(221) / Exact_tri::FT(100)),
                                                      CGAL::sqrt(Exact_tri::FT(1021) / Exact_tri::FT(100))}});
  EXPECT_EQ(u.flip(find_edge(u, 0, 1)), Flip_status::flipped);
}

// ===========================================================================
// Intrinsic_triangulation: insertion, splits, removal
// ===========================================================================

TEST(IntrinsicInsertion, InsertInFaceKeepsTheAreaAndTheAngleSumsAndGivesCoordinateDistances) {
  const Mesh_data m = bumpy_grid(4);
  Tri t = m.triangulation();
  const double area = t.total_area();
  std::vector<double> sums;
  for (const Vertex_index v : t.vertices()) sums.push_back(t.angle_sum(v));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  const size_type n0 = t.number_of_vertices();
  // One insertion in each of ten distinct input faces, checked against the point in 3D.
  for (size_type k = 0; k < 10; ++k) {
    const Face_index f(3 * k);
    const Halfedge_index h = t.halfedge(f);
    const std::array<double, 3> b{u(rng), u(rng), u(rng)};
    const double s = b[0] + b[1] + b[2];
    const std::array<int, 3> c{int(t.source(h)), int(t.target(h)), int(t.target(t.next(h)))};
    const P3 p = CGAL::barycenter(m.points[c[0]], b[0] / s, m.points[c[1]], b[1] / s, m.points[c[2]], b[2] / s);
    const Vertex_index v = t.insert_in_face(f, b);
    EXPECT_FALSE(t.is_input_vertex(v));
    EXPECT_EQ(t.degree(v), 3u);
    EXPECT_NEAR(t.angle_sum(v), 2 * pi, 1e-12);
    const Halfedge_index in0 = t.halfedge(v);
    Halfedge_index g = in0;
    do {
      EXPECT_NEAR(t.length(g), std::sqrt(CGAL::squared_distance(p, m.points[t.source(g)])), 1e-13);
      g = t.complex().next_around_target(g);
    } while (g != in0);
  }
  // More insertions anywhere, also in faces of inserted vertices.
  for (int k = 0; k < 30; ++k) {
    const Face_index f(size_type(rng() % t.complex().face_capacity()));
    t.insert_in_face(f, {u(rng), u(rng), u(rng)});
  }
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(t.number_of_vertices(), n0 + 40);
  EXPECT_LE(relative_difference(t.total_area(), area), 1e-13);
  for (const Vertex_index v : t.vertices()) {
    if (t.is_input_vertex(v)) {
      EXPECT_NEAR(t.angle_sum(v), sums[v], 1e-11);
    } else {
      EXPECT_NEAR(t.angle_sum(v), 2 * pi, 1e-11);
    }
  }
}

TEST(IntrinsicInsertion, SplittingAnInteriorEdgeGivesAFlatVertexAtTheCoordinateDistances) {
  const Mesh_data m = jittered_flat_grid(4, 2);
  Tri t = m.triangulation();
  const double area = t.total_area();
  int splits = 0;
  for (const Edge_index e : std::vector<Edge_index>(t.edges().begin(), t.edges().end())) {
    if (t.is_boundary(e) || splits == 8) continue;
    const Halfedge_index h = t.halfedge(e);
    const int a = int(t.source(h)), b = int(t.target(h));
    // Only where every vertex of the diamond is an input vertex (the coordinate oracle).
    if (!t.is_input_vertex(Vertex_index(size_type(a))) || !t.is_input_vertex(Vertex_index(size_type(b))) ||
        !t.is_input_vertex(t.target(t.next(h))) || !t.is_input_vertex(t.target(t.next(t.opposite(h)))))
      continue;
    const double s = 0.3;
    const P3 p = CGAL::barycenter(m.points[a], 1 - s, m.points[b], s);
    const Vertex_index v = t.split_edge(h, s);
    ++splits;
    EXPECT_EQ(t.degree(v), 4u);
    EXPECT_NEAR(t.angle_sum(v), 2 * pi, 1e-12);
    const Halfedge_index in0 = t.halfedge(v);
    Halfedge_index g = in0;
    do {
      EXPECT_NEAR(t.length(g), std::sqrt(CGAL::squared_distance(p, m.points[t.source(g)])), 1e-13);
      g = t.complex().next_around_target(g);
    } while (g != in0);
  }
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_LE(relative_difference(t.total_area(), area), 1e-13);
}

TEST(IntrinsicInsertion, SplittingABoundaryEdgeGivesAStraightBoundaryVertex) {
  const Mesh_data m = bumpy_grid(3);
  for (const bool from_border_side : {false, true}) {
    Tri t = m.triangulation();
    const double area = t.total_area();
    const Edge_index e = find_edge(t, 0, 1);
    ASSERT_TRUE(t.is_boundary(e));
    Halfedge_index h = t.halfedge(e);
    if (t.complex().is_border(h) != from_border_side) h = t.opposite(h);
    const int a = int(t.source(h)), b = int(t.target(h));
    const P3 p = CGAL::barycenter(m.points[a], 0.75, m.points[b], 0.25);
    const Vertex_index v = t.split_edge(h, 0.25);
    EXPECT_TRUE(t.is_boundary(v));
    EXPECT_EQ(t.degree(v), 3u);
    EXPECT_NEAR(t.angle_sum(v), pi, 1e-12);
    EXPECT_NEAR(t.angle_defect(v), 0.0, 1e-12);
    EXPECT_NEAR(t.length(find_edge(t, a, int(v))), std::sqrt(CGAL::squared_distance(p, m.points[a])), 1e-14);
    EXPECT_NEAR(t.length(find_edge(t, b, int(v))), std::sqrt(CGAL::squared_distance(p, m.points[b])), 1e-14);
    EXPECT_EQ(t.check_validity(), "");
    EXPECT_LE(relative_difference(t.total_area(), area), 1e-14);
  }
}

TEST(IntrinsicInsertion, SplittingAConstrainedEdgeKeepsBothHalvesConstrained) {
  Tri t = flat_grid(2, 2).triangulation();
  const Edge_index e = find_edge(t, 1, 4);
  ASSERT_TRUE(e.is_valid());
  t.set_constrained(e, true);
  const Vertex_index v = t.split_edge(t.halfedge(e), 0.5);
  int constrained = 0;
  for (const Edge_index g : t.edges()) {
    const auto [a, b] = endpoints(t, g);
    const bool half = (a == int(v) || b == int(v)) && (a == 1 || b == 1 || a == 4 || b == 4);
    EXPECT_EQ(t.is_constrained(g), half) << a << "-" << b;
    constrained += t.is_constrained(g) ? 1 : 0;
  }
  EXPECT_EQ(constrained, 2);
}

TEST(IntrinsicInsertion, RejectsNonPositiveBarycentricCoordinatesAndParametersOutsideTheOpenInterval) {
  Tri t = flat_grid(1, 1).triangulation();
  EXPECT_THROW(t.insert_in_face(Face_index(0u), {1.0, 0.0, 1.0}), IT::Invalid_argument);
  EXPECT_THROW(t.insert_in_face(Face_index(0u), {1.0, -1.0, 1.0}), IT::Invalid_argument);
  const Halfedge_index h = t.halfedge(Face_index(0u));
  EXPECT_THROW(t.split_edge(h, 0.0), IT::Invalid_argument);
  EXPECT_THROW(t.split_edge(h, 1.0), IT::Invalid_argument);
  EXPECT_THROW(t.split_edge(h, -0.5), IT::Invalid_argument);
  EXPECT_EQ(t.number_of_vertices(), 4u);
  EXPECT_EQ(t.check_validity(), "");
  // An edge whose two sides are in one face (the folded triangle) cannot be split.
  Tri folded(2, Faces{{0, 0, 1}}, Faces{{0, 1, 1}}, std::vector<double>{1.0, 2.0});
  EXPECT_THROW(folded.split_edge(folded.halfedge(Edge_index(1u)), 0.5), IT::Invalid_argument);
  EXPECT_NO_THROW(folded.split_edge(folded.halfedge(Edge_index(0u)), 0.5));  // the loop on the boundary
  EXPECT_EQ(folded.check_validity(), "");
  EXPECT_NEAR(folded.total_area(), std::sqrt(15.0) / 4, 1e-15);
}

TEST(IntrinsicInsertion, RemovingInsertedVerticesRestoresTheCountsAndTheArea) {
  const Mesh_data m = bumpy_grid(5);
  Tri t = m.triangulation();
  const double area = t.total_area();
  const size_type nv = t.number_of_vertices(), ne = t.number_of_edges(), nf = t.number_of_faces();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<Vertex_index> inserted;
  for (int k = 0; k < 12; ++k) inserted.push_back(t.insert_in_face(Face_index(size_type(3 * k)), {u(rng), u(rng), u(rng)}));
  // Interior and boundary edge splits.
  inserted.push_back(t.split_edge(t.halfedge(find_edge(t, 0, 1)), 0.4));
  for (const Edge_index e : t.edges())
    if (!t.is_boundary(e) && t.is_input_vertex(t.source(t.halfedge(e))) && t.is_input_vertex(t.target(t.halfedge(e)))) {
      inserted.push_back(t.split_edge(t.halfedge(e), 0.6));
      break;
    }
  t.flip_to_Delaunay();  // inserted vertices now have various degrees
  EXPECT_EQ(t.check_validity(), "");
  std::size_t removed = 0;
  for (const Vertex_index v : inserted) {
    const bool ok = t.remove_vertex(v);
    EXPECT_TRUE(ok) << "vertex " << v << " of degree " << t.degree(v);
    if (ok) ++removed;
    ASSERT_EQ(t.check_validity(), "");
  }
  EXPECT_EQ(removed, inserted.size());
  EXPECT_EQ(t.number_of_vertices(), nv);
  EXPECT_EQ(t.number_of_edges(), ne);
  EXPECT_EQ(t.number_of_faces(), nf);
  EXPECT_LE(relative_difference(t.total_area(), area), 1e-12);
  for (const Vertex_index v : t.vertices()) EXPECT_TRUE(t.is_input_vertex(v));
}

TEST(IntrinsicInsertion, RemovingAStraightBoundaryVertexJoinsItsTwoBoundaryEdgesExactly) {
  // With exact lengths the last flip at a split boundary vertex is refused (its corner is exactly
  // pi), so the vertex is removed by joining its boundary edges: the input lengths come back exactly.
  using Q = Exact_tri::FT;
  Exact_tri t(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
              std::vector<std::array<Q, 3>>{{Q(3), Q(4), Q(5)}, {Q(5), Q(3), Q(4)}});  // the 3 x 4 rectangle
  const Q area = t.face_area(Face_index(0u)) + t.face_area(Face_index(1u));
  const Edge_index e01 = find_edge(t, 0, 1);
  const Vertex_index v = t.split_edge(t.halfedge(e01), Q(1) / Q(3));
  ASSERT_TRUE(t.is_boundary(v));
  EXPECT_TRUE(t.remove_vertex(v));
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(t.number_of_vertices(), 4u);
  EXPECT_EQ(t.number_of_edges(), 5u);
  EXPECT_EQ(t.number_of_faces(), 2u);
  const Edge_index joined = find_edge(t, 0, 1);
  ASSERT_TRUE(joined.is_valid());
  EXPECT_TRUE(t.is_boundary(joined));
  EXPECT_TRUE(t.length(joined) == Q(3));
  Q after(0);
  for (const Face_index f : t.faces()) after = after + t.face_area(f);  // face indices may have changed
  EXPECT_TRUE(after == area);
  // In double, the same removal restores the lengths up to rounding.
  Tri d(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
        std::vector<std::array<double, 3>>{{3.0, 4.0, 5.0}, {5.0, 3.0, 4.0}});
  const Vertex_index dv = d.split_edge(d.halfedge(find_edge(d, 0, 1)), 0.25);
  EXPECT_TRUE(d.remove_vertex(dv));
  EXPECT_EQ(d.check_validity(), "");
  EXPECT_NEAR(d.length(find_edge(d, 0, 1)), 3.0, 1e-15);
  EXPECT_NEAR(d.total_area(), 12.0, 1e-14);
}

TEST(IntrinsicInsertion, ExactTraitsGiveEverySubFaceItsExactCoordinateArea) {
  // The triangle (0,0), (4,0), (1,3), with exact (algebraic) side lengths 4, sqrt 18, sqrt 10.
  using Q = Exact_tri::FT;
  using QP = std::array<Q, 2>;
  std::vector<QP> pos{{Q(0), Q(0)}, {Q(4), Q(0)}, {Q(1), Q(3)}};
  Exact_tri t(std::vector<std::array<int, 3>>{{0, 1, 2}},
              std::vector<std::array<Q, 3>>{{Q(4), CGAL::sqrt(Q(18)), CGAL::sqrt(Q(10))}});
  EXPECT_TRUE(t.face_area(Face_index(0u)) == Q(6));
  // Barycentric (1,2,3)/6: the point (11/6, 3/2).
  const Vertex_index v = t.insert_in_face(Face_index(0u), {Q(1), Q(2), Q(3)});
  pos.push_back({Q(11) / Q(6), Q(3) / Q(2)});
  // Split the edge from vertex 1 to v at 1/3 from its source.
  const Edge_index e = find_edge(t, 1, int(v));
  const Halfedge_index h = t.halfedge(e);
  const QP& ps = pos[t.source(h)];
  const QP& pt = pos[t.target(h)];
  const Vertex_index w = t.split_edge(h, Q(1) / Q(3));
  pos.push_back({ps[0] + (pt[0] - ps[0]) / Q(3), ps[1] + (pt[1] - ps[1]) / Q(3)});
  ASSERT_EQ(w.idx(), 4u);
  ASSERT_EQ(t.number_of_faces(), 5u);
  // Every face's area, from its exact lengths, equals the area of its rational coordinates;
  // every edge's squared length equals its squared coordinate distance.
  for (const Face_index f : t.faces()) {
    const Halfedge_index g = t.halfedge(f);
    const QP &a = pos[t.source(g)], &b = pos[t.target(g)], &c = pos[t.target(t.next(g))];
    const Q twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_TRUE(twice > Q(0));  // counterclockwise
    EXPECT_TRUE(t.face_area(f) == twice / Q(2)) << "face " << f << ": " << CGAL::to_double(t.face_area(f));
  }
  for (const Edge_index g : t.edges()) {
    const auto [i, j] = endpoints(t, g);
    const Q dx = pos[i][0] - pos[j][0], dy = pos[i][1] - pos[j][1];
    EXPECT_TRUE(t.length(g) * t.length(g) == dx * dx + dy * dy) << i << "-" << j;
  }
}

// ===========================================================================
// Input checks and mollification
// ===========================================================================

TEST(IntrinsicValidation, StrictCheckRejectsAFaceViolatingTheStrictTriangleInequality) {
  EXPECT_THROW(triangle(1.0, 1.0, 2.0), IT::Invalid_geometry);
  EXPECT_THROW(triangle(1.0, 1.0, 3.0), IT::Invalid_geometry);
  // Decided exactly: 0.1 + 0.2 (the doubles) exceeds 0.30000000000000004 by less than one ulp.
  const double a = 0.1, b = 0.2, c = 0.1 + 0.2;
  const bool strictly = CORE::Expr(a) + CORE::Expr(b) > CORE::Expr(c);
  if (strictly) {
    EXPECT_NO_THROW(triangle(a, b, c));
  } else {
    EXPECT_THROW(triangle(a, b, c), IT::Invalid_geometry);
  }
  EXPECT_NO_THROW(triangle(1.0, 1.0, 2.0, Geometry_check::allow_degenerate_faces));
}

TEST(IntrinsicValidation, ZeroNaNAndInfiniteLengthsAreRejectedEvenWhenDegenerateFacesAreAllowed) {
  for (const Geometry_check check : {Geometry_check::strict, Geometry_check::allow_degenerate_faces}) {
    EXPECT_THROW(triangle(1.0, 1.0, 0.0, check), IT::Invalid_geometry);
    EXPECT_THROW(triangle(1.0, -1.0, 1.0, check), IT::Invalid_geometry);
    EXPECT_THROW(triangle(1.0, std::numeric_limits<double>::quiet_NaN(), 1.0, check), IT::Invalid_geometry);
    EXPECT_THROW(triangle(std::numeric_limits<double>::infinity(), 1.0, 1.0, check), IT::Invalid_geometry);
  }
}

TEST(IntrinsicValidation, LengthsOutsideTheSupportedWindowAreRefusedWithTheAdviceToRescale) {
  // Beyond 2^-200 .. 2^200 a product of four lengths over- or underflows in
  // the double models' predicates: such an input is refused, by every model,
  // whatever the check, and the message says how to go on.
  const auto refused = [](auto make) {
    try {
      make();
    } catch (const IT::Invalid_geometry& e) {
      return std::string(e.what()).find("rescale the input by a power of two") != std::string::npos;
    }
    return false;
  };
  for (const Geometry_check check : {Geometry_check::strict, Geometry_check::allow_degenerate_faces})
    for (const double s : {0x1p-201, 0x1p-400, 0x1p201, 0x1p900, std::numeric_limits<double>::denorm_min()}) {
      EXPECT_TRUE(refused([&] { return triangle(s, s, s, check); })) << s;
      EXPECT_TRUE(refused([&] { return triangle(s, 1.5 * s, 2 * s, check); })) << s;
      EXPECT_TRUE(refused([&] {
        return Exact_tri(std::vector<std::array<int, 3>>{{0, 1, 2}},
                         std::vector<std::array<double, 3>>{{s, s, s}}, check);
      })) << s;
    }
  // One edge outside in a mesh of ordinary ones.
  EXPECT_TRUE(refused([] {
    return Tri(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
               std::vector<std::array<double, 3>>{{1, 1, 1}, {1, 1, 0x1p-210}});
  }));
  // The window's ends are accepted, and the predicates decide there as at scale 1.
  for (const double s : {0x1p-200, 0x1p199}) {
    Tri t(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
          std::vector<std::array<double, 3>>{{s, s, 1.9 * s}, {1.9 * s, s, s}});
    Tri unit(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
             std::vector<std::array<double, 3>>{{1, 1, 1.9}, {1.9, 1, 1}});
    EXPECT_EQ(t.number_of_non_Delaunay_edges(), 1u);
    EXPECT_EQ(t.flip_to_Delaunay(), unit.flip_to_Delaunay());
    for (const Edge_index e : t.edges()) EXPECT_EQ(t.length(e) / s, unit.length(e)) << s;
  }
}

TEST(IntrinsicFlips, AFlipNeverLeavesAFaceThinnerThanADoubleCanRepresent) {
  // Two needles of sides 1e34 and 1e-8 (a binary STL found by fuzzing): the
  // flipped diagonal rounded to double made a new face violate the strict
  // triangle inequality. Every kernel now ends with valid faces, or refuses
  // the flip with Invalid_geometry.
  const std::array<std::array<double, 3>, 4> p = {{{7.681846387076256e+31, 5.837875183267727e-10, 1.8593938618228926e+34},
                                                   {5.827605065178432e-10, 5.827621163412289e-10, 5.027391836165407e-10},
                                                   {1.3563127992606555e-19, 7.681846387076256e+31, 7.271675265012815e+31},
                                                   {9.340600293228363e-09, 5.827600624286333e-10, 1.3577024626897446e-19}}};
  const auto d = [&](int i, int j) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (p[i][k] - p[j][k]) * (p[i][k] - p[j][k]);
    return std::sqrt(s);
  };
  const std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {1, 0, 3}};
  std::vector<std::array<double, 3>> sides;
  for (const auto& f : faces) sides.push_back({d(f[0], f[1]), d(f[1], f[2]), d(f[2], f[0])});
  const auto run = [&](auto tag, bool exact_predicates) {
    using T = IT::Intrinsic_triangulation<decltype(tag)>;
    // 1e34 + 1e-8 rounds to 1e34: plain double predicates find the input's needle degenerate.
    try {
      (void)T(faces, sides);
    } catch (const IT::Invalid_geometry& e) {
      EXPECT_FALSE(exact_predicates) << e.what();
      return;
    }
    try {
      T t(faces, sides);
      for (const Edge_index e : t.edges())
        if (t.can_flip(e)) t.flip(e);
      EXPECT_EQ(t.check_validity(), "") << decltype(tag)::name();
      t.flip_to_Delaunay();
      EXPECT_EQ(t.check_validity(), "") << decltype(tag)::name();
    } catch (const IT::Invalid_geometry& e) {
      EXPECT_NE(std::string(e.what()).find("thinner than a double can represent"), std::string::npos) << e.what();
    }
  };
  run(IT::Filtered_intrinsic_traits{}, true);
  run(IT::Double_intrinsic_traits{}, false);
}

TEST(IntrinsicValidation, TheTwoSidesOfAnEdgeMustHaveTheSameLength) {
  EXPECT_THROW(Tri(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}},
                   std::vector<std::array<double, 3>>{{1, 1, 1.4}, {1.5, 1, 1}}),
               IT::Invalid_geometry);
  EXPECT_THROW(Tri(std::vector<std::array<int, 3>>{{0, 1, 1}}, std::vector<std::array<double, 3>>{{1, 1, 1}}),
               IT::Invalid_connectivity);
  EXPECT_THROW(Tri(std::vector<std::array<int, 3>>{{0, 1, -2}}, std::vector<std::array<double, 3>>{{1, 1, 1}}),
               IT::Invalid_connectivity);
}

TEST(IntrinsicValidation, MollifyReturnsZeroAndChangesNothingOnAGoodMesh) {
  Tri t = bumpy_grid(4).triangulation();
  const std::vector<double> before = t.lengths();
  EXPECT_EQ(t.mollify(), 0.0);
  EXPECT_EQ(t.lengths(), before);
}

TEST(IntrinsicValidation, MollifyAddsTheSmallestEpsilonMakingEveryCornerValid) {
  // A flat square whose diagonal is too long: faces (0,1,2) and (0,2,3) with |02| = 2 = |01| + |12|.
  const std::vector<double> lengths{1.0, 1.0, 2.0, 1.0, 1.0};
  Tri t(4, Faces{{0, 1, 2}, {0, 2, 3}}, Faces{{0, 1, 2}, {2, 3, 4}}, lengths, Geometry_check::allow_degenerate_faces);
  EXPECT_FALSE(t.is_valid());
  const double relative_delta = 1e-4;
  const double delta = relative_delta * (6.0 / 5.0);  // relative to the mean length
  // Independent oracle: the worst corner has l01 + l12 - l02 = 0, so epsilon = delta - 0.
  const double eps = t.mollify(relative_delta);
  EXPECT_NEAR(eps, delta, 1e-15);
  EXPECT_TRUE(t.is_valid()) << t.check_validity();
  for (const Face_index f : t.faces()) {
    const auto l = t.side_lengths(f);
    for (int k = 0; k < 3; ++k) EXPECT_GE(l[k] + l[(k + 1) % 3] - l[(k + 2) % 3], delta * (1 - 1e-9));
  }
  for (const Edge_index e : t.edges()) EXPECT_NEAR(t.length(e), lengths[e.idx()] + eps, 1e-15);
  EXPECT_GT(t.total_area(), 0.0);
  EXPECT_THROW(t.mollify(0.0), IT::Invalid_argument);
  EXPECT_THROW(t.mollify(-1.0), IT::Invalid_argument);
  EXPECT_THROW(t.mollify(std::numeric_limits<double>::quiet_NaN()), IT::Invalid_argument);
}

TEST(IntrinsicValidation, MollifyRepairsAMeshWithAnInvertedFace) {
  // A triangle inequality violated by a wide margin: 1, 1, 2.5.
  Tri t = triangle(1.0, 1.0, 2.5, Geometry_check::allow_degenerate_faces);
  const double eps = t.mollify();
  const double mean = 4.5 / 3;
  EXPECT_NEAR(eps, 0.5 + 1e-5 * mean, 1e-14);
  EXPECT_TRUE(t.is_valid());
}

TEST(IntrinsicValidation, MollifyRefusesADeltaThatMakesTheLengthsOverflowAndChangesNothing) {
  Tri t = triangle(1.0, 1.0, 2.5, Geometry_check::allow_degenerate_faces);
  const std::vector<double> before = t.lengths();
  // delta = 1e300 times the mean length: the mollified lengths' squares overflow double.
  EXPECT_THROW(t.mollify(1e300), IT::Invalid_argument);
  EXPECT_EQ(t.lengths(), before);
  EXPECT_THROW(t.mollify(std::numeric_limits<double>::max()), IT::Invalid_argument);
  EXPECT_EQ(t.lengths(), before);
  const double eps = t.mollify(1.0);  // the largest delta the CLI accepts
  EXPECT_TRUE(std::isfinite(eps));
  EXPECT_TRUE(t.is_valid()) << t.check_validity();
  for (const Halfedge_index h : t.halfedges()) {
    if (t.face(h).is_valid()) {
      EXPECT_TRUE(std::isfinite(t.corner_angle(h)));
    }
  }
}

// ===========================================================================
// Laplacian
// ===========================================================================

Eigen::VectorXd vertex_function(const Tri& t, const Mesh_data& m, double a, double b, double c) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(t.complex().vertex_capacity());
  for (const Vertex_index v : t.vertices()) u[v] = a * m.points[v].x() + b * m.points[v].y() + c;
  return u;
}

TEST(Laplacian, IsSymmetricWithZeroRowSums) {
  for (const Mesh_data& m : {bumpy_grid(6), irregular_octahedron(), torus(8, 6)}) {
    const Tri t = m.triangulation();
    const Eigen::SparseMatrix<double> L = IT::cotan_Laplacian(t);
    ASSERT_EQ(L.rows(), Eigen::Index(m.points.size()));
    const Eigen::MatrixXd D(L);
    EXPECT_EQ((D - D.transpose()).norm(), 0.0);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(L.rows());
    EXPECT_LE((L * ones).cwiseAbs().maxCoeff(), 1e-12);
    // Positive semi-definite: u^T L u >= 0 for random u.
    std::mt19937 rng(1);
    std::normal_distribution<double> g;
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd u(L.rows());
      for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = g(rng);
      EXPECT_GE(u.dot(L * u), -1e-12);
    }
    // The diagonal is the sum of the cotan weights of the edges at each vertex (loops excluded).
    std::vector<double> diag(L.rows(), 0.0);
    for (const Edge_index e : t.edges()) {
      const auto [i, j] = endpoints(t, e);
      diag[i] += t.cotan_weight(e);
      diag[j] += t.cotan_weight(e);
    }
    for (Eigen::Index i = 0; i < L.rows(); ++i) EXPECT_NEAR(D(i, i), diag[i], 1e-12);
  }
}

// The Dirichlet energy of the piecewise-linear interpolant of u, face by face: each face laid
// out in the plane from its lengths (law of cosines), the gradient solved from the corner values.
double face_gradient_energy(const Tri& t, const Eigen::VectorXd& u) {
  double energy = 0;
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    const int i = int(t.source(h)), j = int(t.target(h)), k = int(t.target(t.next(h)));
    const double lij = t.length(h), ljk = t.length(t.next(h)), lki = t.length(t.prev(h));
    const double x = (lij * lij + lki * lki - ljk * ljk) / (2 * lij), y = std::sqrt(lki * lki - x * x);
    // g . (lij, 0) = u_j - u_i and g . (x, y) = u_k - u_i.
    const double gx = (u[j] - u[i]) / lij, gy = (u[k] - u[i] - gx * x) / y;
    energy += 0.5 * lij * y * (gx * gx + gy * gy);
  }
  return energy;
}

TEST(Laplacian, QuadraticFormIsTheDirichletEnergyAlsoOnDeltaComplexesWithLoopsAndMultipleEdges) {
  std::vector<Tri> cases;
  // A tetrahedron with a flipped edge (a double edge 2-3).
  const Mesh_data tet{{P3(0, 0, 0), P3(1.2, 0.1, 0), P3(0.3, 1.1, 0.2), P3(0.4, 0.3, 0.9)},
                      {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
  cases.push_back(tet.triangulation());
  ASSERT_EQ(cases.back().flip(find_edge(cases.back(), 0, 1)), Flip_status::flipped);
  // The sphere of two triangles glued along all three edges, flipped into a loop.
  cases.emplace_back(3, Faces{{0, 1, 2}, {0, 2, 1}}, Faces{{0, 1, 2}, {2, 1, 0}}, std::vector<double>{3.0, 3.5, 4.0});
  ASSERT_EQ(cases.back().flip(Edge_index(0u)), Flip_status::flipped);
  // The sphere of two folded triangles glued along a loop.
  cases.emplace_back(3, Faces{{0, 0, 1}, {0, 0, 2}}, Faces{{0, 1, 1}, {0, 2, 2}}, std::vector<double>{1.0, 1.5, 0.8});
  // A bumpy disk after inserting vertices and flipping to Delaunay.
  cases.push_back(bumpy_grid(4).triangulation());
  for (int k = 0; k < 5; ++k) cases.back().insert_in_face(Face_index(size_type(2 * k)), {1.0, 2.0, 1.5});
  cases.back().flip_to_Delaunay();
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (const Tri& t : cases) {
    ASSERT_EQ(t.check_validity(), "");
    const Eigen::SparseMatrix<double> L = IT::cotan_Laplacian(t);
    const Eigen::MatrixXd D(L);
    EXPECT_EQ((D - D.transpose()).norm(), 0.0);
    EXPECT_LE((L * Eigen::VectorXd::Ones(L.rows())).cwiseAbs().maxCoeff(), 1e-12);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd u(L.rows());
      for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = g(rng);
      const double e = face_gradient_energy(t, u);
      EXPECT_NEAR(u.dot(L * u), e, 1e-10 * (1 + e));
    }
  }
}

TEST(Laplacian, OffDiagonalEntriesAreNonPositiveOnAnIntrinsicDelaunayTriangulation) {
  for (const Mesh_data& m : {bumpy_grid(7), torus(10, 6), jittered_flat_grid(7, 4)}) {
    Tri t = m.triangulation();
    const auto max_off_diagonal = [](const Eigen::SparseMatrix<double>& L) {
      double mx = -1;
      for (int k = 0; k < L.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it)
          if (it.row() != it.col()) mx = (std::max)(mx, it.value());
      return mx;
    };
    EXPECT_GT(max_off_diagonal(IT::cotan_Laplacian(t)), 0.0);  // the input is not Delaunay
    EXPECT_GT(t.flip_to_Delaunay(), 0u);
    EXPECT_LE(max_off_diagonal(IT::cotan_Laplacian(t)), 1e-14);
  }
}

TEST(Laplacian, LumpedAndGalerkinMassMatricesTotalTheSurfaceArea) {
  for (const Mesh_data& m : {bumpy_grid(6), irregular_octahedron(), torus(8, 6)}) {
    Tri t = m.triangulation();
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::SparseMatrix<double> M = IT::lumped_mass_matrix(t), G = IT::Galerkin_mass_matrix(t);
      EXPECT_NEAR(M.sum(), m.area(), 1e-11);
      EXPECT_NEAR(G.sum(), m.area(), 1e-11);
      EXPECT_EQ(M.nonZeros(), Eigen::Index(t.number_of_vertices()));  // diagonal
      const Eigen::MatrixXd Gd(G);
      EXPECT_EQ((Gd - Gd.transpose()).norm(), 0.0);
      t.flip_to_Delaunay();  // intrinsic flips keep the area
    }
  }
}

TEST(Laplacian, DirichletEnergyOfALinearFunctionOnAFlatMeshIsAreaTimesGradientSquared) {
  const Mesh_data m = jittered_flat_grid(6, 9);
  Tri t = m.triangulation();
  const double a = 0.7, b = -1.3, c = 2.0;
  const double expected = 36.0 * (a * a + b * b);  // area of [0,6]^2 times |grad u|^2
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::SparseMatrix<double> L = IT::cotan_Laplacian(t);
    const Eigen::VectorXd u = vertex_function(t, m, a, b, c);
    EXPECT_NEAR(u.dot(L * u), expected, 1e-10);
    // A linear function is discrete harmonic at interior vertices of a flat mesh.
    const Eigen::VectorXd Lu = L * u;
    for (const Vertex_index v : t.vertices())
      if (!t.is_boundary(v)) {
        EXPECT_NEAR(Lu[v], 0.0, 1e-12);
      }
    ASSERT_GT(t.flip_to_Delaunay() + pass, 0u);  // the same energy on the intrinsic Delaunay triangulation
  }
}

} // namespace
