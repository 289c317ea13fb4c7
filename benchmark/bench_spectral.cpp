// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The spectral error of simplification (issue 22; the paper's evaluation):
// the first K non-zero eigenvalues of the lumped cotan Laplacian
// (L x = lambda M x, intrinsic Delaunay) of the simplified triangulation
// against those of the input, as the mean relative error, per cost, at the
// same vertex count.
//
//   bench_spectral [--eigenvalues K] [--costs LIST] MESH:TARGET ...
//
// MESH is a mesh file (any format read_surface_mesh() reads, or a name of
// CGAL's data set without extension). LIST is comma separated, among
// curvature, area, mixed:W, transport:W (Curvature_transport_cost(W)) and gh
// (CGAL's Garland-Heckbert edge collapse with plane quadrics, to the same
// vertex count on closed meshes: it stops at 3 (TARGET - chi) edges).
// Default: curvature,area,transport:0,gh. The input and every result are
// flipped to intrinsic Delaunay before their Laplacian is built. One line
// per mesh and cost: vertices, error (percent), time.

// GCC 12 reports a false -Wmaybe-uninitialized in Eigen's copy of the 4x4
// quadrics of CGAL's Garland-Heckbert policies, inlined into main().
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "bench_common.h"

#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
namespace S = IT::Simplification;
using namespace intrinsic_bench;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::No_correspondence>;

