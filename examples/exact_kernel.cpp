// The exact kernel on exact ties: every diagonal of flat_rectangles.off is
// cocircular with its diamond (the corners of a rectangle lie on one circle).
// Exact_intrinsic_traits decides each Delaunay test exactly on the input's
// lengths (square roots of rationals), finds those ties, and flips nothing;
// Double_intrinsic_traits decides them on rounded lengths and floating point.
// On a planar input, after flips alone, every intrinsic edge is the straight
// segment between its endpoints, so CGAL's exact in-circle test on the input
// points is an oracle for both.
//
// Usage: exact_kernel [planar_mesh.off]   (default: data/flat_rectangles.off)

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

struct Outcome {
  std::size_t flips = 0, ties = 0, disagreements = 0;  // ties and disagreements with the oracle, after the flips
  bool cycle = false;
};

template <class Traits>
Outcome flip_and_compare(const Mesh& mesh) {
  IT::Intrinsic_triangulation<Traits> tri(mesh);
  Outcome o;
  try {
    o.flips = tri.flip_to_Delaunay();
  } catch (const IT::Non_termination&) {  // floating point may cycle on ties
    o.cycle = true;
  }
  const auto point = [&](IT::Vertex_index v) { return mesh.point(Mesh::Vertex_index(v.idx())); };
  for (const IT::Edge_index e : tri.edges()) {
    if (tri.is_boundary(e)) continue;
    const IT::Halfedge_index h = tri.halfedge(e), t = tri.opposite(h);
    const CGAL::Sign kernel = Traits::delaunay_sign(tri.length(tri.next(h)), tri.length(tri.prev(h)), tri.length(h),
                                                    tri.length(tri.next(t)), tri.length(tri.prev(t)));
    // s strictly inside the circle through p, q, r: not Delaunay; on it: a tie.
    const CGAL::Bounded_side side = CGAL::coplanar_side_of_bounded_circle(
        point(tri.source(h)), point(tri.target(h)), point(tri.target(tri.next(h))), point(tri.target(tri.next(t))));
    const CGAL::Sign oracle =
        side == CGAL::ON_BOUNDARY ? CGAL::ZERO : side == CGAL::ON_BOUNDED_SIDE ? CGAL::NEGATIVE : CGAL::POSITIVE;
    if (kernel == CGAL::ZERO) ++o.ties;
    if (kernel != oracle) ++o.disagreements;
  }
  return o;
}

std::ostream& operator<<(std::ostream& out, const Outcome& o) {
  return out << o.flips << " flips" << (o.cycle ? " (stopped: flip cycle)" : "") << ", " << o.ties << " ties found, "
             << o.disagreements << " Delaunay tests disagreeing with the oracle\n";
}

int main(int argc, char** argv) {
  const std::string filename = argc > 1 ? argv[1] : INTRINSIC_EXAMPLES_DATA_DIR "/flat_rectangles.off";
  try {
    const Mesh mesh = IT::load_surface_mesh(filename);
    const Mesh::Halfedge_index h0 = mesh.halfedge(*mesh.faces().begin());
    for (const Mesh::Vertex_index v : mesh.vertices())
      if (!CGAL::coplanar(mesh.point(mesh.source(h0)), mesh.point(mesh.target(h0)),
                          mesh.point(mesh.target(mesh.next(h0))), mesh.point(v)))
        throw IT::Invalid_argument("the oracle needs a planar input");

    std::cout << filename << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";
    const Outcome exact = flip_and_compare<IT::Exact_intrinsic_traits<>>(mesh);
    const Outcome floating = flip_and_compare<IT::Double_intrinsic_traits>(mesh);
    std::cout << "  exact : " << exact << "  double: " << floating;

    if (exact.cycle || exact.disagreements != 0) {
      std::cout << "check FAILED\n";
      return 1;
    }
    std::cout << "checks passed\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "exact_kernel: error: " << e.what() << "\n";
    return 1;
  }
}
