// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The correspondence of a conformal map: the flips replayed on the integer
// coordinates, the crossings in the hyperbolic metric, the map on the common
// subdivision and its OBJ. Flip sequences come from Penner_triangulation's
// make_Delaunay with random scale factors. Oracles: a development of the strip
// in the upper half-plane written here (ideal points, horocycles, semicircles);
// the light cone laid out in coordinates here; the Euclidean trace of the
// integer coordinates where both metrics agree; areas; an OBJ reader written
// from the format's description.

#include "support/corpus_files.h"
#include "support/generated_meshes.h"

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Conformal/write_conformal_OBJ.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/projective_crossings.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <gtest/gtest.h>

#include "support/uv_obj_reader.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::Vertex_index;
using Traits = IT::Filtered_intrinsic_traits;
using Tri = IT::Intrinsic_triangulation<Traits, IT::Integer_coordinates<Traits>>;
using Penner = IT::internal::Penner_triangulation<double>;
using Mesh3 = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
// The half-plane oracle's number type: 50 digits, since its ideal points
// cluster exponentially along a strip (in long double it lost 0.38 on a strip
// of 60 faces where this one and the library agree to 1e-16).
using LD = boost::multiprecision::cpp_bin_float_50;
using std::abs, std::exp, std::isfinite, std::sqrt;

std::vector<std::array<double, 3>> points_of(const Mesh3& m) {
  std::vector<std::array<double, 3>> p;
  for (const auto v : m.vertices()) p.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
  return p;
}

// A mesh with one boundary loop closed into a box: a copy reversed at height
// h, joined to it by a band of triangles along the boundary. On a surface with
// boundary the decorated Delaunay triangulation that make_Delaunay reaches
// (border edges never flipped) need not satisfy the triangle inequality near
// the border (measured: 1 to 56 of 288 faces on 12 x 12 jittered grids with
// sd 1 to 3), so there is no flat layout face by face; on a closed surface there is.
Mesh3 closed_box(const Mesh3& m, double h) {
  Mesh3 d = m;
  std::vector<Mesh3::Vertex_index> top;
  for (const auto v : m.vertices()) top.push_back(d.add_vertex(m.point(v) + CGAL::Epick::Vector_3(0, 0, h)));
  for (const auto f : m.faces()) {
    std::vector<Mesh3::Vertex_index> c;
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(top[v.idx()]);
    d.add_face(c[0], c[2], c[1]);
  }
  Mesh3::Halfedge_index b0;
  for (const auto g : m.halfedges())
    if (m.is_border(g)) b0 = g;
  Mesh3::Halfedge_index g = b0;
  do {  // border halfedge a -> b: the band's quad a, b, top b, top a
    const auto a = m.source(g), b = m.target(g);
    d.add_face(a, b, top[b.idx()]);
    d.add_face(a, top[b.idx()], top[a.idx()]);
    g = m.next(g);
  } while (g != b0);
  return d;
}

Penner penner_of(const Tri& t) {
  std::vector<double> l;
  for (const double x : t.lengths()) l.push_back(std::log(x));
  return Penner(t.complex(), l);
}

// A conformal map's data without its solver: random scale factors, the
// decorated Delaunay flips they call for.
struct Map_data {
  Penner final;
  std::vector<Edge_index> flips;
};
Map_data random_map(const Tri& input, double sd, unsigned seed) {
  Map_data d{penner_of(input), {}};
  std::mt19937 rng(seed);
  std::normal_distribution<double> u(0, sd);
  for (const Vertex_index v : input.vertices()) d.final.set_scale_factor(v, u(rng));
  d.final.make_Delaunay([&](Edge_index e) { d.flips.push_back(e); });
  return d;
}

