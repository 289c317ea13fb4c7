// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The common subdivision, input-edge traces, input -> intrinsic point
// correspondence and function transfer, on small meshes. Oracles: CGAL's exact
// Arrangement_2 overlay of both edge sets for flat inputs; 3D areas and
// lengths; CGAL's Surface_mesh for the written polygons; Laplacian.h's
// Galerkin mass matrices; the policy's own intrinsic -> input map.

#include "common_subdivision_checks.h"
#include "support/arrangement_overlay.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/common_subdivision_face_arcs.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/to_intrinsic.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/trace_input_edges.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/transfer_functions.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_2.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <vector>

namespace {

using namespace intrinsic_test;
using Tri = IT::Integer_coordinates_triangulation<IT::Filtered_intrinsic_traits>;
using Sub = IT::Common_subdivision<Tri>;
using Epick = CGAL::Epick;
using Point3 = Epick::Point_3;

// A flat mesh (z = 0): CGAL's plain (non-Delaunay) 2D triangulation of random
// points inserted in x order, which makes long thin fans, far from Delaunay.
Mesh3 flat_fan_mesh(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Epick::Point_2> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng) * 3.0, u(rng));
  std::sort(pts.begin(), pts.end());
  CGAL::Triangulation_2<Epick> t;
  t.insert(pts.begin(), pts.end());
  Mesh3 m;
  std::map<CGAL::Triangulation_2<Epick>::Vertex_handle, Mesh3::Vertex_index> vmap;
  for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    vmap[v] = m.add_vertex(Point3(v->point().x(), v->point().y(), 0));
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    m.add_face(vmap[f->vertex(0)], vmap[f->vertex(1)], vmap[f->vertex(2)]);
  return m;
}

// A closed surface far from Delaunay: a latitude-longitude sphere (thin
// triangles at the poles) with random radii.
Mesh3 bumpy_sphere(unsigned seed, int rings = 8, int sectors = 12) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(0.6, 1.4);
  Mesh3 m;
  const auto top = m.add_vertex(Point3(0, 0, r(rng))), bottom = m.add_vertex(Point3(0, 0, -r(rng)));
  std::vector<std::vector<Mesh3::Vertex_index>> ring(rings - 1);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / sectors, s = r(rng);
      ring[i - 1].push_back(m.add_vertex(Point3(s * std::sin(th) * std::cos(ph), s * std::sin(th) * std::sin(ph), s * std::cos(th))));
    }
  for (int j = 0; j < sectors; ++j) {
    const int k = (j + 1) % sectors;
    m.add_face(top, ring[0][j], ring[0][k]);
    m.add_face(bottom, ring[rings - 2][k], ring[rings - 2][j]);
    for (int i = 0; i + 1 < rings - 1; ++i) {
      m.add_face(ring[i][j], ring[i + 1][j], ring[i + 1][k]);
      m.add_face(ring[i][j], ring[i + 1][k], ring[i][k]);
    }
  }
  return m;
}

// A closed surface: an octahedron with one vertex pulled far out.
Mesh3 spiky_octahedron() {
  Mesh3 m;
  const auto a = m.add_vertex(Point3(1, 0, 0)), b = m.add_vertex(Point3(-1, 0, 0)), c = m.add_vertex(Point3(0, 1, 0)),
             d = m.add_vertex(Point3(0, -1, 0)), e = m.add_vertex(Point3(0, 0, 4)), f = m.add_vertex(Point3(0, 0, -1));
  m.add_face(a, c, e); m.add_face(c, b, e); m.add_face(b, d, e); m.add_face(d, a, e);
  m.add_face(c, a, f); m.add_face(b, c, f); m.add_face(d, b, f); m.add_face(a, d, f);
  return m;
}

