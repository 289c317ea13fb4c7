// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The signposts (Correspondence/Signposts.h) against the integer coordinates,
// the two backends as independent oracles of each other: after the same
// operations (flips to Delaunay, Delaunay refinement with boundaries, random
// insertions in faces and on edges, random removals of inserted vertices) on
// corpus meshes and generated flat and curved inputs, both triangulations are
// the same bit for bit (the policies never change a decision) and every
// vertex lies at the same 3D point within 1e-9 of the bounding box diagonal.
// Also: on flat inputs every vertex lies at the plane point computed by the
// test from the insertions' own arguments; the stored directions turn around
// every vertex by its rescaled corner angles and sum to 2 pi (pi on the
// boundary); the trace of every intrinsic halfedge ends at its target; a
// line traced on a flat input from a face, an edge or a vertex (also through
// vertices and along edges) ends at the straight-line point; a line walked
// over the intrinsic triangulation from an input point ends at the straight-
// line point on flat inputs (either correspondence) and where the signposts'
// trace over the input ends on curved ones.
// The common subdivision built from the signposts' traces passes every check
// of common_subdivision_checks.h and has the integer coordinates' counts after
// the same operations; on flat inputs it equals CGAL's exact Arrangement_2
// overlay; on CGAL's corpus refined at 25 and 30 degrees it is valid on every
// mesh (small meshes here, the others in the Slow test).

#include "common_subdivision_checks.h"
#include "support/arrangement_overlay.h"
#include "support/corpus_files.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/trace_input_edges.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/trace_over_intrinsic.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/transfer_functions.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Signposts.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace fs = std::filesystem;
using K = CGAL::Epick;
using Point_3 = K::Point_3;
using Vector_3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::Vertex_index;
constexpr double pi = std::numbers::pi;

// The points of the mesh's vertices by vertex index (the triangulation's input vertex order).
std::vector<Point_3> points_of(const Mesh& m) {
  std::vector<Point_3> p;
  for (const auto v : m.vertices()) p.push_back(m.point(v));
  return p;
}

double diagonal_of(const std::vector<Point_3>& p) {
  const auto b = CGAL::bbox_3(p.begin(), p.end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// The 3D point of an input location.
template <class FT>
Point_3 position_3(const IT::Delta_complex& in, const std::vector<Point_3>& pts, const IT::Input_location<FT>& l) {
  const auto d = [](const FT& x) { return CGAL::to_double(x); };
  if (l.is_vertex()) return pts[l.vertex.idx()];
  if (l.is_edge()) {
    const Point_3 &a = pts[in.source(l.halfedge).idx()], &b = pts[in.target(l.halfedge).idx()];
    return a + d(l.t) * (b - a);
  }
  const Halfedge_index h = in.halfedge(l.face);
  const Point_3 &a = pts[in.source(h).idx()], &b = pts[in.target(h).idx()], &c = pts[in.target(in.next(h)).idx()];
  return a + d(l.barycentric[1]) * (b - a) + d(l.barycentric[2]) * (c - a);
}

double distance(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// A grid of n x n rectangles on [0,width] x [0,1], each split by a diagonal
// (alternating), lifted by z = height(x, y); interior vertices moved by up to
// `jitter` rectangles.
template <class Height>
Mesh grid(int n, double jitter, unsigned seed, Height height, double width = 1) {
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Mesh::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = double(i) / n, y = double(j) / n;
      if (i > 0 && i < n && j > 0 && j < n && jitter > 0) {
        x += u(rng) / n;
        y += u(rng) / n;
      }
      x *= width;
      v.push_back(m.add_vertex(Point_3(x, y, height(x, y))));
    }
  const auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}
Mesh flat_grid(int n, double jitter, unsigned seed, double width = 1) {
  return grid(n, jitter, seed, [](double, double) { return 0.0; }, width);
}
Mesh curved_grid(int n, unsigned seed, double width = 1) {
  return grid(n, 0.2, seed, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); }, width);
}

bool read_corpus(const std::string& name, Mesh& m) {
  const fs::path path = fs::path(INTRINSIC_CGAL_MESHES_DIR) / name;
  if (!fs::exists(path)) return false;
  IT::read_surface_mesh(path.string(), m, IT::Read_options{});
  return true;
}

// --- the same operations on any triangulation ----------------------------------------

// Random insertions: in a random face, on a random interior edge, on a random
// boundary edge, in turn; choices the triangulation refuses are skipped.
template <class Tri>
void random_insertions(Tri& tri, unsigned seed, std::size_t count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  for (std::size_t i = 0, done = 0; i < 4 * count && done < count; ++i) {
    try {
      if (i % 3 == 0) {
        std::uniform_int_distribution<std::size_t> pick(0, tri.complex().face_capacity() - 1);
        const Face_index f(IT::size_type(pick(rng)));
        const double b0 = u(rng), b1 = u(rng), b2 = u(rng);
        if (tri.complex().is_removed(f)) continue;
        tri.insert_in_face(f, {b0, b1, b2});
      } else {
        std::uniform_int_distribution<std::size_t> pick(0, tri.complex().edge_capacity() - 1);
        Edge_index e(IT::size_type(pick(rng)));
        const double s = u(rng);
        if (tri.complex().is_removed(e)) continue;
        if (i % 3 == 2) {
          for (std::size_t k = 0; k < tri.complex().edge_capacity(); ++k) {
            const Edge_index g(IT::size_type((e.idx() + k) % tri.complex().edge_capacity()));
            if (!tri.complex().is_removed(g) && tri.is_boundary(g)) { e = g; break; }
          }
        }
        tri.split_edge(tri.halfedge(e), s);
      }
      ++done;
    } catch (const IT::Invalid_argument&) {
    }
  }
}

