// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `refine` subcommand of the `intrinsic` tool:
//
//   intrinsic refine IN [--min-angle DEG] [--max-circumradius R] [--max-insertions N]
//                       [--odt ITERATIONS] [--kernel filtered|double|exact] [--out OUT.itri]
//                       [--common-subdivision OUT.{off,ply,obj}]
//
// Included by intrinsic.cpp inside its anonymous namespace, after the shared
// helpers (JSON writing, option parsing, Usage_error, statistics, reading).

#ifndef INTRINSIC_CLI_COMMAND_REFINE_H
#define INTRINSIC_CLI_COMMAND_REFINE_H

#include <CGAL/Intrinsic_triangulations/delaunay_refine.h>

constexpr const char* refine_usage_text =
    "usage: intrinsic refine IN [--min-angle DEG] [--max-circumradius R] [--max-insertions N]\n"
    "                           [--odt ITERATIONS] [--kernel filtered|double|exact] [--out OUT.itri]\n"
    "                           [--common-subdivision OUT.{off,ply,obj}]\n"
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
    "  --odt ITERATIONS        optimal Delaunay smoothing of the inserted vertices\n"
    "  --kernel K              'filtered' (default), 'double' or 'exact' (slow)\n"
    "  --out FILE, -o FILE     also write the result in the .itri format (with the\n"
    "                          integer coordinates when --common-subdivision is given)\n"
    "  --common-subdivision FILE\n"
    "                          refine while tracking integer coordinates and write the\n"
    "                          common subdivision of the refined and the input mesh to\n"
    "                          FILE (.off, .ply or .obj; 3D points on the input)\n"
    "  --mollify, --mollify-delta D, --no-repair, --allow-non-manifold, --check\n"
    "                          as for 'intrinsic delaunay'\n"
    "  --help, -h              print this help\n"
    "\n"
    "JSON keys: those of 'delaunay' (describing the result) plus min_angle_bound_deg,\n"
    "inserted_vertices, circumcenter_insertions, segment_splits, removed_vertices,\n"
    "rejected_circumcenters, skipped_faces, max_insertions_reached, bad_faces_left,\n"
    "min_angle_refinable_deg, exempt_faces, exempt_faces_by_reason {...}, odt {...}\n"
    "(with --odt), time_ms.refine; with --common-subdivision also\n"
    "common_subdivision_vertices, common_subdivision_edges, common_subdivision_faces,\n"
    "time_ms.common_subdivision.\n";

struct Refine_options {
  Delaunay_options base;
  double min_angle = 25;
  double max_circumradius = std::numeric_limits<double>::infinity();
  std::size_t max_insertions = 0;  // 0: the default budget
  bool have_max_insertions = false;
  std::size_t odt = 0;
};

inline double parse_real_option(const std::string& v, std::string_view name) {
  double d = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), d);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(d))
    throw Usage_error("bad value '" + v + "' for '" + std::string(name) + "' (expected a number)");
  return d;
}

inline std::size_t parse_count_option(const std::string& v, std::string_view name) {
  unsigned long long n = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size())
    throw Usage_error("bad value '" + v + "' for '" + std::string(name) + "' (expected a non-negative integer)");
  return static_cast<std::size_t>(n);
}

