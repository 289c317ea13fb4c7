// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// conformal_equivalence() and conformal_layout(), checked by oracles of the
// test's own: the angle sums of the final lengths by the law of cosines in
// long double, the decorated Delaunay condition from those lengths, the flips
// replayed on the input's complex, the energy's gradient and Hessian against
// finite differences, flat inputs against their own coordinates (Procrustes),
// circle boundaries against a circle, three number types against each other,
// and the typed errors of bad targets.
// ConformalCorpusSlow (label conformal_slow): every genus-0 surface with one
// boundary loop of CGAL's data meshes with the circle target.

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_equivalence.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_layout.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Lobachevsky.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_energy.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/multiprecision/mpfr.hpp>

#include <gtest/gtest.h>

#include "support/circle_fit.h"
#include "support/corpus_files.h"
#include "support/generated_meshes.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using IT::Delta_complex;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::Vertex_index;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<>;
using mpfr = boost::multiprecision::mpfr_float_100;
constexpr long double pi_ld = std::numbers::pi_v<long double>;

// The final length of every edge, in long double, from the result's logs.
template <class Real>
std::vector<long double> final_lengths(const IT::internal::Penner_triangulation<Real>& T) {
  std::vector<long double> l(T.complex().edge_capacity(), 0);
  for (const Edge_index e : T.complex().edges()) {
    const Halfedge_index h = Delta_complex::halfedge(e);
    const long double L = static_cast<long double>(T.log_lengths()[e.idx()]) +
                          (static_cast<long double>(T.scale_factor(T.complex().source(h))) +
                           static_cast<long double>(T.scale_factor(T.complex().target(h)))) / 2;
    l[e.idx()] = std::exp(L);
  }
  return l;
}

// The angle at target(next(h)) of face(h), by the law of cosines.
long double opposite_angle(const Delta_complex& dc, const std::vector<long double>& l, Halfedge_index h) {
  const long double a = l[h.idx() / 2], b = l[dc.next(h).idx() / 2], c = l[dc.prev(h).idx() / 2];
  const long double x = (b * b + c * c - a * a) / (2 * b * c);
  return std::acos(std::clamp(x, -1.0L, 1.0L));
}

std::vector<long double> law_of_cosines_angle_sums(const Delta_complex& dc, const std::vector<long double>& l) {
  std::vector<long double> s(dc.vertex_capacity(), 0);
  for (const Face_index f : dc.faces()) {
    Halfedge_index h = dc.halfedge(f);
    for (int k = 0; k < 3; ++k, h = dc.next(h)) s[dc.target(dc.next(h)).idx()] += opposite_angle(dc, l, h);
  }
  return s;
}

// The most negative cos(alpha) + cos(beta) over the interior edges (alpha, beta
// the angles opposite the edge), from the final lengths: >= 0 is Delaunay.
long double worst_Delaunay_margin(const Delta_complex& dc, const std::vector<long double>& l) {
  long double worst = 2;
  for (const Edge_index e : dc.edges()) {
    if (dc.is_border(e)) continue;
    const Halfedge_index h = Delta_complex::halfedge(e), t = Delta_complex::opposite(h);
    worst = std::min(worst, std::cos(opposite_angle(dc, l, h)) + std::cos(opposite_angle(dc, l, t)));
  }
  return worst;
}

// The largest |angle sum - 2 pi| at interior vertices, |angle sum - pi + turning| not checked here.
long double max_interior_flatness_error(const Delta_complex& dc, const std::vector<long double>& sums) {
  long double m = 0;
  for (const Vertex_index v : dc.vertices())
    if (!dc.is_border(v)) m = std::max(m, std::abs(sums[v.idx()] - 2 * pi_ld));
  return m;
}

bool same_complex(const Delta_complex& a, const Delta_complex& b) {
  if (a.halfedge_capacity() != b.halfedge_capacity()) return false;
  for (const Halfedge_index h : a.halfedges())
    if (a.next(h) != b.next(h) || a.target(h) != b.target(h)) return false;
  return true;
}

