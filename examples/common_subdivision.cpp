// Integer coordinates and the common subdivision: the intrinsic Delaunay
// triangulation of a Surface_mesh, tracked with integer coordinates, and the
// common subdivision of the input and of that triangulation copied into a new
// Surface_mesh (each of its faces lies in one input face and one intrinsic
// face, with 3D points on the input).
//
// Usage: common_subdivision [mesh.off [out.off]]   (default: data/cad_needles.off)
// Prints the counts of the copy beside their closed form, and checks that they
// agree and that the copy has the input's Euler characteristic.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <fstream>
#include <iostream>
#include <string>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

long euler_characteristic(const Mesh& m) {
  return long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
}

int main(int argc, char** argv) {
  const std::string filename = argc > 1 ? argv[1] : INTRINSIC_EXAMPLES_DATA_DIR "/cad_needles.off";
  try {
    const Mesh mesh = IT::load_surface_mesh(filename);

    IT::Integer_coordinates_triangulation<> tri(mesh);  // starts as the input, edge for edge
    const std::size_t flips = tri.flip_to_Delaunay();
    std::cout << filename << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces; " << flips
              << " intrinsic flips to Delaunay\n";

    const auto sub = IT::make_common_subdivision(tri);
    Mesh overlay;
    IT::copy_common_subdivision(sub, IT::common_subdivision_points(sub, mesh), overlay);  // polygons
    const IT::Common_subdivision_counts expected = IT::common_subdivision_counts(tri);
    std::cout << "common subdivision: " << num_vertices(overlay) << " vertices, " << num_edges(overlay) << " edges, "
              << num_faces(overlay) << " faces (closed form: " << expected.vertices << ", " << expected.edges << ", "
              << expected.faces << ")\n";

    if (argc > 2) {
      std::ofstream out(argv[2]);
      out.precision(17);
      out << overlay;  // OFF
      std::cout << "wrote " << argv[2] << "\n";
    }

    const bool counts_agree = num_vertices(overlay) == expected.vertices && num_edges(overlay) == expected.edges &&
                              num_faces(overlay) == expected.faces;
    const bool same_euler = euler_characteristic(overlay) == euler_characteristic(mesh);
    std::cout << "Euler characteristic: " << euler_characteristic(overlay) << " (input: " << euler_characteristic(mesh)
              << ")\n";
    if (!counts_agree || !same_euler || !IT::check_validity(tri).empty()) {
      std::cout << "check FAILED\n";
      return 1;
    }
    std::cout << "checks passed\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "common_subdivision: error: " << e.what() << "\n";
    return 1;
  }
}
