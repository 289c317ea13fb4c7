// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Every algorithm under every kernel (Double_intrinsic_traits,
// Filtered_intrinsic_traits, Exact_intrinsic_traits<>), part 2: Delaunay
// refinement with boundaries and constrained edges, simplification and its
// prolongation, on flat inputs (z = 0) generated here.
//
// Oracles, none computed by the package:
//  * refinement: the refined vertices placed in the plane from their input
//    locations (integer coordinates), triangulated by CGAL's
//    Constrained_Delaunay_triangulation_2 (exact predicates) with the refined
//    boundary and constrained edges as constraints, give the refined edges;
//    those segments lie on the input's segments; the angles measured in the
//    plane are at least the bound; edge lengths are the distances of their
//    ends (exactly with the exact kernel);
//  * exact refinement at scale: the same, the vertices placed in the plane from
//    the coordinates of every insertion as the triangulation hands them to its
//    policy (dyadic rationals with few bits), Chew's bound tested exactly on
//    the stored squared lengths;
//  * simplification: the coarse vertices are input points, so coarse edge
//    lengths are distances of input points; each prolongation row holds
//    barycentric coordinates (nonnegative, summing to 1), so it interpolates
//    every linear function of the plane exactly; the coarse triangulation is
//    Delaunay by the kernel's own predicate and by CGAL's on the coordinates.

#include "flat_domains.h"
#include "support/index_names.h"

#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>

#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace kernel_tests;
using namespace intrinsic_test::index_names;

template <class Traits>
class KernelRefinement : public ::testing::Test {};
TYPED_TEST_SUITE(KernelRefinement, Kernels, Kernel_name);

template <class Traits>
class KernelSimplification : public ::testing::Test {};
TYPED_TEST_SUITE(KernelSimplification, Kernels, Kernel_name);

constexpr double length_tolerance = 1e-11;

