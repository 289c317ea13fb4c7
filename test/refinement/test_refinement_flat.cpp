// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Intrinsic Delaunay refinement on flat domains, the straight-line walk, and
// the parameters of delaunay_refine().
//
// Oracles (independent of the code under test):
//  * the refined vertices' positions in the plane, recovered by unfolding the
//    faces from one face and fitting the rigid motion that maps the input
//    vertices to their true coordinates (the domain is flat, so every edge's
//    unfolded length must equal its stored length);
//  * CGAL::Constrained_Delaunay_triangulation_2 (exact predicates) of those
//    positions with the boundary and constrained edges as constraints: same
//    number of faces in the domain, and every CGAL face that is Delaunay with a
//    margin (no cocircular neighbour) is a face of the refined triangulation;
//  * CGAL Mesh_2 (refine_Delaunay_mesh_2 with shape bound B = sin^2(angle))
//    for the vertex count;
//  * angles recomputed from the lengths in long double.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>
#include <CGAL/Intrinsic_triangulations/trace_straight_line.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#include "support/cdt_nesting_levels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::Vertex_index;
using K = CGAL::Epick;
using Point = K::Point_2;
using Tri = IT::Intrinsic_triangulation<>;

// ---------------------------------------------------------------------------
// Domains: boundary loops (outer counterclockwise, holes clockwise; any
// orientation works for the CDT) and dangling constrained segments.

struct Domain {
  std::string name;
  std::vector<Point> points;
  std::vector<std::pair<unsigned, unsigned>> boundary;     // boundary segments
  std::vector<std::pair<unsigned, unsigned>> constraints;  // interior constrained segments (no closed loop)
  std::vector<Point> hole_seeds;                           // one point inside each hole
};

void add_loop(Domain& d, const std::vector<Point>& loop) {
  const unsigned first = unsigned(d.points.size());
  for (const Point& p : loop) d.points.push_back(p);
  for (unsigned i = 0; i < loop.size(); ++i) d.boundary.emplace_back(first + i, first + (i + 1) % loop.size());
}

Domain convex_domain() {
  Domain d;
  d.name = "convex pentagon";
  add_loop(d, {Point(0, 0), Point(4, 0), Point(5, 3), Point(2, 5), Point(-1, 3)});
  return d;
}

Domain domain_with_holes() {
  Domain d;
  d.name = "L-shape with two holes";
  add_loop(d, {Point(0, 0), Point(10, 0), Point(10, 4), Point(4, 4), Point(4, 10), Point(0, 10)});
  add_loop(d, {Point(1, 1), Point(1, 3), Point(3, 3), Point(3, 1)});
  add_loop(d, {Point(6, 1), Point(7, 2.5), Point(8, 1)});
  d.hole_seeds = {Point(2, 2), Point(7, 1.5)};
  return d;
}

Domain domain_with_constraints() {
  Domain d;
  d.name = "square with constrained segments";
  add_loop(d, {Point(0, 0), Point(6, 0), Point(6, 6), Point(0, 6)});
  const unsigned c = unsigned(d.points.size());
  d.points.insert(d.points.end(), {Point(3, 1), Point(3, 5), Point(1.5, 3), Point(4.5, 3), Point(3, 3)});
  // A plus sign through (3,3) and a segment from the boundary.
  d.constraints = {{c, c + 4}, {c + 4, c + 1}, {c + 2, c + 4}, {c + 4, c + 3}};
  d.points.push_back(Point(6, 4.5));
  d.points.push_back(Point(5, 4.5));
  d.constraints.emplace_back(c + 5, c + 6);
  return d;
}

// CDT with vertex info (index) and face info (nesting level).
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;


CDT build_cdt(const std::vector<Point>& pts, const std::vector<std::pair<std::size_t, std::size_t>>& segs) {
  CDT t;
  std::vector<CDT::Vertex_handle> vh;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    vh.push_back(t.insert(pts[i]));
    vh.back()->info() = i;
  }
  for (const auto& [a, b] : segs) t.insert_constraint(vh[a], vh[b]);
  intrinsic_test::mark_nesting_levels(t);
  return t;
}

std::vector<std::pair<std::size_t, std::size_t>> all_segments(const Domain& d) {
  std::vector<std::pair<std::size_t, std::size_t>> s(d.boundary.begin(), d.boundary.end());
  s.insert(s.end(), d.constraints.begin(), d.constraints.end());
  return s;
}

// The intrinsic triangulation of the domain's CDT, with the constrained
// segments given as an edge_is_constrained_map (returned as a flag vector).
struct Intrinsic_domain {
  Tri tri;
  std::vector<bool> constrained;  // by edge index
};

