// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tests of intrinsic simplification (Intrinsic_simplification.h), point
// tracking (Tracked_points.h), the operation log and the prolongation.
//
// Oracles independent of the simplifier: the Euler characteristic (Gauss-
// Bonnet: the angle defects must add up to 2 pi (V - E + F)), the 3D
// coordinates of a planar mesh (intrinsic geometry = Euclidean geometry:
// tracked points and coarse edge lengths must match the plane), the
// connectivity validator, the filtered exact Delaunay predicate, and a replay
// of the recorded history from a fresh copy of the input.

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Tangent_prolongation.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#include "support/generated_meshes.h"
#include "support/prolongation_rows.h"

#include <algorithm>
#include <chrono>
#include <complex>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
namespace S = IT::Simplification;
namespace fs = std::filesystem;
using Kernel = CGAL::Epick;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::Tracked_points>;

namespace {

// A planar n x n grid in z = 0 with diagonals alternating, slightly jittered
// inside (deterministically) so that the Delaunay triangulation is unique.
Mesh planar_grid(int n) { return intrinsic_test::sine_jittered_grid<Mesh>(n, 0.0); }

// A sphere-like closed mesh: an icosahedron subdivided and projected.
Mesh bumpy_sphere(int level) {
  Mesh m;
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> pts = {{-1, p, 0}, {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                                            {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  std::vector<std::array<int, 3>> fs = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      pts.push_back({(pts[a][0] + pts[b][0]) / 2, (pts[a][1] + pts[b][1]) / 2, (pts[a][2] + pts[b][2]) / 2});
      return mid[key] = int(pts.size()) - 1;
    };
    std::vector<std::array<int, 3>> nf;
    for (const auto& f : fs) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      nf.push_back({f[0], a, c});
      nf.push_back({f[1], b, a});
      nf.push_back({f[2], c, b});
      nf.push_back({a, b, c});
    }
    fs = nf;
  }
  std::vector<Mesh::Vertex_index> v;
  for (const auto& q : pts) {
    const double r = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    const double bump = 1 + 0.15 * std::sin(3 * q[0] / r) * std::cos(2 * q[1] / r);
    v.push_back(m.add_vertex(Kernel::Point_3(bump * q[0] / r, bump * q[1] / r, bump * q[2] / r)));
  }
  for (const auto& f : fs) m.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return m;
}

long euler_characteristic(const Tri& t) {
  return long(t.number_of_vertices()) - long(t.number_of_edges()) + long(t.number_of_faces());
}

double total_defect(const Tri& t) {
  double s = 0;
  for (const IT::Vertex_index v : t.vertices()) s += t.angle_defect(v);
  return s;
}

// Every tracked point in a live face, with coordinates >= -1e-12 summing to 1.
std::string check_points(const Tri& t) {
  const IT::Tracked_points& tp = t.correspondence();
  for (std::size_t p = 0; p < tp.number_of_points(); ++p) {
    const IT::Surface_location l = tp.location(p);
    if (l.vertex.is_valid()) {
      if (l.vertex.idx() >= t.complex().vertex_capacity() || t.complex().is_removed(l.vertex))
        return "point " + std::to_string(p) + " at a removed vertex";
      continue;
    }
    if (!l.face.is_valid() || l.face.idx() >= t.complex().face_capacity() || t.complex().is_removed(l.face))
      return "point " + std::to_string(p) + " in no live face";
    const double s = l.bary[0] + l.bary[1] + l.bary[2];
    if (std::abs(s - 1) > 1e-12) return "point " + std::to_string(p) + ": coordinates sum to " + std::to_string(s);
    for (const double b : l.bary)
      if (!(b >= -1e-12)) return "point " + std::to_string(p) + ": negative coordinate";
  }
  return {};
}

using intrinsic_test::check_prolongation;

std::size_t non_Delaunay_edges(const Tri& t) {
  std::size_t n = 0;
  for (const IT::Edge_index e : t.edges()) {
    if (t.is_boundary(e)) continue;
    const IT::Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    if (IT::Filtered_intrinsic_traits::delaunay_sign(t.length(t.next(h)), t.length(t.prev(h)), t.length(h),
                                                     t.length(t.next(o)), t.length(t.prev(o))) == CGAL::NEGATIVE)
      ++n;
  }
  return n;
}

// Records the removed vertices.
struct Recording_visitor : S::Default_visitor {
  std::vector<IT::Vertex_index>* removed = nullptr;
  std::vector<IT::Vertex_index>* skipped = nullptr;
  template <class T> void on_removed(const T&, IT::Vertex_index v) { removed->push_back(v); }
  template <class T> void on_skipped(const T&, IT::Vertex_index v, S::Skip_reason) { skipped->push_back(v); }
};

// A user cost: remove the vertices of largest index first.
struct By_index {
  template <class C> double operator()(const C&, IT::Vertex_index v) const { return -double(v.idx()); }
};

std::string corpus_dir() { return INTRINSIC_CGAL_MESHES_DIR; }

} // namespace

TEST(Simplification, ClosedMeshKeepsValidityTotalCurvatureAndDelaunay) {
  const Mesh m = bumpy_sphere(3);  // 642 vertices
  Tri t(m);
  const long chi = euler_characteristic(t);
  const auto res = IT::simplify(t, S::Stop_at_vertex_count(60));
  EXPECT_EQ(t.number_of_vertices(), 60u);
  EXPECT_EQ(res.removed_vertices, 642u - 60u);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(euler_characteristic(t), chi);
  EXPECT_NEAR(total_defect(t), 2 * std::numbers::pi * double(chi), 1e-9);
  EXPECT_EQ(non_Delaunay_edges(t), 0u);
  EXPECT_EQ(check_points(t), "");
  EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t)), "");
}