// The regions of one face, for every admissible triple of crossing counts up to 7,
// with the boundary points on a circle and the arcs as straight chords: the arcs
// do not cross, every region is a counterclockwise convex polygon, the regions'
// areas sum to the polygon's, each boundary piece is in one region, and their
// number is one plus the number of arcs.
TEST(FaceArcs, RegionsOfEveryAdmissibleTripleTileTheFace) {
  using IT::internal::Face_arcs;
  std::size_t triples = 0;
  for (int a = 0; a <= 7; ++a)
    for (int b = 0; b <= 7; ++b)
      for (int c = 0; c <= 7; ++c) {
        const std::array<std::int64_t, 3> n{a, b, c};
        const int hi = (std::max)({a, b, c});
        if (hi <= a + b + c - hi && (a + b + c) % 2 != 0) {
          EXPECT_THROW(Face_arcs{n}, IT::Invalid_argument) << a << " " << b << " " << c;
          continue;
        }
        ++triples;
        const Face_arcs arcs(n);
        const std::int64_t N = arcs.boundary_size();
        const auto X = [&](std::int64_t p) { return std::cos(2 * M_PI * double(p) / double(N)); };
        const auto Y = [&](std::int64_t p) { return std::sin(2 * M_PI * double(p) / double(N)); };
        // Chords.
        std::vector<std::pair<std::int64_t, std::int64_t>> chords;
        for (std::int64_t p = 0; p < N; ++p)
          if (!arcs.is_corner(p)) {
            const std::int64_t q = arcs.partner(p);
            if (!arcs.is_corner(q)) {
              EXPECT_EQ(arcs.partner(q), p);
            }
            if (arcs.is_corner(q) || p < q) chords.emplace_back(p, q);
          }
        ASSERT_EQ(std::int64_t(chords.size()), arcs.number_of_arcs());
        for (std::size_t i = 0; i < chords.size(); ++i)
          for (std::size_t j = i + 1; j < chords.size(); ++j) {
            // Chords of a circle cross iff their ends interleave.
            const auto in = [&](std::int64_t x, std::int64_t lo, std::int64_t hi2) {
              const std::int64_t l = (std::min)(lo, hi2), h = (std::max)(lo, hi2);
              return x > l && x < h;
            };
            const auto [p, q] = chords[i];
            const auto [r, t] = chords[j];
            if (p == r || p == t || q == r || q == t) continue;
            EXPECT_EQ(in(r, p, q), in(t, p, q)) << "arcs cross in face " << a << " " << b << " " << c;
          }
        std::vector<std::int64_t> points, offsets, gap;
        arcs.regions(points, offsets, gap);
        EXPECT_EQ(std::int64_t(offsets.size()) - 1, 1 + arcs.number_of_arcs());
        EXPECT_EQ(std::int64_t(points.size()), N + 2 * arcs.number_of_arcs());  // each gap once, each arc twice
        double total = 0;
        for (std::size_t ri = 0; ri + 1 < offsets.size(); ++ri) {
          const std::vector<std::int64_t> r(points.begin() + offsets[ri], points.begin() + offsets[ri + 1]);
          ASSERT_GE(r.size(), 3u);
          double area = 0;
          for (std::size_t k = 0; k < r.size(); ++k) {
            const std::int64_t p = r[k], q = r[(k + 1) % r.size()], s2 = r[(k + 2) % r.size()];
            area += X(p) * Y(q) - X(q) * Y(p);
            // Convex: every turn is to the left.
            EXPECT_GT((X(q) - X(p)) * (Y(s2) - Y(q)) - (Y(q) - Y(p)) * (X(s2) - X(q)), 0);
          }
          total += area / 2;
        }
        EXPECT_NEAR(total, 0.5 * double(N) * std::sin(2 * M_PI / double(N)), 1e-12);
        for (const auto g : gap) EXPECT_GE(g, 0);
      }
  EXPECT_GT(triples, 100u);
}