// The checks every solve passes.
template <class Real, class Traits>
void expect_sound(const IT::Intrinsic_triangulation<Traits>& t, const IT::Conformal_equivalence_result<Real>& r) {
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.max_angle_error, 1e-9);
  EXPECT_EQ(r.ptolemy_flips, r.flips.size());
  const Delta_complex& dc = r.triangulation.complex();
  const std::vector<long double> l = final_lengths(r.triangulation);
  EXPECT_GE(worst_Delaunay_margin(dc, l), -1e-9L);
  Delta_complex replay = t.complex();
  for (const Edge_index e : r.flips) {
    ASSERT_TRUE(replay.is_flippable(e));
    replay.flip(e);
  }
  EXPECT_TRUE(same_complex(replay, dc));
}

Mesh bumped_grid(int n, double bump) { return intrinsic_test::sine_jittered_grid<Mesh>(n, bump); }

// A layout that is one embedded chart: every vertex in one place, no face
// clockwise or flat, a simple boundary.
void expect_embedded(const IT::Conformal_layout& lay, const std::string& what) {
  EXPECT_TRUE(lay.vertex_uv_consistent) << what;
  EXPECT_EQ(lay.flipped_triangles, 0u) << what;
  EXPECT_EQ(lay.degenerate_triangles, 0u) << what;
  EXPECT_TRUE(lay.boundary_is_simple) << what;
}

// Procrustes: the largest distance between the uv, rotated and translated onto
// the input's xy, and the xy.
double procrustes_distance(const Mesh& m, const IT::Conformal_layout& lay) {
  double cu = 0, cv = 0, cx = 0, cy = 0;
  const double n = double(m.number_of_vertices());
  for (const auto v : m.vertices()) {
    cu += lay.vertex_uv[v.idx()][0] / n;
    cv += lay.vertex_uv[v.idx()][1] / n;
    cx += m.point(v).x() / n;
    cy += m.point(v).y() / n;
  }
  double dot = 0, cross = 0;
  for (const auto v : m.vertices()) {
    const double pu = lay.vertex_uv[v.idx()][0] - cu, pv = lay.vertex_uv[v.idx()][1] - cv;
    const double qx = m.point(v).x() - cx, qy = m.point(v).y() - cy;
    dot += pu * qx + pv * qy;
    cross += pu * qy - pv * qx;
  }
  const double a = std::atan2(cross, dot), c = std::cos(a), s = std::sin(a);
  double worst = 0;
  for (const auto v : m.vertices()) {
    const double pu = lay.vertex_uv[v.idx()][0] - cu, pv = lay.vertex_uv[v.idx()][1] - cv;
    worst = std::max(worst, std::hypot(c * pu - s * pv - (m.point(v).x() - cx), s * pu + c * pv - (m.point(v).y() - cy)));
  }
  return worst;
}

// The largest relative deviation of the boundary vertices' distance to the
// least-squares circle through them (Kasa fit).
double circle_deviation(const Delta_complex& dc, const IT::Conformal_layout& lay) {
  std::vector<std::array<double, 2>> p;
  for (const Vertex_index v : dc.vertices())
    if (dc.is_border(v)) p.push_back(lay.vertex_uv[v.idx()]);
  return intrinsic_test::circle_deviation(p);
}

