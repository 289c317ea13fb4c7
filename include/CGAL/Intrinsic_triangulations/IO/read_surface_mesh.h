// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_SURFACE_MESH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_SURFACE_MESH_H

/// \file read_surface_mesh.h
/// Robust reading of OFF / OBJ / PLY / STL files into a triangle surface mesh.
///
/// The file is read as a polygon soup with `CGAL::IO::read_polygon_soup()`.
/// Before CGAL's reader runs, OFF and OBJ text is checked by a light-weight
/// scanner that mirrors CGAL's parsing rules, so that every malformed input is
/// reported by a typed exception naming the file, the line and the problem
/// (and so that CGAL's reader is never run on input it would handle by
/// undefined behaviour, e.g. a face declaring 10^12 vertices). Then:
///
/// 1. the soup is validated (indices in range, at least 3 vertices per face,
///    finite coordinates);
/// 2. if it is not directly a consistently oriented manifold polygon mesh
///    (`CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()`), it is
///    repaired with CGAL's polygon-soup repair steps (the steps of
///    `CGAL::Polygon_mesh_processing::repair_polygon_soup()`: merge duplicate
///    points, simplify and split polygons, remove degenerate and duplicate
///    polygons) and `CGAL::Polygon_mesh_processing::orient_polygon_soup()`
///    (consistent orientation, duplication of vertices at non-manifold edges
///    and vertices), or, with `Read_options::repair == false`, rejected;
/// 3. vertices used by no face are dropped;
/// 4. faces with more than 3 vertices are triangulated deterministically by ear
///    clipping in the plane of the polygon (exact 2D orientation predicates,
///    shortest admissible diagonal first, never duplicating an existing edge);
/// 5. the triangle mesh is built vertex by vertex and face by face in soup order
///    and validated (`CGAL::is_valid_polygon_mesh()`, triangles only, finite
///    coordinates, no zero-length edge).
///
/// The correspondence between output and file elements is reported in
/// `Read_report::vertex_to_file_vertex` and `Read_report::face_to_file_face`.

#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {

/// \ingroup PkgIntrinsicTriangulationsIO
/// Options of `read_surface_mesh()`.
struct Read_options {
  /// If `true` (default), a soup that is not directly a consistently oriented
  /// manifold polygon mesh is repaired (duplicate points merged, degenerate and
  /// duplicate faces removed, orientation made consistent, vertices duplicated
  /// at non-manifold edges and vertices). If `false`, such a file is rejected
  /// with `Invalid_connectivity` naming the first problem found.
  bool repair = true;
  /// If `false`, a repair that would have to split a non-manifold vertex
  /// (including the vertex splits needed to separate the faces around a
  /// non-manifold edge) throws `Invalid_connectivity` instead.
  bool allow_non_manifold_vertex_split = true;
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// What `read_surface_mesh()` read and what it had to change.
///
/// Vertex and face numbers of the output refer to the iteration order of
/// `vertices(mesh)` and `faces(mesh)`; for `CGAL::Surface_mesh` this is the
/// index order. File vertex and face numbers are 0-based, in file order
/// (for STL, whose facets carry no shared vertices, file vertex `i` is the
/// `i`-th distinct point in order of first appearance, as numbered by CGAL's
/// STL reader).
struct Read_report {
  std::string path;    ///< the file that was read
  std::string format;  ///< lower-case extension: "off", "obj", "ply" or "stl"

  std::size_t file_vertices = 0;      ///< number of vertices (points) in the file
  std::size_t file_faces = 0;         ///< number of faces (polygons) in the file
  std::size_t file_polygons = 0;      ///< file faces with more than 3 vertices

  /// `true` if the soup was not directly a valid oriented manifold polygon mesh
  /// and CGAL's repair (and, if needed, orientation) steps were run.
  bool repaired = false;
  std::size_t merged_duplicate_points = 0;      ///< points merged into an identical earlier point
  std::size_t simplified_polygons = 0;          ///< polygons from which consecutive repeated vertices were removed
  std::size_t split_pinched_polygons = 0;       ///< extra polygons created by splitting pinched polygons
  std::size_t removed_degenerate_polygons = 0;  ///< polygons removed because fewer than 3 distinct vertices were left
  std::size_t removed_duplicate_polygons = 0;   ///< polygons removed because another polygon has the same vertices
  std::size_t non_manifold_edges = 0;           ///< edges shared by more than two faces (found during orientation)
  std::size_t reoriented_polygons = 0;          ///< polygons whose orientation was reversed
  std::size_t non_manifold_vertices = 0;        ///< vertices whose incident faces form more than one fan
  std::size_t duplicated_vertices = 0;          ///< vertex copies created by the orientation step
  std::size_t removed_isolated_vertices = 0;    ///< file vertices used by no face (always dropped)

  std::size_t triangulated_polygons = 0;   ///< faces with more than 3 vertices that were triangulated
  /// Polygons for which, at some step of the ear clipping, no strictly convex
  /// empty ear existed (degenerate, non-planar or self-overlapping polygons);
  /// they still get a valid combinatorial triangulation.
  std::size_t degenerate_polygon_triangulations = 0;

  /// Output triangles whose three corners are exactly collinear (evaluated with
  /// the exact `collinear` predicate of the mesh kernel). Informational only:
  /// such triangles are legal input for an intrinsic triangulation (they violate
  /// the strict triangle inequality, see mollification).
  std::size_t degenerate_triangles = 0;

  /// `vertex_to_file_vertex[k]` is the file vertex of output vertex `k`. If the
  /// file needed no repair and has no isolated vertex, this is the identity.
  /// Merged duplicates map to the first file vertex at that position; vertex
  /// copies created for non-manifoldness map to the vertex they copy.
  std::vector<std::size_t> vertex_to_file_vertex;
  /// `face_to_file_face[k]` is the file face output triangle `k` comes from.
  /// It is non-decreasing: output triangles follow file face order, and the
  /// triangles of a triangulated polygon are consecutive.
  std::vector<std::size_t> face_to_file_face;

  /// Returns `true` if anything at all was changed with respect to the file
  /// (repair, isolated vertex removal or polygon triangulation).
  bool changed() const {
    return repaired || removed_isolated_vertices > 0 || triangulated_polygons > 0;
  }

