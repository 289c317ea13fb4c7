// Function transfer between a Surface_mesh and a refined intrinsic
// triangulation of it: an input function (piecewise linear on the input faces)
// is sampled at the intrinsic vertices and projected in L2 onto the intrinsic
// triangulation, through the common subdivision, where both function spaces
// are linear on every face; the L2 projection keeps the integral. On a planar
// input a linear function lies in both spaces, and both transfers reproduce it.
//
// Usage: function_transfer [mesh.off [min_angle_deg]]
//        (default: data/flat_rectangles.off, 30 degrees)

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/transfer_functions.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Integer_coordinates_triangulation<>;

int main(int argc, char** argv) {
  const std::string filename = argc > 1 ? argv[1] : INTRINSIC_EXAMPLES_DATA_DIR "/flat_rectangles.off";
  const double min_angle = argc > 2 ? std::stod(argv[2]) : 30;
  try {
    const Mesh mesh = IT::load_surface_mesh(filename);
    const Mesh::Halfedge_index h0 = mesh.halfedge(*mesh.faces().begin());
    bool planar = true;
    for (const Mesh::Vertex_index v : mesh.vertices())
      planar = planar && CGAL::coplanar(mesh.point(mesh.source(h0)), mesh.point(mesh.target(h0)),
                                        mesh.point(mesh.target(mesh.next(h0))), mesh.point(v));

    Tri tri(mesh);
    IT::delaunay_refine(tri, IT::parameters::min_angle(min_angle));
    const auto sub = IT::make_common_subdivision(tri);
    const IT::Function_transfer<Tri> transfer(tri, sub);
    std::cout << filename << (planar ? " (planar)" : "") << ": " << num_vertices(mesh) << " input vertices, "
              << tri.number_of_vertices() << " intrinsic vertices after refinement at " << min_angle
              << " degrees; common subdivision of " << sub.number_of_faces() << " faces\n";

    // A linear function of the position, given at the input vertices (indexed by vertex index).
    Eigen::VectorXd f(num_vertices(mesh));
    for (const Mesh::Vertex_index v : mesh.vertices())
      f[v.idx()] = mesh.point(v).x() + 2 * mesh.point(v).y() - 0.5 * mesh.point(v).z() + 1;
    const Eigen::VectorXd sampled = transfer.sample_to_intrinsic(f);  // pointwise, at the intrinsic vertices
    const Eigen::VectorXd projected = transfer.L2_to_intrinsic(f);    // L2-closest intrinsic function
    const Eigen::VectorXd back = transfer.L2_to_input(projected);      // and back onto the input

    const double integral_input = (transfer.input_mass_matrix() * f).sum();
    const double integral_intrinsic = (transfer.intrinsic_mass_matrix() * projected).sum();
    double sampled_vs_projected = 0;
    for (const IT::Vertex_index v : tri.vertices())
      sampled_vs_projected = (std::max)(sampled_vs_projected, std::abs(sampled[v.idx()] - projected[v.idx()]));
    const double round_trip = (back - f).cwiseAbs().maxCoeff();
    const double scale = f.cwiseAbs().maxCoeff();
    std::cout << "integral of f: " << integral_input << " on the input, " << integral_intrinsic
              << " after the L2 transfer\n"
              << "largest difference: sampled - projected " << sampled_vs_projected << ", round trip " << round_trip
              << " (largest |f|: " << scale << ")\n";

    bool ok = std::abs(integral_intrinsic - integral_input) <= 1e-10 * std::abs(integral_input) &&
              (transfer.interpolate_to_input(sampled) - f).cwiseAbs().maxCoeff() <= 1e-12 * scale;
    if (planar) {
      const bool reproduced = sampled_vs_projected <= 1e-9 * scale && round_trip <= 1e-9 * scale;
      std::cout << "linear function reproduced by both transfers: " << (reproduced ? "yes" : "no") << "\n";
      ok = ok && reproduced;
    }
    if (!ok) {
      std::cout << "check FAILED\n";
      return 1;
    }
    std::cout << "checks passed\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "function_transfer: error: " << e.what() << "\n";
    return 1;
  }
}
