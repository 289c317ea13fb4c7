// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `view` subcommand of the `intrinsic` tool:
//
//   intrinsic view IN [--refine DEG | --simplify N] [--out VIEW.html] [options]
//
// flips the intrinsic triangulation of IN to Delaunay (or refines it, or
// simplifies it), writes a self-contained HTML page that draws it over the
// input surface (view_page.h) and prints one JSON line.

#ifndef INTRINSIC_CLI_COMMAND_VIEW_H
#define INTRINSIC_CLI_COMMAND_VIEW_H

#include "cli_common.h"
#include "correspondence_option.h"
#include "view_coarse_edges.h"
#include "view_page.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr const char* view_usage_text =
    "usage: intrinsic view IN [--refine DEG | --simplify N] [--out VIEW.html]\n"
    "                         [--correspondence signposts|integer-coordinates]\n"
    "                         [--kernel filtered|double|exact] [options]\n"
    "\n"
    "Reads the surface mesh IN, flips its intrinsic triangulation to Delaunay (or\n"
    "refines it, or simplifies it) and writes one self-contained HTML page (three.js\n"
    "inside; no network needed) that draws the input surface coloured by the smallest\n"
    "angle of the intrinsic face over each point, the intrinsic edges traced on it,\n"
    "the inserted vertices and a legend of the counts; drag to orbit, scroll to zoom.\n"
    "Prints one JSON line on stdout.\n"
    "\n"
    "options:\n"
    "  --refine DEG            intrinsic Delaunay refinement to the minimum angle DEG\n"
    "                          in (0, 35] (as 'intrinsic refine --min-angle DEG')\n"
    "  --simplify N            intrinsic simplification down to N >= 1 vertices (as\n"
    "                          'intrinsic simplify --target-vertices N'); its edges are\n"
    "                          drawn through the tracked points' map (not traced:\n"
    "                          simplification changes the metric)\n"
    "  --out FILE, -o FILE     the page to write (default: the base name of IN with\n"
    "                          the extension .html, in the current directory)\n"
    "  --correspondence C      the correspondence whose common subdivision is drawn\n"
    "                          (delaunay and refine modes): 'integer-coordinates'\n"
    "                          (default) or 'signposts' (the edges' traces over the\n"
    "                          input; not with --kernel exact)\n"
    "  --kernel K              'filtered' (default), 'double' or 'exact' (slow)\n"
    "  --mollify, --no-repair, --allow-non-manifold, --check, --time-limit S\n"
    "                          as for 'intrinsic delaunay'\n"
    "  --help, -h              print this help\n"
    "\n"
    "JSON keys: command, input, format, kernel, file_vertices, file_faces,\n"
    "input_vertices, input_faces, input_edges, mode (delaunay, refine or simplify),\n"
    "vertices, edges, faces, boundary_edges, degenerate_faces, input_non_delaunay_edges,\n"
    "flips, inserted_vertices, removed_vertices, input_min_angle_deg, min_angle_deg,\n"
    "max_angle_deg, min_angle_bound_deg (with --refine), target_vertices (with\n"
    "--simplify), correspondence (with --correspondence), edges_traced,\n"
    "common_subdivision_vertices, common_subdivision_edges,\n"
    "common_subdivision_faces (unless --simplify), mollify_epsilon, mollify_delta (with\n"
    "--mollify), valid (with --check), out, page_bytes, three_js_version, repairs {...},\n"
    "time_ms {load, build, mollify, flip|refine|simplify, stats, common_subdivision,\n"
    "scene, write, total}.\n";

struct View_options {
  Common_options base;
  enum class Mode { delaunay, refine, simplify } mode = Mode::delaunay;
  double min_angle = 25;
  std::size_t target = 0;
};

inline const char* to_string(View_options::Mode m) {
  return m == View_options::Mode::refine ? "refine" : m == View_options::Mode::simplify ? "simplify" : "delaunay";
}

// The default page: IN's base name with the extension .html, in the current directory.
inline std::string default_view_page(const std::string& input) {
  const std::string stem = std::filesystem::path(input).stem().string();
  return (stem.empty() ? std::string("view") : stem) + ".html";
}

