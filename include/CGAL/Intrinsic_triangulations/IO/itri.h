// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_ITRI_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_ITRI_H

/// \file itri.h
/// Writing and reading intrinsic triangulations in the `.itri` text format.
///
/// The format is specified in `doc/itri_format.md`. In short: a header line
/// `itri 1`, then one `v` record per vertex (where it lies on the input
/// surface), one `e LENGTH` record per edge and one `f v0 v1 v2 e0 e1 e2`
/// record per face, all 0-based; comment lines start with `#`; readers ignore
/// unknown record types and extra fields, so that later versions can add
/// information without breaking version-1 readers.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <istream>
#include <limits>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {

/// \ingroup PkgIntrinsicTriangulationsIO
/// Where a vertex of an intrinsic triangulation lies on the input surface: the
/// content of one `v` record of an `.itri` file.
struct Itri_vertex_record {
  /// The kind of location.
  enum class Kind {
    /// `v V i`: the vertex is input vertex `index`.
    input_vertex,
    /// `v F f b0 b1 b2`: the vertex is the point of input face `index` with
    /// barycentric coordinates `barycentric`, with respect to that face's
    /// vertices in their order.
    face_point,
    /// `v E h t`: the vertex is the point of input halfedge `index` at
    /// parameter `t` from the halfedge's source (written for vertices inserted
    /// on input edges by `Integer_coordinates`).
    edge_point,
    /// `v U`: the location is not known (no correspondence was tracked), or
    /// the record uses a location kind this reader does not know (then
    /// `kind_token` holds it).
    unknown
  };

  Kind kind = Kind::unknown;  ///< The kind of location.
  /// The input vertex (`Kind::input_vertex`) or input face (`Kind::face_point`); 0 otherwise.
  std::size_t index = 0;
  /// Barycentric coordinates in the input face (`Kind::face_point` only).
  std::array<double, 3> barycentric{0, 0, 0};
  /// The parameter along the input halfedge, from its source (`Kind::edge_point` only).
  double t = 0;
  /// The location token as read (`"V"`, `"F"`, `"U"` or an unknown token); empty when built by hand.
  std::string kind_token;

  /// A record `v V i`.
  static Itri_vertex_record input_vertex(std::size_t i) {
    Itri_vertex_record r;
    r.kind = Kind::input_vertex;
    r.index = i;
    return r;
  }
  /// A record `v F f b0 b1 b2`.
  static Itri_vertex_record face_point(std::size_t f, const std::array<double, 3>& b) {
    Itri_vertex_record r;
    r.kind = Kind::face_point;
    r.index = f;
    r.barycentric = b;
    return r;
  }
  /// A record `v E h t`.
  static Itri_vertex_record edge_point(std::size_t h, double t) {
    Itri_vertex_record r;
    r.kind = Kind::edge_point;
    r.index = h;
    r.t = t;
    return r;
  }
  /// A record `v U`.
  static Itri_vertex_record unknown() { return Itri_vertex_record{}; }

  /// Equality of the location (ignores `kind_token`).
  friend bool operator==(const Itri_vertex_record& a, const Itri_vertex_record& b) {
    if (a.kind != b.kind) return false;
    if (a.kind == Kind::input_vertex) return a.index == b.index;
    if (a.kind == Kind::face_point) return a.index == b.index && a.barycentric == b.barycentric;
    if (a.kind == Kind::edge_point) return a.index == b.index && a.t == b.t;
    return true;
  }
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// Options of `write_itri()`.
struct Itri_write_options {
  /// If not empty, input vertex `i` of the triangulation is written as
  /// `v V input_vertex_to_file_vertex[i]`: pass
  /// `Read_report::vertex_to_file_vertex` so that the indices refer to the
  /// vertices of the file the input mesh was read from. It must then have at
  /// least `number_of_input_vertices()` entries. If empty, `v V i`.
  std::span<const std::size_t> input_vertex_to_file_vertex{};

  /// The location of an inserted vertex (index `>= number_of_input_vertices()`),
  /// given the vertex's index in the triangulation (before renumbering). If
  /// empty, or if it returns a record of kind `Kind::unknown`, the vertex is
  /// written `v U`. Input face indices and barycentric coordinates are written
  /// as returned: the callback chooses the face numbering.
  std::function<Itri_vertex_record(Vertex_index)> inserted_vertex_location{};

