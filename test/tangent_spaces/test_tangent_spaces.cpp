// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tangent spaces (Tangent_spaces/): angle coordinates, parallel transport, the
// connection Laplacian, the smoothest vector field, and the conversion of
// tangent vectors between the input's 3D tangent planes and the signposts'
// angle coordinates. The oracles are independent of the code under test:
// - the transport around a face turns by the face's share of the angle defects,
//   computed here from the corner angles and angle sums, and these turns sum
//   over the faces to 2 pi times the Euler characteristic (typed over the
//   three traits);
// - with a trivial connection the connection Laplacian is the cotan Laplacian,
//   it is Hermitian, its quadratic form is the energy summed edge by edge, and
//   on an intrinsic Delaunay triangulation its smallest eigenvalue (Eigen's
//   dense solver) is not negative (typed);
// - on a flat input (typed over the three traits) the directions of the
//   signposts are plane directions: at
//   every vertex, input or inserted, the plane heading of each intrinsic edge
//   minus its direction is one offset; the transport of a constant plane
//   vector is that vector in the other end's coordinates; the connection
//   Laplacian of the constant field vanishes away from the corners; on a flat
//   cylinder the smoothest field is parallel;
// - the 3D conversion: the direction of every intrinsic halfedge is its 3D
//   chord on a flat input; a round trip 3D -> angle -> 3D at input vertices,
//   edges and faces of a sphere is the identity within 1e-12; each input edge
//   leaving a vertex has its input angle;
// - the smoothest field's eigenvalue is Eigen's dense smallest eigenvalue;
// - the vector heat method's transport is the parallel field on a flat cylinder (from several sources of one
//   field: its directions, their lengths interpolated), and near the edge transport next to the source on a sphere;
// - the comparison of the input's cotan connection Laplacian with the
//   intrinsic Delaunay one on a torus with slivers (see the test).

#include "support/generated_meshes.h"
#include "tangent_spaces/curved_meshes.h"

#include <CGAL/Intrinsic_triangulations/Correspondence/Signposts.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>
#include <CGAL/Intrinsic_triangulations/Tangent_spaces/Connection_Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Tangent_spaces/Input_tangent_vectors.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using K = CGAL::Epick;
using Point_3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::Vertex_index;
using Z = std::complex<double>;
constexpr double pi = std::numbers::pi;

// x brought into (-pi, pi].
double centered(double x) {
  x = std::remainder(x, 2 * pi);
  return x == -pi ? pi : x;
}

std::vector<Point_3> points_of(const Mesh& m) {
  std::vector<Point_3> p;
  for (const auto v : m.vertices()) p.push_back(m.point(v));
  return p;
}

// The 3D point of an input location.
template <class FT>
Point_3 position_3(const IT::Delta_complex& in, const std::vector<Point_3>& pts, const IT::Input_location<FT>& l) {
  const auto d = [](const FT& x) {
    if constexpr (std::is_same_v<FT, double>) return x;
    else return IT::Exact_intrinsic_traits<>::to_double(x);
  };
  if (l.is_vertex()) return pts[l.vertex.idx()];
  if (l.is_edge()) {
    const Point_3 &a = pts[in.source(l.halfedge).idx()], &b = pts[in.target(l.halfedge).idx()];
    return a + d(l.t) * (b - a);
  }
  const Halfedge_index h = in.halfedge(l.face);
  const Point_3 &a = pts[in.source(h).idx()], &b = pts[in.target(h).idx()], &c = pts[in.target(in.next(h)).idx()];
  return a + d(l.barycentric[1]) * (b - a) + d(l.barycentric[2]) * (c - a);
}

