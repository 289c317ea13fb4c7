// Builds the intrinsic triangulation of a Surface_mesh, flips it to the
// intrinsic Delaunay triangulation and solves a small Poisson problem with the
// intrinsic cotan Laplacian.
//
// Usage: delaunay_surface_mesh [mesh.off]   (default: a generated needle strip)

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/flip_to_Delaunay.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/SparseCholesky>

#include <iostream>

namespace IT = CGAL::Intrinsic_triangulations;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// A strip of long thin triangles: every interior diagonal is non-Delaunay.
static Mesh needle_strip(int n) {
  Mesh m;
  std::vector<Mesh::Vertex_index> bottom, top;
  for (int i = 0; i <= n; ++i) {
    bottom.push_back(m.add_vertex(Kernel::Point_3(i, 0, 0)));
    top.push_back(m.add_vertex(Kernel::Point_3(i + 0.5 * n, 0.05 * n, 0.01 * i * i)));
  }
  for (int i = 0; i < n; ++i) {
    m.add_face(bottom[i], bottom[i + 1], top[i]);
    m.add_face(bottom[i + 1], top[i + 1], top[i]);
  }
  return m;
}

int main(int argc, char** argv) {
  try {
    Mesh mesh;
    if (argc > 1) IT::read_surface_mesh(argv[1], mesh);
    else mesh = needle_strip(40);

    IT::Intrinsic_triangulation<> tri(mesh);  // default: exact predicates on double lengths
    const auto before = tri.number_of_non_Delaunay_edges();
    const std::size_t flips = IT::flip_to_Delaunay(tri);
    std::cout << "vertices " << tri.number_of_vertices() << ", faces " << tri.number_of_faces() << "\n"
              << "non-Delaunay edges: " << before << " before, " << tri.number_of_non_Delaunay_edges()
              << " after " << flips << " flips\n";

    // Poisson: (L + eps M) u = M f with f = 1 at vertex 0, screened to be well posed.
    const Eigen::SparseMatrix<double> L = IT::cotan_Laplacian(tri);
    const Eigen::SparseMatrix<double> M = IT::lumped_mass_matrix(tri);
    const Eigen::SparseMatrix<double> A = L + 1e-3 * M;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(A.rows());
    f[0] = 1.0;
    const Eigen::VectorXd u = solver.solve(M * f);
    std::cout << "Poisson solve: " << (solver.info() == Eigen::Success ? "ok" : "failed")
              << ", u(0) = " << u[0] << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "delaunay_surface_mesh: error: " << e.what() << "\n";
    return 1;
  }
}