Intrinsic_domain intrinsic_of(const Domain& d) {
  const CDT cdt = build_cdt(d.points, all_segments(d));
  EXPECT_EQ(cdt.number_of_vertices(), d.points.size()) << d.name;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<std::array<double, 3>> lengths;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    std::array<std::size_t, 3> v{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    std::array<double, 3> l{};
    for (int k = 0; k < 3; ++k) l[k] = std::sqrt(CGAL::squared_distance(d.points[v[k]], d.points[v[(k + 1) % 3]]));
    faces.push_back(v);
    lengths.push_back(l);
  }
  Intrinsic_domain out{Tri(faces, lengths), {}};
  std::set<std::pair<std::size_t, std::size_t>> cs;
  for (const auto& [a, b] : d.constraints) cs.insert(std::minmax(std::size_t(a), std::size_t(b)));
  out.constrained.assign(out.tri.complex().edge_capacity(), false);
  for (const Edge_index e : out.tri.edges()) {
    const Halfedge_index h = out.tri.halfedge(e);
    if (cs.count(std::minmax(std::size_t(out.tri.source(h).idx()), std::size_t(out.tri.target(h).idx()))))
      out.constrained[e.idx()] = true;
  }
  return out;
}

auto constrained_map(const std::vector<bool>& flags) {
  return boost::make_function_property_map<Edge_index, bool>(
      [&flags](Edge_index e) { return e.idx() < flags.size() && flags[e.idx()]; });
}

// ---------------------------------------------------------------------------
// Unfolding: positions of every vertex of a flat triangulation.

struct Unfolding {
  std::vector<Point> position;  // by vertex index
  double worst_length_error = 0;  // relative, over all edges
  double worst_input_error = 0;   // after the rigid fit, relative to the domain's size
  bool ok = false;
};

Unfolding unfold(const Tri& t, const Domain& d) {
  using P = std::array<double, 2>;
  Unfolding u;
  std::vector<P> pos(t.complex().vertex_capacity(), P{std::nan(""), std::nan("")});
  std::vector<char> placed(pos.size(), 0), face_done(t.complex().face_capacity(), 0);
  const Face_index f0 = *t.faces().begin();
  const auto l = [&](Halfedge_index h) { return t.length(h); };
  {
    const Halfedge_index h = t.halfedge(f0);
    const double a = l(h), b = l(t.next(h)), c = l(t.prev(h));
    const double x = (c * c - b * b + a * a) / (2 * a);
    const double y = std::sqrt((std::max)(c * c - x * x, 0.0));
    pos[t.source(h).idx()] = {0, 0};
    pos[t.target(h).idx()] = {a, 0};
    pos[t.target(t.next(h)).idx()] = {x, y};
    for (const Vertex_index v : {t.source(h), t.target(h), t.target(t.next(h))}) placed[v.idx()] = 1;
  }
  std::deque<Face_index> queue{f0};
  face_done[f0.idx()] = 1;
  while (!queue.empty()) {
    const Face_index f = queue.front();
    queue.pop_front();
    const Halfedge_index h0 = t.halfedge(f);
    for (const Halfedge_index h : {h0, t.next(h0), t.prev(h0)}) {
      const Halfedge_index g = t.opposite(h);
      const Face_index nf = t.face(g);
      if (!nf.is_valid() || face_done[nf.idx()]) continue;
      // g runs target(h) -> source(h); the apex of nf lies left of g.
      const P a = pos[t.source(g).idx()], b = pos[t.target(g).idx()];
      const double base = l(g), to_a = l(t.prev(g)), to_b = l(t.next(g));
      const double x = (to_a * to_a - to_b * to_b + base * base) / (2 * base);
      const double y = std::sqrt((std::max)(to_a * to_a - x * x, 0.0));
      const double dx = (b[0] - a[0]) / base, dy = (b[1] - a[1]) / base;
      const P apex{a[0] + x * dx - y * dy, a[1] + x * dy + y * dx};
      const Vertex_index w = t.target(t.next(g));
      if (!placed[w.idx()]) { pos[w.idx()] = apex; placed[w.idx()] = 1; }
      face_done[nf.idx()] = 1;
      queue.push_back(nf);
    }
  }
  for (const Vertex_index v : t.vertices())
    if (!placed[v.idx()]) return u;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const P a = pos[t.source(h).idx()], b = pos[t.target(h).idx()];
    u.worst_length_error = (std::max)(u.worst_length_error, std::abs(std::hypot(a[0] - b[0], a[1] - b[1]) - l(h)) / l(h));
  }
  // Rigid fit of the input vertices: rotation from the cross-covariance of the centred point sets.
  const std::size_t n = d.points.size();
  double cx = 0, cy = 0, px = 0, py = 0;
  for (std::size_t i = 0; i < n; ++i) {
    cx += pos[i][0]; cy += pos[i][1]; px += d.points[i].x(); py += d.points[i].y();
  }
  cx /= double(n); cy /= double(n); px /= double(n); py /= double(n);
  double sdot = 0, scross = 0, size = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double qx = pos[i][0] - cx, qy = pos[i][1] - cy, rx = d.points[i].x() - px, ry = d.points[i].y() - py;
    sdot += qx * rx + qy * ry;
    scross += qx * ry - qy * rx;
    size = (std::max)(size, std::hypot(rx, ry));
  }
  const double th = std::atan2(scross, sdot), c = std::cos(th), s = std::sin(th);
  u.position.assign(pos.size(), Point(0, 0));
  for (const Vertex_index v : t.vertices()) {
    const double qx = pos[v.idx()][0] - cx, qy = pos[v.idx()][1] - cy;
    u.position[v.idx()] = Point(px + c * qx - s * qy, py + s * qx + c * qy);
  }
  for (std::size_t i = 0; i < n; ++i)
    u.worst_input_error =
        (std::max)(u.worst_input_error, std::sqrt(CGAL::squared_distance(u.position[i], d.points[i])) / size);
  u.ok = true;
  return u;
}