  /// A one-line human-readable summary of the changes, e.g.
  /// `"merged 3 duplicate points, reoriented 12 polygons"`; `"none"` if nothing changed.
  std::string summary() const {
    std::ostringstream os;
    bool first = true;
    auto item = [&](std::size_t n, const char* what) {
      if (n == 0) return;
      os << (first ? "" : ", ") << what << ' ' << n;
      first = false;
    };
    item(merged_duplicate_points, "merged duplicate points:");
    item(simplified_polygons, "simplified polygons:");
    item(split_pinched_polygons, "split pinched polygons:");
    item(removed_degenerate_polygons, "removed degenerate polygons:");
    item(removed_duplicate_polygons, "removed duplicate polygons:");
    item(non_manifold_edges, "non-manifold edges:");
    item(reoriented_polygons, "reoriented polygons:");
    item(non_manifold_vertices, "non-manifold vertices:");
    item(duplicated_vertices, "duplicated vertices:");
    item(removed_isolated_vertices, "removed isolated vertices:");
    item(triangulated_polygons, "triangulated polygons:");
    item(degenerate_polygon_triangulations, "degenerate polygon triangulations:");
    if (first) os << "none";
    return os.str();
  }
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// The default output mesh type of the convenience function `load_surface_mesh()`.
using Input_mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

namespace internal {

using Soup_kernel = CGAL::Epick;
using Soup_point = Soup_kernel::Point_3;
using Soup_polygon = std::vector<std::size_t>;

struct Soup {
  std::vector<Soup_point> points;
  std::vector<Soup_polygon> polygons;
  std::vector<std::size_t> point_origin;    // file vertex of each point
  std::vector<std::size_t> polygon_origin;  // file face of each polygon
};

// ---------------------------------------------------------------------------
// Error helpers

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

template <class E>
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw E("read_surface_mesh: " + quoted(path) + ": " + what);
}

inline std::string excerpt(const char* b, const char* e, std::size_t max_chars = 40) {
  std::string s;
  for (const char* p = b; p < e && s.size() < max_chars; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '\r' || c == '\n') break;
    if (c >= 32 && c < 127) s += static_cast<char>(c);
    else s += '?';
  }
  if (e - b > static_cast<std::ptrdiff_t>(max_chars)) s += "...";
  return "'" + s + "'";
}

// The whitespace-delimited token starting at b.
inline std::string token_excerpt(const char* b, const char* e) {
  const char* t = b;
  while (t < e && !(*t == ' ' || *t == '\t' || *t == '\n' || *t == '\r' || *t == '\v' || *t == '\f')) ++t;
  return excerpt(b, t, 24);
}

inline std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// ---------------------------------------------------------------------------
// Character and number scanning mirroring the `std::istream >>` rules used by
// CGAL's readers.

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
inline bool is_blank(char c) {  // whitespace inside a line
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

enum class Number_status { ok, non_finite, failed };

// Parses a floating point number at `p` (no leading whitespace). On success
// advances `p`. Detects words that `>>` would reject but that denote
// non-finite values (nan, inf, infinity, 1e999).
inline Number_status parse_double(const char*& p, const char* e, double& v) {
  const char* q = p;
  const char* tok_end = q;
  while (tok_end < e && !is_space(*tok_end)) ++tok_end;
  {
    const char* w = q;
    if (w < tok_end && (*w == '+' || *w == '-')) ++w;
    std::string word;
    for (const char* c = w; c < tok_end && word.size() < 9; ++c)
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(*c)));
    if (word == "nan" || word == "inf" || word == "infinity" || word.rfind("nan(", 0) == 0)
      return Number_status::non_finite;
  }
  if (q < e && *q == '+') {
    ++q;
    if (q < e && (*q == '+' || *q == '-')) return Number_status::failed;
  }
  const auto res = std::from_chars(q, e, v, std::chars_format::general);
  if (res.ec == std::errc::invalid_argument) return Number_status::failed;
  if (res.ec == std::errc::result_out_of_range) {
    const std::string tok(q, res.ptr);
    const double d = std::strtod(tok.c_str(), nullptr);
    if (std::isinf(d)) return Number_status::non_finite;
    v = d;  // underflow to a subnormal or zero
  }
  if (!std::isfinite(v)) return Number_status::non_finite;
  p = res.ptr;
  return Number_status::ok;
}

// Parses an integer like `std::istream >> int` (after whitespace skipping).
inline bool parse_int(const char*& p, const char* e, long long& v) {
  const char* q = p;
  if (q < e && *q == '+') ++q;
  const auto res = std::from_chars(q, e, v);
  if (res.ec != std::errc()) return false;
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min()) return false;
  p = res.ptr;
  return true;
}

struct Line_numbers {
  const char* begin;
  std::size_t line_of(const char* p) const {
    return 1 + static_cast<std::size_t>(std::count(begin, p, '\n'));
  }
  std::string at(const char* p) const { return "line " + std::to_string(line_of(p)); }
};

inline bool only_whitespace(const char* p, const char* e) {
  for (; p < e; ++p)
    if (!is_space(*p)) return false;
  return true;
}

// Reads all numbers of a line [p, e) like CGAL's OFF scanner (`while(iss >> d)`),
// stopping at the first token that is not a number. `bad` receives the status
// and position of that token, if any.
inline void scan_line_numbers(const char* p, const char* e, std::vector<double>& out,
                              Number_status& stop, const char*& stop_at) {
  out.clear();
  stop = Number_status::ok;
  stop_at = nullptr;
  for (;;) {
    while (p < e && is_space(*p)) ++p;
    if (p >= e) return;
    double d = 0;
    const char* q = p;
    const Number_status s = parse_double(q, e, d);
    if (s != Number_status::ok) {
      stop = s;
      stop_at = p;
      return;
    }
    out.push_back(d);
    p = q;
  }
}

// ---------------------------------------------------------------------------
// OFF pre-validation

inline void skip_comment_OFF(const char*& p, const char* e) {
  for (;;) {
    while (p < e && is_space(*p)) ++p;
    if (p < e && *p == '#') {
      while (p < e && *p != '\n') ++p;
      continue;
    }
    return;
  }
}

inline std::uint32_t read_be32(const unsigned char* b) {
  return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) |
         std::uint32_t(b[3]);
}

