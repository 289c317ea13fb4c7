// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Specification tests of the plane geometry toolkit (internal/Geometry/):
// apexes of triangles laid out from their side lengths, face and diamond
// layouts, circumcenters, barycentric coordinates, clamping to the simplex,
// and faces unfolded across an edge.
//
// The oracles are the points themselves: triangles whose points are known (in
// the plane or in space, with CGAL's Simple_cartesian kernel) give the side
// lengths, and a layout must reproduce the distances, the orientation and,
// for a plane triangle laid out on its own base, the points; barycentric
// coordinates and circumcenters are compared with CGAL's
// triangle_coordinates_2 and circumcenter. Each check runs with double (to a
// tolerance) and with CORE::Expr (exactly).

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/face_unfolding.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>

#include <CGAL/Barycentric_coordinates_2/triangle_coordinates_2.h>
#include <CGAL/CORE_Expr.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <type_traits>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace G = CGAL::Intrinsic_triangulations::internal;
using IT::Delta_complex;
using IT::Face_index;
using IT::Halfedge_index;
using G::Barycentric_formula;
using G::Base_frame;

template <class FT> using V = G::Vector_2<FT>;
template <class FT> using K = CGAL::Simple_cartesian<FT>;

// a == b exactly for exact number types, to a relative tolerance for double.
template <class FT>
::testing::AssertionResult same(const FT& a, const FT& b, double scale = 1) {
  if constexpr (std::is_floating_point_v<FT>) {
    if (std::abs(a - b) <= 1e-12 * scale) return ::testing::AssertionSuccess();
  } else {
    if (a == b) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << CGAL::to_double(a) << " != " << CGAL::to_double(b);
}
template <class FT>
::testing::AssertionResult same(const V<FT>& a, const V<FT>& b, double scale = 1) {
  const auto x = same(a.x, b.x, scale), y = same(a.y, b.y, scale);
  if (x && y) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << CGAL::to_double(a.x) << ", " << CGAL::to_double(a.y) << ") != ("
                                       << CGAL::to_double(b.x) << ", " << CGAL::to_double(b.y) << ")";
}

template <class FT> FT distance(const typename K<FT>::Point_3& p, const typename K<FT>::Point_3& q) {
  using CGAL::sqrt;
  using std::sqrt;
  return sqrt(CGAL::squared_distance(p, q));
}
template <class FT> FT distance(const typename K<FT>::Point_2& p, const typename K<FT>::Point_2& q) {
  using CGAL::sqrt;
  using std::sqrt;
  return sqrt(CGAL::squared_distance(p, q));
}
template <class FT> V<FT> vec(const typename K<FT>::Point_2& p) { return {p.x(), p.y()}; }

// Triangles in space, counterclockwise seen from where their layouts put the apex above the base.
template <class FT> std::vector<std::array<typename K<FT>::Point_3, 3>> space_triangles() {
  using P3 = typename K<FT>::Point_3;
  return {{P3(0, 0, 0), P3(4, 0, 0), P3(1, 3, 0)},
          {P3(1, 2, 3), P3(-2, 5, 1), P3(4, 4, -2)},
          {P3(0, 0, 0), P3(10, 1, 0), P3(FT(5), FT(1) / FT(100), FT(1))},      // a needle
          {P3(3, 1, 4), P3(1, 5, 9), P3(2, 6, 5)}};
}

// ---- Vector_2 ---------------------------------------------------------------

template <class FT> void check_vector_operations() {
  const V<FT> a{FT(3), FT(-2)}, b{FT(1), FT(5)};
  EXPECT_TRUE(same(a + b, V<FT>{FT(4), FT(3)}));
  EXPECT_TRUE(same(a - b, V<FT>{FT(2), FT(-7)}));
  EXPECT_TRUE(same(FT(2) * a, V<FT>{FT(6), FT(-4)}));
  EXPECT_TRUE(same(a / FT(2), V<FT>{FT(3) / FT(2), FT(-1)}));
  EXPECT_TRUE(same(G::dot(a, b), FT(-7)));
  EXPECT_TRUE(same(G::cross(a, b), FT(17)));
  EXPECT_TRUE(same(G::perp(a), V<FT>{FT(2), FT(3)}));  // a quarter turn counterclockwise
  EXPECT_TRUE(same(G::cross(a, G::perp(a)), G::dot(a, a)));
  EXPECT_TRUE(same(G::squared_distance(a, b), FT(53)));
  // Twice the signed area, against CGAL's area of the same points.
  using P2 = typename K<FT>::Point_2;
  const P2 p(1, 1), q(5, 2), r(2, 7);
  EXPECT_TRUE(same(G::twice_signed_area(vec<FT>(p), vec<FT>(q), vec<FT>(r)), FT(2) * CGAL::area(p, q, r)));
  EXPECT_TRUE(same(G::twice_signed_area(vec<FT>(p), vec<FT>(r), vec<FT>(q)), FT(-2) * CGAL::area(p, q, r)));
}
TEST(GeometryToolkit, VectorOperationsDouble) { check_vector_operations<double>(); }
TEST(GeometryToolkit, VectorOperationsExact) { check_vector_operations<CORE::Expr>(); }

// ---- apexes, face and diamond layouts ---------------------------------------

template <class FT> void check_face_layout_reproduces_the_sides() {
  for (const auto& [p0, p1, p2] : space_triangles<FT>()) {
    const FT l0 = distance<FT>(p0, p1), l1 = distance<FT>(p1, p2), l2 = distance<FT>(p2, p0);
    const auto c = G::face_layout(l0, l1, l2);
    const double s = CGAL::to_double(l0 + l1 + l2);
    EXPECT_TRUE(same(c[0], V<FT>{FT(0), FT(0)}));
    EXPECT_TRUE(same(c[1], V<FT>{l0, FT(0)}));
    EXPECT_TRUE(same(G::squared_distance(c[1], c[2]), l1 * l1, s * s));
    EXPECT_TRUE(same(G::squared_distance(c[2], c[0]), l2 * l2, s * s));
    EXPECT_GT(c[2].y, FT(0));
    // The apex below is the mirror image.
    const V<FT> below = G::apex_below_base(l0, l2, l1);
    EXPECT_TRUE(same(below, V<FT>{c[2].x, -c[2].y}));
  }
}
TEST(GeometryToolkit, FaceLayoutReproducesTheSidesDouble) { check_face_layout_reproduces_the_sides<double>(); }
TEST(GeometryToolkit, FaceLayoutReproducesTheSidesExact) { check_face_layout_reproduces_the_sides<CORE::Expr>(); }

// A plane triangle with its base on the x axis is laid out onto its own points.
template <class FT> void check_apex_above_base_is_the_point() {
  using P2 = typename K<FT>::Point_2;
  const P2 a(0, 0), b(4, 0);
  for (const P2& c : {P2(1, 3), P2(-2, 1), P2(FT(6), FT(1) / FT(8)), P2(2, 5)}) {
    const V<FT> apex = G::apex_above_base(distance<FT>(a, b), distance<FT>(a, c), distance<FT>(b, c));
    EXPECT_TRUE(same(apex, vec<FT>(c), 10));
  }
}
TEST(GeometryToolkit, ApexAboveBaseIsThePointDouble) { check_apex_above_base_is_the_point<double>(); }
TEST(GeometryToolkit, ApexAboveBaseIsThePointExact) { check_apex_above_base_is_the_point<CORE::Expr>(); }

// The apex left of a base laid out anywhere (rotated, translated) is the
// triangle's third point; on the reversed base, its mirror image across the
// base: the same distances, on the other side.
template <Base_frame frame, class FT> void check_apex_left_of() {
  using P2 = typename K<FT>::Point_2;
  const std::vector<std::array<P2, 3>> triangles{{P2(1, 1), P2(5, 2), P2(2, 7)},
                                                 {P2(-3, 2), P2(-4, -6), P2(1, -1)},
                                                 {P2(0, 0), P2(7, -1), P2(FT(3), FT(1) / FT(64))}};
  for (const auto& [p, q, r] : triangles) {
    const FT pq = distance<FT>(p, q), pr = distance<FT>(p, r), qr = distance<FT>(q, r);
    const V<FT> P = vec<FT>(p), Q = vec<FT>(q);
    EXPECT_TRUE(same(G::apex_left_of<frame>(P, Q, pq, pr, qr), vec<FT>(r), 10));
    const V<FT> m = G::apex_left_of<frame>(Q, P, pq, qr, pr);
    EXPECT_TRUE(same(G::squared_distance(m, P), pr * pr, 100));
    EXPECT_TRUE(same(G::squared_distance(m, Q), qr * qr, 100));
    EXPECT_LT(G::twice_signed_area(P, Q, m), FT(0));
    EXPECT_GT(G::twice_signed_area(Q, P, m), FT(0));
  }
}
TEST(GeometryToolkit, ApexLeftOfStoredLengthFrameDouble) { check_apex_left_of<Base_frame::stored_length, double>(); }
TEST(GeometryToolkit, ApexLeftOfStoredLengthFrameExact) {
  check_apex_left_of<Base_frame::stored_length, CORE::Expr>();
}
TEST(GeometryToolkit, ApexLeftOfMeasuredDirection) { check_apex_left_of<Base_frame::measured_direction, double>(); }
TEST(GeometryToolkit, ApexLeftOfMeasuredDirectionOrXAxis) {
  check_apex_left_of<Base_frame::measured_direction_or_x_axis, double>();
}

// The frames differ where the layout has drifted from the stored length: the
// stored length scales the frame, the measured direction does not.
TEST(GeometryToolkit, ApexFramesDifferOnADriftedBase) {
  const V<double> P{0, 0}, Q{2, 0};  // base laid out twice as long as its stored length 1
  const V<double> stored = G::apex_left_of<Base_frame::stored_length>(P, Q, 1.0, 1.0, 1.0);
  const V<double> measured = G::apex_left_of<Base_frame::measured_direction>(P, Q, 1.0, 1.0, 1.0);
  EXPECT_TRUE(same(stored, V<double>{1.0, std::sqrt(3.0)}));
  EXPECT_TRUE(same(measured, V<double>{0.5, std::sqrt(3.0) / 2}));
}

// On a base of zero extent only the guarded frame places a point: along the x axis.
TEST(GeometryToolkit, ApexOnACollapsedBase) {
  const V<double> P{2, -1};
  const V<double> guarded = G::apex_left_of<Base_frame::measured_direction_or_x_axis>(P, P, 1.0, 1.0, 1.0);
  EXPECT_TRUE(same(guarded, V<double>{2.5, -1 + std::sqrt(3.0) / 2}));
  const V<double> plain = G::apex_left_of<Base_frame::measured_direction>(P, P, 1.0, 1.0, 1.0);
  EXPECT_TRUE(std::isnan(plain.x) && std::isnan(plain.y));
}

// A diamond in space (two triangles folded along their shared edge).
template <class FT> void check_diamond_layout() {
  using P3 = typename K<FT>::Point_3;
  const P3 a(0, 0, 0), b(5, 1, 0), c(2, 4, 1), d(3, -3, 2);  // faces (a, b, c) and (b, a, d)
  const FT l = distance<FT>(a, b);
  const auto q = G::diamond_layout(l, distance<FT>(a, c), distance<FT>(b, c), distance<FT>(a, d), distance<FT>(b, d));
  EXPECT_TRUE(same(q[0], V<FT>{FT(0), FT(0)}));
  EXPECT_TRUE(same(q[1], V<FT>{l, FT(0)}));
  EXPECT_TRUE(same(G::squared_distance(q[2], q[0]), CGAL::squared_distance(a, c), 100));
  EXPECT_TRUE(same(G::squared_distance(q[2], q[1]), CGAL::squared_distance(b, c), 100));
  EXPECT_TRUE(same(G::squared_distance(q[3], q[0]), CGAL::squared_distance(a, d), 100));
  EXPECT_TRUE(same(G::squared_distance(q[3], q[1]), CGAL::squared_distance(b, d), 100));
  EXPECT_GT(q[2].y, FT(0));
  EXPECT_LT(q[3].y, FT(0));
}
TEST(GeometryToolkit, DiamondLayoutDouble) { check_diamond_layout<double>(); }
TEST(GeometryToolkit, DiamondLayoutExact) { check_diamond_layout<CORE::Expr>(); }

// ---- circumcenter -----------------------------------------------------------

template <class FT> void check_circumcenter() {
  using P2 = typename K<FT>::Point_2;
  const P2 o(0, 0);
  for (const auto& [a, b] : std::vector<std::array<P2, 2>>{{P2(4, 0), P2(1, 3)}, {P2(-2, 5), P2(-7, -1)},
                                                           {P2(9, 1), P2(FT(1) / FT(3), FT(2))}}) {
    const auto c = G::circumcenter_with_origin(vec<FT>(a), vec<FT>(b));
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(same(*c, vec<FT>(CGAL::circumcenter(o, a, b)), 100));
  }
  EXPECT_FALSE(G::circumcenter_with_origin(V<FT>{FT(1), FT(2)}, V<FT>{FT(-3), FT(-6)}).has_value());  // flat
}
TEST(GeometryToolkit, CircumcenterDouble) { check_circumcenter<double>(); }
TEST(GeometryToolkit, CircumcenterExact) { check_circumcenter<CORE::Expr>(); }

// ---- barycentric coordinates ------------------------------------------------

template <Barycentric_formula formula, class FT> void check_barycentric() {
  using P2 = typename K<FT>::Point_2;
  const std::array<P2, 3> t{P2(1, 1), P2(6, 2), P2(2, 5)};
  const std::array<V<FT>, 3> c{vec<FT>(t[0]), vec<FT>(t[1]), vec<FT>(t[2])};
  // Inside, on a side, at a corner, and outside.
  for (const P2& x : {P2(3, 3), P2(FT(7) / FT(2), FT(3) / FT(2)), P2(6, 2), P2(-4, 9), P2(FT(1) / FT(3), FT(0))}) {
    std::vector<FT> expected;
    CGAL::Barycentric_coordinates::triangle_coordinates_2(t[0], t[1], t[2], x, std::back_inserter(expected));
    const std::array<FT, 3> b = G::barycentric<formula>(c, vec<FT>(x));
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(b[k], expected[k], 10)) << "coordinate " << k;
    EXPECT_TRUE(same(G::point_at(c, b), vec<FT>(x), 100));  // they reproduce the point
    EXPECT_TRUE(same(b[0] + b[1] + b[2], FT(1), 10));
  }
}
TEST(GeometryToolkit, BarycentricAreasAtPointOverTheirSum) {
  check_barycentric<Barycentric_formula::areas_at_point_over_their_sum, double>();
  check_barycentric<Barycentric_formula::areas_at_point_over_their_sum, CORE::Expr>();
}
TEST(GeometryToolkit, BarycentricAreasAtPointOverFace) {
  check_barycentric<Barycentric_formula::areas_at_point_over_face, double>();
  check_barycentric<Barycentric_formula::areas_at_point_over_face, CORE::Expr>();
}
TEST(GeometryToolkit, BarycentricAreasAtCornersOverFace) {
  check_barycentric<Barycentric_formula::areas_at_corners_over_face, double>();
  check_barycentric<Barycentric_formula::areas_at_corners_over_face, CORE::Expr>();
}
TEST(GeometryToolkit, BarycentricPointInPlaceOfCornerOverFace) {
  check_barycentric<Barycentric_formula::point_in_place_of_corner_over_face, double>();
  check_barycentric<Barycentric_formula::point_in_place_of_corner_over_face, CORE::Expr>();
}