TEST(ConformalEnergy, LobachevskyAgainstItsIntegral) {
  // L(x) = -int_0^x log(2 sin t) dt = -(x log 2x - x) - int_0^x log(sin t / t) dt
  // for 0 < x < pi; the last integrand is smooth, Simpson's rule in long double.
  for (const double x : {0.1, 0.5, 1.0, 1.3, 1.5, 2.0, 2.9}) {
    const int n = 20000;
    const long double h = (long double)x / n;
    long double acc = 0;
    for (int i = 0; i <= n; ++i) {
      const long double t = i * h;
      const long double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      acc += w * (i == 0 ? 0.0L : std::log(std::sin(t) / t));
    }
    const long double s = -((long double)x * std::log(2.0L * x) - x) - acc * h / 3;
    EXPECT_NEAR(IT::internal::Lobachevsky<double>(x), double(s), 1e-13) << x;
  }
  // Periodicity, oddness, the known value L(pi/6) = (3/4) Cl2(pi/3)... via L(pi/2) = 0.
  EXPECT_NEAR(IT::internal::Lobachevsky<double>(std::numbers::pi / 2), 0.0, 1e-15);
  EXPECT_NEAR(IT::internal::Lobachevsky<double>(0.7 + std::numbers::pi), IT::internal::Lobachevsky<double>(0.7), 1e-14);
  EXPECT_NEAR(IT::internal::Lobachevsky<double>(-0.7), -IT::internal::Lobachevsky<double>(0.7), 1e-15);
  // Cl2(pi/2) is Catalan's constant.
  EXPECT_NEAR(IT::internal::Clausen<double>(std::numbers::pi / 2), 0.915965594177219015054603514932384110774, 1e-15);
  const mpfr catalan("0.915965594177219015054603514932384110774149374281672134266498119621763019776254769479356512926115106248574");
  EXPECT_LT(static_cast<double>(abs(IT::internal::Clausen<mpfr>(boost::math::constants::half_pi<mpfr>()) - catalan)),
            1e-95);
}

// The energy's gradient (target - angle sums) and Hessian (cotan Laplacian)
// against central differences of the energy and of the gradient, at random
// scale factors large enough that the decorated Delaunay triangulation changes.
TEST(ConformalEnergy, GradientAndHessianMatchFiniteDifferences) {
  using Real = long double;
  const Mesh m = bumped_grid(7, 2.0);
  const Tri t(m);
  std::vector<Real> log_length;
  for (const Edge_index e : t.edges()) log_length.push_back(std::log(Real(t.length(e))));
  IT::internal::Penner_triangulation<Real> P(t.complex(), log_length);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  const std::size_t nv = t.complex().vertex_capacity();
  std::vector<Real> target(nv);
  std::vector<unsigned char> is_free(nv, 1);
  for (std::size_t v = 0; v < nv; ++v) {
    P.set_scale_factor(Vertex_index(IT::size_type(v)), U(rng));
    target[v] = 2 * pi_ld * (0.8 + 0.1 * U(rng));
  }
  is_free[3] = 0;
  const std::size_t flips = P.make_Delaunay();
  EXPECT_GT(flips, 0u);
  const auto energy_at = [&](std::size_t v, Real du) {
    IT::internal::Penner_triangulation<Real> Q = P;
    Q.set_scale_factor(Vertex_index(IT::size_type(v)), Q.scale_factor(Vertex_index(IT::size_type(v))) + du);
    Q.make_Delaunay();
    return IT::internal::conformal_energy(Q, target, is_free);
  };
  const auto gradient_at = [&](std::size_t v, Real du) {
    IT::internal::Penner_triangulation<Real> Q = P;
    Q.set_scale_factor(Vertex_index(IT::size_type(v)), Q.scale_factor(Vertex_index(IT::size_type(v))) + du);
    Q.make_Delaunay();
    std::vector<Real> s = IT::internal::angle_sums(Q);
    for (std::size_t w = 0; w < nv; ++w) s[w] = target[w] - s[w];
    return s;
  };
  const std::vector<Real> sums = IT::internal::angle_sums(P);
  std::vector<long> column(nv);
  for (std::size_t v = 0; v < nv; ++v) column[v] = long(v);
  std::vector<std::vector<Real>> H(nv, std::vector<Real>(nv, 0));
  IT::internal::conformal_Hessian(P, column, [&](long i, long j, Real w) { H[i][j] += w; });
  const Real h = 1e-5L;
  Real worst_gradient = 0, worst_Hessian = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!is_free[v]) continue;
    const Real fd = (energy_at(v, h) - energy_at(v, -h)) / (2 * h);
    worst_gradient = std::max(worst_gradient, std::abs(fd - (target[v] - sums[v])));
    const std::vector<Real> gp = gradient_at(v, h), gm = gradient_at(v, -h);
    for (std::size_t w = 0; w < nv; ++w)
      worst_Hessian = std::max(worst_Hessian, std::abs((gp[w] - gm[w]) / (2 * h) - H[w][v]));
  }
  EXPECT_LT(worst_gradient, 1e-7L);
  EXPECT_LT(worst_Hessian, 1e-6L);
  std::cout << "[ energy  ] " << flips << " flips; worst gradient error " << double(worst_gradient)
            << ", worst Hessian error " << double(worst_Hessian) << "\n";
}

