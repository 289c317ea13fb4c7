// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COMMON_SUBDIVISION_COMPLEX_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COMMON_SUBDIVISION_COMPLEX_H

/// \file Common_subdivision/Common_subdivision_complex.h
/// The class `Common_subdivision` (the cell complex, its vertices and faces
/// and where they lie) and its element counts. Built by
/// `make_common_subdivision()` (`Common_subdivision.h`, which includes this
/// header); `copy_common_subdivision.h` builds on it.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/common_subdivision_access.h>

#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// Element counts of a common subdivision.
struct Common_subdivision_counts {
  std::size_t vertices = 0;  ///< Vertices: input vertices, inserted vertices and crossings.
  std::size_t edges = 0;     ///< Edges: pieces of intrinsic edges and of input edges (a shared piece once).
  std::size_t faces = 0;     ///< Faces: the regions of the intrinsic faces cut by the input edges.
  /// Equality of all three counts.
  bool operator==(const Common_subdivision_counts&) const = default;
};

template <class Tri> class Common_subdivision;
namespace internal {
template <class Tri, class NamedParameters, class EdgeCrossings>
Common_subdivision<Tri> build_common_subdivision(const Tri&, const NamedParameters&, const EdgeCrossings&);
} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The common subdivision of the input surface and of an intrinsic
/// triangulation `Tri` whose correspondence policy is
/// `Integer_coordinates` or `Signposts`: the cell complex cut out by both edge sets.
///
/// *Vertices* (numbered from 0): first the live intrinsic vertices in index
/// order (the input vertices, then the inserted ones), then the crossings of
/// an input edge with an intrinsic edge, grouped by intrinsic edge in index
/// order and ordered along halfedge `2e` of each. Each vertex knows where it
/// is on the input (`input_location()`) and on the intrinsic triangulation
/// (`intrinsic_location()`).
///
/// *Faces*: the regions into which the input edges cut each intrinsic face,
/// counterclockwise polygons; each lies in one input face
/// (`input_face()`) and one intrinsic face (`intrinsic_face()`), and each of
/// its corners has barycentric coordinates in both (`input_barycentric()`,
/// `intrinsic_barycentric()`), so that both piecewise-linear function spaces
/// are linear on every face.
///
/// Built by `make_common_subdivision()` combinatorially: the arcs of the input
/// edges inside each intrinsic face follow from the face's three normal
/// coordinates; which input edge an arc belongs to, and where crossings lie
/// along both edges, come from the traces of the intrinsic edges, computed
/// once per intrinsic edge, so that the crossing of an input edge and an
/// intrinsic edge is the same vertex seen from both.
///
/// \tparam Tri an `Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>` or a
///         `Signpost_triangulation<Traits>` (with signposts the arcs come from the crossing counts of
///         the traces, see `make_common_subdivision()`).
template <class Tri>
class Common_subdivision {
public:
  /// The length type of the triangulation.
  using FT = typename Tri::FT;
  /// A location on the input surface (see `Surface_point.h`).
  using Input_location = typename internal::Correspondence_access<Tri>::Input_location;

  /// What a vertex of the subdivision is.
  enum class Vertex_kind {
    input_vertex,     ///< an input vertex (also an intrinsic vertex)
    inserted_vertex,  ///< an intrinsic vertex inserted on an input edge or face
    crossing          ///< the crossing point of an input edge and an intrinsic edge
  };

  /// \name Sizes
  /// @{

  /// The number of vertices.
  std::size_t number_of_vertices() const { return kind_.size(); }
  /// The number of faces.
  std::size_t number_of_faces() const { return face_intrinsic_.size(); }
  /// The number of edges (each face side once, a border side once).
  std::size_t number_of_edges() const { return edges_; }
  /// The three counts.
  Common_subdivision_counts counts() const { return {number_of_vertices(), number_of_edges(), number_of_faces()}; }
  /// The input's connectivity (owned by the triangulation's correspondence).
  const Delta_complex& input() const { return *input_; }
  /// The number of intrinsic vertices (the first vertex ids).
  std::size_t number_of_intrinsic_vertices() const { return intrinsic_vertex_of_.size(); }
  /// @}

  /// \name Vertices
  /// @{

