// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `simplify` subcommand of the `intrinsic` CLI (what it shares with the
// other commands is in cli_common.h):
//
//   intrinsic simplify IN --target-vertices N [--cost curvature|area|mixed:W]
//                         [--kernel filtered|double|exact] [--out OUT.itri]
//                         [--prolongation P.mtx] [--mollify] [--no-repair]
//                         [--allow-non-manifold] [--check] [--time-limit S]
//                         [--write-input OUT.off] [--no-correspondence]
//
// Reads IN, builds its intrinsic triangulation with Tracked_points (none with
// --no-correspondence), removes
// vertices (intrinsic simplification) down to N, and prints one JSON line.
#ifndef INTRINSIC_CLI_COMMAND_SIMPLIFY_H
#define INTRINSIC_CLI_COMMAND_SIMPLIFY_H

#include "cli_common.h"
#include "location_options.h"

#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>

#include <fstream>

namespace {

constexpr const char* simplify_usage_text =
    "usage: intrinsic simplify IN --target-vertices N\n"
    "                          [--cost curvature|area|mixed:W|transport[:W]]\n"
    "                          [--kernel filtered|double|exact] [--out OUT.itri]\n"
    "                          [--prolongation P.mtx] [--write-input OUT.off]\n"
    "                          [--no-correspondence] [options]\n"
    "\n"
    "Intrinsic simplification (Liu et al. 2023): flips the intrinsic triangulation of\n"
    "IN to Delaunay, then removes vertices, cheapest first, until N are left: each is\n"
    "flattened by a discrete conformal change, flipped to degree three and removed,\n"
    "and the Delaunay property is restored by local flips. Every input vertex keeps\n"
    "its location in the coarse triangulation.\n"
    "\n"
    "  --target-vertices N        the number of vertices to keep (required, N >= 1)\n"
    "  --cost curvature|area|mixed:W|transport[:W]\n"
    "                             the removal cost (default curvature; mixed:W is\n"
    "                             (1-W) curvature + W area, 0 <= W <= 1; transport:W\n"
    "                             the paper's curvature-transport metric with area\n"
    "                             weight W, default 0)\n"
    "  --kernel K                 number traits: 'filtered' (default), 'double' or\n"
    "                             'exact' (slow; see below)\n"
    "  --out OUT.itri, -o OUT     write the coarse triangulation (.itri)\n"
    "  --prolongation P.mtx       write the prolongation matrix (Matrix Market,\n"
    "                             input vertices x coarse vertices in .itri order)\n"
    "  --write-input FILE         write the mesh the .itri locations refer to (.off;\n"
    "                             differs from IN when its polygons were triangulated\n"
    "                             or repaired)\n"
    "  --no-correspondence        do not track where the removed vertices lie in the\n"
    "                             coarse triangulation (faster; refuses --prolongation;\n"
    "                             --out still locates every coarse vertex, an input one)\n"
    "  --mollify                  mollify degenerate faces first (delta 1e-5)\n"
    "  --no-repair, --allow-non-manifold, --check, --time-limit S\n"
    "                             as for 'intrinsic delaunay'\n"
    "  --progress                 one updating line of progress on stderr (see\n"
    "                             'intrinsic delaunay --help')\n"
    "  --help, -h                 print this help\n"
    "\n"
    "Output: one JSON object on stdout with the keys of 'intrinsic delaunay' that\n"
    "apply (vertices, edges, faces and non_delaunay_edges describe the result;\n"
    "flips counts the Delaunay flips) and removed_vertices, skipped (by reason:\n"
    "loop, flattening_failed, not_removable, last_face), skipped_vertices,\n"
    "target_vertices, cost, time_ms.simplify, correspondence (tracked_points or none);\n"
    "with --out or --write-input locations_refer_to (file, or input: the mesh\n"
    "--write-input writes); with --write-input input_written, time_ms.write_input.\n"
    "\n"
    "With --kernel exact, every decision taken on lengths is exact on the stored\n"
    "lengths: the Delaunay tests and flips (so the result is Delaunay by the exact\n"
    "predicate), the convexity of flipped diamonds, the strict triangle inequality\n"
    "of every face a scaling or a removal makes. The flattening is approximate: the\n"
    "scale factor that makes a vertex's angle sum 2 pi solves an equation in arc\n"
    "cosines that + - * / and square roots cannot solve, so it is found by Newton's\n"
    "method in double and the stored lengths are multiplied exactly by that rounded\n"
    "factor (the vertex is flat to about 1e-12 radians). Costs, tracked points and\n"
    "the prolongation are computed in double with every kernel.\n";

// The shared options simplify accepts: --kernel, but no --mollify-delta
// (mollify_delta stays 1e-5) and no --common-subdivision.
struct Simplify_options {
  Common_options base;
  std::string prolongation;
  std::string cost = "curvature";
  double mixed_weight = 0;
  std::size_t target = 0;
  bool have_target = false;
  Location_options locations;
};

// Parses the arguments of `simplify`; returns false if help was asked for.
inline bool parse_simplify(int argc, char** argv, Simplify_options& opt) {
  const bool parsed = parse_arguments(
      argc, argv, "simplify", "intrinsic simplify IN --target-vertices N", opt.base.input,
      [&](std::string_view a, int& i) {
        if (parse_location_option(a, i, argc, argv, opt.locations, true)) return true;
        if (matches_option(a, "--target-vertices")) {
          const std::string v = option_value(a, "--target-vertices", i, argc, argv);
          std::size_t n = 0;
          const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
          if (r.ec != std::errc() || r.ptr != v.data() + v.size() || n == 0)
            throw Usage_error("bad value '" + v + "' for '--target-vertices' (expected a positive integer)");
          opt.target = n;
          opt.have_target = true;
        } else if (matches_option(a, "--cost")) {
          const std::string v = option_value(a, "--cost", i, argc, argv);
          if (v == "curvature" || v == "area") {
            opt.cost = v;
          } else if (v == "transport") {
            opt.cost = "transport";
            opt.mixed_weight = 0;
          } else if (v.rfind("mixed:", 0) == 0 || v.rfind("transport:", 0) == 0) {
            const bool mixed = v[0] == 'm';
            const std::string w = v.substr(mixed ? 6 : 10);
            double x = -1;
            const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
            if (w.empty() || r.ec != std::errc() || r.ptr != w.data() + w.size() || !(x >= 0 && x <= 1))
              throw Usage_error("bad value '" + v + "' for '--cost' (" + (mixed ? "mixed" : "transport") +
                                ":W needs 0 <= W <= 1)");
            opt.cost = mixed ? "mixed" : "transport";
            opt.mixed_weight = x;
          } else {
            throw Usage_error("unknown cost '" + v + "' (expected curvature, area, mixed:W or transport[:W])");
          }
        } else if (matches_option(a, "--prolongation")) {
          opt.prolongation = option_value(a, "--prolongation", i, argc, argv);
        } else {
          return parse_common_option(a, i, argc, argv, opt.base, Kernel_options::kernel_only);
        }
        return true;
      });
  if (parsed && !opt.have_target) throw Usage_error("missing '--target-vertices N' for 'simplify'");
  if (parsed)
    refuse_without_correspondence(opt.locations, "--prolongation", !opt.prolongation.empty(),
                                  "the prolongation is built from the tracked points");
  return parsed;
}

// Writes P in Matrix Market coordinate format (1-based indices).
inline void write_matrix_market(const std::string& path, const Eigen::SparseMatrix<double>& P) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if (!os) throw IT::Intrinsic_error("cannot open '" + path + "' for writing");
  std::string buf = "%%MatrixMarket matrix coordinate real general\n% prolongation: input vertices x coarse vertices\n";
  buf += std::to_string(P.rows()) + " " + std::to_string(P.cols()) + " " + std::to_string(P.nonZeros()) + "\n";
  for (Eigen::Index k = 0; k < P.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, k); it; ++it) {
      buf += std::to_string(it.row() + 1);
      buf += ' ';
      buf += std::to_string(it.col() + 1);
      buf += ' ';
      buf += json_number(it.value());
      buf += '\n';
      if (buf.size() > (1 << 16)) { os << buf; buf.clear(); }
    }
  os << buf;
  os.flush();
  if (!os) throw IT::Intrinsic_error("cannot write '" + path + "'");
}