// The smallest corner angle (degrees) of the triangle (a, b, c) of the plane.
double smallest_angle_deg(const Point& a, const Point& b, const Point& c) {
  const auto angle = [](const Point& p, const Point& q, const Point& r) {
    const double ux = q.x() - p.x(), uy = q.y() - p.y(), vx = r.x() - p.x(), vy = r.y() - p.y();
    return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  return (std::min)({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180 / std::numbers::pi;
}

// ===========================================================================
// Refinement
// ===========================================================================

TYPED_TEST(KernelRefinement, RefinedDomainIsTheConstrainedDelaunayTriangulationOfItsVerticesAboveTheAngleBound) {
  using Traits = TypeParam;
  using FT = typename Traits::FT;
  using Tri = IT::Integer_coordinates_triangulation<Traits>;
  const double bound = 28;
  const Flat_domain d = L_domain_with_hole_and_constraints(6, 3);
  Tri t(mesh_of(d));
  std::vector<bool> constrained(t.complex().edge_capacity(), false);
  for (const auto& [a, b] : d.constraints) {
    const Edge_index e = find_edge(t, a, b);
    ASSERT_TRUE(e.is_valid());
    constrained[e.idx()] = true;
  }
  const auto constrained_map = boost::make_function_property_map<Edge_index, bool>(
      [&constrained](Edge_index e) { return e.idx() < constrained.size() && constrained[e.idx()]; });
  const auto st = IT::delaunay_refine(t, IT::parameters::min_angle(bound).edge_is_constrained_map(constrained_map));
  EXPECT_FALSE(st.max_insertions_reached);
  EXPECT_EQ(st.bad_faces_left, 0u);
  EXPECT_EQ(st.exempt_faces(), 0u);  // no input angle below 60 degrees
  EXPECT_GT(st.segment_splits, 0u);
  EXPECT_GT(st.circumcenter_insertions, 0u);
  ASSERT_EQ(IT::check_validity(t), "");
  EXPECT_TRUE(t.is_Delaunay());  // constrained edges aside (is_Delaunay skips them)

  // Every vertex in the plane, from its input location; `number` makes the live vertices 0, 1, ...
  // (refinement removes some of the vertices it inserts).
  const auto& corr = t.correspondence();
  std::vector<unsigned> number(t.complex().vertex_capacity(), 0);
  std::vector<Position<Traits>> pos;
  std::vector<Point> points;
  for (const Vertex_index v : t.vertices()) {
    number[v.idx()] = unsigned(pos.size());
    pos.push_back(position_on_input<Traits>(corr.vertex_location(v), corr.input(), d.points));
    points.emplace_back(Traits::to_double(pos.back()[0]), Traits::to_double(pos.back()[1]));
  }
  Edge_set refined_edges;
  for (const Edge_index e : t.edges())
    refined_edges.insert(upair(number[t.source(t.halfedge(e)).idx()], number[t.target(t.halfedge(e)).idx()]));
  // Lengths are distances; the segments of the result lie on the input's segments.
  Segments input_segments = d.boundary;
  input_segments.insert(input_segments.end(), d.constraints.begin(), d.constraints.end());
  Segments refined_boundary, refined_constraints;
  std::size_t bad_lengths = 0, off_segments = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const unsigned a = number[t.source(h).idx()], b = number[t.target(h).idx()];
    if (!agree<Traits>(t.length(e) * t.length(e), squared_distance<Traits>(pos[a], pos[b]), length_tolerance, 1.0))
      ++bad_lengths;
    if (!t.is_boundary(e) && !t.is_constrained(e)) continue;
    (t.is_boundary(e) ? refined_boundary : refined_constraints).emplace_back(a, b);
    bool on_a_segment = false;
    for (const auto& [p, q] : input_segments) {
      const Position<Traits> sp = position_of<Traits>(d.points[p]), sq = position_of<Traits>(d.points[q]);
      on_a_segment = on_a_segment || (agree<Traits>(twice_signed_area<Traits>(sp, sq, pos[a]), FT(0), length_tolerance, 1.0) &&
                                      agree<Traits>(twice_signed_area<Traits>(sp, sq, pos[b]), FT(0), length_tolerance, 1.0));
    }
    off_segments += on_a_segment ? 0 : 1;
  }
  EXPECT_EQ(bad_lengths, 0u) << "edges whose length is not the distance of their ends";
  EXPECT_EQ(off_segments, 0u) << "boundary or constrained edges off the input's segments";
  EXPECT_GT(refined_boundary.size(), d.boundary.size());
  EXPECT_GE(refined_constraints.size(), d.constraints.size());
  // The refined triangulation is CGAL's constrained Delaunay triangulation of its vertices.
  const std::string diff =
      edge_set_difference(refined_edges, constrained_Delaunay_edges(points, refined_boundary, refined_constraints));
  EXPECT_TRUE(diff.empty()) << diff;
  // Chew's guarantee, measured in the plane.
  double smallest = 180;
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    smallest = (std::min)(smallest, smallest_angle_deg(points[number[t.source(h).idx()]], points[number[t.target(h).idx()]],
                                                       points[number[t.target(t.next(h)).idx()]]));
  }
  EXPECT_GE(smallest, bound - 1e-6);
  EXPECT_NEAR(st.min_angle_deg, smallest, 1e-6);
}

// A policy that records the barycentric coordinates of every insertion in a face and the
// parameter of every edge split, as the triangulation hands them to its policy, and places each
// new vertex in the plane from them (exactly, in the traits' length type): on a flat convex
// domain every face is the straight triangle of its corners' positions.
template <class Traits>
struct Recording_policy : IT::No_correspondence {
  using FT = typename Traits::FT;
  std::vector<FT> barycentric_coordinates, split_parameters;
  std::vector<Position<Traits>> position;  // by vertex index
  Position<Traits> pending;
  template <class Tri> void before_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b) {
    barycentric_coordinates.insert(barycentric_coordinates.end(), b.begin(), b.end());
    const Halfedge_index h = t.halfedge(f);
    const std::array<Vertex_index, 3> c{t.source(h), t.target(h), t.target(t.next(h))};
    for (int i = 0; i < 2; ++i)
      pending[i] = b[0] * position[c[0].idx()][i] + b[1] * position[c[1].idx()][i] + b[2] * position[c[2].idx()][i];
  }
  template <class Tri> void before_split_edge(const Tri& t, Halfedge_index h, const FT& param) {
    split_parameters.push_back(param);
    const Position<Traits>&p = position[t.source(h).idx()], &q = position[t.target(h).idx()];
    for (int i = 0; i < 2; ++i) pending[i] = (FT(1) - param) * p[i] + param * q[i];
  }
  template <class Tri, class V, class F> void after_insert_in_face(const Tri&, V v, F) { place(Vertex_index(v)); }
  template <class Tri, class V, class E> void after_split_edge(const Tri&, V v, E) { place(Vertex_index(v)); }
  void place(Vertex_index v) {
    if (position.size() <= v.idx()) position.resize(std::size_t(v.idx()) + 1);
    position[v.idx()] = pending;
  }
};

// The fraction bits of a dyadic rational (k with x 2^k an odd integer, 0 for integers), -1 if x
// is not a dyadic rational.
int dyadic_fraction_bits(const IT::Exact_real& x) {
  if (!x.is_rational()) return -1;
  mpz_srcptr den = mpq_denref(x.rational().get_mp());
  if (mpz_popcount(den) != 1) return -1;
  return int(mpz_sizeinbase(den, 2)) - 1;
}

