// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `simplify` subcommand of the `intrinsic` CLI (included by intrinsic.cpp
// after its shared helpers: JSON writing, option parsing, Usage_error,
// statistics, Silence_streams):
//
//   intrinsic simplify IN --target-vertices N [--cost curvature|area|mixed:W]
//                         [--out OUT.itri] [--prolongation P.mtx] [--mollify]
//                         [--no-repair] [--allow-non-manifold] [--check]
//
// Reads IN, builds its intrinsic triangulation with Tracked_points, removes
// vertices (intrinsic simplification) down to N, and prints one JSON line.
#ifndef INTRINSIC_CLI_COMMAND_SIMPLIFY_H
#define INTRINSIC_CLI_COMMAND_SIMPLIFY_H

#include <CGAL/Intrinsic_triangulations/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/Tracked_points.h>

#include <fstream>

namespace {

constexpr const char* simplify_usage_text =
    "usage: intrinsic simplify IN --target-vertices N [--cost curvature|area|mixed:W]\n"
    "                          [--out OUT.itri] [--prolongation P.mtx] [options]\n"
    "\n"
    "Intrinsic simplification (Liu et al. 2023): flips the intrinsic triangulation of\n"
    "IN to Delaunay, then removes vertices, cheapest first, until N are left: each is\n"
    "flattened by a discrete conformal change, flipped to degree three and removed,\n"
    "and the Delaunay property is restored by local flips. Every input vertex keeps\n"
    "its location in the coarse triangulation.\n"
    "\n"
    "  --target-vertices N        the number of vertices to keep (required, N >= 1)\n"
    "  --cost curvature|area|mixed:W\n"
    "                             the removal cost (default curvature; mixed:W is\n"
    "                             (1-W) curvature + W area, 0 <= W <= 1)\n"
    "  --out OUT.itri, -o OUT     write the coarse triangulation (.itri)\n"
    "  --prolongation P.mtx       write the prolongation matrix (Matrix Market,\n"
    "                             input vertices x coarse vertices in .itri order)\n"
    "  --mollify                  mollify degenerate faces first (delta 1e-5)\n"
    "  --no-repair, --allow-non-manifold, --check\n"
    "                             as for 'intrinsic delaunay'\n"
    "  --help, -h                 print this help\n"
    "\n"
    "Output: one JSON object on stdout with the keys of 'intrinsic delaunay' that\n"
    "apply (vertices, edges, faces and non_delaunay_edges describe the result;\n"
    "flips counts the Delaunay flips) and removed_vertices, skipped (by reason:\n"
    "loop, flattening_failed, not_removable, last_face), skipped_vertices,\n"
    "target_vertices, cost, time_ms.simplify.\n";

struct Simplify_options {
  std::string input;
  std::string out;
  std::string prolongation;
  std::string cost = "curvature";
  double mixed_weight = 0;
  std::size_t target = 0;
  bool have_target = false;
  bool mollify = false;
  bool repair = true;
  bool allow_non_manifold = false;
  bool check = false;
};

// Parses the arguments of `simplify`; returns false if help was asked for.
bool parse_simplify(int argc, char** argv, Simplify_options& opt) {
  bool have_input = false, options_done = false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (!options_done && a.size() > 1 && a[0] == '-') {
      if (a == "--") {
        options_done = true;
      } else if (is_help(a)) {
        return false;
      } else if (matches_option(a, "--target-vertices")) {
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
        } else if (v.rfind("mixed:", 0) == 0) {
          const std::string w = v.substr(6);
          double x = -1;
          const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
          if (w.empty() || r.ec != std::errc() || r.ptr != w.data() + w.size() || !(x >= 0 && x <= 1))
            throw Usage_error("bad value '" + v + "' for '--cost' (mixed:W needs 0 <= W <= 1)");
          opt.cost = "mixed";
          opt.mixed_weight = x;
        } else {
          throw Usage_error("unknown cost '" + v + "' (expected curvature, area or mixed:W)");
        }
      } else if (matches_option(a, "--out")) {
        opt.out = option_value(a, "--out", i, argc, argv);
      } else if (a == "-o") {
        opt.out = option_value(a, "-o", i, argc, argv);
      } else if (matches_option(a, "--prolongation")) {
        opt.prolongation = option_value(a, "--prolongation", i, argc, argv);
      } else if (a == "--mollify") {
        opt.mollify = true;
      } else if (a == "--no-repair") {
        opt.repair = false;
      } else if (a == "--allow-non-manifold") {
        opt.allow_non_manifold = true;
      } else if (a == "--check") {
        opt.check = true;
      } else {
        throw Usage_error("unknown option '" + std::string(a) + "' for 'simplify' (see 'intrinsic simplify --help')");
      }
    } else {
      if (have_input) throw Usage_error("unexpected argument '" + std::string(a) + "' (only one input file)");
      opt.input = std::string(a);
      have_input = true;
    }
  }
  if (!have_input) throw Usage_error("missing input file (usage: intrinsic simplify IN --target-vertices N)");
  if (!opt.have_target) throw Usage_error("missing '--target-vertices N' for 'simplify'");
  return true;
}

