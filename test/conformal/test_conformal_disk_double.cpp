// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The disk through its double: make_disk_double() (a closed sphere, copies and
// mirrors consistent, an interior edge between boundary vertices kept apart
// from its copy), conformal_disk_double() (the solution symmetric under the
// swap of the copies, the angle sums of its final lengths by the law of
// cosines equal to the targets) and conformal_disk_double_map() (polygons
// counterclockwise, tiling the uv boundary polygon and the input, the circle
// boundary on a circle, a flat disk mapped to itself).
// ConformalDiskDoubleCorpusSlow (label conformal_slow): every genus-0 surface
// with one boundary loop of CGAL's data meshes, both boundaries.

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double_map.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/disk_double.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include "support/circle_fit.h"
#include "support/corpus_files.h"
#include "support/generated_meshes.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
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
using Side = IT::internal::Double_side;
constexpr long double pi_ld = std::numbers::pi_v<long double>;

std::vector<std::array<double, 3>> points_of(const Mesh& m) {
  std::vector<std::array<double, 3>> p;
  for (const auto v : m.vertices()) p.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
  return p;
}

// Per vertex the angle sum of the final lengths (long double, law of cosines).
std::vector<long double> angle_sums(const IT::internal::Penner_triangulation<double>& T) {
  const Delta_complex& dc = T.complex();
  std::vector<long double> l(dc.edge_capacity(), 0), s(dc.vertex_capacity(), 0);
  for (const Edge_index e : dc.edges()) l[e.idx()] = std::exp((long double)T.current_log_length(Delta_complex::halfedge(e)));
  for (const Face_index f : dc.faces()) {
    Halfedge_index h = dc.halfedge(f);
    for (int k = 0; k < 3; ++k, h = dc.next(h)) {
      const long double a = l[h.idx() / 2], b = l[dc.next(h).idx() / 2], c = l[dc.prev(h).idx() / 2];
      s[dc.target(dc.next(h)).idx()] += std::acos(std::clamp((b * b + c * c - a * a) / (2 * b * c), -1.0L, 1.0L));
    }
  }
  return s;
}

// The checks of a solution on the double: symmetric, angle sums on target.
void expect_solution(const IT::Conformal_disk_double_result<double>& r, IT::Disk_boundary b, const std::string& what) {
  const auto& D = r.double_map;
  const auto& T = r.solution.triangulation;
  ASSERT_TRUE(r.converged) << what;
  double asymmetry = 0;
  for (const Vertex_index v : T.complex().vertices())
    asymmetry = std::max(asymmetry, std::abs(T.scale_factor(v) - T.scale_factor(D.mirror_vertex[v.idx()])));
  EXPECT_LE(asymmetry, 1e-9) << what;
  const std::vector<long double> sums = angle_sums(T);
  std::vector<int> seam_index(T.complex().vertex_capacity(), -1);
  for (std::size_t i = 0; i < D.seam_vertices.size(); ++i) seam_index[D.seam_vertices[i].idx()] = int(i);
  long double worst = 0;
  for (const Vertex_index v : T.complex().vertices()) {
    const int i = seam_index[v.idx()];
    if (i < 0)
      worst = std::max(worst, std::abs(sums[v.idx()] - 2 * pi_ld));
    else if (b == IT::Disk_boundary::circle)
      worst = std::max(worst, std::abs(sums[v.idx()] - (2 * pi_ld - 2 * (long double)r.boundary_turning[std::size_t(i)])));
  }
  EXPECT_LE(worst, 1e-9L) << what;
}

struct Map_measures {
  std::size_t not_counterclockwise = 0;
  double area_error = 0;     // |sum of polygon uv areas - area of the uv boundary polygon|, relative
  double area_3d_error = 0;  // |sum of polygon 3D areas - the input's area|, relative
  double circle = 0;         // the boundary's deviation from a circle, relative
};