// Parses the arguments of `view`; returns false if help was asked for.
inline bool parse_view(int argc, char** argv, View_options& opt) {
  bool have_refine = false, have_simplify = false;
  const bool parsed = parse_arguments(argc, argv, "view", "intrinsic view IN [options]", opt.base.input,
                                      [&](std::string_view a, int& i) {
    if (matches_option(a, "--refine")) {
      opt.min_angle = parse_real_option(option_value(a, "--refine", i, argc, argv), "--refine");
      if (!(opt.min_angle > 0) || !(opt.min_angle <= 35))
        throw Usage_error("bad value for '--refine' (expected degrees in (0, 35])");
      have_refine = true;
    } else if (matches_option(a, "--simplify")) {
      const std::string v = option_value(a, "--simplify", i, argc, argv);
      opt.target = parse_count_option(v, "--simplify");
      if (opt.target == 0) throw Usage_error("bad value '" + v + "' for '--simplify' (expected a positive integer)");
      have_simplify = true;
    } else if (!parse_correspondence_option(a, i, argc, argv, opt.base)) {
      return parse_common_option(a, i, argc, argv, opt.base, Kernel_options::kernel_only);
    }
    return true;
  });
  if (have_refine && have_simplify) throw Usage_error("'--refine' and '--simplify' exclude each other");
  // Simplification changes the metric, which neither traced correspondence follows.
  if (have_simplify && !opt.base.correspondence.empty())
    throw Usage_error("'--correspondence' and '--simplify' exclude each other (the simplification is drawn "
                      "through the tracked points)");
  check_correspondence_option(opt.base, false);
  opt.mode = have_refine ? View_options::Mode::refine
                         : have_simplify ? View_options::Mode::simplify : View_options::Mode::delaunay;
  if (parsed && opt.base.out.empty()) opt.base.out = default_view_page(opt.base.input);
  return parsed;
}

// The smallest corner angle (degrees) of every face of `tr`, by face index.
template <class Tri>
std::vector<float> smallest_face_angles(const Tri& tr) {
  std::vector<float> a(tr.complex().face_capacity(), std::numeric_limits<float>::quiet_NaN());
  for (const IT::Face_index f : tr.faces()) {
    const IT::Halfedge_index h = tr.halfedge(f);
    const double m = (std::min)({tr.corner_angle(h), tr.corner_angle(tr.next(h)), tr.corner_angle(tr.prev(h))});
    a[f.idx()] = static_cast<float>(m * (180.0 / std::numbers::pi));
  }
  return a;
}

inline void add_point(View_scene& s, const Mesh::Point& p, const Input_scale& scale) {
  for (int c = 0; c < 3; ++c) s.positions.push_back(static_cast<float>(scale.to_file(CGAL::to_double(p[c]))));
}

// The input mesh's points (appended from `first`) and its edges.
inline void add_input_edges(View_scene& s, const Mesh& mesh, const Input_scale& scale) {
  const auto first = static_cast<std::uint32_t>(s.positions.size() / 3);
  for (const auto v : mesh.vertices()) add_point(s, mesh.point(v), scale);
  for (const auto e : mesh.edges()) {
    s.input_segments.push_back(first + static_cast<std::uint32_t>(mesh.source(mesh.halfedge(e)).idx()));
    s.input_segments.push_back(first + static_cast<std::uint32_t>(mesh.target(mesh.halfedge(e)).idx()));
  }
}

// What the JSON line reports of the scene.
struct View_scene_summary {
  bool edges_traced = false;
  bool have_subdivision = false;
  IT::Common_subdivision_counts subdivision;
  std::size_t coarse_edges_drawn_whole = 0;  // --simplify: coarse edges drawn end to end on the input
};