// The smallest eigenvalue of A z = lambda M z by Eigen's dense solver (M diagonal, positive).
double dense_smallest_eigenvalue(const Eigen::SparseMatrix<Z>& A, const Eigen::SparseMatrix<double>& M) {
  const Eigen::VectorXd m = M.diagonal();
  Eigen::MatrixXcd B = Eigen::MatrixXcd(A);
  for (Eigen::Index i = 0; i < B.rows(); ++i)
    for (Eigen::Index j = 0; j < B.cols(); ++j) B(i, j) /= std::sqrt(m[i] * m[j]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(B, Eigen::EigenvaluesOnly);
  return es.eigenvalues()[0];
}

double Rayleigh_quotient(const Eigen::SparseMatrix<Z>& A, const Eigen::SparseMatrix<double>& M,
                         const Eigen::VectorXcd& z) {
  const Eigen::VectorXcd Az = A * z;
  double num = 0, den = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    num += (std::conj(z[i]) * Az[i]).real();
    den += M.coeff(i, i) * std::norm(z[i]);
  }
  return num / den;
}

// The largest turn (radians) of the field z along an edge of t, transported by ac, over the edges whose ends
// both carry a vector of at least 1e-6 of the largest (away from zeros of the field).
template <class Tri>
double largest_turn(const Tri& t, const IT::Angle_coordinates& ac, const Eigen::VectorXcd& z) {
  const double big = z.cwiseAbs().maxCoeff();
  double turn = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const Z zi = z[t.source(h).idx()], zj = z[t.target(h).idx()];
    if (std::abs(zi) < 1e-6 * big || std::abs(zj) < 1e-6 * big) continue;
    turn = (std::max)(turn, std::abs(std::arg(std::conj(zj) * ac.transport(h, zi))));
  }
  return turn;
}

// ---------------------------------------------------------------------------------------------------------------
// Typed over the three traits: the parts that take lengths only.

template <class Traits>
class TangentSpacesTyped : public ::testing::Test {};
using All_traits =
    ::testing::Types<IT::Filtered_intrinsic_traits, IT::Double_intrinsic_traits, IT::Exact_intrinsic_traits<>>;
TYPED_TEST_SUITE(TangentSpacesTyped, All_traits);

// The transport around face (a, b, c) turns by sum over its corners of alpha (scale - 1), the scales from the angle
// sums; over all faces the turns (each small) sum to 2 pi chi: 4 pi on a sphere, 0 on a torus.
TYPED_TEST(TangentSpacesTyped, TransportAroundAFaceTurnsByItsShareOfTheAngleDefects) {
  struct Case {
    Mesh mesh;
    double total;
  };
  const std::vector<Case> cases{{intrinsic_test::twisted_sphere<Mesh>(10, 8), 4 * pi},
                                {intrinsic_test::twisted_torus<Mesh>(1, 0.4, 8, 16), 0.0}};
  for (const Case& c : cases) {
    IT::Intrinsic_triangulation<TypeParam> t(c.mesh);
    t.flip_to_Delaunay();  // references and faces no longer the input's
    const IT::Angle_coordinates ac = IT::angle_coordinates_from_lengths(t);
    double total = 0;
    for (const Face_index f : t.faces()) {
      const Halfedge_index h0 = t.halfedge(f), h1 = t.next(h0), h2 = t.next(h1);
      double turn = 0, expected = 0;
      for (const Halfedge_index h : {h0, h1, h2}) {
        turn += ac.transport_angle(h);
        const Vertex_index v = t.target(h);  // the corner of f at target(h), between h and next(h)
        expected += t.corner_angle(h) * (2 * pi / t.angle_sum(v) - 1);
        EXPECT_NEAR(ac.scale(v), 2 * pi / t.angle_sum(v), 1e-12);
      }
      EXPECT_NEAR(centered(turn - expected), 0.0, 1e-9);
      total += centered(turn);
    }
    EXPECT_NEAR(total, c.total, 1e-9);
  }
}