// The point at barycentric coordinates, against CGAL's barycenter of the same points.
TEST(GeometryToolkit, PointAtCoordinatesIsTheBarycenter) {
  using P2 = K<CORE::Expr>::Point_2;
  const P2 a(1, 1), b(6, 2), c(2, 5);
  const std::array<CORE::Expr, 3> w{CORE::Expr(1) / 5, CORE::Expr(3) / 10, CORE::Expr(1) / 2};
  const P2 x = CGAL::barycenter(a, w[0], b, w[1], c, w[2]);
  EXPECT_TRUE(same(G::point_at(std::array{vec<CORE::Expr>(a), vec<CORE::Expr>(b), vec<CORE::Expr>(c)}, w),
                   vec<CORE::Expr>(x)));
}

// A degenerate triangle gives the coordinates of the corner nearest to the point
// (the first of equally near ones); a proper one, the coordinates.
TEST(GeometryToolkit, BarycentricOrNearestCornerOnDegenerateTriangles) {
  const std::array<V<double>, 3> flat{V<double>{0, 0}, V<double>{1, 0}, V<double>{2, 0}};
  using B = std::array<double, 3>;
  EXPECT_EQ(G::barycentric_or_nearest_corner(flat, V<double>{1.9, 0.1}), (B{0, 0, 1}));
  EXPECT_EQ(G::barycentric_or_nearest_corner(flat, V<double>{0.8, -3}), (B{0, 1, 0}));
  EXPECT_EQ(G::barycentric_or_nearest_corner(flat, V<double>{0.5, 0}), (B{1, 0, 0}));  // a tie: the first
  const std::array<V<double>, 3> point{V<double>{3, 3}, V<double>{3, 3}, V<double>{3, 3}};
  EXPECT_EQ(G::barycentric_or_nearest_corner(point, V<double>{0, 0}), (B{1, 0, 0}));
  const double inf = std::numeric_limits<double>::infinity();
  const std::array<V<double>, 3> infinite{V<double>{0, 0}, V<double>{inf, 0}, V<double>{0, 1}};
  EXPECT_EQ(G::barycentric_or_nearest_corner(infinite, V<double>{0.1, 0.9}), (B{0, 0, 1}));
  const std::array<V<double>, 3> proper{V<double>{0, 0}, V<double>{4, 0}, V<double>{0, 2}};
  const B b = G::barycentric_or_nearest_corner(proper, V<double>{1, 1});
  EXPECT_NEAR(b[0], 0.25, 1e-15);
  EXPECT_NEAR(b[1], 0.25, 1e-15);
  EXPECT_NEAR(b[2], 0.5, 1e-15);
}