TEST(ConformalEquivalence, FlatGridWithFixedBoundaryLengthsMapsToItself) {
  // The conformal class is that of the given triangulation (a Ptolemy flip of
  // a non-inscribed quadrilateral changes the metric): a flat triangulation
  // is its own conformal map once it is Delaunay, flipped by Euclidean flips,
  // which keep the flat metric.
  const Mesh m = intrinsic_test::jittered_flat_grid<Mesh>(10, 3.0, 11, 0.35);
  Tri t(m);
  EXPECT_GT(t.flip_to_Delaunay(), 0u);  // the random diagonals were not all Delaunay
  const auto r = IT::conformal_equivalence(t, IT::Conformal_target::disk(IT::Disk_boundary::fixed_lengths));
  expect_sound(t, r);
  for (const Vertex_index v : t.vertices()) EXPECT_LT(std::abs(r.triangulation.scale_factor(v)), 1e-12);
  const IT::Conformal_layout lay = IT::conformal_layout(r);
  expect_embedded(lay, "flat Delaunay grid");
  EXPECT_LT(procrustes_distance(m, lay), 1e-9);
  // The per-halfedge uv agree with the vertex uv.
  const Delta_complex& dc = r.triangulation.complex();
  for (const Halfedge_index h : dc.halfedges()) {
    const auto& p = lay.halfedge_uv[h.idx()];
    const auto& q = lay.vertex_uv[dc.source(h).idx()];
    EXPECT_LT(std::hypot(p[0] - q[0], p[1] - q[1]), 1e-9);
  }
}

TEST(ConformalEquivalence, BumpedGridWithFixedBoundaryLengths) {
  const Mesh m = bumped_grid(12, 4.0);
  const Tri t(m);
  const auto r = IT::conformal_equivalence(t, IT::Conformal_target::disk(IT::Disk_boundary::fixed_lengths));
  expect_sound(t, r);
  EXPECT_GT(r.newton_iterations, 1u);
  const Delta_complex& dc = r.triangulation.complex();
  const std::vector<long double> l = final_lengths(r.triangulation);
  EXPECT_LT(max_interior_flatness_error(dc, law_of_cosines_angle_sums(dc, l)), 1e-9L);
  // Boundary lengths kept: u = 0 on the boundary, and its edges never flip.
  for (const Halfedge_index h : dc.halfedges()) {
    if (!dc.is_border(h)) continue;
    EXPECT_NEAR(double(l[h.idx() / 2]), double(t.length(h)), 1e-12 * double(t.length(h)));
  }
  const IT::Conformal_layout lay = IT::conformal_layout(r);
  EXPECT_TRUE(lay.vertex_uv_consistent);
  EXPECT_EQ(lay.flipped_triangles, 0u);
  EXPECT_TRUE(lay.boundary_is_simple);
}

TEST(ConformalEquivalence, CircleBoundaryOnFlatAndBumpedGrids) {
  for (const Mesh& m : {intrinsic_test::jittered_flat_grid<Mesh>(10, 3.0, 5, 0.3), bumped_grid(12, 4.0)}) {
    const Tri t(m);
    const auto r = IT::conformal_equivalence(t, IT::Conformal_target::disk(IT::Disk_boundary::circle));
    expect_sound(t, r);
    const Delta_complex& dc = r.triangulation.complex();
    const std::vector<long double> sums = law_of_cosines_angle_sums(dc, final_lengths(r.triangulation));
    EXPECT_LT(max_interior_flatness_error(dc, sums), 1e-9L);
    const IT::Conformal_layout lay = IT::conformal_layout(r);
    expect_embedded(lay, "circle boundary");
    EXPECT_LT(circle_deviation(dc, lay), 1e-9);
    std::cout << "[ circle  ] " << r.newton_iterations << " Newton iterations, " << r.ptolemy_flips
              << " flips, angle error " << r.max_angle_error << ", circle deviation " << circle_deviation(dc, lay)
              << "\n";
  }
}