// Measures of the map, computed here from its polygons and the disk.
Map_measures measure(const Mesh& m, const Tri& t, const IT::Conformal_disk_double_result<double>& r,
                     const IT::Conformal_disk_map& map) {
  using P2 = CGAL::Epick::Point_2;
  Map_measures out;
  const auto& M = map.polygons;
  double uv_area = 0, area_3d = 0;
  for (std::size_t f = 0; f < M.number_of_faces(); ++f) {
    const std::size_t b = M.face_offsets[f], n = M.face_offsets[f + 1] - b;
    double twice = 0;
    std::array<double, 3> normal{0, 0, 0};
    bool left = n >= 3;
    for (std::size_t k = 0; k < n; ++k) {
      const auto &p = M.corner_uv[b + k], &q = M.corner_uv[b + (k + 1) % n], &s = M.corner_uv[b + (k + 2) % n];
      twice += p[0] * q[1] - q[0] * p[1];
      left = left && CGAL::orientation(P2(p[0], p[1]), P2(q[0], q[1]), P2(s[0], s[1])) != CGAL::RIGHT_TURN;
      const auto &x = M.points[M.corner_vertex[b + k]], &y = M.points[M.corner_vertex[b + (k + 1) % n]];
      normal[0] += x[1] * y[2] - x[2] * y[1];
      normal[1] += x[2] * y[0] - x[0] * y[2];
      normal[2] += x[0] * y[1] - x[1] * y[0];
    }
    out.not_counterclockwise += !(left && twice > 0);
    uv_area += twice / 2;
    area_3d += std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]) / 2;
  }
  // The boundary polygon from the vertices' uv, in the order of the disk's
  // border loop (clockwise seen from the disk).
  std::vector<std::array<double, 2>> boundary;
  const IT::internal::Surface_topology topo = IT::internal::surface_topology(t.complex());
  for (const Halfedge_index h : topo.border_loops.front())
    boundary.push_back(map.vertex_uv[t.complex().source(h).idx()]);
  double twice = 0;
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const auto &p = boundary[i], &q = boundary[(i + 1) % boundary.size()];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  const double boundary_area = -twice / 2;
  out.area_error = std::abs(uv_area - boundary_area) / boundary_area;
  const double input_area = CGAL::Polygon_mesh_processing::area(m);
  out.area_3d_error = std::abs(area_3d - input_area) / input_area;
  out.circle = intrinsic_test::circle_deviation(boundary);
  (void)r;
  return out;
}

void expect_map(const Mesh& m, const Tri& t, const IT::Conformal_disk_double_result<double>& r,
                IT::Disk_boundary b, const std::string& what) {
  const IT::Conformal_disk_map map = IT::conformal_disk_double_map(t, points_of(m), r);
  EXPECT_EQ(map.flipped_triangles, 0u) << what;
  EXPECT_EQ(map.degenerate_triangles, 0u) << what;
  EXPECT_EQ(map.unmapped_polygons, 0u) << what;
  EXPECT_TRUE(map.boundary_is_simple) << what;
  EXPECT_LE(map.max_vertex_uv_mismatch, 1e-9) << what;
  const Map_measures x = measure(m, t, r, map);
  EXPECT_EQ(x.not_counterclockwise, 0u) << what;
  EXPECT_LE(x.area_error, 1e-9) << what;
  EXPECT_LE(x.area_3d_error, 1e-9) << what;
  if (b == IT::Disk_boundary::circle) {
    EXPECT_LE(x.circle, 1e-9) << what;
  }
}

