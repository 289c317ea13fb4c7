// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The tufted cover of a triangle soup and its Laplacian (Tufted_cover.h), on
// generated non-manifold soups, on the corpus's non-manifold files and on a
// closed manifold mesh, where the ordinary intrinsic Delaunay Laplacian of the
// mesh is the oracle.

#include <CGAL/Intrinsic_triangulations/IO/read_triangle_soup.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Tufted_cover.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using K = CGAL::Epick;
using Point = K::Point_3;
using Triangles = std::vector<std::array<std::size_t, 3>>;

namespace {

double max_abs(const Eigen::SparseMatrix<double>& A) {
  double m = 0;
  for (Eigen::Index c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) m = (std::max)(m, std::abs(it.value()));
  return m;
}

double soup_area(const std::vector<Point>& p, const Triangles& t) {
  double a = 0;
  for (const auto& f : t) a += std::sqrt(CGAL::to_double(CGAL::squared_area(p[f[0]], p[f[1]], p[f[2]])));
  return a;
}

// Every property the tufted Laplacian promises, and Gauss-Bonnet on the cover
// before and after the flips. Returns the cover, flipped.
IT::Tufted_cover<> check_tufted_cover(const std::vector<Point>& points, const Triangles& triangles,
                                      const std::string& what) {
  IT::Tufted_cover<> cover(points, triangles);
  auto& t = cover.triangulation();
  EXPECT_EQ(t.number_of_faces(), 2 * triangles.size()) << what;
  const auto gauss_bonnet = [&](const char* when) {
    double defect = 0;
    for (const auto v : t.vertices()) defect += t.angle_defect(v);
    const double chi = double(t.number_of_vertices()) - double(t.number_of_edges()) + double(t.number_of_faces());
    EXPECT_NEAR(defect, 2 * std::numbers::pi * chi, 1e-9 * double(t.number_of_vertices())) << what << " " << when;
  };
  for (const auto e : t.edges()) EXPECT_FALSE(t.is_boundary(e)) << what << ": the cover has a border";
  gauss_bonnet("before the flips");
  t.flip_to_Delaunay();
  gauss_bonnet("after the flips");
  double min_weight = 0;
  for (const auto e : t.edges()) min_weight = (std::min)(min_weight, t.cotan_weight(e));
  EXPECT_GE(min_weight, -1e-12) << what << ": a Delaunay cover edge has a negative cotan weight";

  const IT::Tufted_Laplacian_matrices m = IT::tufted_Laplacian(cover);
  const Eigen::Index n = Eigen::Index(points.size());
  EXPECT_EQ(m.L.rows(), n);
  EXPECT_EQ(m.M.cols(), n);
  const Eigen::SparseMatrix<double> Lt = m.L.transpose();
  const double scale = max_abs(m.L);
  EXPECT_LE(max_abs(m.L - Lt), 1e-14 * scale) << what << ": L is not symmetric";
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  EXPECT_LE((m.L * ones).cwiseAbs().maxCoeff(), 1e-12 * scale) << what << ": L 1 != 0";
  double max_off = -1;
  for (Eigen::Index c = 0; c < m.L.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m.L, c); it; ++it)
      if (it.row() != it.col()) max_off = (std::max)(max_off, it.value());
  EXPECT_LE(max_off, 1e-12 * scale) << what << ": a positive off-diagonal entry";
  for (Eigen::Index c = 0; c < m.M.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m.M, c); it; ++it) {
      EXPECT_EQ(it.row(), it.col()) << what << ": M is not diagonal";
      EXPECT_GT(it.value(), 0) << what;
    }
  const double area = soup_area(points, triangles);
  EXPECT_NEAR(m.M.sum(), area, 1e-10 * area) << what << ": the mass is not the area of the soup";
  return cover;
}

// k triangles on the edge from (0,0,0) to (0,0,1), their apexes at the given
// angles about the z axis; odd triangles run from b to a.
std::vector<Point> fin_points(const std::vector<double>& degrees) {
  std::vector<Point> p{Point(0, 0, 0), Point(0, 0, 1)};
  for (std::size_t i = 0; i < degrees.size(); ++i) {
    const double r = degrees[i] * std::numbers::pi / 180, radius = 1 + 0.25 * double(i);
    p.emplace_back(radius * std::cos(r), radius * std::sin(r), 0.3 + 0.1 * double(i));
  }
  return p;
}
Triangles fin_triangles(std::size_t k) {
  Triangles t;
  for (std::size_t i = 0; i < k; ++i)
    t.push_back(i % 2 == 0 ? std::array<std::size_t, 3>{0, 1, i + 2} : std::array<std::size_t, 3>{1, 0, i + 2});
  return t;
}

// The angle from fin t to fin u, counterclockwise about +z, in (0, 2 pi).
double wedge(const std::vector<Point>& p, std::size_t t, std::size_t u) {
  const auto angle = [&](std::size_t f) { return std::atan2(p[f + 2].y(), p[f + 2].x()); };
  double w = angle(u) - angle(t);
  while (w <= 0) w += 2 * std::numbers::pi;
  return w;
}

} // namespace

