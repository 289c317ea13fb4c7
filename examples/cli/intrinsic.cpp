// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `intrinsic` command-line tool.
//
//   intrinsic delaunay IN [--kernel filtered|double|exact] [--out OUT.itri] [--mollify]
//                         [--common-subdivision OUT.{off,ply,obj}]
//
// reads a surface mesh (OFF, OBJ, PLY or STL), builds its intrinsic
// triangulation, flips it to the intrinsic Delaunay triangulation and prints
// one JSON line of statistics on stdout. Errors print exactly one line on
// stderr (`intrinsic: error: ...`), nothing on stdout, and exit non-zero:
// 2 for a usage error, 1 for anything else.

#include <CGAL/Intrinsic_triangulations/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/delaunay_refine.h>  // command_refine.h (included in the anonymous namespace)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#ifndef INTRINSIC_VERSION
#define INTRINSIC_VERSION "0.1.0"
#endif

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Clock = std::chrono::steady_clock;

constexpr const char* usage_text =
    "usage: intrinsic <command> [options]\n"
    "\n"
    "Intrinsic triangulations of surface meshes (CGAL).\n"
    "\n"
    "commands:\n"
    "  delaunay IN [options]   build the intrinsic triangulation of the mesh IN\n"
    "                          (OFF, OBJ, PLY or STL), flip it to intrinsic Delaunay\n"
    "                          and print one JSON line of statistics on stdout\n"
    "  refine IN [options]     intrinsic Delaunay refinement (see 'intrinsic refine --help')\n"
    "  simplify IN --target-vertices N [options]  intrinsic simplification of IN\n"
    "  help [COMMAND]          print this help (or the help of COMMAND)\n"
    "\n"
    "  --help, -h              print this help\n"
    "  --version               print the version\n"
    "\n"
    "Run 'intrinsic delaunay --help' for the options of delaunay.\n"
    "Errors print one line on stderr and exit with status 2 (usage) or 1 (input).\n";

constexpr const char* delaunay_usage_text =
    "usage: intrinsic delaunay IN [--kernel filtered|double|exact] [--out OUT.itri] [--mollify]\n"
    "                             [--common-subdivision OUT.{off,ply,obj}]\n"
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
    "  --mollify-delta D    like --mollify with relative delta D > 0\n"
    "  --no-repair          reject a file that needs connectivity repair\n"
    "  --allow-non-manifold repair non-manifold edges and vertices by duplicating\n"
    "                       vertices (rejected by default)\n"
    "  --check              also run the (slow) full validity check\n"
    "  --common-subdivision FILE\n"
    "                       track integer coordinates and write the common\n"
    "                       subdivision of the input and the Delaunay triangulation\n"
    "                       to FILE (.off, .ply or .obj; polygons, 3D positions on\n"
    "                       the input); --out then also stores the coordinates\n"
    "  --help, -h           print this help\n"
    "\n"
    "JSON keys: input, format, kernel, file_vertices, file_faces, input_vertices,\n"
    "input_faces, input_edges, vertices, edges, faces, boundary_edges, degenerate_faces,\n"
    "input_non_delaunay_edges, flips, non_delaunay_edges, non_delaunay_edges_native,\n"
    "non_delaunay_edges_rounded,\n"
    "input_min_angle_deg, min_angle_deg, max_angle_deg, mollify_epsilon (with\n"
    "--mollify), valid (with --check), out (with --out), repairs {...},\n"
    "common_subdivision_vertices, common_subdivision_edges, common_subdivision_faces\n"
    "(with --common-subdivision),\n"
    "time_ms {load, build, mollify, flip, stats, common_subdivision, write, total}.\n"
    "non_delaunay_edges is always counted with an exact predicate on the stored\n"
    "lengths: the filtered kernel's for double lengths (filtered, double), the exact\n"
    "kernel's on its exact lengths (exact); non_delaunay_edges_native with the\n"
    "predicate of the chosen kernel; non_delaunay_edges_rounded with the filtered\n"
    "predicate on the lengths rounded to double.\n";

