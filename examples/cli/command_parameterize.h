// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `parameterize` subcommand of the `intrinsic` tool:
//
//   intrinsic parameterize IN --target disk|sphere|cones [--boundary circle|fixed]
//                          [--cones N | --cone-vertices V:ANGLE,...]
//                          [--out OUT.obj] [--common-subdivision CS.ply] [--kernel K] [--mollify]
//
// The discrete conformal map of a disk solved on its double (Conformal/
// Conformal_disk_double.h: Newton on the scale factors, Ptolemy flips), the
// layout of its original half and its common subdivision with the input with
// the map's points on both (Conformal/Conformal_disk_double_map.h: projective
// interpolation).

#ifndef INTRINSIC_CLI_COMMAND_PARAMETERIZE_H
#define INTRINSIC_CLI_COMMAND_PARAMETERIZE_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double_map.h>
#include <CGAL/Intrinsic_triangulations/Conformal/write_conformal_OBJ.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr const char* parameterize_usage_text =
    "usage: intrinsic parameterize IN --target disk|sphere|cones [--boundary circle|fixed]\n"
    "                              [--cones N | --cone-vertices V:ANGLE,...]\n"
    "                              [--out OUT.obj] [--common-subdivision CS.ply]\n"
    "                              [--kernel filtered|double|exact]\n"
    "\n"
    "Reads the surface mesh IN and computes its discrete conformal map to the\n"
    "target (Gillespie, Springborn & Crane 2021): log scale factors by Newton's\n"
    "method, the triangulation kept Delaunay by Ptolemy flips, the correspondence\n"
    "with the input through integer coordinates; prints one JSON line on stdout.\n"
    "\n"
    "options:\n"
    "  --target T              'disk' (a mesh with one boundary loop, genus 0, laid\n"
    "                          out flat in the plane); 'sphere' and 'cones' are not\n"
    "                          available yet\n"
    "  --boundary B            for 'disk': 'circle' (default: the boundary vertices on\n"
    "                          a circle) or 'fixed' (the boundary edges keep their\n"
    "                          lengths)\n"
    "  --out FILE, -o FILE     write the map on the common subdivision of the input\n"
    "                          and the final triangulation as OBJ: 'v' the points on\n"
    "                          the input, 'vt' the texture coordinates (the layout\n"
    "                          scaled into the unit square, its aspect kept), faces\n"
    "                          'f v/vt ...' (the subdivision's polygons)\n"
    "  --common-subdivision FILE  write the common subdivision on the input (OFF, OBJ,\n"
    "                          PLY or STL by its extension)\n"
    "  --kernel K              'filtered' (default), 'double' or 'exact': the traits\n"
    "                          of the input's triangulation (the solve is in double)\n"
    "  --mollify, --no-repair, --allow-non-manifold, --time-limit S, --progress\n"
    "                          as for 'intrinsic delaunay'\n"
    "  --help, -h              print this help\n"
    "\n"
    "The disk is solved on its double (two copies glued along the boundary), where\n"
    "the flips may cross the boundary; its original half is laid out.\n"
    "\n"
    "JSON keys: command, input, format, kernel, target, boundary, vertices,\n"
    "cone_vertices (0: a disk has none), method ('double'), converged,\n"
    "ptolemy_flips, newton_iterations, boundary_updates (circle: the times the\n"
    "boundary's turning angles were recomputed), max_angle_error (radians),\n"
    "flipped_triangles and degenerate_triangles (final faces of the double meeting\n"
    "the original half, clockwise or flat in the layout),\n"
    "simple_boundary, common_subdivision_faces and flipped_polygons (with --out or\n"
    "--common-subdivision: the subdivision's polygons with a clockwise corner in\n"
    "uv), out, common_subdivision, time_ms {load, build, mollify, solve, layout,\n"
    "common_subdivision, write, total}. A map that did not converge is not written.\n";

constexpr double parameterize_angle_tolerance = 1e-10;

inline std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

struct Parameterize_options {
  Common_options base;
  std::string target;
  IT::Disk_boundary boundary = IT::Disk_boundary::circle;
  std::string common_subdivision;
};