// ---------- The upper half-plane oracle --------------------------------------
// Ideal points on the real line with horocycles (Euclidean circles tangent to
// it, of diameter D); Penner length l between horocycles at x, y: l^2 =
// (x - y)^2 / (D_x D_y). A strip is developed face by face: the far vertex w
// across edge xy has |w - x| / |w - y| = l_wx sqrt(D_x) / (l_wy sqrt(D_y)), on
// the other side of the semicircle xy than the face's apex.
struct Ideal_point {
  LD x, D;
};
Ideal_point across(const Ideal_point& x, const Ideal_point& y, const Ideal_point& apex, LD lwx, LD lwy) {
  const LD rho = lwx * sqrt(x.D) / (lwy * sqrt(y.D));
  const bool apex_under = (apex.x > x.x) != (apex.x > y.x);
  const LD w = apex_under ? (x.x - rho * y.x) / (1 - rho) : (x.x + rho * y.x) / (1 + rho);
  return {w, (w - x.x) * (w - x.x) / (lwx * lwx * x.D)};
}
// e^d, d the signed distance of point (X, Y) from the horocycle at p.
LD horo_exp(const Ideal_point& p, LD X, LD Y) { return ((X - p.x) * (X - p.x) + Y * Y) / (p.D * Y); }
// The point where geodesics (a, b) and (c, d) cross.
std::array<LD, 2> crossing_point(LD a, LD b, LD c, LD d) {
  const LD m1 = (a + b) / 2, r1 = abs(a - b) / 2, m2 = (c + d) / 2, r2 = abs(c - d) / 2;
  const LD X = (r1 * r1 - r2 * r2 + m2 * m2 - m1 * m1) / (2 * (m2 - m1));
  const LD h2 = r1 * r1 - (X - m1) * (X - m1);
  return {X, h2 > 0 ? LD(sqrt(h2)) : LD(0)};
}
struct Oracle_crossing {
  LD t_input, t_arc;
};
// A developed face: the ideal points at the sources of h, next(h), prev(h).
struct Developed_face {
  Halfedge_index h;
  std::array<Ideal_point, 3> p;
};
template <class Length>
Developed_face develop_across(const IT::Delta_complex& in, const Developed_face& F, Halfedge_index c, const Length& L) {
  const std::array<Halfedge_index, 3> side{F.h, in.next(F.h), in.prev(F.h)};
  const int i = int(std::find(side.begin(), side.end(), c) - side.begin());
  EXPECT_LT(i, 3) << "the strip's faces do not follow each other";
  const Ideal_point &src = F.p[i % 3], &tgt = F.p[(i + 1) % 3], &apex = F.p[(i + 2) % 3];
  const Halfedge_index o = IT::Delta_complex::opposite(c);
  return {o, {tgt, src, across(src, tgt, apex, L(in.next(o)), L(in.prev(o)))}};
}
template <class Length>
const Ideal_point& at_source(const IT::Delta_complex& in, const Developed_face& F, Halfedge_index c) {
  if (c == F.h) return F.p[0];
  return c == in.next(F.h) ? F.p[1] : F.p[2];
}

// The crossings of the arc through input halfedges g (each from the right of
// the arc to its left), of Penner lengths L, with scale factors us, ue at its
// ends for the parameter along the arc (u = 0: the input's decoration). The
// development starts at the middle face (at ideal points 0, 1, apex), so that
// the points cluster half as much as from an end.
template <class Length>
std::vector<Oracle_crossing> half_plane_crossings(const IT::Delta_complex& in, const std::vector<Halfedge_index>& g,
                                                  const Length& L, LD us, LD ue, LD apex) {
  const std::size_t n = g.size(), m = n / 2;
  const auto sq = [](LD x) { return x * x; };
  const Halfedge_index gm = g[m];
  const LD ab = 1 / sq(L(gm)), as = sq(apex) / sq(L(in.prev(gm))), bs = sq(1 - apex) / sq(L(in.next(gm)));
  const LD Da = sqrt(ab * as / bs);
  std::vector<Developed_face> F(n + 1);
  F[m] = {gm, {Ideal_point{0, Da}, Ideal_point{1, ab / Da}, Ideal_point{apex, as / Da}}};
  for (std::size_t k = m; k < n; ++k) F[k + 1] = develop_across(in, F[k], g[k], L);
  for (std::size_t k = m; k > 0; --k) F[k - 1] = develop_across(in, F[k], IT::Delta_complex::opposite(g[k - 1]), L);
  Ideal_point S = at_source<Length>(in, F[0], in.prev(g[0]));
  Ideal_point E = at_source<Length>(in, F[n], in.prev(IT::Delta_complex::opposite(g[n - 1])));
  S.D *= exp(-us);
  E.D *= exp(-ue);
  std::vector<Oracle_crossing> out;
  for (std::size_t k = 0; k < n; ++k) {
    const Ideal_point &A = at_source<Length>(in, F[k], g[k]), &B = at_source<Length>(in, F[k], in.next(g[k]));
    const auto [X, Y] = crossing_point(S.x, E.x, A.x, B.x);
    const LD ha = horo_exp(A, X, Y), hb = horo_exp(B, X, Y), hs = horo_exp(S, X, Y), he = horo_exp(E, X, Y);
    out.push_back({ha / (ha + hb), hs / (hs + he)});
  }
  return out;
}
// The same, from the first placement of the middle face whose development stays finite (a vertex
// developed at infinity is a placement's accident, e.g. on the symmetric faces of the box's band).
template <class Length>
std::vector<Oracle_crossing> half_plane_crossings(const IT::Delta_complex& in, const std::vector<Halfedge_index>& g,
                                                  const Length& L, LD us, LD ue) {
  std::vector<Oracle_crossing> out;
  for (const LD& apex : {LD(3), LD(-2), LD(0.4), LD(7.5)}) {
    out = half_plane_crossings(in, g, L, us, ue, apex);
    if (std::all_of(out.begin(), out.end(),
                    [](const Oracle_crossing& x) { return isfinite(x.t_input) && isfinite(x.t_arc); }))
      break;
  }
  return out;
}

