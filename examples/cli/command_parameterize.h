// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `parameterize` subcommand of the `intrinsic` CLI (what it shares with
// the other commands is in cli_common.h):
//
//   intrinsic parameterize IN --target disk [--boundary circle|fixed]
//                             [--kernel filtered|double|exact] [--mollify]
//                             [--no-repair] [--allow-non-manifold] [--time-limit S]
//
// Reads IN, builds its intrinsic triangulation, computes the discrete
// conformal map of the disk (conformal_equivalence, doc/conformal.md), lays
// it out (conformal_layout) and prints one JSON line.
#ifndef INTRINSIC_CLI_COMMAND_PARAMETERIZE_H
#define INTRINSIC_CLI_COMMAND_PARAMETERIZE_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_equivalence.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_layout.h>

namespace {

constexpr const char* parameterize_usage_text =
    "usage: intrinsic parameterize IN --target disk [--boundary circle|fixed]\n"
    "                              [--kernel filtered|double|exact] [options]\n"
    "\n"
    "Discrete conformal map (Gillespie, Springborn & Crane 2021) of the disk IN\n"
    "(connected, one boundary loop, genus 0): log scale factors by Newton's method\n"
    "on Springborn's energy, the triangulation kept decorated Delaunay by Ptolemy\n"
    "flips, then the flat metric laid out in the plane.\n"
    "\n"
    "  --target disk              the target (required); sphere and cones are not\n"
    "                             available yet\n"
    "  --boundary circle|fixed    the boundary vertices on a circle (default), or\n"
    "                             the boundary lengths kept\n"
    "  --kernel K                 number traits of the input lengths: 'filtered'\n"
    "                             (default), 'double' or 'exact'\n"
    "  --mollify, --no-repair, --allow-non-manifold, --time-limit S\n"
    "                             as for 'intrinsic delaunay'\n"
    "  --help, -h                 print this help\n"
    "\n"
    "Output: one JSON object on stdout with the keys command, input, vertices,\n"
    "cone_vertices (0: a disk has no cones), boundary, converged, ptolemy_flips,\n"
    "newton_iterations, max_angle_error (radians), flipped_triangles,\n"
    "degenerate_triangles, simple_boundary, time_ms (load, build, solve, layout,\n"
    "total). The map itself is not written (no --out yet).\n";

struct Parameterize_options {
  Common_options base;
  std::string target;
  std::string boundary = "circle";
};

// Parses the arguments of `parameterize`; returns false if help was asked for.
inline bool parse_parameterize(int argc, char** argv, Parameterize_options& opt) {
  const bool parsed = parse_arguments(
      argc, argv, "parameterize", "intrinsic parameterize IN --target disk", opt.base.input,
      [&](std::string_view a, int& i) {
        if (matches_option(a, "--target")) {
          opt.target = option_value(a, "--target", i, argc, argv);
          if (opt.target == "sphere" || opt.target == "cones")
            throw Usage_error("'--target " + opt.target + "' is not available yet (only '--target disk')");
          if (opt.target != "disk")
            throw Usage_error("unknown target '" + opt.target + "' (expected disk)");
        } else if (matches_option(a, "--boundary")) {
          opt.boundary = option_value(a, "--boundary", i, argc, argv);
          if (opt.boundary != "circle" && opt.boundary != "fixed")
            throw Usage_error("unknown boundary '" + opt.boundary + "' (expected circle or fixed)");
        } else if (matches_option(a, "--out") || a == "-o") {
          throw Usage_error("'parameterize' writes no map yet (no '--out')");
        } else {
          return parse_common_option(a, i, argc, argv, opt.base, Kernel_options::kernel_only);
        }
        return true;
      });
  if (parsed && opt.target.empty()) throw Usage_error("missing '--target disk' for 'parameterize'");
  return parsed;
}

template <class Traits>
std::string run_parameterize(const Parameterize_options& opt, const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits>;
  const Common_options& b = opt.base;
  Step_times time(in.load_ms);

  auto t0 = Clock::now();
  Tri tr(in.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  prepare_input(tr, b, in.scale, t0, time, After_mollify::require_nondegenerate);

  Time_limit::set_phase("computing the conformal map");
  t0 = Clock::now();
  const auto r = IT::conformal_equivalence(
      tr, IT::Conformal_target::disk(opt.boundary == "circle" ? IT::Disk_boundary::circle
                                                               : IT::Disk_boundary::fixed_lengths));
  time.add("solve", t0);
  t0 = Clock::now();
  const IT::Conformal_layout lay = IT::conformal_layout(r);
  time.add("layout", t0);

  Json_object j;
  j.str("command", "parameterize")
      .str("input", b.input)
      .str("kernel", Traits::name())
      .str("target", opt.target)
      .str("boundary", opt.boundary)
      .num("vertices", tr.number_of_vertices())
      .num("cone_vertices", std::size_t(0))
      .boolean("converged", r.converged)
      .num("ptolemy_flips", r.ptolemy_flips)
      .num("newton_iterations", r.newton_iterations)
      .real("max_angle_error", r.max_angle_error)
      .num("flipped_triangles", lay.flipped_triangles)
      .num("degenerate_triangles", lay.degenerate_triangles)
      .boolean("simple_boundary", lay.boundary_is_simple);
  return finish_json(j, in, time);
}

inline int command_parameterize(int argc, char** argv) {
  Parameterize_options opt;
  if (!parse_parameterize(argc, argv, opt)) {
    std::cout << parameterize_usage_text;
    return 0;
  }
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    return dispatch_traits(opt.base, [&]<class Traits>() { return run_parameterize<Traits>(opt, in); });
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_PARAMETERIZE_H
