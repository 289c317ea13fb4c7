// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Accuracy of intrinsic simplification, for the table of doc/simplification.md:
// the first ten nonzero eigenvalues of L x = lambda M x (cotan Laplacian,
// lumped mass) and heat-method geodesic distances from one vertex, on the
// input (its intrinsic Delaunay triangulation) and on coarse triangulations
// at several levels, the coarse distances prolonged to the input vertices.
//
//   simplification_accuracy MESH [LEVEL ...]
//
// LEVEL: a number of vertices to keep (default 10000 3000 1000 300). The
// source of the distances is vertex 0, constrained so that every level keeps it.
// Eigenvalues: block shift-invert subspace iteration with Eigen's
// SimplicialLDLT (Eigen has no sparse eigensolver), 16 vectors, until the
// eleven smallest Ritz values are stable to 1e-10 relative.
// Heat method (Crane, Weischedel and Wardetzky 2013) from lengths only:
// gradients and divergences per face from its 2D layout.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::Tracked_points>;
using SpMat = Eigen::SparseMatrix<double>;

namespace {

// Live vertices numbered 0..n-1 in index order (the numbering of prolongation_matrix()).
std::vector<Eigen::Index> live_numbering(const Tri& t) {
  std::vector<Eigen::Index> col(t.complex().vertex_capacity(), -1);
  Eigen::Index k = 0;
  for (const IT::Vertex_index v : t.vertices()) col[v.idx()] = k++;
  return col;
}

SpMat compact(const SpMat& A, const std::vector<Eigen::Index>& col, Eigen::Index n) {
  std::vector<Eigen::Triplet<double>> trip;
  for (Eigen::Index k = 0; k < A.outerSize(); ++k)
    for (SpMat::InnerIterator it(A, k); it; ++it)
      trip.emplace_back(col[it.row()], col[it.col()], it.value());
  SpMat B(n, n);
  B.setFromTriplets(trip.begin(), trip.end());
  return B;
}

// The smallest `count` eigenvalues of L x = lambda M x (L symmetric PSD, M diagonal positive).
std::vector<double> smallest_eigenvalues(const SpMat& L, const SpMat& M, int count) {
  const Eigen::Index n = L.rows();
  const int block = (std::min<int>)(int(n), count + 6);
  const double shift = -1e-6 * (L.diagonal().sum() / M.diagonal().sum());
  const SpMat A = L - shift * M;
  Eigen::SimplicialLDLT<SpMat> solver(A);
  if (solver.info() != Eigen::Success) throw std::runtime_error("factorization failed");
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(n, block);
  std::vector<double> prev(count, 0.0), vals(count, 0.0);
  for (int it = 0; it < 500; ++it) {
    const Eigen::MatrixXd Y = solver.solve(M * X);
    const Eigen::MatrixXd a = Y.transpose() * (L * Y), b = Y.transpose() * (M * Y);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> small(0.5 * (a + a.transpose()),
                                                                   0.5 * (b + b.transpose()));
    X = Y * small.eigenvectors();
    for (int k = 0; k < count; ++k) vals[k] = small.eigenvalues()(k);
    bool done = it > 3;
    for (int k = 0; k < count; ++k)
      if (std::abs(vals[k] - prev[k]) > 1e-10 * (std::abs(vals[k]) + 1e-12)) done = false;
    prev = vals;
    if (done) break;
  }
  return vals;
}

// Heat-method distances from vertex `source` (compact numbering).
Eigen::VectorXd heat_distance(const Tri& t, const std::vector<Eigen::Index>& col, Eigen::Index n,
                              Eigen::Index source) {
  const SpMat L = compact(IT::cotan_Laplacian(t), col, n);
  const SpMat M = compact(IT::lumped_mass_matrix(t), col, n);
  double mean = 0;
  for (const IT::Edge_index e : t.edges()) mean += t.length(e);
  mean /= double(t.number_of_edges());
  const double time = mean * mean;
  Eigen::SimplicialLDLT<SpMat> heat(SpMat(M + time * L));
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  delta(source) = 1;
  const Eigen::VectorXd u = heat.solve(delta);
  // Normalized negative gradient per face, and its divergence at the corners.
  Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
  for (const IT::Face_index f : t.faces()) {
    const auto p = t.layout_face(f);  // corners: source(h), target(h), target(next(h))
    const IT::Halfedge_index h = t.halfedge(f);
    const Eigen::Index c[3] = {col[t.source(h).idx()], col[t.target(h).idx()], col[t.target(t.next(h)).idx()]};
    double px[3], py[3];
    for (int k = 0; k < 3; ++k) { px[k] = p[k].x(); py[k] = p[k].y(); }
    const double area2 = (px[1] - px[0]) * (py[2] - py[0]) - (py[1] - py[0]) * (px[2] - px[0]);
    double gx = 0, gy = 0;
    for (int k = 0; k < 3; ++k) {
      // Edge opposite corner k, counterclockwise, turned by +90 degrees.
      const double ex = px[(k + 2) % 3] - px[(k + 1) % 3], ey = py[(k + 2) % 3] - py[(k + 1) % 3];
      gx += u(c[k]) * -ey;
      gy += u(c[k]) * ex;
    }
    gx /= area2;
    gy /= area2;
    const double g = std::hypot(gx, gy);
    if (!(g > 0)) continue;
    const double Xx = -gx / g, Xy = -gy / g;
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const double e1x = px[k1] - px[k], e1y = py[k1] - py[k], e2x = px[k2] - px[k], e2y = py[k2] - py[k];
      // Cotangents of the angles at k2 (opposite e1) and at k1 (opposite e2).
      const auto cot = [&](int at, int a, int b) {
        const double ax = px[a] - px[at], ay = py[a] - py[at], bx = px[b] - px[at], by = py[b] - py[at];
        return (ax * bx + ay * by) / std::abs(ax * by - ay * bx);
      };
      div(c[k]) += 0.5 * (cot(k2, k, k1) * (e1x * Xx + e1y * Xy) + cot(k1, k, k2) * (e2x * Xx + e2y * Xy));
    }
  }
  // L phi = -div (L is the positive semidefinite Laplacian); a tiny mass term fixes the constant.
  Eigen::SimplicialLDLT<SpMat> poisson(SpMat(L + 1e-12 * M));
  Eigen::VectorXd phi = poisson.solve(-div);
  phi.array() -= phi(source);
  if (phi.sum() < 0) phi = -phi;
  return phi;
}

} // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << "usage: simplification_accuracy MESH [LEVEL ...]\n";
      return 2;
    }
    std::vector<std::size_t> levels;
    for (int i = 2; i < argc; ++i) levels.push_back(std::stoul(argv[i]));
    if (levels.empty()) levels = {10000, 3000, 1000, 300};
    Mesh mesh;
    IT::read_surface_mesh(argv[1], mesh);
    Tri input(mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    if (!input.is_valid()) input.mollify();
    input.flip_to_Delaunay();
    const std::size_t n = input.number_of_vertices();
    const auto col_in = live_numbering(input);
    const SpMat L_in = compact(IT::cotan_Laplacian(input), col_in, Eigen::Index(n));
    const SpMat M_in = compact(IT::lumped_mass_matrix(input), col_in, Eigen::Index(n));
    const int count = 11;
    const std::vector<double> ev_in = smallest_eigenvalues(L_in, M_in, count);
    const Eigen::VectorXd d_in = heat_distance(input, col_in, Eigen::Index(n), 0);
    const double d_max = d_in.maxCoeff();

    std::printf("mesh %s: %zu vertices; eigenvalues lambda_1..lambda_10 of the input (intrinsic Delaunay):\n", argv[1],
                n);
    for (int k = 1; k < count; ++k) std::printf(" %.6g", ev_in[k]);
    std::printf("\n\n| vertices | relative error of lambda_1 .. lambda_10 (%%) | max | distance error mean / max (%% of max distance) |\n");
    std::printf("|---:|---|---:|---:|\n");
    for (const std::size_t level : levels) {
      if (level >= n) continue;
      Tri t = input;
      const std::vector<IT::Vertex_index> source{IT::Vertex_index(0)};  // kept: the heat method's source
      IT::simplify(t, IT::Simplification::Stop_at_vertex_count(level), IT::parameters::constrained_vertices(source));
      const auto col = live_numbering(t);
      const Eigen::Index m = Eigen::Index(t.number_of_vertices());
      const std::vector<double> ev = smallest_eigenvalues(compact(IT::cotan_Laplacian(t), col, m),
                                                          compact(IT::lumped_mass_matrix(t), col, m), count);
      const Eigen::VectorXd d = IT::prolongation_matrix(t) * heat_distance(t, col, m, col[0]);
      const double mean_err = (d - d_in).cwiseAbs().mean() / d_max, max_err = (d - d_in).cwiseAbs().maxCoeff() / d_max;
      std::printf("| %zu |", std::size_t(m));
      double worst = 0;
      for (int k = 1; k < count; ++k) {
        const double e = std::abs(ev[k] - ev_in[k]) / ev_in[k];
        worst = (std::max)(worst, e);
        std::printf(" %.2f", 100 * e);
      }
      std::printf(" | %.2f | %.2f / %.2f |\n", 100 * worst, 100 * mean_err, 100 * max_err);
      std::fflush(stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "simplification_accuracy: error: " << e.what() << "\n";
    return 1;
  }
}