// A usage error: exit status 2.
struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Delaunay_options {
  std::string input;
  std::string out;
  std::string kernel = "filtered";
  bool mollify = false;
  double mollify_delta = 1e-5;
  bool repair = true;
  bool allow_non_manifold = false;
  bool check = false;
  std::string common_subdivision;
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// ---------------------------------------------------------------------------
// A minimal JSON object writer (one line).

std::string json_string(std::string_view s) {
  std::string o = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
    case '"': o += "\\\""; break;
    case '\\': o += "\\\\"; break;
    case '\n': o += "\\n"; break;
    case '\r': o += "\\r"; break;
    case '\t': o += "\\t"; break;
    default:
      if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
        o += buf;
      } else {
        o += ch;
      }
    }
  }
  return o + "\"";
}

std::string json_number(double x, int fixed_decimals = -1) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  const auto r = fixed_decimals < 0 ? std::to_chars(buf, buf + sizeof buf, x)
                                    : std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, fixed_decimals);
  return std::string(buf, r.ptr);
}

class Json_object {
public:
  Json_object& raw(std::string_view key, const std::string& value) {
    s_ += s_.empty() ? "{" : ",";
    s_ += json_string(key);
    s_ += ':';
    s_ += value;
    return *this;
  }
  Json_object& str(std::string_view key, std::string_view v) { return raw(key, json_string(v)); }
  Json_object& num(std::string_view key, std::size_t v) { return raw(key, std::to_string(v)); }
  Json_object& real(std::string_view key, double v, int fixed_decimals = -1) {
    return raw(key, json_number(v, fixed_decimals));
  }
  Json_object& boolean(std::string_view key, bool v) { return raw(key, v ? "true" : "false"); }
  Json_object& object(std::string_view key, const Json_object& o) { return raw(key, o.text()); }
  std::string text() const { return s_.empty() ? "{}" : s_ + "}"; }

private:
  std::string s_;
};

#include "common_subdivision_option.h"

// ---------------------------------------------------------------------------
// Statistics

// Edges that are not locally Delaunay, decided by the exact predicate of the
// filtered traits on the stored lengths converted to double (the same test
// for every kernel).
template <class Tri>
std::size_t count_non_delaunay_filtered(const Tri& tr) {
  using Traits = typename Tri::Traits_type;
  const auto d = [&](IT::Halfedge_index h) { return Traits::to_double(tr.length(h)); };
  std::size_t n = 0;
  for (const IT::Edge_index e : tr.edges()) {
    const IT::Halfedge_index h = tr.halfedge(e), t = tr.opposite(h);
    if (tr.is_boundary(e) || tr.is_constrained(e)) continue;
    if (IT::Filtered_intrinsic_traits::delaunay_sign(d(tr.next(h)), d(tr.prev(h)), d(h), d(tr.next(t)),
                                                     d(tr.prev(t))) == CGAL::NEGATIVE)
      ++n;
  }
  return n;
}

struct Angle_range {
  double min_deg = std::numeric_limits<double>::infinity();
  double max_deg = -std::numeric_limits<double>::infinity();
};

template <class Tri>
Angle_range corner_angles(const Tri& tr) {
  Angle_range r;
  for (const IT::Halfedge_index h : tr.halfedges()) {
    if (!tr.face(h).is_valid()) continue;  // border halfedge
    const double a = tr.corner_angle(h) * (180.0 / std::numbers::pi);
    r.min_deg = (std::min)(r.min_deg, a);
    r.max_deg = (std::max)(r.max_deg, a);
  }
  return r;
}

template <class Tri>
std::size_t count_degenerate_faces(const Tri& tr) {
  using Traits = typename Tri::Traits_type;
  std::size_t n = 0;
  for (const IT::Face_index f : tr.faces()) {
    const auto l = tr.side_lengths(f);
    if (!Traits::strict_triangle_inequality(l[0], l[1], l[2])) ++n;
  }
  return n;
}

template <class Tri>
std::string describe_first_degenerate_face(const Tri& tr) {
  using Traits = typename Tri::Traits_type;
  for (const IT::Face_index f : tr.faces()) {
    const auto l = tr.side_lengths(f);
    if (!Traits::strict_triangle_inequality(l[0], l[1], l[2])) {
      const IT::Halfedge_index h = tr.halfedge(f);
      return "face " + std::to_string(f.idx()) + " (vertices " + std::to_string(tr.source(h).idx()) + ", " +
             std::to_string(tr.target(h).idx()) + ", " + std::to_string(tr.target(tr.next(h)).idx()) + ")";
    }
  }
  return "a face";
}

