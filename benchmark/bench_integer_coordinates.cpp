// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Integer coordinates benchmark (target bench_integer_coordinates): on each
// mesh, medians over --repeat runs (default 5, interleaved, after one warm-up
// round) of the CPU time of
//   plain      Intrinsic_triangulation<Filtered_intrinsic_traits>(mesh) + flip_to_Delaunay()
//   integer    the same with Integer_coordinates (coordinates updated by every flip)
//   subdiv     make_common_subdivision() of the flipped integer-coordinates triangulation
//   copy       common_subdivision_points() + copy_common_subdivision() into a Surface_mesh
// and prints a Markdown table: the overhead ratio integer / plain, the
// subdivision's size (V, E, F) and its time per subdivision face (constant
// per element = linear time).
//
// Usage: bench_integer_coordinates [--repeat N] [--no-loop-bunny] [mesh ...]
// Meshes as in bench_corpus_runner (corpus names, paths, bunny00_loop2);
// default: refined_elephant bunny00 blade armadillo bunny00_loop2.

#include "bench_common.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace intrinsic_bench;
using Traits = ITri::Filtered_intrinsic_traits;
using Plain = ITri::Intrinsic_triangulation<Traits>;
using Coords = ITri::Integer_coordinates_triangulation<Traits>;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

std::string fmt(double x, int digits = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

volatile std::size_t sink = 0;

struct Row {
  std::string name;
  std::size_t vertices = 0, faces = 0, flips = 0;
  std::vector<double> plain, integer, subdiv, copy;
  ITri::Common_subdivision_counts counts;
  std::string error;
};

} // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  bool loop_bunny = true;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = (std::max)(1, std::stoi(argv[++i]));
    else if (a == "--no-loop-bunny") loop_bunny = false;
    else if (a == "--help" || a == "-h") {
      std::cout << "usage: bench_integer_coordinates [--repeat N] [--no-loop-bunny] [mesh ...]\n";
      return 0;
    } else names.push_back(a);
  }
  if (names.empty())
    for (const auto& n : standard_meshes())
      if (loop_bunny || n != loop_bunny_name) names.push_back(n);

  std::vector<Row> rows;
  for (const std::string& name : names) {
    Row row;
    row.name = name;
    try {
      const Mesh& m = mesh(name);
      row.vertices = num_vertices(m);
      row.faces = num_faces(m);
      for (int r = -1; r < repeat; ++r) {  // r = -1: warm-up, untimed
        {
          const Stopwatch w;
          Plain t(m);
          sink = sink + t.flip_to_Delaunay();
          if (r >= 0) row.plain.push_back(w.cpu_ms());
        }
        const Stopwatch w1;
        Coords t(m);
        row.flips = t.flip_to_Delaunay();
        if (r >= 0) row.integer.push_back(w1.cpu_ms());
        const Stopwatch w2;
        const auto sub = ITri::make_common_subdivision(t);
        if (r >= 0) row.subdiv.push_back(w2.cpu_ms());
        row.counts = sub.counts();
        const Stopwatch w3;
        Mesh out;
        ITri::copy_common_subdivision(sub, ITri::common_subdivision_points(sub, m), out);
        if (r >= 0) row.copy.push_back(w3.cpu_ms());
        sink = sink + out.number_of_faces();
      }
    } catch (const std::exception& e) {
      row.error = e.what();
    }
    std::cerr << "[bench] " << name << " done" << (row.error.empty() ? "" : ": " + row.error) << "\n";
    rows.push_back(std::move(row));
  }

  std::cout << "Integer coordinates: medians of " << repeat << " runs, CPU ms (thread time)\n\n";
  std::cout << "| mesh | V | F | flips | plain build+flip | integer build+flip | ratio | common subdivision | "
               "subdivision V / E / F | ns per subdivision face | + copy to Surface_mesh | flip+subdivision |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      std::cout << "| " << r.name << " | error: " << r.error << " |\n";
      continue;
    }
    const double p = median(r.plain), ic = median(r.integer), s = median(r.subdiv), c = median(r.copy);
    std::cout << "| " << r.name << " | " << r.vertices << " | " << r.faces << " | " << r.flips << " | " << fmt(p)
              << " | " << fmt(ic) << " | " << fmt(ic / p, 2) << " | " << fmt(s) << " | " << r.counts.vertices
              << " / " << r.counts.edges << " / " << r.counts.faces << " | "
              << fmt(1e6 * s / double(r.counts.faces), 0) << " | " << fmt(c) << " | " << fmt(ic + s) << " |\n";
  }
  return 0;
}
