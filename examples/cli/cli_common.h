// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What every subcommand of the `intrinsic` tool shares, so that each
// `command_<name>.h` only states what is its own: the usage error (exit
// status 2), JSON writing, the argument loop and the options several commands
// accept, reading the input with the library's output silenced, the kernel
// dispatch, and the statistics and JSON keys common to all commands. The
// CLI's contract (flags, messages, JSON keys and their order) is spelled out
// here once; doc/cli.md documents it.
//
// The tool is one translation unit: everything is in an anonymous namespace.

#ifndef INTRINSIC_CLI_CLI_COMMON_H
#define INTRINSIC_CLI_CLI_COMMON_H

#include "core_diagnostics.h"
#include "input_scale.h"
#include "output_files.h"
#include "progress.h"
#include "time_limit.h"

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Clock = std::chrono::steady_clock;

// A usage error: exit status 2.
struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// ---------------------------------------------------------------------------
// A minimal JSON object writer (one line).

// The length of the well-formed UTF-8 sequence at s[i] (no overlong form, no
// surrogate, at most U+10FFFF), or 0 if the byte there starts none.
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
  const auto tail = [&](std::size_t k) { return (byte(k) & 0xC0u) == 0x80u; };
  const unsigned c = byte(i), d = byte(i + 1);
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return tail(i + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const bool second = (c == 0xE0) ? (d >= 0xA0 && d <= 0xBF) : (c == 0xED) ? (d >= 0x80 && d <= 0x9F) : tail(i + 1);
    return second && tail(i + 2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const bool second = (c == 0xF0) ? (d >= 0x90 && d <= 0xBF) : (c == 0xF4) ? (d >= 0x80 && d <= 0x8F) : tail(i + 1);
    return second && tail(i + 2) && tail(i + 3) ? 4 : 0;
  }
  return 0;
}

// A JSON string literal. Valid UTF-8 is kept as is; each byte that does not
// belong to a well-formed UTF-8 sequence (a file name can hold any byte) becomes
// U+FFFD, so that the line is always valid JSON.
inline std::string json_string(std::string_view s) {
  std::string o = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x80) {
      const std::size_t n = utf8_sequence_length(s, i);
      if (n == 0) {
        o += "\xEF\xBF\xBD";
      } else {
        o.append(s.substr(i, n));
        i += n - 1;
      }
      continue;
    }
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

inline std::string json_number(double x, int fixed_decimals = -1) {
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

// Wall-clock times of a command's steps (JSON `time_ms`, milliseconds with 3 decimals).
class Step_times {
public:
  explicit Step_times(double load_ms) { json_.real("load", load_ms, 3); }
  void add(std::string_view step, Clock::time_point t0) { json_.real(step, ms_since(t0), 3); }
  Json_object& json() { return json_; }

private:
  Json_object json_;
};

// ---------------------------------------------------------------------------
// Command line

inline bool is_help(std::string_view a) { return a == "--help" || a == "-h"; }

// Value of an option: `--name=value`, or the next argument.
inline std::string option_value(std::string_view arg, std::string_view name, int& i, int argc, char** argv) {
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

inline bool matches_option(std::string_view arg, std::string_view name) {
  return arg == name || (arg.size() > name.size() && arg.substr(0, name.size()) == name && arg[name.size()] == '=');
}

inline double parse_real_option(const std::string& v, std::string_view name) {
  double d = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), d);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(d))
    throw Usage_error("bad value '" + v + "' for '" + std::string(name) + "' (expected a number)");
  return d;
}

// --mollify-delta D: the relative delta of mollify(), in (0, 1] (a delta of
// the mean length itself already makes every face nearly equilateral; larger
// ones only inflate the lengths, towards overflow).
inline double parse_mollify_delta(const std::string& v) {
  double d = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), d);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !(d > 0) || !(d <= 1))
    throw Usage_error("bad value '" + v + "' for '--mollify-delta' (expected a number in (0, 1])");
  return d;
}

inline std::size_t parse_count_option(const std::string& v, std::string_view name) {
  unsigned long long n = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size())
    throw Usage_error("bad value '" + v + "' for '" + std::string(name) + "' (expected a non-negative integer)");
  return static_cast<std::size_t>(n);
}

// A count option within [lo, hi].
inline unsigned parse_count_in_range(const std::string& v, const char* option, unsigned lo, unsigned hi) {
  const std::size_t n = parse_count_option(v, option);
  if (n < lo || n > hi)
    throw Usage_error("bad value '" + v + "' for '" + option + "' (expected an integer from " + std::to_string(lo) +
                      " to " + std::to_string(hi) + ")");
  return unsigned(n);
}