TEST(Simplification, FlatGridTrackedPointsMatchTheirPlanarPositions) {
  const int n = 14;
  const Mesh m = planar_grid(n);
  Tri t(m);
  // Keep the boundary: only interior (flat) vertices go, so the coarse
  // triangulation is a triangulation of the same planar square.
  Recording_visitor vis;
  std::vector<IT::Vertex_index> removed, skipped;
  vis.removed = &removed;
  vis.skipped = &skipped;
  IT::Simplification_parameters<S::Curvature_cost, Recording_visitor> params;
  params.visitor = vis;
  for (const IT::Vertex_index v : t.vertices())
    if (t.is_boundary(v)) params.constrained_vertices.push_back(v);
  // Three user points registered in input faces.
  const std::size_t p0 = t.correspondence().add_point(t, IT::Face_index(5), {0.2, 0.3, 0.5});
  const std::size_t p1 = t.correspondence().add_point(t, IT::Face_index(100), {1, 1, 1});
  const std::size_t p2 = t.correspondence().add_point(t, IT::Face_index(222), {0.9, 0.05, 0.05});
  const auto pos3 = [&](IT::Vertex_index v) { return m.point(Mesh::Vertex_index(v.idx())); };
  const auto input_point = [&](IT::Face_index f, std::array<double, 3> b) {
    const double s = b[0] + b[1] + b[2];
    const IT::Halfedge_index h = t.halfedge(f);
    const auto a = pos3(t.source(h)), c = pos3(t.target(h)), d = pos3(t.target(t.next(h)));
    return std::array<double, 2>{(b[0] * a.x() + b[1] * c.x() + b[2] * d.x()) / s,
                                 (b[0] * a.y() + b[1] * c.y() + b[2] * d.y()) / s};
  };
  const std::array<double, 2> q0 = input_point(IT::Face_index(5), {0.2, 0.3, 0.5});
  const std::array<double, 2> q1 = input_point(IT::Face_index(100), {1, 1, 1});
  const std::array<double, 2> q2 = input_point(IT::Face_index(222), {0.9, 0.05, 0.05});
  const auto res = IT::simplify(t, S::Stop_at_vertex_count(4 * (n - 1) + 5), params);
  EXPECT_EQ(t.number_of_vertices(), std::size_t(4 * (n - 1) + 5));
  EXPECT_EQ(res.skipped_vertices(), 0u);
  EXPECT_EQ(t.check_validity(), "");
  ASSERT_EQ(check_points(t), "");
  // Every coarse edge is a straight segment of the plane: its length is the distance of its ends.
  for (const IT::Edge_index e : t.edges()) {
    const auto a = pos3(t.source(t.halfedge(e))), b = pos3(t.target(t.halfedge(e)));
    EXPECT_NEAR(t.length(e), std::sqrt(CGAL::squared_distance(a, b)), 1e-11);
  }
  // Every tracked point maps back to its own position.
  const auto located = [&](std::size_t p) {
    const IT::Surface_location l = t.correspondence().location(p);
    if (l.vertex.is_valid()) {
      const auto q = pos3(l.vertex);
      return std::array<double, 2>{q.x(), q.y()};
    }
    const IT::Halfedge_index h = t.halfedge(l.face);
    const auto a = pos3(t.source(h)), c = pos3(t.target(h)), d = pos3(t.target(t.next(h)));
    return std::array<double, 2>{l.bary[0] * a.x() + l.bary[1] * c.x() + l.bary[2] * d.x(),
                                 l.bary[0] * a.y() + l.bary[1] * c.y() + l.bary[2] * d.y()};
  };
  double worst = 0;
  for (std::size_t i = 0; i < t.correspondence().number_of_input_vertices(); ++i) {
    const auto q = located(i);
    const auto r = m.point(Mesh::Vertex_index(IT::size_type(i)));
    worst = (std::max)(worst, std::hypot(q[0] - r.x(), q[1] - r.y()));
  }
  for (const auto& [p, q] : {std::pair{p0, q0}, std::pair{p1, q1}, std::pair{p2, q2}}) {
    const auto l = located(p);
    worst = (std::max)(worst, std::hypot(l[0] - q[0], l[1] - q[1]));
  }
  EXPECT_LT(worst, 1e-11);
  // Constrained vertices were never removed; no vertex was removed twice.
  for (const IT::Vertex_index v : params.constrained_vertices) EXPECT_FALSE(t.complex().is_removed(v));
  std::set<IT::Vertex_index> unique(removed.begin(), removed.end());
  EXPECT_EQ(unique.size(), removed.size());
  EXPECT_EQ(removed.size(), res.removed_vertices);
}

TEST(Simplification, ReplayOfTheFlipsOfFlipToDelaunayOnRectanglesGivesTheSameLengthsBitForBit) {
  // flip_to_Delaunay flips and settles each new diagonal in one step; the replay goes through the
  // public flip_unchecked() and make_flipped_edge_Delaunay(). On rectangles of random sizes (a
  // tie for each diagonal, decided by the rounding, and the clamp of the new diagonals) both must
  // give the same lengths, bit for bit.
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  const int n = 14;
  std::vector<double> xs{0}, ys{0};
  for (int i = 1; i < n; ++i) {
    xs.push_back(xs.back() + 0.4 + 0.6 * std::abs(std::sin(1.3 * i)));
    ys.push_back(ys.back() + 0.4 + 0.6 * std::abs(std::cos(0.7 * i)));
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) v.push_back(m.add_vertex(Kernel::Point_3(xs[i], ys[j], 0)));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = v[j * n + i], b = v[j * n + i + 1], c = v[(j + 1) * n + i + 1], d = v[(j + 1) * n + i];
      if ((i * 7 + j * 3) % 5 < 2) { m.add_face(a, b, c); m.add_face(a, c, d); }
      else { m.add_face(a, b, d); m.add_face(b, c, d); }
    }
  Tri t(m);
  t.correspondence().record_history(true);
  const std::size_t flips = t.flip_to_Delaunay();
  EXPECT_GT(flips, 20u);
  EXPECT_EQ(t.number_of_non_Delaunay_edges(), 0u);
  Tri r(m);
  t.correspondence().history().replay(r);
  ASSERT_EQ(r.complex().edge_capacity(), t.complex().edge_capacity());
  for (const IT::Edge_index e : t.edges()) {
    EXPECT_EQ(r.length(e), t.length(e));
    EXPECT_EQ(r.source(r.halfedge(e)), t.source(t.halfedge(e)));
    EXPECT_EQ(r.target(r.halfedge(e)), t.target(t.halfedge(e)));
  }
}

TEST(Simplification, ReplayOfTheHistoryRebuildsTheSameTriangulation) {
  const Mesh m = bumpy_sphere(2);
  Tri t(m);
  t.correspondence().record_history(true);
  IT::simplify(t, S::Stop_at_vertex_ratio(0.2));
  Tri r(m);
  t.correspondence().history().replay(r);
  ASSERT_EQ(r.complex().vertex_capacity(), t.complex().vertex_capacity());
  EXPECT_EQ(r.number_of_vertices(), t.number_of_vertices());
  EXPECT_EQ(r.number_of_faces(), t.number_of_faces());
  ASSERT_EQ(r.complex().edge_capacity(), t.complex().edge_capacity());
  for (const IT::Edge_index e : t.edges()) {
    ASSERT_FALSE(r.complex().is_removed(e));
    EXPECT_EQ(r.length(e), t.length(e));
    EXPECT_EQ(r.source(r.halfedge(e)), t.source(t.halfedge(e)));
    EXPECT_EQ(r.target(r.halfedge(e)), t.target(t.halfedge(e)));
  }
  for (std::size_t p = 0; p < t.correspondence().number_of_points(); ++p) {
    const auto a = t.correspondence().location(p), b = r.correspondence().location(p);
    EXPECT_EQ(a.vertex, b.vertex);
    EXPECT_EQ(a.face, b.face);
  }
  // A history does not apply to another triangulation.
  Tri other(bumpy_sphere(1));
  EXPECT_THROW(t.correspondence().history().replay(other), IT::Invalid_argument);
}