// Removes up to `count` random inserted vertices (those the triangulation can remove).
template <class Tri>
void random_removals(Tri& tri, unsigned seed, std::size_t count) {
  std::mt19937 rng(seed);
  for (std::size_t i = 0, done = 0; i < 4 * count && done < count; ++i) {
    const IT::size_type nv = tri.complex().vertex_capacity(), n_in = tri.number_of_input_vertices();
    if (nv == n_in) return;
    std::uniform_int_distribution<IT::size_type> pick(n_in, nv - 1);
    const Vertex_index v(pick(rng));
    if (tri.complex().is_removed(v)) continue;
    if (tri.remove_vertex(v)) ++done;
  }
}

// One phase of the common scenario, by number.
template <class Tri>
void run_phase(Tri& tri, int phase, double min_angle, unsigned seed) {
  switch (phase) {
  case 0: tri.flip_to_Delaunay(); break;
  case 1: IT::delaunay_refine(tri, IT::parameters::min_angle(min_angle).max_insertions(400)); break;
  case 2: random_insertions(tri, seed, 30); tri.flip_to_Delaunay(); break;
  case 3: random_removals(tri, seed + 1, 15); tri.flip_to_Delaunay(); break;
  default: break;
  }
}
constexpr int number_of_phases = 4;
const char* const phase_names[] = {"flip_to_Delaunay", "delaunay_refine", "random insertions", "random removals"};

// The integer coordinates measure the new edge of a flip of a nearly
// degenerate diamond on the input (the optional hook length_on_input), which
// changes its rounded length; the signposts have no such measure, so the
// oracle is the integer coordinates with the flip formula alone (the hook
// hidden: a deleted overload fails the core's `requires`).
template <class Traits>
struct Integer_coordinates_by_flip_formula : IT::Integer_coordinates<Traits> {
  template <class... A> void length_on_input(A&&...) const = delete;
};
template <class Traits>
using Integer_triangulation = IT::Intrinsic_triangulation<Traits, Integer_coordinates_by_flip_formula<Traits>>;

// --- the checks ------------------------------------------------------------------------

// The same connectivity and lengths, bit for bit.
template <class A, class B>
std::string same_triangulation(const A& a, const B& b) {
  const IT::Delta_complex &x = a.complex(), &y = b.complex();
  if (x.halfedge_capacity() != y.halfedge_capacity() || x.vertex_capacity() != y.vertex_capacity() ||
      x.face_capacity() != y.face_capacity() || a.number_of_vertices() != b.number_of_vertices() ||
      a.number_of_faces() != b.number_of_faces())
    return "different sizes";
  for (const Halfedge_index h : a.halfedges()) {
    if (y.is_removed(h) || x.next(h) != y.next(h) || x.target(h) != y.target(h))
      return "halfedge " + std::to_string(h.idx()) + " differs";
    if (!(a.length(h) == b.length(h))) return "length of halfedge " + std::to_string(h.idx()) + " differs";
  }
  return {};
}

// The directions around every vertex turn by the rescaled corner angles and,
// once around, by 2 pi (pi on the boundary, from the interior side of the
// incoming border edge to the outgoing border halfedge).
template <class Tri>
std::string check_directions(const Tri& tri, double tolerance) {
  const auto& sp = tri.correspondence();
  for (const Vertex_index v : tri.vertices()) {
    const double s = sp.angle_scale(v);
    double turned = 0;
    for (const Halfedge_index in : tri.halfedges_around_target(v)) {
      if (tri.complex().is_border(in)) continue;
      // In face(in), the corner at v runs from next(in) (out) counterclockwise to opposite(in).
      const Halfedge_index from = tri.next(in), to = tri.opposite(in);
      const double corner = s * tri.corner_angle(in);
      double step = sp.angle(to) - sp.angle(from);
      if (!tri.is_boundary(v)) step = std::remainder(step - corner, 2 * pi) + corner;
      if (std::abs(step - corner) > tolerance)
        return "vertex " + std::to_string(v.idx()) + ": halfedge " + std::to_string(to.idx()) + " turned by " +
               std::to_string(step) + " from the previous one, its rescaled corner angle is " + std::to_string(corner);
      turned += corner;
    }
    const double full = tri.is_boundary(v) ? pi : 2 * pi;
    if (std::abs(turned - full) > 1e3 * tolerance * tri.degree(v))
      return "vertex " + std::to_string(v.idx()) + ": the rescaled angles sum to " + std::to_string(turned);
    if (tri.is_boundary(v)) {
      const Halfedge_index b_out = tri.next(tri.halfedge(v));
      if (std::abs(sp.angle(b_out) - pi) > tolerance || std::abs(sp.angle(tri.opposite(tri.halfedge(v)))) > tolerance)
        return "boundary vertex " + std::to_string(v.idx()) + ": its border directions are not 0 and pi";
    }
  }
  return {};
}

// Every vertex at the same 3D point in both; every intrinsic halfedge traced
// over the input ends at its target.
template <class S, class I>
std::string compare_locations(const S& s, const I& ic, const std::vector<Point_3>& pts, double tolerance,
                              double& worst, double& worst_trace) {
  const IT::Delta_complex& in = s.correspondence().input();
  for (const Vertex_index v : s.vertices()) {
    const Point_3 p = position_3(in, pts, s.correspondence().vertex_location(v));
    const Point_3 q = position_3(ic.correspondence().input(), pts, ic.correspondence().vertex_location(v));
    worst = (std::max)(worst, distance(p, q));
    if (!(distance(p, q) <= tolerance)) {
      std::ostringstream o;
      o << "vertex " << v.idx() << " at " << p << " with signposts, " << q << " with integer coordinates";
      return o.str();
    }
  }
  for (const Halfedge_index h : s.halfedges()) {
    const auto tr = s.correspondence().trace(s, h);
    // The input edges it crosses: as many as the normal coordinate counts, none along an input edge.
    const std::int64_t n = ic.correspondence().normal_coordinate(IT::Delta_complex::edge(h));
    if (std::int64_t(tr.crossings.size()) != (n < 0 ? 0 : n))
      return "the trace of halfedge " + std::to_string(h.idx()) + " crosses " + std::to_string(tr.crossings.size()) +
             " input edges, its normal coordinate is " + std::to_string(n);
    if ((n < 0) != s.correspondence().shared_input_halfedge(s, h).is_valid())
      return "halfedge " + std::to_string(h.idx()) + ": shared with the integer coordinates, not with the signposts "
             "or the other way round";
    const Point_3 end = position_3(in, pts, tr.end);
    const Point_3 target = position_3(in, pts, s.correspondence().vertex_location(s.target(h)));
    worst_trace = (std::max)(worst_trace, distance(end, target));
    if (!(distance(end, target) <= tolerance) || tr.status != IT::Trace_status::reached) {
      std::ostringstream o;
      o << "the trace of halfedge " << h.idx() << " ends at " << end << " (status " << int(tr.status)
        << "), its target is at " << target;
      return o.str();
    }
  }
  return {};
}