// Parses the arguments of `refine`; returns false if help was asked for.
inline bool parse_refine(int argc, char** argv, Refine_options& opt) {
  Delaunay_options& b = opt.base;
  bool have_input = false, options_done = false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (!options_done && a.size() > 1 && a[0] == '-') {
      if (a == "--") {
        options_done = true;
      } else if (is_help(a)) {
        return false;
      } else if (matches_option(a, "--min-angle")) {
        opt.min_angle = parse_real_option(option_value(a, "--min-angle", i, argc, argv), "--min-angle");
        if (!(opt.min_angle > 0) || !(opt.min_angle <= 35))
          throw Usage_error("bad value for '--min-angle' (expected degrees in (0, 35])");
      } else if (matches_option(a, "--max-circumradius")) {
        opt.max_circumradius =
            parse_real_option(option_value(a, "--max-circumradius", i, argc, argv), "--max-circumradius");
        if (!(opt.max_circumradius > 0))
          throw Usage_error("bad value for '--max-circumradius' (expected a positive number)");
      } else if (matches_option(a, "--max-insertions")) {
        opt.max_insertions =
            parse_count_option(option_value(a, "--max-insertions", i, argc, argv), "--max-insertions");
        opt.have_max_insertions = true;
      } else if (matches_option(a, "--odt")) {
        opt.odt = parse_count_option(option_value(a, "--odt", i, argc, argv), "--odt");
      } else if (matches_option(a, "--kernel")) {
        b.kernel = option_value(a, "--kernel", i, argc, argv);
        if (b.kernel != "filtered" && b.kernel != "double" && b.kernel != "exact")
          throw Usage_error("unknown kernel '" + b.kernel + "' (expected filtered, double or exact)");
      } else if (matches_option(a, "--out")) {
        b.out = option_value(a, "--out", i, argc, argv);
      } else if (a == "-o") {
        b.out = option_value(a, "-o", i, argc, argv);
      } else if (matches_option(a, "--common-subdivision")) {
        b.common_subdivision = option_value(a, "--common-subdivision", i, argc, argv);
        common_subdivision_format(b.common_subdivision);
      } else if (a == "--mollify") {
        b.mollify = true;
      } else if (matches_option(a, "--mollify-delta")) {
        const double d = parse_real_option(option_value(a, "--mollify-delta", i, argc, argv), "--mollify-delta");
        if (!(d > 0)) throw Usage_error("bad value for '--mollify-delta' (expected a positive number)");
        b.mollify = true;
        b.mollify_delta = d;
      } else if (a == "--no-repair") {
        b.repair = false;
      } else if (a == "--allow-non-manifold") {
        b.allow_non_manifold = true;
      } else if (a == "--check") {
        b.check = true;
      } else {
        throw Usage_error("unknown option '" + std::string(a) + "' for 'refine' (see 'intrinsic refine --help')");
      }
    } else {
      if (have_input) throw Usage_error("unexpected argument '" + std::string(a) + "' (only one input file)");
      b.input = std::string(a);
      have_input = true;
    }
  }
  if (!have_input) throw Usage_error("missing input file (usage: intrinsic refine IN [options])");
  return true;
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

