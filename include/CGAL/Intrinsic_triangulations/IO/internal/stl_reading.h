// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_STL_READING_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_STL_READING_H

// STL reading, ASCII and binary, into the soup. Not CGAL's reader: CGAL 5.5
// takes a file for ASCII only if it starts with "solid" and a space or a
// newline (a tab or a UTF-8 byte order mark sends an ASCII file to the binary
// parser, which then reads text as facets), and it skips unknown words, so
// that misspelt keywords pass. Here a file is ASCII iff it starts (after an
// optional byte order mark and whitespace) with the keyword "solid" and holds
// no control byte, and the ASCII grammar is checked keyword by keyword, each
// error naming its line. Points are numbered as CGAL's reader numbers them:
// the distinct points in order of first appearance (`std::map` on the point).

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/text_scanning.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

class Stl_point_numbering {
public:
  explicit Stl_point_numbering(std::vector<Soup_point>& points) : points_(points) {}
  std::size_t operator()(const Soup_point& p) {
    const auto ins = index_.emplace(p, points_.size());
    if (ins.second) points_.push_back(p);
    return ins.first->second;
  }

private:
  std::vector<Soup_point>& points_;
  std::map<Soup_point, std::size_t> index_;
};

// Where the text starts (after a UTF-8 byte order mark), and whether the file is ASCII STL.
inline bool stl_is_ascii(const std::string& data, std::size_t& text_begin) {
  text_begin = (data.compare(0, 3, "\xEF\xBB\xBF") == 0) ? 3 : 0;
  std::size_t i = text_begin;
  while (i < data.size() && is_space(data[i])) ++i;
  if (data.compare(i, 5, "solid") != 0 || (i + 5 < data.size() && !is_space(data[i + 5]))) return false;
  for (const char c : data) {
    const unsigned char u = static_cast<unsigned char>(c);
    if ((u < 32 && !is_space(c)) || u == 127) return false;
  }
  return true;
}

class Ascii_stl_parser {
public:
  Ascii_stl_parser(const std::string& path, const std::string& data, std::size_t begin)
      : path_(path), p_(data.data() + begin), e_(data.data() + data.size()) {}

  void operator()(Soup& soup) {
    Stl_point_numbering number(soup.points);
    expect("solid", "at the start of the file");
    skip_rest_of_line();
    for (;;) {
      if (!next()) error("the file ends without 'endsolid'");
      if (token_ == "endsolid") {
        skip_rest_of_line();
        if (!next()) return;
        if (token_ != "solid") error("expected 'solid' or the end of the file after 'endsolid', found " + found());
        skip_rest_of_line();
        continue;
      }
      if (token_ != "facet") error("expected 'facet' or 'endsolid', found " + found());
      expect("normal", "after 'facet'");
      for (int c = 0; c < 3; ++c) number_token("a normal coordinate");
      expect("outer", "after the facet normal");
      expect("loop", "after 'outer'");
      Soup_polygon tri;
      for (;;) {
        if (!next()) error("the file ends inside a facet");
        if (token_ != "vertex") break;
        const std::size_t vertex_line = line_;
        double x[3];
        for (double& xi : x) xi = number_token("a vertex coordinate");
        if (tri.size() == 3) {
          line_ = vertex_line;
          error("facet with more than 3 vertices (only triangles are supported)");
        }
        tri.push_back(number(Soup_point(x[0], x[1], x[2])));
      }
      if (token_ != "endloop") error("expected 'vertex' or 'endloop', found " + found());
      if (tri.size() != 3)
        error("facet with " + std::to_string(tri.size()) + " vertices (3 are required)");
      expect("endfacet", "after 'endloop'");
      soup.polygons.push_back(std::move(tri));
    }
  }

private:
  [[noreturn]] void error(const std::string& what) const {
    fail<Input_error>(path_, "ASCII STL, line " + std::to_string(line_) + ": " + what);
  }
  std::string found() const { return excerpt(token_.data(), token_.data() + token_.size(), 24); }

  bool next() {
    while (p_ < e_ && is_space(*p_)) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
    if (p_ >= e_) return false;
    const char* t = p_;
    while (p_ < e_ && !is_space(*p_)) ++p_;
    token_.assign(t, p_);
    return true;
  }
  void expect(const char* keyword, const char* where) {
    if (!next()) error(std::string("expected '") + keyword + "' " + where + ", found the end of the file");
    if (token_ != keyword) error(std::string("expected '") + keyword + "' " + where + ", found " + found());
  }
  void skip_rest_of_line() {
    while (p_ < e_ && *p_ != '\n') ++p_;
  }
  double number_token(const char* what) {
    if (!next()) error(std::string("expected ") + what + ", found the end of the file");
    const char* b = token_.data();
    const char* q = b;
    double v = 0;
    const Number_status s = parse_double(q, b + token_.size(), v);
    if (s == Number_status::non_finite)
      fail<Invalid_geometry>(path_, "ASCII STL, line " + std::to_string(line_) + ": non-finite coordinate " +
                                        found());
    if (s != Number_status::ok || q != b + token_.size())
      error(std::string("expected ") + what + ", found " + found());
    return v;
  }

  const std::string& path_;
  const char* p_;
  const char* e_;
  std::size_t line_ = 1;
  std::string token_;
};

inline void read_binary_stl(const std::string& path, const std::string& data, Soup& soup) {
  if (data.size() < 84)
    fail<Input_error>(path, "not an STL file: it does not start with 'solid' (ASCII STL) and is shorter than the "
                            "84-byte header of a binary STL (" + std::to_string(data.size()) + " bytes)");
  const unsigned char* u = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint32_t n = std::uint32_t(u[80]) | (std::uint32_t(u[81]) << 8) | (std::uint32_t(u[82]) << 16) |
                          (std::uint32_t(u[83]) << 24);
  const std::uint64_t needed = 84 + 50 * static_cast<std::uint64_t>(n);
  if (data.size() < needed)
    fail<Input_error>(path, "truncated or not a binary STL file: its header declares " + std::to_string(n) +
                                " facets (" + std::to_string(needed) + " bytes), the file has " +
                                std::to_string(data.size()) + " bytes (an ASCII STL file starts with 'solid')");
  static_assert(sizeof(float) == 4, "32-bit floats expected");
  Stl_point_numbering number(soup.points);
  soup.polygons.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const unsigned char* f = u + 84 + 50 * static_cast<std::size_t>(t) + 12;
    Soup_polygon tri(3);
    for (int c = 0; c < 3; ++c) {
      float x[3];
      std::memcpy(x, f + 12 * c, 12);
      for (const float xi : x)
        if (!std::isfinite(xi))
          fail<Invalid_geometry>(path, "facet " + std::to_string(t) + " of the binary STL file has a "
                                       "non-finite coordinate");
      tri[c] = number(Soup_point(x[0], x[1], x[2]));
    }
    soup.polygons.push_back(std::move(tri));
  }
}

inline void read_stl(const std::string& path, const std::string& data, Soup& soup) {
  std::size_t text_begin = 0;
  if (stl_is_ascii(data, text_begin)) {
    Ascii_stl_parser parse(path, data, text_begin);
    parse(soup);
  } else {
    if (text_begin > 0)
      fail<Input_error>(path, "the file starts with a UTF-8 byte order mark (text) but is not ASCII STL: it does "
                              "not start with 'solid', or holds control characters");
    read_binary_stl(path, data, soup);
  }
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_STL_READING_H
