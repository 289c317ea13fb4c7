// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Demo: the intrinsic Delaunay triangulation of a badly tessellated surface.
//
//   demo_delaunay IN [--out-dir DIR] [--kernel filtered|double]
//
// Reads IN (OFF/OBJ/PLY/STL), builds its intrinsic triangulation, flips it to
// intrinsic Delaunay and prints a before/after table: minimum and maximum
// corner angle, negative cotan weights (which break the maximum principle of
// the cotan Laplacian; weights that are negative only by rounding, about
// -1e-16, on nearly cocircular diamonds, are counted apart), non-Delaunay
// edges (exact test on the stored lengths), flips and times. The surface
// itself is unchanged: same vertices, same total area, same angle sums.
// With --out-dir, also writes DIR/demo_delaunay.json with the same values.
// Exits with 1 on error or if an edge is left non-Delaunay, 0 otherwise.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Stats {
  std::size_t vertices = 0, edges = 0, faces = 0;
  double min_angle_deg = 0, max_angle_deg = 0;
  std::size_t angles_below_5_deg = 0, angles_above_150_deg = 0;
  std::size_t negative_cotan_weights = 0;           // below -1e-12 (1 + |cot a| + |cot b|)
  std::size_t rounding_level_negative_weights = 0;  // negative, but only by rounding
  std::size_t non_delaunay_edges = 0;
  double total_area = 0;
};

template <class Tri>
Stats statistics(const Tri& tri) {
  Stats s;
  s.vertices = tri.number_of_vertices();
  s.edges = tri.number_of_edges();
  s.faces = tri.number_of_faces();
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const auto f : tri.faces()) {
    auto h = tri.halfedge(f);
    for (int k = 0; k < 3; ++k, h = tri.next(h)) {
      const double a = tri.corner_angle(h) * 180.0 / std::numbers::pi;
      lo = (std::min)(lo, a);
      hi = (std::max)(hi, a);
      if (a < 5) ++s.angles_below_5_deg;
      if (a > 150) ++s.angles_above_150_deg;
    }
  }
  s.min_angle_deg = lo;
  s.max_angle_deg = hi;
  // A nearly cocircular diamond has a weight of about +-1e-16 (1 + |cot a| + |cot b|)
  // whatever its diagonal (the 1: a right angle's cotangent is 0 only up to 1e-16,
  // which a rectangle's diagonal has twice): count those apart from the real negative weights.
  for (const auto e : tri.edges()) {
    const auto h = tri.halfedge(e);
    const double w = Tri::Traits_type::to_double(tri.cotan_weight(e));
    const double scale = 1 + std::abs(Tri::Traits_type::to_double(tri.cotan(h))) +
                         std::abs(Tri::Traits_type::to_double(tri.cotan(tri.opposite(h))));
    if (w < -1e-12 * scale) ++s.negative_cotan_weights;
    else if (w < 0) ++s.rounding_level_negative_weights;
  }
  // The exact test (filtered predicate on the stored lengths), whatever the kernel.
  const auto& dc = tri.complex();
  for (const auto e : tri.edges()) {
    const auto h = tri.halfedge(e), t = tri.opposite(h);
    if (dc.is_border(h) || dc.is_border(t)) continue;
    if (IT::Filtered_intrinsic_traits::delaunay_sign(tri.length(tri.next(h)), tri.length(tri.prev(h)), tri.length(h),
                                                    tri.length(tri.next(t)), tri.length(tri.prev(t))) ==
        CGAL::NEGATIVE)
      ++s.non_delaunay_edges;
  }
  s.total_area = tri.total_area();
  return s;
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_stats(const Stats& s) {
  std::ostringstream o;
  o << "{\"vertices\":" << s.vertices << ",\"edges\":" << s.edges << ",\"faces\":" << s.faces
    << ",\"min_angle_deg\":" << json_number(s.min_angle_deg) << ",\"max_angle_deg\":" << json_number(s.max_angle_deg)
    << ",\"angles_below_5_deg\":" << s.angles_below_5_deg << ",\"angles_above_150_deg\":" << s.angles_above_150_deg
    << ",\"negative_cotan_weights\":" << s.negative_cotan_weights
    << ",\"rounding_level_negative_cotan_weights\":" << s.rounding_level_negative_weights
    << ",\"non_delaunay_edges\":" << s.non_delaunay_edges << ",\"total_area\":" << json_number(s.total_area) << "}";
  return o.str();
}

void print_row(const std::string& label, const std::string& before, const std::string& after) {
  std::printf("  %-28s %12s %12s\n", label.c_str(), before.c_str(), after.c_str());
}