// The signposts' common subdivision passes every check, and has the integer coordinates' counts.
template <class S, class I>
std::string compare_common_subdivisions(const S& s, const I& ic, const Mesh& mesh) {
  const intrinsic_test::Subdivision_report r = intrinsic_test::check_common_subdivision(s, mesh);
  if (!r.problems.empty()) return "the signposts' common subdivision:" + r.problems;
  const IT::Common_subdivision_counts c = IT::make_common_subdivision(ic).counts();
  if (!(r.counts == c)) {
    std::ostringstream o;
    o << "common subdivision V/E/F " << r.counts.vertices << "/" << r.counts.edges << "/" << r.counts.faces
      << " with signposts, " << c.vertices << "/" << c.edges << "/" << c.faces << " with integer coordinates";
    return o.str();
  }
  return {};
}

template <class Traits>
void cross_check(const Mesh& mesh, double min_angle, unsigned seed) {
  IT::Signpost_triangulation<Traits> s(mesh);
  Integer_triangulation<Traits> ic(mesh);
  const std::vector<Point_3> pts = points_of(mesh);
  const double diag = diagonal_of(pts);
  double worst = 0, worst_trace = 0;
  ASSERT_EQ(check_directions(s, 1e-9), "");
  for (int phase = 0; phase < number_of_phases; ++phase) {
    SCOPED_TRACE(phase_names[phase]);
    run_phase(s, phase, min_angle, seed);
    run_phase(ic, phase, min_angle, seed);
    ASSERT_EQ(same_triangulation(s, ic), "");
    ASSERT_EQ(s.check_validity(), "");
    ASSERT_EQ(check_directions(s, 1e-9), "");
    ASSERT_EQ(compare_locations(s, ic, pts, 1e-9 * diag, worst, worst_trace), "");
    ASSERT_EQ(compare_common_subdivisions(s, ic, mesh), "");
  }
  EXPECT_GT(s.number_of_vertices(), s.number_of_input_vertices());  // the scenario inserted vertices
}

TEST(Signposts, SameTriangulationAndLocationsAsIntegerCoordinatesOnGeneratedInputs) {
  {
    SCOPED_TRACE("flat grid");
    cross_check<IT::Filtered_intrinsic_traits>(flat_grid(6, 0.25, 3, 4.0), 25, 11);
  }
  {
    SCOPED_TRACE("curved grid");
    cross_check<IT::Filtered_intrinsic_traits>(curved_grid(6, 5, 3.0), 28, 12);
  }
  {
    SCOPED_TRACE("curved grid, double kernel");
    cross_check<IT::Double_intrinsic_traits>(curved_grid(5, 7, 5.0), 30, 13);
  }
}

void cross_check_corpus(const std::vector<std::string>& names) {
  std::size_t found = 0;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    Mesh mesh;
    if (!read_corpus(name, mesh)) continue;
    ++found;
    for (const double angle : {25.0, 30.0}) {
      SCOPED_TRACE(angle);
      cross_check<IT::Filtered_intrinsic_traits>(mesh, angle, 21);
    }
  }
  if (found == 0) GTEST_SKIP() << "CGAL data meshes not found";
}

// anchor.off has a line that rounding passes beside its target vertex, across
// an edge of that vertex.
TEST(Signposts, SameTriangulationAndLocationsAsIntegerCoordinatesOnCorpusMeshes) {
  cross_check_corpus({"sphere.off", "hole.off", "fold.off", "joint.off", "cube.off", "anchor.off"});
}

TEST(SignpostsSlow, SameTriangulationAndLocationsAsIntegerCoordinatesOnMoreCorpusMeshes) {
  cross_check_corpus({"mushroom.off", "elephant-with-holes.off", "cylinder.off", "fandisk.off", "knot1.off",
                      "eight.off", "handle.off", "P.off", "cheese.off", "cow.off", "hand.off", "cube-meshed.off",
                      "corner_with_hole.off", "holes.off", "bear.off", "beam.off", "blade.off", "cactus.off",
                      "couplingdown.off", "cross.off", "dragknob.off", "femur.off", "horizons.off"});
}

// Every kernel: the same scenario (flips, refinement with boundaries, random
// insertions and removals) with each traits class, on a flat and a curved grid.
// With exact lengths only the flat grid: on the curved grid the scenario makes
// ties between nests of square roots whose elimination
// (exact_real_elimination.h) multiplies rationals of thousands of limbs,
// minutes per tie, with or without the integer coordinates' length_on_input.
template <class Traits>
class SignpostsEveryKernel : public ::testing::Test {};
using All_traits =
    ::testing::Types<IT::Filtered_intrinsic_traits, IT::Double_intrinsic_traits, IT::Exact_intrinsic_traits<>>;
TYPED_TEST_SUITE(SignpostsEveryKernel, All_traits);

TYPED_TEST(SignpostsEveryKernel, FollowTheSameOperationsAsIntegerCoordinates) {
  {
    SCOPED_TRACE("flat grid");
    cross_check<TypeParam>(flat_grid(3, 0.2, 1), 25, 14);
  }
  if constexpr (!TypeParam::has_exact_constructions) {
    SCOPED_TRACE("curved grid");
    cross_check<TypeParam>(curved_grid(3, 2), 25, 15);
  }
}