  /// Writes `#` comment lines (a generator line and the element counts) after the header.
  bool comments = true;

  /// Lengths are written multiplied by `2^length_exponent` (exact in floating
  /// point unless it over- or underflows): for a triangulation built from a copy
  /// of the input rescaled by `2^-length_exponent`, so that the file has the
  /// input's own lengths.
  int length_exponent = 0;

  /// Writes one `c E` record per constrained edge (an extension of version 1
  /// that version-1 readers not knowing it ignore; `read_itri()` restores the flags).
  bool constrained_edges = true;
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// The raw content of an `.itri` file, as parsed by `parse_itri()`: no
/// triangulation is built, nothing beyond the syntax and the index ranges is checked.
struct Itri_contents {
  std::vector<Itri_vertex_record> vertices;                ///< One per `v` record, in order.
  std::vector<double> lengths;                             ///< One per `e` record, in order.
  std::vector<std::array<size_type, 3>> faces;             ///< `{v0, v1, v2}` per `f` record, in order.
  std::vector<std::array<size_type, 3>> face_edges;        ///< `{e0, e1, e2}` per `f` record, in order.
  std::vector<size_type> constrained_edges;                ///< Edge indices of the `c` records, in order.
  /// The second field `N` of each `e` record (normal coordinate), 0 where absent.
  std::vector<std::int64_t> normal_coordinates;
  /// The number of `e` records that have a normal coordinate.
  std::size_t edges_with_normal_coordinate = 0;
  /// `{E, R0, R1}` per `r` record, in order.
  std::vector<std::array<std::int64_t, 3>> roundabouts;
  std::size_t ignored_records = 0;  ///< Records of unknown types (skipped).
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// An intrinsic triangulation read from an `.itri` file with the location of
/// each of its vertices on the input surface.
///
/// \tparam Traits the traits of the triangulation (see `Intrinsic_triangulation`).
template <class Traits = Filtered_intrinsic_traits>
struct Itri_file {
  /// The triangulation type.
  using Triangulation = Intrinsic_triangulation<Traits>;
  /// The triangulation: vertex `i`, edge `i`, face `i` are the `i`-th `v`,
  /// `e`, `f` records; `halfedge(Face_index(i))` is the side `v0 -> v1` of face `i`.
  Triangulation triangulation;
  /// `vertices[i]` is the location of vertex `i`.
  std::vector<Itri_vertex_record> vertices;
  /// Records of unknown types that were skipped.
  std::size_t ignored_records = 0;
};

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
          fail("the first line must be the header 'itri 1' (not an .itri file)");
        if (fields.size() < 2) fail("the header has no version number (expected 'itri 1')");
        const std::uint64_t version = parse_index(fields[1], "version number");
        if (version != 1)
          fail("unsupported .itri version " + std::string(fields[1]) + " (this reader knows version 1)");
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
    if (!header) fail_nolines("the file is empty (expected the header 'itri 1')");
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
    need(fields, 2, "'v V i', 'v F f b0 b1 b2', 'v E h t' or 'v U'");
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
    } else if (fields[1] == "E") {
      need(fields, 4, "'v E h t'");
      r.kind = Itri_vertex_record::Kind::edge_point;
      r.index = parse_index(fields[2], "input halfedge index");
      r.t = parse_number(fields[3], "edge parameter");
      if (!std::isfinite(r.t)) fail("edge parameter '" + std::string(fields[3]) + "' is not finite");
    } else {
      r.kind = Itri_vertex_record::Kind::unknown;  // "U", or a location kind of a later version
    }
    return r;
  }

  std::string name_;
  std::size_t line_ = 0;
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
                          std::move(c.vertices), c.ignored_records};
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