TEST(DiskDouble, IsAClosedSphereWithConsistentMirrors) {
  // One square split by its diagonal: every vertex on the boundary, the
  // diagonal an interior edge between two of them; its copy joins the same
  // two vertices and must stay another edge.
  for (const Mesh& m : {intrinsic_test::jittered_flat_grid<Mesh>(1, 1.0, 3, 0.0),
                        intrinsic_test::jittered_flat_grid<Mesh>(5, 2.0, 7, 0.3)}) {
    const Tri t(m);
    const auto [d, D] = IT::internal::make_disk_double<Tri>(t);
    const Delta_complex& dc = d.complex();
    std::size_t interior_vertices = 0, interior_edges = 0;
    for (const Vertex_index v : t.vertices()) interior_vertices += !t.is_boundary(v);
    for (const Edge_index e : t.edges()) interior_edges += !t.is_boundary(e);
    EXPECT_EQ(dc.number_of_vertices(), t.number_of_vertices() + interior_vertices);
    EXPECT_EQ(dc.number_of_edges(), t.number_of_edges() + interior_edges);
    EXPECT_EQ(dc.number_of_faces(), 2 * t.number_of_faces());
    for (const Halfedge_index h : dc.halfedges()) EXPECT_FALSE(dc.is_border(h));
    EXPECT_EQ(long(dc.number_of_vertices()) - long(dc.number_of_edges()) + long(dc.number_of_faces()), 2);
    for (const Vertex_index v : dc.vertices()) {
      EXPECT_EQ(D.mirror_vertex[D.mirror_vertex[v.idx()].idx()], v);
      EXPECT_EQ(D.mirror_vertex[v.idx()] == v, D.vertex_side[v.idx()] == Side::seam);
      EXPECT_EQ(D.disk_vertex[D.mirror_vertex[v.idx()].idx()], D.disk_vertex[v.idx()]);
    }
    for (const Edge_index e : dc.edges()) {
      const Edge_index f = D.mirror_edge[e.idx()];
      EXPECT_EQ(D.mirror_edge[f.idx()], e);
      EXPECT_EQ(d.length(e), t.length(D.disk_edge[e.idx()]));
      EXPECT_EQ(d.length(f), d.length(e));
      // The mirror of an edge joins the mirrors of its ends.
      const Halfedge_index h = Delta_complex::halfedge(e), g = Delta_complex::halfedge(f);
      const std::set<std::size_t> ends{D.mirror_vertex[dc.source(h).idx()].idx(), D.mirror_vertex[dc.target(h).idx()].idx()};
      EXPECT_EQ(ends, (std::set<std::size_t>{dc.source(g).idx(), dc.target(g).idx()}));
    }
    for (const Face_index f : dc.faces()) {
      // A face and its mirror: the mirrored vertices, the reversed orientation.
      const Face_index g = D.mirror_face[f.idx()];
      EXPECT_NE(D.face_is_copy[f.idx()], D.face_is_copy[g.idx()]);
      const Halfedge_index h = dc.halfedge(f);
      Halfedge_index k = dc.halfedge(g);
      while (dc.source(k) != D.mirror_vertex[dc.source(h).idx()]) k = dc.next(k);
      EXPECT_EQ(dc.source(dc.prev(k)), D.mirror_vertex[dc.source(dc.next(h)).idx()]);
    }
    // The square's diagonal and its copy: two edges with the same ends.
    if (t.number_of_faces() == 2) {
      std::map<std::set<std::size_t>, int> pairs;
      for (const Edge_index e : dc.edges())
        ++pairs[{dc.source(Delta_complex::halfedge(e)).idx(), dc.target(Delta_complex::halfedge(e)).idx()}];
      int doubled = 0;
      for (const auto& [ends, count] : pairs) doubled += count == 2;
      EXPECT_EQ(doubled, 1);
    }
  }
}

