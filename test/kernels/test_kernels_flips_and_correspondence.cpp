// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Every algorithm under every kernel (Double_intrinsic_traits,
// Filtered_intrinsic_traits, Exact_intrinsic_traits<>), part 1: flips, the
// local operations (insert_in_face, split_edge, remove_vertex), the
// integer-coordinate traces and the common subdivision, on flat inputs
// (z = 0) generated here.
//
// Oracles, none computed by the package:
//  * CGAL's Constrained_Delaunay_triangulation_2 (exact predicates) of the
//    same points with the boundary and constrained segments as constraints:
//    after flip_to_Delaunay on points in general position the edge sets agree;
//    on an integer grid (ties), CGAL's exact in-circle test on the input
//    coordinates passes for every edge;
//  * the plane: the position of every vertex is known (input points, and the
//    points the test inserts), so every edge length is the distance of its
//    ends and every face area the area of its corners, computed in the traits'
//    own length type from the coordinates: equal exactly with the exact
//    kernel, within a tolerance with the double ones; interior angle sums are
//    2 pi and the angle defects add up to 2 pi times the Euler characteristic;
//  * CGAL's Arrangement_2 with exact rational constructions (Epeck) of the
//    input edges and the intrinsic edges drawn as straight segments: the
//    common subdivision has its numbers of vertices, edges and faces, and its
//    faces have the areas of the arrangement's faces.

#include "flat_domains.h"
#include "integer_coordinates/common_subdivision_checks.h"
#include "support/index_names.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace kernel_tests;
using namespace intrinsic_test::index_names;

template <class Traits>
class KernelFlips : public ::testing::Test {};
TYPED_TEST_SUITE(KernelFlips, Kernels, Kernel_name);

template <class Traits>
class KernelLocalOperations : public ::testing::Test {};
TYPED_TEST_SUITE(KernelLocalOperations, Kernels, Kernel_name);

template <class Traits>
class KernelIntegerCoordinates : public ::testing::Test {};
TYPED_TEST_SUITE(KernelIntegerCoordinates, Kernels, Kernel_name);

// Random legal flips of edges that are not constrained; returns the number done.
template <class Tri>
int scramble(Tri& t, std::mt19937& rng, int flips) {
  int done = 0;
  for (int k = 0; k < 20 * flips && done < flips; ++k) {
    const Edge_index e(size_type(rng() % t.complex().edge_capacity()));
    if (!t.complex().is_removed(e) && !t.is_constrained(e) && t.flip(e) == Flip_status::flipped) ++done;
  }
  return done;
}

template <class Tri>
Edge_set boundary_edges_of(const Tri& t) {
  Edge_set s;
  for (const Edge_index e : t.edges())
    if (t.is_boundary(e)) s.insert(upair(t.source(t.halfedge(e)).idx(), t.target(t.halfedge(e)).idx()));
  return s;
}

inline Edge_set as_set(const Segments& segments) {
  Edge_set s;
  for (const auto& [a, b] : segments) s.insert(upair(a, b));
  return s;
}

template <class Traits>
typename Traits::FT twice_area_of(const Flat_domain& d) {
  typename Traits::FT a(0);
  for (const auto& f : d.faces)
    a = a + twice_signed_area<Traits>(position_of<Traits>(d.points[f[0]]), position_of<Traits>(d.points[f[1]]),
                                      position_of<Traits>(d.points[f[2]]));
  return a;
}

// Tolerances of the double kernels, relative to the domain's unit scale: lengths after a few
// hundred flips of well-shaped diamonds carry errors of a few ulps of the unit.
constexpr double length_tolerance = 1e-11;
constexpr double angle_tolerance = 1e-9;