// ---------------------------------------------------------------------------
// The CDT check.

struct Cdt_check {
  std::size_t cgal_faces = 0, our_faces = 0, cgal_vertices = 0, our_vertices = 0;
  std::size_t robust_faces = 0, robust_faces_missing = 0;
};

// Incircle test in double, normalised: positive when d is inside the circle of (a,b,c) ccw.
double incircle_relative(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y(), bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double det = (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) - (bdx * bdx + bdy * bdy) * (adx * cdy - ady * cdx) +
                     (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
  const double scale = (adx * adx + ady * ady + bdx * bdx + bdy * bdy + cdx * cdx + cdy * cdy);
  return det / (scale * scale);
}

Cdt_check check_against_cdt(const Tri& t, const Unfolding& u) {
  Cdt_check r;
  // Our vertices, compacted, and our segments.
  std::vector<std::size_t> index_of(t.complex().vertex_capacity(), 0);
  std::vector<Point> pts;
  std::vector<std::size_t> vertex_of;
  for (const Vertex_index v : t.vertices()) {
    index_of[v.idx()] = pts.size();
    pts.push_back(u.position[v.idx()]);
    vertex_of.push_back(v.idx());
  }
  std::vector<std::pair<std::size_t, std::size_t>> segs;
  for (const Edge_index e : t.edges())
    if (t.is_boundary(e) || t.is_constrained(e))
      segs.emplace_back(index_of[t.source(t.halfedge(e)).idx()], index_of[t.target(t.halfedge(e)).idx()]);
  CDT cdt = build_cdt(pts, segs);
  r.cgal_vertices = cdt.number_of_vertices();
  r.our_vertices = t.number_of_vertices();
  r.our_faces = t.number_of_faces();
  std::set<std::array<std::size_t, 3>> ours;
  const auto key = [](std::array<std::size_t, 3> a) { std::sort(a.begin(), a.end()); return a; };
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    ours.insert(key({index_of[t.source(h).idx()], index_of[t.target(h).idx()], index_of[t.target(t.next(h)).idx()]}));
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    ++r.cgal_faces;
    bool robust = true;
    for (int i = 0; i < 3 && robust; ++i) {
      if (cdt.is_constrained(CDT::Edge(f, i))) continue;
      const auto g = f->neighbor(i);
      if (cdt.is_infinite(g)) continue;
      const Point& opp = g->vertex(g->index(f))->point();
      if (incircle_relative(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point(), opp) > -1e-9)
        robust = false;
    }
    if (!robust) continue;
    ++r.robust_faces;
    if (!ours.count(key({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}))) ++r.robust_faces_missing;
  }
  return r;
}

// Smallest corner angle of every face, in degrees, from the lengths in long double.
long double min_angle_deg(const Tri& t) {
  long double m = 180;
  for (const Face_index f : t.faces()) {
    const auto s = t.side_lengths(f);
    for (int k = 0; k < 3; ++k) {
      const long double a = s[k], b = s[(k + 1) % 3], c = s[(k + 2) % 3];  // angle between b and c? opposite a
      const long double cosine = (b * b + c * c - a * a) / (2 * b * c);
      m = (std::min)(m, std::acos((std::min)((std::max)(cosine, -1.0L), 1.0L)) * 180 / std::numbers::pi_v<long double>);
    }
  }
  return m;
}

// CGAL Mesh_2's vertex count at the same angle bound.
std::size_t mesh_2_vertices(const Domain& d, double angle_deg) {
  using MVb = CGAL::Delaunay_mesh_vertex_base_2<K>;
  using MFb = CGAL::Delaunay_mesh_face_base_2<K>;
  using MTds = CGAL::Triangulation_data_structure_2<MVb, MFb>;
  using MCDT = CGAL::Constrained_Delaunay_triangulation_2<K, MTds, CGAL::Exact_predicates_tag>;
  using Criteria = CGAL::Delaunay_mesh_size_criteria_2<MCDT>;
  MCDT cdt;
  std::vector<MCDT::Vertex_handle> vh;
  for (const Point& p : d.points) vh.push_back(cdt.insert(p));
  for (const auto& [a, b] : all_segments(d)) cdt.insert_constraint(vh[a], vh[b]);
  const double s = std::sin(angle_deg * std::numbers::pi / 180);
  CGAL::refine_Delaunay_mesh_2(cdt, d.hole_seeds.begin(), d.hole_seeds.end(), Criteria(s * s, 0));
  return cdt.number_of_vertices();
}

// ---------------------------------------------------------------------------