// A vertex inserted 1.4e-6 from the diagonal AC of the unit square: flipping AC
// joins it to D across a nearly flat triangle, whose apex the rounded lengths
// place only to about eps L^2 / h. The plain flip formula is then off by far
// more than rounding; with integer coordinates the new edge is measured on the
// input. Oracle: the distance between the points in the plane.
TEST(CommonSubdivision, FlipOfANearlyFlatDiamondKeepsTheLengthMeasuredOnTheInput) {
  Mesh3 m;
  const auto a = m.add_vertex(Point3(0, 0, 0)), b = m.add_vertex(Point3(1, 0, 0)), c = m.add_vertex(Point3(1, 1, 0)),
             d = m.add_vertex(Point3(0, 1, 0));
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  const double off = 1e-6;
  const std::array<double, 3> by_corner{0.7 - off, 2 * off, 0.3 - off};  // of a, b, c: the point (0.3+off, 0.3-off)
  const Point3 v_point(0.3 + off, 0.3 - off, 0);
  const double expected = std::sqrt(CGAL::squared_distance(v_point, Point3(0, 1, 0)));

  const auto run = [&](auto& tri) {
    using T = std::decay_t<decltype(tri)>;
    typename T::Face_index f{};  // the face (a, b, c): the one without d
    for (const auto g : tri.faces()) {
      bool has_d = false;
      for (const auto h : {tri.halfedge(g), tri.next(tri.halfedge(g)), tri.prev(tri.halfedge(g))})
        has_d = has_d || tri.target(h).idx() == d.idx();
      if (!has_d) f = g;
    }
    const auto h0 = tri.halfedge(f);
    const std::array<double, 3> bary{by_corner[tri.source(h0).idx()], by_corner[tri.target(h0).idx()],
                                     by_corner[tri.target(tri.next(h0)).idx()]};
    const auto v = tri.insert_in_face(f, bary);
    typename T::Edge_index ac{};
    for (const auto e : tri.edges()) {
      const auto s = tri.source(tri.halfedge(e)).idx(), t = tri.target(tri.halfedge(e)).idx();
      if ((s == a.idx() && t == c.idx()) || (s == c.idx() && t == a.idx())) ac = e;
    }
    EXPECT_EQ(tri.flip(ac), IT::Flip_status::flipped);
    const auto vd = tri.halfedge(ac);
    EXPECT_TRUE((tri.source(vd) == v && tri.target(vd).idx() == d.idx()) ||
                (tri.target(vd) == v && tri.source(vd).idx() == d.idx()));
    return std::abs(tri.length(ac) - expected) / expected;
  };
  IT::Intrinsic_triangulation<> plain(m);
  const double plain_error = run(plain);
  Tri tri(m);
  const double error = run(tri);
  std::cout << "[nearly flat flip] relative length error: flip formula " << plain_error << ", measured on the input "
            << error << std::endl;
  EXPECT_GT(plain_error, 1e-12) << "the diamond should be ill-conditioned for the flip formula";
  EXPECT_LT(error, 1e-14) << "plain formula error " << plain_error;
  const auto r = check_common_subdivision(tri, m, 1e-13);
  EXPECT_TRUE(r.problems.empty()) << r.problems;
}

TEST(CommonSubdivision, UnflippedTriangulationReproducesTheInput) {
  const Mesh3 m = spiky_octahedron();
  const Tri tri(m);
  const Sub sub = IT::make_common_subdivision(tri);
  EXPECT_EQ(sub.number_of_vertices(), m.number_of_vertices());
  EXPECT_EQ(sub.number_of_edges(), m.number_of_edges());
  EXPECT_EQ(sub.number_of_faces(), m.number_of_faces());
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    EXPECT_EQ(sub.input_face(f).idx(), sub.intrinsic_face(f).idx());
    EXPECT_EQ(sub.face_vertices(f).size(), 3u);
  }
  const auto r = check_common_subdivision(tri, m);
  EXPECT_TRUE(r.problems.empty()) << r.problems;
}

