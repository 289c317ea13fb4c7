// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `refine` subcommand of the `intrinsic` tool:
//
//   intrinsic refine IN [--min-angle DEG] [--max-circumradius R] [--max-insertions N]
//                       [--odt ITERATIONS] [--kernel filtered|double|exact] [--out OUT.itri]
//                       [--common-subdivision OUT.{off,ply,obj}] [--write-input OUT.off]
//                       [--no-correspondence]
//
// What it shares with the other commands is in cli_common.h.

#ifndef INTRINSIC_CLI_COMMAND_REFINE_H
#define INTRINSIC_CLI_COMMAND_REFINE_H

#include "cli_common.h"
#include "common_subdivision_option.h"
#include "correspondence_option.h"
#include "location_options.h"

#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

constexpr const char* refine_usage_text =
    "usage: intrinsic refine IN [--min-angle DEG] [--max-circumradius R] [--max-insertions N]\n"
    "                           [--odt ITERATIONS] [--kernel filtered|double|exact] [--out OUT.itri]\n"
    "                           [--common-subdivision OUT.{off,ply,obj}] [--write-input OUT.off]\n"
    "                           [--no-correspondence]\n"
    "\n"
    "Reads the surface mesh IN, builds its intrinsic triangulation, refines it by\n"
    "intrinsic Delaunay refinement (Chew's second algorithm; boundary edges are\n"
    "segments) and prints one JSON line on stdout.\n"
    "\n"
    "options:\n"
    "  --min-angle DEG         minimum angle in degrees, in (0, 35] (default 25; up to 30\n"
    "                          guaranteed where cone and boundary angles are >= 60)\n"
    "  --max-circumradius R    also refine faces of circumradius above R > 0\n"
    "  --max-insertions N      budget of vertex insertions (default 20 n + 100000)\n"
    "  --odt ITERATIONS        optimal Delaunay smoothing of the inserted vertices, at\n"
    "                          most ITERATIONS <= 1000 rounds (fewer once converged)\n"
    "  --kernel K              'filtered' (default), 'double' or 'exact' (slow)\n"
    "  --out FILE, -o FILE     also write the result in the .itri format: where every\n"
    "                          vertex lies on the input (file vertex and face numbers)\n"
    "                          and the integer coordinates\n"
    "  --write-input FILE      write the mesh the locations refer to (.off; differs\n"
    "                          from IN when its polygons were triangulated or repaired)\n"
    "  --no-correspondence     do not track where the vertices lie (faster; refuses\n"
    "                          --out and --common-subdivision, and --kernel exact)\n"
    "  --common-subdivision FILE\n"
    "                          refine while tracking integer coordinates and write the\n"
    "                          common subdivision of the refined and the input mesh to\n"
    "                          FILE (.off, .ply or .obj; 3D points on the input)\n"
    "  --correspondence C      'integer-coordinates' (default) or 'signposts' (with\n"
    "                          --kernel filtered or double): the correspondence\n"
    "                          tracked, --common-subdivision and --out built from it\n"
    "  --mollify, --mollify-delta D, --no-repair, --allow-non-manifold, --check,\n"
    "  --time-limit S\n"
    "                          as for 'intrinsic delaunay'\n"
    "  --progress              one updating line of progress on stderr (see\n"
    "                          'intrinsic delaunay --help')\n"
    "  --help, -h              print this help\n"
    "\n"
    "JSON keys: those of 'delaunay' (describing the result) plus min_angle_bound_deg,\n"
    "inserted_vertices, circumcenter_insertions, segment_splits, removed_vertices,\n"
    "rejected_circumcenters, skipped_faces, max_insertions_reached, bad_faces_left,\n"
    "min_angle_refinable_deg, exempt_faces, exempt_faces_by_reason {...}, odt {...}\n"
    "(with --odt), time_ms.refine, correspondence (integer_coordinates or none); with\n"
    "--common-subdivision also common_subdivision_vertices, common_subdivision_edges,\n"
    "common_subdivision_faces, time_ms.common_subdivision; with --out or --write-input\n"
    "locations_refer_to (file, or input: the mesh --write-input writes); with\n"
    "--write-input input_written, time_ms.write_input.\n";