int usage() {
  std::cerr << "usage: demo_delaunay IN [--out-dir DIR] [--kernel filtered|double]\n";
  return 1;
}

template <class Traits>
int run(const std::string& in, const std::optional<std::string>& out_dir) {
  using Tri = IT::Intrinsic_triangulation<Traits>;
  auto t = Clock::now();
  Mesh mesh;
  const IT::Read_report report = IT::read_surface_mesh(in, mesh);
  const double load_ms = ms_since(t);

  t = Clock::now();
  std::optional<Tri> tri;
  double mollified_by = 0;
  try {
    tri.emplace(mesh);
  } catch (const IT::Invalid_geometry& e) {
    // Exactly degenerate faces: mollify, explicitly.
    tri.emplace(mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    mollified_by = Traits::to_double(tri->mollify());
    std::cout << "note: " << e.what() << "; mollified every length by " << mollified_by << "\n";
  }
  const double build_ms = ms_since(t);

  const Stats before = statistics(*tri);
  t = Clock::now();
  const std::size_t flips = tri->flip_to_Delaunay();
  const double flip_ms = ms_since(t);
  const Stats after = statistics(*tri);

  const std::string name = std::filesystem::path(in).filename().string();
  std::cout << name << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " triangles"
            << (report.changed() ? " (reader: " + report.summary() + ")" : "") << "; kernel " << Traits::name()
            << "\n\n";
  print_row("", "input mesh", "intrinsic DT");
  print_row("min angle (deg)", fixed(before.min_angle_deg, 2), fixed(after.min_angle_deg, 2));
  print_row("max angle (deg)", fixed(before.max_angle_deg, 2), fixed(after.max_angle_deg, 2));
  print_row("angles < 5 deg", std::to_string(before.angles_below_5_deg), std::to_string(after.angles_below_5_deg));
  print_row("angles > 150 deg", std::to_string(before.angles_above_150_deg),
            std::to_string(after.angles_above_150_deg));
  print_row("negative cotan weights", std::to_string(before.negative_cotan_weights),
            std::to_string(after.negative_cotan_weights));
  if (before.rounding_level_negative_weights + after.rounding_level_negative_weights > 0)
    print_row("  + negative by rounding only", std::to_string(before.rounding_level_negative_weights),
              std::to_string(after.rounding_level_negative_weights));
  print_row("non-Delaunay edges", std::to_string(before.non_delaunay_edges), std::to_string(after.non_delaunay_edges));
  print_row("edges", std::to_string(before.edges), std::to_string(after.edges));
  print_row("flips", "", std::to_string(flips));
  const double area_change = std::abs(after.total_area - before.total_area) / before.total_area;
  std::printf("\n  total area %.10g before, %.10g after (relative change %.1e)\n", before.total_area,
              after.total_area, area_change);
  std::printf("  time: load %.1f ms, build %.2f ms, flip %.2f ms\n", load_ms, build_ms, flip_ms);

  if (out_dir) {
    std::filesystem::create_directories(*out_dir);
    const std::string path = (std::filesystem::path(*out_dir) / "demo_delaunay.json").string();
    std::ofstream out(path);
    out << "{\"input\":" << json_string(in) << ",\"kernel\":" << json_string(Traits::name())
        << ",\"input_vertices\":" << num_vertices(mesh) << ",\"input_faces\":" << num_faces(mesh)
        << ",\"mollified_by\":" << json_number(mollified_by) << ",\"flips\":" << flips
        << ",\"before\":" << json_stats(before) << ",\"after\":" << json_stats(after)
        << ",\"time_ms\":{\"load\":" << json_number(load_ms) << ",\"build\":" << json_number(build_ms)
        << ",\"flip\":" << json_number(flip_ms) << "}}\n";
    if (!out) {
      std::cerr << "demo_delaunay: cannot write " << path << "\n";
      return 1;
    }
    std::cout << "  wrote " << path << "\n";
  }
  return after.non_delaunay_edges == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  std::optional<std::string> in, out_dir;
  std::string kernel = "filtered";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out-dir" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (a == "--kernel" && i + 1 < argc) {
      kernel = argv[++i];
    } else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] != '-' && !in) {
      in = a;
    } else {
      return usage();
    }
  }
  if (!in) return usage();
  try {
    if (kernel == "filtered") return run<IT::Filtered_intrinsic_traits>(*in, out_dir);
    if (kernel == "double") return run<IT::Double_intrinsic_traits>(*in, out_dir);
    std::cerr << "demo_delaunay: unknown kernel '" << kernel << "' (filtered or double)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "demo_delaunay: " << e.what() << "\n";
    return 1;
  }
}