TEST(CommonSubdivision, FlatCountsEqualExactArrangementOverlayAfterFlips) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Mesh3 m = flat_fan_mesh(seed, 40 + 20 * int(seed));
    Tri tri(m);
    const std::size_t flips = tri.flip_to_Delaunay();
    EXPECT_GT(flips, 0u);
    const auto r = check_common_subdivision(tri, m);
    EXPECT_TRUE(r.problems.empty()) << "seed " << seed << ":" << r.problems;
    const Overlay_counts o = arrangement_overlay(tri, m);
    EXPECT_EQ(r.counts.vertices, o.vertices) << "seed " << seed;
    EXPECT_EQ(r.counts.edges, o.edges) << "seed " << seed;
    EXPECT_EQ(r.counts.faces, o.bounded_faces) << "seed " << seed;
  }
}

TEST(CommonSubdivision, ClosedSurfaceAfterFlipsAndInsertionsKeepsEveryInvariant) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Mesh3 m = bumpy_sphere(seed);
    Tri tri(m);
    EXPECT_GT(tri.flip_to_Delaunay(), 0u);
    auto r = check_common_subdivision(tri, m);
    EXPECT_TRUE(r.problems.empty()) << "seed " << seed << ":" << r.problems;
    EXPECT_EQ(r.euler, 2);
    // Insert vertices in faces and on edges, flip again: still consistent.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.2, 0.8);
    for (int i = 0; i < 10; ++i) {
      try {
        if (i % 2 == 0) tri.insert_in_face(IT::Face_index(IT::size_type(i)), {u(rng), u(rng), u(rng)});
        else tri.split_edge(tri.halfedge(IT::Edge_index(IT::size_type(3 * i))), u(rng));
      } catch (const IT::Invalid_argument&) {
      }
    }
    EXPECT_GT(tri.number_of_vertices(), m.number_of_vertices());
    tri.flip_to_Delaunay();
    r = check_common_subdivision(tri, m);
    EXPECT_TRUE(r.problems.empty()) << "seed " << seed << " after insertions:" << r.problems;
  }
}

TEST(CommonSubdivision, FlatCountsEqualExactArrangementOverlayAfterInsertions) {
  const Mesh3 m = flat_fan_mesh(21, 80);
  Tri tri(m);
  tri.flip_to_Delaunay();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  for (int i = 0; i < 30; ++i) {
    try {
      if (i % 3 == 0) tri.insert_in_face(IT::Face_index(IT::size_type(i)), {u(rng), u(rng), u(rng)});
      else tri.split_edge(tri.halfedge(IT::Edge_index(IT::size_type(5 * i))), u(rng));  // interior or boundary
    } catch (const IT::Invalid_argument&) {
    }
  }
  tri.flip_to_Delaunay();
  EXPECT_GT(tri.number_of_vertices(), m.number_of_vertices() + 10);
  const auto r = check_common_subdivision(tri, m);
  EXPECT_TRUE(r.problems.empty()) << r.problems;
  const Overlay_counts o = arrangement_overlay(tri, m);
  EXPECT_EQ(r.counts.vertices, o.vertices);
  EXPECT_EQ(r.counts.edges, o.edges);
  EXPECT_EQ(r.counts.faces, o.bounded_faces);
}