inline void validate_off(const std::string& path, const std::string& data) {
  const char* const b = data.data();
  const char* const e = b + data.size();
  const Line_numbers lines{b};
  const char* p = b;

  // -- header keyword ([ST][C][N][4][n]OFF), preceded by '#' comment lines
  while (p < e && is_space(*p)) ++p;
  while (p < e && *p == '#') {
    while (p < e && *p != '\n') ++p;
    while (p < e && is_space(*p)) ++p;
  }
  if (p >= e) fail<Input_error>(path, "no OFF header (only comments or whitespace)");
  const char* kw_begin = p;
  std::string kw(1, *p++);
  while (kw.size() < 41 && p < e && std::isalnum(static_cast<unsigned char>(*p))) kw += *p++;
  if (kw.size() < 41 && p < e) ++p;  // CGAL's header reader consumes the character after the keyword
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (kw.size() < 2 || (digit(kw[0]) && kw[0] != '4') || digit(kw[1]))
    fail<Input_error>(path, "missing OFF header: the file starts with " + excerpt(kw_begin, e) +
                                " instead of a keyword such as 'OFF', 'COFF' or 'NOFF'");
  std::size_t j = 0;
  bool textures = false, colors = false, normals = false, homogeneous = false, ndim = false;
  if (j + 1 < kw.size() && kw[j] == 'S' && kw[j + 1] == 'T') { textures = true; j += 2; }
  if (j < kw.size() && kw[j] == 'C') { colors = true; ++j; }
  if (j < kw.size() && kw[j] == 'N') { normals = true; ++j; }
  if (j < kw.size() && kw[j] == '4') { homogeneous = true; ++j; }
  if (j < kw.size() && kw[j] == 'n') { ndim = true; ++j; }
  const std::string rest = kw.substr(j);
  if (rest == "SKEL")
    fail<Input_error>(path, "'" + kw + "' is a skeleton (SKEL) file, not a surface mesh");
  if (rest != "OFF")
    fail<Input_error>(path, "invalid OFF header keyword '" + kw + "'");

  // -- counts, or BINARY
  skip_comment_OFF(p, e);
  if (p >= e) fail<Input_error>(path, "truncated OFF header: missing vertex and face counts");
  bool binary = false;
  if (!digit(*p)) {
    const char* w = p;
    std::string word(1, *p++);
    while (word.size() < 41 && p < e && std::isalnum(static_cast<unsigned char>(*p))) word += *p++;
    if (word != "BINARY")
      fail<Input_error>(path, "invalid OFF header: expected vertex and face counts after '" + kw +
                                  "', found " + excerpt(w, e));
    binary = true;
    char c = '\n';
    if (p < e) c = *p++;
    if (c != '\n')
      while (p < e && *p++ != '\n') {}
  }

  const std::size_t H = homogeneous ? 1 : 0;
  long long nv = 0, nf = 0, dim = 3;

  if (binary) {
    const std::size_t n_ints = ndim ? 4 : 3;
    if (static_cast<std::size_t>(e - p) < 4 * n_ints)
      fail<Input_error>(path, "truncated binary OFF header");
    const unsigned char* u = reinterpret_cast<const unsigned char*>(p);
    if (ndim) { dim = static_cast<std::int32_t>(read_be32(u)); u += 4; }
    nv = static_cast<std::int32_t>(read_be32(u));
    nf = static_cast<std::int32_t>(read_be32(u + 4));
    p = reinterpret_cast<const char*>(u + 12);
  } else {
    const char* hp = p;
    auto next_int = [&](long long& v) {
      while (p < e && is_space(*p)) ++p;
      if (!parse_int(p, e, v))
        fail<Input_error>(path, "invalid or truncated OFF header at " + lines.at(hp) +
                                    ": expected vertex, face and edge counts");
    };
    long long ne = 0;
    if (ndim) next_int(dim);
    next_int(nv);
    next_int(nf);
    next_int(ne);
  }
  if (ndim && dim != 3)
    fail<Input_error>(path, "nOFF file of dimension " + std::to_string(dim) + " (only 3 is supported)");
  if (nv < 0 || nf < 0)
    fail<Input_error>(path, "negative vertex or face count in the OFF header");
  if (nv == 0) fail<Input_error>(path, "the OFF header declares no vertex");
  if (nf == 0) fail<Input_error>(path, "the OFF header declares no face (point cloud?)");

  if (binary) {
    // CGAL's polygon-soup OFF reader reads, per vertex, 3+H floats, the normal
    // (3+H floats) and texture (2+H floats) if declared, and per face a count
    // followed by the indices (no color data in binary mode).
    const std::size_t vertex_bytes = 4 * ((3 + H) + (normals ? 3 + H : 0) + (textures ? 2 + H : 0));
    const std::size_t remaining = static_cast<std::size_t>(e - p);
    if (static_cast<std::size_t>(nv) > remaining / vertex_bytes)
      fail<Input_error>(path, "truncated binary OFF file: " + std::to_string(nv) +
                                  " vertices declared, the file is too short for them");
    const unsigned char* u = reinterpret_cast<const unsigned char*>(p) + vertex_bytes * nv;
    const unsigned char* ue = reinterpret_cast<const unsigned char*>(e);
    for (long long f = 0; f < nf; ++f) {
      if (ue - u < 4)
        fail<Input_error>(path, "truncated binary OFF file: it ends after " + std::to_string(f) +
                                    " of " + std::to_string(nf) + " faces");
      const std::int32_t k = static_cast<std::int32_t>(read_be32(u));
      u += 4;
      if (k < 3)
        fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " has " + std::to_string(k) +
                                             " vertices; at least 3 are required");
      if ((ue - u) / 4 < k)
        fail<Input_error>(path, "truncated binary OFF file: face " + std::to_string(f) +
                                    " is incomplete");
      for (std::int32_t i = 0; i < k; ++i, u += 4) {
        const std::int32_t id = static_cast<std::int32_t>(read_be32(u));
        if (id < 0 || id >= nv)
          fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " references vertex " +
                                               std::to_string(id) + ", but the file has " +
                                               std::to_string(nv) + " vertices (valid indices 0.." +
                                               std::to_string(nv - 1) + ")");
      }
    }
    return;
  }

  // -- ASCII vertices
  const std::size_t n_coords = 3 + H;
  const std::size_t required = n_coords + (normals ? 3 + H : 0) + (textures ? 2 + H : 0);
  std::vector<double> entries;
  entries.reserve(16);
  bool vcolor_seen = false;
  Number_status stop;
  const char* stop_at;
  for (long long i = 0; i < nv; ++i) {
    skip_comment_OFF(p, e);
    if (p >= e)
      fail<Input_error>(path, "truncated OFF file: it ends after " + std::to_string(i) + " of " +
                                  std::to_string(nv) + " vertices");
    const char* ls = p;
    const char* le = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(e - p)));
    if (!le) le = e;
    const char* ce = static_cast<const char*>(std::memchr(ls, '#', static_cast<std::size_t>(le - ls)));
    if (!ce) ce = le;
    scan_line_numbers(ls, ce, entries, stop, stop_at);
    const auto where = [&] { return "vertex " + std::to_string(i) + " (" + lines.at(ls) + ")"; };
    if (entries.size() < n_coords) {
      if (stop == Number_status::non_finite)
        fail<Invalid_geometry>(path, where() + " has a non-finite coordinate " + token_excerpt(stop_at, ce));
      if (stop == Number_status::ok && only_whitespace(le, e))
        fail<Input_error>(path, "truncated OFF file: " + where() + " is incomplete");
      fail<Input_error>(path, where() + ": expected " + std::to_string(n_coords) +
                                  " numeric coordinates, found " + excerpt(ls, ce));
    }
    if (homogeneous && entries[3] == 0.0)
      fail<Invalid_geometry>(path, where() + " has homogeneous weight w = 0");
    if (entries.size() < required)
      fail<Input_error>(path, where() + ": the '" + kw + "' header requires " + std::to_string(required) +
                                  " numbers per vertex, found " + excerpt(ls, ce));
    if (colors) {
      const std::size_t color_entries = entries.size() - required;
      if (color_entries == 0 && vcolor_seen)
        fail<Input_error>(path, where() + " has no color although earlier vertices have one "
                                        "(unsupported by CGAL's OFF reader)");
      if (color_entries > 0) {
        vcolor_seen = true;
        if (color_entries == 2)
          fail<Input_error>(path, where() + " has an invalid color (2 components)");
        if (color_entries == 1 && !(entries[required] >= 0.0 && entries[required] < 2147483647.0))
          fail<Input_error>(path, where() + " has an invalid color map index");
      }
    }
    p = le;
  }

  // -- ASCII faces
  bool fcolor_seen = false;
  for (long long f = 0; f < nf; ++f) {
    skip_comment_OFF(p, e);
    if (p >= e)
      fail<Input_error>(path, "truncated OFF file: it ends after " + std::to_string(f) + " of " +
                                  std::to_string(nf) + " faces");
    const char* ls = p;
    const char* le = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(e - p)));
    if (!le) le = e;
    const char* ce = static_cast<const char*>(std::memchr(ls, '#', static_cast<std::size_t>(le - ls)));
    if (!ce) ce = le;
    scan_line_numbers(ls, ce, entries, stop, stop_at);
    const auto where = [&] { return "face " + std::to_string(f) + " (" + lines.at(ls) + ")"; };
    if (entries.empty())
      fail<Input_error>(path, where() + ": expected a vertex count, found " + excerpt(ls, ce));
    const double kd = entries[0];
    if (!(kd >= 0.0 && kd == std::floor(kd) && kd < 1e15))
      fail<Input_error>(path, where() + ": invalid vertex count " + excerpt(ls, ce, 16));
    const std::size_t k = static_cast<std::size_t>(kd);
    if (k < 3)
      fail<Invalid_connectivity>(path, where() + " has " + std::to_string(k) +
                                           " vertices; at least 3 are required");
    if (entries.size() < k + 1) {
      if (stop == Number_status::ok && only_whitespace(le, e))
        fail<Input_error>(path, "truncated OFF file: " + where() + " is incomplete (it declares " +
                                    std::to_string(k) + " vertices and lists " +
                                    std::to_string(entries.size() - 1) + ")");
      fail<Input_error>(path, where() + " declares " + std::to_string(k) + " vertices but lists " +
                                  std::to_string(entries.size() - 1) + " valid indices: " +
                                  excerpt(ls, ce));
    }
    for (std::size_t t = 1; t <= k; ++t) {
      const double id = entries[t];
      if (id != std::floor(id))
        fail<Input_error>(path, where() + ": vertex index " + std::to_string(id) + " is not an integer");
      if (id < 0.0 || id >= static_cast<double>(nv)) {
        std::ostringstream os;
        os.precision(17);
        os << id;
        fail<Invalid_connectivity>(path, where() + " references vertex " + os.str() +
                                             ", but the file has " + std::to_string(nv) +
                                             " vertices (valid indices 0.." + std::to_string(nv - 1) + ")");
      }
    }
    if (colors) {
      const std::size_t color_entries = entries.size() - (k + 1);
      if (color_entries == 0 && fcolor_seen)
        fail<Input_error>(path, where() + " has no color although earlier faces have one "
                                        "(unsupported by CGAL's OFF reader)");
      if (color_entries > 0) {
        fcolor_seen = true;
        if (color_entries == 2)
          fail<Input_error>(path, where() + " has an invalid color (2 components)");
        if (color_entries == 1 && !(entries[k + 1] >= 0.0 && entries[k + 1] < 2147483647.0))
          fail<Input_error>(path, where() + " has an invalid color map index");
      }
    }
    p = le;
  }
}