// Parses the arguments of `parameterize`; returns false if help was asked for.
inline bool parse_parameterize(int argc, char** argv, Parameterize_options& opt) {
  Common_options& b = opt.base;
  bool have_boundary = false, have_cones = false;
  const bool parsed = parse_arguments(
      argc, argv, "parameterize", "intrinsic parameterize IN --target disk|sphere|cones [options]", b.input,
      [&](std::string_view a, int& i) {
        if (matches_option(a, "--target")) {
          opt.target = option_value(a, "--target", i, argc, argv);
          if (opt.target != "disk" && opt.target != "sphere" && opt.target != "cones")
            throw Usage_error("bad value '" + opt.target + "' for '--target' (expected disk, sphere or cones)");
        } else if (matches_option(a, "--boundary")) {
          const std::string v = option_value(a, "--boundary", i, argc, argv);
          if (v == "circle") opt.boundary = IT::Disk_boundary::circle;
          else if (v == "fixed") opt.boundary = IT::Disk_boundary::fixed_lengths;
          else throw Usage_error("bad value '" + v + "' for '--boundary' (expected circle or fixed)");
          have_boundary = true;
        } else if (matches_option(a, "--cones") || matches_option(a, "--cone-vertices")) {
          option_value(a, matches_option(a, "--cones") ? "--cones" : "--cone-vertices", i, argc, argv);
          have_cones = true;
        } else if (matches_option(a, "--common-subdivision")) {
          opt.common_subdivision = option_value(a, "--common-subdivision", i, argc, argv);
        } else {
          return parse_common_option(a, i, argc, argv, b, Kernel_options::kernel_only);
        }
        return true;
      });
  if (!parsed) return false;
  if (opt.target.empty())
    throw Usage_error("missing '--target disk|sphere|cones' for 'parameterize' (use '--target disk' for a mesh "
                      "with one boundary loop)");
  if (opt.target != "disk")
    throw Usage_error("'--target " + opt.target + "' is not available yet; use '--target disk' (a mesh with one "
                      "boundary loop)");
  if (have_cones) throw Usage_error("'--cones' and '--cone-vertices' go with '--target cones', not available yet");
  (void)have_boundary;
  return true;
}

// The layout's uv scaled into the unit square (aspect kept), per halfedge.
inline std::vector<std::array<double, 2>> unit_square_uv(const std::vector<std::array<double, 2>>& uv) {
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (const auto& p : uv)
    for (int k = 0; k < 2; ++k)
      if (std::isfinite(p[k])) {
        lo[k] = (std::min)(lo[k], p[k]);
        hi[k] = (std::max)(hi[k], p[k]);
      }
  const double extent = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  const double s = extent > 0 ? 1.0 / extent : 1.0;
  std::vector<std::array<double, 2>> out(uv.size());
  for (std::size_t h = 0; h < uv.size(); ++h) out[h] = {(uv[h][0] - lo[0]) * s, (uv[h][1] - lo[1]) * s};
  return out;
}

// Polygons of the map with a corner that does not turn left in uv (exact orientation).
inline std::size_t count_flipped_polygons(const IT::Conformal_map_polygons& m) {
  using P = CGAL::Epick::Point_2;
  std::size_t flipped = 0;
  for (std::size_t f = 0; f < m.number_of_faces(); ++f) {
    const std::size_t b = m.face_offsets[f], n = m.face_offsets[f + 1] - b;
    bool ok = n >= 3;
    for (std::size_t k = 0; k < n && ok; ++k) {
      const auto& p = m.corner_uv[b + k];
      const auto& q = m.corner_uv[b + (k + 1) % n];
      const auto& r = m.corner_uv[b + (k + 2) % n];
      // A crossing on a straight side is collinear with its neighbours: only a right turn is a fold.
      ok = CGAL::orientation(P(p[0], p[1]), P(q[0], q[1]), P(r[0], r[1])) != CGAL::RIGHT_TURN;
    }
    flipped += !ok;
  }
  return flipped;
}