TEST(Simplification, SkippedVerticesAreCountedByReason) {
  // Tetrahedron: one removal leaves two faces glued along their sides, whose
  // vertices (degree two) cannot be removed.
  {
    Mesh m;
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({0, 1, 0}),
               d = m.add_vertex({0, 0, 1});
    m.add_face(a, c, b); m.add_face(a, b, d); m.add_face(a, d, c); m.add_face(b, c, d);
    Tri t(m);
    const auto res = IT::simplify(t, S::Stop_at_vertex_count(1));
    EXPECT_EQ(res.removed_vertices, 1u);
    EXPECT_EQ(res.skipped[std::size_t(S::Skip_reason::not_removable)], 3u);
    EXPECT_EQ(res.skipped_vertices(), 3u);
    EXPECT_EQ(t.number_of_faces(), 2u);
    EXPECT_EQ(t.check_validity(), "");
    EXPECT_NEAR(total_defect(t), 4 * std::numbers::pi, 1e-9);
    EXPECT_EQ(check_points(t), "");
  }
  // A single triangle: every vertex is an ear whose removal would remove the last face.
  {
    Mesh m;
    m.add_face(m.add_vertex({0, 0, 0}), m.add_vertex({1, 0, 0}), m.add_vertex({0, 1, 0}));
    Tri t(m);
    const auto res = IT::simplify(t, S::Stop_at_vertex_count(1));
    EXPECT_EQ(res.removed_vertices, 0u);
    EXPECT_EQ(res.skipped[std::size_t(S::Skip_reason::last_face)], 3u);
    EXPECT_EQ(t.check_validity(), "");
  }
}

TEST(Simplification, BoundaryVerticesAreRemovedAndTotalCurvatureKept) {
  const Mesh m = planar_grid(12);
  Tri t(m);
  const long chi = euler_characteristic(t);
  const auto res = IT::simplify(t, S::Stop_at_vertex_count(20));
  EXPECT_EQ(t.number_of_vertices(), 20u);
  EXPECT_EQ(res.skipped_vertices(), 0u);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_NEAR(total_defect(t), 2 * std::numbers::pi * double(chi), 1e-9);
  EXPECT_EQ(non_Delaunay_edges(t), 0u);
  EXPECT_EQ(check_points(t), "");
  EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t)), "");
}

// The policies' concepts accept the package's models and a user's minimal
// ones, and refuse types that lack a member or return the wrong kind of value.
struct Minimal_stop { bool operator()(double, std::size_t, std::size_t) const { return true; } };
struct Stop_without_counts { bool operator()(double) const { return true; } };
struct Cost_returning_a_string { std::string operator()(const Tri&, IT::Vertex_index) const { return {}; } };
struct Visitor_without_on_skipped {
  void on_started(const Tri&) {}
  void on_selected(const Tri&, IT::Vertex_index, double) {}
  void on_removed(const Tri&, IT::Vertex_index) {}
  void on_finished(const Tri&) {}
};
struct Visitor_hiding_on_removed : S::Default_visitor {
  int removed = 0;
  template <class T> void on_removed(const T&, IT::Vertex_index) { ++removed; }
};
static_assert(S::SimplificationStopPredicate<S::Stop_at_vertex_count>);
static_assert(S::SimplificationStopPredicate<S::Stop_at_vertex_ratio>);
static_assert(S::SimplificationStopPredicate<S::Stop_at_cost>);
static_assert(S::SimplificationStopPredicate<Minimal_stop>);
static_assert(!S::SimplificationStopPredicate<Stop_without_counts>);
static_assert(S::SimplificationVisitor<S::Default_visitor, Tri>);
static_assert(S::SimplificationVisitor<Visitor_hiding_on_removed, Tri>);
static_assert(!S::SimplificationVisitor<Visitor_without_on_skipped, Tri>);
using Simplifier_view = IT::internal::Simplifier<Tri>;  // the Context that simplify() hands to a cost
static_assert(S::SimplificationCost<S::Curvature_cost, Simplifier_view>);
static_assert(S::SimplificationCost<S::Area_cost, Simplifier_view>);
static_assert(S::SimplificationCost<S::Mixed_cost<>, Simplifier_view>);
static_assert(!S::SimplificationCost<Cost_returning_a_string, Tri>);

TEST(Simplification, CostsAndStopPredicates) {
  const Mesh m = bumpy_sphere(2);
  {
    Tri t(m);
    IT::Simplification_parameters<S::Area_cost> p;
    IT::simplify(t, S::Stop_at_vertex_ratio(0.5), p);
    EXPECT_LE(double(t.number_of_vertices()), 0.5 * 162);
    EXPECT_GT(double(t.number_of_vertices()), 0.5 * 162 - 1);
  }
  {
    // The cost reached at half the vertices, then a run stopped by that cost.
    Tri t(m), u(m);
    IT::Simplification_parameters<S::Mixed_cost<>> p{S::Mixed_cost<>(0.3)};
    const auto half = IT::simplify(t, S::Stop_at_vertex_ratio(0.5), p);
    ASSERT_GT(half.last_cost, 0.0);
    const auto res = IT::simplify(u, S::Stop_at_cost(half.last_cost), p);
    EXPECT_LE(res.last_cost, half.last_cost);
    EXPECT_GE(res.removed_vertices, half.removed_vertices);
    EXPECT_LT(res.removed_vertices, 162u - 4u);
    EXPECT_EQ(u.check_validity(), "");
  }
  {
    Tri t(m);
    IT::Simplification_parameters<By_index> p;
    IT::simplify(t, S::Stop_at_vertex_count(100), p);
    for (IT::size_type v = 0; v < 100; ++v) EXPECT_FALSE(t.complex().is_removed(IT::Vertex_index(v))) << v;
  }
}

TEST(Simplification, BadParametersThrowInvalidArgument) {
  EXPECT_THROW(S::Stop_at_vertex_count(0), IT::Invalid_argument);
  EXPECT_THROW(S::Stop_at_vertex_ratio(0), IT::Invalid_argument);
  EXPECT_THROW(S::Stop_at_vertex_ratio(1.5), IT::Invalid_argument);
  EXPECT_THROW(S::Stop_at_vertex_ratio(std::nan("")), IT::Invalid_argument);
  EXPECT_THROW(S::Stop_at_cost(-1), IT::Invalid_argument);
  EXPECT_THROW(S::Mixed_cost<>(1.5), IT::Invalid_argument);
  Tri t(bumpy_sphere(1));
  IT::Simplification_parameters<> p;
  p.constrained_vertices.push_back(IT::Vertex_index(100000));
  EXPECT_THROW(IT::simplify(t, S::Stop_at_vertex_count(3), p), IT::Invalid_argument);
  IT::Simplification_parameters<> q;
  q.flattening_tolerance = 0;
  EXPECT_THROW(IT::simplify(t, S::Stop_at_vertex_count(3), q), IT::Invalid_argument);
  EXPECT_THROW(t.scale_vertex(IT::Vertex_index(0), 0.0), IT::Invalid_argument);
  EXPECT_THROW(t.correspondence().add_point(t, IT::Face_index(0), {-1, 1, 1}), IT::Invalid_argument);
  EXPECT_EQ(t.number_of_vertices(), 42u);  // nothing happened
}