std::vector<Halfedge_index> crossed_input_halfedges(const Tri& t, Halfedge_index h) {
  std::vector<Halfedge_index> g;
  const std::int64_t n = t.correspondence().normal_coordinate(t.edge(h));
  for (std::int64_t p = 0; p < n; ++p) g.push_back(t.correspondence().crossing_input_halfedge(t, h, p));
  return g;
}

Tri replayed(const Tri& input, const Map_data& d) {
  Tri t = input;
  IT::replay_conformal_flips(t, std::span<const Edge_index>(d.flips), d.final);
  return t;
}

// (a) Light-cone crossings against the half-plane development, with and without scale factors.
// Strips shorter than min_crossings are skipped (the multiprecision oracle costs).
void compare_with_half_plane(const Tri& input, const Map_data& d, double tol, std::size_t& longest, double& worst,
                             std::size_t min_crossings = 1) {
  const Tri t = replayed(input, d);
  const auto& corr = t.correspondence();
  const auto L = [&](Halfedge_index h) { return corr.input_length(h); };
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const auto g = crossed_input_halfedges(t, h);
    if (g.size() < min_crossings) continue;
    long double lf = 0, lb = 0;
    const auto mine = IT::internal::projective_crossings(corr.input(), std::span<const Halfedge_index>(g), L, lf, lb);
    const LD us(d.final.scale_factor(t.source(h))), ue(d.final.scale_factor(t.target(h)));
    const auto ref0 = half_plane_crossings(corr.input(), g, L, LD(0), LD(0));
    const auto refu = half_plane_crossings(corr.input(), g, L, us, ue);
    longest = std::max(longest, g.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double e1 = std::fabs(mine[k].t_input - double(ref0[k].t_input));
      const double e2 = std::fabs(IT::internal::arc_parameter(mine[k], 0, 0) - double(ref0[k].t_arc));
      const double e3 =
          std::fabs(IT::internal::arc_parameter(mine[k], (long double)(us), (long double)(ue)) - double(refu[k].t_arc));
      worst = std::max({worst, e1, e2, e3});
      ASSERT_LT(e1, tol) << "edge " << e.idx() << " crossing " << k << " of " << g.size();
      ASSERT_LT(e2, tol) << "edge " << e.idx() << " crossing " << k << " of " << g.size();
      ASSERT_LT(e3, tol) << "edge " << e.idx() << " crossing " << k << " of " << g.size();
    }
  }
}

TEST(ConformalCorrespondence, LightConeCrossingsMatchTheHalfPlaneDevelopment) {
  for (const double sd : {1.0, 2.0, 3.0}) {
    const Mesh3 m = closed_box(intrinsic_test::jittered_flat_grid<Mesh3>(10, 1.0, 7u + unsigned(sd), 0.3), 0.1);
    const Tri input(m);
    const Map_data d = random_map(input, sd, 11u + unsigned(sd));
    std::size_t longest = 0;
    double worst = 0;
    compare_with_half_plane(input, d, 1e-9, longest, worst);
    std::cout << "[ measured ] sd " << sd << ": " << d.flips.size() << " flips, longest strip compared " << longest
              << ", max |t - t_half_plane| " << worst << "\n";
    EXPECT_GE(longest, 3u);
  }
}