void check_flat(const Domain& d, double angle, std::size_t odt) {
  SCOPED_TRACE(d.name + " at " + std::to_string(angle) + " degrees, odt " + std::to_string(odt));
  Intrinsic_domain in = intrinsic_of(d);
  Tri& t = in.tri;
  const double area = t.total_area();
  const std::size_t n0 = t.number_of_vertices();
  const auto st = IT::delaunay_refine(t, IT::refinement_parameters::min_angle(angle)
                                             .edge_is_constrained_map(constrained_map(in.constrained))
                                             .odt_iterations(odt));
  EXPECT_FALSE(st.max_insertions_reached);
  if (odt == 0) {
    EXPECT_EQ(st.bad_faces_left, 0u);  // smoothing may lower an angle below the bound
  }
  EXPECT_EQ(st.exempt_faces(), 0u);  // every input angle is at least 60 degrees
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_TRUE(t.is_Delaunay());
  EXPECT_EQ(t.number_of_vertices(), n0 + st.inserted_vertices - st.removed_vertices - st.odt_lost_vertices);
  EXPECT_NEAR(t.total_area(), area, 1e-9 * area);
  if (odt == 0) {
    EXPECT_GE(min_angle_deg(t), angle - 1e-9);
  }
  // Constrained edges stay constrained: each constraint of the input is a chain of constrained edges.
  std::size_t constrained_edges = 0;
  for (const Edge_index e : t.edges()) constrained_edges += t.is_constrained(e) ? 1 : 0;
  EXPECT_GE(constrained_edges, d.constraints.size());

  const Unfolding u = unfold(t, d);
  ASSERT_TRUE(u.ok);
  EXPECT_LT(u.worst_length_error, 1e-9);
  EXPECT_LT(u.worst_input_error, 1e-9);
  const Cdt_check c = check_against_cdt(t, u);
  EXPECT_EQ(c.cgal_vertices, c.our_vertices);  // no constraint crossing, no duplicate point
  EXPECT_EQ(c.cgal_faces, c.our_faces);
  EXPECT_GT(c.robust_faces, c.cgal_faces / 2);
  EXPECT_EQ(c.robust_faces_missing, 0u);

  if (odt == 0) {
    const std::size_t m2 = mesh_2_vertices(d, angle);
    std::cout << "[refinement] " << d.name << " at " << angle << " deg: " << t.number_of_vertices()
              << " vertices (Mesh_2: " << m2 << ", ratio " << double(t.number_of_vertices()) / double(m2) << ")\n";
    EXPECT_LE(double(t.number_of_vertices()), 1.5 * double(m2));
  } else {
    const auto& b = st.before_odt;
    const auto& a = st.after_odt;
    std::cout << "[refinement] " << d.name << " at " << angle << " deg, ODT " << odt << ": min angle " << b.min_angle_deg
              << " -> " << a.min_angle_deg << ", mean min angle " << b.mean_min_angle_deg << " -> "
              << a.mean_min_angle_deg << ", area cv " << b.area_cv << " -> " << a.area_cv << ", moves " << st.odt_moves
              << "\n";
    if (d.name == "L-shape with two holes") {
      EXPECT_GT(st.odt_moves, 0u);
    }
  }
}

TEST(RefinementFlat, ConvexDomainIsCDTOfItsVerticesAndWithinMesh2Count) {
  for (const double a : {25.0, 30.0}) check_flat(convex_domain(), a, 0);
}
TEST(RefinementFlat, DomainWithHolesIsCDTOfItsVerticesAndWithinMesh2Count) {
  for (const double a : {25.0, 30.0}) check_flat(domain_with_holes(), a, 0);
}
TEST(RefinementFlat, ConstrainedDomainIsCDTOfItsVerticesAndWithinMesh2Count) {
  for (const double a : {25.0, 30.0}) check_flat(domain_with_constraints(), a, 0);
}
TEST(RefinementFlat, OdtSmoothingKeepsAValidConstrainedDelaunayTriangulation) {
  check_flat(domain_with_holes(), 30, 5);
  check_flat(domain_with_constraints(), 25, 5);
}

TEST(RefinementFlat, MaxCircumradiusBoundsEveryFace) {
  Intrinsic_domain in = intrinsic_of(domain_with_holes());
  const double r = 0.3;
  const auto st = IT::delaunay_refine(in.tri, IT::refinement_parameters::min_angle(20).max_circumradius(r));
  EXPECT_EQ(st.bad_faces_left, 0u);
  for (const Face_index f : in.tri.faces()) EXPECT_LE(in.tri.circumradius(f), r * (1 + 1e-12));
  EXPECT_TRUE(in.tri.is_Delaunay());
}

TEST(RefinementFlat, SizingFunctionAndUserPredicateAreHonoured) {
  Intrinsic_domain in = intrinsic_of(convex_domain());
  // Sizing by face: a smaller bound on faces with an input vertex.
  const auto sizing = [](const Tri& t, Face_index f) {
    const Halfedge_index h = t.halfedge(f);
    const bool near_input = t.is_input_vertex(t.source(h)) || t.is_input_vertex(t.target(h)) ||
                            t.is_input_vertex(t.target(t.next(h)));
    return near_input ? 0.2 : 1.0;
  };
  const auto big = [](const Tri& t, Face_index f) { return t.face_area(f) > 0.05; };
  const auto st = IT::delaunay_refine(in.tri, IT::refinement_parameters::sizing_function(sizing).face_is_bad(big));
  EXPECT_EQ(st.bad_faces_left, 0u);
  for (const Face_index f : in.tri.faces()) {
    EXPECT_LE(in.tri.circumradius(f), sizing(in.tri, f) * (1 + 1e-12));
    EXPECT_LE(in.tri.face_area(f), 0.05);
  }
}

