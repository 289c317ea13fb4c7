// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_ITRI_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_ITRI_H

/// \file itri.h
/// Writing and reading intrinsic triangulations in the `.itri` text format.
///
/// The format is specified in `doc/itri_format.md`. In short: a header line
/// `itri 2`, then one `v` record per vertex (where it lies on the input
/// surface, in the input's own vertex and face numbering), one `e LENGTH`
/// record per edge and one `f v0 v1 v2 e0 e1 e2` record per face, all 0-based;
/// comment lines start with `#`; readers ignore unknown record types and extra
/// fields. Version-1 files (`itri 1`) are still read, with their meaning.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/itri_locations.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/itri_parser.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/itri_records.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {

/// \ingroup PkgIntrinsicTriangulationsIO
/// Options of `write_itri()`.
struct Itri_write_options {
  /// If not empty, input vertex `i` of the triangulation is written as
  /// `v V input_vertex_to_file_vertex[i]` (and so in `v E i j t` records):
  /// pass `Read_report::vertex_to_file_vertex` so that the indices refer to the
  /// vertices of the file the input mesh was read from. It must then have at
  /// least `number_of_input_vertices()` entries. If empty, `v V i`.
  std::span<const std::size_t> input_vertex_to_file_vertex{};

  /// The vertex order the barycentric coordinates of `v F f b0 b1 b2` records
  /// refer to. If not empty, `input_face_first_vertex[f]` is the input vertex
  /// (the triangulation's numbering, before `input_vertex_to_file_vertex`) that
  /// the reference lists first for input face `f`, the others following in the
  /// face's orientation; it must have an entry per input face, a corner of that
  /// face. For a mesh read by `read_surface_mesh()`, the file's first vertex of
  /// face `f` is `target(halfedge(f))` (see `file_order_first_vertices()`). If
  /// empty, the order of the input Delta-complex: `source(halfedge(f))`,
  /// `target(halfedge(f))`, `target(next(halfedge(f)))`.
  std::span<const std::size_t> input_face_first_vertex{};

  /// The location of an inserted vertex (index `>= number_of_input_vertices()`),
  /// given the vertex's index in the triangulation (before renumbering). If
  /// empty, or if it returns a record of kind `Kind::unknown`, the vertex is
  /// written `v U`. Indices and barycentric coordinates are written as
  /// returned: the callback chooses the numbering and the corner order (the
  /// two spans above are not applied to them).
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
/// The first vertex of each face of `g` in the order of the file it was read
/// from, for `Itri_write_options::input_face_first_vertex`: `read_surface_mesh()`
/// (like a loop of `CGAL::Euler::add_face`) makes `halfedge(f)` the side that
/// ends at the face's first listed vertex, so this is `target(halfedge(f))` of
/// every face, by the graph's vertex and face indices (those the triangulation
/// built from `g` uses).
template <class FaceGraph>
std::vector<std::size_t> file_order_first_vertices(const FaceGraph& g) {
  const auto vim = CGAL::get_initialized_vertex_index_map(g);
  const auto fim = CGAL::get_initialized_face_index_map(g);
  std::vector<std::size_t> first(num_faces(g));
  for (const auto f : faces(g)) first[std::size_t(get(fim, f))] = std::size_t(get(vim, target(halfedge(f, g), g)));
  return first;
}

/// \ingroup PkgIntrinsicTriangulationsIO
/// Writes `tr` to `os` in the `.itri` format, version 2 (`doc/itri_format.md`).
///
/// Live elements are numbered compactly in index order: if `tr` has removed
/// elements, the `i`-th live vertex, edge and face are written as vertex,
/// edge and face `i`. A vertex of index below `number_of_input_vertices()` is
/// written `v V i` with its input index `i` (mapped through
/// `opts.input_vertex_to_file_vertex` when given); an inserted vertex as
/// given by `opts.inserted_vertex_location`, else, with a correspondence that
/// locates vertices on the input (`Integer_coordinates`), at its location:
/// `v F f b0 b1 b2` with the barycentric coordinates in the order of
/// `opts.input_face_first_vertex`, `v E i j t` with `i` and `j` the ends of the
/// input edge mapped as `v V` records; else `v U`. Each face is written
/// from `halfedge(f)`: `v0 = source(halfedge(f))`, `v1 = target(halfedge(f))`,
/// `v2` the third corner, `e_k` the edge from `v_k` to `v_(k+1 mod 3)`.
/// Lengths are converted to `double` (`Traits::to_double`) and written with at
/// most 17 significant digits, which reads back as the same `double`.
///
/// \throws Invalid_argument if `opts.input_vertex_to_file_vertex` is not empty
///         but too short, `opts.input_face_first_vertex` is not empty but does
///         not name a corner of a face that a location uses, a location has a
///         non-finite barycentric coordinate, or the callback returns a
///         version-1 `halfedge_point`.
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

