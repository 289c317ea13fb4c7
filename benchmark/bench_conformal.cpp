// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Discrete conformal maps of the disks of CGAL's data meshes (genus 0, one
// boundary loop), side by side:
//  * ours: Intrinsic_triangulation from the mesh, conformal_equivalence with
//    the circle boundary (angle tolerance 1e-10), conformal_layout;
//  * CGAL's Surface_mesh_parameterization: Discrete_conformal_map_parameterizer_3
//    with Circular_border_arc_length_parameterizer_3 (the border on a circle
//    by arc length, then one linear solve).
// Per mesh: the median of 5 runs of each in ms, their ratio, and the
// clockwise (flipped) uv triangles of each by CGAL's exact orientation.
// Usage: bench_conformal [meshes_dir]

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_equivalence.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_layout.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include "../test/support/corpus_files.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#ifndef INTRINSIC_CGAL_MESHES_DIR
#define INTRINSIC_CGAL_MESHES_DIR ""
#endif

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Epick;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Ours {
  double ms = 0;
  bool converged = false;
  std::size_t flipped = 0, iterations = 0, flips = 0;
  double error = 0;
  std::string failure;
};

Ours run_ours(const Mesh& m) {
  Ours o;
  const auto start = Clock::now();
  try {
    const IT::Intrinsic_triangulation<> t(m);
    const auto r = IT::conformal_equivalence(t, IT::Conformal_target::disk(IT::Disk_boundary::circle),
                                             IT::parameters::angle_tolerance(1e-10));
    const IT::Conformal_layout lay = IT::conformal_layout(r);
    o.converged = r.converged;
    o.flipped = lay.flipped_triangles;
    o.iterations = r.newton_iterations;
    o.flips = r.ptolemy_flips;
    o.error = r.max_angle_error;
  } catch (const IT::Intrinsic_error& e) {
    o.failure = e.what();
  }
  o.ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return o;
}

struct Theirs {
  double ms = 0;
  bool ok = false;
  std::size_t flipped = 0;
};

Theirs run_CGAL(const Mesh& input) {
  Theirs o;
  Mesh m = input;  // the uv map is a property of the mesh: a fresh copy per run, copied outside the timing
  auto uv = m.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const auto start = Clock::now();
  const auto border = CGAL::Polygon_mesh_processing::longest_border(m).first;
  using Border = SMP::Circular_border_arc_length_parameterizer_3<Mesh>;
  using Parameterizer = SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border>;
  const SMP::Error_code err = SMP::parameterize(m, Parameterizer(), border, uv);
  o.ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  o.ok = err == SMP::OK;
  for (const auto f : m.faces()) {
    const auto h = m.halfedge(f);
    if (CGAL::orientation(uv[m.target(h)], uv[m.target(m.next(h))], uv[m.source(h)]) == CGAL::NEGATIVE) ++o.flipped;
  }
  return o;
}

} // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : INTRINSIC_CGAL_MESHES_DIR;
  std::printf("| mesh | vertices | ours ms | CGAL ms | ours / CGAL | ours flipped | CGAL flipped | ours: Newton, flips, angle error |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
  for (const std::string& name : intrinsic_test::corpus_files(dir)) {
    Mesh m;
    try {
      IT::read_surface_mesh((std::filesystem::path(dir) / name).string(), m);
    } catch (const IT::Intrinsic_error&) {
      continue;
    }
    if (m.number_of_faces() == 0) continue;
    std::optional<IT::Intrinsic_triangulation<>> t;
    try {
      t.emplace(m);
    } catch (const IT::Intrinsic_error&) {
      continue;
    }
    const IT::internal::Surface_topology topo = IT::internal::surface_topology(t->complex());
    if (topo.components != 1 || topo.border_loops.size() != 1 || topo.euler_characteristic != 1) continue;
    std::vector<double> ours_ms, theirs_ms;
    Ours ours;
    Theirs theirs;
    for (int run = 0; run < 5; ++run) {
      ours = run_ours(m);
      ours_ms.push_back(ours.ms);
      theirs = run_CGAL(m);
      theirs_ms.push_back(theirs.ms);
      if (ours.ms > 20000) break;  // one slow run is enough to see it
    }
    const double a = median(ours_ms), b = median(theirs_ms);
    char outcome[160];
    if (!ours.failure.empty())
      std::snprintf(outcome, sizeof outcome, "refused (%.40s...)", ours.failure.c_str() + 23);
    else
      std::snprintf(outcome, sizeof outcome, "%s%zu, %zu, %.1e", ours.converged ? "" : "NOT CONVERGED ",
                    ours.iterations, ours.flips, ours.error);
    std::printf("| %s | %zu | %.2f | %.2f | %.2f | %s | %s | %s |\n", name.c_str(), std::size_t(m.number_of_vertices()), a,
                b, a / b, ours.failure.empty() ? std::to_string(ours.flipped).c_str() : "-",
                theirs.ok ? std::to_string(theirs.flipped).c_str() : "failed", outcome);
    std::fflush(stdout);
  }
}