using LC = long double;  // the light-cone tests' own number type
// Long strips: a steep smooth conformal factor on a finer box.
TEST(ConformalCorrespondence, LongStripsMatchTheHalfPlaneDevelopment) {
  const Mesh3 m = closed_box(intrinsic_test::jittered_flat_grid<Mesh3>(20, 1.0, 5u, 0.3), 0.05);
  const Tri input(m);
  const auto pts = points_of(m);
  Map_data d{penner_of(input), {}};
  for (const Vertex_index v : input.vertices()) {
    const auto& p = pts[v.idx()];
    d.final.set_scale_factor(v, 40 * p[0] + 20 * p[1] * p[1]);
  }
  d.final.make_Delaunay([&](Edge_index e) { d.flips.push_back(e); });
  std::size_t longest = 0;
  double worst = 0;
  compare_with_half_plane(input, d, 1e-9, longest, worst, 30);
  Tri t = replayed(input, d);
  IT::Conformal_crossing_report report;
  const auto start = std::chrono::steady_clock::now();
  const auto s = IT::make_conformal_common_subdivision(t, d.final, &report);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ measured ] u = 40 x + 20 y^2: " << d.flips.size() << " flips, " << report.crossings
            << " crossings, longest strip " << longest << ", max |t - t_half_plane| " << worst
            << ", strip length error (log) " << report.max_strip_log_length_error << ", subdivision " << ms
            << " ms for " << s.number_of_faces() << " faces\n";
  EXPECT_GE(longest, 50u);
  EXPECT_LT(report.max_strip_log_length_error, 1e-9);
}

// Light-cone vectors of a face of Penner lengths lab, lbc, lca laid out in coordinates (the test's own layout).
using V3 = std::array<LC, 3>;
LC lorentz(const V3& x, const V3& y) { return x[0] * y[0] + x[1] * y[1] - x[2] * y[2]; }
std::array<V3, 3> light_cone_face(LC lab, LC lbc, LC lca) {
  const LC r = lab / std::sqrt(LC(2));
  return {V3{-r, 0, r}, V3{r, 0, r},
          V3{(lca * lca - lbc * lbc) / (2 * r), lca * lbc / r, (lca * lca + lbc * lbc) / (2 * r)}};
}
// -<X, p_j> / sqrt(-<X, X>) for X = sum b_i p_i: Lorentz invariants of the point and the decoration.
std::array<LC, 3> invariants(const std::array<V3, 3>& p, const std::array<LC, 3>& b) {
  V3 X{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) X[c] += b[i] * p[i][c];
  const LC n = std::sqrt(-lorentz(X, X));
  return {-lorentz(X, p[0]) / n, -lorentz(X, p[1]) / n, -lorentz(X, p[2]) / n};
}

// (b) Projective interpolation under a change of decoration, and across an edge.
TEST(ConformalCorrespondence, ProjectiveInterpolationUnderScaleFactors) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> len(0.2, 3), bar(0.05, 1);
  std::normal_distribution<double> un(0, 2);
  double worst = 0, wrong_sign = 1e300;
  for (int trial = 0; trial < 200; ++trial) {
    const LC lab = len(rng), lbc = len(rng), lca = len(rng);
    const std::array<LC, 3> u{un(rng), un(rng), un(rng)};
    const std::array<LC, 3> b{bar(rng), bar(rng), bar(rng)};
    const auto p = light_cone_face(lab, lbc, lca);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(double(lorentz(p[i], p[i])), 0, 1e-12);
    EXPECT_NEAR(double(-lorentz(p[0], p[1])), double(lab * lab), 1e-12 * double(lab * lab));
    const auto pu = light_cone_face(lab * std::exp((u[0] + u[1]) / 2), lbc * std::exp((u[1] + u[2]) / 2),
                                    lca * std::exp((u[2] + u[0]) / 2));
    const auto q = invariants(p, b);
    const std::array<LC, 3> bm{b[0] * std::exp(-u[0]), b[1] * std::exp(-u[1]), b[2] * std::exp(-u[2])};
    const std::array<LC, 3> bp{b[0] * std::exp(u[0]), b[1] * std::exp(u[1]), b[2] * std::exp(u[2])};
    const auto qm = invariants(pu, bm), qp = invariants(pu, bp);
    LC wrong = 0;
    for (int j = 0; j < 3; ++j) {
      const LC expected = q[j] * std::exp(u[j]);
      worst = std::max(worst, double(std::fabs(qm[j] / expected - 1)));
      wrong = std::max(wrong, std::fabs(qp[j] / expected - 1));
    }
    if (std::fabs(u[0] - u[1]) + std::fabs(u[1] - u[2]) > 0.5) wrong_sign = std::min(wrong_sign, double(wrong));
    // Across edge ab: the face abd (d on the other side) gives the same point of the edge.
    const LC lbd = len(rng), lda = len(rng), t = bar(rng);
    const auto p2 = light_cone_face(lab, lda, lbd);  // halfedge b -> a: corners b, a, d
    const auto q1 = invariants(p, {1 - t, t, 0}), q2 = invariants(p2, {t, 1 - t, 0});
    EXPECT_NEAR(double(q1[0] / q2[1]), 1, 1e-12);
    EXPECT_NEAR(double(q1[1] / q2[0]), 1, 1e-12);
  }
  std::cout << "[ measured ] b~ = b e^-u: max relative invariant error " << worst
            << "; with b e^+u the smallest error is " << wrong_sign << "\n";
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(wrong_sign, 1e-3);
}