/// \ingroup PkgIntrinsicTriangulationsIO
/// Writes `tr` to `os` in the `.itri` format, version 1 (`doc/itri_format.md`).
///
/// Live elements are numbered compactly in index order: if `tr` has removed
/// elements, the `i`-th live vertex, edge and face are written as vertex,
/// edge and face `i`. A vertex of index below `number_of_input_vertices()` is
/// written `v V i` with its input index `i` (mapped through
/// `opts.input_vertex_to_file_vertex` when given); an inserted vertex as
/// given by `opts.inserted_vertex_location`, else `v U`. Each face is written
/// from `halfedge(f)`: `v0 = source(halfedge(f))`, `v1 = target(halfedge(f))`,
/// `v2` the third corner, `e_k` the edge from `v_k` to `v_(k+1 mod 3)`.
/// Lengths are converted to `double` (`Traits::to_double`) and written with at
/// most 17 significant digits, which reads back as the same `double`.
///
/// \throws Invalid_argument if `opts.input_vertex_to_file_vertex` is not empty
///         but too short, or a location has a non-finite barycentric coordinate.
/// \throws Intrinsic_error if the stream fails.
template <class Traits, class Correspondence>
void write_itri(std::ostream& os, const Intrinsic_triangulation<Traits, Correspondence>& tr,
                const Itri_write_options& opts = {}) {
  using Kind = Itri_vertex_record::Kind;
  constexpr bool with_coordinates = requires { tr.correspondence().normal_coordinate(Edge_index()); };
  const Delta_complex& dc = tr.complex();
  const size_type n_in = tr.number_of_input_vertices();
  if (!opts.input_vertex_to_file_vertex.empty() && opts.input_vertex_to_file_vertex.size() < n_in)
    throw Invalid_argument("write_itri: the input vertex mapping has " +
                           std::to_string(opts.input_vertex_to_file_vertex.size()) + " entries for " +
                           std::to_string(n_in) + " input vertices");

  std::vector<size_type> vnew(dc.vertex_capacity(), null_index), enew(dc.edge_capacity(), null_index);
  {
    size_type k = 0;
    for (const Vertex_index v : tr.vertices()) vnew[v.idx()] = k++;
    k = 0;
    for (const Edge_index e : tr.edges()) enew[e.idx()] = k++;
  }

  std::string buf;
  buf.reserve(1 << 16);
  const auto flush = [&](bool force) {
    if (force || buf.size() >= (1 << 16) - 256) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  };

  buf += "itri 1\n";
  if (opts.comments) {
    buf += "# intrinsic triangulation (see doc/itri_format.md); kernel ";
    buf += Traits::name();
    buf += "\n# ";
    internal::itri::append_uint(buf, tr.number_of_vertices());
    buf += " vertices, ";
    internal::itri::append_uint(buf, tr.number_of_edges());
    buf += " edges, ";
    internal::itri::append_uint(buf, tr.number_of_faces());
    buf += " faces\n";
  }

  for (const Vertex_index v : tr.vertices()) {
    Itri_vertex_record r;
    if (v.idx() < n_in) {
      r = Itri_vertex_record::input_vertex(opts.input_vertex_to_file_vertex.empty()
                                               ? std::size_t(v.idx())
                                               : opts.input_vertex_to_file_vertex[v.idx()]);
    } else if (opts.inserted_vertex_location) {
      r = opts.inserted_vertex_location(v);
    } else if constexpr (with_coordinates) {
      const auto& l = tr.correspondence().vertex_location(v);
      if (l.is_face())
        r = Itri_vertex_record::face_point(l.face.idx(), {Traits::to_double(l.barycentric[0]),
                                                           Traits::to_double(l.barycentric[1]),
                                                           Traits::to_double(l.barycentric[2])});
      else if (l.is_edge())
        r = Itri_vertex_record::edge_point(l.halfedge.idx(), Traits::to_double(l.t));
      else
        r = Itri_vertex_record::input_vertex(l.vertex.idx());
    }
    switch (r.kind) {
    case Kind::input_vertex:
      buf += "v V ";
      internal::itri::append_uint(buf, r.index);
      break;
    case Kind::face_point:
      buf += "v F ";
      internal::itri::append_uint(buf, r.index);
      for (const double b : r.barycentric) {
        if (!std::isfinite(b))
          throw Invalid_argument("write_itri: vertex " + std::to_string(v.idx()) +
                                 " has a non-finite barycentric coordinate");
        buf += ' ';
        internal::itri::append_double(buf, b);
      }
      break;
    case Kind::edge_point:
      buf += "v E ";
      internal::itri::append_uint(buf, r.index);
      if (!std::isfinite(r.t))
        throw Invalid_argument("write_itri: vertex " + std::to_string(v.idx()) + " has a non-finite edge parameter");
      buf += ' ';
      internal::itri::append_double(buf, r.t);
      break;
    case Kind::unknown:
      buf += "v U";
      break;
    }
    buf += '\n';
    flush(false);
  }

  for (const Edge_index e : tr.edges()) {
    buf += "e ";
    internal::itri::append_double(buf, std::ldexp(Traits::to_double(tr.length(e)), opts.length_exponent));
    if constexpr (with_coordinates) {
      const std::int64_t n = tr.correspondence().normal_coordinate(e);
      buf += n < 0 ? " -" : " ";
      internal::itri::append_uint(buf, std::uint64_t(n < 0 ? -n : n));
    }
    buf += '\n';
    flush(false);
  }

  for (const Face_index f : tr.faces()) {
    const Halfedge_index h0 = tr.halfedge(f), h1 = tr.next(h0), h2 = tr.next(h1);
    buf += 'f';
    for (const Halfedge_index h : {h0, h1, h2}) {
      buf += ' ';
      internal::itri::append_uint(buf, vnew[tr.source(h).idx()]);
    }
    for (const Halfedge_index h : {h0, h1, h2}) {
      buf += ' ';
      internal::itri::append_uint(buf, enew[tr.edge(h).idx()]);
    }
    buf += '\n';
    flush(false);
  }

  if constexpr (with_coordinates) {
    // r E R0 R1: R0 is the roundabout of the halfedge of E that is the first side
    // using E in the face records (the one a reader numbers 2E), R1 of its twin.
    std::vector<size_type> first_side(dc.edge_capacity(), null_index);
    for (const Face_index f : tr.faces()) {
      const Halfedge_index h0 = tr.halfedge(f);
      for (const Halfedge_index h : {h0, tr.next(h0), tr.next(tr.next(h0))})
        if (first_side[h.idx() / 2] == null_index) first_side[h.idx() / 2] = h.idx();
    }
    for (const Edge_index e : tr.edges()) {
      const Halfedge_index h(first_side[e.idx()]);
      buf += "r ";
      internal::itri::append_uint(buf, enew[e.idx()]);
      buf += ' ';
      internal::itri::append_uint(buf, std::uint64_t(tr.correspondence().roundabout(h)));
      buf += ' ';
      internal::itri::append_uint(buf, std::uint64_t(tr.correspondence().roundabout(tr.opposite(h))));
      buf += '\n';
      flush(false);
    }
  }

  if (opts.constrained_edges) {
    for (const Edge_index e : tr.edges()) {
      if (!tr.is_constrained(e)) continue;
      buf += "c ";
      internal::itri::append_uint(buf, enew[e.idx()]);
      buf += '\n';
      flush(false);
    }
  }
  flush(true);
  os.flush();
  if (!os) throw Intrinsic_error("write_itri: the output stream failed");
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// Writes `tr` to the file `path` (created or truncated); see the stream overload.
/// \throws Intrinsic_error if the file cannot be opened or written.
template <class Traits, class Correspondence>
void write_itri(const std::string& path, const Intrinsic_triangulation<Traits, Correspondence>& tr,
                const Itri_write_options& opts = {}) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if (!os) throw Intrinsic_error("write_itri: cannot open " + internal::itri::quoted_path(path) + " for writing");
  try {
    write_itri(os, tr, opts);
  } catch (const Invalid_argument&) {
    throw;
  } catch (const Intrinsic_error&) {
    throw Intrinsic_error("write_itri: cannot write " + internal::itri::quoted_path(path));
  }
  os.close();
  if (!os) throw Intrinsic_error("write_itri: cannot write " + internal::itri::quoted_path(path));
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// Parses an `.itri` stream into its raw records without building a
/// triangulation. `name` names the stream in messages.
/// \throws Input_error naming the line for a missing or bad header, an
///         unsupported version, a record with too few or malformed fields, a
///         non-positive or non-finite length, an index out of range; also for
///         a file without vertex, edge or face records.
inline Itri_contents parse_itri(std::istream& is, const std::string& name = "<stream>") {
  return internal::itri::Itri_parser(name).parse(is);
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads an intrinsic triangulation from an `.itri` stream with the
/// Delta-complex constructor of `Intrinsic_triangulation` (vertex, edge and
/// face `i` are the `i`-th `v`, `e` and `f` records; lengths converted with
/// `Traits::from_double`, exactly), restores constrained edges (`c` records),
/// and returns it with the vertex locations. `name` names the stream in messages.
/// \throws Input_error for malformed content (see `parse_itri()`), with the line number.
/// \throws Invalid_connectivity if the faces do not form a valid Delta-complex
///         (an edge in more than two faces or glued with inconsistent
///         orientations, a vertex in no face or non-manifold, ...).
/// \throws Invalid_geometry if, with `Geometry_check::strict`, a face violates
///         the strict triangle inequality.
template <class Traits = Filtered_intrinsic_traits>
Itri_file<Traits> read_itri(std::istream& is, const std::string& name = "<stream>",
                            Geometry_check check = Geometry_check::strict) {
  return internal::itri::build_itri<Traits>(parse_itri(is, name), name, check);
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads the `.itri` file `path`; see the stream overload.
/// \throws Input_error also if the file cannot be opened.
template <class Traits = Filtered_intrinsic_traits>
Itri_file<Traits> read_itri(const std::string& path, Geometry_check check = Geometry_check::strict) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw Input_error("read_itri: cannot open " + internal::itri::quoted_path(path));
  return read_itri<Traits>(is, internal::itri::quoted_path(path), check);
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// An intrinsic triangulation with integer coordinates read from an `.itri`
/// file (`read_itri_with_coordinates()`), with the vertex records as read.
template <class Traits = Filtered_intrinsic_traits>
struct Itri_file_with_coordinates {
  /// The triangulation type.
  using Triangulation = Integer_coordinates_triangulation<Traits>;
  /// The triangulation, numbered as the records (see `Itri_file`), with its coordinates.
  Triangulation triangulation;
  /// `vertices[i]` is the record of vertex `i`.
  std::vector<Itri_vertex_record> vertices;
  /// The number of records of unknown types that were skipped.
  std::size_t ignored_records = 0;
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads an intrinsic triangulation with its integer coordinates from an
/// `.itri` stream written by `write_itri()` for an
/// `Integer_coordinates_triangulation`: every `e` record has its normal
/// coordinate (`e LENGTH N`), every edge an `r` record, every vertex a `V`, `F`
/// or `E` location. The coordinates refer to an input surface that the file
/// does not contain: `input` gives it (typically
/// `Integer_coordinates_triangulation<Traits>(mesh).correspondence()` for the
/// mesh the file was computed from; its `input()` and input lengths are used).
/// Written and read back, a triangulation without removed elements has the same
/// vertex, edge and face indices, the same faces (corners and sides from
/// `halfedge(f)`), lengths, normal coordinates, roundabouts of every face side
/// and vertex locations; only the two halfedge indices of an edge may be
/// swapped (the reader numbers `2E` the first side using `E` in the face records).
/// \throws Input_error for malformed content (see `parse_itri()`), missing
///         coordinates, indices outside the input, or coordinates that fail
///         `Integer_coordinates::check_validity()`.
/// \throws Invalid_connectivity, Invalid_geometry as `read_itri()`.
template <class Traits = Filtered_intrinsic_traits>
Itri_file_with_coordinates<Traits> read_itri_with_coordinates(std::istream& is,
                                                              const Integer_coordinates<Traits>& input,
                                                              const std::string& name = "<stream>",
                                                              Geometry_check check = Geometry_check::strict) {
  using FT = typename Traits::FT;
  using Location = Input_location<FT>;
  Itri_contents c = parse_itri(is, name);
  const auto fail = [&](const std::string& what) { throw Input_error("read_itri: " + name + ": " + what); };
  if (c.edges_with_normal_coordinate != c.lengths.size())
    fail("not every 'e' record has a normal coordinate ('e LENGTH N'): the file has no integer coordinates");
  const Delta_complex& in = input.input();
  std::vector<Location> loc;
  loc.reserve(c.vertices.size());
  for (std::size_t v = 0; v < c.vertices.size(); ++v) {
    const Itri_vertex_record& r = c.vertices[v];
    switch (r.kind) {
    case Itri_vertex_record::Kind::input_vertex:
      if (r.index >= in.vertex_capacity()) fail("vertex " + std::to_string(v) + ": input vertex out of range");
      loc.push_back(Location::at_vertex(Vertex_index(size_type(r.index))));
      break;
    case Itri_vertex_record::Kind::face_point:
      if (r.index >= in.face_capacity()) fail("vertex " + std::to_string(v) + ": input face out of range");
      loc.push_back(Location::in_face(Face_index(size_type(r.index)),
                                      {Traits::from_double(r.barycentric[0]), Traits::from_double(r.barycentric[1]),
                                       Traits::from_double(r.barycentric[2])}));
      break;
    case Itri_vertex_record::Kind::edge_point:
      if (r.index >= in.halfedge_capacity()) fail("vertex " + std::to_string(v) + ": input halfedge out of range");
      loc.push_back(Location::on_edge(Halfedge_index(size_type(r.index)), Traits::from_double(r.t)));
      break;
    case Itri_vertex_record::Kind::unknown:
      fail("vertex " + std::to_string(v) + " has no location on the input");
    }
  }
  std::vector<std::int64_t> rb(2 * c.lengths.size(), -1);
  for (const auto& r : c.roundabouts) {
    if (r[0] < 0 || std::size_t(r[0]) >= c.lengths.size()) fail("'r' record of a missing edge " + std::to_string(r[0]));
    rb[2 * std::size_t(r[0])] = r[1];
    rb[2 * std::size_t(r[0]) + 1] = r[2];
  }
  for (std::size_t h = 0; h < rb.size(); ++h)
    if (rb[h] < 0) fail("edge " + std::to_string(h / 2) + " has no 'r' record");
  std::vector<FT> input_lengths;
  input_lengths.reserve(in.edge_capacity());
  for (size_type e = 0; e < in.edge_capacity(); ++e) input_lengths.push_back(input.input_length(Edge_index(e)));
  std::vector<std::int64_t> n = std::move(c.normal_coordinates);
  std::vector<size_type> constrained = std::move(c.constrained_edges);
  Itri_file<Traits> plain = internal::itri::build_itri<Traits>(std::move(c), name, check);
  std::vector<FT> lengths(plain.triangulation.lengths().begin(), plain.triangulation.lengths().end());
  const Delta_complex& dc = plain.triangulation.complex();
  std::vector<std::array<size_type, 3>> fv, fe;
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h0 = dc.halfedge(f), h1 = dc.next(h0), h2 = dc.next(h1);
    fv.push_back({dc.source(h0).idx(), dc.source(h1).idx(), dc.source(h2).idx()});
    fe.push_back({h0.idx() / 2, h1.idx() / 2, h2.idx() / 2});
  }
  Itri_file_with_coordinates<Traits> out{
      Integer_coordinates_triangulation<Traits>(dc.vertex_capacity(), fv, fe, std::move(lengths), check),
      std::move(plain.vertices), plain.ignored_records};
  for (const size_type e : constrained) out.triangulation.set_constrained(Edge_index(e), true);
  try {
    out.triangulation.correspondence().set_state(out.triangulation, in, std::move(input_lengths), std::move(n),
                                                 std::move(rb), {}, std::move(loc));
  } catch (const Invalid_argument& ex) {
    fail(ex.what());
  }
  const std::string v = out.triangulation.correspondence().check_validity(out.triangulation);
  if (!v.empty()) fail("inconsistent integer coordinates: " + v);
  return out;
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads the `.itri` file `path` with integer coordinates; see the stream overload.
template <class Traits = Filtered_intrinsic_traits>
Itri_file_with_coordinates<Traits> read_itri_with_coordinates(const std::string& path,
                                                              const Integer_coordinates<Traits>& input,
                                                              Geometry_check check = Geometry_check::strict) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw Input_error("read_itri: cannot open " + internal::itri::quoted_path(path));
  return read_itri_with_coordinates<Traits>(is, input, internal::itri::quoted_path(path), check);
}

} // namespace IO

using IO::read_itri;
using IO::read_itri_with_coordinates;
using IO::write_itri;

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_IO_ITRI_H