// ---------------------------------------------------------------------------
// OBJ pre-validation (mirrors CGAL's OBJ reader, with stricter index checks)

inline bool obj_ignored_keyword(const std::string& s) {
  static const char* const words[] = {
      "vt", "vn", "vp", "bevel", "lod", "ctech", "c_interp", "usemap", "usemtl", "stech", "d_interp",
      "mtllib", "shadow_obj", "trace_obj", "o", "g", "s", "p", "cstype", "deg", "step", "bmat", "con",
      "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1",
      "curv2d_1", "surf_2", "q0_2", "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res"};
  for (const char* w : words)
    if (s == w) return true;
  return false;
}

inline void validate_obj(const std::string& path, const std::string& data) {
  const char* const b = data.data();
  const char* const e = b + data.size();
  const Line_numbers lines{b};
  std::size_t n_vertices = 0, n_faces = 0;
  // (index, line start) of the largest absolute index, checked at the end
  long long max_index = -1;
  const char* max_index_line = nullptr;
  std::size_t max_index_face = 0;

  for (const char* ls = b; ls < e;) {
    const char* le = static_cast<const char*>(std::memchr(ls, '\n', static_cast<std::size_t>(e - ls)));
    if (!le) le = e;
    const char* p = ls;
    while (p < le && is_space(*p)) ++p;
    if (p < le) {
      const char* ts = p;
      while (p < le && !is_space(*p)) ++p;
      const std::string s(ts, p);
      if (s == "v") {
        for (int c = 0; c < 3; ++c) {
          while (p < le && is_space(*p)) ++p;
          double d = 0;
          const char* q = p;
          const Number_status st = (p < le) ? parse_double(q, le, d) : Number_status::failed;
          if (st == Number_status::non_finite)
            fail<Invalid_geometry>(path, "vertex " + std::to_string(n_vertices) + " (" + lines.at(ls) +
                                             ") has a non-finite coordinate " + token_excerpt(p, le));
          if (st == Number_status::failed) {
            if (only_whitespace(le, e))
              fail<Input_error>(path, "truncated OBJ file: vertex " + std::to_string(n_vertices) + " (" +
                                          lines.at(ls) + ") is incomplete");
            fail<Input_error>(path, "malformed vertex " + std::to_string(n_vertices) + " (" +
                                        lines.at(ls) + "): " + excerpt(ls, le));
          }
          p = q;
        }
        ++n_vertices;
      } else if (s == "f") {
        std::size_t k = 0;
        for (;;) {
          while (p < le && is_space(*p)) ++p;
          long long i = 0;
          if (p >= le || !parse_int(p, le, i)) break;
          const auto where = [&] { return "face " + std::to_string(n_faces) + " (" + lines.at(ls) + ")"; };
          if (i == 0)
            fail<Invalid_connectivity>(path, where() + " uses vertex index 0; OBJ indices start at 1");
          if (i < 0 && static_cast<long long>(n_vertices) + i < 0)
            fail<Invalid_connectivity>(path, where() + " uses relative vertex index " + std::to_string(i) +
                                                 ", but only " + std::to_string(n_vertices) +
                                                 " vertices precede it");
          if (i > 0 && i - 1 > max_index) {
            max_index = i - 1;
            max_index_line = ls;
            max_index_face = n_faces;
          }
          ++k;
          // CGAL's reader skips the rest of the "v/vt/vn" token: iss.ignore(256, ' ')
          for (int cnt = 0; p < le && cnt < 256; ++cnt)
            if (*p++ == ' ') break;
        }
        if (k < 3)
          fail<Invalid_connectivity>(path, "face " + std::to_string(n_faces) + " (" + lines.at(ls) +
                                               ") has " + std::to_string(k) +
                                               " vertices; at least 3 are required");
        ++n_faces;
      } else if (s[0] == '#' || obj_ignored_keyword(s)) {
        // comment, or a valid statement that is not needed
      } else {
        fail<Input_error>(path, "unrecognized OBJ statement " + excerpt(ts, le, 24) + " at " +
                                    lines.at(ls));
      }
    }
    ls = (le < e) ? le + 1 : e;
  }
  if (n_vertices == 0) fail<Input_error>(path, "the OBJ file contains no vertex");
  if (n_faces == 0) fail<Input_error>(path, "the OBJ file contains no face (point cloud?)");
  if (max_index >= static_cast<long long>(n_vertices))
    fail<Invalid_connectivity>(path, "face " + std::to_string(max_index_face) + " (" +
                                         lines.at(max_index_line) + ") references vertex " +
                                         std::to_string(max_index + 1) + " (1-based), but the file has " +
                                         std::to_string(n_vertices) + " vertices");
}

// ---------------------------------------------------------------------------
// STL pre-validation: binary STL coordinates are checked for finiteness here,
// because CGAL's reader merges points through a std::map whose ordering is
// meaningless for NaN.

inline void validate_stl(const std::string& path, const std::string& data) {
  if (data.size() < 84) return;
  std::uint32_t n = 0;
  const unsigned char* u = reinterpret_cast<const unsigned char*>(data.data());
  n = std::uint32_t(u[80]) | (std::uint32_t(u[81]) << 8) | (std::uint32_t(u[82]) << 16) |
      (std::uint32_t(u[83]) << 24);
  if (data.size() != 84 + 50 * static_cast<std::uint64_t>(n)) return;  // not (exactly) binary
  static_assert(sizeof(float) == 4, "32-bit floats expected");
  for (std::uint32_t t = 0; t < n; ++t) {
    const unsigned char* f = u + 84 + 50 * static_cast<std::size_t>(t) + 12;
    for (int c = 0; c < 9; ++c) {
      float x;
      std::memcpy(&x, f + 4 * c, 4);
      if (!std::isfinite(x))
        fail<Invalid_geometry>(path, "facet " + std::to_string(t) + " of the binary STL file has a "
                                     "non-finite coordinate");
    }
  }
}

// Looks for a whole-word nan/inf token in text data, used to explain a failure
// of CGAL's PLY or STL reader.
inline bool has_non_finite_token(const std::string& data, std::size_t from) {
  const char* b = data.data() + std::min(from, data.size());
  const char* e = data.data() + data.size();
  for (const char* p = b; p < e;) {
    while (p < e && is_space(*p)) ++p;
    const char* ts = p;
    while (p < e && !is_space(*p)) ++p;
    if (p == ts) continue;
    double d;
    const char* q = ts;
    if ((*ts == 'n' || *ts == 'N' || *ts == 'i' || *ts == 'I' || *ts == '-' || *ts == '+' ||
         (*ts >= '0' && *ts <= '9')) &&
        parse_double(q, p, d) == Number_status::non_finite)
      return true;
  }
  return false;
}

// ---------------------------------------------------------------------------
// Soup validation

