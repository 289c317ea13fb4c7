// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `delaunay` subcommand of the `intrinsic` tool:
//
//   intrinsic delaunay IN [--kernel filtered|double|exact] [--out OUT.itri] [--mollify]
//                         [--common-subdivision OUT.{off,ply,obj}] [--write-input OUT.off]
//   intrinsic delaunay IN --tufted [--kernel K] [--mollify]   (command_delaunay_tufted.h)
//
// reads a surface mesh, builds its intrinsic triangulation, flips it to the
// intrinsic Delaunay triangulation and prints one JSON line of statistics.

#ifndef INTRINSIC_CLI_COMMAND_DELAUNAY_H
#define INTRINSIC_CLI_COMMAND_DELAUNAY_H

#include "cli_common.h"
#include "command_delaunay_tufted.h"
#include "common_subdivision_option.h"
#include "correspondence_option.h"
#include "location_options.h"

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <string>

namespace {

constexpr const char* delaunay_usage_text =
    "usage: intrinsic delaunay IN [--kernel filtered|double|exact] [--out OUT.itri] [--mollify]\n"
    "                             [--common-subdivision OUT.{off,ply,obj}] [--write-input OUT.off]\n"
    "\n"
    "Reads the surface mesh IN (OFF, OBJ, PLY or STL; repaired if needed, polygons\n"
    "triangulated), builds its intrinsic triangulation from the edge lengths, flips\n"
    "it to the intrinsic Delaunay triangulation and prints one JSON line on stdout.\n"
    "\n"
    "options:\n"
    "  --kernel K           number traits: 'filtered' (default; double lengths,\n"
    "                       exact predicates), 'double' (double lengths and\n"
    "                       predicates) or 'exact' (exact algebraic lengths; slow)\n"
    "  --out FILE, -o FILE  also write the triangulation to FILE in the .itri format\n"
    "  --mollify            accept degenerate faces and mollify the lengths first\n"
    "                       (intrinsic mollification, relative delta 1e-5)\n"
    "  --mollify-delta D    like --mollify with relative delta D in (0, 1]\n"
    "  --no-repair          reject a file that needs connectivity repair\n"
    "  --allow-non-manifold repair non-manifold edges and vertices by duplicating\n"
    "                       vertices (rejected by default)\n"
    "  --tufted             keep non-manifold edges and vertices: read IN as a\n"
    "                       triangle soup, build its tufted cover (each triangle\n"
    "                       twice, glued in their order around each edge; Sharp &\n"
    "                       Crane 2020), flip it to Delaunay and assemble its\n"
    "                       Laplacian over the input vertices. JSON keys then: input,\n"
    "                       format, kernel, tufted, file_vertices, file_faces,\n"
    "                       input_vertices, input_faces, input_edges,\n"
    "                       input_boundary_edges, non_manifold_edges,\n"
    "                       non_manifold_vertices, degenerate_faces, cover_vertices,\n"
    "                       cover_edges, cover_faces, flips, non_delaunay_edges,\n"
    "                       laplacian_nonnegative_weights, laplacian_min_weight,\n"
    "                       area, mollify_epsilon (with --mollify), repairs {...},\n"
    "                       time_ms {load, build, mollify, flip, laplacian, total};\n"
    "                       --out, --common-subdivision and --no-repair do not apply\n"
    "  --check              also run the (slow) full validity check\n"
    "  --time-limit S       end with an error line after S seconds (wall clock) of\n"
    "                       work; nothing is written then\n"
    "  --common-subdivision FILE\n"
    "                       track integer coordinates and write the common\n"
    "                       subdivision of the input and the Delaunay triangulation\n"
    "                       to FILE (.off, .ply or .obj; polygons, 3D positions on\n"
    "                       the input); --out then also stores the coordinates\n"
    "  --correspondence C   'integer-coordinates' (default) or 'signposts': track\n"
    "                       it (--kernel filtered or double for signposts) and build\n"
    "                       --common-subdivision and --out from it\n"
    "  --write-input FILE   write the mesh the .itri locations refer to (.off;\n"
    "                       differs from IN when its polygons were triangulated or\n"
    "                       repaired)\n"
    "  --progress           one updating line on stderr: the phase, counts and an\n"
    "                       ETA (refinement, simplification, common subdivision),\n"
    "                       ended by a newline (every command takes it; see\n"
    "                       doc/cli.md, Progress); stdout keeps the JSON line only\n"
    "  --help, -h           print this help\n"
    "\n"
    "JSON keys: input, format, kernel, file_vertices, file_faces, input_vertices,\n"
    "input_faces, input_edges, vertices, edges, faces, boundary_edges, degenerate_faces,\n"
    "input_non_delaunay_edges, flips, non_delaunay_edges, non_delaunay_edges_native,\n"
    "non_delaunay_edges_rounded,\n"
    "input_min_angle_deg, min_angle_deg, max_angle_deg, mollify_epsilon (with\n"
    "--mollify), valid (with --check), out (with --out), repairs {...},\n"
    "common_subdivision_vertices, common_subdivision_edges, common_subdivision_faces\n"
    "(with --common-subdivision), locations_refer_to (with --out or --write-input:\n"
    "file, or input: the mesh --write-input writes), input_written (with --write-input),\n"
    "time_ms {load, build, mollify, flip, stats, common_subdivision, write, write_input, total}.\n"
    "non_delaunay_edges is always counted with an exact predicate on the stored\n"
    "lengths: the filtered kernel's for double lengths (filtered, double), the exact\n"
    "kernel's on its exact lengths (exact); non_delaunay_edges_native with the\n"
    "predicate of the chosen kernel; non_delaunay_edges_rounded with the filtered\n"
    "predicate on the lengths rounded to double.\n";

// Parses the arguments of `delaunay`; returns false if help was asked for.
inline bool parse_delaunay(int argc, char** argv, Common_options& opt, Location_options& locations, bool& tufted) {
  return parse_arguments(argc, argv, "delaunay", "intrinsic delaunay IN [options]", opt.input,
                         [&](std::string_view a, int& i) {
                           if (parse_location_option(a, i, argc, argv, locations, false)) return true;
                           if (parse_correspondence_option(a, i, argc, argv, opt)) return true;
                           if (parse_common_option(a, i, argc, argv, opt, Kernel_options::accepted)) return true;
                           if (a == "--tufted") return tufted = true;
                           if (!matches_option(a, "--mollify-delta")) return false;
                           opt.mollify_delta = parse_mollify_delta(option_value(a, "--mollify-delta", i, argc, argv));
                           opt.mollify = true;
                           return true;
                         });
}

// The delaunay command, for one kernel and correspondence.
template <class Traits, class Correspondence>
std::string run_delaunay(const Common_options& opt, const Location_options& locations, const Output_files& outputs,
                         const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits, Correspondence>;
  Step_times time(in.load_ms);

  auto t0 = Clock::now();
  Tri tr(in.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  const Prepared_input prepared = prepare_input(tr, opt, in.scale, t0, time, After_mollify::require_nondegenerate);

  Time_limit::set_phase("flipping to Delaunay");
  t0 = Clock::now();
  const std::size_t flips = tr.flip_to_Delaunay();
  time.add("flip", t0);

  Time_limit::set_phase("computing the statistics");
  const Result_statistics after = result_statistics(tr, opt.check, "flipping", time);
  const Common_subdivision_summary subdivision =
      write_common_subdivision_if_tracked(tr, in.mesh, in.scale, opt.common_subdivision, outputs, time);
  if (!opt.out.empty())
    outputs.write(opt.out, [&](const std::string& path) { write_itri_with_locations(tr, path, in, time); });
  write_reference_mesh_if_asked(locations, outputs, in, time);

  Json_object j;
  add_input_keys(j, "delaunay", opt, Traits::name(), in, prepared);
  add_result_counts(j, tr, after, prepared);
  add_delaunay_keys(j, flips, after, prepared);
  add_option_keys(j, opt, prepared, after);
  add_common_subdivision_keys(j, opt.common_subdivision, subdivision);
  add_correspondence_key<Correspondence>(j, opt);
  add_location_keys(j, opt.out, locations, in.report);
  return finish_json(j, in, time);
}

inline int command_delaunay(int argc, char** argv) {
  Common_options opt;
  Location_options locations;
  bool tufted = false;
  if (!parse_delaunay(argc, argv, opt, locations, tufted)) {
    std::cout << delaunay_usage_text;
    return 0;
  }
  if (tufted) {
    if (!locations.write_input.empty()) throw Usage_error("--tufted writes no triangulation: --write-input does not apply");
    return command_delaunay_tufted(opt);
  }
  check_correspondence_option(opt, false);
  Output_files outputs(opt.input, {{"--out", opt.out}, {"--common-subdivision", opt.common_subdivision},
                                   {"--write-input", locations.write_input}});
  return run_on_input(opt, [&](const Loaded_input& in) {
    return outputs.commit(dispatch_correspondence(opt, [&]<class Traits, class Correspondence>() {
      return run_delaunay<Traits, Correspondence>(opt, locations, outputs, in);
    }, [&](auto& run) { return dispatch_kernel(opt, run); }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_DELAUNAY_H
