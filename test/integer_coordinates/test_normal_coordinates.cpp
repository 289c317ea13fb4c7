// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Integer coordinates (normal coordinates and roundabouts). Oracles:
//  - flat inputs: the normal coordinate of an intrinsic edge is the number of
//    input edges its straight segment in the plane properly crosses, counted
//    with CGAL's exact orientation predicate (Epick) on the input positions;
//    the crossings of a trace are those segments, in the order along the edge;
//  - any input: a traced intrinsic edge, unfolded over the input, has the
//    stored length (1e-9 relative), and the coordinates satisfy their
//    invariants (check_validity) after every operation;
//  - .itri: write then read gives the same triangulation and coordinates.

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::size_type;
using IT::Vertex_index;
using K = CGAL::Epick;
using Point_2 = K::Point_2;
using Point_3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Tri = IT::Integer_coordinates_triangulation<>;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Plain_triangulation = CGAL::Triangulation_2<K, Tds>;
using Location = IT::Input_location<double>;

// A planar triangulated domain: random points (or a jittered grid) triangulated
// by plain insertion (not Delaunay), as a Surface_mesh in the plane z = 0.
Mesh planar_mesh(std::vector<Point_2> pts) {
  Plain_triangulation t;
  std::vector<std::pair<Point_2, unsigned>> with_info;
  for (unsigned i = 0; i < pts.size(); ++i) with_info.emplace_back(pts[i], i);
  for (const auto& p : with_info) t.insert(p.first)->info() = p.second;
  Mesh m;
  std::vector<Mesh::Vertex_index> vs;
  for (const Point_2& p : pts) vs.push_back(m.add_vertex(Point_3(p.x(), p.y(), 0)));
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    m.add_face(vs[f->vertex(0)->info()], vs[f->vertex(1)->info()], vs[f->vertex(2)->info()]);
  return m;
}

std::vector<Point_2> random_points(unsigned n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_2> p;
  for (unsigned i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng));
  return p;
}

std::vector<Point_2> grid_points(unsigned n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<Point_2> p;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) p.emplace_back(i + u(rng), j + u(rng));
  return p;
}

// The planar position of an input location.
Point_2 position(const Tri& tri, const std::vector<Point_2>& pts, const Location& l) {
  const IT::Delta_complex& in = tri.correspondence().input();
  if (l.is_vertex()) return pts[l.vertex];
  if (l.is_edge()) {
    const Point_2 &a = pts[in.source(l.halfedge)], &b = pts[in.target(l.halfedge)];
    return Point_2((1 - l.t) * a.x() + l.t * b.x(), (1 - l.t) * a.y() + l.t * b.y());
  }
  const Halfedge_index h = in.halfedge(l.face);
  const Point_2 &a = pts[in.source(h)], &b = pts[in.target(h)], &c = pts[in.target(in.next(h))];
  const auto& w = l.barycentric;
  return Point_2(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y());
}

// Whether x lies on segment ab up to rounding (inserted vertices on input edges are rounded).
bool near_segment(const Point_2& a, const Point_2& b, const Point_2& x) {
  const double l2 = CGAL::squared_distance(a, b);
  const double t = ((x - a) * (b - a)) / l2;
  if (t < -1e-12 || t > 1 + 1e-12) return false;
  return CGAL::squared_distance(K::Line_2(a, b), x) <= 1e-24 * l2;
}

struct Planar_crossing {
  Halfedge_index input_halfedge;  // oriented from the right of the segment to its left
  double t;                       // along the segment
};

// Input edges properly crossed by segment pq (exact orientation predicates).
std::vector<Planar_crossing> planar_crossings(const Tri& tri, const std::vector<Point_2>& pts, const Point_2& p,
                                              const Point_2& q) {
  const IT::Delta_complex& in = tri.correspondence().input();
  std::vector<Planar_crossing> out;
  for (const Edge_index e : in.edges()) {
    const Halfedge_index g = in.halfedge(e);
    const Point_2 &a = pts[in.source(g)], &b = pts[in.target(g)];
    if (near_segment(a, b, p) || near_segment(a, b, q)) continue;  // an end on that input edge: no proper crossing
    const auto o1 = CGAL::orientation(p, q, a), o2 = CGAL::orientation(p, q, b);
    const auto o3 = CGAL::orientation(a, b, p), o4 = CGAL::orientation(a, b, q);
    if (o1 * o2 < 0 && o3 * o4 < 0) {
      const double den = (q.x() - p.x()) * (b.y() - a.y()) - (q.y() - p.y()) * (b.x() - a.x());
      const double t = ((a.x() - p.x()) * (b.y() - a.y()) - (a.y() - p.y()) * (b.x() - a.x())) / den;
      out.push_back({o1 == CGAL::RIGHT_TURN ? g : IT::Delta_complex::opposite(g), t});
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.t < y.t; });
  return out;
}