TEST(RefinementFlat, MaxInsertionsStopsAndIsReported) {
  Intrinsic_domain in = intrinsic_of(domain_with_holes());
  const auto st = IT::delaunay_refine(in.tri, IT::refinement_parameters::min_angle(30).max_insertions(5));
  EXPECT_TRUE(st.max_insertions_reached);
  // The budget is checked before each step; one step inserts at most a rejected
  // circumcenter and the midpoints of the few segments it encroaches upon.
  EXPECT_LE(st.inserted_vertices + st.rejected_circumcenters, 5u + 4u);
  EXPECT_EQ(in.tri.check_validity(), "");
  EXPECT_GT(st.bad_faces_left, 0u);
}

// The progress callback sees the refinement from its start to the returned
// statistics, counting up, at least once per 64 circumcenters (one per step),
// and does not change it.
TEST(RefinementFlat, ProgressCallbackCountsUpToTheStatistics) {
  Intrinsic_domain plain = intrinsic_of(domain_with_holes());
  const auto np = IT::parameters::min_angle(30).max_circumradius(0.05);  // hundreds of insertions
  const auto expected = IT::delaunay_refine(plain.tri, np);
  Intrinsic_domain in = intrinsic_of(domain_with_holes());
  const std::size_t initial_vertices = in.tri.number_of_vertices();
  std::vector<IT::Refinement_progress> calls;
  const auto st = IT::delaunay_refine(
      in.tri, np.progress([&](const IT::Refinement_progress& p) { calls.push_back(p); }));
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls.front().inserted_vertices, 0u);
  EXPECT_GT(calls.front().bad_faces_queued, 0u);
  for (std::size_t i = 1; i < calls.size(); ++i) {
    EXPECT_GE(calls[i].inserted_vertices, calls[i - 1].inserted_vertices);
    EXPECT_GE(calls[i].segment_splits, calls[i - 1].segment_splits);
    EXPECT_GE(calls[i].removed_vertices, calls[i - 1].removed_vertices);
  }
  EXPECT_EQ(calls.back().inserted_vertices, st.inserted_vertices);
  EXPECT_EQ(calls.back().segment_splits, st.segment_splits);
  EXPECT_EQ(calls.back().removed_vertices, st.removed_vertices);
  EXPECT_EQ(calls.back().bad_faces_queued, 0u);
  EXPECT_EQ(calls.back().max_insertions, 20 * initial_vertices + 100000);  // the documented default budget
  EXPECT_GT(st.circumcenter_insertions, 64u);
  EXPECT_GE(calls.size(), 2 + st.circumcenter_insertions / 64);
  EXPECT_EQ(st.inserted_vertices, expected.inserted_vertices);
  EXPECT_EQ(st.flips, expected.flips);
  EXPECT_EQ(in.tri.number_of_vertices(), plain.tri.number_of_vertices());
}

TEST(RefinementFlat, ExactKernelRefinesASmallDomain) {
  using Exact_tri = IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>>;
  // A generic quadrilateral (no cocircular points: CORE's exact zero tests
  // would be slow) in two triangles, smallest angle about 25 degrees, refined at 30.
  const std::vector<Point> p{Point(0, 0), Point(1.03, 0.01), Point(1.1, 0.47), Point(0.05, 0.52)};
  const auto dist = [&](int a, int b) { return std::sqrt(CGAL::squared_distance(p[a], p[b])); };
  const std::vector<std::array<int, 3>> faces{{0, 1, 2}, {0, 2, 3}};
  const std::vector<std::array<double, 3>> lengths{{dist(0, 1), dist(1, 2), dist(2, 0)},
                                                   {dist(0, 2), dist(2, 3), dist(3, 0)}};
  double shoelace = 0;
  for (int k = 0; k < 4; ++k) shoelace += p[k].x() * p[(k + 1) % 4].y() - p[(k + 1) % 4].x() * p[k].y();
  Exact_tri t(faces, lengths);
  const auto st = IT::delaunay_refine(t, IT::refinement_parameters::min_angle(30));
  EXPECT_GT(st.inserted_vertices, 0u);
  EXPECT_FALSE(st.max_insertions_reached);
  EXPECT_EQ(st.bad_faces_left, 0u);
  EXPECT_GE(st.min_angle_deg, 30 - 1e-9);
  EXPECT_EQ(t.check_validity(), "");
  EXPECT_TRUE(t.is_Delaunay());
  EXPECT_NEAR(t.total_area(), shoelace / 2, 1e-12);
}

