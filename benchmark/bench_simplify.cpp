// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Removals per second of intrinsic simplification (simplify() with
// Tracked_points, to 10% of the vertices) on Loop-subdivided corpus meshes
// from about 10k to 1.7M vertices, to check the linear scaling.
//
//   bench_simplify [--max-steps K] [--no-tracking] [MESH:STEPS ...]
//
// Default meshes: elephant:1 (11k vertices), armadillo:0 (26k), armadillo:1
// (104k), armadillo:2 (416k), armadillo:3 (1.66M). Subdivided meshes are
// cached (see bench_common.h). One line per mesh: vertices, removals, the
// time of the initial global Delaunay flips, the time of the removals
// (wall and thread CPU), removals per second (CPU).

#include "bench_common.h"

#include <CGAL/Intrinsic_triangulations/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Tracked_points.h>

#include <cstdio>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using namespace intrinsic_bench;

template <class Corr>
void run(const std::string& label, const Mesh& m) {
  IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, Corr> t(m, CGAL::parameters::default_values(),
                                                                     IT::Geometry_check::allow_degenerate_faces);
  if (!t.is_valid()) t.mollify();
  Stopwatch d;
  t.flip_to_Delaunay();
  const double delaunay_ms = d.cpu_ms();
  const std::size_t n = t.number_of_vertices();
  Stopwatch s;
  const auto res = IT::simplify(t, IT::Simplification::Stop_at_vertex_ratio(0.1));
  const double wall = s.wall_ms(), cpu = s.cpu_ms();
  std::printf("%-22s %9zu vertices  removed %9zu  skipped %6zu  delaunay %8.1f ms  simplify %9.1f ms wall %9.1f ms cpu"
              "  %8.0f removals/s\n",
              label.c_str(), n, res.removed_vertices, res.skipped_vertices(), delaunay_ms, wall, cpu,
              double(res.removed_vertices) / (cpu / 1000.0));
  std::fflush(stdout);
}

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, int>> meshes;
  bool tracking = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-tracking") { tracking = false; continue; }
    const auto colon = a.find(':');
    meshes.emplace_back(a.substr(0, colon), colon == std::string::npos ? 0 : std::stoi(a.substr(colon + 1)));
  }
  if (meshes.empty()) meshes = {{"elephant", 1}, {"armadillo", 0}, {"armadillo", 1}, {"armadillo", 2}, {"armadillo", 3}};
  for (const auto& [name, steps] : meshes) {
    const Mesh m = make_loop_subdivided(name, steps);
    const std::string label = name + "_loop" + std::to_string(steps);
    if (tracking) run<IT::Tracked_points>(label, m);
    else run<IT::No_correspondence>(label + " (no tracking)", m);
  }
  return 0;
}