TEST(ConformalDiskDouble, FlatDiskWithFixedBoundaryMapsToItself) {
  // A Delaunay flat grid whose angles opposite the boundary are acute: its
  // double is decorated Delaunay as it is, so u = 0 and the map is the identity
  // up to a rigid motion.
  const Mesh m = intrinsic_test::jittered_flat_grid<Mesh>(8, 3.0, 4, 0.1);
  Tri t(m);
  t.flip_to_Delaunay();
  const auto r = IT::conformal_disk_double(t, IT::Disk_boundary::fixed_lengths);
  expect_solution(r, IT::Disk_boundary::fixed_lengths, "flat grid");
  for (const Vertex_index v : r.solution.triangulation.complex().vertices())
    EXPECT_LT(std::abs(r.solution.triangulation.scale_factor(v)), 1e-12);
  const IT::Conformal_disk_map map = IT::conformal_disk_double_map(t, points_of(m), r);
  // Procrustes onto the input's xy.
  double cu = 0, cv = 0, cx = 0, cy = 0;
  const double n = double(m.number_of_vertices());
  for (const auto v : m.vertices()) {
    cu += map.vertex_uv[v.idx()][0] / n;
    cv += map.vertex_uv[v.idx()][1] / n;
    cx += m.point(v).x() / n;
    cy += m.point(v).y() / n;
  }
  double dot = 0, cross = 0;
  for (const auto v : m.vertices()) {
    const double pu = map.vertex_uv[v.idx()][0] - cu, pv = map.vertex_uv[v.idx()][1] - cv;
    dot += pu * (m.point(v).x() - cx) + pv * (m.point(v).y() - cy);
    cross += pu * (m.point(v).y() - cy) - pv * (m.point(v).x() - cx);
  }
  const double a = std::atan2(cross, dot), c = std::cos(a), s = std::sin(a);
  double worst = 0;
  for (const auto v : m.vertices()) {
    const double pu = map.vertex_uv[v.idx()][0] - cu, pv = map.vertex_uv[v.idx()][1] - cv;
    worst = std::max(worst, std::hypot(c * pu - s * pv - (m.point(v).x() - cx), s * pu + c * pv - (m.point(v).y() - cy)));
  }
  EXPECT_LT(worst, 1e-9);
  expect_map(m, t, r, IT::Disk_boundary::fixed_lengths, "flat grid");
}

TEST(ConformalDiskDouble, BumpedGridsAndAFlatGridBothBoundaries) {
  for (const Mesh& m : {intrinsic_test::sine_jittered_grid<Mesh>(12, 4.0),
                        intrinsic_test::jittered_flat_grid<Mesh>(10, 3.0, 5, 0.3),
                        intrinsic_test::sine_jittered_grid<Mesh>(9, 6.0)}) {
    const Tri t(m);
    for (const IT::Disk_boundary b : {IT::Disk_boundary::circle, IT::Disk_boundary::fixed_lengths}) {
      const std::string what = std::string(b == IT::Disk_boundary::circle ? "circle" : "fixed") + ", " +
                               std::to_string(t.number_of_vertices()) + " vertices";
      const auto r = IT::conformal_disk_double(t, b, IT::parameters::angle_tolerance(1e-11));
      expect_solution(r, b, what);
      EXPECT_LE(r.solution.max_angle_error, 1e-11) << what;
      expect_map(m, t, r, b, what);
      std::cout << "[ double  ] " << what << ": " << r.solution.newton_iterations << " Newton iterations, "
                << r.boundary_updates << " boundary updates, " << r.solution.ptolemy_flips << " flips\n";
    }
  }
}

// Disks whose every vertex is on the boundary: each interior edge joins two
// boundary vertices, and its copy joins the same two (the doubles a gluing by
// vertex pairs cannot build).
TEST(ConformalDiskDouble, InteriorEdgesBetweenBoundaryVertices) {
  Mesh strip;
  std::vector<Mesh::Vertex_index> v;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 5; ++i) v.push_back(strip.add_vertex(CGAL::Epick::Point_3(i, j + 0.1 * i * i, 0.3 * (i % 2))));
  for (int i = 0; i < 4; ++i) {
    strip.add_face(v[std::size_t(i)], v[std::size_t(i + 1)], v[std::size_t(i + 6)]);
    strip.add_face(v[std::size_t(i)], v[std::size_t(i + 6)], v[std::size_t(i + 5)]);
  }
  for (const Mesh& m : {strip, intrinsic_test::jittered_flat_grid<Mesh>(1, 1.0, 3, 0.0)}) {
    const Tri t(m);
    for (const IT::Disk_boundary b : {IT::Disk_boundary::circle, IT::Disk_boundary::fixed_lengths}) {
      const std::string what = std::to_string(t.number_of_vertices()) + " boundary vertices";
      const auto r = IT::conformal_disk_double(t, b, IT::parameters::angle_tolerance(1e-11));
      expect_solution(r, b, what);
      expect_map(m, t, r, b, what);
    }
  }
}