// The unit square with n points drawn uniformly inside (no spacing: close pairs make small
// features), triangulated by a plain constrained triangulation.
Flat_domain random_points_in_square(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Flat_domain d;
  d.name = "unit square with " + std::to_string(n) + " random points, seed " + std::to_string(seed);
  add_loop(d, {Point(0, 0), Point(1, 0), Point(1, 1), Point(0, 1)});
  while (int(d.points.size()) < 4 + n) {
    const Point p(u(rng), u(rng));
    if (p.x() > 0 && p.y() > 0) d.points.push_back(p);
  }
  d.faces = constrained_domain_faces<CT>(d.points, d.boundary, d.constraints);
  return d;
}

// Exact refinement at scale: the Steiner points of the exact kernel have short dyadic coordinates
// (doc/refinement.md, "Steiner points with exact lengths"), so that a refinement needing hundreds
// of insertions takes rational arithmetic on short numbers; the guarantees are checked exactly.
TEST(KernelRefinementExact, HundredsOfInsertionsWithShortDyadicSteinerPointsKeepEveryGuarantee) {
  using Traits = IT::Exact_intrinsic_traits<>;
  using FT = Traits::FT;
  using Tri = IT::Intrinsic_triangulation<Traits, Recording_policy<Traits>>;
  const Flat_domain d = random_points_in_square(4, 60);
  Tri t(mesh_of(d));
  for (const Point& p : d.points) t.correspondence().position.push_back(position_of<Traits>(p));
  const auto st = IT::delaunay_refine(t, IT::parameters::min_angle(30));
  EXPECT_FALSE(st.max_insertions_reached);
  EXPECT_EQ(st.bad_faces_left, 0u);
  EXPECT_EQ(st.exempt_faces(), 0u);  // no input angle below 60 degrees
  EXPECT_GE(st.inserted_vertices, 300u);
  EXPECT_GT(st.segment_splits, 0u);
  ASSERT_EQ(t.check_validity(), "");
  EXPECT_TRUE(t.is_Delaunay());  // by the exact predicate on the stored lengths (constrained edges aside)

  // Short dyadic coordinates: the circumcenters' rounded to a few bits (53-bit doubles before).
  const auto& corr = t.correspondence();
  ASSERT_GE(corr.barycentric_coordinates.size(), 3 * std::size_t(st.circumcenter_insertions) / 2);
  std::vector<int> bits;
  for (const auto* list : {&corr.barycentric_coordinates, &corr.split_parameters})
    for (const FT& x : *list) bits.push_back(dyadic_fraction_bits(x));
  std::sort(bits.begin(), bits.end());
  EXPECT_GE(bits.front(), 0) << "a coordinate that is not a dyadic rational";
  EXPECT_LE(bits[bits.size() / 2], 8) << "median fraction bits";
  EXPECT_LE(bits.back(), 32) << "most fraction bits";

  // Chew's bound, exactly on the stored lengths: the smallest angle is opposite the shortest side s,
  // between the sides b and c, and sin^2 = 16 area^2 / (4 b^2 c^2) >= 1/4 at 30 degrees; a relative
  // margin of 2^-38 for the refiner, which measures the angles in double.
  std::size_t below_bound = 0;
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    std::array<FT, 3> sq{t.length(h).square(), t.length(t.next(h)).square(), t.length(t.prev(h)).square()};
    std::sort(sq.begin(), sq.end());
    const FT sixteen_area_squared = FT(4) * sq[1] * sq[2] - (sq[1] + sq[2] - sq[0]) * (sq[1] + sq[2] - sq[0]);
    if (sixteen_area_squared < (FT(1) - FT(std::ldexp(1.0, -38))) * sq[1] * sq[2]) ++below_bound;
  }
  EXPECT_EQ(below_bound, 0u) << "faces below 30 degrees by the exact test";

  // The result is CGAL's constrained Delaunay triangulation of its own vertices, placed in the
  // plane from the recorded insertions; every stored squared length is exactly the squared
  // distance of the edge's ends there.
  std::vector<unsigned> number(t.complex().vertex_capacity(), 0);
  std::vector<Position<Traits>> pos;
  std::vector<Point> points;
  for (const Vertex_index v : t.vertices()) {
    number[v.idx()] = unsigned(pos.size());
    pos.push_back(corr.position[v.idx()]);
    points.emplace_back(Traits::to_double(pos.back()[0]), Traits::to_double(pos.back()[1]));
  }
  Edge_set refined_edges;
  Segments refined_boundary, refined_constraints;
  std::size_t bad_lengths = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const unsigned a = number[t.source(h).idx()], b = number[t.target(h).idx()];
    refined_edges.insert(upair(a, b));
    if (!(t.length(e).square() == squared_distance<Traits>(pos[a], pos[b]))) ++bad_lengths;
    if (t.is_boundary(e)) refined_boundary.emplace_back(a, b);
    else if (t.is_constrained(e)) refined_constraints.emplace_back(a, b);
  }
  EXPECT_EQ(bad_lengths, 0u) << "edges whose squared length is not the squared distance of their ends";
  const std::string diff =
      edge_set_difference(refined_edges, constrained_Delaunay_edges(points, refined_boundary, refined_constraints));
  EXPECT_TRUE(diff.empty()) << diff;
}