TEST(ConformalEquivalence, DoubleLongDoubleAndMpfrAgree) {
  const Mesh m = bumped_grid(9, 3.0);
  const Tri t(m);
  const auto target = IT::Conformal_target::disk(IT::Disk_boundary::circle);
  const auto rd = IT::conformal_equivalence<double>(t, target);
  const auto rl = IT::conformal_equivalence<long double>(t, target, IT::parameters::angle_tolerance(1e-15));
  const auto rm = IT::conformal_equivalence<mpfr>(t, target, IT::parameters::angle_tolerance(1e-30));
  expect_sound(t, rd);
  expect_sound(t, rl);
  expect_sound(t, rm);
  EXPECT_LE(rm.max_angle_error, 1e-30);
  double worst_l = 0, worst_d = 0;
  for (const Vertex_index v : t.vertices()) {
    const mpfr um = rm.triangulation.scale_factor(v);
    worst_d = std::max(worst_d, std::abs(rd.triangulation.scale_factor(v) - static_cast<double>(um)));
    worst_l = std::max(worst_l, double(std::abs(rl.triangulation.scale_factor(v) - static_cast<long double>(um))));
  }
  EXPECT_LT(worst_d, 1e-8);
  EXPECT_LT(worst_l, 1e-8);
  std::cout << "[ precision ] |u_double - u_mpfr| <= " << worst_d << ", |u_long_double - u_mpfr| <= " << worst_l
            << "; mpfr angle error " << rm.max_angle_error << " after " << rm.newton_iterations << " iterations\n";
}

TEST(ConformalEquivalence, SliversStillConverge) {
  // A bumped grid whose second row is squeezed against the first: triangles of
  // aspect ratio about 1e7.
  Mesh m = bumped_grid(10, 3.0);
  for (const auto v : m.vertices()) {
    const auto p = m.point(v);
    if (std::abs(p.y() - 1) < 0.3 && p.x() > 0.5 && p.x() < 8.5) m.point(v) = Mesh::Point(p.x(), 1e-7 + p.y() * 1e-9, p.z());
  }
  const Tri t(m);
  for (const auto b : {IT::Disk_boundary::fixed_lengths, IT::Disk_boundary::circle}) {
    const auto r = IT::conformal_equivalence(t, IT::Conformal_target::disk(b));
    expect_sound(t, r);
    const IT::Conformal_layout lay = IT::conformal_layout(r);
    EXPECT_EQ(lay.flipped_triangles, 0u);
    EXPECT_TRUE(lay.boundary_is_simple);
  }
}

TEST(ConformalEquivalence, UserAngleSumsOnAClosedSurface) {
  Mesh m;
  CGAL::make_icosahedron(m, CGAL::Epick::Point_3(0, 0, 0), 1.0);
  const Tri t(m);
  const std::size_t n = t.number_of_vertices();
  // Gauss-Bonnet: sum of (2 pi - theta) = 4 pi. Half the vertices sharper than the rest.
  std::vector<double> target(n);
  for (std::size_t v = 0; v < n; ++v) target[v] = 2 * std::numbers::pi - (v % 2 ? 0.6 : 4 * std::numbers::pi / 6 - 0.6);
  const auto r = IT::conformal_equivalence(t, IT::Conformal_target::angle_sums(target));
  expect_sound(t, r);
  const std::vector<long double> sums =
      law_of_cosines_angle_sums(r.triangulation.complex(), final_lengths(r.triangulation));
  for (std::size_t v = 0; v < n; ++v) EXPECT_NEAR(double(sums[v]), target[v], 1e-9) << v;

  // Violating Gauss-Bonnet, a wrong size, a non-positive target: typed errors.
  std::vector<double> bad = target;
  bad[0] += 0.1;
  EXPECT_THROW(IT::conformal_equivalence(t, IT::Conformal_target::angle_sums(bad)), IT::Invalid_argument);
  EXPECT_THROW(IT::conformal_equivalence(t, IT::Conformal_target::angle_sums(std::vector<double>(n - 1, 1.0))),
               IT::Invalid_argument);
  bad = target;
  bad[2] = -1;
  EXPECT_THROW(IT::conformal_equivalence(t, IT::Conformal_target::angle_sums(bad)), IT::Invalid_argument);
  // A closed surface is no disk.
  EXPECT_THROW(IT::conformal_equivalence(t, IT::Conformal_target::disk()), IT::Invalid_argument);
}

