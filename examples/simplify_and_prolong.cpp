// Simplification with prolongation: a Surface_mesh's intrinsic triangulation
// is coarsened to N vertices by intrinsic vertex removals (the surface stays
// the same), Tracked_points keeping where every input vertex lies in the
// coarse triangulation; the prolongation matrix then carries a function
// given at the coarse vertices back to every input vertex.
//
// Usage: simplify_and_prolong [mesh.off [N]]   (default: data/cad_needles.off, 60)

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::Tracked_points>;

double total_curvature(const Tri& t) {
  double k = 0;
  for (const IT::Vertex_index v : t.vertices()) k += t.angle_defect(v);
  return k;
}

int main(int argc, char** argv) {
  const std::string filename = argc > 1 ? argv[1] : INTRINSIC_EXAMPLES_DATA_DIR "/cad_needles.off";
  const std::size_t target = argc > 2 ? std::stoul(argv[2]) : 60;
  try {
    const Mesh mesh = IT::load_surface_mesh(filename);
    Tri tri(mesh);
    const double curvature_before = total_curvature(tri);
    const IT::Simplification_result r = IT::simplify(tri, IT::Simplification::Stop_at_vertex_count(target));
    std::cout << filename << ": " << r.initial_vertices << " vertices simplified to " << r.vertices << " ("
              << r.skipped_vertices() << " skipped); total curvature " << curvature_before << " before, "
              << total_curvature(tri) << " after\n";

    // P: input vertices x coarse vertices (live vertices in index order). The
    // coarse vertices are input vertices: u is the x coordinate there.
    const Eigen::SparseMatrix<double, Eigen::RowMajor> P = IT::prolongation_matrix(tri);
    Eigen::VectorXd u(P.cols());
    Eigen::Index k = 0;
    for (const IT::Vertex_index v : tri.vertices()) u[k++] = mesh.point(Mesh::Vertex_index(v.idx())).x();
    const Eigen::VectorXd f = P * u;  // the coarse piecewise-linear function at every input vertex

    double worst_row = 0, worst_x = 0;
    bool nonnegative = true;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      double sum = 0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(P, i); it; ++it) {
        nonnegative = nonnegative && it.value() >= 0;
        sum += it.value();
      }
      worst_row = (std::max)(worst_row, std::abs(sum - 1));
      worst_x = (std::max)(worst_x, std::abs(f[i] - mesh.point(Mesh::Vertex_index(Mesh::size_type(i))).x()));
    }
    std::cout << "prolongation " << P.rows() << " x " << P.cols() << ": rows nonnegative: "
              << (nonnegative ? "yes" : "no") << ", largest |row sum - 1| " << worst_row
              << "; x prolonged from the coarse vertices is off by at most " << worst_x << "\n";

    const bool gauss_bonnet = std::abs(total_curvature(tri) - curvature_before) < 1e-9 * (1 + std::abs(curvature_before));
    if (r.vertices != target || !nonnegative || !(worst_row <= 1e-12) || !gauss_bonnet || !tri.is_valid()) {
      std::cout << "check FAILED\n";
      return 1;
    }
    std::cout << "checks passed\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "simplify_and_prolong: error: " << e.what() << "\n";
    return 1;
  }
}