  buf += "itri 2\n";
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
      r = internal::itri::record_of_location(tr.correspondence().input(), tr.correspondence().vertex_location(v),
                                             opts.input_vertex_to_file_vertex, opts.input_face_first_vertex,
                                             [](const auto& x) { return Traits::to_double(x); });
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
    case Kind::halfedge_point:
      throw Invalid_argument("write_itri: vertex " + std::to_string(v.idx()) +
                             " has a version-1 halfedge location; give the edge's ends (edge_point(i, j, t))");
    case Kind::edge_point:
      buf += "v E ";
      internal::itri::append_uint(buf, r.index);
      buf += ' ';
      internal::itri::append_uint(buf, r.second_index);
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
  /// The version of the file's header (1 or 2).
  unsigned version = 2;
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads an intrinsic triangulation with its integer coordinates from an
/// `.itri` stream written by `write_itri()` for an
/// `Integer_coordinates_triangulation`: every `e` record has its normal
/// coordinate (`e LENGTH N`), every edge an `r` record, every vertex a `V`, `F`
/// or `E` location (read with the meaning of the file's version: in version
/// 2, `V` and `E` name vertices of `input` (so a file written with a
/// `input_vertex_to_file_vertex` that is not the identity does not read back
/// here), `F` records have their
/// barycentric coordinates in the order of `input_face_first_vertex`, as for
/// `Itri_write_options`; in version 1, `E` names a halfedge of `input` and `F`
/// records are in the order of its `halfedge(f)`). The coordinates refer to an input surface that the file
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
                                                              Geometry_check check = Geometry_check::strict,
                                                              std::span<const std::size_t> input_face_first_vertex = {}) {
  using FT = typename Traits::FT;
  using Location = Input_location<FT>;
  Itri_contents c = parse_itri(is, name);
  const auto fail = [&](const std::string& what) { throw Input_error("read_itri: " + name + ": " + what); };
  if (c.edges_with_normal_coordinate != c.lengths.size())
    fail("not every 'e' record has a normal coordinate ('e LENGTH N'): the file has no integer coordinates");
  const Delta_complex& in = input.input();
  std::vector<Location> loc;
  loc.reserve(c.vertices.size());
  for (std::size_t v = 0; v < c.vertices.size(); ++v)
    loc.push_back(internal::itri::location_of_record<Traits>(in, c.vertices[v], c.version, input_face_first_vertex,
                                                             v, name));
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
      std::move(plain.vertices), plain.ignored_records, plain.version};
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
                                                              Geometry_check check = Geometry_check::strict,
                                                              std::span<const std::size_t> input_face_first_vertex = {}) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw Input_error("read_itri: cannot open " + internal::itri::quoted_path(path));
  return read_itri_with_coordinates<Traits>(is, input, internal::itri::quoted_path(path), check,
                                            input_face_first_vertex);
}

} // namespace IO

using IO::file_order_first_vertices;
using IO::read_itri;
using IO::read_itri_with_coordinates;
using IO::write_itri;

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_IO_ITRI_H
