// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_geodesics: the error of heat-method distances against CGAL's exact
// polyhedral geodesics (Surface_mesh_shortest_path) on corpus meshes, for
// CGAL's Heat_method_3 (intrinsic Delaunay mode) and for Heat_method on the
// intrinsic Delaunay triangulation, unrefined and refined at 25 and 30
// degrees, with the time step from the input's or the triangulation's mean
// edge length; and the time of precompute + one solve. The error is the mean
// relative error over the vertices farther than 1% of the largest exact
// distance, from vertex 0. Prints a Markdown table (doc/geodesics.md).
// Then FlipOut geodesic paths (Flip_geodesic_path.h) from vertex 0 to random
// vertices against the same exact distances, from the paper's start (the
// shortest edge path) and from Steiner corridors: the time per pair and how
// often the length is the exact distance.
//
//   bench_geodesics [MESH...]    (corpus names without .off, or paths)

#include "bench_common.h"

#include <CGAL/Intrinsic_triangulations/Geodesics/Flip_geodesic_path.h>
#include <CGAL/Intrinsic_triangulations/Geodesics/Heat_method.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>
#include "../test/support/geodesic_errors.h"

namespace {

using namespace intrinsic_bench;
using vertex_descriptor = Mesh::Vertex_index;

using intrinsic_test::mean_relative_error;

struct Run {
  double error = 0;
  double ms = 0;  // precompute + one solve
};

template <class Make>
Run measure(const Mesh& m, const std::vector<double>& exact, Make&& make) {
  const auto t0 = Clock::now();
  auto hm = make();
  hm->add_source(vertex_descriptor(0));
  std::vector<double> d(m.number_of_vertices(), 0.0);
  hm->estimate_geodesic_distances(CGAL::make_property_map(d));
  Run r;
  r.ms = ms_since(t0);
  r.error = mean_relative_error(d, exact);
  return r;
}

// FlipOut from vertex 0 to `pairs` random vertices, each on a fresh copy of the input's triangulation,
// from the shortest edge path (k = 0) or from the Steiner corridors of k, k-1, ... points (`starts` of them).
void flipout_row(const std::string& name, const Mesh& m, const std::vector<double>& exact, int pairs, unsigned k,
                 unsigned starts) {
  using Traits = ITri::Filtered_intrinsic_traits;
  using Tri = ITri::Intrinsic_triangulation<Traits, ITri::Integer_coordinates<Traits>>;
  const Tri input(m);
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::size_t> pick(1, m.number_of_vertices() - 1);
  double ms = 0, excess = 0, worst = 0;
  std::size_t equal = 0, flips = 0;
  for (int pair = 0; pair < pairs; ++pair) {
    const std::size_t b = pick(rng);
    Tri t = input;
    const auto t0 = Clock::now();
    const auto r = ITri::flip_geodesic_path(t, ITri::Vertex_index(0), ITri::Vertex_index(ITri::size_type(b)),
                                            ITri::parameters::steiner_points_per_edge(k).start_paths(starts));
    ms += ms_since(t0);
    const double e = r.length / exact[b] - 1;
    equal += std::abs(e) <= 1e-6;
    excess += e;
    worst = std::max(worst, e);
    flips += r.flips;
  }
  const std::string start = k == 0 ? "shortest edge path" : std::to_string(starts) + " Steiner corridors, k = " + std::to_string(k);
  std::printf("| %s | %zu | %s | %d | %.3f | %.0f | %.0f%% | %.3f%% | %.2f%% |\n", name.c_str(),
              std::size_t(m.number_of_vertices()), start.c_str(), pairs, ms / pairs, double(flips) / pairs,
              100.0 * double(equal) / pairs, 100 * excess / pairs, 100 * worst);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names{"elephant", "bunny00", "fandisk", "man", "knot1", "cow", "sphere"};
  if (argc > 1) names.assign(argv + 1, argv + argc);
  using Heat = ITri::Heat_method<Mesh>;
  using Edges = ITri::Time_step_edges;
  std::printf("| mesh | vertices | CGAL Heat_method_3 (iDT) | ours, no refinement | ours 25 deg, h input | "
              "ours 25 deg, h refined | ours 30 deg, h input | ours 30 deg, h refined | time CGAL / ours 25 (ms) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  double sum_cgal = 0, sum_25 = 0;
  std::vector<std::vector<double>> exact_of;
  for (const std::string& name : names) {
    const Mesh& m = mesh(name);
    using SP = CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>>;
    SP sp(m);
    sp.add_source_point(vertex_descriptor(0));
    sp.build_sequence_tree();
    std::vector<double> exact;
    for (const vertex_descriptor v : m.vertices()) exact.push_back(sp.shortest_distance_to_source_points(v).first);

    using CGAL_heat =
        CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay>;
    const Run cgal = measure(m, exact, [&] { return std::make_unique<CGAL_heat>(m); });
    const Run plain = measure(m, exact, [&] { return std::make_unique<Heat>(m); });
    Run r[2][2];
    const double angles[2] = {25, 30};
    for (int a = 0; a < 2; ++a)
      for (int e = 0; e < 2; ++e)
        r[a][e] = measure(m, exact, [&] {
          return std::make_unique<Heat>(m, ITri::parameters::min_angle(angles[a])
                                               .time_step_edges(e == 0 ? Edges::input : Edges::triangulation));
        });
    std::printf("| %s | %zu | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.0f / %.0f |\n", name.c_str(),
                std::size_t(m.number_of_vertices()), 100 * cgal.error, 100 * plain.error, 100 * r[0][0].error,
                100 * r[0][1].error, 100 * r[1][0].error, 100 * r[1][1].error, cgal.ms, r[0][0].ms);
    std::fflush(stdout);
    exact_of.push_back(exact);
    sum_cgal += cgal.error;
    sum_25 += r[0][0].error;
  }
  std::printf("\nmean over the meshes: CGAL %.2f%%, ours (25 degrees, h input) %.2f%%\n",
              100 * sum_cgal / double(names.size()), 100 * sum_25 / double(names.size()));
  std::printf("\nFlipOut from vertex 0 to random vertices, against the exact geodesic distances:\n\n"
              "| mesh | vertices | start | pairs | ms per pair | flips per pair | equal (1e-6) | mean excess | largest excess |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (std::size_t i = 0; i < names.size(); ++i) {
    flipout_row(names[i], mesh(names[i]), exact_of[i], 100, 0, 1);
    flipout_row(names[i], mesh(names[i]), exact_of[i], 100, 2, 1);
    flipout_row(names[i], mesh(names[i]), exact_of[i], 100, 2, 3);  // the default
  }
  return 0;
}