// The library's crossings of an arc from either end are the same points.
TEST(ConformalCorrespondence, CrossingsFromEitherEndAgree) {
  const Mesh3 m = closed_box(intrinsic_test::jittered_flat_grid<Mesh3>(12, 1.0, 3u, 0.3), 0.1);
  const Tri input(m);
  const Map_data d = random_map(input, 3.0, 17u);
  const Tri t = replayed(input, d);
  const auto& corr = t.correspondence();
  const auto L = [&](Halfedge_index h) { return corr.input_length(h); };
  double worst = 0;
  std::size_t arcs = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const auto g = crossed_input_halfedges(t, h), r = crossed_input_halfedges(t, t.opposite(h));
    ASSERT_EQ(g.size(), r.size());
    if (g.empty()) continue;
    ++arcs;
    long double a, b;
    const auto x = IT::internal::projective_crossings(corr.input(), std::span<const Halfedge_index>(g), L, a, b);
    const auto y = IT::internal::projective_crossings(corr.input(), std::span<const Halfedge_index>(r), L, a, b);
    const std::size_t n = g.size();
    const long double us = d.final.scale_factor(t.source(h)), ue = d.final.scale_factor(t.target(h));
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(r[n - 1 - k], t.opposite(g[k]));
      worst = std::max(worst, std::fabs(x[k].t_input - (1 - y[n - 1 - k].t_input)));
      worst = std::max(worst, std::fabs(IT::internal::arc_parameter(x[k], us, ue) -
                                        (1 - IT::internal::arc_parameter(y[n - 1 - k], ue, us))));
    }
  }
  std::cout << "[ measured ] " << arcs << " arcs, max difference between both ends " << worst << "\n";
  EXPECT_GT(arcs, 10u);
  EXPECT_LT(worst, 1e-12);
}

// ---------- The common subdivision and the map ------------------------------

// Per final halfedge the uv of its source, each final face laid out on its own (h0 along +x).
std::vector<std::array<double, 2>> face_by_face_uv(const Penner& P) {
  const auto& dc = P.complex();
  std::vector<std::array<double, 2>> uv(dc.halfedge_capacity(), std::array<double, 2>{0, 0});
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h0 = dc.halfedge(f), h1 = dc.next(h0), h2 = dc.next(h1);
    const double a = P.current_length(h0), b = P.current_length(h1), c = P.current_length(h2);
    const double x = (a * a + c * c - b * b) / (2 * a);
    uv[h0.idx()] = {0, 0};
    uv[h1.idx()] = {a, 0};
    uv[h2.idx()] = {x, std::sqrt(std::max(0.0, c * c - x * x))};
  }
  return uv;
}

double polygon_area(const std::vector<std::array<double, 2>>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    s += a[0] * b[1] - a[1] * b[0];
  }
  return s / 2;
}

// The OBJ read by the reader written from its description (test/support/uv_obj_reader.h).
intrinsic_test::Uv_obj read_obj(const std::string& text) {
  std::istringstream in(text);
  return intrinsic_test::read_uv_obj(in);
}

// The OBJ of m read back agrees with m: points, faces, per-corner uvs.
void check_obj(const IT::Conformal_map_polygons& m, std::size_t expected_vt) {
  std::ostringstream out;
  const std::size_t nvt = IT::write_conformal_OBJ(out, m);
  const intrinsic_test::Uv_obj o = read_obj(out.str());
  ASSERT_EQ(o.v.size(), m.points.size());
  for (std::size_t i = 0; i < o.v.size(); ++i) EXPECT_EQ(o.v[i], m.points[i]);
  ASSERT_EQ(o.vt.size(), nvt);
  if (expected_vt) {
    EXPECT_EQ(o.vt.size(), expected_vt);
  }
  ASSERT_EQ(o.f.size(), m.number_of_faces());
  for (std::size_t f = 0; f < o.f.size(); ++f) {
    ASSERT_EQ(o.f[f].size(), m.face_offsets[f + 1] - m.face_offsets[f]);
    for (std::size_t k = 0; k < o.f[f].size(); ++k) {
      const std::size_t c = m.face_offsets[f] + k;
      EXPECT_EQ(o.f[f][k][0], m.corner_vertex[c]);
      EXPECT_EQ(o.vt[o.f[f][k][1]], m.corner_uv[c]);
    }
  }
}

