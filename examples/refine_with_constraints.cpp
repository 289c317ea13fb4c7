// Refinement with constrained edges: the sharp edges of a Surface_mesh (its
// creases) are given to delaunay_refine() as constrained edges; the refined
// intrinsic triangulation reaches the angle bound, and every crease is still
// there, split into intrinsic edges that run along it.
//
// Usage: refine_with_constraints [mesh.off [min_angle_deg]]
//        (default: data/cad_needles.off, 25 degrees)

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

int main(int argc, char** argv) {
  const std::string filename = argc > 1 ? argv[1] : INTRINSIC_EXAMPLES_DATA_DIR "/cad_needles.off";
  const double min_angle = argc > 2 ? std::stod(argv[2]) : 25;
  try {
    const Mesh mesh = IT::load_surface_mesh(filename);

    // Creases: interior edges whose faces meet at a dihedral angle below 150 degrees.
    std::vector<bool> crease(num_edges(mesh), false);
    for (const Mesh::Edge_index e : mesh.edges()) {
      const Mesh::Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
      if (mesh.is_border(e)) continue;
      const double angle = CGAL::approximate_dihedral_angle(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                                            mesh.point(mesh.target(mesh.next(h))),
                                                            mesh.point(mesh.target(mesh.next(o))));
      crease[e.idx()] = std::abs(angle) < 150;
    }

    // Edge i of a Surface_mesh (without garbage) is edge i of its triangulation.
    IT::Integer_coordinates_triangulation<> tri(mesh);
    const auto is_crease = boost::make_function_property_map<IT::Edge_index, bool>(
        [&crease](IT::Edge_index e) { return crease[e.idx()]; });
    const IT::Refinement_statistics st =
        IT::delaunay_refine(tri, IT::parameters::min_angle(min_angle).edge_is_constrained_map(is_crease));
    std::cout << filename << ": " << num_vertices(mesh) << " vertices; refined at " << min_angle << " degrees: "
              << tri.number_of_vertices() << " vertices (" << st.segment_splits << " crease or boundary splits), "
              << "smallest angle " << st.min_angle_refinable_deg << " degrees (" << st.exempt_faces()
              << " faces exempt at small input angles)\n";

    // Every constrained intrinsic edge runs along a crease, and they tile each crease.
    const auto& corr = tri.correspondence();
    std::vector<double> covered(num_edges(mesh), 0.0);
    std::size_t constrained = 0, off_crease = 0;
    for (const IT::Edge_index e : tri.edges()) {
      if (!tri.is_constrained(e)) continue;
      ++constrained;
      const IT::Edge_index input_edge = corr.shared_input_edge(e);
      if (!input_edge.is_valid() || !crease[input_edge.idx()]) ++off_crease;
      else covered[input_edge.idx()] += tri.length(e);
    }
    std::size_t creases = 0, broken = 0;
    for (const Mesh::Edge_index e : mesh.edges()) {
      if (!crease[e.idx()]) continue;
      ++creases;
      const double length = std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(mesh.halfedge(e))),
                                                             mesh.point(mesh.target(mesh.halfedge(e)))));
      if (std::abs(covered[e.idx()] - length) > 1e-12 * length) ++broken;
    }
    std::cout << creases << " crease edges, covered by " << constrained << " constrained intrinsic edges; "
              << off_crease << " off a crease, " << broken << " creases not tiled\n";

    const bool angle_reached = st.bad_faces_left == 0 && !st.max_insertions_reached &&
                               !(st.min_angle_refinable_deg < min_angle - 1e-6);
    if (!angle_reached || off_crease != 0 || broken != 0 || !IT::check_validity(tri).empty()) {
      std::cout << "check FAILED\n";
      return 1;
    }
    std::cout << "checks passed\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "refine_with_constraints: error: " << e.what() << "\n";
    return 1;
  }
}