template <class Traits>
std::string run_parameterize(const Parameterize_options& opt, const Output_files& outputs, const Loaded_input& in) {
  using Tri = IT::Intrinsic_triangulation<Traits, IT::Integer_coordinates<Traits>>;
  const Common_options& b = opt.base;
  Step_times time(in.load_ms);

  Time_limit::set_phase("building the triangulation");
  auto t0 = Clock::now();
  Tri t(in.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  prepare_input(t, b, in.scale, t0, time, After_mollify::require_nondegenerate);

  Time_limit::set_phase("solving for the scale factors");
  t0 = Clock::now();
  // The disk is solved on its double (a closed sphere, where the Ptolemy flips
  // may cross the boundary), then its original half is laid out.
  // 1e-10 rad: below it the rounding of the angle sums of large meshes decides (the test is 1e-9).
  const IT::Conformal_disk_double_result<double> r =
      IT::conformal_disk_double(t, opt.boundary, IT::parameters::angle_tolerance(parameterize_angle_tolerance));
  time.add("solve", t0);
  const bool subdivide = !b.out.empty() || !opt.common_subdivision.empty();
  const double angle_error = (std::max)(r.solution.max_angle_error, r.max_boundary_error);
  // A map that did not converge is not written (the JSON line alone says converged: false).
  if (!r.converged && subdivide)
    throw IT::Intrinsic_error("the conformal map did not converge (largest angle error " + short_number(angle_error) +
                              " rad after " + std::to_string(r.solution.newton_iterations) +
                              " Newton iterations), nothing written" +
                              (opt.boundary == IT::Disk_boundary::circle ? "; try '--boundary fixed'" : ""));

  // The layout of the half needs the common subdivision of the double: which
  // final faces meet the original half, and the polygons there.
  Time_limit::set_phase("laying out the map");
  t0 = Clock::now();
  std::vector<std::array<double, 3>> points;
  points.reserve(in.mesh.number_of_vertices());
  for (const Mesh::Vertex_index v : in.mesh.vertices()) {
    const auto& p = in.mesh.point(v);
    points.push_back({in.scale.to_file(p.x()), in.scale.to_file(p.y()), in.scale.to_file(p.z())});
  }
  IT::Conformal_disk_map map = IT::conformal_disk_double_map(t, points, r);
  time.add("layout", t0);

  std::size_t subdivision_faces = 0, flipped_polygons = 0;
  if (subdivide) {
    Time_limit::set_phase("building the common subdivision");
    t0 = Clock::now();
    map.polygons.corner_uv = unit_square_uv(map.polygons.corner_uv);
    subdivision_faces = map.polygons.number_of_faces();
    flipped_polygons = count_flipped_polygons(map.polygons);
    time.add("common_subdivision", t0);

    t0 = Clock::now();
    if (!b.out.empty())
      outputs.write(b.out, [&](const std::string& path) {
        std::ofstream f(path, std::ios::binary);
        IT::write_conformal_OBJ(f, map.polygons);
        if (!f.flush()) throw IT::Intrinsic_error("cannot write '" + b.out + "'");
      });
    if (!opt.common_subdivision.empty()) {
      // The polygons of the original half, on the input (already in file units).
      std::vector<Mesh::Point> soup_points;
      for (const auto& p : map.polygons.points) soup_points.emplace_back(p[0], p[1], p[2]);
      std::vector<std::vector<std::size_t>> soup_faces;
      for (std::size_t f = 0; f < map.polygons.number_of_faces(); ++f)
        soup_faces.emplace_back(map.polygons.corner_vertex.begin() + std::ptrdiff_t(map.polygons.face_offsets[f]),
                                map.polygons.corner_vertex.begin() + std::ptrdiff_t(map.polygons.face_offsets[f + 1]));
      Mesh out;
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup_points, soup_faces, out);
      outputs.write(opt.common_subdivision, [&](const std::string& path) {
        if (!CGAL::IO::write_polygon_mesh(path, out, CGAL::parameters::stream_precision(17)))
          throw IT::Intrinsic_error("cannot write the common subdivision");
      });
    }
    time.add("write", t0);
  }

  Json_object j;
  j.str("command", "parameterize")
      .str("input", b.input)
      .str("format", in.report.format)
      .str("kernel", Traits::name())
      .str("target", opt.target)
      .str("boundary", opt.boundary == IT::Disk_boundary::circle ? "circle" : "fixed")
      .num("vertices", t.number_of_vertices())
      .num("cone_vertices", std::size_t(0))
      .str("method", "double")
      .boolean("converged", r.converged)
      .num("ptolemy_flips", r.solution.ptolemy_flips)
      .num("newton_iterations", r.solution.newton_iterations)
      .num("boundary_updates", r.boundary_updates)
      .real("max_angle_error", angle_error)
      .num("flipped_triangles", map.flipped_triangles)
      .num("degenerate_triangles", map.degenerate_triangles)
      .boolean("simple_boundary", map.boundary_is_simple);
  if (subdivide) j.num("common_subdivision_faces", subdivision_faces).num("flipped_polygons", flipped_polygons);
  if (!b.out.empty()) j.str("out", b.out);
  if (!opt.common_subdivision.empty()) j.str("common_subdivision", opt.common_subdivision);
  return finish_json(j, in, time);
}

inline int command_parameterize(int argc, char** argv) {
  Parameterize_options opt;
  if (!parse_parameterize(argc, argv, opt)) {
    std::cout << parameterize_usage_text;
    return 0;
  }
  Output_files outputs(opt.base.input, {{"--out", opt.base.out}, {"--common-subdivision", opt.common_subdivision}});
  return run_on_input(opt.base, [&](const Loaded_input& in) {
    return outputs.commit(
        dispatch_traits(opt.base, [&]<class Traits>() { return run_parameterize<Traits>(opt, outputs, in); }));
  });
}

} // namespace

#endif // INTRINSIC_CLI_COMMAND_PARAMETERIZE_H