inline void validate_soup(const std::string& path, const Soup& soup) {
  if (soup.points.empty()) fail<Input_error>(path, "the file contains no vertex");
  if (soup.polygons.empty()) fail<Input_error>(path, "the file contains no face (point cloud?)");
  const std::size_t n = soup.points.size();
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Soup_polygon& poly = soup.polygons[f];
    if (poly.size() < 3)
      fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " has " + std::to_string(poly.size()) +
                                           " vertices; at least 3 are required");
    for (std::size_t id : poly)
      if (id >= n)
        fail<Invalid_connectivity>(path, "face " + std::to_string(f) + " references vertex " +
                                             std::to_string(id) + ", but the file has " +
                                             std::to_string(n) + " vertices (valid indices 0.." +
                                             std::to_string(n - 1) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Soup_point& q = soup.points[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
      fail<Invalid_geometry>(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
}

// ---------------------------------------------------------------------------
// Connectivity diagnosis, used when repair is disabled

struct Pair_hash {
  std::size_t operator()(const std::pair<std::size_t, std::size_t>& e) const {
    return std::hash<std::size_t>()(e.first * 0x9E3779B97F4A7C15ull ^ (e.second + 0x632BE59BD9B4E019ull));
  }
};

struct Recording_orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  struct State {
    std::set<std::pair<std::size_t, std::size_t>> non_manifold_edges;
    std::vector<std::pair<std::size_t, std::size_t>> non_manifold_vertices;  // (vertex, number of fans)
    std::vector<std::size_t> reversed;
    std::vector<std::pair<std::size_t, std::size_t>> duplicated;  // (old, new)
  };
  State* state;
  explicit Recording_orientation_visitor(State* s = nullptr) : state(s) {}
  void non_manifold_edge(std::size_t i, std::size_t j, std::size_t) {
    state->non_manifold_edges.insert(i < j ? std::make_pair(i, j) : std::make_pair(j, i));
  }
  void non_manifold_vertex(std::size_t v, std::size_t nb_fans) {
    state->non_manifold_vertices.emplace_back(v, nb_fans);
  }
  void duplicated_vertex(std::size_t v_old, std::size_t v_new) { state->duplicated.emplace_back(v_old, v_new); }
  void polygon_orientation_reversed(std::size_t p) { state->reversed.push_back(p); }
};

[[noreturn]] inline void diagnose_connectivity(const std::string& path, const Soup& soup) {
  const std::string hint = " (repair is disabled)";
  // 1. repeated vertex inside a face
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    std::vector<std::size_t> s = soup.polygons[f];
    std::sort(s.begin(), s.end());
    const auto it = std::adjacent_find(s.begin(), s.end());
    if (it != s.end())
      fail<Invalid_connectivity>(path, "degenerate face " + std::to_string(soup.polygon_origin[f]) +
                                           ": vertex " + std::to_string(soup.point_origin[*it]) +
                                           " appears twice in it" + hint);
  }
  // 2. duplicate faces
  {
    std::map<std::vector<std::size_t>, std::size_t> seen;
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
      std::vector<std::size_t> s = soup.polygons[f];
      std::sort(s.begin(), s.end());
      const auto ins = seen.emplace(std::move(s), f);
      if (!ins.second)
        fail<Invalid_connectivity>(path, "duplicate faces " + std::to_string(soup.polygon_origin[ins.first->second]) +
                                             " and " + std::to_string(soup.polygon_origin[f]) +
                                             " have the same vertices" + hint);
    }
  }
  // 3. non-manifold edges and inconsistent orientation
  {
    struct Use { std::size_t count = 0; std::size_t face[2] = {0, 0}; bool forward[2] = {false, false}; };
    std::unordered_map<std::pair<std::size_t, std::size_t>, Use, Pair_hash> edges;
    edges.reserve(soup.polygons.size() * 2);
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
      const Soup_polygon& poly = soup.polygons[f];
      for (std::size_t t = 0; t < poly.size(); ++t) {
        const std::size_t a = poly[t], c = poly[(t + 1) % poly.size()];
        Use& u = edges[a < c ? std::make_pair(a, c) : std::make_pair(c, a)];
        if (u.count < 2) { u.face[u.count] = f; u.forward[u.count] = a < c; }
        ++u.count;
      }
    }
    const std::pair<const std::pair<std::size_t, std::size_t>, Use>* bad_orientation = nullptr;
    std::pair<std::size_t, std::size_t> worst_edge{0, 0};
    std::size_t worst = 0;
    for (const auto& kv : edges) {
      if (kv.second.count > 2) {
        if (kv.second.count > worst || (kv.second.count == worst && kv.first < worst_edge)) {
          worst = kv.second.count;
          worst_edge = kv.first;
        }
      } else if (kv.second.count == 2 && kv.second.forward[0] == kv.second.forward[1]) {
        if (!bad_orientation || kv.first < bad_orientation->first) bad_orientation = &kv;
      }
    }
    if (worst > 2)
      fail<Invalid_connectivity>(path, "non-manifold edge between vertices " +
                                           std::to_string(soup.point_origin[worst_edge.first]) + " and " +
                                           std::to_string(soup.point_origin[worst_edge.second]) +
                                           ": it is shared by " + std::to_string(worst) + " faces" + hint);
    if (bad_orientation) {
      const auto& u = bad_orientation->second;
      std::size_t a = bad_orientation->first.first, c = bad_orientation->first.second;
      if (!u.forward[0]) std::swap(a, c);
      fail<Invalid_connectivity>(path, "inconsistent orientation: faces " +
                                           std::to_string(soup.polygon_origin[u.face[0]]) + " and " +
                                           std::to_string(soup.polygon_origin[u.face[1]]) +
                                           " both traverse the edge from vertex " +
                                           std::to_string(soup.point_origin[a]) + " to vertex " +
                                           std::to_string(soup.point_origin[c]) + hint);
    }
  }
  // 4. non-manifold vertices (found by CGAL's orienter on a copy)
  {
    std::vector<Soup_point> pts = soup.points;
    std::vector<Soup_polygon> polys = soup.polygons;
    Recording_orientation_visitor::State st;
    CGAL::Polygon_mesh_processing::orient_polygon_soup(
        pts, polys, CGAL::parameters::visitor(Recording_orientation_visitor(&st)));
    if (!st.non_manifold_vertices.empty()) {
      const auto& nm = st.non_manifold_vertices.front();
      fail<Invalid_connectivity>(path, "non-manifold vertex " + std::to_string(soup.point_origin[nm.first]) +
                                           ": its incident faces form " + std::to_string(nm.second) +
                                           " separate fans" + hint);
    }
  }
  fail<Invalid_connectivity>(path, "the faces do not form a valid oriented manifold polygon mesh" + hint);
}

// ---------------------------------------------------------------------------
// Repair, with tracking of the file origin of every point and polygon