// --- flat inputs: the plane points, computed from the operations' own arguments ------------

TEST(Signposts, OnFlatInputsEveryVertexLiesAtItsPlanePoint) {
  for (const double jitter : {0.0, 0.3}) {
    SCOPED_TRACE(jitter);
    const Mesh mesh = flat_grid(5, jitter, 9);
    IT::Signpost_triangulation<> s(mesh);
    std::vector<Point_3> plane = points_of(mesh);  // per intrinsic vertex
    const std::vector<Point_3> input_points = plane;
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.1, 0.9);
    std::size_t inserted = 0;
    for (int i = 0; i < 300; ++i) {
      try {
        if (i % 2 == 0) {
          std::uniform_int_distribution<std::size_t> pick(0, s.complex().face_capacity() - 1);
          const Face_index f(IT::size_type(pick(rng)));
          const std::array<double, 3> b{u(rng), u(rng), u(rng)};
          if (s.complex().is_removed(f)) continue;
          const Halfedge_index h = s.halfedge(f);
          const Point_3 &a = plane[s.source(h).idx()], &c1 = plane[s.target(h).idx()],
                        &c2 = plane[s.target(s.next(h)).idx()];
          const double sum = b[0] + b[1] + b[2];
          const Point_3 p = a + (b[1] / sum) * (c1 - a) + (b[2] / sum) * (c2 - a);
          const Vertex_index v = s.insert_in_face(f, b);
          plane.resize(v.idx() + 1);
          plane[v.idx()] = p;
        } else {
          std::uniform_int_distribution<std::size_t> pick(0, s.complex().edge_capacity() - 1);
          const Edge_index e(IT::size_type(pick(rng)));
          const double t = u(rng);
          if (s.complex().is_removed(e)) continue;
          const Halfedge_index h = s.halfedge(e);
          const Point_3 p = plane[s.source(h).idx()] + t * (plane[s.target(h).idx()] - plane[s.source(h).idx()]);
          const Vertex_index v = s.split_edge(h, t);
          plane.resize(v.idx() + 1);
          plane[v.idx()] = p;
        }
        ++inserted;
        if (i % 10 == 9) s.flip_to_Delaunay();
      } catch (const IT::Invalid_argument&) {
      }
    }
    ASSERT_GT(inserted, 100u);
    for (const Vertex_index v : s.vertices()) {
      const Point_3 p = position_3(s.correspondence().input(), input_points, s.correspondence().vertex_location(v));
      ASSERT_LE(distance(p, plane[v.idx()]), 1e-9) << "vertex " << v.idx();
      ASSERT_NEAR(p.z(), 0.0, 1e-15);
    }
    ASSERT_EQ(check_directions(s, 1e-9), "");
  }
}

// The split of an edge that runs along an input edge puts the vertex on that
// edge (no trace), with directions 0 and pi along it: the case where a trace
// of the edge would run along input edges and through their vertices.
TEST(Signposts, SplitsAlongInputEdgesStayOnThem) {
  const Mesh mesh = curved_grid(4, 2);
  IT::Signpost_triangulation<> s(mesh);
  const auto& sp = s.correspondence();
  std::vector<Edge_index> original;
  for (const Edge_index e : s.edges()) original.push_back(e);
  std::size_t on_edge = 0;
  for (const Edge_index e : original) {
    const Halfedge_index h = s.halfedge(e);
    ASSERT_EQ(sp.shared_input_halfedge(s, h), h);  // nothing flipped yet: every edge is its input edge
    const Vertex_index v = s.split_edge(h, 0.375);
    const auto& l = sp.vertex_location(v);
    ASSERT_TRUE(l.is_edge());
    ASSERT_EQ(IT::Delta_complex::edge(l.halfedge), e);
    const double t = l.halfedge == h ? l.t : 1 - l.t;
    ASSERT_DOUBLE_EQ(t, 0.375);
    ++on_edge;
  }
  EXPECT_EQ(on_edge, original.size());
  // The halves of each split edge run along its input edge too: split them again.
  std::vector<Halfedge_index> halves;
  for (const Halfedge_index h : s.halfedges())
    if (sp.shared_input_halfedge(s, h).is_valid() && !s.is_input_vertex(s.source(h)) && (h.idx() % 2 == 0))
      halves.push_back(h);
  ASSERT_FALSE(halves.empty());
  for (const Halfedge_index h : halves) {
    const Halfedge_index g = sp.shared_input_halfedge(s, h);
    const Vertex_index v = s.split_edge(h, 0.5);
    const auto& l = sp.vertex_location(v);
    ASSERT_TRUE(l.is_edge());
    ASSERT_EQ(IT::Delta_complex::edge(l.halfedge), IT::Delta_complex::edge(g));
  }
  const std::vector<Point_3> pts = points_of(mesh);
  Integer_triangulation<IT::Filtered_intrinsic_traits> ic(mesh);
  for (const Edge_index e : original) ic.split_edge(ic.halfedge(e), 0.375);
  for (const Halfedge_index h : halves) ic.split_edge(h, 0.5);
  ASSERT_EQ(same_triangulation(s, ic), "");
  double worst = 0, worst_trace = 0;
  ASSERT_EQ(compare_locations(s, ic, pts, 1e-12, worst, worst_trace), "");
  ASSERT_EQ(check_directions(s, 1e-9), "");
}

// --- tracing on a flat input ------------------------------------------------------------

// The 3D direction of angle `phi` at a start location of a flat input in the
// plane z = 0 (counterclockwise seen from +z), from the definition of the
// angle coordinates.
template <class S>
Vector_3 direction_3(const S& sp, const std::vector<Point_3>& pts, const IT::Input_location<double>& l, double phi) {
  const IT::Delta_complex& in = sp.input();
  Halfedge_index ref;
  double a = phi;
  if (l.is_vertex()) {
    ref = IT::Delta_complex::opposite(in.halfedge(l.vertex));
    a = phi * sp.input_angle_sum(l.vertex) / (in.is_border(l.vertex) ? pi : 2 * pi);
  } else if (l.is_edge()) {
    ref = l.halfedge;
  } else {
    ref = in.halfedge(l.face);
  }
  const Vector_3 r = pts[in.target(ref).idx()] - pts[in.source(ref).idx()];
  const double n = std::sqrt(r.squared_length());
  const double x = r.x() / n, y = r.y() / n;
  return Vector_3(x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a), 0);
}