TEST(RefinementParameters, BadParametersThrowInvalidArgument) {
  Intrinsic_domain in = intrinsic_of(convex_domain());
  using IT::refinement_parameters::min_angle;
  EXPECT_THROW(IT::delaunay_refine(in.tri, min_angle(0)), IT::Invalid_argument);
  EXPECT_THROW(IT::delaunay_refine(in.tri, min_angle(-5)), IT::Invalid_argument);
  EXPECT_THROW(IT::delaunay_refine(in.tri, min_angle(36)), IT::Invalid_argument);
  EXPECT_THROW(IT::delaunay_refine(in.tri, min_angle(std::nan(""))), IT::Invalid_argument);
  EXPECT_THROW(IT::delaunay_refine(in.tri, IT::refinement_parameters::max_circumradius(-1.0)), IT::Invalid_argument);
  EXPECT_THROW(IT::delaunay_refine(in.tri, IT::refinement_parameters::max_circumradius(0.0)), IT::Invalid_argument);
  EXPECT_THROW(IT::delaunay_refine(in.tri, IT::refinement_parameters::max_circumradius(std::nan(""))),
               IT::Invalid_argument);
  EXPECT_EQ(in.tri.number_of_vertices(), convex_domain().points.size());  // nothing happened
}

TEST(RefinementParameters, DefaultsAndPlainCgalNamedParametersWork) {
  Intrinsic_domain in = intrinsic_of(domain_with_constraints());
  const auto st = IT::delaunay_refine(in.tri, CGAL::parameters::edge_is_constrained_map(constrained_map(in.constrained)));
  EXPECT_GE(st.min_angle_refinable_deg, 25 - 1e-9);
  std::size_t constrained = 0;
  for (const Edge_index e : in.tri.edges()) constrained += in.tri.is_constrained(e);
  EXPECT_GE(constrained, 5u);
  Intrinsic_domain in2 = intrinsic_of(convex_domain());
  EXPECT_GE(IT::delaunay_refine(in2.tri).min_angle_deg, 25 - 1e-9);
}

// ---------------------------------------------------------------------------
// The options as CGAL::Intrinsic_triangulations::parameters (Named_parameters.h)
// give the results of the former spellings: same statistics, same
// connectivity, same lengths bit for bit. Each option also changes the result
// of the default call, so that an option the new form dropped would show.

struct Refined {
  IT::Refinement_statistics st;
  std::vector<Vertex_index> targets;  // by halfedge index
  std::vector<double> lengths;        // by edge index
  std::vector<bool> constrained;      // by edge index
};

template <class NP>
Refined refined(const Domain& d, const NP& np) {
  Intrinsic_domain in = intrinsic_of(d);
  Refined r{IT::delaunay_refine(in.tri, np), {}, {}, {}};
  for (const Halfedge_index h : in.tri.halfedges()) r.targets.push_back(in.tri.target(h));
  for (const Edge_index e : in.tri.edges()) r.lengths.push_back(in.tri.length(e));
  for (const Edge_index e : in.tri.edges()) r.constrained.push_back(in.tri.is_constrained(e));
  return r;
}

void expect_same_refinement(const Refined& a, const Refined& b) {
  EXPECT_EQ(a.st.inserted_vertices, b.st.inserted_vertices);
  EXPECT_EQ(a.st.segment_splits, b.st.segment_splits);
  EXPECT_EQ(a.st.removed_vertices, b.st.removed_vertices);
  EXPECT_EQ(a.st.rejected_circumcenters, b.st.rejected_circumcenters);
  EXPECT_EQ(a.st.flips, b.st.flips);
  EXPECT_EQ(a.st.max_insertions_reached, b.st.max_insertions_reached);
  EXPECT_EQ(a.st.bad_faces_left, b.st.bad_faces_left);
  EXPECT_EQ(a.st.odt_moves, b.st.odt_moves);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.lengths, b.lengths);  // bit for bit
  EXPECT_EQ(a.constrained, b.constrained);
}

TEST(RefinementNamedParameters, PackageOptionsGiveTheResultsOfTheFormerSpellings) {
  const Refined by_default = refined(domain_with_holes(), CGAL::parameters::default_values());
  {
    const Refined now = refined(domain_with_holes(), IT::parameters::min_angle(30));
    expect_same_refinement(now, refined(domain_with_holes(), IT::refinement_parameters::min_angle(30)));
    EXPECT_GT(now.st.inserted_vertices, by_default.st.inserted_vertices);
    EXPECT_GE(now.st.min_angle_refinable_deg, 30 - 1e-9);
  }
  {
    const Refined now = refined(domain_with_holes(), IT::parameters::max_circumradius(0.3).min_angle(20));
    expect_same_refinement(now,
                           refined(domain_with_holes(), IT::refinement_parameters::min_angle(20).max_circumradius(0.3)));
    EXPECT_GT(now.st.inserted_vertices, by_default.st.inserted_vertices);
  }
  {
    const Refined now = refined(domain_with_holes(), IT::parameters::min_angle(30).max_insertions(5));
    expect_same_refinement(now, refined(domain_with_holes(), IT::refinement_parameters::min_angle(30).max_insertions(5)));
    EXPECT_TRUE(now.st.max_insertions_reached);
  }
  {
    const Refined now = refined(domain_with_holes(), IT::parameters::odt_iterations(5).min_angle(30));
    expect_same_refinement(now, refined(domain_with_holes(), IT::refinement_parameters::min_angle(30).odt_iterations(5)));
    EXPECT_GT(now.st.odt_moves, 0u);
  }
}