Json_object repairs_json(const IT::Read_report& r) {
  Json_object o;
  o.boolean("changed", r.changed())
      .boolean("repaired", r.repaired)
      .num("merged_duplicate_points", r.merged_duplicate_points)
      .num("simplified_polygons", r.simplified_polygons)
      .num("split_pinched_polygons", r.split_pinched_polygons)
      .num("removed_degenerate_polygons", r.removed_degenerate_polygons)
      .num("removed_duplicate_polygons", r.removed_duplicate_polygons)
      .num("non_manifold_edges", r.non_manifold_edges)
      .num("reoriented_polygons", r.reoriented_polygons)
      .num("non_manifold_vertices", r.non_manifold_vertices)
      .num("duplicated_vertices", r.duplicated_vertices)
      .num("removed_isolated_vertices", r.removed_isolated_vertices)
      .num("file_polygons", r.file_polygons)
      .num("triangulated_polygons", r.triangulated_polygons)
      .num("degenerate_polygon_triangulations", r.degenerate_polygon_triangulations)
      .num("degenerate_triangles", r.degenerate_triangles)
      .str("summary", r.summary());
  return o;
}

// ---------------------------------------------------------------------------
// The delaunay command, for one kernel.

template <class Traits, class Correspondence = IT::No_correspondence>
std::string run_delaunay(const Delaunay_options& opt, const Mesh& mesh, const IT::Read_report& rep, double load_ms,
                         Clock::time_point t_start) {
  using Tri = IT::Intrinsic_triangulation<Traits, Correspondence>;
  Json_object time;
  time.real("load", load_ms, 3);

  // Build. Degenerate faces are always accepted here and diagnosed below, so
  // that the message can name the face and suggest --mollify.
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
    epsilon = Traits::to_double(tr.mollify(opt.mollify_delta));
    time.real("mollify", ms_since(t0), 3);
    if (count_degenerate_faces(tr) > 0)
      throw IT::Invalid_geometry("'" + opt.input + "': " + describe_first_degenerate_face(tr) +
                                 " is still degenerate after mollification");
  }

  const std::size_t input_non_delaunay = count_non_delaunay_filtered(tr);
  const Angle_range input_angles = corner_angles(tr);
  const std::size_t input_edges = tr.number_of_edges();

  t0 = Clock::now();
  const std::size_t flips = tr.flip_to_Delaunay();
  time.real("flip", ms_since(t0), 3);

  t0 = Clock::now();
  const std::size_t non_delaunay_rounded = count_non_delaunay_filtered(tr);
  const std::size_t non_delaunay_native = tr.number_of_non_Delaunay_edges();
  // Exact on the stored lengths: for exact lengths that is the exact kernel's own predicate.
  const std::size_t non_delaunay = Traits::has_exact_constructions ? non_delaunay_native : non_delaunay_rounded;
  const Angle_range angles = corner_angles(tr);
  std::size_t boundary_edges = 0;
  for (const IT::Edge_index e : tr.edges())
    if (tr.is_boundary(e)) ++boundary_edges;
  std::string validity;
  if (opt.check) validity = tr.check_validity();
  time.real("stats", ms_since(t0), 3);
  if (opt.check && !validity.empty())
    throw IT::Intrinsic_error("internal error: the triangulation is invalid after flipping: " + validity);

  Common_subdivision_summary subdivision;
  if constexpr (!std::is_same_v<Correspondence, IT::No_correspondence>)
    subdivision = write_common_subdivision(tr, mesh, opt.common_subdivision, time);

  if (!opt.out.empty()) {
    t0 = Clock::now();
    IT::IO::Itri_write_options wo;
    wo.input_vertex_to_file_vertex = rep.vertex_to_file_vertex;
    IT::IO::write_itri(opt.out, tr, wo);
    time.real("write", ms_since(t0), 3);
  }
  time.real("total", ms_since(t_start), 3);

  Json_object j;
  j.str("command", "delaunay")
      .str("input", opt.input)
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
      .num("flips", flips)
      .num("non_delaunay_edges", non_delaunay)
      .num("non_delaunay_edges_native", non_delaunay_native)
      .num("non_delaunay_edges_rounded", non_delaunay_rounded)
      .real("input_min_angle_deg", input_angles.min_deg)
      .real("min_angle_deg", angles.min_deg)
      .real("max_angle_deg", angles.max_deg);
  if (opt.mollify) j.real("mollify_epsilon", epsilon).real("mollify_delta", opt.mollify_delta);
  if (opt.check) j.boolean("valid", validity.empty());
  if (!opt.out.empty()) j.str("out", opt.out);
  if (!opt.common_subdivision.empty())
    j.num("common_subdivision_vertices", subdivision.vertices)
        .num("common_subdivision_edges", subdivision.edges)
        .num("common_subdivision_faces", subdivision.faces);
  j.object("repairs", repairs_json(rep)).object("time_ms", time);
  return j.text();
}