TEST(Signposts, TracesOnAFlatInputEndAtTheStraightLinePoint) {
  for (const double jitter : {0.0, 0.3}) {
    SCOPED_TRACE(jitter);
    const Mesh mesh = flat_grid(6, jitter, 5);
    const std::vector<Point_3> pts = points_of(mesh);
    IT::Signpost_triangulation<> s(mesh);
    const auto& sp = s.correspondence();
    const IT::Delta_complex& in = sp.input();
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0.05, 0.95), angle(0, 2 * pi), len(0.01, 1.2);
    std::size_t reached = 0, blocked = 0, through = 0;
    for (int i = 0; i < 600; ++i) {
      IT::Input_location<double> start;
      double phi = angle(rng);
      const int kind = i % 4;
      if (kind == 0) {
        std::uniform_int_distribution<IT::size_type> pick(0, in.face_capacity() - 1);
        double b0 = u(rng), b1 = u(rng), b2 = u(rng);
        const double sum = b0 + b1 + b2;
        start = IT::Input_location<double>::in_face(Face_index(pick(rng)), {b0 / sum, b1 / sum, b2 / sum});
      } else if (kind == 1) {
        std::uniform_int_distribution<IT::size_type> pick(0, in.halfedge_capacity() - 1);
        Halfedge_index g(pick(rng));
        if (in.is_border(g)) g = IT::Delta_complex::opposite(g);
        start = IT::Input_location<double>::on_edge(g, u(rng));
        if (in.is_border(IT::Delta_complex::opposite(g))) phi = phi / 2;  // into the surface
      } else {
        std::uniform_int_distribution<IT::size_type> pick(0, in.vertex_capacity() - 1);
        const Vertex_index w(pick(rng));
        start = IT::Input_location<double>::at_vertex(w);
        if (in.is_border(w)) phi = phi / 2;
        if (kind == 3) {  // along an input edge, or (on the regular grid) through vertices on a diagonal
          std::uniform_int_distribution<std::size_t> k(0, in.degree(w) - 1);
          IT::size_type n = 0;
          for (const Halfedge_index h : in.halfedges_around_target(w))
            if (n++ == k(rng)) phi = sp.input_angle(IT::Delta_complex::opposite(h));
        }
      }
      const double D = len(rng);
      const auto tr = sp.trace_on_input(start, phi, D);
      const Point_3 p0 = position_3(in, pts, start);
      const Vector_3 d = direction_3(sp, pts, start, phi);
      const Point_3 expected = p0 + D * d;
      const Point_3 end = position_3(in, pts, tr.end);
      through += tr.vertices_passed;
      const double margin = 1e-9;
      const bool inside = expected.x() > margin && expected.x() < 1 - margin && expected.y() > margin &&
                          expected.y() < 1 - margin;
      if (inside) {
        ASSERT_EQ(tr.status, IT::Trace_status::reached) << "trace " << i;
        ASSERT_LE(distance(end, expected), 1e-12) << "trace " << i << " kind " << kind;
        ASSERT_NEAR(tr.distance, D, 1e-12);
        // The direction back is the opposite of the direction of travel.
        if (!tr.end.is_vertex()) {
          const Vector_3 back = direction_3(sp, pts, tr.end, tr.direction_back);
          ASSERT_LE(std::sqrt((back + d).squared_length()), 1e-9) << "trace " << i;
        }
        ++reached;
      } else if (tr.status == IT::Trace_status::blocked) {
        // Stopped on the boundary, on the straight line, before the distance.
        const bool on_boundary = end.x() < 1e-12 || end.x() > 1 - 1e-12 || end.y() < 1e-12 || end.y() > 1 - 1e-12;
        ASSERT_TRUE(on_boundary) << "trace " << i << " ended at " << end;
        ASSERT_LE(distance(end, p0 + tr.distance * d), 1e-12) << "trace " << i;
        ++blocked;
      }
    }
    EXPECT_GT(reached, 200u);
    EXPECT_GT(blocked, 50u);
    if (jitter == 0.0) {
      EXPECT_GT(through, 0u);  // diagonals of the regular grid run through vertices
    }
  }
}

// --- lines from input points walked over the intrinsic triangulation --------------------

// A random point of a random input face, away from its sides.
IT::Input_location<double> random_face_point(const IT::Delta_complex& in, std::mt19937& rng) {
  std::uniform_int_distribution<IT::size_type> pick(0, in.face_capacity() - 1);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  const double b0 = u(rng), b1 = u(rng), b2 = u(rng), sum = b0 + b1 + b2;
  return IT::Input_location<double>::in_face(Face_index(pick(rng)), {b0 / sum, b1 / sum, b2 / sum});
}