TEST(RefinementNamedParameters, CgalParameterAndPackageOptionChainTogether) {
  const Domain d = domain_with_constraints();
  Intrinsic_domain in = intrinsic_of(d);  // the same edge indices as every refined() copy
  const auto ecm = constrained_map(in.constrained);
  const Refined plain_cgal = refined(d, CGAL::parameters::edge_is_constrained_map(ecm));
  const Refined unconstrained = refined(d, IT::parameters::min_angle(25));
  // The map is read: its edges become constrained.
  EXPECT_GT(std::count(plain_cgal.constrained.begin(), plain_cgal.constrained.end(), true), 0);
  EXPECT_EQ(std::count(unconstrained.constrained.begin(), unconstrained.constrained.end(), true), 0);
  // CGAL's name first or last, on the package's chain or on a wrapped CGAL object.
  expect_same_refinement(refined(d, IT::parameters::edge_is_constrained_map(ecm).min_angle(25)), plain_cgal);
  expect_same_refinement(refined(d, IT::parameters::min_angle(25).edge_is_constrained_map(ecm)), plain_cgal);
  const auto cgal_np = CGAL::parameters::edge_is_constrained_map(ecm);
  expect_same_refinement(refined(d, IT::Named_parameters<decltype(cgal_np)>(cgal_np).min_angle(25)), plain_cgal);
  // A different package option on top of CGAL's is read as well.
  const Refined at_30 = refined(d, IT::parameters::edge_is_constrained_map(ecm).min_angle(30));
  EXPECT_GT(at_30.st.inserted_vertices, plain_cgal.st.inserted_vertices);
  expect_same_refinement(at_30, refined(d, IT::refinement_parameters::min_angle(30).edge_is_constrained_map(ecm)));
  // The chain is a CGAL named-parameter object: flip_to_Delaunay reads its map too.
  Intrinsic_domain flipped = intrinsic_of(d), flipped_plain = intrinsic_of(d);
  EXPECT_EQ(flipped.tri.flip_to_Delaunay(IT::parameters::min_angle(30).edge_is_constrained_map(ecm)),
            flipped_plain.tri.flip_to_Delaunay(CGAL::parameters::edge_is_constrained_map(ecm)));
  for (const Halfedge_index h : flipped.tri.halfedges())
    EXPECT_EQ(flipped.tri.target(h), flipped_plain.tri.target(h));
  EXPECT_EQ(IT::parameters::get_parameter_or(IT::parameters::min_angle(30).edge_is_constrained_map(ecm),
                                             IT::internal_np::min_angle, 0.0),
            30.0);
  EXPECT_EQ(IT::parameters::get_parameter_or(CGAL::parameters::edge_is_constrained_map(ecm),
                                             IT::internal_np::min_angle, 25.0),
            25.0);
}

TEST(RefinementNamedParameters, DefaultCallIsTheDefaultOptions) {
  const Refined none = refined(domain_with_holes(), CGAL::parameters::default_values());
  Intrinsic_domain in = intrinsic_of(domain_with_holes());
  const IT::Refinement_statistics st = IT::delaunay_refine(in.tri);
  EXPECT_EQ(st.inserted_vertices, none.st.inserted_vertices);
  EXPECT_EQ(st.flips, none.st.flips);
  expect_same_refinement(refined(domain_with_holes(), IT::Named_parameters<>()), none);
  expect_same_refinement(refined(domain_with_holes(), IT::parameters::min_angle(25)), none);  // the documented default
  expect_same_refinement(refined(domain_with_holes(), IT::refinement_parameters::defaults()), none);
}

// The deprecated spellings still compile and read the same options; their
// warning is silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
TEST(RefinementNamedParameters, DeprecatedAliasesAreTheNewMechanism) {
  const IT::Refinement_named_parameters<> old_chain;
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(old_chain)>, IT::Named_parameters<>>);
  expect_same_refinement(refined(domain_with_holes(), old_chain.min_angle(30).max_insertions(40)),
                         refined(domain_with_holes(), IT::parameters::min_angle(30).max_insertions(40)));
  const auto np = IT::parameters::min_angle(30);
  EXPECT_EQ(IT::parameters::get_parameter_or(np, IT::refinement_np::min_angle_t(), 0.0), 30.0);
  EXPECT_EQ(CGAL::parameters::choose_parameter(
                CGAL::parameters::get_parameter(np, IT::refinement_np::max_insertions_t()), std::size_t(7)),
            7u);
}
#pragma GCC diagnostic pop

// ---------------------------------------------------------------------------
// The straight-line walk, against straight lines in the plane.

// A 4 x 4 grid of unit squares, each cut along its diagonal.
struct Grid {
  std::vector<Point> points;
  Tri tri;
};
Grid grid() {
  std::vector<Point> pts;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) pts.emplace_back(i, j);
  std::vector<std::array<int, 3>> faces;
  std::vector<std::array<double, 3>> lengths;
  const double s2 = std::sqrt(2.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int a = j * 5 + i, b = a + 1, c = a + 6, d = a + 5;
      faces.push_back({a, b, c});
      lengths.push_back({1, 1, s2});
      faces.push_back({a, c, d});
      lengths.push_back({s2, 1, 1});
    }
  return {pts, Tri(faces, lengths)};
}