inline void repair_soup(const std::string& path, Soup& soup, const Read_options& opts, Read_report& rep) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Soup_kernel traits;
  rep.repaired = true;

  // 1. merge duplicate points (CGAL keeps the first occurrence, in order)
  {
    const std::vector<Soup_point> before = soup.points;
    const std::vector<std::size_t> origin_before = soup.point_origin;
    rep.merged_duplicate_points = PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.polygons);
    if (rep.merged_duplicate_points > 0) {
      std::map<Soup_point, std::size_t, Soup_kernel::Less_xyz_3> index_of(traits.less_xyz_3_object());
      for (std::size_t k = 0; k < soup.points.size(); ++k) index_of.emplace(soup.points[k], k);
      std::vector<std::size_t> origin(soup.points.size(), std::size_t(-1));
      for (std::size_t i = 0; i < before.size(); ++i) {
        std::size_t& o = origin[index_of.at(before[i])];
        if (o == std::size_t(-1)) o = origin_before[i];
      }
      soup.point_origin = std::move(origin);
    }
  }
  // 2. remove consecutive repeated vertices inside polygons
  rep.simplified_polygons = PMP::internal::simplify_polygons_in_polygon_soup(soup.points, soup.polygons, traits);
  // 3. split pinched polygons (a vertex met twice); the pieces stay in place
  {
    std::vector<Soup_polygon> polys;
    std::vector<std::size_t> origin;
    polys.reserve(soup.polygons.size());
    origin.reserve(soup.polygons.size());
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
      Soup_polygon& poly = soup.polygons[f];
      bool pinched = false;
      if (poly.size() > 3) {
        std::vector<std::size_t> s = poly;
        std::sort(s.begin(), s.end());
        pinched = std::adjacent_find(s.begin(), s.end()) != s.end();
      }
      if (!pinched) {
        polys.push_back(std::move(poly));
        origin.push_back(soup.polygon_origin[f]);
        continue;
      }
      std::vector<Soup_polygon> pieces(1, poly);
      rep.split_pinched_polygons +=
          PMP::internal::split_pinched_polygons_in_polygon_soup(soup.points, pieces, traits);
      for (Soup_polygon& piece : pieces) {
        polys.push_back(std::move(piece));
        origin.push_back(soup.polygon_origin[f]);
      }
    }
    soup.polygons = std::move(polys);
    soup.polygon_origin = std::move(origin);
  }
  // 4. remove polygons with fewer than 3 vertices (order preserving)
  {
    std::vector<std::size_t> origin;
    origin.reserve(soup.polygons.size());
    for (std::size_t f = 0; f < soup.polygons.size(); ++f)
      if (soup.polygons[f].size() > 2) origin.push_back(soup.polygon_origin[f]);
    rep.removed_degenerate_polygons = PMP::internal::remove_invalid_polygons_in_polygon_soup(soup.points, soup.polygons);
    soup.polygon_origin = std::move(origin);
  }
  // 5. remove duplicate polygons (same vertex set, either orientation), keeping the first
  {
    std::vector<std::vector<std::size_t>> groups;
    PMP::internal::collect_duplicate_polygons(soup.points, soup.polygons, std::back_inserter(groups), traits,
                                              false);
    if (!groups.empty()) {
      std::vector<char> remove(soup.polygons.size(), 0);
      for (const auto& g : groups) {
        const std::size_t keep = *std::min_element(g.begin(), g.end());
        for (std::size_t f : g)
          if (f != keep) remove[f] = 1;
      }
      std::vector<Soup_polygon> polys;
      std::vector<std::size_t> origin;
      for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
        if (remove[f]) { ++rep.removed_duplicate_polygons; continue; }
        polys.push_back(std::move(soup.polygons[f]));
        origin.push_back(soup.polygon_origin[f]);
      }
      soup.polygons = std::move(polys);
      soup.polygon_origin = std::move(origin);
    }
  }
  if (soup.polygons.empty())
    fail<Invalid_connectivity>(path, "no valid face is left after removing degenerate and duplicate faces");

  // 6. orientation and non-manifold simplices
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons)) {
    Recording_orientation_visitor::State st;
    PMP::orient_polygon_soup(soup.points, soup.polygons,
                             CGAL::parameters::visitor(Recording_orientation_visitor(&st)));
    rep.non_manifold_edges = st.non_manifold_edges.size();
    rep.reoriented_polygons = st.reversed.size();
    rep.non_manifold_vertices = st.non_manifold_vertices.size();
    rep.duplicated_vertices = st.duplicated.size();
    for (const auto& d : st.duplicated) {
      if (d.second != soup.point_origin.size())
        fail<Invalid_connectivity>(path, "internal error: unexpected vertex duplication order");
      soup.point_origin.push_back(soup.point_origin[d.first]);
    }
    if (!opts.allow_non_manifold_vertex_split && !st.duplicated.empty()) {
      const auto& nm = st.non_manifold_vertices.front();
      std::string why;
      if (!st.non_manifold_edges.empty()) {
        const auto& ne = *st.non_manifold_edges.begin();
        why = " (separating the faces around the non-manifold edge between vertices " +
              std::to_string(soup.point_origin[ne.first]) + " and " + std::to_string(soup.point_origin[ne.second]) +
              ")";
      }
      fail<Invalid_connectivity>(path, "non-manifold vertex " + std::to_string(soup.point_origin[nm.first]) +
                                           " would have to be split" + why +
                                           ", but allow_non_manifold_vertex_split is false");
    }
    if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons))
      fail<Invalid_connectivity>(path, "the faces could not be repaired into an oriented manifold polygon mesh");
  }
}

// Drops points used by no polygon, keeping the order of the others.
inline std::size_t remove_isolated_points(Soup& soup) {
  std::vector<std::size_t> new_index(soup.points.size(), std::size_t(-1));
  for (const Soup_polygon& poly : soup.polygons)
    for (std::size_t id : poly) new_index[id] = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < new_index.size(); ++i)
    if (new_index[i] == 0) new_index[i] = n++;
  const std::size_t removed = soup.points.size() - n;
  if (removed == 0) return 0;
  std::vector<Soup_point> pts;
  std::vector<std::size_t> origin;
  pts.reserve(n);
  origin.reserve(n);
  for (std::size_t i = 0; i < new_index.size(); ++i)
    if (new_index[i] != std::size_t(-1)) {
      pts.push_back(soup.points[i]);
      origin.push_back(soup.point_origin[i]);
    }
  for (Soup_polygon& poly : soup.polygons)
    for (std::size_t& id : poly) id = new_index[id];
  soup.points = std::move(pts);
  soup.point_origin = std::move(origin);
  return removed;
}

// ---------------------------------------------------------------------------
// Deterministic polygon triangulation by ear clipping

class Polygon_triangulator {
public:
  using Edge = std::pair<std::size_t, std::size_t>;

  Polygon_triangulator(const std::vector<Soup_point>& points,
                       std::unordered_set<Edge, Pair_hash>& edges)
      : pts_(points), edges_(edges) {}

  // Appends the triangles of `poly` (orientation preserved) to `out`.
  // Returns false if no triangulation without a duplicated edge exists for
  // the ear-clipping strategy; sets `degenerate` if a fallback ear was used.
  bool operator()(const Soup_polygon& poly, std::vector<Soup_polygon>& out, bool& degenerate) {
    const std::size_t n = poly.size();
    degenerate = false;
    poly_ = &poly;
    // projection plane from the Newell normal (relative to the first vertex)
    double nrm[3] = {0, 0, 0};
    const Soup_point& o = pts_[poly[0]];
    for (std::size_t i = 0; i < n; ++i) {
      const Soup_point& a = pts_[poly[i]];
      const Soup_point& c = pts_[poly[(i + 1) % n]];
      const double ax = a.x() - o.x(), ay = a.y() - o.y(), az = a.z() - o.z();
      const double cx = c.x() - o.x(), cy = c.y() - o.y(), cz = c.z() - o.z();
      nrm[0] += (ay - cy) * (az + cz);
      nrm[1] += (az - cz) * (ax + cx);
      nrm[2] += (ax - cx) * (ay + cy);
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(nrm[a]) > std::abs(nrm[axis])) axis = a;
    sign_ = (nrm[axis] > 0) ? CGAL::LEFT_TURN : (nrm[axis] < 0 ? CGAL::RIGHT_TURN : CGAL::COLLINEAR);
    p2_.clear();
    p2_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Soup_point& a = pts_[poly[i]];
      // cyclic choice of the two kept coordinates, so that the projected
      // orientation has the sign of the dropped normal component
      if (axis == 0) p2_.emplace_back(a.y(), a.z());
      else if (axis == 1) p2_.emplace_back(a.z(), a.x());
      else p2_.emplace_back(a.x(), a.y());
    }
    prev_.resize(n);
    next_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
    alive_.assign(n, 1);
    cls_.assign(n, 0);
    len_.assign(n, 0.0);
    std::size_t remaining = n;
    std::size_t start = 0;  // some alive corner
    for (std::size_t i = 0; i < n; ++i) classify(i);
    while (remaining > 3) {
      // best candidate: lowest class, then shortest diagonal, then lowest position
      std::size_t best = n;
      for (std::size_t i = start, cnt = 0; cnt < remaining; i = next_[i], ++cnt)
        if (cls_[i] < 4 && (best == n || cls_[i] < cls_[best] ||
                            (cls_[i] == cls_[best] && (len_[i] < len_[best] ||
                                                       (len_[i] == len_[best] && i < best)))))
          best = i;
      if (best == n) return false;
      if (cls_[best] != 0) {
        // cached classes may be stale: recompute everything before using a fallback
        bool changed = false;
        for (std::size_t i = start, cnt = 0; cnt < remaining; i = next_[i], ++cnt) {
          const int old = cls_[i];
          classify(i);
          changed = changed || (cls_[i] != old);
        }
        if (changed) continue;
        degenerate = true;
      } else {
        const int old = cls_[best];
        classify(best);  // re-validate
        if (cls_[best] != old) continue;
      }
      const std::size_t a = prev_[best], c = next_[best];
      out.push_back(Soup_polygon{poly[a], poly[best], poly[c]});
      edges_.insert(key(poly[a], poly[c]));
      alive_[best] = 0;
      next_[a] = c;
      prev_[c] = a;
      --remaining;
      start = a;
      classify(a);
      classify(c);
    }
    const std::size_t a = start, b = next_[a], c = next_[b];
    // emit the last triangle starting from its lowest original position for determinism
    std::array<std::size_t, 3> tri{a, b, c};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.push_back(Soup_polygon{poly[tri[0]], poly[tri[1]], poly[tri[2]]});
    return true;
  }

  static Edge key(std::size_t a, std::size_t b) { return a < b ? Edge(a, b) : Edge(b, a); }