// The largest --odt: the smoothing stops by itself once no vertex moves
// (internal/Refinement/odt_smoothing.h), so more would only bound a run
// that does not converge.
constexpr std::size_t max_odt_iterations = 1000;

struct Refine_options {
  Common_options base;
  double min_angle = 25;
  double max_circumradius = std::numeric_limits<double>::infinity();
  std::size_t max_insertions = 0;  // 0: the default budget
  bool have_max_insertions = false;
  std::size_t odt = 0;
  Location_options locations;
};

// Parses the arguments of `refine`; returns false if help was asked for.
inline bool parse_refine(int argc, char** argv, Refine_options& opt) {
  Common_options& b = opt.base;
  const bool parsed = parse_arguments(argc, argv, "refine", "intrinsic refine IN [options]", b.input, [&](std::string_view a,
                                                                                              int& i) {
    if (parse_location_option(a, i, argc, argv, opt.locations, true)) return true;
    if (parse_correspondence_option(a, i, argc, argv, b)) return true;
    if (matches_option(a, "--min-angle")) {
      opt.min_angle = parse_real_option(option_value(a, "--min-angle", i, argc, argv), "--min-angle");
      if (!(opt.min_angle > 0) || !(opt.min_angle <= 35))
        throw Usage_error("bad value for '--min-angle' (expected degrees in (0, 35])");
    } else if (matches_option(a, "--max-circumradius")) {
      opt.max_circumradius =
          parse_real_option(option_value(a, "--max-circumradius", i, argc, argv), "--max-circumradius");
      if (!(opt.max_circumradius > 0))
        throw Usage_error("bad value for '--max-circumradius' (expected a positive number)");
    } else if (matches_option(a, "--max-insertions")) {
      opt.max_insertions = parse_count_option(option_value(a, "--max-insertions", i, argc, argv), "--max-insertions");
      opt.have_max_insertions = true;
    } else if (matches_option(a, "--odt")) {
      const std::string v = option_value(a, "--odt", i, argc, argv);
      opt.odt = parse_count_option(v, "--odt");
      if (opt.odt > max_odt_iterations)
        throw Usage_error("bad value '" + v + "' for '--odt' (at most " + std::to_string(max_odt_iterations) +
                          " iterations; the smoothing stops earlier once it has converged)");
    } else if (matches_option(a, "--mollify-delta")) {
      b.mollify_delta = parse_mollify_delta(option_value(a, "--mollify-delta", i, argc, argv));
      b.mollify = true;
    } else {
      return parse_common_option(a, i, argc, argv, b, Kernel_options::accepted);
    }
    return true;
  });
  if (parsed) {
    check_correspondence_option(b, opt.locations.no_correspondence);
    refuse_without_correspondence(opt.locations, "--out", !b.out.empty(), "an .itri file records where every vertex lies");
    refuse_without_correspondence(opt.locations, "--common-subdivision", !b.common_subdivision.empty(),
                                  "it is built from the correspondence");
    refuse_without_correspondence(opt.locations, "--kernel exact", b.kernel == "exact",
                                  "the exact kernel always tracks integer coordinates");
  }
  return parsed;
}

inline Json_object quality_json(const IT::Face_quality_summary& q) {
  Json_object o;
  o.num("faces", q.faces)
      .real("min_angle_deg", q.min_angle_deg)
      .real("mean_min_angle_deg", q.mean_min_angle_deg)
      .real("max_angle_deg", q.max_angle_deg)
      .real("faces_below_30_deg", q.faces_below_30_deg)
      .real("area_ratio", q.area_ratio)
      .real("area_cv", q.area_cv);
  return o;
}

