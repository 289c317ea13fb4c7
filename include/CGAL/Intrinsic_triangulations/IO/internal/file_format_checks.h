// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_FILE_FORMAT_CHECKS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_FILE_FORMAT_CHECKS_H

// Pre-validation of OFF, OBJ and PLY file contents (STL: stl_reading.h), run before CGAL's
// polygon-soup reader. Why: CGAL's readers report most problems only as
// `false` (no line, no reason), and on some malformed input they have
// undefined behaviour or allocate what the file declares (a face of 10^12
// vertices, a PLY list longer than the file). Each check follows the parsing
// rules of the corresponding CGAL 5.5 reader and throws a typed exception
// naming the line and the problem; what it accepts is left to CGAL's reader.

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/text_scanning.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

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

// The end of the line starting at `ls` (its newline, or `e`) and the start of
// its trailing `#` comment (or the line end), shared by the OFF record scans.
inline void find_line_end_and_comment(const char* ls, const char* e, const char*& le, const char*& ce) {
  le = static_cast<const char*>(std::memchr(ls, '\n', static_cast<std::size_t>(e - ls)));
  if (!le) le = e;
  ce = static_cast<const char*>(std::memchr(ls, '#', static_cast<std::size_t>(le - ls)));
  if (!ce) ce = le;
}