// The progress callback sees the edges traced and the faces cut count up to
// the triangulation's edges and faces, at least once per 256 of them, and the
// subdivision is the same.
TEST(CommonSubdivision, ProgressCallbackCountsEveryEdgeAndFace) {
  const Mesh3 m = bumpy_sphere(2, 24, 36);
  Tri tri(m);
  tri.flip_to_Delaunay();
  const Sub plain = IT::make_common_subdivision(tri);
  std::vector<IT::Common_subdivision_progress> calls;
  const Sub sub = IT::make_common_subdivision(
      tri, IT::parameters::progress([&](const IT::Common_subdivision_progress& p) { calls.push_back(p); }));
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls.front().edges_traced, 0u);
  EXPECT_EQ(calls.front().faces_done, 0u);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].edges, std::size_t(tri.number_of_edges()));
    EXPECT_EQ(calls[i].faces, std::size_t(tri.number_of_faces()));
    if (i == 0) continue;
    EXPECT_GE(calls[i].edges_traced, calls[i - 1].edges_traced);
    EXPECT_GE(calls[i].faces_done, calls[i - 1].faces_done);
    EXPECT_TRUE(calls[i].faces_done == 0 || calls[i].edges_traced == calls[i].edges) << "edges first";
  }
  EXPECT_EQ(calls.back().edges_traced, std::size_t(tri.number_of_edges()));
  EXPECT_EQ(calls.back().faces_done, std::size_t(tri.number_of_faces()));
  EXPECT_GE(calls.size(), 2 + std::size_t(tri.number_of_edges()) / 256 + std::size_t(tri.number_of_faces()) / 256);
  EXPECT_EQ(sub.number_of_vertices(), plain.number_of_vertices());
  EXPECT_EQ(sub.number_of_edges(), plain.number_of_edges());
  EXPECT_EQ(sub.number_of_faces(), plain.number_of_faces());
}