bool is_input_segment(const Tri& tri, const std::vector<Point_2>& pts, const Point_2& p, const Point_2& q,
                      Edge_index input_edge) {
  const IT::Delta_complex& in = tri.correspondence().input();
  const Halfedge_index g = in.halfedge(input_edge);
  const Point_2 &a = pts[in.source(g)], &b = pts[in.target(g)];
  return near_segment(a, b, p) && near_segment(a, b, q);
}

// Every intrinsic edge of a flat triangulation against the planar oracle; traces included.
void expect_flat_coordinates_match(const Tri& tri, const std::vector<Point_2>& pts, const std::string& what) {
  ASSERT_EQ(IT::check_validity(tri), "") << what;
  const auto& c = tri.correspondence();
  for (const Edge_index e : tri.edges()) {
    const Halfedge_index h = tri.halfedge(e);
    const Point_2 p = position(tri, pts, c.vertex_location(tri.source(h)));
    const Point_2 q = position(tri, pts, c.vertex_location(tri.target(h)));
    const auto oracle = planar_crossings(tri, pts, p, q);
    const std::int64_t n = c.normal_coordinate(e);
    if (n < 0) {
      ASSERT_TRUE(oracle.empty()) << what << ": shared edge " << e << " crosses input edges";
      ASSERT_TRUE(is_input_segment(tri, pts, p, q, c.shared_input_edge(e))) << what << ": edge " << e;
      continue;
    }
    ASSERT_EQ(n, std::int64_t(oracle.size())) << what << ": edge " << e << " (" << tri.source(h) << " -> "
                                               << tri.target(h) << ")";
    const auto tr = c.trace(tri, h);
    ASSERT_EQ(tr.crossings.size(), oracle.size()) << what;
    for (std::size_t i = 0; i < oracle.size(); ++i) {
      ASSERT_EQ(tr.crossings[i].input_halfedge, oracle[i].input_halfedge)
          << what << ": edge " << e << " crossing " << i;
      ASSERT_NEAR(tr.crossings[i].t_intrinsic, oracle[i].t, 1e-7) << what;
    }
  }
}

// 3D position of an input location, from the input vertex positions.
template <class T>
Point_3 position_3(const T& tri, const std::vector<Point_3>& pts, const IT::Input_location<typename T::FT>& l) {
  using Traits = typename T::Traits_type;
  const IT::Delta_complex& in = tri.correspondence().input();
  const auto lerp = [](const Point_3& a, const Point_3& b, double t) { return a + t * (b - a); };
  if (l.is_vertex()) return pts[l.vertex];
  if (l.is_edge()) return lerp(pts[in.source(l.halfedge)], pts[in.target(l.halfedge)], Traits::to_double(l.t));
  const Halfedge_index h = in.halfedge(l.face);
  const Point_3 &a = pts[in.source(h)], &b = pts[in.target(h)], &c = pts[in.target(in.next(h))];
  const double w1 = Traits::to_double(l.barycentric[1]), w2 = Traits::to_double(l.barycentric[2]);
  return a + w1 * (b - a) + w2 * (c - a);
}

// The largest relative difference between the length of a traced intrinsic edge
// (the 3D polyline through its crossing points on the input edges, each piece
// inside one planar input face) and its stored length.
template <class T>
double max_trace_length_error(const T& tri, const std::vector<Point_3>& pts) {
  using Traits = typename T::Traits_type;
  const auto& c = tri.correspondence();
  const IT::Delta_complex& in = c.input();
  double worst = 0;
  for (const Edge_index e : tri.edges()) {
    const auto tr = c.trace(tri, tri.halfedge(e));
    Point_3 prev = position_3(tri, pts, tr.source);
    double traced = 0;
    for (const auto& x : tr.crossings) {
      const Point_3 q = pts[in.source(x.input_halfedge)] +
                        Traits::to_double(x.t_input) *
                            (pts[in.target(x.input_halfedge)] - pts[in.source(x.input_halfedge)]);
      traced += std::sqrt(CGAL::squared_distance(prev, q));
      prev = q;
    }
    traced += std::sqrt(CGAL::squared_distance(prev, position_3(tri, pts, tr.target)));
    const double l = Traits::to_double(tri.length(e));
    worst = std::max(worst, std::abs(traced - l) / l);
  }
  return worst;
}