// With integer coordinates or signposts: the common subdivision's faces
// coloured by their intrinsic face, the intrinsic edges traced through their
// crossings with the input edges, the inserted vertices.
template <class Tri>
View_scene_summary common_subdivision_scene(const Tri& tr, const Loaded_input& in, View_scene& s, Step_times& time) {
  Time_limit::set_phase("building the common subdivision");
  auto t0 = Clock::now();
  const IT::Common_subdivision<Tri> sub = IT::make_common_subdivision(tr);
  const auto points = IT::common_subdivision_points(sub, in.mesh);
  time.add("common_subdivision", t0);
  t0 = Clock::now();
  for (const auto& p : points) add_point(s, p, in.scale);
  const std::vector<float> angle = smallest_face_angles(tr);
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    const auto fv = sub.face_vertices(f);
    for (std::size_t k = 1; k + 1 < fv.size(); ++k) {
      for (const std::size_t i : {fv[0], fv[k], fv[k + 1]}) s.triangles.push_back(static_cast<std::uint32_t>(i));
      s.triangle_angles.push_back(angle[sub.intrinsic_face(f).idx()]);
    }
  }
  for (const IT::Edge_index e : tr.edges()) {
    const IT::Halfedge_index h = Tri::halfedge(e);  // the crossings are ordered along it
    s.edge_points.push_back(static_cast<std::uint32_t>(sub.vertex_of(tr.source(h))));
    for (std::size_t j = 0; j < sub.number_of_crossings(e); ++j)
      s.edge_points.push_back(static_cast<std::uint32_t>(sub.crossing_vertex(e, j)));
    s.edge_points.push_back(static_cast<std::uint32_t>(sub.vertex_of(tr.target(h))));
    s.edge_offsets.push_back(static_cast<std::uint32_t>(s.edge_points.size()));
  }
  for (std::size_t i = 0; i < sub.number_of_intrinsic_vertices(); ++i)
    if (sub.kind(i) == IT::Common_subdivision<Tri>::Vertex_kind::inserted_vertex)
      s.marked_points.push_back(static_cast<std::uint32_t>(i));
  add_input_edges(s, in.mesh, in.scale);
  s.edges_label = "intrinsic edges (traced on the input)";
  s.points_label = "inserted vertices";
  s.colour_label = "smallest angle of the intrinsic face: 0 .. 30 .. 60 deg";
  s.legend.num("common_subdivision_faces", sub.number_of_faces());
  time.add("scene", t0);
  return {true, true, sub.counts()};
}

// With tracked points (simplification): the input surface coloured at each
// input vertex by the coarse face it lies in, the coarse edges through the
// tracked points' map (view_coarse_edges.h), the kept vertices.
template <class Tri>
View_scene_summary tracked_points_scene(const Tri& tr, const Loaded_input& in, View_scene& s, Step_times& time) {
  const auto t0 = Clock::now();
  for (const auto v : in.mesh.vertices()) add_point(s, in.mesh.point(v), in.scale);
  for (const auto f : in.mesh.faces())
    for (const auto v : CGAL::vertices_around_face(in.mesh.halfedge(f), in.mesh))
      s.triangles.push_back(static_cast<std::uint32_t>(v.idx()));
  const std::vector<float> angle = smallest_face_angles(tr);
  std::vector<float> at_vertex(tr.complex().vertex_capacity(), std::numeric_limits<float>::infinity());
  for (const IT::Face_index f : tr.faces())
    for (const IT::Halfedge_index h : {tr.halfedge(f), tr.next(tr.halfedge(f)), tr.prev(tr.halfedge(f))})
      at_vertex[tr.target(h).idx()] = (std::min)(at_vertex[tr.target(h).idx()], angle[f.idx()]);
  const auto& corr = tr.correspondence();
  for (std::size_t p = 0; p < corr.number_of_input_vertices(); ++p) {
    const IT::Surface_location l = corr.location(p);
    s.point_angles.push_back(l.vertex.is_valid() ? at_vertex[l.vertex.idx()] : angle[l.face.idx()]);
  }
  const Coarse_edge_drawing drawn = add_coarse_edges_on_input(tr, in.mesh, in.scale, s);
  for (const IT::Vertex_index v : tr.vertices()) s.marked_points.push_back(static_cast<std::uint32_t>(v.idx()));
  add_input_edges(s, in.mesh, in.scale);
  s.edges_label = "coarse edges (through the tracked points' map, not traced: simplification changes the metric)";
  s.input_edges_shown = false;  // the dense input edges would hide the chords
  s.points_label = "kept vertices";
  s.colour_label = "smallest angle of the coarse face: 0 .. 30 .. 60 deg";
  s.legend.num("coarse_edges_drawn_whole", drawn.edges_drawn_whole);
  time.add("scene", t0);
  View_scene_summary summary;
  summary.coarse_edges_drawn_whole = drawn.edges_drawn_whole;
  return summary;
}