// The triangulation `t` of a flat domain whose vertex v lies at pos[v.idx()] (in the traits'
// length type) is that planar triangulation: faces counterclockwise in the plane, every edge
// as long as the distance of its ends, every face of the area of its corners, total area
// `twice_area / 2`, interior angle sums 2 pi, angle defects adding up to 2 pi chi.
template <class Traits, class Tri>
void expect_planar(const Tri& t, const std::vector<Position<Traits>>& pos, const typename Traits::FT& twice_area,
                   const std::string& what) {
  using FT = typename Traits::FT;
  ASSERT_EQ(t.check_validity(), "") << what;
  std::size_t bad_lengths = 0, bad_areas = 0, bad_orientations = 0, bad_angle_sums = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const FT d2 = squared_distance<Traits>(pos[t.source(h).idx()], pos[t.target(h).idx()]);
    if (!agree<Traits>(t.length(e) * t.length(e), d2, length_tolerance, 1.0)) ++bad_lengths;
  }
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    const FT a2 = twice_signed_area<Traits>(pos[t.source(h).idx()], pos[t.target(h).idx()],
                                            pos[t.target(t.next(h)).idx()]);
    if (!(a2 > FT(0))) ++bad_orientations;
    if (!agree<Traits>(FT(2) * t.face_area(f), a2, length_tolerance, 1.0)) ++bad_areas;
  }
  double defects = 0;
  for (const Vertex_index v : t.vertices()) {
    defects += t.angle_defect(v);
    if (!t.is_boundary(v) && std::abs(t.angle_sum(v) - 2 * std::numbers::pi) > angle_tolerance) ++bad_angle_sums;
  }
  EXPECT_EQ(bad_lengths, 0u) << what << ": edges whose length is not the distance of their ends";
  EXPECT_EQ(bad_orientations, 0u) << what << ": faces not counterclockwise in the plane";
  EXPECT_EQ(bad_areas, 0u) << what << ": faces whose area is not that of their corners";
  EXPECT_EQ(bad_angle_sums, 0u) << what << ": interior vertices whose angle sum is not 2 pi";
  const double chi = double(t.number_of_vertices()) - double(t.number_of_edges()) + double(t.number_of_faces());
  EXPECT_NEAR(defects, 2 * std::numbers::pi * chi, angle_tolerance * double(t.number_of_vertices())) << what;
  EXPECT_NEAR(t.total_area(), Traits::to_double(twice_area) / 2, 1e-12 * Traits::to_double(twice_area)) << what;
}

template <class Traits>
std::vector<Position<Traits>> positions_of(const Flat_domain& d) {
  std::vector<Position<Traits>> pos;
  for (const Point& p : d.points) pos.push_back(position_of<Traits>(p));
  return pos;
}

// ===========================================================================
// Flips
// ===========================================================================

TYPED_TEST(KernelFlips, ScrambledJitteredGridsFlipToCGALsConstrainedDelaunayTriangulation) {
  using Traits = TypeParam;
  using Tri = IT::Intrinsic_triangulation<Traits>;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Flat_domain d = jittered_grid(6, seed, 0.2);  // 72 faces, a non-convex jagged boundary
    Tri t(mesh_of(d));
    ASSERT_EQ(t.number_of_faces(), d.faces.size());
    ASSERT_EQ(boundary_edges_of(t), as_set(d.boundary)) << d.name;
    std::mt19937 rng(seed);
    EXPECT_GT(scramble(t, rng, 40), 20) << d.name;
    EXPECT_GT(t.number_of_non_Delaunay_edges(), 0u) << d.name;
    EXPECT_GT(t.flip_to_Delaunay(), 0u) << d.name;
    EXPECT_TRUE(t.is_Delaunay()) << d.name;
    EXPECT_EQ(boundary_edges_of(t), as_set(d.boundary)) << d.name;
    const std::string diff = edge_set_difference(edges_of(t), constrained_Delaunay_edges(d.points, d.boundary, {}));
    EXPECT_TRUE(diff.empty()) << d.name << ":" << diff;
    expect_planar<Traits>(t, positions_of<Traits>(d), twice_area_of<Traits>(d), d.name);
  }
}