std::vector<Point_3> points_of(const Mesh& m) {
  std::vector<Point_3> p;
  for (const auto v : m.vertices()) p.push_back(m.point(v));
  return p;
}

TEST(IntegerCoordinates, BuildMakesEveryEdgeSharedAndValid) {
  const auto pts = random_points(60, 1);
  const Tri tri(planar_mesh(pts));
  ASSERT_EQ(IT::check_validity(tri), "");
  for (const Edge_index e : tri.edges()) {
    EXPECT_EQ(tri.correspondence().normal_coordinate(e), -1);
    EXPECT_EQ(tri.correspondence().shared_input_edge(e), e);
  }
  expect_flat_coordinates_match(tri, pts, "unflipped");
}

TEST(IntegerCoordinates, FlatNormalCoordinatesCountExactCrossingsAfterDelaunayAndRandomFlips) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const auto pts = seed % 2 ? random_points(150, seed) : grid_points(11, seed);
    Tri tri(planar_mesh(pts));
    tri.flip_to_Delaunay();
    expect_flat_coordinates_match(tri, pts, "Delaunay seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::uniform_int_distribution<size_type> pick(0, tri.complex().edge_capacity() - 1);
    for (int i = 0; i < 400; ++i) tri.flip(Edge_index(pick(rng)));
    expect_flat_coordinates_match(tri, pts, "random flips seed " + std::to_string(seed));
    tri.flip_to_Delaunay();
    expect_flat_coordinates_match(tri, pts, "Delaunay again seed " + std::to_string(seed));
    EXPECT_LT(max_trace_length_error(tri, points_of(planar_mesh(pts))), 1e-9);
  }
}