template <class Traits, class Correspondence = IT::No_correspondence>
std::string run_refine(const Refine_options& opt, const Mesh& mesh, const IT::Read_report& rep, double load_ms,
                       Clock::time_point t_start) {
  using Tri = IT::Intrinsic_triangulation<Traits, Correspondence>;
  const Delaunay_options& b = opt.base;
  Json_object time;
  time.real("load", load_ms, 3);

  auto t0 = Clock::now();
  Tri tr(mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  const std::size_t degenerate = count_degenerate_faces(tr);
  time.real("build", ms_since(t0), 3);
  if (degenerate > 0 && !b.mollify)
    throw IT::Invalid_geometry("'" + b.input + "': " + std::to_string(degenerate) + " degenerate face(s), e.g. " +
                               describe_first_degenerate_face(tr) +
                               ", violate the strict triangle inequality; rerun with --mollify");
  double epsilon = 0;
  if (b.mollify) {
    t0 = Clock::now();
    epsilon = Traits::to_double(tr.mollify(b.mollify_delta));
    time.real("mollify", ms_since(t0), 3);
    if (count_degenerate_faces(tr) > 0)
      throw IT::Invalid_geometry("'" + b.input + "': " + describe_first_degenerate_face(tr) +
                                 " is still degenerate after mollification");
  }
  const std::size_t input_non_delaunay = count_non_delaunay_filtered(tr);
  const Angle_range input_angles = corner_angles(tr);
  const std::size_t input_edges = tr.number_of_edges();

  t0 = Clock::now();
  auto np = IT::refinement_parameters::min_angle(opt.min_angle)
                .max_circumradius(opt.max_circumradius)
                .odt_iterations(opt.odt);
  const IT::Refinement_statistics st =
      opt.have_max_insertions ? IT::delaunay_refine(tr, np.max_insertions(opt.max_insertions))
                              : IT::delaunay_refine(tr, np);
  time.real("refine", ms_since(t0), 3);

  t0 = Clock::now();
  const std::size_t non_delaunay_rounded = count_non_delaunay_filtered(tr);
  const std::size_t non_delaunay_native = tr.number_of_non_Delaunay_edges();
  const std::size_t non_delaunay = Traits::has_exact_constructions ? non_delaunay_native : non_delaunay_rounded;
  const Angle_range angles = corner_angles(tr);
  std::size_t boundary_edges = 0;
  for (const IT::Edge_index e : tr.edges())
    if (tr.is_boundary(e)) ++boundary_edges;
  std::string validity;
  if (b.check) validity = tr.check_validity();
  time.real("stats", ms_since(t0), 3);
  if (b.check && !validity.empty())
    throw IT::Intrinsic_error("internal error: the triangulation is invalid after refinement: " + validity);

  Common_subdivision_summary subdivision;
  if constexpr (!std::is_same_v<Correspondence, IT::No_correspondence>)
    subdivision = write_common_subdivision(tr, mesh, b.common_subdivision, time);

  if (!b.out.empty()) {
    t0 = Clock::now();
    IT::IO::Itri_write_options wo;
    wo.input_vertex_to_file_vertex = rep.vertex_to_file_vertex;
    IT::IO::write_itri(b.out, tr, wo);
    time.real("write", ms_since(t0), 3);
  }
  time.real("total", ms_since(t_start), 3);

  Json_object exempt;
  exempt.num("small_input_angle_corner", st.exempt_small_input_angle_corner)
      .num("small_input_angle_segments", st.exempt_small_input_angle_segments);
  Json_object j;
  j.str("command", "refine")
      .str("input", b.input)
      .str("format", rep.format)
      .str("kernel", Traits::name())
      .num("file_vertices", rep.file_vertices)
      .num("file_faces", rep.file_faces)
      .num("input_vertices", mesh.number_of_vertices())
      .num("input_faces", mesh.number_of_faces())
      .num("input_edges", input_edges)
      .num("vertices", tr.number_of_vertices())
      .num("edges", tr.number_of_edges())
      .num("faces", tr.number_of_faces())
      .num("boundary_edges", boundary_edges)
      .num("degenerate_faces", degenerate)
      .num("input_non_delaunay_edges", input_non_delaunay)
      .num("flips", st.flips)
      .num("non_delaunay_edges", non_delaunay)
      .num("non_delaunay_edges_native", non_delaunay_native)
      .num("non_delaunay_edges_rounded", non_delaunay_rounded)
      .real("input_min_angle_deg", input_angles.min_deg)
      .real("min_angle_deg", angles.min_deg)
      .real("max_angle_deg", angles.max_deg)
      .real("min_angle_bound_deg", opt.min_angle)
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
  if (b.mollify) j.real("mollify_epsilon", epsilon).real("mollify_delta", b.mollify_delta);
  if (b.check) j.boolean("valid", validity.empty());
  if (!b.out.empty()) j.str("out", b.out);
  if (!b.common_subdivision.empty())
    j.num("common_subdivision_vertices", subdivision.vertices)
        .num("common_subdivision_edges", subdivision.edges)
        .num("common_subdivision_faces", subdivision.faces);
  j.object("repairs", repairs_json(rep)).object("time_ms", time);
  return j.text();
}

inline int command_refine(int argc, char** argv) {
  Refine_options opt;
  if (!parse_refine(argc, argv, opt)) {
    std::cout << refine_usage_text;
    return 0;
  }
  std::string line;
  {
    Silence_streams silence;
    const auto t_start = Clock::now();
    Mesh mesh;
    IT::Read_options ro;
    ro.repair = opt.base.repair;
    ro.allow_non_manifold_vertex_split = opt.base.allow_non_manifold;
    const IT::Read_report rep = IT::read_surface_mesh(opt.base.input, mesh, ro);
    const double load_ms = ms_since(t_start);
    const bool coordinates = !opt.base.common_subdivision.empty();
    if (opt.base.kernel == "filtered")
      line = coordinates ? run_refine<IT::Filtered_intrinsic_traits,
                                      IT::Integer_coordinates<IT::Filtered_intrinsic_traits>>(opt, mesh, rep, load_ms,
                                                                                              t_start)
                         : run_refine<IT::Filtered_intrinsic_traits>(opt, mesh, rep, load_ms, t_start);
    else if (opt.base.kernel == "double")
      line = coordinates
                 ? run_refine<IT::Double_intrinsic_traits, IT::Integer_coordinates<IT::Double_intrinsic_traits>>(
                       opt, mesh, rep, load_ms, t_start)
                 : run_refine<IT::Double_intrinsic_traits>(opt, mesh, rep, load_ms, t_start);
    else
      line = coordinates
                 ? run_refine<IT::Exact_intrinsic_traits<>, IT::Integer_coordinates<IT::Exact_intrinsic_traits<>>>(
                       opt, mesh, rep, load_ms, t_start)
                 : run_refine<IT::Exact_intrinsic_traits<>>(opt, mesh, rep, load_ms, t_start);
  }
  std::cout << line << '\n' << std::flush;
  return std::cout ? 0 : 1;
}

#endif // INTRINSIC_CLI_COMMAND_REFINE_H