// On a flat input the line walked over the intrinsic triangulation (refined,
// with inserted vertices, so that its faces are not the input's) ends at the
// straight-line point, with either correspondence's common subdivision.
template <class Tri>
void expect_straight_walks_over_intrinsic(const Mesh& mesh, unsigned seed) {
  Tri tri(mesh);
  tri.flip_to_Delaunay();
  IT::delaunay_refine(tri, IT::parameters::min_angle(30));
  random_insertions(tri, seed, 20);
  tri.flip_to_Delaunay();
  ASSERT_GT(tri.number_of_vertices(), tri.number_of_input_vertices());
  const auto sub = IT::make_common_subdivision(tri);
  const IT::Delta_complex& in = sub.input();
  const std::vector<Point_3> pts = points_of(mesh);
  IT::Signpost_triangulation<> plane(mesh);  // the angle coordinates of the input's faces, for direction_3
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * pi), len(0.01, 1.2);
  std::size_t reached = 0, blocked = 0, crossed = 0;
  for (int i = 0; i < 400; ++i) {
    const IT::Input_location<double> start = random_face_point(in, rng);
    const double phi = angle(rng), D = len(rng);
    const auto r = IT::trace_over_intrinsic(sub, tri, start.face, start.barycentric, phi, D);
    const Point_3 p0 = position_3(in, pts, start);
    const Vector_3 d = direction_3(plane.correspondence(), pts, start, phi);
    const Point_3 expected = p0 + D * d, end = position_3(in, pts, r.end);
    ASSERT_LE(distance(position_3(in, pts, to_input(sub, r.start.face, r.start.barycentric)), p0), 1e-12);
    const double margin = 1e-9;
    const bool inside =
        expected.x() > margin && expected.x() < 1 - margin && expected.y() > margin && expected.y() < 1 - margin;
    if (inside) {
      ASSERT_EQ(r.walk.status, IT::Trace_status::reached) << "walk " << i;
      ASSERT_LE(distance(end, expected), 1e-12) << "walk " << i;
      ++reached;
    } else {
      ASSERT_EQ(r.walk.status, IT::Trace_status::blocked) << "walk " << i;
      ASSERT_LE(distance(end, p0 + r.walk.distance * d), 1e-12) << "walk " << i;
      const bool on_boundary = end.x() < 1e-12 || end.x() > 1 - 1e-12 || end.y() < 1e-12 || end.y() > 1 - 1e-12;
      ASSERT_TRUE(on_boundary) << "walk " << i << " ended at " << end;
      ++blocked;
    }
    crossed += r.walk.edges_crossed;
  }
  EXPECT_GT(reached, 100u);
  EXPECT_GT(blocked, 50u);
  EXPECT_GT(crossed, 400u);
}

TEST(Signposts, LinesWalkedOverTheIntrinsicTriangulationOfAFlatInputEndAtTheStraightLinePoint) {
  const Mesh mesh = flat_grid(6, 0.3, 5);
  {
    SCOPED_TRACE("signposts");
    expect_straight_walks_over_intrinsic<IT::Signpost_triangulation<>>(mesh, 31);
  }
  {
    SCOPED_TRACE("integer coordinates");
    expect_straight_walks_over_intrinsic<IT::Integer_coordinates_triangulation<>>(mesh, 31);
  }
}

// On a curved input the same geodesic is found independently: walked over the
// refined intrinsic Delaunay triangulation (located through the signposts' and
// through the integer coordinates' common subdivision) and traced over the
// input by the signposts; the ends agree unless the input trace ran through an
// input vertex (a cone point, past which each way continues differently).
TEST(Signposts, LinesWalkedOverTheIntrinsicTriangulationEndWhereTheirTracesOverTheInputEnd) {
  for (const char* name : {"curved grid", "elephant.off", "sphere.off"}) {
    SCOPED_TRACE(name);
    Mesh mesh;
    if (std::string(name) == "curved grid") mesh = curved_grid(8, 3, 2.0);
    else if (!read_corpus(name, mesh)) continue;
    IT::Signpost_triangulation<> s(mesh);
    Integer_triangulation<IT::Filtered_intrinsic_traits> ic(mesh);
    for (int phase = 0; phase < 3; ++phase) {  // flips, refinement, random insertions
      run_phase(s, phase, 25, 7);
      run_phase(ic, phase, 25, 7);
    }
    ASSERT_EQ(same_triangulation(s, ic), "");
    ASSERT_GT(s.number_of_vertices(), s.number_of_input_vertices());
    const auto sub = IT::make_common_subdivision(s);
    const auto ic_sub = IT::make_common_subdivision(ic);
    const auto& sp = s.correspondence();
    const IT::Delta_complex& in = sp.input();
    const std::vector<Point_3> pts = points_of(mesh);
    const double diag = diagonal_of(pts);
    double mean_edge = 0;
    for (const Edge_index e : in.edges()) mean_edge += sp.input_length(e);
    mean_edge /= double(in.number_of_edges());
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> angle(0, 2 * pi), len(0.5 * mean_edge, 8 * mean_edge);
    std::size_t compared = 0;
    double worst = 0;
    for (int i = 0; i < 300; ++i) {
      const IT::Input_location<double> start = random_face_point(in, rng);
      const double phi = angle(rng), D = len(rng);
      const auto on_input = sp.trace_on_input(start, phi, D);
      if (on_input.vertices_passed > 0 || on_input.status != IT::Trace_status::reached) continue;
      const Point_3 expected = position_3(in, pts, on_input.end);
      for (const auto& r : {IT::trace_over_intrinsic(sub, s, start.face, start.barycentric, phi, D),
                            IT::trace_over_intrinsic(ic_sub, ic, start.face, start.barycentric, phi, D)}) {
        ASSERT_EQ(r.walk.status, IT::Trace_status::reached) << "walk " << i;
        worst = (std::max)(worst, distance(position_3(in, pts, r.end), expected));
        ASSERT_LE(worst, 1e-9 * diag) << "walk " << i;
      }
      ++compared;
    }
    EXPECT_GT(compared, 75u);  // the grid's boundary stops many lines
    std::cout << "[          ] " << name << ": " << compared << " lines, ends within " << worst / diag
              << " of the diagonal\n";
  }
}

TEST(Signposts, LinesOverTheIntrinsicTriangulationRefuseBadStarts) {
  IT::Signpost_triangulation<> s(flat_grid(3, 0.0, 1));
  const auto sub = IT::make_common_subdivision(s);
  EXPECT_THROW(IT::trace_over_intrinsic(sub, s, Face_index(1000), {1.0, 1.0, 1.0}, 0.0, 1.0), IT::Invalid_argument);
  EXPECT_THROW(IT::trace_over_intrinsic(sub, s, Face_index(0), {0.0, 0.0, 0.0}, 0.0, 1.0), IT::Invalid_argument);
  EXPECT_THROW(IT::trace_over_intrinsic(sub, s, Face_index(0), {1.0, 1.0, 1.0}, std::nan(""), 1.0),
               IT::Invalid_argument);
  EXPECT_THROW(IT::to_input(sub, Face_index(1000), {1.0, 1.0, 1.0}), IT::Invalid_argument);
  EXPECT_THROW(IT::to_input(sub, Face_index(), {1.0, 1.0, 1.0}), IT::Invalid_argument);
}

