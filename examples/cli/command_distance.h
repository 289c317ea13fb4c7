// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `distance` subcommand of the `intrinsic` tool:
//
//   intrinsic distance IN --source V[,V...] [--refine DEG] [--out DIST.csv]
//                         [--time-step-factor M] [--time-step-edges input|triangulation]
//                         [--kernel filtered|double|exact]
//
// Heat-method geodesic distances (Geodesics/Heat_method.h) from input
// vertices, written as `vertex,distance` per input vertex in file order.

#ifndef INTRINSIC_CLI_COMMAND_DISTANCE_H
#define INTRINSIC_CLI_COMMAND_DISTANCE_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/Geodesics/Heat_method.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

constexpr const char* distance_usage_text =
    "usage: intrinsic distance IN --source V[,V...] [--refine DEG] [--out DIST.csv]\n"
    "                             [--time-step-factor M] [--time-step-edges input|triangulation]\n"
    "                             [--kernel filtered|double|exact]\n"
    "\n"
    "Reads the surface mesh IN and computes approximate geodesic distances from the\n"
    "source vertices by the heat method on its intrinsic Delaunay triangulation,\n"
    "optionally refined; prints one JSON line on stdout.\n"
    "\n"
    "options:\n"
    "  --source V[,V...]       source vertices: input vertex numbers (from 0, in file\n"
    "                          order), separated by commas (required)\n"
    "  --refine DEG            refine the triangulation to a minimum angle of DEG\n"
    "                          degrees, in (0, 35], before the heat flows (0: no\n"
    "                          refinement, the default); the input vertices keep\n"
    "                          their distances through the integer coordinates\n"
    "  --out FILE, -o FILE     write 'vertex,distance' per input vertex in file\n"
    "                          order (a header line 'vertex,distance' first)\n"
    "  --time-step-factor M    the time step is M h^2, h the mean edge length (default 1)\n"
    "  --time-step-edges W     whose edges give h: 'input' (default) or 'triangulation'\n"
    "                          (the refined one)\n"
    "  --kernel K              'filtered' (default), 'double' or 'exact' (slow)\n"
    "  --no-repair, --allow-non-manifold, --time-limit S, --progress\n"
    "                          as for 'intrinsic delaunay'\n"
    "  --help, -h              print this help\n"
    "\n"
    "JSON keys: command, input, format, kernel, sources [...], vertices (input\n"
    "vertices, the rows of --out), triangulation_vertices, refine_min_angle_deg,\n"
    "inserted_vertices, flips, time_step, mean_edge_length, max_distance, out (with\n"
    "--out), time_ms {load, build, flip, refine, factor, solve, write, total}.\n"
    "Distances and lengths are in the unit of the file.\n";

struct Distance_options {
  Common_options base;
  std::vector<std::size_t> sources;
  double refine = 0;  // 0: no refinement
  double time_step_factor = 1;
  IT::Time_step_edges time_step_edges = IT::Time_step_edges::input;
};

// "V[,V...]": input vertex numbers; duplicates are dropped, the order kept.
inline std::vector<std::size_t> parse_source_list(const std::string& v) {
  std::vector<std::size_t> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = v.find(',', start);
    const std::string item = v.substr(start, end == std::string::npos ? std::string::npos : end - start);
    unsigned long long n = 0;
    const auto r = std::from_chars(item.data(), item.data() + item.size(), n);
    if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size())
      throw Usage_error("bad source '" + item + "' in '--source " + v +
                        "' (expected vertex numbers from 0 separated by commas)");
    if (std::find(out.begin(), out.end(), std::size_t(n)) == out.end()) out.push_back(std::size_t(n));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// Parses the arguments of `distance`; returns false if help was asked for.
inline bool parse_distance(int argc, char** argv, Distance_options& opt) {
  Common_options& b = opt.base;
  bool have_source = false;
  const bool parsed = parse_arguments(argc, argv, "distance", "intrinsic distance IN --source V[,V...] [options]",
                                      b.input, [&](std::string_view a, int& i) {
    if (matches_option(a, "--source")) {
      opt.sources = parse_source_list(option_value(a, "--source", i, argc, argv));
      have_source = true;
    } else if (matches_option(a, "--refine")) {
      const std::string v = option_value(a, "--refine", i, argc, argv);
      opt.refine = parse_real_option(v, "--refine");
      if (!(opt.refine >= 0) || !(opt.refine <= 35))
        throw Usage_error("bad value '" + v + "' for '--refine' (expected degrees in (0, 35], or 0 for none)");
    } else if (matches_option(a, "--time-step-factor")) {
      const std::string v = option_value(a, "--time-step-factor", i, argc, argv);
      opt.time_step_factor = parse_real_option(v, "--time-step-factor");
      if (!(opt.time_step_factor > 0))
        throw Usage_error("bad value '" + v + "' for '--time-step-factor' (expected a positive number)");
    } else if (matches_option(a, "--time-step-edges")) {
      const std::string v = option_value(a, "--time-step-edges", i, argc, argv);
      if (v == "input") opt.time_step_edges = IT::Time_step_edges::input;
      else if (v == "triangulation") opt.time_step_edges = IT::Time_step_edges::triangulation;
      else throw Usage_error("bad value '" + v + "' for '--time-step-edges' (expected input or triangulation)");
    } else if (a == "--mollify" || matches_option(a, "--mollify-delta") || a == "--check") {
      return false;
    } else {
      return parse_common_option(a, i, argc, argv, b, Kernel_options::kernel_only);
    }
    return true;
  });
  if (parsed && !have_source) throw Usage_error("missing '--source V[,V...]' (the source vertices) for 'distance'");
  return parsed;
}