// The argument loop of a subcommand (argv[2] on): one input file, `--` ends
// the options, `--help`/`-h` asks for help (returns false). Every other
// option goes to `parse_option(arg, i)`, which returns whether it knows it
// (and may consume argv[i + 1] by advancing i). `synopsis` is quoted in the
// message for a missing input.
template <class Option_parser>
bool parse_arguments(int argc, char** argv, const std::string& command, const std::string& synopsis,
                     std::string& input, Option_parser&& parse_option) {
  bool have_input = false, options_done = false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (!options_done && a.size() > 1 && a[0] == '-') {
      if (a == "--") {
        options_done = true;
      } else if (is_help(a)) {
        return false;
      } else if (!parse_option(a, i)) {
        throw Usage_error("unknown option '" + std::string(a) + "' for '" + command + "' (see 'intrinsic " + command +
                          " --help')");
      }
    } else {
      if (have_input) throw Usage_error("unexpected argument '" + std::string(a) + "' (only one input file)");
      input = std::string(a);
      have_input = true;
    }
  }
  if (!have_input) throw Usage_error("missing input file (usage: " + synopsis + ")");
  return true;
}

// The options of the input, the output and the checks, shared by the commands.
struct Common_options {
  std::string input;
  std::string out;
  std::string kernel = "filtered";
  bool mollify = false;
  double mollify_delta = 1e-5;
  bool repair = true;
  bool allow_non_manifold = false;
  bool check = false;
  std::string common_subdivision;
  double time_limit_s = 0;  // --time-limit; 0: none
  bool progress = false;    // --progress (progress.h)
  std::string correspondence;  // --correspondence (correspondence_option.h); empty: the command's default
};

// The options of the command that runs, kept for the hint of its error line (error_hints.h).
inline Common_options& options_of_running_command() {
  static Common_options o;
  return o;
}

// The lower-case extension of a --common-subdivision path; a usage error unless off, ply or obj.
inline std::string common_subdivision_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".off" && ext != ".ply" && ext != ".obj")
    throw Usage_error("bad extension for '--common-subdivision' output '" + path + "' (expected .off, .ply or .obj)");
  return ext.substr(1);
}

// Which of the shared options a command accepts beyond --out/-o, --mollify,
// --no-repair, --allow-non-manifold, --check and --time-limit: neither --kernel nor
// --common-subdivision, --kernel only (`simplify`), or both.
enum class Kernel_options { rejected, kernel_only, accepted };

