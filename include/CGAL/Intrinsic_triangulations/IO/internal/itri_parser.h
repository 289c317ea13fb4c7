// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_PARSER_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_PARSER_H

// The syntax of `.itri` files (doc/itri_format.md), versions 1 and 2: number
// formatting for the writer, the line parser and the plain triangulation
// built from the parsed records.

#include <CGAL/Intrinsic_triangulations/IO/internal/itri_records.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {

namespace internal {
namespace itri {

// Shortest text that reads back as the same double: at most 17 significant digits.
inline void append_double(std::string& out, double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

inline void append_uint(std::string& out, std::uint64_t x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a line into whitespace-separated fields.
inline void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t b = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    fields.push_back(line.substr(b, i - b));
  }
}

class Itri_parser {
public:
  explicit Itri_parser(std::string name) : name_(std::move(name)) {}

  Itri_contents parse(std::istream& is) {
    Itri_contents c;
    std::string line;
    std::vector<std::string_view> fields;
    bool header = false;
    while (std::getline(is, line)) {
      ++line_;
      split_fields(line, fields);
      if (!header) {
        if (line_ == 1 && line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF &&
            static_cast<unsigned char>(line[1]) == 0xBB && static_cast<unsigned char>(line[2]) == 0xBF) {
          line.erase(0, 3);  // UTF-8 byte order mark
          split_fields(line, fields);
        }
        if (fields.empty() || fields[0] != "itri")
          fail("the first line must be the header 'itri 2' (not an .itri file)");
        if (fields.size() < 2) fail("the header has no version number (expected 'itri 2')");
        const std::uint64_t version = parse_index(fields[1], "version number");
        if (version != 1 && version != 2)
          fail("unsupported .itri version " + std::string(fields[1]) + " (this reader knows versions 1 and 2)");
        c.version = unsigned(version);
        version_ = c.version;
        header = true;
        continue;
      }
      if (fields.empty() || fields[0].front() == '#') continue;
      const std::string_view type = fields[0];
      if (type == "v") {
        c.vertices.push_back(parse_vertex(fields));
      } else if (type == "e") {
        need(fields, 2, "'e LENGTH'");
        const double l = parse_number(fields[1], "edge length");
        if (!(l > 0) || !std::isfinite(l))
          fail("edge " + std::to_string(c.lengths.size()) + " has a non-positive or non-finite length '" +
               std::string(fields[1]) + "'");
        c.lengths.push_back(l);
        // A second field that is an integer is the normal coordinate; anything
        // else there is an extra field of some other writer, ignored.
        std::int64_t n = 0;
        if (fields.size() >= 3 && is_integer(fields[2])) {
          n = parse_signed(fields[2], "normal coordinate");
          if (n < -1) fail("normal coordinate '" + std::string(fields[2]) + "' is below -1");
          ++c.edges_with_normal_coordinate;
        }
        c.normal_coordinates.push_back(n);
      } else if (type == "f") {
        need(fields, 7, "'f v0 v1 v2 e0 e1 e2'");
        std::array<size_type, 3> v{}, e{};
        for (int k = 0; k < 3; ++k) v[k] = parse_size(fields[1 + k], "vertex index");
        for (int k = 0; k < 3; ++k) e[k] = parse_size(fields[4 + k], "edge index");
        c.faces.push_back(v);
        c.face_edges.push_back(e);
        face_lines_.push_back(line_);
      } else if (type == "r") {
        need(fields, 4, "'r EDGE R0 R1'");
        const std::int64_t e = parse_size(fields[1], "edge index");
        const std::int64_t r0 = parse_signed(fields[2], "roundabout"), r1 = parse_signed(fields[3], "roundabout");
        if (r0 < 0 || r1 < 0) fail("negative roundabout");
        c.roundabouts.push_back({e, r0, r1});
      } else if (type == "c") {
        need(fields, 2, "'c EDGE'");
        c.constrained_edges.push_back(parse_size(fields[1], "edge index"));
        constraint_lines_.push_back(line_);
      } else {
        ++c.ignored_records;
      }
    }
    if (is.bad()) fail_nolines("read error");
    if (!header) fail_nolines("the file is empty (expected the header 'itri 2')");
    if (c.faces.empty()) fail_nolines("the file has no face record");
    if (c.vertices.empty()) fail_nolines("the file has no vertex record");
    if (c.lengths.empty()) fail_nolines("the file has no edge record");
    // Index ranges, with the line of the offending record.
    for (std::size_t f = 0; f < c.faces.size(); ++f) {
      for (int k = 0; k < 3; ++k) {
        if (c.faces[f][k] >= c.vertices.size())
          fail_at(face_lines_[f], "face " + std::to_string(f) + " uses vertex " + std::to_string(c.faces[f][k]) +
                                      " but the file has " + std::to_string(c.vertices.size()) + " vertex records");
        if (c.face_edges[f][k] >= c.lengths.size())
          fail_at(face_lines_[f], "face " + std::to_string(f) + " uses edge " + std::to_string(c.face_edges[f][k]) +
                                      " but the file has " + std::to_string(c.lengths.size()) + " edge records");
      }
    }
    for (std::size_t i = 0; i < c.constrained_edges.size(); ++i)
      if (c.constrained_edges[i] >= c.lengths.size())
        fail_at(constraint_lines_[i], "constrained edge " + std::to_string(c.constrained_edges[i]) +
                                          " but the file has " + std::to_string(c.lengths.size()) + " edge records");
    if (c.vertices.size() >= null_index || c.lengths.size() >= null_index / 2)
      fail_nolines("too many elements");
    return c;
  }