// Checks an OFF file. When `soup` is given and the file is ASCII OFF without
// homogeneous coordinates, also stores its points and polygons there, as
// CGAL's `read_OFF()` would read them (the first three numbers of a vertex
// line; the indices of a face line), and returns `true`: the file is then
// parsed once. Otherwise CGAL's reader is still to run.
inline bool validate_off(const std::string& path, const std::string& data, Soup* soup = nullptr) {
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
  long long nv = 0, nf = 0, ne = 0, dim = 3;

  if (binary) {
    const std::size_t n_ints = ndim ? 4 : 3;
    if (static_cast<std::size_t>(e - p) < 4 * n_ints)
      fail<Input_error>(path, "truncated binary OFF header");
    const unsigned char* u = reinterpret_cast<const unsigned char*>(p);
    if (ndim) { dim = static_cast<std::int32_t>(read_be32(u)); u += 4; }
    nv = static_cast<std::int32_t>(read_be32(u));
    nf = static_cast<std::int32_t>(read_be32(u + 4));
    ne = static_cast<std::int32_t>(read_be32(u + 8));
    p = reinterpret_cast<const char*>(u + 12);
  } else {
    const char* hp = p;
    auto next_int = [&](long long& v) {
      while (p < e && is_space(*p)) ++p;
      const char* t = p;
      if (!parse_int(p, e, v))
        fail<Input_error>(path, "invalid or truncated OFF header at " + lines.at(hp) +
                                    ": expected vertex, face and edge counts");
      if (p < e && !is_space(*p) && *p != '#')
        fail<Input_error>(path, "invalid OFF header at " + lines.at(t) + ": malformed count " +
                                    token_excerpt(t, e) + " (characters glued after the number)");
    };
    if (ndim) next_int(dim);
    next_int(nv);
    next_int(nf);
    next_int(ne);
  }
  if (ndim && dim != 3)
    fail<Input_error>(path, "nOFF file of dimension " + std::to_string(dim) + " (only 3 is supported)");
  if (nv < 0 || nf < 0)
    fail<Input_error>(path, "negative vertex or face count in the OFF header");
  // CGAL doubles the edge count in an int (found by fuzzing: an overflow).
  if (ne < 0 || ne >= (1ll << 30))
    fail<Input_error>(path, "invalid edge count " + std::to_string(ne) + " in the OFF header (expected 0 or the number "
                                "of edges)");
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
    return false;
  }

  // CGAL converts a color to unsigned char (integers as they are, other
  // values times 255): a component outside that range is undefined behaviour
  // there (found by fuzzing: a COFF vertex color 889).
  const auto check_color = [&](const double* c, const std::string& where) {
    const bool integers = c[0] == std::floor(c[0]) && c[1] == std::floor(c[1]) && c[2] == std::floor(c[2]);
    for (int k = 0; k < 3; ++k)
      if (integers ? !(c[k] >= 0 && c[k] <= 255) : !(c[k] * 255 > -1 && c[k] * 255 < 256))
        fail<Input_error>(path, where + " has a color component " + format_number(c[k]) +
                                    " outside 0..255 (integers) or 0..1 (other values)");
  };

  // -- ASCII vertices
  const std::size_t n_coords = 3 + H;
  const std::size_t required = n_coords + (normals ? 3 + H : 0) + (textures ? 2 + H : 0);
  std::vector<double> entries;
  entries.reserve(16);
  bool vcolor_seen = false;
  Number_status stop;
  const char* stop_at;
  const bool fill = soup != nullptr && !homogeneous;
  if (fill) {
    // the declared counts bound by what the file can hold (a vertex line has at least 6 bytes)
    soup->points.clear();
    soup->polygons.clear();
    soup->points.reserve(std::min(static_cast<std::size_t>(nv), data.size() / 6));
    soup->polygons.reserve(std::min(static_cast<std::size_t>(nf), data.size() / 8));
  }
  for (long long i = 0; i < nv; ++i) {
    skip_comment_OFF(p, e);
    if (p >= e)
      fail<Input_error>(path, "truncated OFF file: it ends after " + std::to_string(i) + " of " +
                                  std::to_string(nv) + " vertices");
    const char* ls = p;
    const char *le, *ce;
    find_line_end_and_comment(ls, e, le, ce);
    scan_line_numbers(ls, ce, entries, stop, stop_at);
    const auto where = [&] { return "vertex " + std::to_string(i) + " (" + lines.at(ls) + ")"; };
    if (stop == Number_status::glued)
      fail<Input_error>(path, where() + ": malformed number " + token_excerpt(stop_at, ce) +
                                  " (characters glued after the number)");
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
        if (color_entries >= 3) check_color(&entries[required], where());
      }
    }
    if (fill) soup->points.emplace_back(entries[0], entries[1], entries[2]);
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
    const char *le, *ce;
    find_line_end_and_comment(ls, e, le, ce);
    scan_line_numbers(ls, ce, entries, stop, stop_at);
    const auto where = [&] { return "face " + std::to_string(f) + " (" + lines.at(ls) + ")"; };
    if (stop == Number_status::glued)
      fail<Input_error>(path, where() + ": malformed number " + token_excerpt(stop_at, ce) +
                                  " (characters glued after the number)");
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
        fail<Input_error>(path, where() + ": vertex index " + format_number(id) + " is not an integer");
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
        if (color_entries >= 3) check_color(&entries[k + 1], where());
      }
    }
    if (fill) {
      soup->polygons.emplace_back(k);
      for (std::size_t t = 0; t < k; ++t) soup->polygons.back()[t] = static_cast<std::size_t>(entries[t + 1]);
    }
    p = le;
  }
  return fill;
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
          if (q < le && !is_space(*q))
            fail<Input_error>(path, "malformed vertex " + std::to_string(n_vertices) + " (" + lines.at(ls) +
                                        "): malformed number " + token_excerpt(p, le) +
                                        " (characters glued after the number)");
          p = q;
        }
        ++n_vertices;
      } else if (s == "f") {
        std::size_t k = 0;
        for (;;) {
          while (p < le && is_space(*p)) ++p;
          if (p >= le || *p == '#') break;  // end of line, or a trailing comment
          const char* ts_index = p;
          long long i = 0;
          const auto where = [&] { return "face " + std::to_string(n_faces) + " (" + lines.at(ls) + ")"; };
          // a vertex token is v, v/vt, v//vn or v/vt/vn, each index an integer
          bool ok = parse_int(p, le, i);
          for (int slash = 0; ok && slash < 2 && p < le && *p == '/'; ++slash) {
            ++p;
            long long ignored = 0;
            if (p < le && *p != '/' && !is_space(*p)) ok = parse_int(p, le, ignored);
          }
          if (!ok || (p < le && !is_space(*p)))
            fail<Input_error>(path, where() + ": malformed vertex index " + token_excerpt(ts_index, le) +
                                        " (expected an integer, or v/vt/vn)");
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
// PLY pre-validation: the header is checked the way CGAL's PLY reader parses
// it (CGAL's reader has undefined behaviour on a 'property' line preceding any
// 'element' line), then the body is walked to check that every element item,
// and in particular every list, fits in the file (CGAL's reader allocates a
// list before reading it). Types the walk does not know stop the walk, and
// CGAL's reader decides.

inline std::size_t ply_type_size(const std::string& t) {
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// The layout of a PLY file as its header declares it, for the body walks.
struct Ply_property {
  std::size_t size = 0;       // bytes of the value, or of the count of a list
  std::size_t list_size = 0;  // bytes of one list entry
  bool list = false;
  std::string name, size_type, entry_type;
};
struct Ply_element {
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> props;
};
struct Ply_layout {
  enum Format { ascii, little, big };
  Format format = ascii;
  std::vector<Ply_element> elements;
  std::size_t body = 0;  // offset of the first byte after the header
};

inline Ply_layout validate_ply(const std::string& path, const std::string& data) {
  using Property = Ply_property;
  using Element = Ply_element;
  Ply_layout layout;
  std::vector<Element>& elements = layout.elements;
  Ply_layout::Format& format = layout.format;
  using enum Ply_layout::Format;

  const char* const b = data.data();
  const char* const e = b + data.size();
  const char* ls = b;
  std::size_t line = 0;
  bool end_header = false;
  while (ls < e) {
    const char* le = static_cast<const char*>(std::memchr(ls, '\n', static_cast<std::size_t>(e - ls)));
    if (!le) le = e;
    ++line;
    std::istringstream iss(std::string(ls, le));
    ls = (le < e) ? le + 1 : e;
    const std::string at = " (header line " + std::to_string(line) + ")";
    if (line == 1) {
      std::string sig;
      if (!(iss >> sig) || sig != "ply") fail<Input_error>(path, "not a PLY file: the first line is not 'ply'");
      continue;
    }
    if (line == 2) {
      std::string tag, fmt, version;
      if (!(iss >> tag >> fmt >> version) || tag != "format")
        fail<Input_error>(path, "invalid PLY header: expected 'format <type> <version>'" + at);
      if (fmt == "ascii") format = ascii;
      else if (fmt == "binary_little_endian") format = little;
      else if (fmt == "binary_big_endian") format = big;
      else fail<Input_error>(path, "unknown PLY format '" + fmt + "'" + at);
      continue;
    }
    std::string kw;
    if (!(iss >> kw)) fail<Input_error>(path, "invalid PLY header: empty line" + at);
    if (kw == "element") {
      Element el;
      long long n = -1;
      if (!(iss >> el.name >> n) || n < 0)
        fail<Input_error>(path, "invalid PLY header: expected 'element <name> <count>'" + at);
      el.count = static_cast<std::size_t>(n);
      elements.push_back(std::move(el));
    } else if (kw == "property") {
      if (elements.empty())
        fail<Input_error>(path, "invalid PLY header: 'property' before any 'element'" + at);
      std::string type, name;
      if (!(iss >> type >> name))
        fail<Input_error>(path, "invalid PLY header: expected 'property <type> <name>'" + at);
      Property pr;
      if (type == "list") {
        // CGAL reads "property list <size type> <index type> <name>"
        const std::string size_type = name;
        std::string index_type;
        if (!(iss >> index_type >> name))
          fail<Input_error>(path, "invalid PLY header: expected 'property list <size type> <index type> <name>'" + at);
        pr.list = true;
        pr.size_type = size_type;
        pr.size = ply_type_size(size_type);
        pr.list_size = ply_type_size(index_type);
        pr.entry_type = index_type;
      } else {
        pr.size = ply_type_size(type);
        pr.size_type = type;
      }
      pr.name = name;
      elements.back().props.push_back(pr);
    } else if (kw == "end_header") {
      end_header = true;
      break;
    }
  }
  if (!end_header) fail<Input_error>(path, "truncated PLY file: the header has no 'end_header' line");
  layout.body = static_cast<std::size_t>(ls - b);

  // CGAL's PLY reader dereferences a null property for integer coordinates
  // (found by fuzzing: a segmentation fault on 'property int y').
  for (const Element& el : elements)
    if (el.name == "vertex")
      for (const Property& pr : el.props)
        if ((pr.name == "x" || pr.name == "y" || pr.name == "z") &&
            (pr.list || (pr.size_type != "float" && pr.size_type != "float32" && pr.size_type != "double" &&
                         pr.size_type != "float64")))
          fail<Input_error>(path, "PLY vertex coordinate '" + pr.name + "' has type '" +
                                      (pr.list ? std::string("list") : pr.size_type) +
                                      "': only float and double coordinates are read");
  for (const Element& el : elements)
    if (el.count > data.size())
      fail<Input_error>(path, "corrupt PLY header: element '" + el.name + "' declares " + std::to_string(el.count) +
                                  " items, more than the file has bytes");

  // -- body walk
  for (const Element& el : elements)
    for (const Property& pr : el.props)
      if (pr.size == 0 || (pr.list && pr.list_size == 0)) return layout;  // unknown type: let CGAL decide
  auto truncated = [&](const Element& el, std::size_t item) {
    fail<Input_error>(path, "truncated PLY file: it ends in item " + std::to_string(item) + " of element '" +
                                el.name + "' (" + std::to_string(el.count) + " declared)");
  };
  const char* p = ls;
  if (format != ascii) {
    const unsigned char* u = reinterpret_cast<const unsigned char*>(p);
    const unsigned char* ue = reinterpret_cast<const unsigned char*>(e);
    for (const Element& el : elements)
      for (std::size_t item = 0; item < el.count; ++item)
        for (const Property& pr : el.props) {
          if (static_cast<std::size_t>(ue - u) < pr.size) truncated(el, item);
          if (!pr.list) { u += pr.size; continue; }
          std::uint64_t n = 0;
          for (std::size_t k = 0; k < pr.size; ++k) {
            const std::size_t byte = (format == little) ? pr.size - 1 - k : k;
            n = (n << 8) | u[byte];
          }
          const bool is_signed = pr.size_type == "char" || pr.size_type == "int8" || pr.size_type == "short" ||
                                 pr.size_type == "int16" || pr.size_type == "int" || pr.size_type == "int32";
          if (is_signed && (n >> (8 * pr.size - 1)) != 0) n = 0;  // negative count: CGAL reads nothing
          u += pr.size;
          if (n > static_cast<std::uint64_t>(ue - u) / pr.list_size)
            fail<Input_error>(path, "corrupt or truncated PLY file: item " + std::to_string(item) + " of element '" +
                                        el.name + "' declares a list of " + std::to_string(n) +
                                        " entries, more than the rest of the file holds");
          u += n * pr.list_size;
        }
  } else {
    for (const Element& el : elements)
      for (std::size_t item = 0; item < el.count; ++item)
        for (const Property& pr : el.props) {
          while (p < e && is_space(*p)) ++p;
          if (p >= e) truncated(el, item);
          const char* ts = p;
          while (p < e && !is_space(*p)) ++p;
          if (!pr.list) continue;
          long long n = 0;
          const auto res = std::from_chars(ts, p, n);
          if (res.ec != std::errc() || n < 0) return layout;  // let CGAL decide
          if (static_cast<std::uint64_t>(n) > static_cast<std::uint64_t>(e - p) / 2 + 1)
            fail<Input_error>(path, "corrupt or truncated PLY file: item " + std::to_string(item) + " of element '" +
                                        el.name + "' declares a list of " + std::to_string(n) +
                                        " entries, more than the rest of the file holds");
          for (long long k = 0; k < n; ++k) {
            while (p < e && is_space(*p)) ++p;
            if (p >= e) truncated(el, item);
            while (p < e && !is_space(*p)) ++p;
          }
        }
  }
  return layout;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_FILE_FORMAT_CHECKS_H
