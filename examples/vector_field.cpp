// The smoothest tangent vector field of a Surface_mesh on its intrinsic
// Delaunay triangulation, written as line segments at the input vertices.
//
// Builds the triangulation with signposts, flips it to intrinsic Delaunay,
// computes the smoothest vector field (the smallest eigenvector of the
// connection Laplacian), converts it to a 3D vector at every input vertex
// (Tangent_spaces/Input_tangent_vectors.h) and writes an OBJ file with the
// mesh (`v`, `f`) and one segment per vertex (`l`). Checks that every
// segment lies in its vertex's tangent plane, that the 3D vectors convert back
// to the field, that the field's energy is its Rayleigh quotient and not
// negative, and that the file has a segment per vertex.
//
// Usage: vector_field [mesh.off [out.obj]]
//        (default: examples/data/cad_needles.off, smoothest_field.obj)

#include <CGAL/Intrinsic_triangulations/Correspondence/Signposts.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Tangent_spaces/Connection_Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Tangent_spaces/Input_tangent_vectors.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <iostream>
#include <string>

namespace IT = CGAL::Intrinsic_triangulations;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv) {
  try {
    const std::string filename = argc > 1 ? argv[1] : INTRINSIC_EXAMPLES_DATA_DIR "/cad_needles.off";
    const std::string out = argc > 2 ? argv[2] : "smoothest_field.obj";
    Mesh mesh;
    IT::read_surface_mesh(filename, mesh);
    bool ok = true;
    const auto check = [&](bool c, const std::string& what) {
      if (!c) {
        std::cout << "check FAILED: " << what << "\n";
        ok = false;
      }
    };

    IT::Signpost_triangulation<> tri(mesh);
    std::size_t negative = 0;
    for (const auto e : tri.edges()) negative += tri.cotan_weight(e) < 0;
    const std::size_t flips = tri.flip_to_Delaunay();
    std::cout << "vertices " << tri.number_of_vertices() << ", faces " << tri.number_of_faces() << "; "
              << negative << " negative cotan weights before " << flips << " flips to intrinsic Delaunay\n";

    // The field, one complex number per vertex in its angle coordinates (the signposts').
    const IT::Angle_coordinates ac = IT::angle_coordinates(tri);
    const Eigen::VectorXcd z = IT::smoothest_vector_field(tri, ac, CGAL::parameters::number_of_iterations(100));
    const double energy = IT::vector_Dirichlet_energy(tri, ac, z);  // its Rayleigh quotient: z^H M z = 1
    const Eigen::VectorXcd Az = IT::connection_Laplacian(tri, ac) * z;
    check(std::abs(z.dot(Az).real() - energy) <= 1e-9 * (1 + energy), "energy = z^H A z");
    check(energy >= 0, "a non-negative energy on intrinsic Delaunay");
    std::cout << "smoothest field: energy " << energy << ", flipped edges "
              << IT::count_flipped_edges(tri, ac, z) << " of " << tri.number_of_edges() << "\n";

    // The same on the input's own triangulation, whose cotan weights may be negative.
    const IT::Intrinsic_triangulation<> input(mesh);
    const IT::Angle_coordinates ai = IT::angle_coordinates(input);
    const Eigen::VectorXcd zi = IT::smoothest_vector_field(input, ai, CGAL::parameters::number_of_iterations(100));
    std::cout << "on the input's cotan connection Laplacian: energy " << IT::vector_Dirichlet_energy(input, ai, zi)
              << ", flipped edges " << IT::count_flipped_edges(input, ai, zi) << " of " << input.number_of_edges()
              << "\n";

    // 3D vectors at the input vertices (intrinsic vertex i is input vertex i).
    const auto& sp = tri.correspondence();
    const IT::Input_tangent_spaces<IT::Filtered_intrinsic_traits> tangent(
        sp, [&](IT::Vertex_index w) { return mesh.point(Mesh::Vertex_index(w.idx())); });
    double mean_edge = 0;
    for (const auto e : mesh.edges()) mean_edge += CGAL::to_double(CGAL::Polygon_mesh_processing::edge_length(e, mesh));
    mean_edge /= double(mesh.number_of_edges());
    const double largest = z.cwiseAbs().maxCoeff();
    std::ofstream obj(out);
    obj.precision(17);
    for (const auto v : mesh.vertices()) obj << "v " << mesh.point(v) << "\n";
    for (const auto f : mesh.faces()) {
      obj << "f";
      for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) obj << " " << v.idx() + 1;
      obj << "\n";
    }
    std::size_t segments = 0;
    double worst_plane = 0, worst_back = 0;
    for (const auto v : mesh.vertices()) {
      const IT::Vertex_index w(v.idx());
      const auto& where = sp.vertex_location(w);
      const std::complex<double> zw = z[Eigen::Index(w.idx())];
      const auto d = tangent.to_vector_3(where, zw);
      const auto n = tangent.normal(where);
      worst_plane = (std::max)(worst_plane, std::abs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / (std::abs(zw) + 1e-300));
      worst_back = (std::max)(worst_back, std::abs(tangent.from_vector_3(where, d) - zw) / largest);
      const double s = 0.6 * mean_edge / largest;  // the longest segment: 0.6 of the mean edge
      const auto p = mesh.point(v);
      obj << "v " << p << "\nv " << p.x() + s * d[0] << " " << p.y() + s * d[1] << " " << p.z() + s * d[2] << "\n";
      ++segments;
    }
    const std::size_t base = mesh.number_of_vertices();
    for (std::size_t k = 0; k < segments; ++k) obj << "l " << base + 2 * k + 1 << " " << base + 2 * k + 2 << "\n";
    obj.close();
    check(bool(obj), "writing " + out);
    check(worst_plane <= 1e-9, "segments in their tangent planes");
    check(worst_back <= 1e-9, "3D vectors convert back to the field");
    std::ifstream in(out);
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) lines += line.rfind("l ", 0) == 0;
    check(lines == mesh.number_of_vertices(), "one segment per input vertex in the file");
    std::cout << "wrote " << segments << " segments to " << out << " (largest distance from a tangent plane "
              << worst_plane << ", round trip " << worst_back << ")\n";
    std::cout << (ok ? "checks passed\n" : "checks FAILED\n");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "vector_field: error: " << e.what() << "\n";
    return 1;
  }
}