Point point_of(const Tri& t, const std::vector<Point>& pts, Face_index f, const std::array<double, 3>& b) {
  const Halfedge_index h = t.halfedge(f);
  const Point& p0 = pts[t.source(h).idx()];
  const Point& p1 = pts[t.target(h).idx()];
  const Point& p2 = pts[t.target(t.next(h)).idx()];
  return Point(b[0] * p0.x() + b[1] * p1.x() + b[2] * p2.x(), b[0] * p0.y() + b[1] * p1.y() + b[2] * p2.y());
}

TEST(TraceStraightLine, EndPointsMatchPlaneLinesIncludingThroughVertices) {
  const Grid g = grid();
  const Tri& t = g.tri;
  std::size_t checked = 0;
  for (const Face_index f : t.faces()) {
    const Halfedge_index h = t.halfedge(f);
    const Point& p0 = g.points[t.source(h).idx()];
    const Point& p1 = g.points[t.target(h).idx()];
    const double ux = (p1.x() - p0.x()), uy = (p1.y() - p0.y());  // the layout's x axis in the plane
    const double n = std::hypot(ux, uy);
    for (const std::array<double, 3> b : {std::array<double, 3>{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                          std::array<double, 3>{0.5, 0.25, 0.25}}) {
      const Point s = point_of(t, g.points, f, b);
      for (int k = 0; k < 16; ++k) {
        // Directions aimed at grid vertices (walks through vertices) and generic ones.
        const double target_x = (k % 5), target_y = (k / 5) + 0.0;
        double dx = target_x - s.x(), dy = target_y - s.y();
        if (k >= 10) { dx = std::cos(k * 0.7); dy = std::sin(k * 0.7); }
        const double len = std::hypot(dx, dy);
        if (len == 0) continue;
        dx /= len; dy /= len;
        // Direction in the layout of f: rotate the plane direction by the angle of halfedge(f).
        const std::array<double, 2> dir{(dx * ux + dy * uy) / n, (dy * ux - dx * uy) / n};
        const double dist = k >= 10 ? 1.7 : len;
        const IT::Trace_result r = IT::trace_straight_line(t, f, b, dir, dist);
        // Where the line leaves the square [0,4]^2.
        double exit_s = std::numeric_limits<double>::infinity();
        for (const auto& [o, dd] : {std::pair{s.x(), dx}, std::pair{s.y(), dy}}) {
          if (dd > 0) exit_s = (std::min)(exit_s, (4 - o) / dd);
          if (dd < 0) exit_s = (std::min)(exit_s, -o / dd);
        }
        if (exit_s < dist - 1e-9) {
          EXPECT_EQ(r.status, IT::Trace_status::blocked);
          EXPECT_NEAR(r.distance, exit_s, 1e-9);
          const Halfedge_index bh = r.blocking_halfedge;
          EXPECT_TRUE(t.is_boundary(t.edge(bh)));
          const Point& a = g.points[t.source(bh).idx()];
          const Point& c = g.points[t.target(bh).idx()];
          const Point hit(a.x() + r.edge_parameter * (c.x() - a.x()), a.y() + r.edge_parameter * (c.y() - a.y()));
          EXPECT_NEAR(hit.x(), s.x() + exit_s * dx, 1e-9);
          EXPECT_NEAR(hit.y(), s.y() + exit_s * dy, 1e-9);
        } else if (exit_s > dist + 1e-9) {
          EXPECT_EQ(r.status, IT::Trace_status::reached);
          const Point e = point_of(t, g.points, r.face, r.barycentric);
          EXPECT_NEAR(e.x(), s.x() + dist * dx, 1e-9);
          EXPECT_NEAR(e.y(), s.y() + dist * dy, 1e-9);
          for (const double x : r.barycentric) EXPECT_GE(x, -1e-9);
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500u);
}

TEST(TraceStraightLine, LongWalksOnAClosedSurfaceStopAtTheStepBound) {
  // A tetrahedron: a very long walk must end (step limit), not loop.
  const double s = 1;
  const std::vector<std::array<int, 3>> faces{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  const std::vector<std::array<double, 3>> lengths(4, {s, s, s});
  const Tri t(faces, lengths);
  const Face_index f = *t.faces().begin();
  const IT::Trace_result r = IT::trace_straight_line(t, f, {0.2, 0.3, 0.5}, {1, 0.3}, 1e9, [](Edge_index) { return false; }, 1000);
  EXPECT_EQ(r.status, IT::Trace_status::step_limit);
  EXPECT_EQ(r.edges_crossed, 1000u);
  const IT::Trace_result z = IT::trace_straight_line(t, f, {0.2, 0.3, 0.5}, {0, 0}, 1.0);
  EXPECT_EQ(z.status, IT::Trace_status::reached);
  EXPECT_EQ(z.face, f);
  // A walk of moderate length on the closed surface reaches its end with a valid point.
  const IT::Trace_result m = IT::trace_straight_line(t, f, {0.2, 0.3, 0.5}, {1, 0.3}, 7.3);
  EXPECT_EQ(m.status, IT::Trace_status::reached);
  EXPECT_NEAR(m.distance, 7.3, 1e-12);
  for (const double x : m.barycentric) EXPECT_GE(x, -1e-9);
}

} // namespace
