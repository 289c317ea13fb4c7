// Downstream consumer of the installed package (CTest: install_consumer).
// Builds a one-triangle intrinsic triangulation from faces and lengths.
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#if __has_include(<CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>)
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
// A former public path (now a forwarding header) and the path that replaced it.
#include <CGAL/Intrinsic_triangulations/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#define INTRINSIC_CONSUMER_HAS_TRIANGULATION 1
#endif

#include <array>
#include <cstddef>
#include <iostream>
#include <vector>

int main()
{
#ifdef INTRINSIC_CONSUMER_HAS_TRIANGULATION
  const std::vector<std::array<std::size_t, 3>> faces{{0, 1, 2}};
  const std::vector<std::array<double, 3>> lengths{{1.0, 1.0, 1.0}};
  namespace IT = CGAL::Intrinsic_triangulations;
  const IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::Tracked_points> tri(faces, lengths);
  const auto n = tri.number_of_faces();
  std::cout << "number_of_faces: " << n << '\n';
  return n == 1 ? 0 : 1;
#else
  try {
    throw CGAL::Intrinsic_triangulations::Invalid_argument("consumer");
  } catch (const CGAL::Intrinsic_triangulations::Intrinsic_error& e) {
    std::cout << "exceptions.h only: caught " << e.what() << '\n';
    return 0;
  }
  return 1;
#endif
}