TYPED_TEST(KernelFlips, DomainWithAHoleAndConstrainedEdgesFlipsToCGALsConstrainedDelaunayTriangulation) {
  using Traits = TypeParam;
  using Tri = IT::Intrinsic_triangulation<Traits>;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const Flat_domain d = L_domain_with_hole_and_constraints(seed, 40);
    Tri t(mesh_of(d));
    EXPECT_EQ(long(t.number_of_vertices()) - long(t.number_of_edges()) + long(t.number_of_faces()), 0);  // an annulus
    for (const auto& [a, b] : d.constraints) {
      const Edge_index e = find_edge(t, a, b);
      ASSERT_TRUE(e.is_valid()) << d.name;
      t.set_constrained(e, true);
    }
    std::mt19937 rng(seed);
    scramble(t, rng, 60);
    EXPECT_GT(t.number_of_non_Delaunay_edges(), 0u) << d.name;
    t.flip_to_Delaunay();
    EXPECT_EQ(t.number_of_non_Delaunay_edges(), 0u) << d.name;
    for (const auto& [a, b] : d.constraints)
      EXPECT_TRUE(find_edge(t, a, b).is_valid()) << d.name << ": constrained edge " << a << "-" << b << " was flipped";
    EXPECT_EQ(boundary_edges_of(t), as_set(d.boundary)) << d.name;
    const std::string diff = edge_set_difference(edges_of(t), constrained_Delaunay_edges(d.points, d.boundary, d.constraints));
    EXPECT_TRUE(diff.empty()) << d.name << ":" << diff;
    // Without the constraints the Delaunay triangulation differs: they matter.
    EXPECT_NE(edges_of(t), constrained_Delaunay_edges(d.points, d.boundary, {})) << d.name;
    expect_planar<Traits>(t, positions_of<Traits>(d), twice_area_of<Traits>(d), d.name);
  }
}

