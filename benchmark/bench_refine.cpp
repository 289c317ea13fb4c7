// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Refinement benchmark (target bench_refine): on every corpus mesh with at
// least --min-vertices vertices (default 1000) and on blade.off, times
// delaunay_refine() (default traits) at 25 and 30 degrees, --repeat times
// (default 5, median of the thread's CPU time; construction of the triangulation not timed), and
// prints a Markdown table: input vertices, milliseconds and result vertices
// at each bound, the budget flag, and the medians over the meshes.
//
// With --integer-coordinates, each refinement is also run on an
// Integer_coordinates_triangulation (same traits) and the table adds its
// milliseconds, the ratio to the plain refinement (the policy's overhead) and
// the time of make_common_subdivision() on the refined mesh.
//
// Usage: bench_refine [--repeat N] [--min-vertices N] [--meshes-dir DIR] [--integer-coordinates] [mesh.off ...]
// (with mesh names, only those, by file name in the meshes directory).

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#ifndef INTRINSIC_CGAL_MESHES_DIR
#define INTRINSIC_CGAL_MESHES_DIR ""
#endif

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace fs = std::filesystem;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<>;
using Coordinates_tri = IT::Integer_coordinates_triangulation<IT::Filtered_intrinsic_traits>;

// CPU time of this thread, in ms: robust on a shared machine.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Row {
  std::string name;
  std::size_t input_vertices = 0;
  double ms[2] = {0, 0};
  std::size_t vertices[2] = {0, 0};
  bool budget[2] = {false, false};
  double min_refinable[2] = {0, 0};
  double coordinates_ms[2] = {0, 0};   // refinement with integer coordinates
  double subdivision_ms[2] = {0, 0};   // make_common_subdivision() after it
};

struct Timing {
  double refine_ms = 0, subdivision_ms = 0;
  std::size_t vertices = 0;
  bool budget = false;
  double min_refinable = 0;
};