TEST(GeometryToolkit, ClampToSimplex) {
  using E = CORE::Expr;
  const std::array<E, 3> b = G::clamp_to_simplex(std::array<E, 3>{E(-1) / 10, E(3) / 5, E(1) / 2});
  EXPECT_TRUE(b[0] == E(0) && b[1] == E(6) / 11 && b[2] == E(5) / 11);
  const std::array<double, 3> inside = G::clamp_to_simplex(std::array<double, 3>{0.25, 0.25, 0.5});
  EXPECT_EQ(inside, (std::array<double, 3>{0.25, 0.25, 0.5}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto c = G::clamp_to_simplex_or_centroid({nan, -2, 0.5});
  EXPECT_EQ(c, (std::array<double, 3>{0, 0, 1}));
  const auto centroid = G::clamp_to_simplex_or_centroid({-1, 0, nan});
  EXPECT_EQ(centroid, (std::array<double, 3>{1.0 / 3, 1.0 / 3, 1.0 / 3}));
  const auto renormalized = G::clamp_to_simplex_or_centroid({-0.5, 1, 3});
  EXPECT_EQ(renormalized, (std::array<double, 3>{0, 0.25, 0.75}));
}

// ---- faces laid out and unfolded across an edge -----------------------------

// Two faces (0,1,2) and (0,2,3) sharing the edge 0-2, from points in space;
// unfolding the second across the shared side keeps that side, lays out every
// side at its length on the other side of the shared edge, and, for a flat
// diamond, reproduces the distance between the two apexes.
template <class FT> void check_unfolding(bool flat) {
  using P3 = typename K<FT>::Point_3;
  // Integer side lengths (5, 5, 8 and 5, 5 or 9, 9) keep the exact comparisons short.
  const std::array<P3, 4> p{P3(0, 0, 0), P3(4, -3, 0), P3(8, 0, 0), flat ? P3(4, 3, 0) : P3(4, 4, 7)};
  const Delta_complex dc(4, {{0, 1, 2}, {0, 2, 3}}, {{0, 1, 2}, {2, 3, 4}}, 5);
  std::vector<FT> len(dc.number_of_edges());
  for (const auto e : dc.edges()) {
    const Halfedge_index h = Delta_complex::halfedge(e);
    len[e.idx()] = distance<FT>(p[dc.source(h).idx()], p[dc.target(h).idx()]);
  }
  const auto check_sides = [&](const G::Laid_out_face<FT>& L) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(dc.source(L.side[k]), dc.target(L.side[(k + 2) % 3]));
      EXPECT_EQ(dc.face(L.side[k]), L.face);
      const FT l = len[L.side[k].idx() / 2];
      EXPECT_TRUE(same(G::squared_distance(L.corner[k], L.corner[(k + 1) % 3]), l * l, 100)) << "side " << k;
    }
    EXPECT_GT(G::twice_signed_area(L.corner[0], L.corner[1], L.corner[2]), FT(0));  // counterclockwise
  };
  const G::Laid_out_face<FT> L0 = G::lay_out_face<FT>(dc, len, Face_index(0u));
  EXPECT_EQ(L0.face, Face_index(0u));
  EXPECT_EQ(L0.side[0], dc.halfedge(Face_index(0u)));
  EXPECT_TRUE(same(L0.corner[0], V<FT>{FT(0), FT(0)}));
  EXPECT_TRUE(same(L0.corner[1].y, FT(0)));
  EXPECT_GT(L0.corner[1].x, FT(0));
  check_sides(L0);
  int k = -1;
  for (int i = 0; i < 3; ++i)
    if (!dc.is_border(Delta_complex::opposite(L0.side[i]))) k = i;
  ASSERT_GE(k, 0);
  EXPECT_EQ(L0.index_of(L0.side[k]), k);
  const Halfedge_index g = L0.side[k];
  const G::Laid_out_face<FT> L1 = G::unfold_across<FT>(dc, len, L0, g, k);
  EXPECT_EQ(L1.face, Face_index(1u));
  check_sides(L1);
  const int j = L1.index_of(Delta_complex::opposite(g));
  ASSERT_GE(j, 0);
  // The shared side, the same points (copied, not recomputed).
  EXPECT_TRUE(same(L1.corner[j], L0.corner[(k + 1) % 3], 0));
  EXPECT_TRUE(same(L1.corner[(j + 1) % 3], L0.corner[k], 0));
  // The apexes on either side of it.
  const V<FT>& A = L0.corner[k];
  const V<FT>& B = L0.corner[(k + 1) % 3];
  const V<FT>& apex0 = L0.corner[(k + 2) % 3];
  const V<FT>& apex1 = L1.corner[(j + 2) % 3];
  EXPECT_GT(G::twice_signed_area(A, B, apex0), FT(0));
  EXPECT_LT(G::twice_signed_area(A, B, apex1), FT(0));
  if (flat) {
    EXPECT_TRUE(same(G::squared_distance(apex0, apex1), CGAL::squared_distance(p[1], p[3]), 100));
  }
  // Barycentric coordinates in the unfolded face reproduce its points.
  const V<FT> X = (FT(1) / FT(4)) * (A + B) + (FT(1) / FT(2)) * apex1;
  const std::array<FT, 3> bX = L1.barycentric(X);
  EXPECT_TRUE(same(G::point_at(L1.corner, bX), X, 100));
  EXPECT_TRUE(same(bX[(j + 2) % 3], FT(1) / FT(2), 10));
}
TEST(GeometryToolkit, UnfoldingAFlatDiamondDouble) { check_unfolding<double>(true); }
TEST(GeometryToolkit, UnfoldingAFlatDiamondExact) { check_unfolding<CORE::Expr>(true); }
TEST(GeometryToolkit, UnfoldingAFoldedDiamondDouble) { check_unfolding<double>(false); }
TEST(GeometryToolkit, UnfoldingAFoldedDiamondExact) { check_unfolding<CORE::Expr>(false); }

} // namespace