template <class Traits, class Correspondence, class Cost>
IT::Simplification_result run_simplification(IT::Intrinsic_triangulation<Traits, Correspondence>& tr,
                                             std::size_t target, Cost cost) {
  return IT::simplify(tr, IT::Simplification::Stop_at_vertex_count(target),
                      IT::parameters::get_cost(cost).visitor(Progress_display::Simplification_visitor()));
}

template <class Traits, class Correspondence>
std::string run_simplify(const Simplify_options& opt, const Output_files& outputs, const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits, Correspondence>;
  const Common_options& b = opt.base;
  Step_times time(in.load_ms);

  auto t0 = Clock::now();
  Tri tr(in.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  const Prepared_input prepared = prepare_input(tr, b, in.scale, t0, time, After_mollify::accept_degenerate);

  Time_limit::set_phase("simplifying");
  t0 = Clock::now();
  IT::Simplification_result res;
  if (opt.cost == "curvature") res = run_simplification(tr, opt.target, IT::Simplification::Curvature_cost{});
  else if (opt.cost == "area") res = run_simplification(tr, opt.target, IT::Simplification::Area_cost{});
  else if (opt.cost == "transport")
    res = run_simplification(tr, opt.target, IT::Simplification::Curvature_transport_cost(opt.mixed_weight));
  else res = run_simplification(tr, opt.target, IT::Simplification::Mixed_cost<>(opt.mixed_weight));
  time.add("simplify", t0);

  Time_limit::set_phase("computing the statistics");
  const Result_statistics after = result_statistics(tr, b.check, "simplification", time);
  if (!b.out.empty())
    outputs.write(b.out, [&](const std::string& path) { write_itri_with_locations(tr, path, in, time); });
  write_reference_mesh_if_asked(opt.locations, outputs, in, time);
  if constexpr (std::is_same_v<Correspondence, IT::Tracked_points>) {
    if (!opt.prolongation.empty()) {
      t0 = Clock::now();
      const Eigen::SparseMatrix<double> P = IT::prolongation_matrix(tr);
      outputs.write(opt.prolongation, [&](const std::string& path) { write_matrix_market(path, P); });
      time.add("prolongation", t0);
    }
  }

  Json_object skipped;
  for (std::size_t r = 0; r < IT::Simplification::number_of_skip_reasons; ++r)
    skipped.num(IT::Simplification::to_string(IT::Simplification::Skip_reason(r)), res.skipped[r]);

  Json_object j;
  add_input_keys(j, "simplify", b, Traits::name(), in, prepared);
  j.num("target_vertices", opt.target)
      .str("cost", opt.cost == "mixed" || opt.cost == "transport" ? opt.cost + ":" + json_number(opt.mixed_weight)
                                                                   : opt.cost);
  add_result_counts(j, tr, after, prepared);
  j.num("flips", res.Delaunay_flips)
      .num("non_delaunay_edges", after.non_delaunay)
      .num("removed_vertices", res.removed_vertices)
      .object("skipped", skipped)
      .num("skipped_vertices", res.skipped_vertices());
  add_angle_keys(j, after, prepared);
  add_option_keys(j, b, prepared, after);
  if (!opt.prolongation.empty()) j.str("prolongation", opt.prolongation);
  j.str("correspondence", std::is_same_v<Correspondence, IT::Tracked_points> ? "tracked_points" : "none");
  add_location_keys(j, b.out, opt.locations, in.report);
  return finish_json(j, in, time);
}

inline int command_simplify(int argc, char** argv) {
  Simplify_options opt;
  if (!parse_simplify(argc, argv, opt)) {
    std::cout << simplify_usage_text;
    return 0;
  }
  Output_files outputs(opt.base.input, {{"--out", opt.base.out}, {"--prolongation", opt.prolongation},
                                        {"--write-input", opt.locations.write_input}});
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    return outputs.commit(
        dispatch_traits(opt.base, [&]<class Traits>() {
          return opt.locations.no_correspondence ? run_simplify<Traits, IT::No_correspondence>(opt, outputs, in)
                                                 : run_simplify<Traits, IT::Tracked_points>(opt, outputs, in);
        }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_SIMPLIFY_H
