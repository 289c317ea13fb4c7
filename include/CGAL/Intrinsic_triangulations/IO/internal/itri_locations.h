// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_LOCATIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_LOCATIONS_H

// Between the input locations of a correspondence (indices of the input
// Delta-complex, barycentric coordinates in the rotation of its halfedge(f))
// and the `v` records of version 2, which name input vertices and faces in the
// reference's own numbering and order (doc/itri_format.md).

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/itri_records.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <cstddef>
#include <span>
#include <string>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {
namespace itri {

// The corners of input face f in the order of its halfedge(f).
inline std::array<Vertex_index, 3> face_corners(const Delta_complex& in, Face_index f) {
  const Halfedge_index h0 = in.halfedge(f), h1 = in.next(h0);
  return {in.source(h0), in.target(h0), in.target(h1)};
}

// The corner (0, 1 or 2 in the order of halfedge(f)) that the reference lists
// first: 0 without a map. Throws `Error` (with `what` in the message) if the
// map does not name a corner of f.
template <class Error>
int first_corner(const Delta_complex& in, Face_index f, std::span<const std::size_t> first_vertex,
                 const std::string& what) {
  if (first_vertex.empty()) return 0;
  if (f.idx() >= first_vertex.size())
    throw Error(what + ": the face order map has no entry for input face " + std::to_string(f.idx()));
  const std::array<Vertex_index, 3> c = face_corners(in, f);
  for (int r = 0; r < 3; ++r)
    if (c[r].idx() == first_vertex[f.idx()]) return r;
  throw Error(what + ": the face order map names vertex " + std::to_string(first_vertex[f.idx()]) +
              ", not a corner of input face " + std::to_string(f.idx()));
}

// The version-2 record of an input location.
template <class FT, class To_double>
Itri_vertex_record record_of_location(const Delta_complex& in, const Surface_point<FT>& l,
                                      std::span<const std::size_t> vertex_map,
                                      std::span<const std::size_t> face_first_vertex, To_double to_double) {
  const auto file_vertex = [&](Vertex_index v) -> std::size_t {
    if (vertex_map.empty()) return v.idx();
    if (v.idx() >= vertex_map.size())
      throw Invalid_argument("write_itri: the input vertex mapping has no entry for input vertex " +
                             std::to_string(v.idx()));
    return vertex_map[v.idx()];
  };
  if (l.is_face()) {
    const int r = first_corner<Invalid_argument>(in, l.face, face_first_vertex, "write_itri");
    return Itri_vertex_record::face_point(l.face.idx(), {to_double(l.barycentric[r]),
                                                         to_double(l.barycentric[(r + 1) % 3]),
                                                         to_double(l.barycentric[(r + 2) % 3])});
  }
  if (l.is_edge())
    return Itri_vertex_record::edge_point(file_vertex(in.source(l.halfedge)), file_vertex(in.target(l.halfedge)),
                                          to_double(l.t));
  return Itri_vertex_record::input_vertex(file_vertex(l.vertex));
}

// The input location of a record of version `version`, in the numbering of
// the input Delta-complex `in` (vertex and face indices are taken as its own;
// `face_first_vertex` as for the writer). Throws Input_error naming vertex `v`.
template <class Traits>
Surface_point<typename Traits::FT> location_of_record(const Delta_complex& in, const Itri_vertex_record& r,
                                                      unsigned version, std::span<const std::size_t> face_first_vertex,
                                                      std::size_t v, const std::string& name) {
  using Location = Surface_point<typename Traits::FT>;
  const std::string where = "read_itri: " + name + ": vertex " + std::to_string(v);
  const auto fail = [&](const std::string& what) -> Location { throw Input_error(where + ": " + what); };
  switch (r.kind) {
  case Itri_vertex_record::Kind::input_vertex:
    if (r.index >= in.vertex_capacity()) return fail("input vertex out of range");
    return Location::at_vertex(Vertex_index(size_type(r.index)));
  case Itri_vertex_record::Kind::face_point: {
    if (r.index >= in.face_capacity()) return fail("input face out of range");
    const Face_index f(size_type(r.index));
    const int k = version >= 2 ? first_corner<Input_error>(in, f, face_first_vertex, where) : 0;
    std::array<typename Traits::FT, 3> b;
    for (int i = 0; i < 3; ++i) b[(k + i) % 3] = Traits::from_double(r.barycentric[i]);
    return Location::in_face(f, b);
  }
  case Itri_vertex_record::Kind::halfedge_point:
    if (r.index >= in.halfedge_capacity()) return fail("input halfedge out of range");
    return Location::on_edge(Halfedge_index(size_type(r.index)), Traits::from_double(r.t));
  case Itri_vertex_record::Kind::edge_point: {
    if (r.index >= in.vertex_capacity() || r.second_index >= in.vertex_capacity())
      return fail("input vertex out of range");
    const Vertex_index i(size_type(r.index)), j(size_type(r.second_index));
    for (const Halfedge_index h : in.halfedges_around_target(j)) {
      if (in.source(h) != i) continue;
      // The correspondence locates points of a boundary edge on its interior halfedge.
      if (in.is_border(h)) return Location::on_edge(Delta_complex::opposite(h), Traits::from_double(1 - r.t));
      return Location::on_edge(h, Traits::from_double(r.t));
    }
    return fail("no input edge joins vertices " + std::to_string(r.index) + " and " + std::to_string(r.second_index));
  }
  case Itri_vertex_record::Kind::unknown:
    break;
  }
  return fail("no location on the input");
}

} // namespace itri
} // namespace internal
} // namespace IO
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_ITRI_LOCATIONS_H