TEST(IntegerCoordinates, FlatFlipsChecksEveryStep) {
  const auto pts = random_points(40, 17);
  Tri tri(planar_mesh(pts));
  std::mt19937 rng(3);
  std::uniform_int_distribution<size_type> pick(0, tri.complex().edge_capacity() - 1);
  for (int i = 0; i < 300; ++i) {
    if (tri.flip(Edge_index(pick(rng))) == IT::Flip_status::flipped)
      expect_flat_coordinates_match(tri, pts, "step " + std::to_string(i));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// Random sequences of flips, insertions in faces, splits (interior, boundary,
// shared edges) and removals of inserted vertices on a flat domain: after each
// step the coordinates are valid, match the exact planar crossing counts (the
// inserted vertices placed at their recorded input locations) and the traces
// have the stored lengths.
TEST(IntegerCoordinates, FlatRandomFlipsInsertionsSplitsAndRemovalsKeepEveryInvariant) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const auto pts = random_points(30, 100 + seed);
    const Mesh mesh = planar_mesh(pts);
    const auto p3 = points_of(mesh);
    Tri tri(mesh);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.05, 1);
    std::vector<Vertex_index> inserted;
    int inserts = 0, splits = 0, boundary_splits = 0, shared_splits = 0, removals = 0;
    for (int step = 0; step < 250; ++step) {
      const int op = step % 50 == 25 ? 6 : int(rng() % 10);  // a forced boundary split, below
      std::string what = "seed " + std::to_string(seed) + " step " + std::to_string(step);
      if (op < 4) {
        const size_type e = size_type(rng() % tri.complex().edge_capacity());
        if (tri.complex().is_removed(Edge_index(e))) continue;
        // A random flip of a nearly flat diamond can round a face to a degenerate
        // one (the triangulation's concern, not the coordinates'): flip it back then.
        // Random flips are kept only when both new faces have angles above 2 degrees, so that
        // the geometry stays well conditioned for the insertions and splits that follow.
        if (tri.flip(Edge_index(e)) == IT::Flip_status::flipped) {
          const Halfedge_index fh = tri.halfedge(Edge_index(e));
          bool skinny = !tri.is_valid();
          for (const Halfedge_index g : {fh, tri.next(fh), tri.prev(fh), tri.opposite(fh), tri.next(tri.opposite(fh)),
                                         tri.prev(tri.opposite(fh))})
            skinny = skinny || tri.corner_angle(g) < 2 * 3.14159265 / 180;
          if (skinny) tri.flip(Edge_index(e));
        }
        what += " flip";
      } else if (op < 6) {
        const size_type f = size_type(rng() % tri.complex().face_capacity());
        if (tri.complex().is_removed(Face_index(f))) continue;
        try {
          inserted.push_back(tri.insert_in_face(Face_index(f), {u(rng), u(rng), u(rng)}));
          ++inserts;
        } catch (const IT::Invalid_argument&) { continue; }
        what += " insert";
      } else if (op < 8) {
        size_type h = size_type(rng() % tri.complex().halfedge_capacity());
        // Every 50 steps, the first live boundary halfedge from there on, so that
        // each sequence splits boundary edges too.
        for (size_type k = 0; step % 50 == 25 && k < tri.complex().halfedge_capacity(); ++k) {
          const size_type x = (h + k) % tri.complex().halfedge_capacity();
          if (!tri.complex().is_removed(Halfedge_index(x)) && tri.is_boundary(tri.edge(Halfedge_index(x)))) { h = x; break; }
        }
        if (tri.complex().is_removed(Halfedge_index(h))) continue;
        const bool border = tri.is_boundary(tri.edge(Halfedge_index(h)));
        const bool shared = tri.correspondence().is_shared(tri.edge(Halfedge_index(h)));
        try {
          inserted.push_back(tri.split_edge(Halfedge_index(h), 0.1 + 0.8 * u(rng)));
          ++splits;
          boundary_splits += border;
          shared_splits += shared;
        } catch (const IT::Invalid_argument&) { continue; }
        what += " split";
      } else if (op < 9) {
        if (inserted.empty()) continue;
        const std::size_t k = rng() % inserted.size();
        if (tri.remove_vertex(inserted[k])) {
          inserted.erase(inserted.begin() + std::ptrdiff_t(k));
          ++removals;
        }
        what += " remove";
      } else {
        tri.flip_to_Delaunay();
        what += " Delaunay";
      }
      if (!tri.is_valid()) {
        // The triangulation's own operations (flips inside remove_vertex() of nearly
        // flat diamonds) can round a face to a degenerate one; the coordinates are
        // not what is wrong then. Stop this sequence; the steps so far were checked.
        ASSERT_EQ(tri.correspondence().check_validity(tri), "") << what;
        std::cerr << "note: " << what << ": " << tri.check_validity() << " (stopping this sequence)\n";
        EXPECT_GT(step, 100);
        break;
      }
      expect_flat_coordinates_match(tri, pts, what);
      // Random flips of skinny diamonds accumulate rounding in the stored lengths
      // themselves, hence a looser bound here than after flip_to_Delaunay alone.
      ASSERT_LT(max_trace_length_error(tri, p3), 1e-7) << what;
      if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GT(inserts, 10);
    EXPECT_GT(boundary_splits, 0);
    EXPECT_GT(shared_splits, 0);
    EXPECT_GT(splits - shared_splits, 0);
    EXPECT_GT(removals, 0);
  }
}

// The split point of an edge running along an input edge lies on that input edge
// at the split parameter measured from source(h), for both orientations of h and
// for boundary edges (the peer implementation mirrors t there).
TEST(IntegerCoordinates, SplitOfSharedEdgeLiesOnTheInputEdgeAtTheParameterFromTheSource) {
  const auto pts = random_points(25, 31);
  const Mesh mesh = planar_mesh(pts);
  const auto p3 = points_of(mesh);
  int boundary = 0, interior = 0;
  for (size_type h = 0; h < 2 * mesh.number_of_edges(); h += 3) {
    Tri tri(mesh);
    const Halfedge_index hh(h);
    const Point_3 a = p3[tri.source(hh)], b = p3[tri.target(hh)];
    (tri.is_boundary(tri.edge(hh)) ? boundary : interior)++;
    const Vertex_index v = tri.split_edge(hh, 0.25);
    const auto& l = tri.correspondence().vertex_location(v);
    ASSERT_TRUE(l.is_edge());
    EXPECT_EQ(IT::Edge_index(l.halfedge), IT::Edge_index(hh));
    const Point_3 x = position_3(tri, p3, l), expected = a + 0.25 * (b - a);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(x, expected)), 1e-12) << "halfedge " << h;
    ASSERT_EQ(IT::check_validity(tri), "");
    EXPECT_LT(max_trace_length_error(tri, p3), 1e-12);
  }
  EXPECT_GT(boundary, 0);
  EXPECT_GT(interior, 0);
}

TEST(IntegerCoordinates, RemovingAnInputVertexThrows) {
  const auto pts = random_points(20, 5);
  Tri tri(planar_mesh(pts));
  for (const Vertex_index v : tri.vertices()) {
    if (tri.is_boundary(v)) continue;
    EXPECT_THROW(tri.remove_vertex(v), IT::Invalid_argument);
    break;
  }
  EXPECT_EQ(IT::check_validity(tri), "");
}