template <class Traits>
std::string run_distance(const Distance_options& opt, const Output_files& outputs, const Loaded_input& in) {
  using Heat = IT::Heat_method<Mesh, Traits>;
  const Common_options& b = opt.base;
  const std::size_t n = in.mesh.number_of_vertices();
  for (const std::size_t s : opt.sources)
    if (s >= n)
      throw Usage_error("source vertex " + std::to_string(s) + " is not a vertex of '" + b.input + "' (it has " +
                        std::to_string(n) + " vertices, numbered from 0)");
  Step_times time(in.load_ms);
  Time_limit::set_phase("building and factoring");
  auto np = IT::parameters::time_step_factor(opt.time_step_factor).time_step_edges(opt.time_step_edges);
  const std::unique_ptr<Heat> heat = opt.refine > 0
                                         ? std::make_unique<Heat>(in.mesh, np.min_angle(opt.refine))
                                         : std::make_unique<Heat>(in.mesh, np);
  const IT::Heat_method_statistics& st = heat->statistics();
  time.json().real("build", st.build_ms, 3).real("flip", st.flip_ms, 3).real("refine", st.refine_ms, 3)
      .real("factor", st.factor_ms, 3);

  Time_limit::set_phase("solving");
  auto t0 = Clock::now();
  for (const std::size_t s : opt.sources) heat->add_source(Mesh::Vertex_index(static_cast<Mesh::size_type>(s)));
  std::vector<double> distance(n, 0.0);
  heat->estimate_geodesic_distances(CGAL::make_property_map(distance));
  for (double& d : distance) d = in.scale.to_file(d);
  time.add("solve", t0);

  if (!b.out.empty()) {
    t0 = Clock::now();
    outputs.write(b.out, [&](const std::string& path) {
      std::ofstream f(path, std::ios::binary);
      f << "vertex,distance\n";
      char buf[64];
      for (std::size_t i = 0; i < n; ++i) {
        const auto r = std::to_chars(buf, buf + sizeof buf, distance[i]);
        f << i << ',' << std::string_view(buf, std::size_t(r.ptr - buf)) << '\n';
      }
      if (!f.flush()) throw IT::Intrinsic_error("cannot write '" + b.out + "'");
    });
    time.add("write", t0);
  }

  std::string sources = "[";
  for (const std::size_t s : opt.sources) sources += (sources.size() > 1 ? "," : "") + std::to_string(s);
  sources += "]";
  Json_object j;
  j.str("command", "distance")
      .str("input", b.input)
      .str("format", in.report.format)
      .str("kernel", Traits::name())
      .raw("sources", sources)
      .num("vertices", n)
      .num("triangulation_vertices", st.vertices)
      .real("refine_min_angle_deg", opt.refine)
      .num("inserted_vertices", st.refined ? st.refinement.inserted_vertices : 0)
      .num("flips", st.flips)
      .real("time_step", in.scale.to_file(in.scale.to_file(st.time_step)))
      .real("mean_edge_length", in.scale.to_file(opt.time_step_edges == IT::Time_step_edges::input
                                                     ? st.input_mean_edge_length
                                                     : st.triangulation_mean_edge_length))
      .real("max_distance", distance.empty() ? 0.0 : *std::max_element(distance.begin(), distance.end()));
  if (!b.out.empty()) j.str("out", b.out);
  return finish_json(j, in, time);
}

inline int command_distance(int argc, char** argv) {
  Distance_options opt;
  if (!parse_distance(argc, argv, opt)) {
    std::cout << distance_usage_text;
    return 0;
  }
  Output_files outputs(opt.base.input, {{"--out", opt.base.out}});
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    return outputs.commit(dispatch_traits(opt.base, [&]<class Traits>() { return run_distance<Traits>(opt, outputs, in); }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_DISTANCE_H