TEST(Signposts, InputVerticesCannotBeRemovedAndBadStartsAreRefused) {
  IT::Signpost_triangulation<> s(flat_grid(3, 0.0, 1));
  EXPECT_THROW(s.remove_vertex(Vertex_index(5)), IT::Invalid_argument);
  const auto& sp = s.correspondence();
  EXPECT_THROW(sp.trace_on_input(IT::Input_location<double>::at_vertex(Vertex_index(99)), 0.0, 1.0),
               IT::Invalid_argument);
  EXPECT_THROW(sp.trace_on_input(IT::Input_location<double>::in_face(Face_index(0), {0.2, 0.3, 0.5}), NAN, 1.0),
               IT::Invalid_argument);
  EXPECT_THROW(sp.trace_on_input(IT::Input_location<double>::on_edge(Halfedge_index(1000), 0.5), 0.0, 1.0),
               IT::Invalid_argument);
}

// Removing a vertex that split a boundary edge joins the two halves again:
// every halfedge then has its input direction again.
TEST(Signposts, RemovingABoundarySplitVertexRestoresTheInputDirections) {
  const Mesh mesh = curved_grid(3, 4);
  IT::Signpost_triangulation<> s(mesh);
  const auto& sp = s.correspondence();
  Edge_index boundary;
  for (const Edge_index e : s.edges())
    if (s.is_boundary(e)) { boundary = e; break; }
  const Vertex_index v = s.split_edge(s.halfedge(boundary), 0.3);
  ASSERT_TRUE(sp.vertex_location(v).is_edge());
  ASSERT_EQ(s.degree(v), 3u);
  ASSERT_TRUE(s.remove_vertex(v));
  // The joined edge has a new index: each halfedge runs along the input halfedge between its ends.
  for (const Halfedge_index h : s.halfedges()) {
    const Halfedge_index g = sp.shared_input_halfedge(s, h);
    ASSERT_TRUE(g.is_valid()) << "halfedge " << h.idx();
    ASSERT_EQ(sp.input().source(g), s.source(h));
    ASSERT_EQ(sp.input().target(g), s.target(h));
    ASSERT_EQ(sp.angle(h), sp.input_angle(g));
  }
  ASSERT_EQ(check_directions(s, 1e-12), "");
}

// --- the common subdivision from the traces ------------------------------------------------

// On flat inputs the intrinsic edges are straight segments of the plane: the
// subdivision is the exact overlay of both edge sets, after every phase. The
// regular grid (no jitter) puts many inserted vertices and intrinsic edges on
// the lines of its edges and diagonals, the cases a trace decides by rounding.
TEST(SignpostsCommonSubdivision, FlatSubdivisionEqualsTheExactArrangementOverlay) {
  for (const double jitter : {0.0, 0.3}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("jitter " + std::to_string(jitter) + ", seed " + std::to_string(seed));
      const Mesh mesh = flat_grid(5 + int(seed), jitter, seed, 2.0 + seed);
      IT::Signpost_triangulation<> s(mesh);
      for (int phase = 0; phase < number_of_phases; ++phase) {
        SCOPED_TRACE(phase_names[phase]);
        run_phase(s, phase, 24.0 + 2 * seed, seed);
        const intrinsic_test::Subdivision_report r = intrinsic_test::check_common_subdivision(s, mesh);
        ASSERT_EQ(r.problems, "");
        const intrinsic_test::Overlay_counts o = intrinsic_test::arrangement_overlay(s, mesh);
        EXPECT_EQ(r.counts.vertices, o.vertices);
        EXPECT_EQ(r.counts.edges, o.edges);
        EXPECT_EQ(r.counts.faces, o.bounded_faces);
      }
      EXPECT_GT(s.number_of_vertices(), s.number_of_input_vertices());
    }
  }
}

// Everything downstream takes the signposts' subdivision: the written mesh,
// the traces of the input edges over the intrinsic triangulation, and the
// transfer of a linear function of a flat input (exact on both sides).
TEST(SignpostsCommonSubdivision, DownstreamFunctionsTakeTheSignpostsSubdivision) {
  const Mesh mesh = flat_grid(6, 0.25, 5, 3.0);
  IT::Signpost_triangulation<> s(mesh);
  IT::delaunay_refine(s, IT::parameters::min_angle(28));
  ASSERT_GT(s.number_of_vertices(), s.number_of_input_vertices());
  const auto sub = IT::make_common_subdivision(s);
  const auto traces = IT::trace_input_halfedges(s, sub);
  std::size_t crossings = 0;
  for (const auto& t : traces)
    for (const auto& q : t.points) crossings += q.kind == IT::Input_trace_point<double>::Kind::crossing;
  EXPECT_EQ(crossings, 2 * (sub.number_of_vertices() - sub.number_of_intrinsic_vertices()));
  EXPECT_GT(crossings, 0u);
  const std::vector<Point_3> pts = points_of(mesh);
  Eigen::VectorXd u(s.complex().vertex_capacity());
  for (const Vertex_index v : s.vertices())
    u[Eigen::Index(v.idx())] = 2 * position_3(s.correspondence().input(), pts, s.correspondence().vertex_location(v)).x() + 1;
  const IT::Function_transfer<IT::Signpost_triangulation<>> transfer(s, sub);
  const Eigen::VectorXd on_input = transfer.interpolate_to_input(u);
  for (const auto w : vertices(mesh)) EXPECT_NEAR(on_input[Eigen::Index(w.idx())], 2 * mesh.point(w).x() + 1, 1e-9);
}