TEST(ConformalEquivalence, DirichletAngleSumsEqualTheFixedLengthDisk) {
  const Mesh m = bumped_grid(8, 3.0);
  const Tri t(m);
  std::vector<double> target(t.number_of_vertices(), 2 * std::numbers::pi);
  IT::Conformal_target dirichlet = IT::Conformal_target::angle_sums(target);
  for (const Vertex_index v : t.vertices())
    if (t.is_boundary(v)) dirichlet.fix_scale_factor(v, 0.0);
  const auto a = IT::conformal_equivalence(t, dirichlet);
  const auto b = IT::conformal_equivalence(t, IT::Conformal_target::disk(IT::Disk_boundary::fixed_lengths));
  expect_sound(t, a);
  for (const Vertex_index v : t.vertices())
    EXPECT_NEAR(a.triangulation.scale_factor(v), b.triangulation.scale_factor(v), 1e-10);
}

TEST(ConformalEquivalence, BadTopologyGivesTypedErrors) {
  // An open cylinder: two boundary loops.
  const Tri cylinder(intrinsic_test::open_cylinder<Mesh>(1.0, 2.0, 12, 4));
  EXPECT_THROW(IT::conformal_equivalence(cylinder, IT::Conformal_target::disk()), IT::Invalid_argument);
  // Two disks: two components.
  Mesh two = intrinsic_test::jittered_flat_grid<Mesh>(3, 1.0, 1, 0.2);
  const Mesh other = intrinsic_test::jittered_flat_grid<Mesh>(3, 1.0, 2, 0.2);
  std::vector<Mesh::Vertex_index> map;
  for (const auto v : other.vertices()) map.push_back(two.add_vertex(other.point(v) + CGAL::Epick::Vector_3(5, 0, 0)));
  for (const auto f : other.faces()) {
    std::vector<Mesh::Vertex_index> c;
    for (const auto v : CGAL::vertices_around_face(other.halfedge(f), other)) c.push_back(map[v.idx()]);
    two.add_face(c[0], c[1], c[2]);
  }
  const Tri t2(two);
  EXPECT_THROW(IT::conformal_equivalence(t2, IT::Conformal_target::disk()), IT::Invalid_argument);
  // A disk target with angle sums mixed in, a bad tolerance.
  const Tri disk(intrinsic_test::jittered_flat_grid<Mesh>(3, 1.0, 1, 0.2));
  IT::Conformal_target mixed = IT::Conformal_target::disk();
  mixed.fix_scale_factor(Vertex_index(0), 1.0);
  EXPECT_THROW(IT::conformal_equivalence(disk, mixed), IT::Invalid_argument);
  EXPECT_THROW(IT::conformal_equivalence(disk, IT::Conformal_target::disk(), IT::parameters::angle_tolerance(-1.0)),
               IT::Invalid_argument);
}