// Parses one of the shared options into `o`; returns false if `a` is none of them.
inline bool parse_common_option(std::string_view a, int& i, int argc, char** argv, Common_options& o,
                                Kernel_options kernel_options) {
  if (matches_option(a, "--out")) {
    o.out = option_value(a, "--out", i, argc, argv);
  } else if (a == "-o") {
    o.out = option_value(a, "-o", i, argc, argv);
  } else if (a == "--mollify") {
    o.mollify = true;
  } else if (a == "--no-repair") {
    o.repair = false;
  } else if (a == "--allow-non-manifold") {
    o.allow_non_manifold = true;
  } else if (a == "--check") {
    o.check = true;
  } else if (a == "--progress") {
    o.progress = true;
  } else if (matches_option(a, "--time-limit")) {
    const std::string v = option_value(a, "--time-limit", i, argc, argv);
    o.time_limit_s = parse_real_option(v, "--time-limit");
    if (!(o.time_limit_s > 0))
      throw Usage_error("bad value '" + v + "' for '--time-limit' (expected a positive number of seconds)");
  } else if (kernel_options == Kernel_options::rejected) {
    return false;
  } else if (matches_option(a, "--kernel")) {
    o.kernel = option_value(a, "--kernel", i, argc, argv);
    if (o.kernel != "filtered" && o.kernel != "double" && o.kernel != "exact")
      throw Usage_error("unknown kernel '" + o.kernel + "' (expected filtered, double or exact)");
  } else if (kernel_options == Kernel_options::accepted && matches_option(a, "--common-subdivision")) {
    o.common_subdivision = option_value(a, "--common-subdivision", i, argc, argv);
    common_subdivision_format(o.common_subdivision);
  } else {
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// Running a command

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

// The mesh as read, with what reading it took.
struct Loaded_input {
  Mesh mesh;  // rescaled by 2^-scale.exponent (input_scale.h)
  Input_scale scale;
  IT::Read_report report;
  Clock::time_point t_start;  // before reading: `time_ms.total` counts from here
  double load_ms = 0;
};

// Reads the input of `o`, calls `make_line(input)` for the JSON line (both
// with the libraries' output silenced), then prints the line. Returns the
// exit status.
template <class Make_line>
int run_on_input(const Common_options& o, Make_line&& make_line) {
  std::string line;
  {
    Silence_streams silence;
    const Time_limit limit(o.time_limit_s, o.kernel == "exact");
    options_of_running_command() = o;
    Temporary_files::install_handlers();
    Time_limit::set_phase("reading the input");
    const Progress_display progress(o.progress);
    Loaded_input in;
    in.t_start = Clock::now();
    IT::Read_options ro;
    ro.repair = o.repair;
    ro.allow_non_manifold_vertex_split = o.allow_non_manifold;
    in.report = IT::read_surface_mesh(o.input, in.mesh, ro);
    in.scale = normalize_scale(in.mesh);
    in.load_ms = ms_since(in.t_start);
    Time_limit::set_phase("building the triangulation");
    line = make_line(std::as_const(in));
  }
  return print_json_line(line);
}

// Calls `run.template operator()<Traits>()` with the traits of `o.kernel`.
template <class Run>
std::string dispatch_traits(const Common_options& o, Run&& run) {
  if (o.kernel == "filtered") return run.template operator()<IT::Filtered_intrinsic_traits>();
  if (o.kernel == "double") return run.template operator()<IT::Double_intrinsic_traits>();
  const Core_diagnostics_directory core_diagnostics;  // where CORE's warnings go, not the user's directory
  return run.template operator()<IT::Exact_intrinsic_traits<>>();
}

// Calls `run.template operator()<Traits, Correspondence>()` with the traits
// of `o.kernel` and, with --common-subdivision, the integer coordinates of
// those traits as the correspondence (else none). The exact kernel always
// takes the integer coordinates: through them a flip measures a deeply nested
// new length on the input, which bounds the cost of the exact predicates.
template <class Run>
std::string dispatch_kernel(const Common_options& o, Run&& run) {
  const bool coordinates = !o.common_subdivision.empty();
  return dispatch_traits(o, [&]<class Traits>() {
    if constexpr (Traits::has_exact_constructions) return run.template operator()<Traits, IT::Integer_coordinates<Traits>>();
    else
      return coordinates ? run.template operator()<Traits, IT::Integer_coordinates<Traits>>()
                         : run.template operator()<Traits, IT::No_correspondence>();
  });
}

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

// What every command reports of the triangulation before it works on it.
struct Input_statistics {
  std::size_t edges = 0;
  std::size_t non_delaunay_edges = 0;
  Angle_range angles;
};

template <class Tri>
Input_statistics input_statistics(const Tri& tr) {
  Input_statistics s;
  s.non_delaunay_edges = count_non_delaunay_filtered(tr);
  s.angles = corner_angles(tr);
  s.edges = tr.number_of_edges();
  return s;
}

// Whether faces still degenerate after --mollify are an error (`delaunay`,
// `refine`) or left to the command (`simplify` has never rejected them).
enum class After_mollify { require_nondegenerate, accept_degenerate };

// The triangulation as built from the input, before the command works on it.
struct Prepared_input {
  std::size_t degenerate_faces = 0;  // before mollification
  double mollify_epsilon = 0;        // the length --mollify added to every edge, in the file's unit
  Input_statistics before;
};

// Finishes building `tr` (constructed since `t_build` with
// Geometry_check::allow_degenerate_faces, so that the message below can name
// a degenerate face and suggest --mollify): degenerate faces are an error
// unless --mollify, which then mollifies (timed as `mollify`).
template <class Tri>
Prepared_input prepare_input(Tri& tr, const Common_options& o, const Input_scale& scale, Clock::time_point t_build,
                             Step_times& time, After_mollify after_mollify) {
  Prepared_input p;
  p.degenerate_faces = count_degenerate_faces(tr);
  time.add("build", t_build);
  if (p.degenerate_faces > 0 && !o.mollify)
    throw IT::Invalid_geometry("'" + o.input + "': " + std::to_string(p.degenerate_faces) +
                               " degenerate face(s), e.g. " + describe_first_degenerate_face(tr) +
                               ", violate the strict triangle inequality; rerun with --mollify");
  if (o.mollify) {
    const auto t0 = Clock::now();
    p.mollify_epsilon = scale.to_file(Tri::Traits_type::to_double(tr.mollify(o.mollify_delta)));
    time.add("mollify", t0);
    if (after_mollify == After_mollify::require_nondegenerate && count_degenerate_faces(tr) > 0)
      throw IT::Invalid_geometry("'" + o.input + "': " + describe_first_degenerate_face(tr) +
                                 " is still degenerate after mollification; rerun with a larger --mollify-delta");
  }
  p.before = input_statistics(tr);
  return p;
}

// What every command reports of its result (timed as `stats`).
struct Result_statistics {
  std::size_t non_delaunay_rounded = 0;  // the filtered predicate on the lengths rounded to double
  std::size_t non_delaunay_native = 0;   // the predicate of the triangulation's own traits
  std::size_t non_delaunay = 0;          // exact on the stored lengths
  Angle_range angles;
  std::size_t boundary_edges = 0;
  std::string validity;  // with --check: check_validity()'s message, empty if valid
};

// `after` names the work in the message of an invalid result ("flipping", ...).
template <class Tri>
Result_statistics result_statistics(const Tri& tr, bool check, const std::string& after, Step_times& time) {
  using Traits = typename Tri::Traits_type;
  const auto t0 = Clock::now();
  Result_statistics s;
  s.non_delaunay_rounded = count_non_delaunay_filtered(tr);
  s.non_delaunay_native = tr.number_of_non_Delaunay_edges();
  // Exact on the stored lengths: for exact lengths that is the exact kernel's own predicate.
  s.non_delaunay = Traits::has_exact_constructions ? s.non_delaunay_native : s.non_delaunay_rounded;
  s.angles = corner_angles(tr);
  for (const IT::Edge_index e : tr.edges())
    if (tr.is_boundary(e)) ++s.boundary_edges;
  if (check) s.validity = tr.check_validity();
  time.add("stats", t0);
  if (check && !s.validity.empty())
    throw IT::Intrinsic_error("internal error: the triangulation is invalid after " + after + ": " + s.validity);
  return s;
}

// ---------------------------------------------------------------------------
// The JSON keys every command writes

inline Json_object repairs_json(const IT::Read_report& r) {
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

// command, input, format, kernel, file_vertices, file_faces, input_vertices, input_faces, input_edges.
inline void add_input_keys(Json_object& j, std::string_view command, const Common_options& o,
                           std::string_view kernel, const Loaded_input& in, const Prepared_input& prepared) {
  j.str("command", command)
      .str("input", o.input)
      .str("format", in.report.format)
      .str("kernel", kernel)
      .num("file_vertices", in.report.file_vertices)
      .num("file_faces", in.report.file_faces)
      .num("input_vertices", in.mesh.number_of_vertices())
      .num("input_faces", in.mesh.number_of_faces())
      .num("input_edges", prepared.before.edges);
}

// vertices, edges, faces, boundary_edges, degenerate_faces, input_non_delaunay_edges.
template <class Tri>
void add_result_counts(Json_object& j, const Tri& tr, const Result_statistics& after,
                       const Prepared_input& prepared) {
  j.num("vertices", tr.number_of_vertices())
      .num("edges", tr.number_of_edges())
      .num("faces", tr.number_of_faces())
      .num("boundary_edges", after.boundary_edges)
      .num("degenerate_faces", prepared.degenerate_faces)
      .num("input_non_delaunay_edges", prepared.before.non_delaunay_edges);
}

// input_min_angle_deg, min_angle_deg, max_angle_deg.
inline void add_angle_keys(Json_object& j, const Result_statistics& after, const Prepared_input& prepared) {
  j.real("input_min_angle_deg", prepared.before.angles.min_deg)
      .real("min_angle_deg", after.angles.min_deg)
      .real("max_angle_deg", after.angles.max_deg);
}

// flips, non_delaunay_edges{,_native,_rounded}, input_min_angle_deg, min_angle_deg, max_angle_deg.
inline void add_delaunay_keys(Json_object& j, std::size_t flips, const Result_statistics& after,
                              const Prepared_input& prepared) {
  j.num("flips", flips)
      .num("non_delaunay_edges", after.non_delaunay)
      .num("non_delaunay_edges_native", after.non_delaunay_native)
      .num("non_delaunay_edges_rounded", after.non_delaunay_rounded);
  add_angle_keys(j, after, prepared);
}

// mollify_epsilon and mollify_delta (with --mollify), valid (with --check), out (with --out).
inline void add_option_keys(Json_object& j, const Common_options& o, const Prepared_input& prepared,
                            const Result_statistics& after) {
  if (o.mollify) j.real("mollify_epsilon", prepared.mollify_epsilon).real("mollify_delta", o.mollify_delta);
  if (o.check) j.boolean("valid", after.validity.empty());
  if (!o.out.empty()) j.str("out", o.out);
}

// The last keys, repairs and time_ms (with `total`); returns the JSON line.
inline std::string finish_json(Json_object& j, const Loaded_input& in, Step_times& time) {
  const IT::Read_report::Phase_times& load = in.report.time_ms;  // the steps of `load`
  time.json()
      .real("load_read", load.read, 3)
      .real("load_parse", load.parse, 3)
      .real("load_checks", load.checks, 3)
      .real("load_repair", load.repair, 3)
      .real("load_build", load.build, 3);
  time.add("total", in.t_start);
  j.object("repairs", repairs_json(in.report)).object("time_ms", time.json());
  return j.text();
}

} // namespace

#endif // INTRINSIC_CLI_CLI_COMMON_H