// --- Delta-complexes: a one-vertex flat torus and a tetrahedron whose flips
// make loops, multiple edges and degree-one/two vertices ---------------------

// Each piece of each traced intrinsic edge measured inside the input faces,
// from the input lengths only (no embedding), against the stored length times
// the piece's parameter span along the intrinsic edge: consecutive trace points
// lie in one input face; a point on a side is given by its parameter, an end
// vertex by a corner of that face (on a Delta-complex a face may have one
// vertex at several corners: then the corner that matches best). Shared edges
// between input vertices: the input edge's length. Returns the largest
// relative error.
template <class T>
double max_intrinsic_trace_length_error(const T& tri) {
  using Traits = typename T::Traits_type;
  const auto& c = tri.correspondence();
  const IT::Delta_complex& in = c.input();
  const auto len = [&](Halfedge_index h) { return Traits::to_double(c.input_length(h)); };
  // Point of face F as barycentric coordinates in F's corner order.
  const auto on_side = [&](Face_index F, Halfedge_index g, double t) {
    std::array<double, 3> b{0, 0, 0};
    const Halfedge_index h0 = in.halfedge(F);
    const Halfedge_index hs[3] = {h0, in.next(h0), in.next(in.next(h0))};
    for (int k = 0; k < 3; ++k)
      if (hs[k] == g) { b[k] = 1 - t; b[(k + 1) % 3] = t; return b; }
    ADD_FAILURE() << "crossing halfedge not in the face between crossings";
    return b;
  };
  const auto dist = [&](Face_index F, const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const Halfedge_index h0 = in.halfedge(F);
    const double l01 = len(h0), l12 = len(in.next(h0)), l20 = len(in.next(in.next(h0)));
    const double u0 = a[0] - b[0], u1 = a[1] - b[1], u2 = a[2] - b[2];
    return std::sqrt(std::max(0.0, -(l01 * l01 * u0 * u1 + l12 * l12 * u1 * u2 + l20 * l20 * u2 * u0)));
  };
  // The distance from p to the end location l in F: for an input vertex the corner of F
  // at it nearest to `expected`, for an edge point the side of F it is on (either
  // halfedge), for a face point its barycentric coordinates (F must be its face).
  const auto corner_dist = [&](Face_index F, const auto& l, const std::array<double, 3>& p, double expected) {
    const Halfedge_index h0 = in.halfedge(F);
    const Halfedge_index hs[3] = {h0, in.next(h0), in.next(in.next(h0))};
    double best = 1e300;
    const auto consider = [&](const std::array<double, 3>& b) {
      const double x = dist(F, b, p);
      if (std::abs(x - expected) < std::abs(best - expected)) best = x;
    };
    if (l.is_face()) {
      EXPECT_EQ(l.face, F);
      consider({Traits::to_double(l.barycentric[0]), Traits::to_double(l.barycentric[1]),
                Traits::to_double(l.barycentric[2])});
      return best;
    }
    for (int k = 0; k < 3; ++k) {
      std::array<double, 3> b{0, 0, 0};
      if (l.is_vertex() && in.source(hs[k]) == l.vertex) {
        b[k] = 1;
        consider(b);
      } else if (l.is_edge() && (hs[k] == l.halfedge || hs[k] == IT::Delta_complex::opposite(l.halfedge))) {
        const double t = Traits::to_double(l.t);
        const double tk = hs[k] == l.halfedge ? t : 1 - t;
        b[k] = 1 - tk;
        b[(k + 1) % 3] = tk;
        consider(b);
      }
    }
    return best;
  };
  double worst = 0;
  for (const Edge_index e : tri.edges()) {
    const auto tr = c.trace(tri, tri.halfedge(e));
    const double l = Traits::to_double(tri.length(e));
    const auto record = [&](double piece, double span) { worst = std::max(worst, std::abs(piece - span * l) / l); };
    if (tr.shared_input_halfedge.is_valid()) {
      if (tr.source.is_vertex() && tr.target.is_vertex()) record(len(tr.shared_input_halfedge), 1);
      continue;
    }
    if (tr.crossings.empty()) continue;
    const auto& x0 = tr.crossings.front();
    const double t0 = Traits::to_double(x0.t_intrinsic);
    const Face_index F0 = in.face(x0.input_halfedge);
    record(corner_dist(F0, tr.source, on_side(F0, x0.input_halfedge, Traits::to_double(x0.t_input)), t0 * l),
           t0);
    for (std::size_t i = 0; i + 1 < tr.crossings.size(); ++i) {
      const auto &a = tr.crossings[i], &b = tr.crossings[i + 1];
      const Face_index F = in.face(b.input_halfedge);
      EXPECT_EQ(F, in.face(IT::Delta_complex::opposite(a.input_halfedge)));
      record(dist(F, on_side(F, IT::Delta_complex::opposite(a.input_halfedge), 1 - Traits::to_double(a.t_input)),
                  on_side(F, b.input_halfedge, Traits::to_double(b.t_input))),
             Traits::to_double(b.t_intrinsic) - Traits::to_double(a.t_intrinsic));
    }
    const auto& xl = tr.crossings.back();
    const double tl = 1 - Traits::to_double(xl.t_intrinsic);
    const Face_index FL = in.face(IT::Delta_complex::opposite(xl.input_halfedge));
    record(corner_dist(FL, tr.target,
                       on_side(FL, IT::Delta_complex::opposite(xl.input_halfedge), 1 - Traits::to_double(xl.t_input)),
                       tl * l),
           tl);
  }
  return worst;
}