// Every genus-0 surface with one boundary loop of the corpus, circle target.
// A solve either converges, and then its angle error, layout orientation and
// boundary pass the checks, or it says that it did not: converged false, or
// the typed error of a boundary corner that reached pi (the solver works on
// the disk, not on its double, and cannot flip boundary edges; doc/conformal.md).
// What is never allowed: a converged result with a bad layout.
TEST(ConformalCorpusSlow, GenusZeroDisksWithTheCircleBoundary) {
  const std::string dir = INTRINSIC_CGAL_MESHES_DIR;
  const std::vector<std::string> files = intrinsic_test::corpus_files(dir);
  if (files.empty()) GTEST_SKIP() << "no corpus at " << dir;
  std::size_t disks = 0, solved = 0, not_converged = 0, refused = 0, fixed_solved = 0, fixed_refused = 0;
  for (const std::string& name : files) {
    Mesh m;
    try {
      IT::read_surface_mesh((std::filesystem::path(dir) / name).string(), m);
    } catch (const IT::Intrinsic_error&) {
      continue;
    }
    if (m.number_of_faces() == 0) continue;
    std::optional<Tri> t;
    try {
      t.emplace(m);
    } catch (const IT::Invalid_geometry&) {
      continue;  // degenerate faces: not a metric
    }
    const IT::internal::Surface_topology topo = IT::internal::surface_topology(t->complex());
    if (topo.components != 1 || topo.border_loops.size() != 1 || topo.euler_characteristic != 1) continue;
    ++disks;
    SCOPED_TRACE(name);
    const auto start = std::chrono::steady_clock::now();
    std::optional<IT::Conformal_equivalence_result<double>> result;
    try {
      result.emplace(IT::conformal_equivalence(*t, IT::Conformal_target::disk(IT::Disk_boundary::circle),
                                               IT::parameters::angle_tolerance(1e-10)));
    } catch (const IT::Intrinsic_error& e) {
      ++refused;
      std::cout << "[ corpus  ] " << name << ": " << t->number_of_vertices() << " vertices, refused: "
                << std::string(e.what()).substr(0, 110) << "\n";
      continue;
    }
    const auto& r = *result;
    const IT::Conformal_layout lay = IT::conformal_layout(r);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    // The fixed boundary lengths on the same mesh, the same rules.
    try {
      const auto f = IT::conformal_equivalence(*t, IT::Conformal_target::disk(IT::Disk_boundary::fixed_lengths),
                                               IT::parameters::angle_tolerance(1e-10));
      const IT::Conformal_layout fl = IT::conformal_layout(f);
      fixed_solved += f.converged;
      if (f.converged) {
        EXPECT_LE(f.max_angle_error, 1e-9);
        EXPECT_EQ(fl.flipped_triangles, 0u);
        EXPECT_EQ(fl.degenerate_triangles, 0u);
        EXPECT_TRUE(fl.boundary_is_simple);
      }
    } catch (const IT::Intrinsic_error&) {
      ++fixed_refused;
    }
    std::cout << "[ corpus  ] " << name << ": " << t->number_of_vertices() << " vertices, converged " << r.converged
              << ", " << r.newton_iterations << " Newton iterations, " << r.ptolemy_flips << " flips, angle error "
              << r.max_angle_error << ", flipped " << lay.flipped_triangles << ", degenerate "
              << lay.degenerate_triangles << ", simple boundary " << lay.boundary_is_simple << ", uv mismatch "
              << lay.max_vertex_uv_mismatch << ", " << ms << " ms\n";
    if (!r.converged) {
      ++not_converged;
      EXPECT_GT(r.max_angle_error, 1e-10);
      continue;
    }
    ++solved;
    EXPECT_LE(r.max_angle_error, 1e-9);
    expect_embedded(lay, name);
    expect_sound(*t, r);
    EXPECT_LT(circle_deviation(r.triangulation.complex(), lay), 1e-9);
  }
  std::cout << "[ corpus  ] " << disks << " genus-0 one-boundary meshes: " << solved << " solved, " << not_converged
            << " not converged, " << refused << " refused with the circle boundary; with fixed boundary lengths "
            << fixed_solved << " solved, " << fixed_refused << " refused (of those the circle did not refuse)\n";
  EXPECT_GT(solved, 0u);
}

} // namespace