private:
  // Class of corner i: 0 strictly convex ear with no other vertex in the
  // closed triangle, 1 strictly convex non-empty, 2 collinear, 3 reflex,
  // 4 not allowed (the diagonal already exists as an edge).
  void classify(std::size_t i) {
    const Soup_polygon& poly = *poly_;
    const std::size_t a = prev_[i], c = next_[i];
    if (edges_.count(key(poly[a], poly[c]))) { cls_[i] = 4; return; }
    const Soup_point& pa = pts_[poly[a]];
    const Soup_point& pc = pts_[poly[c]];
    len_[i] = CGAL::to_double(CGAL::squared_distance(pa, pc));
    const auto orient = CGAL::orientation(p2_[a], p2_[i], p2_[c]);
    if (sign_ == CGAL::COLLINEAR || orient == CGAL::COLLINEAR) { cls_[i] = 2; return; }
    if (orient != sign_) { cls_[i] = 3; return; }
    for (std::size_t w = next_[c]; w != a; w = next_[w]) {
      const auto o1 = CGAL::orientation(p2_[a], p2_[i], p2_[w]);
      const auto o2 = CGAL::orientation(p2_[i], p2_[c], p2_[w]);
      const auto o3 = CGAL::orientation(p2_[c], p2_[a], p2_[w]);
      const auto opp = (sign_ == CGAL::LEFT_TURN) ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN;
      if (o1 != opp && o2 != opp && o3 != opp) { cls_[i] = 1; return; }
    }
    cls_[i] = 0;
  }

  const std::vector<Soup_point>& pts_;
  std::unordered_set<Edge, Pair_hash>& edges_;
  const Soup_polygon* poly_ = nullptr;
  CGAL::Orientation sign_ = CGAL::COLLINEAR;
  std::vector<Soup_kernel::Point_2> p2_;
  std::vector<std::size_t> prev_, next_;
  std::vector<char> alive_;
  std::vector<int> cls_;
  std::vector<double> len_;
};

inline void triangulate_soup(const std::string& path, Soup& soup, Read_report& rep) {
  bool any = false;
  for (const Soup_polygon& poly : soup.polygons)
    if (poly.size() > 3) { any = true; break; }
  if (!any) return;
  std::unordered_set<Polygon_triangulator::Edge, Pair_hash> edges;
  edges.reserve(soup.polygons.size() * 3);
  for (const Soup_polygon& poly : soup.polygons)
    for (std::size_t t = 0; t < poly.size(); ++t)
      edges.insert(Polygon_triangulator::key(poly[t], poly[(t + 1) % poly.size()]));
  Polygon_triangulator triangulate(soup.points, edges);
  std::vector<Soup_polygon> tris;
  std::vector<std::size_t> origin;
  tris.reserve(soup.polygons.size() * 2);
  origin.reserve(soup.polygons.size() * 2);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    Soup_polygon& poly = soup.polygons[f];
    if (poly.size() == 3) {
      tris.push_back(std::move(poly));
      origin.push_back(soup.polygon_origin[f]);
      continue;
    }
    const std::size_t before = tris.size();
    bool degenerate = false;
    if (!triangulate(poly, tris, degenerate))
      fail<Invalid_connectivity>(path, "face " + std::to_string(soup.polygon_origin[f]) + " (" +
                                           std::to_string(poly.size()) +
                                           " vertices) cannot be triangulated without duplicating an "
                                           "existing edge");
    ++rep.triangulated_polygons;
    if (degenerate) ++rep.degenerate_polygon_triangulations;
    origin.insert(origin.end(), tris.size() - before, soup.polygon_origin[f]);
  }
  soup.polygons = std::move(tris);
  soup.polygon_origin = std::move(origin);
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons))
    fail<Invalid_connectivity>(path, "triangulating the polygonal faces did not give a valid triangle mesh");
}

// ---------------------------------------------------------------------------
// Reading the soup

inline std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail<Input_error>(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) fail<Input_error>(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail<Input_error>(path, "cannot open the file for reading");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) fail<Input_error>(path, "cannot determine the size of the file");
  data.resize(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(&data[0], size)) fail<Input_error>(path, "error while reading the file");
  return data;
}

inline void read_soup(const std::string& path, Soup& soup, Read_report& rep) {
  const std::string ext = lower_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl") {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail<Input_error>(path, "no such file");
    fail<Input_error>(path, ext.empty() ? "the file name has no extension (expected .off, .obj, .ply or .stl)"
                                        : "unknown file extension '." + ext + "' (expected .off, .obj, .ply or .stl)");
  }
  rep.format = ext;
  const std::string data = read_file(path);
  if (data.empty()) fail<Input_error>(path, "the file is empty");
  if (only_whitespace(data.data(), data.data() + data.size()))
    fail<Input_error>(path, "the file is empty (whitespace only)");

  if (ext == "off") validate_off(path, data);
  else if (ext == "obj") validate_obj(path, data);
  else if (ext == "stl") validate_stl(path, data);

  bool ok = false;
  std::string failure;
  try {
    ok = ::CGAL::IO::read_polygon_soup(path, soup.points, soup.polygons, CGAL::parameters::verbose(false));
  } catch (const std::bad_alloc&) {
    failure = " (out of memory: the sizes declared in the file are not plausible)";
  } catch (const std::length_error&) {
    failure = " (the sizes declared in the file are not plausible)";
  } catch (const std::exception& ex) {
    failure = std::string(" (") + ex.what() + ")";
  }
  if (!ok) {
    if ((ext == "ply" || ext == "stl")) {
      std::size_t from = 0;
      if (ext == "ply") {
        const std::size_t h = data.find("end_header");
        from = (h == std::string::npos) ? data.size() : h;
      }
      if (has_non_finite_token(data, from))
        fail<Invalid_geometry>(path, "the file contains a non-finite coordinate (nan or inf)");
    }
    fail<Input_error>(path, "CGAL's " + ext + " reader could not parse the file: it is malformed, "
                                 "truncated or not a " + ext + " file" + failure);
  }
  rep.file_vertices = soup.points.size();
  rep.file_faces = soup.polygons.size();
  soup.point_origin.resize(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) soup.point_origin[i] = i;
  soup.polygon_origin.resize(soup.polygons.size());
  for (std::size_t i = 0; i < soup.polygons.size(); ++i) soup.polygon_origin[i] = i;
  for (const Soup_polygon& poly : soup.polygons)
    if (poly.size() > 3) ++rep.file_polygons;
}