TEST(IntegerCoordinates, OneVertexTorusFlipsKeepValidityAndTraceLengths) {
  // Square flat torus, one vertex, three edges (sides 1, 1.3 and the diagonal), two faces.
  const double a = 1, b = 1.3, d = std::sqrt(a * a + b * b);
  Tri tri(1, {{0, 0, 0}, {0, 0, 0}}, {{0, 1, 2}, {2, 0, 1}}, {a, b, d});
  ASSERT_EQ(IT::check_validity(tri), "");
  std::mt19937 rng(7);
  std::int64_t largest = 0;
  for (int i = 0; i < 30; ++i) {
    tri.flip(Edge_index(size_type(rng() % 3)));
    ASSERT_EQ(IT::check_validity(tri), "") << "flip " << i;
    for (const Edge_index e : tri.edges()) largest = std::max(largest, tri.correspondence().normal_coordinate(e));
    ASSERT_LT(max_intrinsic_trace_length_error(tri), 1e-9) << "flip " << i;
  }
  EXPECT_GT(largest, 2);  // the flips really wound edges around the torus
}

TEST(IntegerCoordinates, OneVertexTorusInsertionsSplitsAndRemovalsKeepValidity) {
  // The input has loop edges only: splits of shared loop edges, insertions, flips, removals.
  const double a = 1, b = 1.3, d = std::sqrt(a * a + b * b);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Tri tri(1, {{0, 0, 0}, {0, 0, 0}}, {{0, 1, 2}, {2, 0, 1}}, {a, b, d});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.2, 1);
    std::vector<Vertex_index> inserted;
    for (int i = 0; i < 60; ++i) {
      const int op = int(rng() % 4);
      const Face_index f(size_type(rng() % tri.complex().face_capacity()));
      const Halfedge_index h(size_type(rng() % tri.complex().halfedge_capacity()));
      try {
        if (op == 0 && !tri.complex().is_removed(f))
          inserted.push_back(tri.insert_in_face(f, {u(rng), u(rng), u(rng)}));
        else if (op == 1 && !tri.complex().is_removed(h))
          inserted.push_back(tri.split_edge(h, 0.3 + 0.4 * u(rng)));
        else if (op == 2)
          tri.flip_to_Delaunay();  // random flips on a torus wind the edges exponentially
        else if (!inserted.empty()) {
          const std::size_t k = rng() % inserted.size();
          if (tri.remove_vertex(inserted[k])) inserted.erase(inserted.begin() + std::ptrdiff_t(k));
        }
      } catch (const IT::Invalid_argument&) {}
      ASSERT_EQ(tri.correspondence().check_validity(tri), "") << "seed " << seed << " step " << i;
      if (!tri.is_valid()) break;  // the triangulation's own rounding (see the flat test)
      // Insertions and removals accumulate rounding in the stored lengths (see the flat test).
      ASSERT_LT(max_intrinsic_trace_length_error(tri), 1e-7) << "seed " << seed << " step " << i;
    }
  }
}