// Writes P in Matrix Market coordinate format (1-based indices).
void write_matrix_market(const std::string& path, const Eigen::SparseMatrix<double>& P) {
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

template <class Cost>
IT::Simplification_result run_simplification(IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits,
                                                                          IT::Tracked_points>& tr,
                                             std::size_t target, Cost cost) {
  IT::Simplification_parameters<Cost> params{cost};
  return IT::simplify(tr, IT::Simplification::Stop_at_vertex_count(target), params);
}

std::string run_simplify(const Simplify_options& opt, const Mesh& mesh, const IT::Read_report& rep, double load_ms,
                         Clock::time_point t_start) {
  using Traits = IT::Filtered_intrinsic_traits;
  using Tri = IT::Intrinsic_triangulation<Traits, IT::Tracked_points>;
  Json_object time;
  time.real("load", load_ms, 3);

  auto t0 = Clock::now();
  Tri tr(mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  const std::size_t degenerate = count_degenerate_faces(tr);
  time.real("build", ms_since(t0), 3);
  if (degenerate > 0 && !opt.mollify)
    throw IT::Invalid_geometry("'" + opt.input + "': " + std::to_string(degenerate) + " degenerate face(s), e.g. " +
                               describe_first_degenerate_face(tr) +
                               ", violate the strict triangle inequality; rerun with --mollify");
  double epsilon = 0;
  if (opt.mollify) {
    t0 = Clock::now();
    epsilon = tr.mollify(1e-5);
    time.real("mollify", ms_since(t0), 3);
  }
  const std::size_t input_non_delaunay = count_non_delaunay_filtered(tr);
  const Angle_range input_angles = corner_angles(tr);
  const std::size_t input_edges = tr.number_of_edges();

  t0 = Clock::now();
  IT::Simplification_result res;
  if (opt.cost == "curvature") res = run_simplification(tr, opt.target, IT::Simplification::Curvature_cost{});
  else if (opt.cost == "area") res = run_simplification(tr, opt.target, IT::Simplification::Area_cost{});
  else res = run_simplification(tr, opt.target, IT::Simplification::Mixed_cost<>(opt.mixed_weight));
  time.real("simplify", ms_since(t0), 3);

  t0 = Clock::now();
  const std::size_t non_delaunay = count_non_delaunay_filtered(tr);
  const Angle_range angles = corner_angles(tr);
  std::size_t boundary_edges = 0;
  for (const IT::Edge_index e : tr.edges())
    if (tr.is_boundary(e)) ++boundary_edges;
  std::string validity;
  if (opt.check) validity = tr.check_validity();
  time.real("stats", ms_since(t0), 3);
  if (opt.check && !validity.empty())
    throw IT::Intrinsic_error("internal error: the triangulation is invalid after simplification: " + validity);

  if (!opt.out.empty()) {
    t0 = Clock::now();
    IT::IO::Itri_write_options wo;
    wo.input_vertex_to_file_vertex = rep.vertex_to_file_vertex;
    IT::IO::write_itri(opt.out, tr, wo);
    time.real("write", ms_since(t0), 3);
  }
  if (!opt.prolongation.empty()) {
    t0 = Clock::now();
    write_matrix_market(opt.prolongation, IT::prolongation_matrix(tr));
    time.real("prolongation", ms_since(t0), 3);
  }
  time.real("total", ms_since(t_start), 3);

  Json_object skipped;
  for (std::size_t r = 0; r < IT::Simplification::number_of_skip_reasons; ++r)
    skipped.num(IT::Simplification::to_string(IT::Simplification::Skip_reason(r)), res.skipped[r]);

  Json_object j;
  j.str("command", "simplify")
      .str("input", opt.input)
      .str("format", rep.format)
      .str("kernel", Traits::name())
      .num("file_vertices", rep.file_vertices)
      .num("file_faces", rep.file_faces)
      .num("input_vertices", mesh.number_of_vertices())
      .num("input_faces", mesh.number_of_faces())
      .num("input_edges", input_edges)
      .num("target_vertices", opt.target)
      .str("cost", opt.cost == "mixed" ? "mixed:" + json_number(opt.mixed_weight) : opt.cost)
      .num("vertices", tr.number_of_vertices())
      .num("edges", tr.number_of_edges())
      .num("faces", tr.number_of_faces())
      .num("boundary_edges", boundary_edges)
      .num("degenerate_faces", degenerate)
      .num("input_non_delaunay_edges", input_non_delaunay)
      .num("flips", res.Delaunay_flips)
      .num("non_delaunay_edges", non_delaunay)
      .num("removed_vertices", res.removed_vertices)
      .object("skipped", skipped)
      .num("skipped_vertices", res.skipped_vertices())
      .real("input_min_angle_deg", input_angles.min_deg)
      .real("min_angle_deg", angles.min_deg)
      .real("max_angle_deg", angles.max_deg);
  if (opt.mollify) j.real("mollify_epsilon", epsilon).real("mollify_delta", 1e-5);
  if (opt.check) j.boolean("valid", validity.empty());
  if (!opt.out.empty()) j.str("out", opt.out);
  if (!opt.prolongation.empty()) j.str("prolongation", opt.prolongation);
  j.object("repairs", repairs_json(rep)).object("time_ms", time);
  return j.text();
}

int command_simplify(int argc, char** argv) {
  Simplify_options opt;
  if (!parse_simplify(argc, argv, opt)) {
    std::cout << simplify_usage_text;
    return 0;
  }
  std::string line;
  {
    Silence_streams silence;
    const auto t_start = Clock::now();
    Mesh mesh;
    IT::Read_options ro;
    ro.repair = opt.repair;
    ro.allow_non_manifold_vertex_split = opt.allow_non_manifold;
    const IT::Read_report rep = IT::read_surface_mesh(opt.input, mesh, ro);
    const double load_ms = ms_since(t_start);
    line = run_simplify(opt, mesh, rep, load_ms, t_start);
  }
  std::cout << line << '\n' << std::flush;
  return std::cout ? 0 : 1;
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_SIMPLIFY_H