// Around an edge, the cover glues each triangle to its neighbour in the
// cyclic order about the edge, on the side facing it: measured from the face
// that runs a -> b (whose normal turns counterclockwise about a -> b) to the
// face glued to it, the wedges around the edge sum to one turn exactly when
// the order and the sides are right (a reversed or unsorted order gives more).
TEST(TuftedCover, TrianglesOnOneEdgeAreGluedInTheirCyclicOrder) {
  for (const std::vector<double>& degrees :
       {std::vector<double>{0, 120, 240}, {0, 10, 180, 190}, {190, 0, 180, 10, 95}, {30, 200}, {45}}) {
    const std::size_t k = degrees.size();
    const std::vector<Point> p = fin_points(degrees);
    const Triangles tri = fin_triangles(k);
    const IT::Tufted_cover<> cover(p, tri);
    const auto& t = cover.triangulation();
    // k triangles on one edge: the cover is a sphere with the k apexes, a and b.
    EXPECT_EQ(t.number_of_vertices(), k + 2);
    EXPECT_EQ(t.number_of_edges(), 3 * k);
    EXPECT_EQ(cover.number_of_non_manifold_edges(), k >= 3 ? 1u : 0u);
    EXPECT_EQ(cover.number_of_non_manifold_vertices(), k >= 3 ? 2u : 0u);
    EXPECT_EQ(cover.number_of_input_boundary_edges(), 2 * k + (k == 1 ? 1 : 0));
    double turn = 0;
    std::size_t glued = 0;
    for (const auto e : t.edges()) {
      if (cover.input_edge_of_built_edge(e) != std::array<IT::size_type, 2>{0, 1}) continue;
      IT::Halfedge_index h = t.halfedge(e);
      if (cover.input_vertex(t.source(h)) != 0) h = t.opposite(h);
      const std::size_t from = t.face(h).idx() / 2, to = t.face(t.opposite(h)).idx() / 2;
      turn += k == 1 ? 2 * std::numbers::pi : wedge(p, from, to);
      ++glued;
    }
    EXPECT_EQ(glued, k);
    EXPECT_NEAR(turn, 2 * std::numbers::pi, 1e-12) << k << " triangles";
    check_tufted_cover(p, tri, std::to_string(k) + " triangles on an edge");
  }
}

// Two cones with one apex: each cone, front and back glued along its rim, is
// a sphere with two tips over the apex: four cover vertices there.
TEST(TuftedCover, TwoConesTouchingAtATip) {
  std::vector<Point> p{Point(0, 0, 0)};
  Triangles tri;
  const std::size_t n = 7;
  for (int side : {1, -1}) {
    const std::size_t first = p.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * double(i) / double(n);
      p.emplace_back(std::cos(a), std::sin(a) * (side == 1 ? 1.0 : 0.5), side * (1.0 + 0.2 * double(i % 2)));
    }
    for (std::size_t i = 0; i < n; ++i) tri.push_back({0, first + i, first + (i + 1) % n});
  }
  const IT::Tufted_cover<> cover = check_tufted_cover(p, tri, "two cones");
  std::size_t at_apex = 0;
  for (const IT::size_type v : cover.input_vertices()) at_apex += v == 0;
  EXPECT_EQ(at_apex, 4u);
  EXPECT_EQ(cover.number_of_non_manifold_vertices(), 1u);
  EXPECT_EQ(cover.number_of_non_manifold_edges(), 0u);
  const auto& t = cover.triangulation();
  EXPECT_EQ(long(t.number_of_vertices()) - long(t.number_of_edges()) + long(t.number_of_faces()), 4);
}