// ---------------------------------------------------------------------------
// Command line

bool is_help(std::string_view a) { return a == "--help" || a == "-h"; }

// Value of an option: `--name=value`, or the next argument.
std::string option_value(std::string_view arg, std::string_view name, int& i, int argc, char** argv) {
  std::string v;
  if (arg.size() > name.size() && arg[name.size()] == '=') {
    v = std::string(arg.substr(name.size() + 1));
  } else {
    if (i + 1 >= argc) throw Usage_error("option '" + std::string(name) + "' needs a value");
    const std::string_view next = argv[i + 1];
    if (next.size() > 1 && next[0] == '-' && next.substr(0, 2) == "--")
      throw Usage_error("option '" + std::string(name) + "' needs a value");
    v = std::string(next);
    ++i;
  }
  if (v.empty()) throw Usage_error("option '" + std::string(name) + "' needs a value");
  return v;
}

bool matches_option(std::string_view arg, std::string_view name) {
  return arg == name || (arg.size() > name.size() && arg.substr(0, name.size()) == name && arg[name.size()] == '=');
}

// Parses the arguments of `delaunay`; returns false if help was asked for.
bool parse_delaunay(int argc, char** argv, Delaunay_options& opt) {
  bool have_input = false, options_done = false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (!options_done && a.size() > 1 && a[0] == '-') {
      if (a == "--") {
        options_done = true;
      } else if (is_help(a)) {
        return false;
      } else if (matches_option(a, "--kernel")) {
        opt.kernel = option_value(a, "--kernel", i, argc, argv);
        if (opt.kernel != "filtered" && opt.kernel != "double" && opt.kernel != "exact")
          throw Usage_error("unknown kernel '" + opt.kernel + "' (expected filtered, double or exact)");
      } else if (matches_option(a, "--out")) {
        opt.out = option_value(a, "--out", i, argc, argv);
      } else if (a == "-o") {
        opt.out = option_value(a, "-o", i, argc, argv);
      } else if (a == "--mollify") {
        opt.mollify = true;
      } else if (matches_option(a, "--mollify-delta")) {
        const std::string v = option_value(a, "--mollify-delta", i, argc, argv);
        double d = 0;
        const auto r = std::from_chars(v.data(), v.data() + v.size(), d);
        if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !(d > 0) || !std::isfinite(d))
          throw Usage_error("bad value '" + v + "' for '--mollify-delta' (expected a positive number)");
        opt.mollify = true;
        opt.mollify_delta = d;
      } else if (a == "--no-repair") {
        opt.repair = false;
      } else if (a == "--allow-non-manifold") {
        opt.allow_non_manifold = true;
      } else if (a == "--check") {
        opt.check = true;
      } else if (matches_option(a, "--common-subdivision")) {
        opt.common_subdivision = option_value(a, "--common-subdivision", i, argc, argv);
        common_subdivision_format(opt.common_subdivision);
      } else {
        throw Usage_error("unknown option '" + std::string(a) + "' for 'delaunay' (see 'intrinsic delaunay --help')");
      }
    } else {
      if (have_input) throw Usage_error("unexpected argument '" + std::string(a) + "' (only one input file)");
      opt.input = std::string(a);
      have_input = true;
    }
  }
  if (!have_input) throw Usage_error("missing input file (usage: intrinsic delaunay IN [options])");
  return true;
}