namespace {

// What a simplification did, to compare two runs: the result, the visitor's
// record, the connectivity and the lengths.
struct Simplified {
  IT::Simplification_result res;
  std::vector<IT::Vertex_index> removed, skipped;
  std::vector<IT::Vertex_index> targets;  // by halfedge index
  std::vector<double> lengths;            // by edge index
};

void record(Simplified& out, const IT::Simplification_result& res, const Tri& t) {
  out.res = res;
  for (const IT::Halfedge_index h : t.halfedges()) out.targets.push_back(t.target(h));
  for (const IT::Edge_index e : t.edges()) out.lengths.push_back(t.length(e));
}

void expect_same_simplification(const Simplified& a, const Simplified& b) {
  EXPECT_EQ(a.res.vertices, b.res.vertices);
  EXPECT_EQ(a.res.removed_vertices, b.res.removed_vertices);
  EXPECT_EQ(a.res.skipped, b.res.skipped);
  EXPECT_EQ(a.res.Delaunay_flips, b.res.Delaunay_flips);
  EXPECT_EQ(a.res.last_cost, b.res.last_cost);  // bit for bit
  EXPECT_EQ(a.removed, b.removed);
  EXPECT_EQ(a.skipped, b.skipped);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.lengths, b.lengths);  // bit for bit
}

// The former form: a Simplification_parameters object with a recording visitor.
template <class Cost, class Stop, class Set>
Simplified with_struct(const Mesh& m, const Stop& stop, Cost cost, Set&& set) {
  Simplified out;
  Tri t(m);
  IT::Simplification_parameters<Cost, Recording_visitor> p{cost};
  p.visitor.removed = &out.removed;
  p.visitor.skipped = &out.skipped;
  set(p);
  record(out, IT::simplify(t, stop, p), t);
  return out;
}

// The named parameters, the visitor given by reference.
template <class Stop, class MakeNp>
Simplified with_named_parameters(const Mesh& m, const Stop& stop, MakeNp&& make_np) {
  Simplified out;
  Tri t(m);
  Recording_visitor vis;
  vis.removed = &out.removed;
  vis.skipped = &out.skipped;
  record(out, IT::simplify(t, stop, make_np(std::ref(vis))), t);
  return out;
}

const auto no_change = [](auto&) {};

struct Counting_visitor : S::Default_visitor {
  std::size_t removals = 0;
  template <class T> void on_removed(const T&, IT::Vertex_index) { ++removals; }
};

} // namespace

TEST(SimplificationNamedParameters, CostsAndStopPredicatesGiveTheResultsOfSimplificationParameters) {
  const Mesh m = bumpy_sphere(2);
  const S::Stop_at_vertex_count to_60(60);
  const Simplified curvature = with_struct(m, to_60, S::Curvature_cost{}, no_change);
  expect_same_simplification(
      with_named_parameters(m, to_60, [](auto vis) { return IT::parameters::visitor(vis); }), curvature);
  // A cost (CGAL's name get_cost) chained after CGAL's visitor, and the other way round.
  const Simplified area = with_struct(m, to_60, S::Area_cost{}, no_change);
  EXPECT_NE(area.removed, curvature.removed);  // the cost is read
  expect_same_simplification(
      with_named_parameters(m, to_60, [](auto vis) { return IT::parameters::visitor(vis).get_cost(S::Area_cost{}); }),
      area);
  expect_same_simplification(
      with_named_parameters(m, to_60, [](auto vis) { return IT::parameters::get_cost(S::Area_cost{}).visitor(vis); }),
      area);
  // A plain CGAL object holds both CGAL names.
  expect_same_simplification(
      with_named_parameters(m, to_60,
                            [](auto vis) { return CGAL::parameters::get_cost(S::Area_cost{}).visitor(vis); }),
      area);
  // A mixed cost with the ratio and cost stop predicates.
  const S::Stop_at_vertex_ratio half(0.5);
  const Simplified mixed = with_struct(m, half, S::Mixed_cost<>(0.3), no_change);
  expect_same_simplification(with_named_parameters(m, half,
                                                   [](auto vis) {
                                                     return IT::parameters::get_cost(S::Mixed_cost<>(0.3)).visitor(vis);
                                                   }),
                             mixed);
  const S::Stop_at_cost by_cost(mixed.res.last_cost);
  const Simplified cost_stopped = with_struct(m, by_cost, S::Mixed_cost<>(0.3), no_change);
  expect_same_simplification(with_named_parameters(m, by_cost,
                                                   [](auto vis) {
                                                     return IT::parameters::get_cost(S::Mixed_cost<>(0.3)).visitor(vis);
                                                   }),
                             cost_stopped);
  // A user cost.
  const Simplified by_index = with_struct(m, to_60, By_index{}, no_change);
  expect_same_simplification(
      with_named_parameters(m, to_60, [](auto vis) { return IT::parameters::get_cost(By_index{}).visitor(vis); }),
      by_index);
}

TEST(SimplificationNamedParameters, PackageOptionsGiveTheResultsOfSimplificationParameters) {
  const Mesh m = planar_grid(10);
  const S::Stop_at_vertex_count to_20(20);
  std::vector<IT::Vertex_index> boundary;
  {
    const Tri t(m);
    for (const IT::Vertex_index v : t.vertices())
      if (t.is_boundary(v)) boundary.push_back(v);
  }
  const Simplified kept = with_struct(m, to_20, S::Curvature_cost{}, [&](auto& p) { p.constrained_vertices = boundary; });
  for (const IT::Vertex_index v : boundary) EXPECT_EQ(std::count(kept.removed.begin(), kept.removed.end(), v), 0);
  expect_same_simplification(with_named_parameters(m, to_20,
                                                   [&](auto vis) {
                                                     return IT::parameters::constrained_vertices(boundary).visitor(vis);
                                                   }),
                             kept);
  // Without the Delaunay restoration no flip is made.
  const Simplified no_flips = with_struct(m, to_20, S::Curvature_cost{}, [](auto& p) { p.restore_Delaunay = false; });
  EXPECT_EQ(no_flips.res.Delaunay_flips, 0u);
  expect_same_simplification(
      with_named_parameters(m, to_20, [](auto vis) { return IT::parameters::visitor(vis).restore_Delaunay(false); }),
      no_flips);
  // One Newton step flattens nothing on a curved surface; a looser tolerance.
  const Mesh sphere = bumpy_sphere(1);
  const Simplified one_step =
      with_struct(sphere, to_20, S::Curvature_cost{}, [](auto& p) { p.max_newton_iterations = 1; });
  EXPECT_GT(one_step.res.skipped[std::size_t(S::Skip_reason::flattening_failed)], 0u);
  expect_same_simplification(with_named_parameters(sphere, to_20,
                                                   [](auto vis) {
                                                     return IT::parameters::max_newton_iterations(1).visitor(vis);
                                                   }),
                             one_step);
  const Simplified loose =
      with_struct(sphere, to_20, S::Area_cost{}, [](auto& p) { p.flattening_tolerance = 1e-6; });
  expect_same_simplification(with_named_parameters(sphere, to_20,
                                                   [](auto vis) {
                                                     return IT::parameters::flattening_tolerance(1e-6)
                                                         .get_cost(S::Area_cost{})
                                                         .visitor(vis);
                                                   }),
                             loose);
  // Bad values throw as before.
  Tri t(sphere);
  EXPECT_THROW(IT::simplify(t, to_20, IT::parameters::flattening_tolerance(0.0)), IT::Invalid_argument);
  EXPECT_THROW(IT::simplify(t, to_20, IT::parameters::max_newton_iterations(0)), IT::Invalid_argument);
  EXPECT_THROW(IT::simplify(t, to_20, IT::parameters::constrained_vertices(std::vector{IT::Vertex_index(100000)})),
               IT::Invalid_argument);
  EXPECT_EQ(t.number_of_vertices(), 42u);  // nothing happened
}