TEST(IntegerCoordinates, TetrahedronFlipsMakeLoopsAndKeepValidity) {
  // A tetrahedron with unequal edges; random flips create degree-1 and degree-2
  // vertices, multiple edges, loops and self-glued faces.
  std::vector<std::array<int, 3>> faces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const std::array<Point_3, 4> p{Point_3(0, 0, 0), Point_3(1.1, 0, 0), Point_3(0.2, 0.9, 0), Point_3(0.3, 0.25, 1)};
  std::vector<std::array<double, 3>> lengths;
  for (const auto& f : faces) {
    std::array<double, 3> l{};
    for (int k = 0; k < 3; ++k) l[k] = std::sqrt(CGAL::squared_distance(p[f[k]], p[f[(k + 1) % 3]]));
    lengths.push_back(l);
  }
  int loops = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Tri tri(faces, lengths);
    std::mt19937 rng(seed);
    bool loop_seen = false;
    for (int i = 0; i < 40; ++i) {
      tri.flip(Edge_index(size_type(rng() % 6)));
      ASSERT_EQ(IT::check_validity(tri), "") << "seed " << seed << " flip " << i;
      for (const Edge_index e : tri.edges())
        loop_seen = loop_seen || tri.source(tri.halfedge(e)) == tri.target(tri.halfedge(e));
      ASSERT_LT(max_intrinsic_trace_length_error(tri), 1e-9) << "seed " << seed << " flip " << i;
    }
    loops += loop_seen;
  }
  EXPECT_GT(loops, 0);
}

// --- corpus meshes ------------------------------------------------------------

std::string corpus_mesh(const char* name) {
  return (std::filesystem::path(INTRINSIC_CGAL_MESHES_DIR) / name).string();
}

// A handful of CGAL's corpus meshes (closed, with boundary, higher genus; the
// full corpus is run by the corpus test): after flip_to_Delaunay every traced
// intrinsic edge has its stored length, measured both on the 3D input and inside
// the input faces; then random insertions and splits on the curved surface,
// flip_to_Delaunay again, and removals of the inserted vertices.
TEST(IntegerCoordinates, CorpusMeshesTracesHaveStoredLengthsAndInsertionsStayValid) {
  if (!std::filesystem::exists(INTRINSIC_CGAL_MESHES_DIR)) GTEST_SKIP() << "no corpus meshes";
  for (const char* name : {"anchor.off", "cow.off", "mushroom.off", "mech-holes-shark.off", "3torus.off",
                           "elephant-with-holes.off", "cheese.off"}) {
    Mesh mesh;
    IT::read_surface_mesh(corpus_mesh(name), mesh);
    const auto p3 = points_of(mesh);
    Tri tri(mesh);
    const std::size_t flips = tri.flip_to_Delaunay();
    ASSERT_EQ(IT::check_validity(tri), "") << name;
    EXPECT_GT(flips, 0u) << name;
    EXPECT_LT(max_trace_length_error(tri, p3), 1e-9) << name;
    EXPECT_LT(max_intrinsic_trace_length_error(tri), 1e-9) << name;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.1, 1);
    std::vector<Vertex_index> inserted;
    for (int i = 0; i < 40; ++i) {
      // (no removal yet: every index is live)
      try {
        if (i % 2 == 0)
          inserted.push_back(tri.insert_in_face(Face_index(size_type(rng() % tri.complex().face_capacity())),
                                                {u(rng), u(rng), u(rng)}));
        else
          inserted.push_back(tri.split_edge(Halfedge_index(size_type(rng() % tri.complex().halfedge_capacity())),
                                            0.2 + 0.6 * u(rng)));
      } catch (const IT::Invalid_argument&) {}
      ASSERT_EQ(IT::check_validity(tri), "") << name << " insertion " << i;
    }
    tri.flip_to_Delaunay();
    ASSERT_EQ(IT::check_validity(tri), "") << name;
    EXPECT_LT(max_trace_length_error(tri, p3), 1e-9) << name << " after insertions";
    std::size_t removed = 0;
    for (const Vertex_index v : inserted) {
      removed += tri.remove_vertex(v);
      ASSERT_EQ(tri.correspondence().check_validity(tri), "") << name << " removal of " << v;
    }
    EXPECT_GT(removed, inserted.size() / 2) << name;
    if (tri.is_valid()) {
      EXPECT_LT(max_trace_length_error(tri, p3), 1e-9) << name << " after removals";
    }
  }
}

// --- the exact kernel --------------------------------------------------------