// One refinement of `m` at `angle` (mollified first if a face is degenerate);
// with integer coordinates, also times the common subdivision.
template <class Triangulation>
Timing time_refinement(const Mesh& m, double angle) {
  Triangulation t(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  bool degenerate = false;
  for (const auto f : t.faces()) {
    const auto s = t.side_lengths(f);
    degenerate = degenerate || !IT::Filtered_intrinsic_traits::strict_triangle_inequality(s[0], s[1], s[2]);
  }
  if (degenerate) t.mollify();
  Timing r;
  const double t0 = thread_cpu_ms();
  const auto st = IT::delaunay_refine(t, IT::parameters::min_angle(angle));
  r.refine_ms = thread_cpu_ms() - t0;
  r.vertices = t.number_of_vertices();
  r.budget = st.max_insertions_reached;
  r.min_refinable = st.min_angle_refinable_deg;
  if constexpr (std::is_same_v<Triangulation, Coordinates_tri>) {
    const double t1 = thread_cpu_ms();
    const auto sub = IT::make_common_subdivision(t);
    r.subdivision_ms = thread_cpu_ms() - t1;
    if (sub.number_of_faces() == 0) std::cerr << "empty common subdivision\n";
  }
  return r;
}

} // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::size_t min_vertices = 1000;
  std::string dir = INTRINSIC_CGAL_MESHES_DIR;
  if (const char* env = std::getenv("INTRINSIC_CGAL_MESHES_DIR"); env && *env) dir = env;
  std::vector<std::string> names;
  bool coordinates = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--min-vertices" && i + 1 < argc) min_vertices = std::size_t(std::atoll(argv[++i]));
    else if (a == "--meshes-dir" && i + 1 < argc) dir = argv[++i];
    else if (a == "--integer-coordinates") coordinates = true;
    else names.push_back(a);
  }
  if (names.empty()) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
  }
  const bool all = argc == 1 + int(coordinates) || names.size() > 20;
  std::vector<Row> rows;
  for (const std::string& name : names) {
    Mesh m;
    try {
      IT::read_surface_mesh((fs::path(dir) / name).string(), m, IT::Read_options{});
    } catch (const std::exception&) {
      continue;
    }
    if (all && m.number_of_vertices() < min_vertices && name != "blade.off") continue;
    Row r;
    r.name = name;
    r.input_vertices = m.number_of_vertices();
    try {
      for (int k = 0; k < 2; ++k) {
        const double angle = k == 0 ? 25 : 30;
        std::vector<double> times, coordinate_times, subdivision_times;
        for (int rep = 0; rep < repeat; ++rep) {
          const Timing plain = time_refinement<Tri>(m, angle);
          times.push_back(plain.refine_ms);
          r.vertices[k] = plain.vertices;
          r.budget[k] = plain.budget;
          r.min_refinable[k] = plain.min_refinable;
          if (coordinates) {
            const Timing c = time_refinement<Coordinates_tri>(m, angle);
            coordinate_times.push_back(c.refine_ms);
            subdivision_times.push_back(c.subdivision_ms);
            if (c.vertices != plain.vertices) std::cerr << name << ": integer coordinates change the refinement\n";
          }
        }
        r.coordinates_ms[k] = median(coordinate_times);
        r.subdivision_ms[k] = median(subdivision_times);
        r.ms[k] = median(times);
      }
    } catch (const std::exception& e) {
      std::cerr << name << ": " << e.what() << "\n";
      continue;
    }
    rows.push_back(r);
  }
  if (coordinates) {
    std::printf("| mesh | input vertices | ms at 25 | with coordinates | ratio | subdivision ms | vertices at 25 "
                "| ms at 30 | with coordinates | ratio | subdivision ms | vertices at 30 | budget hit |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  } else {
    std::printf("| mesh | input vertices | ms at 25 | vertices at 25 | ms at 30 | vertices at 30 | budget hit |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---|\n");
  }
  std::vector<double> med25, med30, ratio25, ratio30, sub25, sub30;
  for (const Row& r : rows) {
    const char* budget = (r.budget[0] || r.budget[1]) ? "yes" : "no";
    if (coordinates)
      std::printf("| %s | %zu | %.1f | %.1f | %.2f | %.1f | %zu | %.1f | %.1f | %.2f | %.1f | %zu | %s |\n",
                  r.name.c_str(), r.input_vertices, r.ms[0], r.coordinates_ms[0], r.coordinates_ms[0] / r.ms[0],
                  r.subdivision_ms[0], r.vertices[0], r.ms[1], r.coordinates_ms[1], r.coordinates_ms[1] / r.ms[1],
                  r.subdivision_ms[1], r.vertices[1], budget);
    else
      std::printf("| %s | %zu | %.1f | %zu | %.1f | %zu | %s |\n", r.name.c_str(), r.input_vertices, r.ms[0],
                  r.vertices[0], r.ms[1], r.vertices[1], budget);
    if (r.input_vertices >= min_vertices) {
      med25.push_back(r.ms[0]);
      med30.push_back(r.ms[1]);
      ratio25.push_back(r.coordinates_ms[0] / r.ms[0]);
      ratio30.push_back(r.coordinates_ms[1] / r.ms[1]);
      sub25.push_back(r.subdivision_ms[0]);
      sub30.push_back(r.subdivision_ms[1]);
    }
  }
  std::printf("\nmedian over %zu meshes of >= %zu vertices: %.1f ms at 25 degrees, %.1f ms at 30 degrees (%d repeats)\n",
              med25.size(), min_vertices, median(med25), median(med30), repeat);
  if (coordinates)
    std::printf("with integer coordinates: median ratio %.2f at 25 degrees, %.2f at 30 degrees; median common "
                "subdivision %.1f ms at 25, %.1f ms at 30\n",
                median(ratio25), median(ratio30), median(sub25), median(sub30));
  return 0;
}