template <class Point, bool same = std::is_same<Point, Soup_point>::value>
struct Point_converter {
  const Point& operator()(const Soup_point& p) const { return p; }
};
template <class Point>
struct Point_converter<Point, false> {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  CGAL::Cartesian_converter<Soup_kernel, K> conv;
  Point operator()(const Soup_point& p) const { return conv(p); }
};

template <class Mesh>
void build_mesh(const std::string& path, const Soup& soup, Mesh& out, Read_report& rep) {
  using GT = boost::graph_traits<Mesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using VPM = typename boost::property_map<Mesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;

  CGAL::clear(out);
  CGAL::reserve(out, static_cast<typename GT::vertices_size_type>(soup.points.size()),
                static_cast<typename GT::edges_size_type>(soup.points.size() + soup.polygons.size()),
                static_cast<typename GT::faces_size_type>(soup.polygons.size()));
  VPM vpm = get(CGAL::vertex_point, out);
  Point_converter<Point> convert;

  auto vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), out);
  auto findex = get(CGAL::dynamic_face_property_t<std::size_t>(), out);

  std::vector<vertex_descriptor> vds;
  vds.reserve(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const vertex_descriptor v = add_vertex(out);
    put(vpm, v, convert(soup.points[i]));
    put(vindex, v, i);
    vds.push_back(v);
  }
  std::vector<vertex_descriptor> corners(3);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Soup_polygon& tri = soup.polygons[f];
    for (std::size_t t = 0; t < 3; ++t) corners[t] = vds[tri[t]];
    const face_descriptor fd = CGAL::Euler::add_face(corners, out);
    if (fd == GT::null_face())
      fail<Invalid_connectivity>(path, "face " + std::to_string(soup.polygon_origin[f]) +
                                           " could not be added to the mesh (non-manifold configuration)");
    put(findex, fd, f);
  }

  // -- validation
  if (num_faces(out) == 0) fail<Invalid_connectivity>(path, "the mesh has no face");
  if (!CGAL::is_valid_polygon_mesh(out))
    fail<Invalid_connectivity>(path, "the resulting mesh is not a valid polygon mesh");
  if (!CGAL::is_triangle_mesh(out))
    fail<Invalid_connectivity>(path, "the resulting mesh has non-triangular faces");

  // vertex and face correspondence in iteration order
  rep.vertex_to_file_vertex.clear();
  rep.vertex_to_file_vertex.reserve(num_vertices(out));
  for (vertex_descriptor v : vertices(out)) {
    const Point& p = get(vpm, v);
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
        !std::isfinite(CGAL::to_double(p.z())))
      fail<Invalid_geometry>(path, "vertex " + std::to_string(soup.point_origin[get(vindex, v)]) +
                                       " has a non-finite coordinate");
    rep.vertex_to_file_vertex.push_back(soup.point_origin[get(vindex, v)]);
  }
  // iteration position of every vertex, for messages
  std::vector<std::size_t> position(soup.points.size());
  {
    std::size_t k = 0;
    for (vertex_descriptor v : vertices(out)) position[get(vindex, v)] = k++;
  }
  for (auto e : edges(out)) {
    const halfedge_descriptor h = halfedge(e, out);
    const vertex_descriptor a = source(h, out), c = target(h, out);
    if (get(vpm, a) == get(vpm, c)) {
      std::size_t ia = position[get(vindex, a)], ic = position[get(vindex, c)];
      std::size_t fa = soup.point_origin[get(vindex, a)], fc = soup.point_origin[get(vindex, c)];
      if (ia > ic) { std::swap(ia, ic); std::swap(fa, fc); }
      std::ostringstream os;
      os.precision(17);
      os << "zero-length edge between vertices " << ia << " and " << ic << " (file vertices " << fa
         << " and " << fc << ", both at " << get(vpm, a) << ")";
      fail<Invalid_geometry>(path, os.str());
    }
  }
  rep.face_to_file_face.clear();
  rep.face_to_file_face.reserve(num_faces(out));
  rep.degenerate_triangles = 0;
  const typename K::Collinear_3 collinear = K().collinear_3_object();
  for (face_descriptor fd : faces(out)) {
    rep.face_to_file_face.push_back(soup.polygon_origin[get(findex, fd)]);
    const halfedge_descriptor h = halfedge(fd, out);
    if (collinear(get(vpm, source(h, out)), get(vpm, target(h, out)), get(vpm, target(next(h, out), out))))
      ++rep.degenerate_triangles;
  }
}

}  // namespace internal

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads an OFF, OBJ, PLY or STL file (format chosen by the case-insensitive
/// extension) into the triangle mesh `out`, which is cleared first.
///
/// \tparam Mesh a model of `MutableFaceGraph` with an internal vertex point
///         property map (`CGAL::vertex_point_t`) whose point type is a CGAL
///         kernel `Point_3`; default use is `CGAL::Surface_mesh<CGAL::Epick::Point_3>`.
///
/// Input order is kept: if the file needed no repair and has no isolated
/// vertex, output vertex `i` is file vertex `i`; output triangles follow the
/// file face order, a polygonal file face being replaced by its consecutive
/// triangles. `Read_report::vertex_to_file_vertex` and
/// `Read_report::face_to_file_face` give the correspondence in all cases.
///
/// Geometry is never repaired: a zero-length edge of a file whose connectivity
/// is valid is an error. (When the connectivity has to be repaired, duplicate
/// points are merged first, so zero-length edges disappear with the degenerate
/// faces containing them.)
///
/// \throws Input_error missing or unreadable file, unknown extension, empty,
///         truncated or malformed content, no face.
/// \throws Invalid_geometry non-finite coordinate, zero-length edge.
/// \throws Invalid_connectivity face with fewer than 3 vertices, vertex index
///         out of range, and, if `opts.repair` is `false`, any problem needing a
///         repair (degenerate or duplicate face, non-manifold edge, inconsistent
///         orientation, non-manifold vertex); also a repair forbidden by
///         `opts.allow_non_manifold_vertex_split`, or one that failed.
///
/// All messages name the file and the problem. On exception, `out` is left in
/// an unspecified (but valid) state.
template <class Mesh>
Read_report read_surface_mesh(const std::string& path, Mesh& out, const Read_options& opts = {}) {
  Read_report rep;
  rep.path = path;
  internal::Soup soup;
  internal::read_soup(path, soup, rep);
  internal::validate_soup(path, soup);
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons)) {
    if (!opts.repair) internal::diagnose_connectivity(path, soup);
    internal::repair_soup(path, soup, opts, rep);
  }
  rep.removed_isolated_vertices = internal::remove_isolated_points(soup);
  internal::triangulate_soup(path, soup, rep);
  internal::build_mesh(path, soup, out, rep);
  return rep;
}

}  // namespace IO

using IO::Read_options;
using IO::Read_report;
using IO::read_surface_mesh;

/// \ingroup PkgIntrinsicTriangulationsIO
/// Convenience: reads `path` with `IO::read_surface_mesh()` and returns the mesh
/// (by default a `CGAL::Surface_mesh<CGAL::Epick::Point_3>`). If `report` is
/// not null, the read report is stored there.
template <class Mesh = IO::Input_mesh>
Mesh load_surface_mesh(const std::string& path, Read_report* report = nullptr,
                       const Read_options& opts = {}) {
  Mesh mesh;
  Read_report rep = IO::read_surface_mesh(path, mesh, opts);
  if (report) *report = std::move(rep);
  return mesh;
}

}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_SURFACE_MESH_H
