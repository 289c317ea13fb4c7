// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Discrete conformal maps of the disks of CGAL's data meshes (genus 0, one
// boundary loop), side by side:
//  * ours on the open disk: Intrinsic_triangulation from the mesh,
//    conformal_equivalence with the disk target (angle tolerance 1e-10),
//    conformal_layout;
//  * ours through the double: conformal_disk_double (same tolerance), then
//    conformal_disk_double_map (the common subdivision of the double and the
//    layout of the original half), timed apart;
//  * CGAL's Surface_mesh_parameterization: Discrete_conformal_map_parameterizer_3
//    with Circular_border_arc_length_parameterizer_3 (the border on a circle
//    by arc length, then one linear solve).
// Per mesh: the median of 3 runs of each in ms, the ratio of the double's
// (solve and map) to CGAL's, and the clockwise (flipped) uv triangles of each
// by CGAL's exact orientation.
// Usage: bench_conformal [meshes_dir] [circle|fixed] (ours only is fixed-length; CGAL's border is always the circle)

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double_map.h>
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

IT::Disk_boundary boundary = IT::Disk_boundary::circle;

Ours run_ours(const Mesh& m) {
  Ours o;
  const auto start = Clock::now();
  try {
    const IT::Intrinsic_triangulation<> t(m);
    const auto r = IT::conformal_equivalence(t, IT::Conformal_target::disk(boundary),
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

struct Double {
  double solve_ms = 0, ms = 0;  // the solve alone; construction, solve and map
  bool converged = false;
  std::size_t flipped = 0, iterations = 0, updates = 0, flips = 0;
  double error = 0;
  std::string failure;
};

Double run_double(const Mesh& m, const std::vector<std::array<double, 3>>& points) {
  Double o;
  const auto start = Clock::now();
  try {
    const IT::Intrinsic_triangulation<> t(m);
    const auto s0 = Clock::now();
    const auto r = IT::conformal_disk_double(t, boundary, IT::parameters::angle_tolerance(1e-10));
    o.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - s0).count();
    o.converged = r.converged;
    o.iterations = r.solution.newton_iterations;
    o.updates = r.boundary_updates;
    o.flips = r.solution.ptolemy_flips;
    o.error = (std::max)(r.solution.max_angle_error, r.max_boundary_error);
    if (r.converged) o.flipped = IT::conformal_disk_double_map(t, points, r).flipped_triangles;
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
  if (argc > 2 && std::string(argv[2]) == "fixed") boundary = IT::Disk_boundary::fixed_lengths;
  std::printf("| mesh | vertices | open disk: Newton, ms | double: Newton, updates, solve ms, with map ms | CGAL ms | "
              "double / CGAL | double flipped | CGAL flipped |\n");
  std::printf("| --- | ---: | --- | --- | ---: | ---: | ---: | ---: |\n");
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
    std::vector<std::array<double, 3>> points;
    for (const auto v : m.vertices()) points.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
    std::vector<double> ours_ms, double_solve_ms, double_ms, theirs_ms;
    Ours ours;
    Double dbl;
    Theirs theirs;
    for (int run = 0; run < 3; ++run) {
      ours = run_ours(m);
      ours_ms.push_back(ours.ms);
      dbl = run_double(m, points);
      double_solve_ms.push_back(dbl.solve_ms);
      double_ms.push_back(dbl.ms);
      theirs = run_CGAL(m);
      theirs_ms.push_back(theirs.ms);
      if (dbl.ms > 20000) break;  // one slow run is enough to see it
    }
    const double a = median(ours_ms), d = median(double_ms), ds = median(double_solve_ms), b = median(theirs_ms);
    char open[96], twice[128];
    if (!ours.failure.empty())
      std::snprintf(open, sizeof open, "refused, %.1f", a);
    else
      std::snprintf(open, sizeof open, "%s%zu, %.1f", ours.converged ? "" : "NOT CONVERGED ", ours.iterations, a);
    if (!dbl.failure.empty())
      std::snprintf(twice, sizeof twice, "refused (%.40s), %.1f", dbl.failure.c_str(), d);
    else
      std::snprintf(twice, sizeof twice, "%s%zu, %zu, %.1f, %.1f", dbl.converged ? "" : "NOT CONVERGED ",
                    dbl.iterations, dbl.updates, ds, d);
    std::printf("| %s | %zu | %s | %s | %.2f | %.2f | %s | %s |\n", name.c_str(), std::size_t(m.number_of_vertices()),
                open, twice, b, d / b, dbl.converged ? std::to_string(dbl.flipped).c_str() : "-",
                theirs.ok ? std::to_string(theirs.flipped).c_str() : "failed");
    std::fflush(stdout);
  }
}
