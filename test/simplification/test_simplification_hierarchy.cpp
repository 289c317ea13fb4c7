// Specification of simplify_hierarchy(): one simplification records levels of
// decreasing vertex counts, each with its prolongation to the input (as
// prolongation_matrix() of a separate simplification stopped at that count)
// and to the level before (the finer level's rows of it).

#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Simplification_hierarchy.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <gtest/gtest.h>

#include "support/generated_meshes.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::Tracked_points>;
using Row_sparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

Mesh subdivided_icosahedron(int rounds) {
  Mesh m;
  CGAL::make_icosahedron(m, CGAL::Epick::Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(rounds));
  return m;
}

// The largest |a - b| over the entries of two sparse matrices of the same size.
double largest_difference(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return HUGE_VAL;
  const Eigen::MatrixXd d = Eigen::MatrixXd(a) - Eigen::MatrixXd(b);
  return d.cwiseAbs().maxCoeff();
}

TEST(SimplificationHierarchy, LevelsHaveTheCountsAndTheProlongationsOfSeparateRunsStoppedThere) {
  const Mesh m = subdivided_icosahedron(3);  // 642 vertices
  const std::vector<std::size_t> counts{300, 120, 40};
  Tri t(m);
  const IT::Simplification_hierarchy h = IT::simplify_hierarchy(t, counts);
  ASSERT_EQ(h.levels.size(), counts.size());
  EXPECT_EQ(h.input_vertices, m.number_of_vertices());
  EXPECT_EQ(std::size_t(t.number_of_vertices()), counts.back());
  std::size_t removed = 0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const IT::Simplification_level& level = h.levels[k];
    EXPECT_EQ(level.vertices.size(), counts[k]);
    removed += level.removed_vertices;
    EXPECT_EQ(removed, m.number_of_vertices() - counts[k]);
    // The same simplification stopped at this count is in the state the level recorded.
    Tri separate(m);
    IT::simplify(separate, IT::Simplification::Stop_at_vertex_count(counts[k]));
    EXPECT_EQ(largest_difference(level.to_input, IT::prolongation_matrix(separate)), 0.0) << "level " << k;
    std::vector<IT::Vertex_index> live(separate.vertices().begin(), separate.vertices().end());
    EXPECT_EQ(level.vertices, live);
  }
  EXPECT_EQ(largest_difference(h.levels[0].to_finer, h.levels[0].to_input), 0.0);
}

TEST(SimplificationHierarchy, ToFinerIsTheFinerLevelsRowsOfToInput) {
  const Mesh m = subdivided_icosahedron(3);
  Tri t(m);
  const IT::Simplification_hierarchy h = IT::simplify_hierarchy(t, {200, 50});
  ASSERT_EQ(h.levels.size(), 2u);
  const IT::Simplification_level &fine = h.levels[0], &coarse = h.levels[1];
  ASSERT_EQ(coarse.to_finer.rows(), Eigen::Index(fine.vertices.size()));
  ASSERT_EQ(coarse.to_finer.cols(), Eigen::Index(coarse.vertices.size()));
  const Row_sparse by_rows = coarse.to_finer, input_rows = coarse.to_input;
  for (std::size_t r = 0; r < fine.vertices.size(); ++r) {
    double sum = 0;
    for (Row_sparse::InnerIterator it(by_rows, Eigen::Index(r)); it; ++it) {
      EXPECT_GE(it.value(), 0.0);
      EXPECT_EQ(it.value(), input_rows.coeff(Eigen::Index(fine.vertices[r].idx()), it.col()));
      sum += it.value();
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "row " << r;
  }
  // A vertex of both levels is interpolated by itself alone.
  for (std::size_t c = 0; c < coarse.vertices.size(); ++c) {
    const auto at = std::find(fine.vertices.begin(), fine.vertices.end(), coarse.vertices[c]);
    ASSERT_NE(at, fine.vertices.end());
    const Eigen::Index r = Eigen::Index(at - fine.vertices.begin());
    EXPECT_EQ(by_rows.row(r).nonZeros(), 1);
    EXPECT_EQ(by_rows.coeff(r, Eigen::Index(c)), 1.0);
  }
}

TEST(SimplificationHierarchy, OnAFlatDomainEveryLevelInterpolatesLinearFunctionsExactly) {
  // The boundary kept (constrained), the interior flat: the levels' metrics are the plane's, and barycentric
  // interpolation reproduces x and y from any coarser level to any finer one.
  const Mesh m = intrinsic_test::jittered_flat_grid<Mesh>(16, 1.0, 7, 0.3);
  std::vector<IT::Vertex_index> boundary;
  for (const Mesh::Vertex_index v : m.vertices())
    if (m.is_border(v)) boundary.push_back(IT::Vertex_index(IT::size_type(v.idx())));
  Tri t(m);
  const IT::Simplification_hierarchy h =
      IT::simplify_hierarchy(t, {150, 100, 70}, IT::parameters::constrained_vertices(boundary));
  ASSERT_EQ(h.levels.size(), 3u);
  const auto coordinates = [&](const std::vector<IT::Vertex_index>& vs, int axis) {
    Eigen::VectorXd x(Eigen::Index(vs.size()));
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const auto& p = m.point(Mesh::Vertex_index(vs[i].idx()));
      x[Eigen::Index(i)] = axis == 0 ? p.x() : p.y();
    }
    return x;
  };
  std::vector<IT::Vertex_index> all(m.number_of_vertices());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = IT::Vertex_index(IT::size_type(i));
  for (std::size_t k = 0; k < h.levels.size(); ++k) {
    const std::vector<IT::Vertex_index>& finer = k == 0 ? all : h.levels[k - 1].vertices;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::VectorXd coarse_x = coordinates(h.levels[k].vertices, axis);
      EXPECT_LT((h.levels[k].to_finer * coarse_x - coordinates(finer, axis)).cwiseAbs().maxCoeff(), 1e-9)
          << "level " << k << " axis " << axis;
      EXPECT_LT((h.levels[k].to_input * coarse_x - coordinates(all, axis)).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(SimplificationHierarchy, BadCountsAreRejected) {
  const Mesh m = subdivided_icosahedron(2);  // 162 vertices
  Tri t(m);
  EXPECT_THROW(IT::simplify_hierarchy(t, {}), IT::Invalid_argument);
  EXPECT_THROW(IT::simplify_hierarchy(t, {100, 100}), IT::Invalid_argument);
  EXPECT_THROW(IT::simplify_hierarchy(t, {100, 120}), IT::Invalid_argument);
  EXPECT_THROW(IT::simplify_hierarchy(t, {162}), IT::Invalid_argument);
  EXPECT_THROW(IT::simplify_hierarchy(t, {50, 0}), IT::Invalid_argument);
  EXPECT_EQ(std::size_t(t.number_of_vertices()), 162u);  // nothing was removed
}

} // namespace
