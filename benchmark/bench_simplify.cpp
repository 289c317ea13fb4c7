// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Removals per second of intrinsic simplification (simplify() with
// Tracked_points, to 10% of the vertices) on Loop-subdivided corpus meshes
// from about 10k to 1.7M vertices, to check the linear scaling.
//
//   bench_simplify [--repeat K] [--no-tracking] [--cost curvature|transport:W] [MESH:STEPS ...]
//
// Default meshes: elephant:1 (11k vertices), armadillo:0 (26k), armadillo:1
// (104k), armadillo:2 (416k), armadillo:3 (1.66M). Subdivided meshes are
// cached (see bench_common.h). One line per mesh: vertices, removals, the
// time of the initial global Delaunay flips, the time of the removals
// (wall and thread CPU; with --repeat K the run of least CPU time out of K),
// removals per second (CPU). --cost transport:W runs Curvature_transport_cost(W)
// instead of the default Curvature_cost.

#include "bench_common.h"

#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using namespace intrinsic_bench;

template <class Corr>
void run(const std::string& label, const Mesh& m, int repeat, double transport_weight) {
  using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, Corr>;
  Tri input(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  if (!input.is_valid()) input.mollify();
  Stopwatch d;
  input.flip_to_Delaunay();
  const double delaunay_ms = d.cpu_ms();
  const std::size_t n = input.number_of_vertices();
  double wall = 0, cpu = 0;
  IT::Simplification_result res;
  for (int k = 0; k < repeat; ++k) {
    Tri t = input;
    Stopwatch s;
    if (transport_weight < 0) res = IT::simplify(t, IT::Simplification::Stop_at_vertex_ratio(0.1));
    else
      res = IT::simplify(t, IT::Simplification::Stop_at_vertex_ratio(0.1),
                         IT::parameters::get_cost(IT::Simplification::Curvature_transport_cost(transport_weight)));
    if (k == 0 || s.cpu_ms() < cpu) { cpu = s.cpu_ms(); wall = s.wall_ms(); }
  }
  std::printf("%-22s %9zu vertices  removed %9zu  skipped %6zu  delaunay %8.1f ms  simplify %9.1f ms wall %9.1f ms cpu"
              "  %8.0f removals/s\n",
              label.c_str(), n, res.removed_vertices, res.skipped_vertices(), delaunay_ms, wall, cpu,
              double(res.removed_vertices) / (cpu / 1000.0));
  std::fflush(stdout);
}

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, int>> meshes;
  bool tracking = true;
  int repeat = 1;
  double transport_weight = -1;  // negative: the default cost
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-tracking") { tracking = false; continue; }
    if (a == "--repeat" && i + 1 < argc) { repeat = (std::max)(1, std::stoi(argv[++i])); continue; }
    if (a == "--cost" && i + 1 < argc) {
      const std::string c = argv[++i];
      transport_weight = c.rfind("transport", 0) == 0 ? (c.size() > 10 ? std::stod(c.substr(10)) : 0.0) : -1;
      continue;
    }
    const auto colon = a.find(':');
    meshes.emplace_back(a.substr(0, colon), colon == std::string::npos ? 0 : std::stoi(a.substr(colon + 1)));
  }
  if (meshes.empty()) meshes = {{"elephant", 1}, {"armadillo", 0}, {"armadillo", 1}, {"armadillo", 2}, {"armadillo", 3}};
  for (const auto& [name, steps] : meshes) {
    const Mesh m = make_loop_subdivided(name, steps);
    const std::string label = name + "_loop" + std::to_string(steps);
    if (tracking) run<IT::Tracked_points>(label, m, repeat, transport_weight);
    else run<IT::No_correspondence>(label + " (no tracking)", m, repeat, transport_weight);
  }
  return 0;
}
