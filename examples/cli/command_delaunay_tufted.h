// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic delaunay IN --tufted`: the file read as a triangle soup that
// keeps its non-manifold edges and vertices, its tufted cover (Sharp & Crane
// 2020) flipped to the intrinsic Delaunay triangulation, and the cover's
// Laplacian over the input vertices; one JSON line.

#ifndef INTRINSIC_CLI_COMMAND_DELAUNAY_TUFTED_H
#define INTRINSIC_CLI_COMMAND_DELAUNAY_TUFTED_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/IO/read_triangle_soup.h>
#include <CGAL/Intrinsic_triangulations/Tufted_cover.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using Tufted_triangles = std::vector<std::array<std::size_t, 3>>;

// The soup rescaled as `normalize_scale()` rescales a mesh (input_scale.h).
inline Input_scale normalize_scale(std::vector<Mesh::Point>& points) {
  double largest = 0;
  for (const auto& p : points) largest = (std::max)({largest, std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
  if (!(largest > 0) || !std::isfinite(largest)) return {};
  const Input_scale s{std::ilogb(largest)};
  if (s.exponent != 0)
    for (auto& p : points) p = scaled_point(p, -s.exponent);
  return s;
}

template <class Traits>
std::string run_delaunay_tufted(const Common_options& opt, const IT::Read_report& report,
                                const std::vector<Mesh::Point>& points, const Tufted_triangles& triangles,
                                const Input_scale& scale, Clock::time_point t_start, Step_times& time) {
  auto t0 = Clock::now();
  IT::Tufted_cover<Traits> cover(points, triangles, CGAL::parameters::default_values(),
                                 opt.mollify ? IT::Geometry_check::allow_degenerate_faces
                                             : IT::Geometry_check::strict);
  auto& tr = cover.triangulation();
  time.add("build", t0);
  double epsilon = 0;
  if (opt.mollify) {
    Time_limit::set_phase("mollifying");
    t0 = Clock::now();
    epsilon = scale.to_file(Traits::to_double(tr.mollify(opt.mollify_delta)));
    time.add("mollify", t0);
  }
  Time_limit::set_phase("flipping to Delaunay");
  t0 = Clock::now();
  const std::size_t flips = tr.flip_to_Delaunay();
  time.add("flip", t0);

  Time_limit::set_phase("assembling the Laplacian");
  t0 = Clock::now();
  const IT::Tufted_Laplacian_matrices m = IT::tufted_Laplacian(cover);
  time.add("laplacian", t0);
  Time_limit::set_phase("computing the statistics");
  // A cotan weight is non-negative exactly when its edge is locally Delaunay:
  // the exact count decides, the double weights may round a zero below it.
  const std::size_t non_delaunay = count_non_delaunay_filtered(tr);
  double min_weight = 0;
  bool first = true;
  for (const IT::Edge_index e : tr.edges()) {
    const double w = Traits::to_double(tr.cotan_weight(e));
    min_weight = first ? w : (std::min)(min_weight, w);
    first = false;
  }

  Json_object j;
  j.str("command", "delaunay")
      .str("input", opt.input)
      .str("format", report.format)
      .str("kernel", Traits::name())
      .boolean("tufted", true)
      .num("file_vertices", report.file_vertices)
      .num("file_faces", report.file_faces)
      .num("input_vertices", points.size())
      .num("input_faces", triangles.size())
      .num("input_edges", cover.number_of_input_edges())
      .num("input_boundary_edges", cover.number_of_input_boundary_edges())
      .num("non_manifold_edges", cover.number_of_non_manifold_edges())
      .num("non_manifold_vertices", cover.number_of_non_manifold_vertices())
      .num("degenerate_faces", report.degenerate_triangles)
      .num("cover_vertices", tr.number_of_vertices())
      .num("cover_edges", tr.number_of_edges())
      .num("cover_faces", tr.number_of_faces())
      .num("flips", flips)
      .num("non_delaunay_edges", non_delaunay)
      .boolean("laplacian_nonnegative_weights", non_delaunay == 0)
      .real("laplacian_min_weight", min_weight)
      .real("area", std::ldexp(m.M.sum(), 2 * scale.exponent));
  if (opt.mollify) j.real("mollify_epsilon", epsilon).real("mollify_delta", opt.mollify_delta);
  time.add("total", t_start);
  j.object("repairs", repairs_json(report)).object("time_ms", time.json());
  return j.text();
}

inline int command_delaunay_tufted(const Common_options& opt) {
  if (!opt.out.empty()) throw Usage_error("--tufted writes no triangulation: --out does not apply");
  if (!opt.common_subdivision.empty()) throw Usage_error("--tufted does not take --common-subdivision");
  if (!opt.repair)
    throw Usage_error("--tufted reads the file without making it manifold: --no-repair does not apply");
  std::string line;
  {
    Silence_streams silence;
    const Time_limit limit(opt.time_limit_s, opt.kernel == "exact");
    Temporary_files::install_handlers();
    Time_limit::set_phase("reading the input");
    const Clock::time_point t_start = Clock::now();
    std::vector<Mesh::Point> points;
    Tufted_triangles triangles;
    const IT::Read_report report = IT::read_triangle_soup(opt.input, points, triangles);
    const Input_scale scale = normalize_scale(points);
    Step_times time(ms_since(t_start));
    Time_limit::set_phase("building the tufted cover");
    line = dispatch_traits(opt, [&]<class Traits>() {
      return run_delaunay_tufted<Traits>(opt, report, points, triangles, scale, t_start, time);
    });
  }
  return print_json_line(line);
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_DELAUNAY_TUFTED_H