  const std::string& name() const { return name_; }

private:
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw Input_error("read_itri: " + name_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(line_, what); }
  [[noreturn]] void fail_nolines(const std::string& what) const { throw Input_error("read_itri: " + name_ + ": " + what); }

  void need(const std::vector<std::string_view>& fields, std::size_t n, const char* form) const {
    if (fields.size() < n)
      fail("'" + std::string(fields[0]) + "' record with " + std::to_string(fields.size() - 1) + " field(s), expected " +
           form);
  }

  std::uint64_t parse_index(std::string_view s, const char* what) const {
    std::uint64_t x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail("bad " + std::string(what) + " '" + std::string(s) + "' (expected a non-negative integer)");
    return x;
  }
  static bool is_integer(std::string_view s) {
    std::int64_t x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
  }
  std::int64_t parse_signed(std::string_view s, const char* what) const {
    std::int64_t x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail("bad " + std::string(what) + " '" + std::string(s) + "' (expected an integer)");
    return x;
  }
  size_type parse_size(std::string_view s, const char* what) const {
    const std::uint64_t x = parse_index(s, what);
    if (x >= null_index) fail(std::string(what) + " '" + std::string(s) + "' is too large");
    return static_cast<size_type>(x);
  }
  double parse_number(std::string_view s, const char* what) const {
    double x = 0;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;  // from_chars does not accept a leading '+'
    const auto r = std::from_chars(b, e, x, std::chars_format::general);
    if (r.ec == std::errc::result_out_of_range)
      fail(std::string(what) + " '" + std::string(s) + "' is out of the range of double");
    if (r.ec != std::errc() || r.ptr != e || b == e)
      fail("bad " + std::string(what) + " '" + std::string(s) + "' (expected a decimal number)");
    return x;
  }

  Itri_vertex_record parse_vertex(const std::vector<std::string_view>& fields) const {
    need(fields, 2, version_ == 1 ? "'v V i', 'v F f b0 b1 b2', 'v E h t' or 'v U'"
                                  : "'v V i', 'v F f b0 b1 b2', 'v E i j t' or 'v U'");
    Itri_vertex_record r;
    r.kind_token = std::string(fields[1]);
    if (fields[1] == "V") {
      need(fields, 3, "'v V i'");
      r.kind = Itri_vertex_record::Kind::input_vertex;
      r.index = parse_index(fields[2], "input vertex index");
    } else if (fields[1] == "F") {
      need(fields, 6, "'v F f b0 b1 b2'");
      r.kind = Itri_vertex_record::Kind::face_point;
      r.index = parse_index(fields[2], "input face index");
      for (int k = 0; k < 3; ++k) {
        r.barycentric[k] = parse_number(fields[3 + k], "barycentric coordinate");
        if (!std::isfinite(r.barycentric[k]))
          fail("barycentric coordinate '" + std::string(fields[3 + k]) + "' is not finite");
      }
    } else if (fields[1] == "E" && version_ == 1) {
      need(fields, 4, "'v E h t'");
      r.kind = Itri_vertex_record::Kind::halfedge_point;
      r.index = parse_index(fields[2], "input halfedge index");
      r.t = parse_number(fields[3], "edge parameter");
      if (!std::isfinite(r.t)) fail("edge parameter '" + std::string(fields[3]) + "' is not finite");
    } else if (fields[1] == "E") {
      need(fields, 5, "'v E i j t'");
      r.kind = Itri_vertex_record::Kind::edge_point;
      r.index = parse_index(fields[2], "input vertex index");
      r.second_index = parse_index(fields[3], "input vertex index");
      if (r.index == r.second_index) fail("'v E i j t' with i = j: an edge has two distinct ends");
      r.t = parse_number(fields[4], "edge parameter");
      if (!std::isfinite(r.t)) fail("edge parameter '" + std::string(fields[4]) + "' is not finite");
    } else {
      r.kind = Itri_vertex_record::Kind::unknown;  // "U", or a location kind of a later version
    }
    return r;
  }

  std::string name_;
  std::size_t line_ = 0;
  unsigned version_ = 2;
  std::vector<std::size_t> face_lines_, constraint_lines_;
};

template <class Traits>
Itri_file<Traits> build_itri(Itri_contents&& c, const std::string& name, Geometry_check check) {
  std::vector<typename Traits::FT> lengths;
  lengths.reserve(c.lengths.size());
  for (const double l : c.lengths) lengths.push_back(Traits::from_double(l));
  const auto rethrow = [&](const auto& ex) {
    using E = std::decay_t<decltype(ex)>;
    throw E("read_itri: " + name + ": " + ex.what());
  };
  try {
    Itri_file<Traits> out{Intrinsic_triangulation<Traits>(static_cast<size_type>(c.vertices.size()), c.faces,
                                                          c.face_edges, std::move(lengths), check),
                          std::move(c.vertices), c.ignored_records, c.version};
    for (const size_type e : c.constrained_edges) out.triangulation.set_constrained(Edge_index(e), true);
    return out;
  } catch (const Invalid_connectivity& ex) {
    rethrow(ex);
  } catch (const Invalid_geometry& ex) {
    rethrow(ex);
  } catch (const Invalid_argument& ex) {
    rethrow(ex);
  }
  throw Input_error("read_itri: " + name + ": unreachable");
}

inline std::string quoted_path(const std::string& path) { return "'" + path + "'"; }

} // namespace itri
} // namespace internal

} // namespace IO
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_PARSER_H