TYPED_TEST(KernelFlips, IntegerGridEndsWithEveryEdgePassingTheExactInCircleTestOnTheCoordinates) {
  // The points of the integer grid [0,n]^2: every unit square is a cocircular tie, so the result
  // is not unique; it must pass CGAL's exact in-circle test on the input coordinates. The start is
  // CGAL's plain (insertion) constrained triangulation, far from Delaunay.
  using Traits = TypeParam;
  using Tri = IT::Intrinsic_triangulation<Traits>;
  const int n = 6;
  const Flat_domain grid = jittered_grid(n, 1, 0.0);
  Flat_domain d = grid;
  d.faces = constrained_domain_faces<CT>(grid.points, grid.boundary, {});
  Tri t(mesh_of(d));
  EXPECT_GT(t.number_of_non_Delaunay_edges(), 0u);
  t.flip_to_Delaunay();
  EXPECT_TRUE(t.is_Delaunay());
  ASSERT_EQ(t.check_validity(), "");
  int ties = 0, violations = 0;
  for (const Edge_index e : t.edges()) {
    if (t.is_boundary(e)) continue;
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const Point &a = d.points[t.source(h).idx()], &b = d.points[t.target(h).idx()],
                &c = d.points[t.target(t.next(h)).idx()], &q = d.points[t.target(t.next(o)).idx()];
    const CGAL::Oriented_side s = CGAL::side_of_oriented_circle(a, b, c, q);
    violations += s == CGAL::ON_POSITIVE_SIDE;
    ties += s == CGAL::ON_ORIENTED_BOUNDARY;
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(ties, n * n);  // one diagonal per unit square
  expect_planar<Traits>(t, positions_of<Traits>(d), twice_area_of<Traits>(d), "integer grid");
}

// ===========================================================================
// Local operations
// ===========================================================================

TYPED_TEST(KernelLocalOperations, InsertionsSplitsFlipsAndRemovalsKeepThePlanarGeometry) {
  using Traits = TypeParam;
  using FT = typename Traits::FT;
  using Tri = IT::Intrinsic_triangulation<Traits>;
  const Flat_domain d = jittered_grid(5, 7, 0.2);  // 50 faces
  Tri t(mesh_of(d));
  std::vector<Position<Traits>> pos = positions_of<Traits>(d);
  const FT twice_area = twice_area_of<Traits>(d);
  std::mt19937 rng(3);
  const auto random_face = [&] {
    std::vector<Face_index> live(t.faces().begin(), t.faces().end());
    return live[rng() % live.size()];
  };
  const auto random_edge = [&](bool boundary) {
    std::vector<Edge_index> live;
    for (const Edge_index e : t.edges())
      if (t.is_boundary(e) == boundary) live.push_back(e);
    return live[rng() % live.size()];
  };
  const auto record = [&](Vertex_index v, const Position<Traits>& p) {
    if (pos.size() <= v.idx()) pos.resize(v.idx() + 1);
    pos[v.idx()] = p;
  };
  std::vector<Vertex_index> inserted;
  const int operations = 12;
  for (int k = 0; k < operations; ++k) {
    if (k % 3 == 0) {
      // A point of a face at integer barycentric weights: its position is their mean of the corners.
      const Face_index f = random_face();
      const Halfedge_index h = t.halfedge(f);
      const std::array<Vertex_index, 3> c{t.source(h), t.target(h), t.target(t.next(h))};
      const std::array<FT, 3> b{Traits::from_double(double(1 + rng() % 4)), Traits::from_double(double(1 + rng() % 4)),
                                Traits::from_double(double(1 + rng() % 4))};
      const FT s = b[0] + b[1] + b[2];
      Position<Traits> p;
      for (int i = 0; i < 2; ++i) p[i] = (b[0] * pos[c[0].idx()][i] + b[1] * pos[c[1].idx()][i] + b[2] * pos[c[2].idx()][i]) / s;
      const Vertex_index v = t.insert_in_face(f, b);
      record(v, p);
      inserted.push_back(v);
    } else {
      // A point of an interior or a boundary edge at 1/4, 1/2 or 3/4.
      const Halfedge_index h = t.halfedge(random_edge(k % 3 == 2));
      const FT s = Traits::from_double(double(1 + rng() % 3) / 4);
      const Position<Traits>&a = pos[t.source(h).idx()], &b = pos[t.target(h).idx()];
      const Position<Traits> p{(FT(1) - s) * a[0] + s * b[0], (FT(1) - s) * a[1] + s * b[1]};
      const Vertex_index v = t.split_edge(h, s);
      record(v, p);
      inserted.push_back(v);
    }
  }
  ASSERT_EQ(t.number_of_vertices(), d.points.size() + std::size_t(operations));
  expect_planar<Traits>(t, pos, twice_area, "after the insertions and splits");
  EXPECT_GT(t.flip_to_Delaunay(), 0u);
  expect_planar<Traits>(t, pos, twice_area, "after flip_to_Delaunay");
  // The flipped triangulation is the constrained Delaunay triangulation of all its vertices,
  // the (split) boundary as constraints.
  std::vector<Point> points;
  for (const Vertex_index v : t.vertices()) {
    ASSERT_EQ(v.idx(), points.size());
    points.emplace_back(Traits::to_double(pos[v.idx()][0]), Traits::to_double(pos[v.idx()][1]));
  }
  const Edge_set boundary_set = boundary_edges_of(t);
  const Segments boundary(boundary_set.begin(), boundary_set.end());
  const std::string diff = edge_set_difference(edges_of(t), constrained_Delaunay_edges(points, boundary, {}));
  EXPECT_TRUE(diff.empty()) << diff;
  // Removing every inserted vertex (flat, so exactly) gives back a triangulation of the input
  // points, Delaunay after flips.
  std::shuffle(inserted.begin(), inserted.end(), rng);
  std::size_t removed = 0;
  for (const Vertex_index v : inserted) removed += t.remove_vertex(v) ? 1 : 0;
  EXPECT_EQ(removed, inserted.size());
  EXPECT_EQ(t.number_of_vertices(), t.number_of_input_vertices() + std::size_t(operations) - removed);
  expect_planar<Traits>(t, pos, twice_area, "after the removals");
  t.flip_to_Delaunay();
  if (t.number_of_vertices() == d.points.size()) {
    const std::string diff_input = edge_set_difference(edges_of(t), constrained_Delaunay_edges(d.points, d.boundary, {}));
    EXPECT_TRUE(diff_input.empty()) << diff_input;
  }
}

// ===========================================================================
// Integer coordinates and the common subdivision
// ===========================================================================

using Exact_point = CGAL::Epeck::Point_2;

// The exact arrangement of the input edges and of the intrinsic edges drawn as segments between
// `exact_pos` (by vertex index): its counts and the areas of its bounded faces, minus one face
// per hole of the domain (the face of the hole's area).
struct Overlay {
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::vector<CGAL::Epeck::FT> face_areas;  // sorted
};

template <class Tri>
Overlay exact_overlay(const Tri& t, const Flat_domain& d, const std::vector<Exact_point>& exact_pos) {
  using Arr_traits = CGAL::Arr_segment_traits_2<CGAL::Epeck>;
  using Arrangement = CGAL::Arrangement_2<Arr_traits>;
  const auto exact = [](const Point& p) { return Exact_point(p.x(), p.y()); };
  std::vector<Arr_traits::X_monotone_curve_2> segments;
  for (const auto& [a, b] : edges_of(d.faces)) segments.emplace_back(exact(d.points[a]), exact(d.points[b]));
  for (const Edge_index e : t.edges())
    segments.emplace_back(exact_pos[t.source(t.halfedge(e)).idx()], exact_pos[t.target(t.halfedge(e)).idx()]);
  Arrangement arr;
  CGAL::insert(arr, segments.begin(), segments.end());
  Overlay o;
  o.vertices = arr.number_of_vertices();
  o.edges = arr.number_of_edges();
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded()) continue;
    CGAL::Epeck::FT twice(0);
    auto c = f->outer_ccb();
    do {
      const Exact_point &p = c->source()->point(), &q = c->target()->point();
      twice += p.x() * q.y() - p.y() * q.x();
    } while (++c != f->outer_ccb());
    o.face_areas.push_back(twice / 2);
  }
  for (const auto& loop : d.holes) {
    std::vector<Exact_point> ring;
    for (const unsigned v : loop) ring.push_back(exact(d.points[v]));
    CGAL::Epeck::FT twice(0);
    for (std::size_t k = 0; k < ring.size(); ++k)
      twice += ring[k].x() * ring[(k + 1) % ring.size()].y() - ring[k].y() * ring[(k + 1) % ring.size()].x();
    const auto area = CGAL::abs(twice) / 2;
    const auto it = std::find(o.face_areas.begin(), o.face_areas.end(), area);
    EXPECT_NE(it, o.face_areas.end()) << "no face of the arrangement is the hole";
    if (it != o.face_areas.end()) o.face_areas.erase(it);
  }
  std::sort(o.face_areas.begin(), o.face_areas.end());
  o.faces = o.face_areas.size();
  return o;
}