TEST(SimplificationNamedParameters, DefaultCallAndAVisitorByValue) {
  const Mesh m = bumpy_sphere(2);
  const S::Stop_at_vertex_count to_40(40);
  Simplified by_default, by_struct, by_values;
  {
    Tri t(m);
    record(by_default, IT::simplify(t, to_40), t);
  }
  {
    Tri t(m);
    record(by_struct, IT::simplify(t, to_40, IT::Simplification_parameters<>{}), t);
  }
  {
    Tri t(m);
    record(by_values, IT::simplify(t, to_40, IT::parameters::default_values()), t);
  }
  EXPECT_EQ(by_default.res.vertices, 40u);
  expect_same_simplification(by_default, by_struct);
  expect_same_simplification(by_values, by_struct);
  // A visitor given by value is a copy: the caller's one is not told, unless given as std::ref.
  Counting_visitor counting;
  Tri t(m);
  IT::simplify(t, to_40, IT::parameters::visitor(counting));
  EXPECT_EQ(counting.removals, 0u);
  IT::simplify(t, S::Stop_at_vertex_count(30), IT::parameters::visitor(std::ref(counting)));
  EXPECT_EQ(counting.removals, 10u);
  // The copy still records through its pointers.
  std::vector<IT::Vertex_index> removed, skipped;
  Recording_visitor vis;
  vis.removed = &removed;
  vis.skipped = &skipped;
  Tri u(m);
  IT::simplify(u, to_40, IT::parameters::visitor(vis));
  EXPECT_EQ(removed.size(), by_default.res.removed_vertices);
}

// Records the calls of the optional hook on_progress, and counts the removals as on_removed is told of them.
struct Progress_recording_visitor : S::Default_visitor {
  std::vector<S::Simplification_progress> calls;
  std::size_t removals = 0;
  template <class T> void on_removed(const T&, IT::Vertex_index) { ++removals; }
  template <class T> void on_progress(const T&, const S::Simplification_progress& p) {
    EXPECT_EQ(p.removed_vertices, removals);
    calls.push_back(p);
  }
};

// A visitor with on_progress is told the removals from the start to the
// result, counting up, at least once per 64 vertices taken, with the target of
// a count or ratio stop (0 for a cost stop); the simplification is the same.
TEST(SimplificationNamedParameters, VisitorWithOnProgressIsToldTheRemovalsUpToTheResult) {
  const Mesh m = bumpy_sphere(3);  // 642 vertices
  Tri plain(m);
  const auto expected = IT::simplify(plain, S::Stop_at_vertex_count(60));
  Progress_recording_visitor vis;
  Tri t(m);
  const auto res = IT::simplify(t, S::Stop_at_vertex_count(60), IT::parameters::visitor(std::ref(vis)));
  const auto& calls = vis.calls;
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls.front().removed_vertices, 0u);
  EXPECT_EQ(calls.front().vertices, 642u);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].initial_vertices, 642u);
    EXPECT_EQ(calls[i].target_vertices, 60u);
    EXPECT_EQ(calls[i].vertices, 642u - calls[i].removed_vertices);
    if (i == 0) continue;
    EXPECT_GE(calls[i].removed_vertices, calls[i - 1].removed_vertices);
    EXPECT_GE(calls[i].skipped_vertices, calls[i - 1].skipped_vertices);
  }
  EXPECT_EQ(calls.back().removed_vertices, res.removed_vertices);
  EXPECT_EQ(calls.back().removed_vertices, 642u - 60u);
  EXPECT_EQ(calls.back().skipped_vertices, res.skipped_vertices());
  EXPECT_GE(calls.size(), 2 + (res.removed_vertices + res.skipped_vertices()) / 64);
  EXPECT_EQ(res.removed_vertices, expected.removed_vertices);
  EXPECT_EQ(res.Delaunay_flips, expected.Delaunay_flips);
  EXPECT_EQ(res.last_cost, expected.last_cost);

  Progress_recording_visitor by_ratio, by_cost;
  Tri u(m), w(m);
  IT::simplify(u, S::Stop_at_vertex_ratio(0.25), IT::parameters::visitor(std::ref(by_ratio)));
  ASSERT_FALSE(by_ratio.calls.empty());
  EXPECT_EQ(by_ratio.calls.back().target_vertices, 160u);  // floor(0.25 * 642)
  EXPECT_EQ(by_ratio.calls.back().vertices, 160u);
  IT::simplify(w, S::Stop_at_cost(1e-3), IT::parameters::visitor(std::ref(by_cost)));
  ASSERT_FALSE(by_cost.calls.empty());
  EXPECT_EQ(by_cost.calls.back().target_vertices, 0u);
}

TEST(SimplificationNamedParameters, OneObjectForConstructionAndRefinement) {
  const Mesh m = bumpy_sphere(1);
  // A vertex point map doubling the points (exactly: a power of two): every length doubles bit for bit.
  const auto doubled = boost::make_function_property_map<Mesh::Vertex_index, Kernel::Point_3>(
      [&m](Mesh::Vertex_index v) {
        const Kernel::Point_3& p = m.point(v);
        return Kernel::Point_3(2 * p.x(), 2 * p.y(), 2 * p.z());
      });
  const auto np = IT::parameters::vertex_point_map(doubled).min_angle(30).max_circumradius(0.3).max_insertions(100);
  Tri t(m, np), u(m), w(m, CGAL::parameters::vertex_point_map(doubled));
  for (const IT::Edge_index e : t.edges()) EXPECT_EQ(t.length(e), 2 * u.length(e));
  const IT::Refinement_statistics st = IT::delaunay_refine(t, np);
  const IT::Refinement_statistics sw =
      IT::delaunay_refine(w, IT::refinement_parameters::min_angle(30).max_circumradius(0.3).max_insertions(100));
  EXPECT_GT(st.inserted_vertices, 0u);
  EXPECT_EQ(st.inserted_vertices, sw.inserted_vertices);
  ASSERT_EQ(t.number_of_edges(), w.number_of_edges());
  for (const IT::Edge_index e : t.edges()) EXPECT_EQ(t.length(e), w.length(e));
}

TEST(Simplification, CoarseTriangulationFlipsRefinesWritesAndHasALaplacian) {
  Tri t(bumpy_sphere(2));
  IT::simplify(t, S::Stop_at_vertex_count(40));
  // .itri round trip.
  std::stringstream ss;
  IT::IO::write_itri(ss, t);
  const auto back = IT::IO::read_itri(ss);
  EXPECT_EQ(back.triangulation.number_of_vertices(), 40u);
  EXPECT_EQ(back.triangulation.number_of_faces(), t.number_of_faces());
  std::vector<double> a, b;
  for (const IT::Edge_index e : t.edges()) a.push_back(t.length(e));
  for (const IT::Edge_index e : back.triangulation.edges()) b.push_back(back.triangulation.length(e));
  EXPECT_EQ(a, b);
  // Laplacian: symmetric, rows summing to zero, nonnegative weights (Delaunay).
  const Eigen::SparseMatrix<double> L = IT::cotan_Laplacian(t);
  EXPECT_LT((Eigen::SparseMatrix<double>(L - Eigen::SparseMatrix<double>(L.transpose()))).norm(), 1e-12);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(L.cols());
  EXPECT_LT((L * ones).norm(), 1e-9);
  for (const IT::Edge_index e : t.edges()) EXPECT_GE(t.cotan_weight(e), -1e-12);
  // Refinement and flips keep the points valid.
  const IT::Face_index f = *t.faces().begin();
  t.insert_in_face(f, {1, 1, 1});
  EXPECT_EQ(check_points(t), "");
  std::size_t flipped = 0;
  for (const IT::Edge_index e : t.edges())
    if (t.flip(e) == IT::Flip_status::flipped && ++flipped == 10) break;
  EXPECT_EQ(flipped, 10u);
  t.flip_to_Delaunay();
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(check_points(t), "");
  EXPECT_NEAR(total_defect(t), 4 * std::numbers::pi, 1e-9);
}

