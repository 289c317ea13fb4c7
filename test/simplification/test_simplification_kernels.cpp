// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify() under each of the three traits classes, with Tracked_points and
// the prolongation: what each kernel computes exactly and what approximately
// (doc/simplification.md, section Kernels).
//
// Oracles independent of the simplifier: Gauss-Bonnet (the angle defects add
// up to 2 pi (V - E + F)), the traits' own predicates evaluated edge by edge
// and face by face, and on a flat mesh the plane itself: an edge of a coarse
// triangulation of a planar mesh whose removed vertices were flat is the
// segment between its endpoints, so its length is the distance of their input
// coordinates (to the last unit of its rounding with exact constructions,
// since the flattening factor of a flat vertex is 1), and the prolongation
// reproduces the coordinates (linear precision).

#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "support/prolongation_rows.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace S = IT::Simplification;
using Kernel = CGAL::Epick;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// A closed torus of n x m vertices with a radius that varies around the tube,
// so that its vertices carry positive and negative curvature of every size.
Mesh bumpy_torus(int n, int m) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double a = 2 * std::numbers::pi * i / n, b = 2 * std::numbers::pi * j / m;
      const double r = 0.8 + 0.25 * std::sin(3 * a + b);
      v.push_back(mesh.add_vertex(
          Kernel::Point_3((3 + r * std::cos(b)) * std::cos(a), (3 + r * std::cos(b)) * std::sin(a), r * std::sin(b))));
    }
  const auto at = [&](int i, int j) { return v[((i + n) % n) * m + (j + m) % m]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

// A planar n x n grid in z = 0, its interior vertices moved by multiples of
// 1/16 and its sides bent outwards by different multiples of 1/64, so that its
// boundary is strictly convex and no four vertices are cocircular by symmetry
// (exact ties are slow to decide for the exact kernel). Squared distances are
// exact in double: every kernel starts from the same lengths.
Mesh jittered_planar_grid(int n) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  const auto bend = [n](int k, int side) { return double(k * (n - 1 - k) * (side + 2 + k)) / 64; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double x = i, y = j;
      if (i > 0 && j > 0 && i < n - 1 && j < n - 1) {
        x += ((5 * i + 3 * j) % 7 - 3) / 16.0;
        y += ((2 * i + 5 * j) % 7 - 3) / 16.0;
      }
      if (j == 0) y -= bend(i, 0);
      if (j == n - 1) y += bend(i, 1);
      if (i == 0) x -= bend(j, 2);
      if (i == n - 1) x += bend(j, 3);
      v.push_back(mesh.add_vertex(Kernel::Point_3(x, y, 0)));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = v[j * n + i], b = v[j * n + i + 1], c = v[(j + 1) * n + i + 1], d = v[(j + 1) * n + i];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  return mesh;
}

// Nonnegative rows summing to 1, as many rows as input vertices and one column per coarse vertex.
template <class Tri>
std::string check_prolongation(const Tri& t, const Eigen::SparseMatrix<double>& P) {
  if (std::size_t(P.rows()) != t.correspondence().number_of_input_vertices())
    return "P has " + std::to_string(P.rows()) + " rows";
  if (std::size_t(P.cols()) != t.number_of_vertices()) return "P has " + std::to_string(P.cols()) + " columns";
  return intrinsic_test::check_prolongation(P);
}

template <class Traits>
class SimplificationKernels : public ::testing::Test {};

using All_traits =
    ::testing::Types<IT::Filtered_intrinsic_traits, IT::Double_intrinsic_traits, IT::Exact_intrinsic_traits<>>;

struct Traits_name {
  template <class Traits>
  static std::string GetName(int) {
    return Traits::name();
  }
};

TYPED_TEST_SUITE(SimplificationKernels, All_traits, Traits_name);

TYPED_TEST(SimplificationKernels, ClosedMeshReachesTheTargetValidAndDelaunayByTheTraitsPredicate) {
  using Traits = TypeParam;
  using Tri = IT::Intrinsic_triangulation<Traits, IT::Tracked_points>;
  const Mesh mesh = bumpy_torus(8, 6);  // 48 vertices
  Tri t(mesh);
  // Half of the vertices removed: beyond, the exact kernel takes seconds
  // (the lengths of scaled vertices are CORE expressions that nest deeper).
  const std::size_t target = 24;
  const IT::Simplification_result res = IT::simplify(t, S::Stop_at_vertex_count(target));
  EXPECT_EQ(t.number_of_vertices(), target);
  EXPECT_EQ(res.removed_vertices, mesh.number_of_vertices() - target);
  EXPECT_TRUE(t.is_valid());
  EXPECT_EQ(t.check_validity(), "");

  // Every face strictly triangular and, with exact predicates, every edge
  // Delaunay: both by the traits' predicate on the stored lengths, exact for
  // the filtered and the exact traits.
  for (const IT::Face_index f : t.faces()) {
    const auto l = t.side_lengths(f);
    EXPECT_TRUE(Traits::strict_triangle_inequality(l[0], l[1], l[2])) << "face " << f.idx();
  }
  if constexpr (Traits::has_exact_predicates) {
    for (const IT::Edge_index e : t.edges()) {
      const IT::Halfedge_index h = t.halfedge(e), o = t.opposite(h);
      EXPECT_NE(Traits::delaunay_sign(t.length(t.next(h)), t.length(t.prev(h)), t.length(h), t.length(t.next(o)),
                                      t.length(t.prev(o))),
                CGAL::NEGATIVE)
          << "edge " << e.idx();
    }
  }

  // The curvature removed vertices carried went to their neighbours: the
  // angle defects still add up to 2 pi times the Euler characteristic (0).
  double total_defect = 0;
  for (const IT::Vertex_index v : t.vertices()) total_defect += t.angle_defect(v);
  const long chi = long(t.number_of_vertices()) - long(t.number_of_edges()) + long(t.number_of_faces());
  EXPECT_EQ(chi, 0);
  EXPECT_NEAR(total_defect, 2 * std::numbers::pi * double(chi), 1e-9);

  EXPECT_EQ(check_prolongation(t, IT::prolongation_matrix(t)), "");
}

TYPED_TEST(SimplificationKernels, FlatGridKeepsThePlanarMetricAndProlongationReproducesIt) {
  using Traits = TypeParam;
  using FT = typename Traits::FT;
  using Tri = IT::Intrinsic_triangulation<Traits, IT::Tracked_points>;
  const int n = 4;
  const Mesh mesh = jittered_planar_grid(n);
  Tri t(mesh);
  std::vector<IT::Vertex_index> boundary;
  for (const IT::Vertex_index v : t.vertices())
    if (t.is_boundary(v)) boundary.push_back(v);
  ASSERT_EQ(boundary.size(), std::size_t(4 * (n - 1)));
  // Every interior vertex is flat (angle sum 2 pi) and is removed.
  const IT::Simplification_result res =
      IT::simplify(t, S::Stop_at_vertex_count(1), IT::parameters::constrained_vertices(boundary));
  EXPECT_EQ(res.removed_vertices, std::size_t((n - 2) * (n - 2)));
  EXPECT_EQ(t.number_of_vertices(), boundary.size());
  EXPECT_TRUE(t.is_valid());

  // Vertices keep their indices: coarse vertex i is input vertex i.
  const auto point = [&](IT::Vertex_index v) { return mesh.point(Mesh::Vertex_index(v.idx())); };
  for (const IT::Edge_index e : t.edges()) {
    const IT::Halfedge_index h = t.halfedge(e);
    const Kernel::Point_3 p = point(t.source(h)), q = point(t.target(h));
    const FT dx = Traits::from_double(p.x()) - Traits::from_double(q.x());
    const FT dy = Traits::from_double(p.y()) - Traits::from_double(q.y());
    const FT squared_distance = dx * dx + dy * dy;
    const double l = Traits::to_double(t.length(h)), d = std::sqrt(Traits::to_double(squared_distance));
    if constexpr (Traits::has_exact_constructions) {
      // A flat vertex gets the factor 1 (Newton stops at once), flips and
      // removals are exact: the coarse metric is the plane's.
      EXPECT_TRUE(t.length(h) * t.length(h) == squared_distance) << "edge " << e.idx() << ": " << l << " vs " << d;
    } else {
      // Rounded flips and removals: within rounding errors that accumulate.
      EXPECT_NEAR(l, d, 1e-12 * d) << "edge " << e.idx();
    }
  }

  // The tracked points, in double with every kernel: P reproduces the
  // input coordinates from the coarse vertices' (linear precision).
  const Eigen::SparseMatrix<double> P = IT::prolongation_matrix(t);
  ASSERT_EQ(check_prolongation(t, P), "");
  Eigen::MatrixXd coarse(P.cols(), 2), input(P.rows(), 2);
  Eigen::Index k = 0;
  for (const IT::Vertex_index v : t.vertices()) {
    coarse(k, 0) = point(v).x();
    coarse(k, 1) = point(v).y();
    ++k;
  }
  for (const Mesh::Vertex_index v : mesh.vertices()) {
    input(Eigen::Index(v.idx()), 0) = mesh.point(v).x();
    input(Eigen::Index(v.idx()), 1) = mesh.point(v).y();
  }
  EXPECT_LT((P * coarse - input).cwiseAbs().maxCoeff(), 1e-9);
}

} // namespace
