// A multigrid Poisson solver on a surface mesh through a hierarchy of
// intrinsic simplifications (Liu et al. 2023, section 7): the levels of one
// simplification give the prolongations, the coarse operators are Galerkin
// products P^T A P, and a V-cycle with Gauss-Seidel smoothing solves the
// screened Poisson equation (L + eps M) x = M f on the input's intrinsic
// Delaunay triangulation. It prints the residual per cycle and the time
// against Eigen's sparse Cholesky and incomplete-Cholesky conjugate gradients,
// and checks that the cycles converge to the direct solution.
//
// Usage: multigrid_poisson [MESH] [COARSEST]  (default: an ellipsoid, an
// icosahedron after five Loop subdivisions, 10242 vertices; coarsest level 400
// vertices). On the default the cycles must reduce the residual at least
// twofold each; on a given mesh they must converge.

#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Simplification_hierarchy.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::Tracked_points>;
using Sparse = Eigen::SparseMatrix<double>;
using Row_sparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The V-cycle's data: per level the operator (row-major, for Gauss-Seidel)
// and the prolongation from the level to the one before (none at level 0).
struct Multigrid {
  std::vector<Row_sparse> A;
  std::vector<Sparse> P;  // P[k]: level k-1 x level k
  Eigen::SimplicialLDLT<Sparse> coarsest;

  // One Gauss-Seidel sweep, forward or backward (the pair keeps the cycle symmetric).
  static void smooth(const Row_sparse& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool forward) {
    const Eigen::Index n = A.rows();
    for (Eigen::Index s = 0; s < n; ++s) {
      const Eigen::Index i = forward ? s : n - 1 - s;
      double sum = b[i], diagonal = 0;
      for (Row_sparse::InnerIterator it(A, i); it; ++it) {
        if (it.col() == i) diagonal = it.value();
        else sum -= it.value() * x[it.col()];
      }
      x[i] = sum / diagonal;
    }
  }
  void cycle(std::size_t k, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    if (k + 1 == A.size()) {
      x = coarsest.solve(b);
      return;
    }
    for (int s = 0; s < 2; ++s) smooth(A[k], b, x, true);
    const Eigen::VectorXd r = b - A[k] * x;
    Eigen::VectorXd coarse = Eigen::VectorXd::Zero(A[k + 1].rows());
    cycle(k + 1, P[k + 1].transpose() * r, coarse);
    x += P[k + 1] * coarse;
    for (int s = 0; s < 2; ++s) smooth(A[k], b, x, false);
  }
};

int main(int argc, char** argv) {
  try {
    Mesh mesh;
    std::string name;
    const bool default_input = argc < 2;
    if (!default_input) {
      name = argv[1];
      mesh = IT::load_surface_mesh(name);
    } else {
      name = "ellipsoid (icosahedron, 5 Loop subdivisions)";
      CGAL::make_icosahedron(mesh, CGAL::Epick::Point_3(0, 0, 0), 1.0);
      CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(5));
      for (const Mesh::Vertex_index v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        const double r = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
        mesh.point(v) = CGAL::Epick::Point_3(2 * p.x() / r, p.y() / r, 0.5 * p.z() / r);
      }
    }
    const std::size_t coarsest = argc > 2 ? std::stoul(argv[2]) : 400;
    const std::size_t n = mesh.number_of_vertices();

    // The fine system on the input's intrinsic Delaunay triangulation (its vertices are the input's).
    Tri fine(mesh);
    fine.flip_to_Delaunay();
    const Sparse L = IT::cotan_Laplacian(fine), M = IT::lumped_mass_matrix(fine);
    const double area = M.sum(), eps = 1e-3 * double(n) / area;  // a weak screening, relative to the mesh size
    const Sparse A0 = L + eps * M;
    Eigen::VectorXd f(static_cast<Eigen::Index>(n));
    for (const Mesh::Vertex_index v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      f[Eigen::Index(v.idx())] = std::sin(3 * p.x()) + p.y() * p.z();
    }
    const Eigen::VectorXd b = M * f;

    // The hierarchy: every level a quarter of the one before, down to `coarsest`.
    const auto t_hierarchy = Clock::now();
    std::vector<std::size_t> counts;
    for (std::size_t c = n / 4; c >= coarsest; c /= 4) counts.push_back(c);
    if (counts.empty()) counts.push_back(coarsest < n ? coarsest : n / 2);
    Tri coarse(mesh);
    const IT::Simplification_hierarchy h = IT::simplify_hierarchy(coarse, counts);
    const double ms_hierarchy = ms_since(t_hierarchy);

    const auto t_setup = Clock::now();
    Multigrid mg;
    mg.A.push_back(Row_sparse(A0));
    mg.P.push_back(Sparse());
    Sparse Ak = A0;
    for (const IT::Simplification_level& level : h.levels) {
      Ak = Sparse(level.to_finer.transpose() * Ak * level.to_finer);
      mg.A.push_back(Row_sparse(Ak));
      mg.P.push_back(level.to_finer);
    }
    mg.coarsest.compute(Ak);
    const double ms_setup = ms_since(t_setup);

    std::printf("%s: %zu vertices, levels", name.c_str(), n);
    for (const IT::Simplification_level& level : h.levels) std::printf(" %zu", level.vertices.size());
    std::printf("\n");

    const double b_norm = b.norm();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    std::vector<double> residual{1.0};
    const auto t_cycles = Clock::now();
    while (residual.back() > 1e-10 && residual.size() <= 100) {
      mg.cycle(0, b, x);
      residual.push_back((b - A0 * x).norm() / b_norm);
    }
    const double ms_cycles = ms_since(t_cycles);
    std::printf("relative residual per V-cycle:");
    for (std::size_t c = 1; c < residual.size(); ++c) std::printf(" %.2e", residual[c]);
    std::printf("\n");

    const auto t_direct = Clock::now();
    Eigen::SimplicialLDLT<Sparse> direct(A0);
    const Eigen::VectorXd x_direct = direct.solve(b);
    const double ms_direct = ms_since(t_direct);

    const auto t_cg = Clock::now();
    Eigen::ConjugateGradient<Sparse, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
    cg.setTolerance(1e-10);
    cg.setMaxIterations(20000);
    cg.compute(A0);
    const Eigen::VectorXd x_cg = cg.solve(b);
    const double ms_cg = ms_since(t_cg);

    const std::size_t cycles = residual.size() - 1;
    const double rate = std::pow(residual.back(), 1.0 / double(cycles));
    const double difference = (x - x_direct).norm() / x_direct.norm();
    std::printf("multigrid: %zu cycles to %.1e (mean reduction %.3f per cycle), hierarchy %.1f ms, Galerkin setup "
                "%.1f ms, cycles %.1f ms; relative difference to the direct solution %.1e\n",
                cycles, residual.back(), rate, ms_hierarchy, ms_setup, ms_cycles, difference);
    std::printf("Eigen SimplicialLDLT: %.1f ms; Eigen conjugate gradients (incomplete Cholesky): %ld iterations, "
                "%.1f ms, relative error %.1e\n",
                ms_direct, long(cg.iterations()), ms_cg, cg.error());

    if (!(residual.back() <= 1e-10) || (default_input && !(rate < 0.5)) || !(difference < 1e-7)) {
      std::printf("check FAILED\n");
      return 1;
    }
    std::printf("checks passed\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multigrid_poisson: error: %s\n", e.what());
    return 1;
  }
}