TEST(Simplification, PolygonMeshVerticesAreRemovedAtMostOnce) {
  const fs::path path = fs::path(corpus_dir()) / "polygon_mesh.off";
  if (!fs::exists(path)) GTEST_SKIP() << "no corpus";
  Mesh m;
  IT::read_surface_mesh(path.string(), m);
  Tri t(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  t.mollify();
  std::vector<IT::Vertex_index> removed, skipped;
  IT::Simplification_parameters<S::Curvature_cost, Recording_visitor> p;
  p.visitor.removed = &removed;
  p.visitor.skipped = &skipped;
  const std::size_t n0 = t.number_of_vertices();
  const auto res = IT::simplify(t, S::Stop_at_vertex_count(3), p);
  std::set<IT::Vertex_index> unique(removed.begin(), removed.end());
  EXPECT_EQ(unique.size(), removed.size());
  EXPECT_EQ(n0 - t.number_of_vertices(), removed.size());
  for (const IT::Vertex_index v : skipped) EXPECT_EQ(unique.count(v), 0u);
  EXPECT_EQ(res.removed_vertices + res.skipped_vertices() + t.number_of_vertices() >= n0, true);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(check_points(t), "");
}

TEST(Simplification, WorksWithDoubleTraitsAndWithoutCorrespondence) {
  const Mesh m = bumpy_sphere(1);  // 42 vertices
  {
    IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::No_correspondence> t(m);
    const auto res = IT::simplify(t, S::Stop_at_vertex_count(12));
    EXPECT_EQ(t.number_of_vertices(), 12u);
    EXPECT_EQ(res.removed_vertices, 30u);
    EXPECT_TRUE(t.is_valid());
    EXPECT_TRUE(t.is_Delaunay());
  }
  {
    IT::Intrinsic_triangulation<IT::Double_intrinsic_traits, IT::Tracked_points> t(m);
    IT::simplify(t, S::Stop_at_vertex_count(12));
    EXPECT_EQ(t.number_of_vertices(), 12u);
    EXPECT_TRUE(t.is_valid());
  }
}

namespace {

// Planar positions of every vertex of a triangulation of a flat planar mesh,
// the oracle: the faces are unfolded into the plane from the edge lengths
// alone (from one face, across faces with two placed corners, the apex left
// of the placed side), then the rigid motion taking two far apart input
// vertices to their mesh coordinates is applied. The other input vertices'
// positions check the unfolding (they are part of worst_planar_error()).
std::vector<std::array<double, 2>> planar_positions(const Tri& t, const Mesh& m) {
  const std::size_t cap = t.complex().vertex_capacity();
  std::vector<std::array<double, 2>> pos(cap, {0, 0});
  std::vector<unsigned char> known(cap, 0);
  {
    const IT::Halfedge_index h = t.halfedge(*t.faces().begin());
    const double c = t.length(h), a = t.length(t.prev(h)), b = t.length(t.next(h));
    const double x = (a * a - b * b + c * c) / (2 * c);
    pos[t.source(h).idx()] = {0, 0};
    pos[t.target(h).idx()] = {c, 0};
    pos[t.target(t.next(h)).idx()] = {x, std::sqrt((std::max)(0.0, a * a - x * x))};
    known[t.source(h).idx()] = known[t.target(h).idx()] = known[t.target(t.next(h)).idx()] = 1;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const IT::Face_index f : t.faces()) {
      IT::Halfedge_index h = t.halfedge(f);
      for (int k = 0; k < 3; ++k, h = t.next(h)) {
        const IT::Vertex_index p = t.source(h), q = t.target(h), r = t.target(t.next(h));
        if (!known[p.idx()] || !known[q.idx()] || known[r.idx()]) continue;
        const double ux = pos[q.idx()][0] - pos[p.idx()][0], uy = pos[q.idx()][1] - pos[p.idx()][1];
        const double d = std::hypot(ux, uy), a = t.length(t.prev(h)), b = t.length(t.next(h));
        const double x = (a * a - b * b + d * d) / (2 * d), y = std::sqrt((std::max)(0.0, a * a - x * x));
        pos[r.idx()] = {pos[p.idx()][0] + (x * ux - y * uy) / d, pos[p.idx()][1] + (x * uy + y * ux) / d};
        known[r.idx()] = 1;
        changed = true;
      }
    }
  }
  // The rigid motion from the unfolding to the mesh's plane, from two far apart input vertices.
  std::vector<IT::Vertex_index> inputs;
  for (const IT::Vertex_index v : t.vertices())
    if (t.is_input_vertex(v)) inputs.push_back(v);
  const auto xy = [&](IT::Vertex_index v) {
    const auto p = m.point(Mesh::Vertex_index(v.idx()));
    return std::array<double, 2>{p.x(), p.y()};
  };
  const IT::Vertex_index a = inputs.front();
  IT::Vertex_index b = a;
  double far = -1;
  for (const IT::Vertex_index v : inputs) {
    const auto pa = xy(a), pv = xy(v);
    if (std::hypot(pv[0] - pa[0], pv[1] - pa[1]) > far) { far = std::hypot(pv[0] - pa[0], pv[1] - pa[1]); b = v; }
  }
  const auto ta = xy(a), tb = xy(b), ua = pos[a.idx()], ub = pos[b.idx()];
  const double rot = std::atan2(tb[1] - ta[1], tb[0] - ta[0]) - std::atan2(ub[1] - ua[1], ub[0] - ua[0]);
  const double cr = std::cos(rot), sr = std::sin(rot);
  for (auto& p : pos) {
    const double dx = p[0] - ua[0], dy = p[1] - ua[1];
    p = {ta[0] + cr * dx - sr * dy, ta[1] + sr * dx + cr * dy};
  }
  return pos;
}

// The largest distance between a tracked input vertex's position (from its
// face, coordinates and the unfolded corners) and its true planar position.
double worst_planar_error(const Tri& t, const Mesh& m) {
  const auto pos = planar_positions(t, m);
  double worst = 0;
  for (std::size_t i = 0; i < t.correspondence().number_of_input_vertices(); ++i) {
    const IT::Surface_location l = t.correspondence().location(i);
    std::array<double, 2> q{0, 0};
    if (l.vertex.is_valid()) {
      q = pos[l.vertex.idx()];
    } else {
      const IT::Halfedge_index h = t.halfedge(l.face);
      const IT::Vertex_index c[3] = {t.source(h), t.target(h), t.target(t.next(h))};
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 2; ++d) q[d] += l.bary[k] * pos[c[k].idx()][d];
    }
    const auto r = m.point(Mesh::Vertex_index(IT::size_type(i)));
    worst = (std::max)(worst, std::hypot(q[0] - r.x(), q[1] - r.y()));
  }
  return worst;
}

