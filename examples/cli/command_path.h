// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `path` subcommand of the `intrinsic` tool:
//
//   intrinsic path IN --from A --to B [--out PATH.obj] [--kernel filtered|double|exact]
//   intrinsic path IN --bezier A,B,C,... [--rounds R] [--out PATH.obj]
//
// A geodesic path between two input vertices by FlipOut
// (Geodesics/Flip_geodesic_path.h), or a Bezier curve of control vertices
// (Geodesics/Flip_geodesic_Bezier_curve.h), written as an OBJ polyline on the input.

#ifndef INTRINSIC_CLI_COMMAND_PATH_H
#define INTRINSIC_CLI_COMMAND_PATH_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/Geodesics/Flip_geodesic_Bezier_curve.h>
#include <CGAL/Intrinsic_triangulations/Geodesics/Flip_geodesic_path.h>

#include <charconv>
#include <fstream>
#include <string>
#include <vector>

namespace {

constexpr const char* path_usage_text =
    "usage: intrinsic path IN --from A --to B [--out PATH.obj] [--kernel filtered|double|exact]\n"
    "       intrinsic path IN --bezier A,B,C,... [--rounds R] [--out PATH.obj]\n"
    "\n"
    "Reads the surface mesh IN and computes a geodesic path from input vertex A to\n"
    "input vertex B by FlipOut (edge flips of the intrinsic triangulation, from the\n"
    "shortest edge paths inside corridors of faces that Steiner-point graphs find),\n"
    "or with --bezier the Bezier curve of the control vertices A, B, C, ... by de\n"
    "Casteljau subdivision with geodesics; prints one JSON line on stdout.\n"
    "\n"
    "options:\n"
    "  --from A                the first vertex: an input vertex number (from 0, in\n"
    "                          file order) (required)\n"
    "  --to B                  the last vertex, another input vertex (required)\n"
    "  --bezier A,B,...        instead of --from and --to: the control vertices (at\n"
    "                          least two, input vertex numbers) of a Bezier curve\n"
    "  --rounds R              de Casteljau subdivision rounds of --bezier (0 to 12,\n"
    "                          default 4)\n"
    "  --out FILE, -o FILE     write the path on the input surface as an OBJ polyline:\n"
    "                          'v x y z' per point (A, each crossing of an input edge,\n"
    "                          each vertex passed through, B), then one 'l' line\n"
    "  --kernel K              'filtered' (default), 'double' or 'exact' (slow)\n"
    "  --steiner-points K      Steiner points on an edge of the mean length of the\n"
    "                          graph that chooses the start's corridor of faces\n"
    "                          (default 2; 0: the shortest edge path, fastest)\n"
    "  --start-paths M         shorten M starts (K, K-1, ... points) and keep the\n"
    "                          shortest geodesic (default 3)\n"
    "  --no-repair, --allow-non-manifold, --time-limit S, --progress\n"
    "                          as for 'intrinsic delaunay'\n"
    "  --help, -h              print this help\n"
    "\n"
    "JSON keys: command, input, format, kernel, from, to, steiner_points,\n"
    "start_paths, length, initial_length,\n"
    "flips, segments (intrinsic edges of the path), initial_segments, shortenings,\n"
    "converged, smallest_wedge_angle_deg, points (of the polyline), out (with --out),\n"
    "with --bezier also bezier (the control vertices), rounds, polygon_vertices,\n"
    "inserted_vertices (from and to are the first and last control vertices),\n"
    "time_ms {load, build, path, trace, write, total}. Lengths are in the unit of the file.\n";

struct Path_options {
  Common_options base;
  long long from = -1, to = -1;
  std::vector<long long> bezier;  // control vertices, with --bezier
  unsigned steiner_points = 2, start_paths = 3, rounds = 4;
  bool rounds_given = false;
};

inline long long parse_vertex_number(const std::string& v, const char* option) {
  unsigned long long n = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
  if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size() || n > (1ull << 40))
    throw Usage_error("bad vertex '" + v + "' for '" + option + "' (expected a vertex number from 0)");
  return static_cast<long long>(n);
}

// A comma-separated list of vertex numbers.
inline std::vector<long long> parse_vertex_list(const std::string& v, const char* option) {
  std::vector<long long> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = v.find(',', start);
    out.push_back(parse_vertex_number(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                                      option));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() < 2)
    throw Usage_error("bad value '" + v + "' for '" + option + "' (expected at least two vertex numbers, as in 0,5,9)");
  return out;
}