TYPED_TEST(TangentSpacesTyped, ConnectionLaplacianIsHermitianWithTheEdgeEnergyAndTheCotanLaplacianWhenFlat) {
  const Mesh mesh = intrinsic_test::with_slivers(intrinsic_test::twisted_sphere<Mesh>(6, 4), 0.05, 0, 1);
  IT::Intrinsic_triangulation<TypeParam> t(mesh);
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const Eigen::SparseMatrix<Z> A = IT::connection_Laplacian(t, ac);
  const Eigen::MatrixXcd D(A);
  EXPECT_LT((D - D.adjoint()).cwiseAbs().maxCoeff(), 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXcd z(A.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = Z(u(rng), u(rng));
  const double form = (z.adjoint() * (A * z))(0).real();
  EXPECT_NEAR(form, IT::vector_Dirichlet_energy(t, ac, z), 1e-10 * (std::abs(form) + 1));
  // A trivial connection (every transport angle 0): the cotan Laplacian.
  std::vector<double> direction(t.complex().halfedge_capacity());
  for (std::size_t h = 0; h < direction.size(); ++h) direction[h] = h % 2 ? pi : 0.0;
  const IT::Angle_coordinates trivial(direction, std::vector<double>(t.complex().vertex_capacity(), 1.0));
  const Eigen::MatrixXcd T(IT::connection_Laplacian(t, trivial));
  const Eigen::MatrixXd L(IT::cotan_Laplacian(t));
  EXPECT_LT((T - L.cast<Z>()).cwiseAbs().maxCoeff(), 1e-12);
}

// This input has negative cotan weights and a negative eigenvalue; after the flips to Delaunay none.
TYPED_TEST(TangentSpacesTyped, IntrinsicDelaunayConnectionLaplacianIsPositiveSemiDefinite) {
  const Mesh mesh = intrinsic_test::with_slivers(intrinsic_test::twisted_sphere<Mesh>(8, 6), 0.05, 0, 1);
  IT::Intrinsic_triangulation<TypeParam> t(mesh);
  const double input_min = dense_smallest_eigenvalue(IT::connection_Laplacian(t), IT::lumped_mass_matrix(t));
  t.flip_to_Delaunay();
  for (const Edge_index e : t.edges()) ASSERT_GE(TypeParam::to_double(t.cotan_weight(e)), -1e-12);
  const double delaunay_min = dense_smallest_eigenvalue(IT::connection_Laplacian(t), IT::lumped_mass_matrix(t));
  EXPECT_GE(delaunay_min, -1e-10);
  EXPECT_LT(input_min, delaunay_min);
}

TYPED_TEST(TangentSpacesTyped, SmoothestFieldHasTheSmallestEigenvalue) {
  const Mesh mesh = intrinsic_test::with_slivers(intrinsic_test::twisted_sphere<Mesh>(8, 6), 0.02, 0, 1);
  IT::Intrinsic_triangulation<TypeParam> t(mesh);
  for (int pass = 0; pass < 2; ++pass) {  // the input (a negative eigenvalue), then its intrinsic Delaunay
    const IT::Angle_coordinates ac = IT::angle_coordinates(t);
    // Nearly a triple eigenvalue on the sphere: many iterations.
    const Eigen::VectorXcd z = IT::smoothest_vector_field(t, ac, CGAL::parameters::number_of_iterations(400));
    const Eigen::SparseMatrix<Z> A = IT::connection_Laplacian(t, ac);
    const Eigen::SparseMatrix<double> M = IT::lumped_mass_matrix(t);
    const double lambda = dense_smallest_eigenvalue(A, M);
    EXPECT_NEAR(Rayleigh_quotient(A, M, z), lambda, 1e-8 * (1 + std::abs(lambda))) << "pass " << pass;
    double mass = 0;
    for (Eigen::Index i = 0; i < z.size(); ++i) mass += M.coeff(i, i) * std::norm(z[i]);
    EXPECT_NEAR(mass, 1.0, 1e-12);
    t.flip_to_Delaunay();
  }
}

// ---------------------------------------------------------------------------------------------------------------
// With signposts, on flat inputs: the angle coordinates are plane angles.

using Signpost_tri = IT::Signpost_triangulation<>;

// Typed over the three traits (the signposts take any; the exact kernel's lengths are Exact_real).
template <class Traits>
class TangentSpacesFlat : public ::testing::Test {};
TYPED_TEST_SUITE(TangentSpacesFlat, All_traits);

template <class Traits>
IT::Signpost_triangulation<Traits> refined_flat_grid(Mesh& mesh) {
  mesh = intrinsic_test::jittered_flat_grid<Mesh>(6, 1.0, 3, 0.45);
  IT::Signpost_triangulation<Traits> t(mesh);
  t.flip_to_Delaunay();
  IT::delaunay_refine(t, IT::parameters::min_angle(28));
  return t;
}

TYPED_TEST(TangentSpacesFlat, DirectionsAreTheEdgesPlaneHeadingsUpToOneOffsetPerVertex) {
  Mesh mesh;
  const auto t = refined_flat_grid<TypeParam>(mesh);
  const auto& sp = t.correspondence();
  ASSERT_GT(t.number_of_vertices(), mesh.number_of_vertices());  // some inserted vertices
  const std::vector<Point_3> pts = points_of(mesh);
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const auto at = [&](Vertex_index v) { return position_3(sp.input(), pts, sp.vertex_location(v)); };
  const auto heading = [&](Halfedge_index h) {
    const auto d = at(t.target(h)) - at(t.source(h));
    return std::atan2(d.y(), d.x());
  };
  std::size_t checked = 0;
  for (const Vertex_index v : t.vertices()) {
    const double s = ac.scale(v);
    if (std::abs(s - 1) > 1e-9) {
      EXPECT_NEAR(s, 2.0, 1e-12);  // a corner of the square
      continue;
    }
    Halfedge_index first;
    for (const Halfedge_index in : t.halfedges_around_target(v)) {
      const Halfedge_index h = t.opposite(in);
      if (!first.is_valid()) first = h;
      EXPECT_NEAR(centered(heading(h) - ac.direction(h) - heading(first) + ac.direction(first)), 0.0, 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 2 * t.number_of_edges() - 40);
}

// The constant plane vector c is exp(i(arg c - offset(v))) at v; the transport of one vertex's is the other's, the
// connection Laplacian of that field vanishes at the vertices away from the corners.
TYPED_TEST(TangentSpacesFlat, TransportOfAConstantPlaneVectorIsThatVector) {
  Mesh mesh;
  const auto t = refined_flat_grid<TypeParam>(mesh);
  const auto& sp = t.correspondence();
  const std::vector<Point_3> pts = points_of(mesh);
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const auto at = [&](Vertex_index v) { return position_3(sp.input(), pts, sp.vertex_location(v)); };
  const Z c = std::polar(0.7, 0.4);
  Eigen::VectorXcd z = Eigen::VectorXcd::Zero(t.complex().vertex_capacity());
  std::vector<bool> corner(t.complex().vertex_capacity(), false);
  for (const Vertex_index v : t.vertices()) {
    corner[v.idx()] = std::abs(ac.scale(v) - 1) > 1e-9;
    const Halfedge_index h = t.opposite(t.halfedge(v));
    const auto d = at(t.target(h)) - at(t.source(h));
    z[v.idx()] = c * std::polar(1.0, ac.direction(h) - std::atan2(d.y(), d.x()));
  }
  std::size_t edges = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    if (corner[t.source(h).idx()] || corner[t.target(h).idx()]) continue;
    EXPECT_LT(std::abs(ac.transport(h, z[t.source(h).idx()]) - z[t.target(h).idx()]), 1e-9);
    ++edges;
  }
  EXPECT_GT(edges, t.number_of_edges() / 2);
  const Eigen::VectorXcd Az = IT::connection_Laplacian(t, ac) * z;
  std::size_t rows = 0;
  for (const Vertex_index v : t.vertices()) {
    bool away = !corner[v.idx()];
    for (const Vertex_index w : t.complex().vertices_around_target(v)) away = away && !corner[w.idx()];
    if (!away) continue;
    EXPECT_LT(std::abs(Az[v.idx()]), 1e-8) << "vertex " << v.idx();
    ++rows;
  }
  EXPECT_GT(rows, t.number_of_vertices() / 2);
}

// The open cylinder is flat with straight borders (angle sums 2 pi and pi): the smoothest field is parallel.
TEST(TangentSpacesCylinder, SmoothestFieldIsParallel) {
  const Mesh mesh = intrinsic_test::open_cylinder<Mesh>(1.0, 2.0, 16, 7);
  Signpost_tri t(mesh);
  t.flip_to_Delaunay();
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const Eigen::VectorXcd z = IT::smoothest_vector_field(t, ac);
  const double rms = std::sqrt(z.squaredNorm() / double(t.number_of_vertices()));
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    EXPECT_LT(std::abs(ac.transport(h, z[t.source(h).idx()]) - z[t.target(h).idx()]), 1e-6 * rms);
  }
  EXPECT_LT(IT::vector_Dirichlet_energy(t, ac, z), 1e-10);
}

// The vector heat method on the flat cylinder (no holonomy): the transport of a vector from one vertex is the
// parallel field through it, which the transport along the edges of a breadth-first tree gives.
TEST(TangentSpacesCylinder, VectorHeatTransportIsTheParallelField) {
  const Mesh mesh = intrinsic_test::open_cylinder<Mesh>(1.0, 2.0, 16, 7);
  Signpost_tri t(mesh);
  t.flip_to_Delaunay();
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const Vertex_index source(5);
  const Z z0 = std::polar(1.5, 2.0);
  const Eigen::VectorXcd x = IT::vector_heat_transport(t, ac, source, z0);
  std::vector<Z> expected(t.complex().vertex_capacity());
  std::vector<bool> seen(expected.size(), false);
  std::vector<Vertex_index> queue{source};
  expected[source.idx()] = z0;
  seen[source.idx()] = true;
  for (std::size_t k = 0; k < queue.size(); ++k)
    for (const Halfedge_index in : t.halfedges_around_target(queue[k])) {
      const Halfedge_index h = t.opposite(in);  // from queue[k]
      const Vertex_index w = t.target(h);
      if (seen[w.idx()]) continue;
      seen[w.idx()] = true;
      expected[w.idx()] = ac.transport(h, expected[queue[k].idx()]);
      queue.push_back(w);
    }
  ASSERT_EQ(queue.size(), t.number_of_vertices());
  for (const Vertex_index v : t.vertices()) EXPECT_LT(std::abs(x[v.idx()] - expected[v.idx()]), 1e-9);
}

// Several sources on the flat cylinder, their vectors of one parallel field with lengths 1.5 and 4.5: the
// directions are that field's, the lengths lie between the sources' and are nearer each source's own at it.
TEST(TangentSpacesCylinder, VectorHeatFromSeveralSourcesInterpolatesTheirLengths) {
  const Mesh mesh = intrinsic_test::open_cylinder<Mesh>(1.0, 2.0, 16, 7);
  Signpost_tri t(mesh);
  t.flip_to_Delaunay();
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const Vertex_index a(5), b(100);
  const Eigen::VectorXcd parallel = IT::vector_heat_transport(t, ac, a, std::polar(1.0, 2.0));
  const Z za = 1.5 * parallel[a.idx()], zb = 4.5 * parallel[b.idx()];
  const Eigen::VectorXcd x = IT::vector_heat_transport(t, ac, {{a, za}, {b, zb}});
  double shortest = 10, longest = 0;
  for (const Vertex_index v : t.vertices()) {
    const double r = std::abs(x[v.idx()]);
    EXPECT_LT(std::abs(x[v.idx()] / r - parallel[v.idx()]), 1e-9) << "vertex " << v.idx();
    shortest = (std::min)(shortest, r);
    longest = (std::max)(longest, r);
  }
  EXPECT_GT(shortest, 1.5);
  EXPECT_LT(longest, 4.5);
  EXPECT_LT(longest - shortest, 3.0);
  EXPECT_LT(std::abs(std::abs(x[a.idx()]) - 1.5), std::abs(std::abs(x[a.idx()]) - 4.5));
  EXPECT_LT(std::abs(std::abs(x[b.idx()]) - 4.5), std::abs(std::abs(x[b.idx()]) - 1.5));
  // Vectors given twice at one vertex add up: one source of their sum.
  const Eigen::VectorXcd twice = IT::vector_heat_transport(t, ac, {{a, za}, {a, za}});
  const Eigen::VectorXcd once = IT::vector_heat_transport(t, ac, a, 2.0 * za);
  EXPECT_LT((twice - once).norm(), 1e-12 * once.norm());
  EXPECT_THROW(IT::vector_heat_transport(t, ac, std::vector<std::pair<Vertex_index, Z>>{}), IT::Invalid_argument);
  EXPECT_THROW(IT::vector_heat_transport(t, ac, {{a, za}, {Vertex_index(100000), zb}}), IT::Invalid_argument);
  EXPECT_THROW(IT::vector_heat_transport(t, ac, {{a, za}, {b, Z(0)}}), IT::Invalid_argument);
}

// On a sphere the vector heat method's transport to a neighbour of the source is near the transport along the edge.
TEST(TangentSpacesSphere, VectorHeatTransportToANeighbourIsNearTheEdgeTransport) {
  const Mesh mesh = intrinsic_test::twisted_sphere<Mesh>(16, 14);
  Signpost_tri t(mesh);
  t.flip_to_Delaunay();
  const IT::Angle_coordinates ac = IT::angle_coordinates(t);
  const Vertex_index source(100);
  const Z z0 = std::polar(1.0, 0.3);
  const Eigen::VectorXcd x = IT::vector_heat_transport(t, ac, source, z0, IT::parameters::time_step_factor(1.0));
  double worst = 0;
  for (const Halfedge_index in : t.halfedges_around_target(source)) {
    const Halfedge_index h = t.opposite(in);
    EXPECT_NEAR(std::abs(x[t.target(h).idx()]), 1.0, 1e-12);
    worst = (std::max)(worst, std::abs(std::arg(std::conj(x[t.target(h).idx()]) * ac.transport(h, z0))));
  }
  EXPECT_LT(worst, 2 * pi / 180) << "largest difference (radians)";
}

// ---------------------------------------------------------------------------------------------------------------
// The 3D conversion.

TYPED_TEST(TangentSpacesFlat, DirectionOfEveryIntrinsicHalfedgeIsItsChord) {
  Mesh mesh;
  const auto t = refined_flat_grid<TypeParam>(mesh);
  const auto& sp = t.correspondence();
  const std::vector<Point_3> pts = points_of(mesh);
  const IT::Input_tangent_spaces<TypeParam> ts(sp, [&](Vertex_index w) { return pts[w.idx()]; });
  for (const Edge_index e : t.edges())
    for (const Halfedge_index h : {t.halfedge(e), t.opposite(t.halfedge(e))}) {
      const auto d = position_3(sp.input(), pts, sp.vertex_location(t.target(h))) -
                     position_3(sp.input(), pts, sp.vertex_location(t.source(h)));
      const double l = std::sqrt(d.squared_length());
      const auto x = ts.to_vector_3(sp.vertex_location(t.source(h)), std::polar(l, sp.angle(h)));
      EXPECT_NEAR(x[0], d.x(), 1e-9);
      EXPECT_NEAR(x[1], d.y(), 1e-9);
      EXPECT_NEAR(x[2], 0.0, 1e-12);
    }
}

TEST(TangentSpacesInput, RoundTripThroughAngleCoordinatesOnASphere) {
  const Mesh mesh = intrinsic_test::twisted_sphere<Mesh>(9, 7);
  Signpost_tri t(mesh);
  t.flip_to_Delaunay();
  // Vertices in input faces and on input edges: insertions in faces, splits of edges never flipped.
  for (std::size_t k = 0; k < 20; ++k) {
    const Face_index f(static_cast<IT::size_type>(7 * k));
    if (k % 2 == 0) t.insert_in_face(f, {0.2, 0.3, 0.5});
    else t.split_edge(t.halfedge(f), 0.4);
  }
  t.flip_to_Delaunay();
  const auto& sp = t.correspondence();
  const std::vector<Point_3> pts = points_of(mesh);
  const IT::Input_tangent_spaces<IT::Filtered_intrinsic_traits> ts(sp, [&](Vertex_index w) { return pts[w.idx()]; });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::size_t kinds[3] = {0, 0, 0};
  for (const Vertex_index v : t.vertices()) {
    const auto& l = sp.vertex_location(v);
    ++kinds[l.is_vertex() ? 0 : (l.is_edge() ? 1 : 2)];
    const auto n = ts.normal(l);
    for (int k = 0; k < 4; ++k) {
      // A random tangent vector: a random vector minus its normal part.
      std::array<double, 3> x{u(rng), u(rng), u(rng)};
      const double d = x[0] * n[0] + x[1] * n[1] + x[2] * n[2];
      for (int i = 0; i < 3; ++i) x[i] -= d * n[i];
      const auto y = ts.to_vector_3(l, ts.from_vector_3(l, x));
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], x[i], 1e-12);
      // And from angle coordinates: the same direction and length back.
      const Z z = std::polar(0.5 + u(rng) / 4, pi * (u(rng) + 1));
      const Z back = ts.from_vector_3(l, ts.to_vector_3(l, z));
      EXPECT_LT(std::abs(back - z), 1e-12);
    }
  }
  EXPECT_GT(kinds[0], 0u);
  EXPECT_GT(kinds[1], 0u);
  EXPECT_GT(kinds[2], 0u);
  // Each input edge leaving an input vertex, projected on its tangent plane, has its input angle.
  const IT::Delta_complex& in = sp.input();
  for (const Vertex_index w : in.vertices())
    for (const Halfedge_index g : in.halfedges_around_target(w)) {
      const Halfedge_index out = in.opposite(g);
      const auto d = pts[in.target(out).idx()] - pts[w.idx()];
      const Z z = ts.from_vector_3(IT::Input_location<double>::at_vertex(w), {d.x(), d.y(), d.z()});
      EXPECT_NEAR(centered(std::arg(z) - sp.input_angle(out)), 0.0, 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The input's cotan connection Laplacian against the intrinsic Delaunay one.
//
// On a torus (genus 1: a smoothest field needs no zero) whose every face has a sliver with a corner near pi, pushed
// onto the curved surface, the input's cotan weights are negative on many edges and its connection Laplacian is
// indefinite: its "smoothest" field has a negative energy, and turns more along the input's edges than the intrinsic
// Delaunay one, which is positive semi-definite. Neither field, on these meshes, points against its neighbour
// (no flipped edge): what the test finds is that the input's field turns more, not that it flips.
TEST(TangentSpacesFlipFree, IntrinsicDelaunaySmoothestFieldTurnsLessThanTheInputsOnSlivers) {
  for (const double w : {0.02, 0.002}) {
    const Mesh mesh = intrinsic_test::with_slivers(intrinsic_test::twisted_torus<Mesh>(1, 0.5, 8, 16), w, 1, 0.5);
    IT::Intrinsic_triangulation<> input(mesh);
    Signpost_tri del(mesh);
    del.flip_to_Delaunay();
    const IT::Angle_coordinates ai = IT::angle_coordinates(input), ad = IT::angle_coordinates(del);
    const Eigen::VectorXcd zi = IT::smoothest_vector_field(input, ai), zd = IT::smoothest_vector_field(del, ad);
    const double ei = IT::vector_Dirichlet_energy(input, ai, zi), ed = IT::vector_Dirichlet_energy(del, ad, zd);
    EXPECT_LT(ei, 0.0) << "w " << w;
    EXPECT_GT(ed, 0.0) << "w " << w;
    // At the input vertices both fields are in the input's coordinates: compare them along the input's edges.
    const double turn_input = largest_turn(input, ai, zi), turn_del = largest_turn(input, ai, zd);
    EXPECT_LT(turn_del, turn_input) << "w " << w;
    EXPECT_LT(turn_del, pi / 2) << "w " << w;
    EXPECT_EQ(IT::count_flipped_edges(del, ad, zd), 0u) << "w " << w;
    EXPECT_EQ(IT::count_flipped_edges(input, ai, zd), 0u) << "w " << w;
    std::cout << "slivers w = " << w << ": energy input " << ei << ", intrinsic Delaunay " << ed
              << "; largest turn along an input edge (degrees): input " << turn_input * 180 / pi
              << ", intrinsic Delaunay " << turn_del * 180 / pi << "; flipped input edges: input "
              << IT::count_flipped_edges(input, ai, zi) << ", intrinsic Delaunay "
              << IT::count_flipped_edges(input, ai, zd) << "\n";
  }
}

}  // namespace