// (c) u = 0, no flips: the subdivision is the input.
TEST(ConformalCorrespondence, WithoutScaleFactorsOrFlipsTheSubdivisionIsTheInput) {
  const Mesh3 m = intrinsic_test::jittered_flat_grid<Mesh3>(6, 1.0, 2u, 0.3);
  const Tri input(m);
  const Penner P = penner_of(input);
  const auto pts = points_of(m);
  std::vector<std::array<double, 2>> uv(input.complex().halfedge_capacity());
  for (const Halfedge_index h : input.complex().halfedges()) {
    const auto& p = pts[input.source(h).idx()];
    uv[h.idx()] = {p[0], p[1]};
  }
  const std::vector<Edge_index> no_flips;
  const auto map = IT::conformal_common_subdivision(input, pts, no_flips, P, uv);  // the documented call
  EXPECT_EQ(map.points.size(), std::size_t(input.number_of_vertices()));
  EXPECT_EQ(map.number_of_faces(), std::size_t(input.number_of_faces()));
  for (std::size_t f = 0; f < map.number_of_faces(); ++f) {
    EXPECT_EQ(map.face_offsets[f + 1] - map.face_offsets[f], 3u);
    EXPECT_EQ(map.input_face[f], map.final_face[f]);
  }
  for (std::size_t c = 0; c < map.corner_vertex.size(); ++c) {
    const auto& p = map.points[map.corner_vertex[c]];
    EXPECT_EQ(map.corner_uv[c][0], p[0]);
    EXPECT_EQ(map.corner_uv[c][1], p[1]);
  }
  check_obj(map, map.points.size());
}

// A polar grid of an annulus sector: every cell an isosceles trapezoid (cocircular), split by a diagonal.
Mesh3 polar_grid(int rings, int sectors, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.5, 1.5);
  std::vector<double> r{1.0}, a{0.0};
  for (int i = 0; i < rings; ++i) r.push_back(r.back() + 0.3 * step(rng));
  for (int j = 0; j < sectors; ++j) a.push_back(a.back() + 0.15 * step(rng));
  Mesh3 m;
  std::vector<Mesh3::Vertex_index> v;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= sectors; ++j) v.push_back(m.add_vertex({r[i] * std::cos(a[j]), r[i] * std::sin(a[j]), 0}));
  const auto at = [&](int i, int j) { return v[std::size_t(i * (sectors + 1) + j)]; };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.add_face(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  return m;
}

// (c) u = 0 and flips in cocircular quadrilaterals only: both metrics agree, so
// the hyperbolic crossings are the Euclidean ones of the integer coordinates' trace.
TEST(ConformalCorrespondence, CocircularFlipsGiveTheEuclideanCrossings) {
  const Mesh3 m = polar_grid(6, 8, 4u);
  const Tri input(m);
  const auto pts = points_of(m);
  Map_data d{penner_of(input), {}};
  Tri euclid = input;
  const auto& dc = input.complex();
  for (const Edge_index e : dc.edges()) {
    const auto& p = pts[dc.source(dc.halfedge(e)).idx()];
    const auto& q = pts[dc.target(dc.halfedge(e)).idx()];
    const double rp = std::hypot(p[0], p[1]), rq = std::hypot(q[0], q[1]);
    if (std::fabs(rp - rq) < 1e-9 || std::fabs(std::atan2(p[1], p[0]) - std::atan2(q[1], q[0])) < 1e-9) continue;
    if (input.is_boundary(e)) continue;
    d.final.Ptolemy_flip(e);
    d.flips.push_back(e);
    ASSERT_EQ(euclid.flip(e), IT::Flip_status::flipped);
  }
  ASSERT_EQ(d.flips.size(), 48u);
  Tri t = replayed(input, d);
  IT::Conformal_crossing_report report;
  const auto s = IT::make_conformal_common_subdivision(t, d.final, &report);
  double worst = 0, worst_length = 0;
  for (const Edge_index e : t.edges()) {
    worst_length = std::max(worst_length, std::fabs(t.length(e) - euclid.length(e)) / euclid.length(e));
    const auto tr = euclid.correspondence().trace(euclid, t.halfedge(e));
    ASSERT_EQ(tr.crossings.size(), s.number_of_crossings(e));
    for (std::size_t j = 0; j < tr.crossings.size(); ++j) {
      const std::size_t i = s.crossing_vertex(e, j);
      ASSERT_EQ(s.crossing_input_halfedge(i), tr.crossings[j].input_halfedge);
      worst = std::max({worst, std::fabs(s.crossing_t_input(i) - tr.crossings[j].t_input),
                        std::fabs(s.crossing_t_intrinsic(i) - tr.crossings[j].t_intrinsic)});
    }
  }
  std::cout << "[ measured ] cocircular flips: " << report.crossings << " crossings, max |t - t_Euclidean| " << worst
            << ", max relative length difference " << worst_length << "\n";
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_length, 1e-12);
  EXPECT_EQ(report.crossings, 48u);
  // The flat layout of the final triangulation is the plane itself: one vt per vertex, uv = xy.
  std::vector<std::array<double, 2>> uv(t.complex().halfedge_capacity());
  for (const Halfedge_index h : t.complex().halfedges()) {
    const auto& p = pts[t.source(h).idx()];
    uv[h.idx()] = {p[0], p[1]};
  }
  const auto map = IT::conformal_map_polygons(s, t, std::span<const std::array<double, 3>>(pts),
                                              std::span<const std::array<double, 2>>(uv));
  double uv_error = 0;
  for (std::size_t c = 0; c < map.corner_vertex.size(); ++c) {
    const auto& p = map.points[map.corner_vertex[c]];
    uv_error = std::max({uv_error, std::fabs(map.corner_uv[c][0] - p[0]), std::fabs(map.corner_uv[c][1] - p[1])});
  }
  EXPECT_LT(uv_error, 1e-12);
  check_obj(map, map.points.size());
}