template <class Traits, class Correspondence>
std::string run_view(const View_options& opt, const Output_files& outputs, const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits, Correspondence>;
  const Common_options& b = opt.base;
  Step_times time(in.load_ms);

  auto t0 = Clock::now();
  Tri tr(in.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  const Prepared_input prepared =
      prepare_input(tr, b, in.scale, t0, time,
                    opt.mode == View_options::Mode::simplify ? After_mollify::accept_degenerate
                                                             : After_mollify::require_nondegenerate);
  std::size_t flips = 0, inserted = 0, removed = 0;
  t0 = Clock::now();
  if constexpr (std::is_same_v<Correspondence, IT::Tracked_points>) {
    Time_limit::set_phase("simplifying");
    const IT::Simplification_result r = IT::simplify(tr, IT::Simplification::Stop_at_vertex_count(opt.target));
    flips = r.Delaunay_flips;
    removed = r.removed_vertices;
    time.add("simplify", t0);
  } else if (opt.mode == View_options::Mode::refine) {
    Time_limit::set_phase("refining");
    const IT::Refinement_statistics st = IT::delaunay_refine(tr, IT::parameters::min_angle(opt.min_angle));
    flips = st.flips;
    inserted = st.inserted_vertices;
    removed = st.removed_vertices;
    time.add("refine", t0);
  } else {
    Time_limit::set_phase("flipping to Delaunay");
    flips = tr.flip_to_Delaunay();
    time.add("flip", t0);
  }

  Time_limit::set_phase("computing the statistics");
  const Result_statistics after = result_statistics(tr, b.check, to_string(opt.mode), time);

  View_scene scene;
  scene.legend.num("input_vertices", in.mesh.number_of_vertices())
      .num("input_faces", in.mesh.number_of_faces())
      .num("intrinsic_vertices", tr.number_of_vertices())
      .num("intrinsic_faces", tr.number_of_faces())
      .num("intrinsic_edges", tr.number_of_edges())
      .num("flips", flips)
      .num("inserted_vertices", inserted);
  if (removed > 0) scene.legend.num("removed_vertices", removed);
  scene.legend.real("smallest_angle_deg", after.angles.min_deg);
  View_scene_summary summary;
  if constexpr (std::is_same_v<Correspondence, IT::Tracked_points>) summary = tracked_points_scene(tr, in, scene, time);
  else summary = common_subdivision_scene(tr, in, scene, time);

  Time_limit::set_phase("writing the page");
  t0 = Clock::now();
  const std::string title = std::filesystem::path(b.input).filename().string() + " (" + to_string(opt.mode) + ")";
  std::size_t bytes = 0;
  outputs.write(b.out, [&](const std::string& path) { bytes = write_view_page(path, scene, title); });
  time.add("write", t0);

  Json_object j;
  add_input_keys(j, "view", b, Traits::name(), in, prepared);
  j.str("mode", to_string(opt.mode));
  add_result_counts(j, tr, after, prepared);
  j.num("flips", flips).num("inserted_vertices", inserted).num("removed_vertices", removed);
  add_angle_keys(j, after, prepared);
  if (opt.mode == View_options::Mode::refine) j.real("min_angle_bound_deg", opt.min_angle);
  if (opt.mode == View_options::Mode::simplify)
    j.num("target_vertices", opt.target).num("coarse_edges_drawn_whole", summary.coarse_edges_drawn_whole);
  add_correspondence_key<Correspondence>(j, b);
  j.boolean("edges_traced", summary.edges_traced);
  if (summary.have_subdivision)
    j.num("common_subdivision_vertices", summary.subdivision.vertices)
        .num("common_subdivision_edges", summary.subdivision.edges)
        .num("common_subdivision_faces", summary.subdivision.faces);
  add_option_keys(j, b, prepared, after);
  j.num("page_bytes", bytes).str("three_js_version", intrinsic_view_assets::three_js_version);
  return finish_json(j, in, time);
}

inline int command_view(int argc, char** argv) {
  View_options opt;
  if (!parse_view(argc, argv, opt)) {
    std::cout << view_usage_text;
    return 0;
  }
  if (!view_has_three_js())
    throw IT::Intrinsic_error("this build of intrinsic has no three.js, which 'view' puts into its page "
                              "(install npm and reconfigure with CMake; see doc/cli.md)");
  Output_files outputs(opt.base.input, {{"--out", opt.base.out}});
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    const auto run = [&]<class Traits, class Correspondence>() {
      return run_view<Traits, Correspondence>(opt, outputs, in);
    };
    return outputs.commit(dispatch_correspondence(opt.base, run, [&](const auto&) {
      return dispatch_traits(opt.base, [&]<class Traits>() {
        if (opt.mode == View_options::Mode::simplify) return run_view<Traits, IT::Tracked_points>(opt, outputs, in);
        return run_view<Traits, IT::Integer_coordinates<Traits>>(opt, outputs, in);
      });
    }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_VIEW_H
