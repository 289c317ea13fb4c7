// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading a mesh file: `read_surface_mesh()` (checks, repair when needed, the
// halfedge structure) against CGAL's `IO::read_polygon_soup()` (the soup only)
// on the same file, interleaved, best and median of `--rounds` (default 3), with
// the phases of `Read_report::time_ms` of the best round.
//
//   bench_load [--rounds N] [FILE...]
//
// Without files: bunny00 after two Loop subdivisions (1.2M faces, generated
// and cached as in the other benchmarks) and the corpus's largest meshes.
// Output: one line per file, and a JSON line per file on stdout.

#include "bench_common.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace intrinsic_bench;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Wall-clock and thread CPU milliseconds (the CPU time is the steadier on a busy machine).
struct Times {
  double wall, cpu;
};

Times time_cgal_soup(const std::string& path, std::size_t& faces) {
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  const double c0 = thread_cpu_ms();
  const Clock::time_point t0 = Clock::now();
  if (!CGAL::IO::read_polygon_soup(path, points, polygons)) throw std::runtime_error("CGAL cannot read " + path);
  const Times t{ms_since(t0), thread_cpu_ms() - c0};
  faces = polygons.size();
  return t;
}

Times time_ours(const std::string& path, ITri::Read_report& report) {
  Mesh m;
  const double c0 = thread_cpu_ms();
  const Clock::time_point t0 = Clock::now();
  report = ITri::IO::read_surface_mesh(path, m);
  return {ms_since(t0), thread_cpu_ms() - c0};
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 3;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else files.push_back(a);
  }
  if (files.empty()) {
    make_loop_bunny(mesh("bunny00"));
    files.push_back((cache_dir() / (std::string(loop_bunny_name) + ".off")).string());
    for (const char* name : {"armadillo.off", "man.off", "bunny00.off", "elephant.off"})
      files.push_back(meshes_dir() + "/" + name);
  }
  std::printf("%-44s %9s %11s %11s %7s %11s | %7s %7s %7s %7s %7s\n", "file", "faces", "CGAL soup", "ours",
              "ratio", "ours med.", "read", "parse", "checks", "repair", "build");
  for (const std::string& path : files) {
    std::vector<double> cgal, ours, cgal_cpu, ours_cpu;
    ITri::Read_report best_report;
    double best = 1e300;
    std::size_t faces = 0;
    for (int r = 0; r < rounds; ++r) {  // interleaved: the two see the same machine state
      const Times tc = time_cgal_soup(path, faces);
      cgal.push_back(tc.wall);
      cgal_cpu.push_back(tc.cpu);
      ITri::Read_report rep;
      const Times to = time_ours(path, rep);
      ours.push_back(to.wall);
      ours_cpu.push_back(to.cpu);
      if (ours.back() < best) { best = ours.back(); best_report = rep; }
    }
    const double c = *std::min_element(cgal.begin(), cgal.end());
    const double cc = *std::min_element(cgal_cpu.begin(), cgal_cpu.end());
    const double oc = *std::min_element(ours_cpu.begin(), ours_cpu.end());
    const auto& t = best_report.time_ms;
    std::printf("%-44s %9zu %9.1f ms %9.1f ms %6.2fx %8.1f ms | %7.1f %7.1f %7.1f %7.1f %7.1f\n",
                std::filesystem::path(path).filename().string().c_str(), faces, c, best, best / c, median(ours),
                t.read, t.parse, t.checks, t.repair, t.build);
    std::cout << "{\"file\":\"" << path << "\",\"faces\":" << faces << ",\"cgal_soup_best_ms\":" << c
              << ",\"cgal_soup_median_ms\":" << median(cgal) << ",\"load_best_ms\":" << best
              << ",\"load_median_ms\":" << median(ours) << ",\"ratio_best\":" << best / c
              << ",\"cgal_soup_cpu_ms\":" << cc << ",\"load_cpu_ms\":" << oc << ",\"ratio_cpu\":" << oc / cc
              << ",\"phases_ms\":{\"read\":" << t.read << ",\"parse\":" << t.parse << ",\"checks\":" << t.checks
              << ",\"repair\":" << t.repair << ",\"build\":" << t.build << "}}" << std::endl;
  }
  return 0;
}