// Discards what the libraries print on the standard streams while the command
// runs (CGAL readers may warn on std::cerr), so that stdout carries the JSON
// line only and stderr at most the one error line.
class Silence_streams {
public:
  Silence_streams()
      : cout_(std::cout.rdbuf(sink_.rdbuf())), cerr_(std::cerr.rdbuf(sink_.rdbuf())),
        clog_(std::clog.rdbuf(sink_.rdbuf())) {}
  ~Silence_streams() {
    std::cout.rdbuf(cout_);
    std::cerr.rdbuf(cerr_);
    std::clog.rdbuf(clog_);
  }
  Silence_streams(const Silence_streams&) = delete;
  Silence_streams& operator=(const Silence_streams&) = delete;

private:
  std::ostringstream sink_;
  std::streambuf *cout_, *cerr_, *clog_;
};

int command_delaunay(int argc, char** argv) {
  Delaunay_options opt;
  if (!parse_delaunay(argc, argv, opt)) {
    std::cout << delaunay_usage_text;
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
    const bool coordinates = !opt.common_subdivision.empty();
    if (opt.kernel == "filtered")
      line = coordinates ? run_delaunay<IT::Filtered_intrinsic_traits, IT::Integer_coordinates<IT::Filtered_intrinsic_traits>>(opt, mesh, rep, load_ms, t_start)
                         : run_delaunay<IT::Filtered_intrinsic_traits>(opt, mesh, rep, load_ms, t_start);
    else if (opt.kernel == "double")
      line = coordinates ? run_delaunay<IT::Double_intrinsic_traits, IT::Integer_coordinates<IT::Double_intrinsic_traits>>(opt, mesh, rep, load_ms, t_start)
                         : run_delaunay<IT::Double_intrinsic_traits>(opt, mesh, rep, load_ms, t_start);
    else
      line = coordinates ? run_delaunay<IT::Exact_intrinsic_traits<>, IT::Integer_coordinates<IT::Exact_intrinsic_traits<>>>(opt, mesh, rep, load_ms, t_start)
                         : run_delaunay<IT::Exact_intrinsic_traits<>>(opt, mesh, rep, load_ms, t_start);
  }
  std::cout << line << '\n' << std::flush;
  return std::cout ? 0 : 1;
}

#include "command_refine.h"
} // namespace (subcommand headers include their library headers at file scope)
#include "command_simplify.h"
namespace {

// One line: newlines and other control characters of a message become spaces.
std::string one_line(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? std::string("unknown error") : s;
}

int error(const std::string& what, int status) {
  std::cerr << "intrinsic: error: " << one_line(what) << '\n' << std::flush;
  return status;
}

int run(int argc, char** argv) {
  if (argc < 2) throw Usage_error("missing command (try 'intrinsic --help')");
  const std::string_view cmd = argv[1];
  if (is_help(cmd) || cmd == "help") {
    if (cmd == "help" && argc > 2) {
      const std::string_view topic = argv[2];
      if (topic == "delaunay") {
        std::cout << delaunay_usage_text;
        return 0;
      }
      if (topic == "refine") {
        std::cout << refine_usage_text;
        return 0;
      }
      if (topic == "simplify") {
        std::cout << simplify_usage_text;
        return 0;
      }
      if (topic != "help")
        throw Usage_error("unknown command '" + std::string(topic) + "' (expected delaunay, refine or simplify)");
    }
    std::cout << usage_text;
    return 0;
  }
  if (cmd == "--version" || cmd == "version") {
    std::cout << "intrinsic " << INTRINSIC_VERSION << '\n';
    return 0;
  }
  if (cmd == "delaunay") return command_delaunay(argc, argv);
  if (cmd == "refine") return command_refine(argc, argv);
  if (cmd == "simplify") return command_simplify(argc, argv);
  if (cmd.size() > 1 && cmd[0] == '-') throw Usage_error("unknown option '" + std::string(cmd) + "' (try 'intrinsic --help')");
  throw Usage_error("unknown command '" + std::string(cmd) + "' (expected delaunay, refine, simplify or help)");
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Usage_error& e) {
    return error(e.what(), 2);
  } catch (const IT::Intrinsic_error& e) {
    return error(e.what(), 1);
  } catch (const std::bad_alloc&) {
    return error("out of memory", 1);
  } catch (const std::exception& e) {
    return error(e.what(), 1);
  } catch (...) {
    return error("unknown exception", 1);
  }
}