// Parses the arguments of `path`; returns false if help was asked for.
inline bool parse_path(int argc, char** argv, Path_options& opt) {
  Common_options& b = opt.base;
  const bool parsed = parse_arguments(argc, argv, "path", "intrinsic path IN --from A --to B [options]", b.input,
                                      [&](std::string_view a, int& i) {
    if (matches_option(a, "--from")) opt.from = parse_vertex_number(option_value(a, "--from", i, argc, argv), "--from");
    else if (matches_option(a, "--to")) opt.to = parse_vertex_number(option_value(a, "--to", i, argc, argv), "--to");
    else if (matches_option(a, "--steiner-points"))
      opt.steiner_points =
          parse_count_in_range(option_value(a, "--steiner-points", i, argc, argv), "--steiner-points", 0, 64);
    else if (matches_option(a, "--bezier")) opt.bezier = parse_vertex_list(option_value(a, "--bezier", i, argc, argv), "--bezier");
    else if (matches_option(a, "--rounds")) {
      opt.rounds = parse_count_in_range(option_value(a, "--rounds", i, argc, argv), "--rounds", 0, 12);
      opt.rounds_given = true;
    } else if (matches_option(a, "--start-paths"))
      opt.start_paths = parse_count_in_range(option_value(a, "--start-paths", i, argc, argv), "--start-paths", 1, 16);
    else if (a == "--mollify" || matches_option(a, "--mollify-delta") || a == "--check") return false;
    else return parse_common_option(a, i, argc, argv, b, Kernel_options::kernel_only);
    return true;
  });
  if (parsed && !opt.bezier.empty()) {
    if (opt.from >= 0 || opt.to >= 0)
      throw Usage_error("'--bezier' gives the curve's vertices: drop '--from' and '--to'");
    opt.from = opt.bezier.front();
    opt.to = opt.bezier.back();
    return parsed;
  }
  if (parsed && opt.rounds_given) throw Usage_error("'--rounds' needs '--bezier A,B,...' (the control vertices)");
  if (parsed && opt.from < 0) throw Usage_error("missing '--from A' (the first vertex) for 'path'");
  if (parsed && opt.to < 0) throw Usage_error("missing '--to B' (the last vertex) for 'path'");
  if (parsed && opt.from == opt.to)
    throw Usage_error("'--from' and '--to' are the same vertex " + std::to_string(opt.from) +
                      " (a path needs two different vertices)");
  return parsed;
}

// The first of `ends` not in the connected component of the first (-1 if none): a
// breadth-first walk, linear in the component.
template <class Tri>
long long first_unreachable(const Tri& t, const std::vector<long long>& ends) {
  std::vector<char> seen(t.complex().vertex_capacity(), 0);
  std::vector<IT::Vertex_index> stack{IT::Vertex_index{IT::size_type(ends.front())}};
  seen[std::size_t(ends.front())] = 1;
  while (!stack.empty()) {
    const IT::Vertex_index v = stack.back();
    stack.pop_back();
    for (const IT::Vertex_index w : t.vertices_around_target(v))
      if (!seen[w.idx()]) {
        seen[w.idx()] = 1;
        stack.push_back(w);
      }
  }
  for (const long long v : ends)
    if (!seen[std::size_t(v)]) return v;
  return -1;
}

inline std::string list_of(const std::vector<long long>& vertices) {
  std::string list;
  for (const long long v : vertices) {
    if (!list.empty()) list += ',';
    list += std::to_string(v);
  }
  return list;
}

inline std::string obj_number(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, std::size_t(r.ptr - buf));
}