// The flat grid simplified with its boundary kept (a triangulation of the
// square): every boundary vertex constrained, or only the four corners (the
// others are straight: removing them keeps the square).
Tri simplified_flat_grid(const Mesh& m, std::size_t keep, bool corners_only = false) {
  Tri t(m);
  IT::Simplification_parameters<> params;
  for (const IT::Vertex_index v : t.vertices())
    if (t.is_boundary(v) && (!corners_only || t.angle_sum(v) < 2.0))
      params.constrained_vertices.push_back(v);
  IT::simplify(t, S::Stop_at_vertex_count(keep), params);
  return t;
}

} // namespace

TEST(Simplification, FlatGridWithStraightBoundaryVerticesRemovedKeepsPlanarPositionsThroughRefinement) {
  // Removing straight boundary vertices flips sliver ears (area zero up to
  // rounding) into existence; points must not be expressed in them.
  const Mesh m = planar_grid(16);
  Tri t = simplified_flat_grid(m, 12, true);
  ASSERT_EQ(t.number_of_vertices(), 12u);
  EXPECT_EQ(check_points(t), "");
  EXPECT_LT(worst_planar_error(t, m), 1e-6);
  const auto st = IT::delaunay_refine(t, IT::refinement_parameters::min_angle(25));
  EXPECT_GT(st.segment_splits, 0u);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(check_points(t), "");
  EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t)), "");
  const double err = worst_planar_error(t, m);
  EXPECT_LT(err, 1e-6);
  std::cout << "[refined flat grid, straight boundary vertices removed] " << st.inserted_vertices
            << " inserted, worst planar error " << err << "\n";
}

TEST(Simplification, SplitEdgeReexpressesTrackedPointsOnInteriorAndBoundaryEdges) {
  const Mesh m = planar_grid(12);
  Tri t = simplified_flat_grid(m, 4 * 11 + 6);
  ASSERT_LT(worst_planar_error(t, m), 1e-11);
  // Split interior edges (from either side) and boundary edges (given by
  // their interior or their border halfedge) at various parameters.
  std::vector<IT::Edge_index> interior, boundary;
  for (const IT::Edge_index e : t.edges()) (t.is_boundary(e) ? boundary : interior).push_back(e);
  std::size_t splits = 0;
  for (std::size_t k = 0; k < 12 && k < interior.size(); ++k, ++splits) {
    const IT::Halfedge_index h = t.halfedge(interior[k]);
    t.split_edge(k % 2 ? t.opposite(h) : h, 0.2 + 0.05 * double(k));
  }
  for (std::size_t k = 0; k < 8 && k < boundary.size(); ++k, ++splits) {
    const IT::Halfedge_index h = t.halfedge(boundary[k]);
    t.split_edge(k % 2 ? t.opposite(h) : h, 0.3 + 0.05 * double(k));
  }
  EXPECT_EQ(splits, 20u);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(check_points(t), "");
  EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t)), "");
  EXPECT_LT(worst_planar_error(t, m), 1e-9);
  // The points of the split faces really moved to the new faces: some lie in faces at split vertices.
  std::size_t near_new = 0;
  for (std::size_t i = 0; i < t.correspondence().number_of_input_vertices(); ++i) {
    const IT::Surface_location l = t.correspondence().location(i);
    if (l.vertex.is_valid()) continue;
    IT::Halfedge_index h = t.halfedge(l.face);
    for (int k = 0; k < 3; ++k, h = t.next(h))
      if (!t.is_input_vertex(t.target(h))) { ++near_new; break; }
  }
  EXPECT_GT(near_new, 0u);
}

TEST(Simplification, FlatGridTrackedPointsKeepTheirPlanarPositionsThroughRefinement) {
  const Mesh m = planar_grid(16);
  Tri t = simplified_flat_grid(m, 4 * 15 + 4);
  ASSERT_LT(worst_planar_error(t, m), 1e-11);
  // A circumradius bound small enough that boundary segments get encroached and split.
  const auto st = IT::delaunay_refine(t, IT::refinement_parameters::min_angle(25).max_circumradius(0.45));
  EXPECT_GT(st.circumcenter_insertions, 0u);
  EXPECT_GT(st.segment_splits, 0u);
  EXPECT_GE(st.min_angle_deg, 25 - 1e-9);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_EQ(check_points(t), "");
  EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t)), "");
  const double err = worst_planar_error(t, m);
  EXPECT_LT(err, 1e-9);
  std::cout << "[refined flat grid] " << st.circumcenter_insertions << " circumcenters, " << st.segment_splits
            << " segment splits, worst planar error " << err << "\n";
}

namespace {

// Checks the tangent prolongation of t against the plane: a constant global
// field (angle alpha) at the coarse vertices, in their frames, must prolong to
// the same field in the input frames. The rescaled frames of the square's
// corners (angle sum pi / 2) are not planar: rows touching them are skipped.
// Returns the worst error; `checked` counts the rows compared.
double worst_tangent_error(const Tri& t, const Tri& input, const Mesh& m, const IT::Tangent_reference_points& refs,
                           std::size_t& checked, double& worst_modulus_sum) {
  const auto pos = planar_positions(t, m);
  const double alpha = 0.7;
  const auto P = IT::tangent_prolongation_matrix(t, refs, IT::Prolongation_columns::vertex_indices);
  Eigen::VectorXcd z = Eigen::VectorXcd::Zero(P.cols());
  std::vector<unsigned char> corner(P.cols(), 0);
  for (const IT::Vertex_index c : t.vertices()) {
    const IT::Vertex_index r = t.target(t.opposite(t.halfedge(c)));
    const double theta = std::atan2(pos[r.idx()][1] - pos[c.idx()][1], pos[r.idx()][0] - pos[c.idx()][0]);
    z[c.idx()] = std::polar(1.0, alpha - theta);
    corner[c.idx()] = t.angle_sum(c) < 2.0;
  }
  const Eigen::VectorXcd w = P * z;
  Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor> R = P;
  double worst = 0;
  worst_modulus_sum = 0;
  checked = 0;
  for (Eigen::Index i = 0; i < R.rows(); ++i) {
    bool skip = false;
    double moduli = 0;
    for (Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>::InnerIterator it(R, i); it; ++it) {
      moduli += std::abs(it.value());
      skip = skip || corner[it.col()];
    }
    worst_modulus_sum = (std::max)(worst_modulus_sum, std::abs(moduli - 1));
    if (skip) continue;
    const IT::Vertex_index v(static_cast<IT::size_type>(i));
    const auto a = m.point(Mesh::Vertex_index(v.idx()));
    const auto b = m.point(Mesh::Vertex_index(input.target(input.opposite(input.halfedge(v))).idx()));
    const double theta = std::atan2(b.y() - a.y(), b.x() - a.x());
    worst = (std::max)(worst, std::abs(w[i] - std::polar(1.0, alpha - theta)));
    ++checked;
  }
  return worst;
}

} // namespace