  /// The kind of vertex `i`.
  Vertex_kind kind(std::size_t i) const { return kind_[i]; }
  /// The intrinsic vertex that vertex `i` is. \pre `kind(i) != Vertex_kind::crossing`.
  Vertex_index intrinsic_vertex(std::size_t i) const { return intrinsic_vertex_of_[i]; }
  /// The subdivision vertex of intrinsic vertex `v` (or `null_index` if `v` was removed).
  std::size_t vertex_of(Vertex_index v) const { return vertex_id_[v.idx()]; }
  /// The intrinsic edge that crossing `i` lies on. \pre `kind(i) == Vertex_kind::crossing`.
  Edge_index crossing_intrinsic_edge(std::size_t i) const { return crossing_edge_[crossing(i)]; }
  /// The position of crossing `i` among the crossings of its intrinsic edge, along halfedge `2e`.
  std::size_t crossing_rank(std::size_t i) const { return crossing(i) - crossing_offset_[crossing_edge_[crossing(i)].idx()]; }
  /// The input halfedge through crossing `i`, oriented so that it crosses halfedge `2e` of its
  /// intrinsic edge from right to left (it enters `face(2e)`).
  Halfedge_index crossing_input_halfedge(std::size_t i) const { return crossing_input_[crossing(i)]; }
  /// The parameter of crossing `i` along `crossing_input_halfedge(i)`, from its source.
  const FT& crossing_t_input(std::size_t i) const { return t_input_[crossing(i)]; }
  /// The parameter of crossing `i` along halfedge `2e` of its intrinsic edge, from its source.
  const FT& crossing_t_intrinsic(std::size_t i) const { return t_intrinsic_[crossing(i)]; }
  /// The subdivision vertex of the `j`-th crossing along halfedge `2e` of intrinsic edge `e`.
  std::size_t crossing_vertex(Edge_index e, std::size_t j) const {
    return number_of_intrinsic_vertices() + crossing_offset_[e.idx()] + j;
  }
  /// The number of crossings of intrinsic edge `e` (its normal coordinate, or 0 if it is shared).
  std::size_t number_of_crossings(Edge_index e) const {
    return crossing_offset_[e.idx() + 1] - crossing_offset_[e.idx()];
  }
  /// Where vertex `i` is on the input.
  Input_location input_location(std::size_t i) const {
    if (kind_[i] == Vertex_kind::crossing) return access_type::edge_location(crossing_input_[crossing(i)], t_input_[crossing(i)]);
    return vertex_input_location_[i];
  }
  /// The input halfedge that intrinsic edge `e` runs along, oriented like halfedge `2e`,
  /// or a null halfedge if `e` is not shared.
  Halfedge_index shared_input_halfedge(Edge_index e) const { return shared_[e.idx()]; }
  /// The next vertex along the input edge through crossing `i`, in the direction of
  /// `crossing_input_halfedge(i)` (a crossing or an intrinsic vertex).
  std::size_t next_along_input(std::size_t i) const { return next_on_input_[crossing(i)]; }
  /// The previous vertex along the input edge through crossing `i`.
  std::size_t previous_along_input(std::size_t i) const { return prev_on_input_[crossing(i)]; }
  /// @}

  /// \name Faces
  /// @{

  /// The vertices of face `f`, counterclockwise.
  std::span<const std::size_t> face_vertices(std::size_t f) const {
    return {corner_vertex_.data() + face_offset_[f], face_offset_[f + 1] - face_offset_[f]};
  }
  /// The intrinsic face containing face `f`.
  Face_index intrinsic_face(std::size_t f) const { return face_intrinsic_[f]; }
  /// The input face containing face `f`.
  Face_index input_face(std::size_t f) const { return face_input_[f]; }
  /// The barycentric coordinates of the `k`-th corner of face `f` in `intrinsic_face(f)`
  /// (order: `source(halfedge(F))`, `target(halfedge(F))`, `target(next(halfedge(F)))`).
  const std::array<FT, 3>& intrinsic_barycentric(std::size_t f, std::size_t k) const {
    return corner_intrinsic_bary_[face_offset_[f] + k];
  }
  /// The barycentric coordinates of the `k`-th corner of face `f` in `input_face(f)`
  /// (same vertex order, on the input).
  const std::array<FT, 3>& input_barycentric(std::size_t f, std::size_t k) const {
    return corner_input_bary_[face_offset_[f] + k];
  }
  /// The faces of the subdivision inside input face `F`.
  std::span<const std::size_t> faces_in_input_face(Face_index F) const {
    return {faces_by_input_.data() + input_face_offset_[F.idx()],
            input_face_offset_[F.idx() + 1] - input_face_offset_[F.idx()]};
  }
  /// Whether `F` is a face of the intrinsic triangulation the subdivision was made of.
  bool has_intrinsic_face(Face_index F) const {
    return F.is_valid() && std::size_t(F.idx()) + 1 < intrinsic_face_first_.size() &&
           intrinsic_face_first_[F.idx()] != intrinsic_face_first_[F.idx() + 1];
  }
  /// The faces of the subdivision inside intrinsic face `F` (consecutive ids).
  std::pair<std::size_t, std::size_t> faces_in_intrinsic_face(Face_index F) const {
    return {intrinsic_face_first_[F.idx()], intrinsic_face_first_[F.idx() + 1]};
  }
  /// @}

private:
  using access_type = internal::Correspondence_access<Tri>;
  template <class T, class NP, class C>
  friend Common_subdivision<T> internal::build_common_subdivision(const T&, const NP&, const C&);

  std::size_t crossing(std::size_t i) const { return i - intrinsic_vertex_of_.size(); }

  const Delta_complex* input_ = nullptr;
  std::vector<Vertex_kind> kind_;
  std::vector<Vertex_index> intrinsic_vertex_of_;
  std::vector<std::size_t> vertex_id_;
  std::vector<Input_location> vertex_input_location_;  // intrinsic vertices
  std::vector<std::size_t> crossing_offset_;           // by edge index, capacity + 1
  std::vector<Edge_index> crossing_edge_;
  std::vector<Halfedge_index> crossing_input_;
  std::vector<FT> t_input_, t_intrinsic_;
  std::vector<std::size_t> next_on_input_, prev_on_input_;
  std::vector<Halfedge_index> shared_;
  std::vector<std::size_t> face_offset_{0}, corner_vertex_;
  std::vector<std::array<FT, 3>> corner_intrinsic_bary_, corner_input_bary_;
  std::vector<Face_index> face_intrinsic_, face_input_;
  std::vector<std::size_t> intrinsic_face_first_;
  std::vector<std::size_t> input_face_offset_, faces_by_input_;
  std::size_t edges_ = 0;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COMMON_SUBDIVISION_COMPLEX_H