// min_angle_bound_deg ... exempt_faces_by_reason, max_circumradius, odt: what refinement did.
inline void add_refinement_keys(Json_object& j, const Refine_options& opt, const IT::Refinement_statistics& st) {
  Json_object exempt;
  exempt.num("small_input_angle_corner", st.exempt_small_input_angle_corner)
      .num("small_input_angle_segments", st.exempt_small_input_angle_segments);
  j.real("min_angle_bound_deg", opt.min_angle)
      .num("inserted_vertices", st.inserted_vertices)
      .num("circumcenter_insertions", st.circumcenter_insertions)
      .num("segment_splits", st.segment_splits)
      .num("removed_vertices", st.removed_vertices)
      .num("rejected_circumcenters", st.rejected_circumcenters)
      .num("skipped_faces", st.skipped_faces)
      .boolean("max_insertions_reached", st.max_insertions_reached)
      .num("bad_faces_left", st.bad_faces_left)
      .real("min_angle_refinable_deg", st.min_angle_refinable_deg)
      .num("exempt_faces", st.exempt_faces())
      .object("exempt_faces_by_reason", exempt);
  if (std::isfinite(opt.max_circumradius)) j.real("max_circumradius", opt.max_circumradius);
  if (opt.odt > 0) {
    Json_object o;
    o.num("iterations", st.odt_iterations)
        .num("moves", st.odt_moves)
        .num("lost_vertices", st.odt_lost_vertices)
        .object("before", quality_json(st.before_odt))
        .object("after", quality_json(st.after_odt));
    j.object("odt", o);
  }
}

template <class Traits, class Correspondence>
std::string run_refine(const Refine_options& opt, const Output_files& outputs, const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits, Correspondence>;
  const Common_options& b = opt.base;
  Step_times time(in.load_ms);

  auto t0 = Clock::now();
  Tri tr(in.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  const Prepared_input prepared = prepare_input(tr, b, in.scale, t0, time, After_mollify::require_nondegenerate);

  Time_limit::set_phase("refining");
  t0 = Clock::now();
  auto np = IT::parameters::min_angle(opt.min_angle)
                .max_circumradius(in.scale.to_computation(opt.max_circumradius))
                .odt_iterations(opt.odt)
                .progress(Progress_display::listener());
  const IT::Refinement_statistics st =
      opt.have_max_insertions ? IT::delaunay_refine(tr, np.max_insertions(opt.max_insertions))
                              : IT::delaunay_refine(tr, np);
  time.add("refine", t0);

  Time_limit::set_phase("computing the statistics");
  const Result_statistics after = result_statistics(tr, b.check, "refinement", time);
  const Common_subdivision_summary subdivision =
      write_common_subdivision_if_tracked(tr, in.mesh, in.scale, b.common_subdivision, outputs, time);
  if (!b.out.empty())
    outputs.write(b.out, [&](const std::string& path) { write_itri_with_locations(tr, path, in, time); });
  write_reference_mesh_if_asked(opt.locations, outputs, in, time);

  Json_object j;
  add_input_keys(j, "refine", b, Traits::name(), in, prepared);
  add_result_counts(j, tr, after, prepared);
  add_delaunay_keys(j, st.flips, after, prepared);
  add_refinement_keys(j, opt, st);
  add_option_keys(j, b, prepared, after);
  add_common_subdivision_keys(j, b.common_subdivision, subdivision);
  j.str("correspondence", correspondence_name<Correspondence>());
  add_location_keys(j, b.out, opt.locations, in.report);
  return finish_json(j, in, time);
}

inline int command_refine(int argc, char** argv) {
  Refine_options opt;
  if (!parse_refine(argc, argv, opt)) {
    std::cout << refine_usage_text;
    return 0;
  }
  Output_files outputs(opt.base.input,
                       {{"--out", opt.base.out}, {"--common-subdivision", opt.base.common_subdivision},
                        {"--write-input", opt.locations.write_input}});
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    return outputs.commit(dispatch_correspondence(opt.base, [&]<class Traits, class Correspondence>() {
      return run_refine<Traits, Correspondence>(opt, outputs, in);
    }, [&](auto& run) { return dispatch_kernel_tracking(opt.base, !opt.locations.no_correspondence, run); }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_REFINE_H