TEST(Simplification, TangentProlongationOfAConstantPlanarFieldIsConstant) {
  const Mesh m = planar_grid(16);
  const Tri input(m);
  Tri t(m);
  const IT::Tangent_reference_points refs = IT::add_tangent_reference_points(t);
  EXPECT_THROW(IT::add_tangent_reference_points(t), IT::Invalid_argument);  // not as built any more
  IT::Simplification_parameters<> params;
  for (const IT::Vertex_index v : t.vertices())
    if (t.is_boundary(v)) params.constrained_vertices.push_back(v);
  IT::simplify(t, S::Stop_at_vertex_count(4 * 15 + 8), params);
  std::size_t checked = 0;
  double moduli = 0;
  const double err = worst_tangent_error(t, input, m, refs, checked, moduli);
  EXPECT_GT(checked, 150u);
  EXPECT_LT(moduli, 1e-12);
  EXPECT_LT(err, 1e-9);
  IT::delaunay_refine(t, IT::refinement_parameters::min_angle(25).max_circumradius(0.45));
  std::size_t checked_refined = 0;
  const double err_refined = worst_tangent_error(t, input, m, refs, checked_refined, moduli);
  EXPECT_GT(checked_refined, 150u);
  EXPECT_LT(moduli, 1e-12);
  EXPECT_LT(err_refined, 1e-9);
  std::cout << "[tangent prolongation, flat grid] worst error " << err << " (" << checked << " rows), after refinement "
            << err_refined << " (" << checked_refined << " rows)\n";
}

TEST(Simplification, CorpusCoarseTriangulationsKeepValidTrackedPointsThroughRefinement) {
  for (const char* name : {"head.off", "eight.off"}) {
    const fs::path path = fs::path(corpus_dir()) / name;
    if (!fs::exists(path)) GTEST_SKIP() << "no corpus";
    Mesh m;
    IT::read_surface_mesh(path.string(), m);
    Tri t(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    if (!t.is_valid()) t.mollify();
    const bool has_boundary = std::any_of(t.edges().begin(), t.edges().end(),
                                          [&](IT::Edge_index e) { return t.is_boundary(e); });
    EXPECT_EQ(has_boundary, std::string(name) == "head.off") << name;
    const IT::Tangent_reference_points refs = IT::add_tangent_reference_points(t);
    IT::simplify(t, S::Stop_at_vertex_count(t.number_of_vertices() / 10));
    ASSERT_EQ(check_points(t), "") << name;
    const auto st = IT::delaunay_refine(t, IT::refinement_parameters::min_angle(25));
    EXPECT_GT(st.inserted_vertices, 0u) << name;
    EXPECT_EQ(t.check_validity(), "") << name;
    EXPECT_EQ(check_points(t), "") << name;
    EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t)), "") << name;
    EXPECT_EQ(check_prolongation(IT::prolongation_matrix(t, IT::Prolongation_columns::vertex_indices)), "") << name;
    // Tangent prolongation: rows of unit modulus sum, entries of the moduli of P.
    const auto Pc = IT::tangent_prolongation_matrix(t, refs);
    const Eigen::SparseMatrix<double> P = IT::prolongation_matrix(t);
    ASSERT_EQ(Pc.rows(), P.rows());
    ASSERT_EQ(Pc.cols(), P.cols());
    Eigen::SparseMatrix<double> moduli = Pc.cwiseAbs();
    EXPECT_LT((Eigen::SparseMatrix<double>(moduli - P)).norm(), 1e-12) << name;
  }
}

// ---------------------------------------------------------------------------
// Corpus: every surface mesh of CGAL's data set, simplified to 1000 vertices
// and to 10% of its vertices.

namespace {

// The sum of the angle defects, compensated (Neumaier) so that it is exact
// to a few ulps of 2 pi chi even for a million vertices.
double total_defect_compensated(const Tri& t) {
  double s = 0, c = 0;
  const auto add = [&](double x) {
    const double u = s + x;
    c += std::abs(s) >= std::abs(x) ? (s - u) + x : (x - u) + s;
    s = u;
  };
  for (const IT::Vertex_index v : t.vertices()) add(t.angle_defect(v));
  return s + c;
}

std::string check_coarse(const Tri& t, long chi) {
  if (std::string s = t.check_validity(); !s.empty()) return "invalid: " + s;
  if (euler_characteristic(t) != chi) return "Euler characteristic changed";
  const double gb = total_defect_compensated(t) - 2 * std::numbers::pi * double(chi);
  if (!(std::abs(gb) <= 1e-9)) return "total curvature off by " + std::to_string(gb);
  if (const std::size_t n = non_Delaunay_edges(t); n > 0) return std::to_string(n) + " non-Delaunay edges";
  if (std::string s = check_points(t); !s.empty()) return s;
  if (std::string s = check_prolongation(IT::prolongation_matrix(t)); !s.empty()) return "P: " + s;
  return {};
}

} // namespace

TEST(SimplificationCorpusSlow, EveryMeshTo1000VerticesAndTo10PercentIsValidDelaunayAndKeepsCurvature) {
  if (!fs::is_directory(corpus_dir())) GTEST_SKIP() << "no corpus at " << corpus_dir();
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(corpus_dir())) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl"))
      names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  const bool verbose = std::getenv("INTRINSIC_CORPUS_VERBOSE") != nullptr;
  std::size_t runs = 0, passed = 0, unreadable = 0;
  std::vector<std::string> failures;
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& name : names) {
    if (name == "b9.ply") continue;  // a point cloud
    Mesh m;
    try {
      IT::read_surface_mesh((fs::path(corpus_dir()) / name).string(), m);
    } catch (const std::exception&) {
      ++unreadable;  // the corpus test covers reading; nothing to simplify
      continue;
    }
    Tri base(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    if (!base.is_valid()) base.mollify();
    const long chi = euler_characteristic(base);
    const std::size_t n = base.number_of_vertices();
    for (const bool to_1000 : {true, false}) {
      Tri t = base;
      const std::size_t target = to_1000 ? std::size_t(1000) : (std::max<std::size_t>)(1, n / 10);
      ++runs;
      std::string problem;
      IT::Simplification_result res;
      try {
        res = IT::simplify(t, S::Stop_at_vertex_count(target));
        problem = check_coarse(t, chi);
        if (problem.empty() && n > target && t.number_of_vertices() > target &&
            res.skipped_vertices() + t.number_of_vertices() - target == 0)
          problem = "stopped early without skips";
      } catch (const std::exception& e) {
        problem = std::string("threw: ") + e.what();
      }
      if (problem.empty()) ++passed;
      else failures.push_back(name + (to_1000 ? " (1000)" : " (10%)") + ": " + problem);
      if (verbose)
        std::cout << name << (to_1000 ? " 1000" : " 10%") << ": " << n << " -> " << t.number_of_vertices()
                  << " removed " << res.removed_vertices << " skipped " << res.skipped_vertices() << " "
                  << (problem.empty() ? "ok" : problem) << "\n";
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[simplification corpus] " << passed << "/" << runs << " runs passed (" << unreadable
            << " unreadable files skipped) in " << seconds << " s\n";
  for (const std::string& f : failures) ADD_FAILURE() << f;
}