template <class Traits>
std::string run_path(const Path_options& opt, const Output_files& outputs, const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits, IT::Integer_coordinates<Traits>>;
  const Common_options& b = opt.base;
  const std::size_t n = in.mesh.number_of_vertices();
  const std::vector<long long> ends =
      opt.bezier.empty() ? std::vector<long long>{opt.from, opt.to} : opt.bezier;
  for (const long long v : ends)
    if (std::size_t(v) >= n)
      throw Usage_error("vertex " + std::to_string(v) + " is not a vertex of '" + b.input + "' (it has " +
                        std::to_string(n) + " vertices, numbered from 0)");
  Step_times time(in.load_ms);
  Time_limit::set_phase("building");
  auto t0 = Clock::now();
  Tri t(in.mesh);
  time.add("build", t0);

  Time_limit::set_phase(opt.bezier.empty() ? "shortening the path" : "subdividing the curve");
  t0 = Clock::now();
  const long long unreachable = first_unreachable(t, ends);
  if (unreachable >= 0)
    throw IT::Input_error("vertex " + std::to_string(unreachable) + " cannot be reached from vertex " +
                          std::to_string(ends.front()) + " in '" + b.input + "' (another connected component)");
  const auto np = IT::parameters::steiner_points_per_edge(opt.steiner_points).start_paths(opt.start_paths);
  IT::Geodesic_path<typename Traits::FT> r;
  IT::Geodesic_Bezier_curve<typename Traits::FT> curve;
  if (opt.bezier.empty()) {
    r = IT::flip_geodesic_path(t, IT::Vertex_index{IT::size_type(opt.from)}, IT::Vertex_index{IT::size_type(opt.to)},
                               np);
  } else {
    std::vector<IT::Vertex_index> control;
    for (const long long v : opt.bezier) control.push_back(IT::Vertex_index{IT::size_type(v)});
    curve = IT::flip_geodesic_Bezier_curve(t, control, np.subdivision_rounds(opt.rounds));
    r.halfedges = curve.halfedges;
    r.length = curve.length;
    r.flips = curve.flips;
    r.converged = curve.converged;
  }
  time.add("path", t0);

  Time_limit::set_phase("tracing the path");
  t0 = Clock::now();
  std::vector<Mesh::Point> points;
  for (const auto& p : IT::trace_path_on_input(t, r.halfedges))
    points.push_back(scaled_point(IT::point_on_input(t.correspondence().input(), p, [&](std::size_t i) {
                                    return in.mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
                                  }),
                                  in.scale.exponent));
  time.add("trace", t0);

  if (!b.out.empty()) {
    t0 = Clock::now();
    outputs.write(b.out, [&](const std::string& path) {
      std::ofstream f(path, std::ios::binary);
      if (opt.bezier.empty())
        f << "# geodesic path from vertex " << opt.from << " to vertex " << opt.to << " of " << b.input << '\n';
      else
        f << "# Bezier curve of the control vertices " << list_of(opt.bezier) << " of " << b.input << '\n';
      for (const Mesh::Point& p : points)
        f << "v " << obj_number(p.x()) << ' ' << obj_number(p.y()) << ' ' << obj_number(p.z()) << '\n';
      f << 'l';
      for (std::size_t i = 1; i <= points.size(); ++i) f << ' ' << i;
      f << '\n';
      if (!f.flush()) throw IT::Intrinsic_error("cannot write '" + b.out + "'");
    });
    time.add("write", t0);
  }

  Json_object j;
  j.str("command", "path")
      .str("input", b.input)
      .str("format", in.report.format)
      .str("kernel", Traits::name())
      .num("from", std::size_t(opt.from))
      .num("to", std::size_t(opt.to))
      .num("steiner_points", std::size_t(opt.steiner_points))
      .num("start_paths", std::size_t(opt.start_paths))
      .real("length", in.scale.to_file(Traits::to_double(r.length)));
  if (opt.bezier.empty()) {
    j.real("initial_length", in.scale.to_file(Traits::to_double(r.initial_length)))
        .num("flips", r.flips)
        .num("segments", r.halfedges.size())
        .num("initial_segments", r.initial_segments)
        .num("shortenings", r.shortenings)
        .boolean("converged", r.converged)
        .real("smallest_wedge_angle_deg", r.smallest_wedge_angle * 180 / 3.141592653589793);
  } else {
    j.str("bezier", list_of(opt.bezier))
        .num("rounds", std::size_t(opt.rounds))
        .num("polygon_vertices", curve.polygon.size())
        .num("inserted_vertices", curve.inserted_vertices)
        .num("flips", r.flips)
        .num("segments", r.halfedges.size())
        .boolean("converged", r.converged);
  }
  j.num("points", points.size());
  if (!b.out.empty()) j.str("out", b.out);
  return finish_json(j, in, time);
}

inline int command_path(int argc, char** argv) {
  Path_options opt;
  if (!parse_path(argc, argv, opt)) {
    std::cout << path_usage_text;
    return 0;
  }
  Output_files outputs(opt.base.input, {{"--out", opt.base.out}});
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    return outputs.commit(dispatch_traits(opt.base, [&]<class Traits>() { return run_path<Traits>(opt, outputs, in); }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_PATH_H