// (d) The subdivision's invariants with random scale factors.
void check_map(const Tri& input, const std::vector<std::array<double, 3>>& pts, const Map_data& d,
               const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  Tri t = input;
  const auto replay = IT::replay_conformal_flips(t, std::span<const Edge_index>(d.flips), d.final);
  IT::Conformal_crossing_report report;
  const auto s = IT::make_conformal_common_subdivision(t, d.final, &report);
  const auto uv = face_by_face_uv(d.final);
  const auto map = IT::conformal_map_polygons(s, t, std::span<const std::array<double, 3>>(pts),
                                              std::span<const std::array<double, 2>>(uv));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(replay.max_log_length_deviation, 0.0);
  // The closed-form counts of the normal coordinates, and the input's Euler characteristic.
  EXPECT_EQ(s.counts(), IT::common_subdivision_counts(t)) << name;
  const long chi = long(input.number_of_vertices()) - long(input.number_of_edges()) + long(input.number_of_faces());
  EXPECT_EQ(long(s.number_of_vertices()) - long(s.number_of_edges()) + long(s.number_of_faces()), chi) << name;
  using Sub = IT::Common_subdivision<Tri>;
  // Parameters in (0, 1), monotone along both edges.
  for (std::size_t i = s.number_of_intrinsic_vertices(); i < s.number_of_vertices(); ++i) {
    ASSERT_GT(s.crossing_t_input(i), 0.0);
    ASSERT_LT(s.crossing_t_input(i), 1.0);
    ASSERT_GT(s.crossing_t_intrinsic(i), 0.0);
    ASSERT_LT(s.crossing_t_intrinsic(i), 1.0);
    const std::size_t j = s.next_along_input(i);
    if (s.kind(j) == Sub::Vertex_kind::crossing) {
      const bool same = s.crossing_input_halfedge(j) == s.crossing_input_halfedge(i);
      ASSERT_TRUE(same || s.crossing_input_halfedge(j) == IT::Delta_complex::opposite(s.crossing_input_halfedge(i)));
      const double tj = same ? s.crossing_t_input(j) : 1 - s.crossing_t_input(j);
      ASSERT_GT(tj, s.crossing_t_input(i)) << name << ": crossings out of order along an input edge";
    }
  }
  for (const Edge_index e : t.edges())
    for (std::size_t j = 1; j < s.number_of_crossings(e); ++j) {
      ASSERT_GT(s.crossing_t_intrinsic(s.crossing_vertex(e, j)), s.crossing_t_intrinsic(s.crossing_vertex(e, j - 1)))
          << name << ": crossings out of order along final edge " << e.idx();
    }
  // Positive areas on the input (in the input face's layout) and in uv; uv areas sum to the final face's.
  const auto& in = t.correspondence().input();
  std::vector<double> uv_sum(t.complex().face_capacity(), 0.0);
  double min_input = 1e300, min_uv = 1e300, worst_sum = 0;
  for (std::size_t f = 0; f < map.number_of_faces(); ++f) {
    const Face_index F = s.input_face(f);
    const Halfedge_index g0 = in.halfedge(F), g1 = in.next(g0), g2 = in.next(g1);
    const double a = t.correspondence().input_length(g0), b = t.correspondence().input_length(g1),
                 c = t.correspondence().input_length(g2);
    const double x = (a * a + c * c - b * b) / (2 * a), y = std::sqrt(std::max(0.0, c * c - x * x));
    const std::array<std::array<double, 2>, 3> P{std::array<double, 2>{0, 0}, {a, 0}, {x, y}};
    std::vector<std::array<double, 2>> on_input, on_uv;
    for (std::size_t k = 0; k < s.face_vertices(f).size(); ++k) {
      const auto& w = s.input_barycentric(f, k);
      on_input.push_back({w[0] * P[0][0] + w[1] * P[1][0] + w[2] * P[2][0], w[0] * P[0][1] + w[1] * P[1][1] + w[2] * P[2][1]});
      on_uv.push_back(map.corner_uv[map.face_offsets[f] + k]);
    }
    const double ai = polygon_area(on_input), au = polygon_area(on_uv);
    min_input = std::min(min_input, ai / (a * y / 2));
    min_uv = std::min(min_uv, au);
    EXPECT_GT(ai, 0.0) << name << ": subdivision face " << f << " has no positive area on the input";
    EXPECT_GT(au, 0.0) << name << ": subdivision face " << f << " has no positive area in uv";
    uv_sum[map.final_face[f].idx()] += au;
  }
  for (const Face_index F : t.complex().faces()) {
    const Halfedge_index h = t.complex().halfedge(F);
    const double area = t.length(h) * uv[t.complex().prev(h).idx()][1] / 2;
    worst_sum = std::max(worst_sum, std::fabs(uv_sum[F.idx()] - area) / area);
  }
  EXPECT_LT(worst_sum, 1e-9) << name;
  std::cout << "[ measured ] " << name << ": " << d.flips.size() << " flips, " << report.crossings
            << " crossings, longest strip " << report.longest_strip << ", strip length error (log) "
            << report.max_strip_log_length_error << ", smallest face (input, relative) " << min_input
            << ", uv area sums relative error " << worst_sum << ", " << ms << " ms\n";
  EXPECT_LT(report.max_strip_log_length_error, 1e-9) << name;
  check_obj(map, 0);
}