// On a closed manifold mesh the cover is two copies of it: the tufted
// Laplacian is the ordinary intrinsic Delaunay Laplacian of the mesh.
TEST(TuftedCover, OnAClosedManifoldMeshItIsTheIntrinsicDelaunayLaplacian) {
  // A sheared torus (row j turned by j steps): every quad is split by its long diagonal.
  std::vector<Point> p;
  Triangles tri;
  const std::size_t nu = 30, nv = 7;
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t i = 0; i < nu; ++i) {
      const double u = 2 * std::numbers::pi * double(i + j) / double(nu);
      const double v = 2 * std::numbers::pi * double(j) / double(nv);
      p.emplace_back((1 + 0.4 * std::cos(v)) * std::cos(u), (1 + 0.4 * std::cos(v)) * std::sin(u), 0.4 * std::sin(v));
    }
  const auto id = [&](std::size_t i, std::size_t j) { return j * nu + i % nu; };
  // Row nv is row 0, whose vertex i + nv is at the place of (i, nv).
  const auto up = [&](std::size_t i, std::size_t j) { return j + 1 == nv ? id(i + nv, 0) : id(i, j + 1); };
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t i = 0; i < nu; ++i) {
      tri.push_back({id(i, j), id(i + 1, j), up(i + 1, j)});
      tri.push_back({id(i, j), up(i + 1, j), up(i, j)});
    }
  CGAL::Surface_mesh<Point> mesh;
  for (const Point& q : p) mesh.add_vertex(q);
  for (const auto& f : tri)
    ASSERT_TRUE(mesh.add_face(CGAL::SM_Vertex_index(IT::size_type(f[0])), CGAL::SM_Vertex_index(IT::size_type(f[1])),
                              CGAL::SM_Vertex_index(IT::size_type(f[2])))
                    .is_valid());
  ASSERT_TRUE(CGAL::is_closed(mesh));
  IT::Intrinsic_triangulation<> reference(mesh);
  ASSERT_GT(reference.flip_to_Delaunay(), 0u);
  const Eigen::SparseMatrix<double> L = IT::cotan_Laplacian(reference), M = IT::lumped_mass_matrix(reference);

  const IT::Tufted_cover<> cover = check_tufted_cover(p, tri, "closed torus");
  EXPECT_EQ(cover.triangulation().number_of_vertices(), 2 * p.size());
  EXPECT_EQ(cover.number_of_non_manifold_vertices(), 0u);
  EXPECT_EQ(cover.number_of_input_boundary_edges(), 0u);
  const IT::Tufted_Laplacian_matrices m = IT::tufted_Laplacian(p, tri);
  const double scale = max_abs(L);
  EXPECT_LE(max_abs(m.L - L), 1e-12 * scale);
  EXPECT_LE(max_abs(m.M - M), 1e-12 * M.coeffs().maxCoeff());
}

// The same soup through another kernel and number traits: the same cover.
TEST(TuftedCover, IsGenericOverTheKernelAndTheTraits) {
  using EK = CGAL::Epeck;
  const std::vector<Point> p = fin_points({0, 100, 230});
  std::vector<EK::Point_3> q;
  for (const Point& x : p) q.emplace_back(x.x(), x.y(), x.z());
  const Triangles tri = fin_triangles(3);
  IT::Tufted_cover<IT::Double_intrinsic_traits> a(q, tri);
  IT::Tufted_cover<> b(p, tri);
  a.triangulation().flip_to_Delaunay();
  b.triangulation().flip_to_Delaunay();
  const auto la = IT::tufted_Laplacian(a), lb = IT::tufted_Laplacian(b);
  EXPECT_LE(max_abs(la.L - lb.L), 1e-12);
  // A point map: indices into the points.
  std::vector<std::size_t> indices{0, 1, 2, 3, 4};
  const auto by_index = IT::tufted_Laplacian(
      indices, tri, CGAL::parameters::point_map(boost::make_function_property_map<std::size_t>(
                        [&](std::size_t i) { return p[i]; })));
  EXPECT_LE(max_abs(by_index.L - lb.L), 1e-12);
}

TEST(TuftedCover, BadInputIsATypedError) {
  const std::vector<Point> p = fin_points({0, 100, 230});
  EXPECT_THROW(IT::Tufted_cover<>(p, Triangles{{0, 1, 7}}), IT::Invalid_connectivity);
  EXPECT_THROW(IT::Tufted_cover<>(p, Triangles{{0, 1, 1}}), IT::Invalid_connectivity);
  EXPECT_THROW(IT::Tufted_cover<>(p, Triangles{}), IT::Invalid_connectivity);
  // A collinear triangle on an edge of three: no place around the edge.
  std::vector<Point> q = p;
  q.emplace_back(0, 0, 2);
  EXPECT_THROW(IT::Tufted_cover<>(q, Triangles{{0, 1, 2}, {1, 0, 3}, {0, 1, 5}}), IT::Invalid_geometry);
  // Two points at one place: a zero-length edge.
  q.back() = q[1];
  EXPECT_THROW(IT::Tufted_cover<>(q, Triangles{{1, 5, 2}}), IT::Invalid_geometry);
}

// The corpus's non-manifold files, read without cutting them apart.
TEST(TuftedCover, CorpusNonManifoldFiles) {
  for (const char* name : {"pig.stl", "polygon_mesh.off"}) {
    const std::string path = std::string(INTRINSIC_CGAL_MESHES_DIR) + "/" + name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not there";
    std::vector<Point> p;
    Triangles tri;
    const IT::Read_report rep = IT::read_triangle_soup(path, p, tri);
    EXPECT_EQ(rep.duplicated_vertices, 0u);
    const IT::Tufted_cover<> cover = check_tufted_cover(p, tri, name);
    EXPECT_GT(cover.number_of_non_manifold_edges() + cover.number_of_non_manifold_vertices(), 0u)
        << name << " is manifold";
    // The manifold reading cuts it apart: it has more vertices.
    CGAL::Surface_mesh<Point> mesh;
    const IT::Read_report cut = IT::read_surface_mesh(path, mesh);
    EXPECT_GT(cut.duplicated_vertices, 0u) << name;
    EXPECT_EQ(p.size() + cut.duplicated_vertices, cut.vertex_to_file_vertex.size()) << name;
  }
}