// The traces of the intrinsic edges, the common subdivision's invariants, and the common
// subdivision against the exact overlay. `pos` and `exact_pos` hold the planar positions of
// the vertices (by index) that the test knows independently of the correspondence.
template <class Traits, class Tri>
void expect_traces_and_subdivision_match_the_plane(const Tri& t, const Flat_domain& d, const Mesh3& mesh,
                                                   const std::vector<Position<Traits>>& pos,
                                                   const std::vector<Exact_point>& exact_pos, const std::string& what) {
  using FT = typename Traits::FT;
  ASSERT_EQ(IT::check_validity(t), "") << what;
  const auto& corr = t.correspondence();
  const IT::Delta_complex& in = corr.input();
  // Each vertex is located where it was put.
  std::size_t misplaced = 0;
  for (const Vertex_index v : t.vertices()) {
    const Position<Traits> p = position_on_input<Traits>(corr.vertex_location(v), in, d.points);
    if (!agree<Traits>(p[0], pos[v.idx()][0], length_tolerance, 1.0) ||
        !agree<Traits>(p[1], pos[v.idx()][1], length_tolerance, 1.0))
      ++misplaced;
  }
  EXPECT_EQ(misplaced, 0u) << what << ": vertices located away from their position";
  // The trace of every intrinsic edge is the straight segment between its ends, as long as the
  // stored length, and each crossing is the same point on the input edge and on the segment.
  std::size_t bad_lengths = 0, bad_crossings = 0, crossings = 0;
  for (const Edge_index e : t.edges()) {
    const auto tr = corr.trace(t, t.halfedge(e));
    const Position<Traits> s = position_on_input<Traits>(tr.source, in, d.points);
    const Position<Traits> q = position_on_input<Traits>(tr.target, in, d.points);
    if (!agree<Traits>(squared_distance<Traits>(s, q), t.length(e) * t.length(e), length_tolerance, 1.0)) ++bad_lengths;
    FT previous(0);
    for (const auto& c : tr.crossings) {
      ++crossings;
      const Position<Traits> a = position_of<Traits>(d.points[in.source(c.input_halfedge).idx()]);
      const Position<Traits> b = position_of<Traits>(d.points[in.target(c.input_halfedge).idx()]);
      bool ok = c.t_input > FT(0) && c.t_input < FT(1) && c.t_intrinsic > previous && c.t_intrinsic < FT(1);
      previous = c.t_intrinsic;
      for (int i = 0; i < 2; ++i)
        ok = ok && agree<Traits>((FT(1) - c.t_input) * a[i] + c.t_input * b[i],
                                 (FT(1) - c.t_intrinsic) * s[i] + c.t_intrinsic * q[i], length_tolerance, 1.0);
      bad_crossings += ok ? 0 : 1;
    }
  }
  EXPECT_GT(crossings, 0u) << what;
  EXPECT_EQ(bad_lengths, 0u) << what << ": traces whose length is not the stored length";
  EXPECT_EQ(bad_crossings, 0u) << what << ": crossings not on both the input edge and the straight segment";
  // The subdivision's own invariants (shared with test_integer_coordinates).
  const intrinsic_test::Subdivision_report r = intrinsic_test::check_common_subdivision(t, mesh);
  EXPECT_EQ(r.problems, "") << what;
  // The subdivision is the exact overlay: same counts, the same face areas.
  const IT::Common_subdivision<Tri> sub = IT::make_common_subdivision(t);
  const Overlay o = exact_overlay(t, d, exact_pos);
  EXPECT_EQ(sub.number_of_vertices(), o.vertices) << what;
  EXPECT_EQ(sub.number_of_edges(), o.edges) << what;
  ASSERT_EQ(sub.number_of_faces(), o.faces) << what;
  std::vector<double> areas;
  FT twice_total(0);
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    const auto corners = sub.face_vertices(f);
    std::vector<Position<Traits>> p;
    for (const std::size_t c : corners) p.push_back(position_on_input<Traits>(sub.input_location(c), in, d.points));
    FT twice(0);
    for (std::size_t k = 1; k + 1 < p.size(); ++k) twice = twice + twice_signed_area<Traits>(p[0], p[k], p[k + 1]);
    areas.push_back(Traits::to_double(twice) / 2);
    twice_total = twice_total + twice;
  }
  std::sort(areas.begin(), areas.end());
  std::size_t different_areas = 0;
  for (std::size_t f = 0; f < areas.size(); ++f)
    if (std::abs(areas[f] - CGAL::to_double(o.face_areas[f])) > 1e-12) ++different_areas;
  EXPECT_EQ(different_areas, 0u) << what << ": face areas differ from the overlay's";
  EXPECT_TRUE(agree<Traits>(twice_total, twice_area_of<Traits>(d), 1e-12, 1.0)) << what << ": the total area";
}