TEST(ConformalCorrespondence, RandomScaleFactorsOnAJitteredGrid) {
  for (const double sd : {1.0, 2.0, 3.0}) {
    const Mesh3 m = closed_box(intrinsic_test::jittered_flat_grid<Mesh3>(12, 1.0, 21u + unsigned(sd), 0.3), 0.1);
    ASSERT_TRUE(CGAL::is_closed(m));
    const Tri input(m);
    check_map(input, points_of(m), random_map(input, sd, 31u + unsigned(sd)), "grid sd " + std::to_string(sd));
  }
}

TEST(ConformalCorrespondence, RandomScaleFactorsOnCorpusMeshes) {
  const std::filesystem::path dir(INTRINSIC_CGAL_MESHES_DIR);
  const auto files = intrinsic_test::corpus_files(dir);
  if (files.empty()) GTEST_SKIP() << "no CGAL data meshes in " << dir;
  for (const auto& [name, sd] : {std::pair<std::string, double>{"sphere.off", 2.0}, {"elephant.off", 1.0}}) {
    if (std::find(files.begin(), files.end(), name) == files.end()) continue;
    Mesh3 mesh;
    IT::read_surface_mesh((dir / name).string(), mesh, IT::Read_options{});
    const Tri input(mesh);
    check_map(input, points_of(mesh), random_map(input, sd, 41u), name);
  }
}

// Bad input: typed errors.
TEST(ConformalCorrespondence, BadInputThrowsTypedErrors) {
  const Mesh3 m = intrinsic_test::jittered_flat_grid<Mesh3>(4, 1.0, 2u, 0.3);
  const Tri input(m);
  const Map_data d = random_map(input, 2.0, 3u);
  ASSERT_FALSE(d.flips.empty());
  Tri t = input;
  std::vector<Edge_index> fewer(d.flips.begin(), d.flips.end() - 1);
  EXPECT_THROW(IT::replay_conformal_flips(t, std::span<const Edge_index>(fewer), d.final), IT::Invalid_argument);
  Tri t2 = input;
  std::vector<Edge_index> border{Edge_index()};
  for (const Edge_index e : input.edges())
    if (input.is_boundary(e)) border[0] = e;
  EXPECT_THROW(IT::replay_conformal_flips(t2, std::span<const Edge_index>(border), d.final), IT::Invalid_argument);
  Tri t3 = input;
  IT::replay_conformal_flips(t3, std::span<const Edge_index>(d.flips), d.final);
  EXPECT_THROW(IT::replay_conformal_flips(t3, std::span<const Edge_index>(d.flips), d.final), IT::Invalid_argument);
}

}  // namespace