TEST(CommonSubdivision, InputTracesCrossTheIntrinsicEdgesTheirTracesName) {
  const Mesh3 m = flat_fan_mesh(11, 80);
  Tri tri(m);
  tri.flip_to_Delaunay();
  const Sub sub = IT::make_common_subdivision(tri);
  const auto traces = IT::trace_input_halfedges(tri, sub);
  const auto& corr = tri.correspondence();
  std::size_t checked = 0;
  for (const auto a : corr.input().halfedges()) {
    for (const auto& p : traces[a.idx()].points) {
      if (p.kind != IT::Input_trace_point<double>::Kind::crossing) continue;
      // The intrinsic trace of the crossed halfedge names this input halfedge, oriented
      // right to left across it, at the same parameters.
      const auto tr = corr.trace(tri, p.intrinsic_halfedge);
      bool found = false;
      for (const auto& x : tr.crossings)
        if (x.input_halfedge == IT::Delta_complex::opposite(a) && std::abs(x.t_intrinsic - p.t_intrinsic) < 1e-12 &&
            std::abs(x.t_input - (1 - p.t_input)) < 1e-12)
          found = true;
      EXPECT_TRUE(found);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
}

TEST(CommonSubdivision, ToIntrinsicInvertsToInput) {
  const Mesh3 m = bumpy_sphere(9);
  Tri tri(m);
  tri.flip_to_Delaunay();
  const Sub sub = IT::make_common_subdivision(tri);
  const auto& corr = tri.correspondence();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.01, 1);
  for (const auto F : corr.input().faces()) {
    for (int i = 0; i < 20; ++i) {
      const std::array<double, 3> b{u(rng), u(rng), u(rng)};
      const double s = b[0] + b[1] + b[2];
      const auto li = IT::to_intrinsic(sub, F, b);
      ASSERT_TRUE(li.is_face());
      const auto back = corr.to_input(tri, li.face, li.barycentric);
      // Compare as 3D points.
      const auto P = [&](const IT::Input_location<double>& l) {
        const auto& in = corr.input();
        const auto X = [&](IT::Vertex_index v) { return m.point(Mesh3::Vertex_index(v.idx())); };
        if (l.is_vertex()) return X(l.vertex);
        if (l.is_edge()) return X(in.source(l.halfedge)) + (X(in.target(l.halfedge)) - X(in.source(l.halfedge))) * l.t;
        const auto h0 = in.halfedge(l.face), h1 = in.next(h0);
        return X(in.source(h0)) + (X(in.target(h0)) - X(in.source(h0))) * l.barycentric[1] +
               (X(in.target(h1)) - X(in.source(h0))) * l.barycentric[2];
      };
      const auto expected = P(IT::Input_location<double>::in_face(F, {b[0] / s, b[1] / s, b[2] / s}));
      EXPECT_LT(std::sqrt(CGAL::squared_distance(P(back), expected)), 1e-9);
    }
  }
}

TEST(FunctionTransfer, SubdivisionMassMatricesEqualBothGalerkinMatrices) {
  const Mesh3 m = bumpy_sphere(10);
  Tri tri(m);
  tri.flip_to_Delaunay();
  const Sub sub = IT::make_common_subdivision(tri);
  const IT::Function_transfer<Tri> transfer(tri, sub);
  const Eigen::MatrixXd Mi = Eigen::MatrixXd(transfer.intrinsic_mass_matrix());
  const Eigen::MatrixXd Gi = Eigen::MatrixXd(IT::Galerkin_mass_matrix(tri));
  EXPECT_LT((Mi - Gi).norm(), 1e-9 * Gi.norm());
  const IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits> input(m);
  const Eigen::MatrixXd M0 = Eigen::MatrixXd(transfer.input_mass_matrix());
  const Eigen::MatrixXd G0 = Eigen::MatrixXd(IT::Galerkin_mass_matrix(input));
  EXPECT_LT((M0 - G0).norm(), 1e-9 * G0.norm());
}

TEST(FunctionTransfer, LinearFunctionsOfAFlatMeshTransferExactly) {
  const Mesh3 m = flat_fan_mesh(3, 60);
  Tri tri(m);
  tri.flip_to_Delaunay();
  const Sub sub = IT::make_common_subdivision(tri);
  const IT::Function_transfer<Tri> transfer(tri, sub);
  // f = 2x - 3y + 1 is linear: both piecewise-linear spaces contain it.
  Eigen::VectorXd f(m.number_of_vertices());
  for (const auto v : vertices(m)) f[v.idx()] = 2 * m.point(v).x() - 3 * m.point(v).y() + 1;
  const Eigen::VectorXd u = transfer.L2_to_intrinsic(f);
  const Eigen::VectorXd s = transfer.sample_to_intrinsic(f);
  EXPECT_LT((u - s).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT((transfer.L2_to_input(u) - f).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT((transfer.interpolate_to_input(u) - f).lpNorm<Eigen::Infinity>(), 1e-9);
  // Both interpolants agree on the subdivision vertices.
  EXPECT_LT((transfer.intrinsic_on_subdivision(u) - transfer.input_on_subdivision(f)).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(FunctionTransfer, L2TransferIsTheMassWeightedProjection) {
  // For a non-linear input function, the L2 transfer u satisfies M_i u = B f:
  // its residual against every intrinsic hat function vanishes.
  const Mesh3 m = bumpy_sphere(11);
  Tri tri(m);
  tri.flip_to_Delaunay();
  const Sub sub = IT::make_common_subdivision(tri);
  const IT::Function_transfer<Tri> transfer(tri, sub);
  Eigen::VectorXd f(m.number_of_vertices());
  for (const auto v : vertices(m)) f[v.idx()] = std::sin(3 * m.point(v).x()) + m.point(v).z() * m.point(v).z();
  const Eigen::VectorXd u = transfer.L2_to_intrinsic(f);
  const Eigen::VectorXd residual = IT::Galerkin_mass_matrix(tri) * u - transfer.mixed_mass_matrix() * f;
  EXPECT_LT(residual.norm(), 1e-10 * (transfer.mixed_mass_matrix() * f).norm());
}

TEST(CommonSubdivision, BadFunctionTransferSizesThrow) {
  const Mesh3 m = spiky_octahedron();
  const Tri tri(m);
  const Sub sub = IT::make_common_subdivision(tri);
  const IT::Function_transfer<Tri> transfer(tri, sub);
  EXPECT_THROW(transfer.L2_to_intrinsic(Eigen::VectorXd::Zero(2)), IT::Invalid_argument);
  EXPECT_THROW(IT::to_intrinsic(sub, IT::Face_index(1000), {1.0, 1.0, 1.0}), IT::Invalid_argument);
}

// A flat grid of unit squares, each cut by the diagonal from its lower left corner.
Mesh3 diagonal_grid(int n) {
  Mesh3 m;
  std::vector<Mesh3::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(m.add_vertex(Point3(i, j, 0)));
  const auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// Points exactly on input edges: the midpoint of a flipped square diagonal (a
// split where the intrinsic edge crosses the other diagonal) and a point of the
// median from a corner of a half square (an insertion on the fan arc of the
// input diagonal). Each new vertex must be located on the input edge, else the
// subdivision has several crossings at one point; the exact overlay of both
// edge sets is the oracle.
TEST(CommonSubdivision, PointsOnInputEdgesAreLocatedOnThemAndKeepTheExactOverlay) {
  const Mesh3 m = diagonal_grid(4);
  Tri tri(m);
  const auto& corr = tri.correspondence();
  std::vector<IT::Edge_index> diagonals;
  for (const auto e : tri.edges())
    if (!tri.is_boundary(e) && tri.can_flip(e)) {
      const auto p = m.point(Mesh3::Vertex_index(tri.source(tri.halfedge(e)).idx()));
      const auto q = m.point(Mesh3::Vertex_index(tri.target(tri.halfedge(e)).idx()));
      if (p.x() != q.x() && p.y() != q.y()) diagonals.push_back(e);
    }
  ASSERT_EQ(diagonals.size(), 16u);
  for (const auto e : diagonals) tri.flip(e);
  std::size_t on_edges = 0;
  // Split every other flipped diagonal at its midpoint: the input diagonal's crossing.
  for (std::size_t k = 0; k < diagonals.size(); k += 2) {
    ASSERT_EQ(corr.normal_coordinate(diagonals[k]), 1);
    const auto v = tri.split_edge(tri.halfedge(diagonals[k]), 0.5);
    EXPECT_TRUE(corr.vertex_location(v).is_edge()) << "split " << k;
    on_edges += corr.vertex_location(v).is_edge();
  }
  // In the other squares, a point of the input diagonal inside each half square:
  // the corner opposite the flipped diagonal weighted 1/2, the others 1/4.
  std::vector<std::pair<IT::Face_index, int>> targets;
  for (const auto f : tri.faces()) {
    const auto h0 = tri.halfedge(f);
    const std::array<IT::Halfedge_index, 3> hs{h0, tri.next(h0), tri.prev(h0)};
    int crossed = -1, shared = 0;
    for (int k = 0; k < 3; ++k) {
      const auto n = corr.normal_coordinate(tri.edge(hs[k]));
      if (n == 1) crossed = k;
      shared += n < 0;
    }
    if (crossed >= 0 && shared == 2) targets.emplace_back(f, (crossed + 2) % 3);  // corner opposite side `crossed`
  }
  ASSERT_EQ(targets.size(), 16u);
  for (const auto& [f, corner] : targets) {
    std::array<double, 3> b{0.25, 0.25, 0.25};
    b[std::size_t(corner)] = 0.5;
    const auto v = tri.insert_in_face(f, b);
    EXPECT_TRUE(corr.vertex_location(v).is_edge()) << "insertion in face " << f.idx();
    on_edges += corr.vertex_location(v).is_edge();
  }
  EXPECT_EQ(on_edges, 24u);
  const auto check = [&](const char* when) {
    EXPECT_EQ(IT::check_validity(tri), "") << when;
    const auto r = check_common_subdivision(tri, m);
    EXPECT_TRUE(r.problems.empty()) << when << ":" << r.problems;
    const Overlay_counts o = arrangement_overlay(tri, m);
    EXPECT_EQ(r.counts.vertices, o.vertices) << when;
    EXPECT_EQ(r.counts.edges, o.edges) << when;
    EXPECT_EQ(r.counts.faces, o.bounded_faces) << when;
  };
  check("after the insertions");
  tri.flip_to_Delaunay();
  check("after flipping to Delaunay");
}

} // namespace