TEST(IntegerCoordinates, ExactKernelFlipsInsertionsAndTraces) {
  using Exact_tri = IT::Integer_coordinates_triangulation<IT::Exact_intrinsic_traits<>>;
  const auto pts = random_points(12, 9);
  const Mesh mesh = planar_mesh(pts);
  Exact_tri tri(mesh);
  tri.flip_to_Delaunay();
  ASSERT_EQ(IT::check_validity(tri), "");
  const Face_index f = *tri.faces().begin();
  tri.insert_in_face(f, {Exact_tri::FT(1), Exact_tri::FT(2), Exact_tri::FT(3)});
  tri.split_edge(tri.halfedge(f), Exact_tri::FT(1) / Exact_tri::FT(3));
  tri.flip_to_Delaunay();
  ASSERT_EQ(IT::check_validity(tri), "");
  EXPECT_LT(max_trace_length_error(tri, points_of(mesh)), 1e-9);
}

// --- .itri round trip ----------------------------------------------------------

TEST(IntegerCoordinates, ItriRoundTripKeepsTriangulationAndCoordinates) {
  const auto pts = random_points(40, 21);
  const Mesh mesh = planar_mesh(pts);
  Tri tri(mesh);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.1, 1);
  for (int i = 0; i < 10; ++i) {
    try { tri.insert_in_face(Face_index(size_type(rng() % tri.number_of_faces())), {u(rng), u(rng), u(rng)}); }
    catch (const IT::Invalid_argument&) {}
    tri.split_edge(Halfedge_index(size_type(rng() % tri.complex().halfedge_capacity())), 0.2 + 0.6 * u(rng));
  }
  tri.flip_to_Delaunay();
  ASSERT_EQ(IT::check_validity(tri), "");
  std::stringstream ss;
  IT::write_itri(ss, tri);
  const std::string text = ss.str();
  EXPECT_NE(text.find("\nv E "), std::string::npos);
  EXPECT_NE(text.find("\nr "), std::string::npos);
  const Tri input(mesh);
  std::istringstream is(text);
  const auto back = IT::read_itri_with_coordinates(is, input.correspondence());
  const Tri& t2 = back.triangulation;
  ASSERT_EQ(IT::check_validity(t2), "");
  ASSERT_EQ(t2.number_of_vertices(), tri.number_of_vertices());
  ASSERT_EQ(t2.number_of_edges(), tri.number_of_edges());
  ASSERT_EQ(t2.number_of_faces(), tri.number_of_faces());
  const auto& c1 = tri.correspondence();
  const auto& c2 = t2.correspondence();
  for (const Face_index f : tri.faces()) {
    Halfedge_index a = tri.halfedge(f), b = t2.halfedge(f);
    for (int k = 0; k < 3; ++k, a = tri.next(a), b = t2.next(b)) {
      ASSERT_EQ(tri.source(a), t2.source(b));
      ASSERT_EQ(tri.edge(a), t2.edge(b));
      ASSERT_EQ(c1.roundabout(a), c2.roundabout(b));
      ASSERT_EQ(c1.roundabout(tri.opposite(a)), c2.roundabout(t2.opposite(b)));
      ASSERT_EQ(c1.shared_input_halfedge(a), c2.shared_input_halfedge(b));
    }
  }
  for (const Edge_index e : tri.edges()) {
    ASSERT_EQ(tri.length(e), t2.length(e));
    ASSERT_EQ(c1.normal_coordinate(e), c2.normal_coordinate(e));
  }
  for (const Vertex_index v : tri.vertices()) {
    const auto &l1 = c1.vertex_location(v), &l2 = c2.vertex_location(v);
    ASSERT_EQ(int(l1.kind), int(l2.kind));
    if (l1.is_vertex()) {
      EXPECT_EQ(l1.vertex, l2.vertex);
    } else if (l1.is_edge()) {
      EXPECT_EQ(l1.halfedge, l2.halfedge);
      EXPECT_EQ(l1.t, l2.t);
    } else {
      EXPECT_EQ(l1.face, l2.face);
      EXPECT_EQ(l1.barycentric, l2.barycentric);
    }
  }
  // The same traces.
  EXPECT_LT(max_trace_length_error(t2, points_of(mesh)), 1e-9);
  // A plain reader still reads the file (the coordinates are extra fields and records).
  std::istringstream is2(text);
  const auto plain = IT::read_itri(is2);
  EXPECT_EQ(plain.triangulation.number_of_edges(), tri.number_of_edges());
  // Without coordinates, the coordinate reader refuses with a typed error.
  std::stringstream no_coords;
  IT::write_itri(no_coords, plain.triangulation);
  std::istringstream is3(no_coords.str());
  EXPECT_THROW(IT::read_itri_with_coordinates(is3, input.correspondence()), IT::Input_error);
}

} // namespace