TEST(ConformalDiskDouble, NotADiskIsRefused) {
  Mesh closed;
  CGAL::make_tetrahedron(CGAL::Epick::Point_3(0, 0, 0), CGAL::Epick::Point_3(1, 0, 0), CGAL::Epick::Point_3(0, 1, 0),
                         CGAL::Epick::Point_3(0, 0, 1), closed);
  EXPECT_THROW(IT::conformal_disk_double(Tri(closed), IT::Disk_boundary::circle), IT::Invalid_argument);
  const Tri disk(intrinsic_test::jittered_flat_grid<Mesh>(2, 1.0, 1, 0.1));
  EXPECT_THROW(IT::conformal_disk_double(disk, IT::Disk_boundary::circle, IT::parameters::angle_tolerance(0.0)),
               IT::Invalid_argument);
}

// Every genus-0 surface with one boundary loop of the corpus, both boundaries:
// a converged solution passes every check; the counts are printed.
TEST(ConformalDiskDoubleCorpusSlow, GenusZeroDisksThroughTheirDouble) {
  const std::string dir = INTRINSIC_CGAL_MESHES_DIR;
  const std::vector<std::string> files = intrinsic_test::corpus_files(dir);
  if (files.empty()) GTEST_SKIP() << "no corpus at " << dir;
  std::size_t disks = 0, solved[2] = {0, 0}, failed[2] = {0, 0};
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
      continue;
    }
    const IT::internal::Surface_topology topo = IT::internal::surface_topology(t->complex());
    if (topo.components != 1 || topo.border_loops.size() != 1 || topo.euler_characteristic != 1) continue;
    ++disks;
    for (int k = 0; k < 2; ++k) {
      const IT::Disk_boundary b = k == 0 ? IT::Disk_boundary::circle : IT::Disk_boundary::fixed_lengths;
      const std::string what = name + (k == 0 ? " circle" : " fixed");
      SCOPED_TRACE(what);
      const auto start = std::chrono::steady_clock::now();
      try {
        const auto r = IT::conformal_disk_double(*t, b, IT::parameters::angle_tolerance(1e-10));
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::cout << "[ corpus  ] " << what << ": " << t->number_of_vertices() << " vertices, converged "
                  << r.converged << ", " << r.solution.newton_iterations << " Newton iterations, "
                  << r.boundary_updates << " boundary updates, " << r.solution.ptolemy_flips
                  << " flips, angle error " << r.solution.max_angle_error << ", boundary error "
                  << r.max_boundary_error << ", " << ms << " ms\n";
        if (!r.converged) {
          ++failed[k];
          continue;
        }
        ++solved[k];
        expect_solution(r, b, what);
        expect_map(m, *t, r, b, what);
      } catch (const IT::Intrinsic_error& e) {
        ++failed[k];
        std::cout << "[ corpus  ] " << what << ": refused: " << std::string(e.what()).substr(0, 110) << "\n";
      }
    }
  }
  std::cout << "[ corpus  ] " << disks << " genus-0 one-boundary meshes through their double: circle " << solved[0]
            << " solved, " << failed[0] << " not; fixed boundary " << solved[1] << " solved, " << failed[1]
            << " not\n";
  // The open-disk solver solves 17 (circle) and 26 (fixed) of the 29: the double must do no worse.
  if (disks == 29) {
    EXPECT_GE(solved[0], 17u);
    EXPECT_GE(solved[1], 26u);
  }
}

} // namespace