namespace {

// L and the diagonal of M on the live vertices.
void operators(const Tri& t, Eigen::SparseMatrix<double>& L, Eigen::VectorXd& M) {
  const Eigen::SparseMatrix<double> Lf = IT::cotan_Laplacian(t), Mf = IT::lumped_mass_matrix(t);
  std::vector<int> col(t.complex().vertex_capacity(), -1);
  int n = 0;
  for (const IT::Vertex_index v : t.vertices()) col[v.idx()] = n++;
  std::vector<Eigen::Triplet<double>> trip;
  for (int k = 0; k < Lf.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Lf, k); it; ++it)
      if (col[it.row()] >= 0 && col[it.col()] >= 0) trip.emplace_back(col[it.row()], col[it.col()], it.value());
  L.resize(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  M.resize(n);
  for (const IT::Vertex_index v : t.vertices()) M[col[v.idx()]] = Mf.coeff(v.idx(), v.idx());
}

// The smallest `count` eigenvalues of L x = lambda M x: dense for small
// systems, else shift-invert subspace iteration with Rayleigh-Ritz.
std::vector<double> smallest_eigenvalues(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& M, int count) {
  const Eigen::Index n = L.rows();
  const Eigen::VectorXd isq = M.cwiseSqrt().cwiseInverse();
  std::vector<double> out;
  if (n <= 2500) {
    const Eigen::MatrixXd B = isq.asDiagonal() * Eigen::MatrixXd(L) * isq.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(B, Eigen::EigenvaluesOnly);
    for (int i = 0; i < count && i < n; ++i) out.push_back(es.eigenvalues()[i]);
    return out;
  }
  const int p = count + 20;
  const double sigma = 1e-6 * (L.diagonal().array() / M.array()).mean();
  Eigen::SparseMatrix<double> A = L;
  for (Eigen::Index i = 0; i < n; ++i) A.coeffRef(i, i) += sigma * M[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  Eigen::MatrixXd X(n, p);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = g(rng);
  Eigen::VectorXd last = Eigen::VectorXd::Constant(count, -1);
  for (int it = 0; it < 300; ++it) {
    Eigen::MatrixXd Y = solver.solve(M.asDiagonal() * X);
    // M-orthonormal basis of Y, then Rayleigh-Ritz.
    const Eigen::MatrixXd G = Y.transpose() * M.asDiagonal() * Y;
    const Eigen::LLT<Eigen::MatrixXd> llt(G);
    Y = llt.matrixU().solve<Eigen::OnTheRight>(Y);
    const Eigen::MatrixXd H = Y.transpose() * (L * Y);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
    X = Y * es.eigenvectors();
    const Eigen::VectorXd now = es.eigenvalues().head(count);
    if (((now - last).array().abs() <= 1e-11 * now.array().abs().max(1e-12)).all()) break;
    last = now;
  }
  const Eigen::MatrixXd H = X.transpose() * (L * X), G = X.transpose() * M.asDiagonal() * X;
  for (int i = 0; i < count; ++i) out.push_back(H(i, i) / G(i, i));
  std::sort(out.begin(), out.end());
  return out;
}

// The first k eigenvalues above the zero ones (one per component).
std::vector<double> nonzero_spectrum(const Tri& t, int k) {
  Eigen::SparseMatrix<double> L;
  Eigen::VectorXd M;
  operators(t, L, M);
  std::vector<double> ev = smallest_eigenvalues(L, M, k + 8);
  const double scale = ev.back();
  std::vector<double> out;
  for (const double e : ev)
    if (e > 1e-8 * scale && int(out.size()) < k) out.push_back(e);
  return out;
}

double mean_relative_error(const std::vector<double>& a, const std::vector<double>& ref) {
  double s = 0;
  const std::size_t n = (std::min)(a.size(), ref.size());
  for (std::size_t i = 0; i < n; ++i) s += std::abs(a[i] - ref[i]) / ref[i];
  return n ? s / double(n) : 0.0;
}

Tri intrinsic_of(const Mesh& m) {
  Tri t(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  if (!t.is_valid()) t.mollify();
  t.flip_to_Delaunay();
  return t;
}

std::string mesh_path(const std::string& name) {
  if (std::filesystem::exists(name)) return name;
  return (std::filesystem::path(meshes_dir()) / (name + ".off")).string();
}

} // namespace

int main(int argc, char** argv) {
  int k = 30;
  std::vector<std::string> costs{"curvature", "area", "transport:0", "gh"};
  std::vector<std::pair<std::string, std::size_t>> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--eigenvalues" && i + 1 < argc) { k = std::stoi(argv[++i]); continue; }
    if (a == "--costs" && i + 1 < argc) {
      costs.clear();
      std::stringstream ss(argv[++i]);
      for (std::string c; std::getline(ss, c, ',');) costs.push_back(c);
      continue;
    }
    const auto colon = a.rfind(':');
    if (colon == std::string::npos) { std::fprintf(stderr, "expected MESH:TARGET, got %s\n", a.c_str()); return 2; }
    meshes.emplace_back(a.substr(0, colon), std::stoul(a.substr(colon + 1)));
  }
  for (const auto& [name, target] : meshes) {
    const Mesh m = read_mesh_file(mesh_path(name));
    const Tri input = intrinsic_of(m);
    Stopwatch w0;
    const std::vector<double> ref = nonzero_spectrum(input, k);
    std::printf("%s: %zu vertices, reference spectrum %.0f ms\n", name.c_str(), std::size_t(input.number_of_vertices()),
                w0.wall_ms());
    const long chi = long(input.number_of_vertices()) - long(input.number_of_edges()) + long(input.number_of_faces());
    for (const std::string& c : costs) {
      Stopwatch w;
      std::size_t vertices = 0;
      std::vector<double> ev;
      if (c == "gh") {
        Mesh g = m;
        namespace SMS = CGAL::Surface_mesh_simplification;
        SMS::GarlandHeckbert_plane_policies<Mesh, Kernel> gh(g);
        SMS::Count_stop_predicate<Mesh> stop(std::size_t((std::max)(4L, 3 * (long(target) - chi) + 1)));
        SMS::edge_collapse(g, stop, CGAL::parameters::get_cost(gh.get_cost()).get_placement(gh.get_placement()));
        g.collect_garbage();
        const Tri t = intrinsic_of(g);
        vertices = t.number_of_vertices();
        ev = nonzero_spectrum(t, k);
      } else {
        Tri t = input;
        const S::Stop_at_vertex_count stop(target);
        if (c == "curvature") IT::simplify(t, stop, IT::parameters::get_cost(S::Curvature_cost{}));
        else if (c == "area") IT::simplify(t, stop, IT::parameters::get_cost(S::Area_cost{}));
        else if (c.rfind("mixed:", 0) == 0)
          IT::simplify(t, stop, IT::parameters::get_cost(S::Mixed_cost<>(std::stod(c.substr(6)))));
        else if (c.rfind("transport:", 0) == 0)
          IT::simplify(t, stop, IT::parameters::get_cost(S::Curvature_transport_cost(std::stod(c.substr(10)))));
        else { std::fprintf(stderr, "unknown cost %s\n", c.c_str()); return 2; }
        t.flip_to_Delaunay();
        vertices = t.number_of_vertices();
        ev = nonzero_spectrum(t, k);
      }
      std::printf("  %-14s %7zu vertices  spectral error %7.3f %%  (%.0f ms)\n", c.c_str(), vertices,
                  100 * mean_relative_error(ev, ref), w.wall_ms());
      std::fflush(stdout);
    }
  }
  return 0;
}