// An edge whose traces from both ends miss its target is a typed error,
// never a subdivision: scale_vertex() lengthens the edges of a vertex, which
// the signposts do not follow.
TEST(SignpostsCommonSubdivision, TracesThatMissTheirTargetsThrow) {
  IT::Signpost_triangulation<> s(flat_grid(5, 0.2, 3));
  const Vertex_index v = s.insert_in_face(Face_index(7), {0.3, 0.3, 0.4});
  s.flip_to_Delaunay();
  EXPECT_NO_THROW(IT::make_common_subdivision(s));
  ASSERT_TRUE(s.scale_vertex(v, 1.3));
  EXPECT_THROW(IT::make_common_subdivision(s), IT::Invalid_argument);
}

// The order of the crossings along an input edge is the arcs' (exact); two
// crossings that independent traces put a rounding out of it get their sorted
// parameters, a larger disorder throws. One input halfedge from intrinsic
// vertex 0 to intrinsic vertex 1, crossed twice; the second crossing named
// by the same halfedge or by its opposite.
TEST(SignpostsCommonSubdivision, CrossingsARoundingOutOfOrderAlongAnInputEdgeAreSortedLargerDisordersThrow) {
  const Halfedge_index a(0);
  const auto param = [](std::size_t w, Halfedge_index, bool) { return std::optional<double>(w == 0 ? 0.0 : 1.0); };
  const auto to_double = [](double x) { return x; };
  const double tol = IT::internal::crossing_order_tolerance;
  for (const bool opposite : {false, true}) {
    SCOPED_TRACE(opposite ? "second crossing on the opposite halfedge" : "both on one halfedge");
    const std::vector<Halfedge_index> input{a, opposite ? IT::Delta_complex::opposite(a) : a};
    // Along a: vertex 0, crossing 0 (id 2), crossing 1 (id 3), vertex 1.
    const std::vector<std::size_t> next{3, opposite ? std::size_t(2) : std::size_t(1)},
        prev{0, opposite ? std::size_t(1) : std::size_t(2)};
    const auto along_a = [&](const std::vector<double>& t, int k) { return k == 1 && opposite ? 1 - t[1] : t[k]; };
    const auto stored = [&](double x, int k) { return k == 1 && opposite ? 1 - x : x; };
    std::vector<double> t{stored(0.5 + tol / 2, 0), stored(0.5, 1)};
    IT::internal::order_crossings_along_input_edges(2, input, t, next, prev, param, to_double, tol);
    EXPECT_LT(along_a(t, 0), along_a(t, 1));
    EXPECT_NEAR(along_a(t, 0), 0.5, 1e-15);
    t = {stored(0.25, 0), stored(0.75, 1)};  // in order: unchanged
    IT::internal::order_crossings_along_input_edges(2, input, t, next, prev, param, to_double, tol);
    EXPECT_EQ(along_a(t, 0), 0.25);
    EXPECT_EQ(along_a(t, 1), 0.75);
    t = {stored(0.7, 0), stored(0.3, 1)};
    EXPECT_THROW(IT::internal::order_crossings_along_input_edges(2, input, t, next, prev, param, to_double, tol),
                 IT::Invalid_argument);
  }
}

// CGAL's corpus refined at 25 and 30 degrees: the subdivision from the traces
// passes every check on every mesh (the target; geometry-central's
// fails on 22-24 of its 130). Files below `small_file_bytes` here (67 of the
// 142 surfaces), the others in the Slow test.
constexpr std::uintmax_t small_file_bytes = 16 * 1024;

void signposts_corpus(bool small) {
  const std::vector<std::string> names = intrinsic_test::corpus_files(INTRINSIC_CGAL_MESHES_DIR);
  if (names.empty()) GTEST_SKIP() << "CGAL data meshes not found";
  std::size_t tried = 0, valid = 0;
  std::vector<std::string> failures;
  for (const std::string& name : names) {
    if ((fs::file_size(fs::path(INTRINSIC_CGAL_MESHES_DIR) / name) < small_file_bytes) != small) continue;
    Mesh mesh;
    try {
      IT::read_surface_mesh((fs::path(INTRINSIC_CGAL_MESHES_DIR) / name).string(), mesh, IT::Read_options{});
    } catch (const std::exception&) {
      continue;  // the integer coordinates' corpus test counts the files that read
    }
    for (const double angle : {25.0, 30.0}) {
      ++tried;
      std::string problems;
      try {
        IT::Signpost_triangulation<> s(mesh, CGAL::parameters::default_values(),
                                       IT::Geometry_check::allow_degenerate_faces);
        bool degenerate = false;
        for (const Face_index f : s.faces()) {
          const auto l = s.side_lengths(f);
          if (!(l[0] < l[1] + l[2] && l[1] < l[2] + l[0] && l[2] < l[0] + l[1])) degenerate = true;
        }
        if (degenerate) s.mollify();  // lengths and areas then differ from the 3D ones
        s.flip_to_Delaunay();
        IT::delaunay_refine(s, IT::parameters::min_angle(angle));
        problems = intrinsic_test::check_common_subdivision(s, mesh, degenerate ? 1e300 : 1e-8).problems;
      } catch (const std::exception& e) {
        problems = std::string(" threw: ") + e.what();
      }
      if (problems.empty()) ++valid;
      else failures.push_back(name + " at " + std::to_string(int(angle)) + " degrees:" + problems);
    }
  }
  std::cout << "[signposts corpus" << (small ? "" : ", large meshes") << "] the common subdivision is valid in "
            << valid << " of " << tried << " refinements" << std::endl;
  std::string all;
  for (const auto& f : failures) all += "\n  " + f;
  EXPECT_TRUE(failures.empty()) << failures.size() << " refinements failed:" << all;
}

TEST(SignpostsCommonSubdivision, ValidOnSmallCorpusMeshesRefinedAt25And30Degrees) { signposts_corpus(true); }

TEST(SignpostsCommonSubdivisionSlow, ValidOnLargeCorpusMeshesRefinedAt25And30Degrees) { signposts_corpus(false); }

} // namespace