// ===========================================================================
// Simplification and prolongation
// ===========================================================================

TYPED_TEST(KernelSimplification, FlatGridSimplifiesToADelaunayTriangulationWhoseProlongationInterpolatesLinearFunctions) {
  using Traits = TypeParam;
  using Tri = IT::Intrinsic_triangulation<Traits, IT::Tracked_points>;
  namespace S = IT::Simplification;
  const int n = 7;
  const Flat_domain d = jittered_grid(n, 11, 0.2);  // (n + 1)^2 vertices, 4 n on the boundary
  Tri t(mesh_of(d));
  std::vector<Vertex_index> boundary;
  for (const Vertex_index v : t.vertices())
    if (t.is_boundary(v)) boundary.push_back(v);
  ASSERT_EQ(boundary.size(), std::size_t(4 * n));
  // The boundary stays, so the coarse triangulation is a triangulation of the same polygon.
  const std::size_t target = boundary.size() + 6;
  const auto res = IT::simplify(t, S::Stop_at_vertex_count(target), IT::parameters::constrained_vertices(boundary));
  EXPECT_EQ(t.number_of_vertices(), target);
  EXPECT_EQ(res.removed_vertices, d.points.size() - target);
  ASSERT_EQ(t.check_validity(), "");
  // Delaunay by the kernel's predicate, and by CGAL's on the coordinates.
  EXPECT_TRUE(t.is_Delaunay());
  std::size_t bad_lengths = 0, not_Delaunay = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const Point &a = d.points[t.source(h).idx()], &b = d.points[t.target(h).idx()];
    if (!agree<Traits>(t.length(e) * t.length(e), squared_distance<Traits>(position_of<Traits>(a), position_of<Traits>(b)),
                       length_tolerance, 1.0))
      ++bad_lengths;
    if (t.is_boundary(e)) continue;
    const Point &c = d.points[t.target(t.next(h)).idx()], &q = d.points[t.target(t.next(t.opposite(h))).idx()];
    if (CGAL::side_of_oriented_circle(a, b, c, q) == CGAL::ON_POSITIVE_SIDE) ++not_Delaunay;
  }
  EXPECT_EQ(bad_lengths, 0u) << "coarse edges whose length is not the distance of their ends";
  EXPECT_EQ(not_Delaunay, 0u) << "coarse edges failing CGAL's exact in-circle test";
  // The prolongation: rows of barycentric coordinates, interpolating linear functions.
  const Eigen::SparseMatrix<double> P = IT::prolongation_matrix(t);
  ASSERT_EQ(P.rows(), Eigen::Index(d.points.size()));
  ASSERT_EQ(P.cols(), Eigen::Index(target));
  Eigen::VectorXd u(P.cols());
  Eigen::Index column = 0;
  const auto linear = [](const Point& p) { return 0.5 + 2 * p.x() - 3 * p.y(); };
  for (const Vertex_index v : t.vertices()) u[column++] = linear(d.points[v.idx()]);
  const Eigen::VectorXd Pu = P * u;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> R = P;
  std::size_t bad_rows = 0, bad_values = 0;
  for (Eigen::Index i = 0; i < R.rows(); ++i) {
    double sum = 0;
    bool nonnegative = true;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, i); it; ++it) {
      nonnegative = nonnegative && it.value() >= 0;
      sum += it.value();
    }
    if (!nonnegative || std::abs(sum - 1) > 1e-12) ++bad_rows;
    if (std::abs(Pu[i] - linear(d.points[std::size_t(i)])) > 1e-9) ++bad_values;
  }
  EXPECT_EQ(bad_rows, 0u) << "prolongation rows not barycentric";
  EXPECT_EQ(bad_values, 0u) << "input vertices where the prolongation of a linear function differs from it";
}

} // namespace