TYPED_TEST(KernelIntegerCoordinates, TracesAndTheCommonSubdivisionAreTheExactOverlayAfterFlipsInsertionsAndSplits) {
  using Traits = TypeParam;
  using FT = typename Traits::FT;
  using Tri = IT::Integer_coordinates_triangulation<Traits>;
  const Flat_domain d = L_domain_with_hole_and_constraints(4, 25);
  const Mesh3 mesh = mesh_of(d);
  Tri t(mesh);
  std::vector<Position<Traits>> pos = positions_of<Traits>(d);
  std::vector<Exact_point> exact_pos;
  for (const Point& p : d.points) exact_pos.emplace_back(p.x(), p.y());
  EXPECT_GT(t.flip_to_Delaunay(), 0u);
  expect_traces_and_subdivision_match_the_plane<Traits>(t, d, mesh, pos, exact_pos, "after flips");
  // Points in faces at integer weights, interior edges split at 1/3 and boundary edges at 1/2.
  std::mt19937 rng(5);
  for (int k = 0; k < 9; ++k) {
    Vertex_index v;
    Position<Traits> p;
    Exact_point q;
    if (k % 3 == 0) {
      std::vector<Face_index> live(t.faces().begin(), t.faces().end());
      const Face_index f = live[rng() % live.size()];
      const Halfedge_index h = t.halfedge(f);
      const std::array<Vertex_index, 3> c{t.source(h), t.target(h), t.target(t.next(h))};
      const std::array<int, 3> w{int(1 + rng() % 3), int(1 + rng() % 3), int(1 + rng() % 3)};
      const std::array<FT, 3> b{Traits::from_double(w[0]), Traits::from_double(w[1]), Traits::from_double(w[2])};
      const FT s = b[0] + b[1] + b[2];
      for (int i = 0; i < 2; ++i) p[i] = (b[0] * pos[c[0].idx()][i] + b[1] * pos[c[1].idx()][i] + b[2] * pos[c[2].idx()][i]) / s;
      const CGAL::Epeck::FT ws(w[0] + w[1] + w[2]);
      q = Exact_point((w[0] * exact_pos[c[0].idx()].x() + w[1] * exact_pos[c[1].idx()].x() + w[2] * exact_pos[c[2].idx()].x()) / ws,
                      (w[0] * exact_pos[c[0].idx()].y() + w[1] * exact_pos[c[1].idx()].y() + w[2] * exact_pos[c[2].idx()].y()) / ws);
      v = t.insert_in_face(f, b);
    } else {
      const bool boundary = k % 3 == 2;
      std::vector<Edge_index> live;
      for (const Edge_index e : t.edges())
        if (t.is_boundary(e) == boundary) live.push_back(e);
      const Halfedge_index h = t.halfedge(live[rng() % live.size()]);
      const FT s = boundary ? FT(1) / FT(2) : FT(1) / FT(3);
      const CGAL::Epeck::FT se = boundary ? CGAL::Epeck::FT(1) / 2 : CGAL::Epeck::FT(1) / 3;
      const Vertex_index a = t.source(h), b = t.target(h);
      p = {(FT(1) - s) * pos[a.idx()][0] + s * pos[b.idx()][0], (FT(1) - s) * pos[a.idx()][1] + s * pos[b.idx()][1]};
      q = Exact_point((1 - se) * exact_pos[a.idx()].x() + se * exact_pos[b.idx()].x(),
                      (1 - se) * exact_pos[a.idx()].y() + se * exact_pos[b.idx()].y());
      v = t.split_edge(h, s);
    }
    if (pos.size() <= v.idx()) {
      pos.resize(v.idx() + 1);
      exact_pos.resize(v.idx() + 1);
    }
    pos[v.idx()] = p;
    exact_pos[v.idx()] = q;
  }
  expect_traces_and_subdivision_match_the_plane<Traits>(t, d, mesh, pos, exact_pos, "after insertions and splits");
  t.flip_to_Delaunay();
  expect_traces_and_subdivision_match_the_plane<Traits>(t, d, mesh, pos, exact_pos, "after flipping again");
}

} // namespace
