// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_RECORDS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_RECORDS_H

// The records of an `.itri` file as values (part of the API of IO/itri.h,
// which includes this header; kept apart so that the parser can use them).

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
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
    /// vertices in the order the input lists them (version 2; in version 1,
    /// the order of the input Delta-complex's `halfedge(f)`).
    face_point,
    /// `v E i j t` (version 2): the vertex is the point of the input edge
    /// between input vertices `index` (i) and `second_index` (j) at parameter
    /// `t` from `i`.
    edge_point,
    /// `v E h t` of a version-1 file: the point of the input halfedge `index`
    /// (the numbering of the input Delta-complex) at parameter `t` from its
    /// source. Read only; `write_itri()` refuses it.
    halfedge_point,
    /// `v U`: the location is not known (no correspondence was tracked), or
    /// the record uses a location kind this reader does not know (then
    /// `kind_token` holds it).
    unknown
  };

  Kind kind = Kind::unknown;  ///< The kind of location.
  /// The input vertex (`input_vertex`), the input face (`face_point`), the
  /// first end `i` (`edge_point`) or the input halfedge (`halfedge_point`); 0 otherwise.
  std::size_t index = 0;
  /// The second end `j` of the input edge (`edge_point` only); 0 otherwise.
  std::size_t second_index = 0;
  /// Barycentric coordinates in the input face (`Kind::face_point` only).
  std::array<double, 3> barycentric{0, 0, 0};
  /// The parameter along the input edge from `index` (`edge_point`), or along
  /// the halfedge from its source (`halfedge_point`).
  double t = 0;
  /// The location token as read (`"V"`, `"F"`, `"E"`, `"U"` or an unknown token); empty when built by hand.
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
  /// A record `v E i j t` (version 2).
  static Itri_vertex_record edge_point(std::size_t i, std::size_t j, double t) {
    Itri_vertex_record r;
    r.kind = Kind::edge_point;
    r.index = i;
    r.second_index = j;
    r.t = t;
    return r;
  }
  /// A record `v E h t` of a version-1 file.
  static Itri_vertex_record halfedge_point(std::size_t h, double t) {
    Itri_vertex_record r;
    r.kind = Kind::halfedge_point;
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
    if (a.kind == Kind::edge_point) return a.index == b.index && a.second_index == b.second_index && a.t == b.t;
    if (a.kind == Kind::halfedge_point) return a.index == b.index && a.t == b.t;
    return true;
  }
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// The raw content of an `.itri` file, as parsed by `parse_itri()`: no
/// triangulation is built, nothing beyond the syntax and the index ranges is checked.
struct Itri_contents {
  unsigned version = 2;                                    ///< The version of the header (1 or 2).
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
  /// The version of the file's header (1 or 2): it tells how to read `v F` and `v E` records.
  unsigned version = 2;
};

} // namespace IO
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_RECORDS_H
