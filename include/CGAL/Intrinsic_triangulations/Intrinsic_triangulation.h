// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTRINSIC_TRIANGULATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTRINSIC_TRIANGULATION_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>
#include <CGAL/Intrinsic_triangulations/concepts.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/Delaunay_flip_guard.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/Lawson_flips.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/glue_faces.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/length_from_input.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/length_checks.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/reduce_vertex_degree.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/build_from_face_graph.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/sqrt_in_place.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

/// \file Intrinsic_triangulation.h
/// The intrinsic triangulation: connectivity, edge lengths, geometry queries
/// and local operations.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// What the constructors require of the input lengths.
enum class Geometry_check {
  /// Every length positive and finite, every face strictly satisfying the
  /// triangle inequality (decided by the traits' exact predicate); otherwise
  /// `Invalid_geometry` is thrown.
  strict,
  /// Lengths positive and finite; faces may violate the triangle inequality.
  /// The caller is expected to call `Intrinsic_triangulation::mollify()`
  /// before anything else.
  allow_degenerate_faces
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// The outcome of `Intrinsic_triangulation::flip()`.
enum class Flip_status {
  flipped,            ///< the edge was flipped
  boundary,           ///< refused: a boundary edge
  constrained,        ///< refused: a constrained edge
  degree_one,         ///< refused: both sides in one face (an endpoint of degree one)
  not_strictly_convex ///< refused: the diamond is not strictly convex
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// A readable description of a `Flip_status`.
inline const char* to_string(Flip_status s) {
  switch (s) {
  case Flip_status::flipped: return "flipped";
  case Flip_status::boundary: return "boundary edge";
  case Flip_status::constrained: return "constrained edge";
  case Flip_status::degree_one: return "an endpoint has degree one";
  case Flip_status::not_strictly_convex: return "the diamond is not strictly convex";
  }
  return "unknown";
}

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// An intrinsic triangulation: a Delta-complex (`Delta_complex`) with a
/// positive length per edge satisfying the triangle inequality in every face.
/// It is built from an input surface (any FaceGraph with a vertex point map,
/// or faces with lengths) and changed by intrinsic flips, vertex insertions,
/// edge splits and vertex removals, which keep the surface's intrinsic
/// geometry (exactly with `Exact_intrinsic_traits`).
///
/// Vertices `0 .. n-1` are the input's vertices in the order of the input's
/// vertex index map; faces are the input's faces in their index order until
/// the first operation.
///
/// \tparam Traits a model of `IntrinsicTriangulationTraits`: the length type
///         and the predicates (default `Filtered_intrinsic_traits`).
/// \tparam Correspondence a model of `CorrespondencePolicy` told of every
///         local operation (default `No_correspondence`).
template <class Traits = Filtered_intrinsic_traits, class Correspondence = No_correspondence>
  requires IntrinsicTriangulationTraits<Traits>
class Intrinsic_triangulation {
public:
  /// \name Types
  /// @{
  using Traits_type = Traits;                   ///< The number traits.
  using Correspondence_type = Correspondence;   ///< The correspondence policy.
  using FT = typename Traits::FT;               ///< The length type.
  using Vertex_index = Intrinsic_triangulations::Vertex_index;      ///< Vertex index.
  using Halfedge_index = Intrinsic_triangulations::Halfedge_index;  ///< Halfedge index.
  using Edge_index = Intrinsic_triangulations::Edge_index;          ///< Edge index.
  using Face_index = Intrinsic_triangulations::Face_index;          ///< Face index.
  using Point_2 = typename Simple_cartesian<FT>::Point_2;           ///< A point of a layout.
  /// @}

  /// \name Creation
  /// @{

  /// Builds the intrinsic triangulation of a triangulated FaceGraph `g`: the
  /// connectivity of `g` and the lengths of its edges between the points of
  /// the vertex point map (2D or 3D points of any CGAL kernel). `g` is only
  /// read; it must be a valid halfedge graph (`CGAL::is_valid_halfedge_graph()`:
  /// its own next, opposite, target and face relations consistent, and the
  /// halfedges around each vertex one cycle), which is not checked again
  /// (the cycles are, when CGAL's preconditions are checked). What a valid
  /// halfedge graph can hold and a triangulation cannot is reported: faces that
  /// are not triangles, isolated vertices, edges in no face, and vertices where
  /// fans of faces meet only at the vertex, joined through the boundary (a
  /// bowtie). Named parameters: `vertex_point_map` (default: the internal
  /// `CGAL::vertex_point` map), `vertex_index_map`, `face_index_map`,
  /// `halfedge_index_map`.
  /// \throws Invalid_connectivity for non-triangle faces, non-manifold
  ///         connectivity or isolated vertices.
  /// \throws Invalid_geometry for NaN or infinite coordinates, zero-length
  ///         edges or (with `Geometry_check::strict`) faces violating the
  ///         strict triangle inequality.
  template <class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
  explicit Intrinsic_triangulation(const FaceGraph& g,
                                   const NamedParameters& np = parameters::default_values(),
                                   Geometry_check check = Geometry_check::strict) {
    auto arrays = internal::read_face_graph<FT>(g, np, [](std::vector<FT>& x) {
      // The double models' sqrt is std::sqrt: the packed form gives the same values.
      if constexpr (std::is_base_of_v<internal::Double_length_constructions, Traits>)
        internal::sqrt_in_place(x.data(), x.size());
      else
        for (FT& v : x) v = Traits::sqrt(v);
    });
    dc_ = Delta_complex::from_checked_halfedges(arrays.number_of_vertices, arrays.number_of_faces,
                                                std::move(arrays.next), std::move(arrays.target),
                                                std::move(arrays.face), std::move(arrays.face_halfedge));
    set_geometry(std::move(arrays.lengths), check);
  }

  /// Builds a Delta-complex from faces `faces[f] = {v0,v1,v2}` (counterclockwise),
  /// their edges `face_edges[f] = {e0,e1,e2}` (`e_k` joins `v_k` and
  /// `v_(k+1)`) and one length per edge. See `Delta_complex` for the gluing rules.
  Intrinsic_triangulation(size_type number_of_vertices, const std::vector<std::array<size_type, 3>>& faces,
                          const std::vector<std::array<size_type, 3>>& face_edges, std::vector<FT> edge_lengths,
                          Geometry_check check = Geometry_check::strict) {
    init(number_of_vertices, faces, face_edges, std::move(edge_lengths), check);
  }

  /// Builds a simplicial triangulation from faces given by vertex indices and
  /// the lengths of their sides: `side_lengths[f][k]` is the length from
  /// `faces[f][k]` to `faces[f][(k+1)%3]`. Faces sharing a vertex pair are
  /// glued there; the two sides of an interior edge must have equal lengths.
  template <class Index, class Length>
  Intrinsic_triangulation(const std::vector<std::array<Index, 3>>& faces,
                          const std::vector<std::array<Length, 3>>& side_lengths,
                          Geometry_check check = Geometry_check::strict) {
    auto g = internal::glue_faces_at_vertex_pairs<FT>(faces, side_lengths, [](const Length& x) { return to_FT(x); });
    init(g.number_of_vertices, g.face_vertices, g.face_edges, std::move(g.lengths), check);
  }

  /// @}

  /// \name Connectivity
  /// @{

  /// The connectivity.
  const Delta_complex& complex() const { return dc_; }
  /// Number of live vertices.
  size_type number_of_vertices() const { return dc_.number_of_vertices(); }
  /// Number of live edges.
  size_type number_of_edges() const { return dc_.number_of_edges(); }
  /// Number of live faces.
  size_type number_of_faces() const { return dc_.number_of_faces(); }
  /// Number of input vertices (the first vertex indices).
  size_type number_of_input_vertices() const { return input_vertices_; }
  /// Whether `v` is an input vertex (not inserted).
  bool is_input_vertex(Vertex_index v) const { return v.idx() < input_vertices_; }
  /// Live vertices.
  auto vertices() const { return dc_.vertices(); }
  /// Live edges.
  auto edges() const { return dc_.edges(); }
  /// Live halfedges.
  auto halfedges() const { return dc_.halfedges(); }
  /// Live faces.
  auto faces() const { return dc_.faces(); }
  /// See `Delta_complex::next()`.
  Halfedge_index next(Halfedge_index h) const { return dc_.next(h); }
  /// See `Delta_complex::prev()`.
  Halfedge_index prev(Halfedge_index h) const { return dc_.prev(h); }
  /// See `Delta_complex::opposite()`.
  static Halfedge_index opposite(Halfedge_index h) { return Delta_complex::opposite(h); }
  /// See `Delta_complex::target()`.
  Vertex_index target(Halfedge_index h) const { return dc_.target(h); }
  /// See `Delta_complex::source()`.
  Vertex_index source(Halfedge_index h) const { return dc_.source(h); }
  /// See `Delta_complex::face()`.
  Face_index face(Halfedge_index h) const { return dc_.face(h); }
  /// The edge of `h`.
  static Edge_index edge(Halfedge_index h) { return Delta_complex::edge(h); }
  /// Halfedge `2e` of `e`.
  static Halfedge_index halfedge(Edge_index e) { return Delta_complex::halfedge(e); }
  /// See `Delta_complex::halfedge(Vertex_index)`.
  Halfedge_index halfedge(Vertex_index v) const { return dc_.halfedge(v); }
  /// See `Delta_complex::halfedge(Face_index)`.
  Halfedge_index halfedge(Face_index f) const { return dc_.halfedge(f); }
  /// Whether `e` is a boundary edge.
  bool is_boundary(Edge_index e) const { return dc_.is_border(e); }
  /// Whether `v` is a boundary vertex.
  bool is_boundary(Vertex_index v) const { return dc_.is_border(v); }
  /// The degree of `v` (a loop counts twice).
  size_type degree(Vertex_index v) const { return dc_.degree(v); }
  /// See `Delta_complex::next_around_target()`.
  Halfedge_index next_around_target(Halfedge_index h) const { return dc_.next_around_target(h); }
  /// See `Delta_complex::halfedges_around_target()`: the halfedges ending at `v`.
  auto halfedges_around_target(Vertex_index v) const { return dc_.halfedges_around_target(v); }
  /// The halfedges ending at `target(h)`, once around from `h`.
  auto halfedges_around_target(Halfedge_index h) const { return dc_.halfedges_around_target(h); }
  /// See `Delta_complex::vertices_around_target()`: the neighbours of `v`.
  auto vertices_around_target(Vertex_index v) const { return dc_.vertices_around_target(v); }
  /// See `Delta_complex::faces_around_target()`: the faces at `v` (null for a border corner).
  auto faces_around_target(Vertex_index v) const { return dc_.faces_around_target(v); }

  /// @}

  /// \name Lengths and constraints
  /// @{

  /// The length of `e`.
  const FT& length(Edge_index e) const { return length_[e.idx()]; }
  /// The length of the edge of `h`.
  const FT& length(Halfedge_index h) const { return length_[h.idx() / 2]; }
  /// All lengths, indexed by edge index (removed edges keep stale values).
  const std::vector<FT>& lengths() const { return length_; }
  /// Whether `e` is constrained (never flipped by `flip_to_Delaunay`).
  bool is_constrained(Edge_index e) const { return constrained_[e.idx()] != 0; }
  /// Marks `e` constrained or not.
  void set_constrained(Edge_index e, bool c) { constrained_[e.idx()] = c ? 1 : 0; }

  /// @}

  /// \name Geometry from lengths
  /// @{

  /// The three side lengths of `f`, starting with `halfedge(f)`.
  std::array<FT, 3> side_lengths(Face_index f) const {
    const Halfedge_index h = halfedge(f);
    return {length(h), length(next(h)), length(prev(h))};
  }
  /// The area of `f` (Kahan's stable formula).
  FT face_area(Face_index f) const {
    const auto l = side_lengths(f);
    return Traits::area(l[0], l[1], l[2]);
  }
  /// The total area.
  double total_area() const {
    double a = 0;
    for (const Face_index f : faces()) a += Traits::to_double(face_area(f));
    return a;
  }
  /// The angle (radians) of the corner of `face(h)` at `target(h)`, between
  /// `h` and `next(h)`. \pre `h` is not a border halfedge.
  double corner_angle(Halfedge_index h) const {
    const Halfedge_index n = next(h);
    return internal::corner_angle(Traits::to_double(length(next(n))), Traits::to_double(length(h)),
                                  Traits::to_double(length(n)));
  }
  /// The angle (radians) opposite `h` in `face(h)`. \pre `h` is not a border halfedge.
  double opposite_angle(Halfedge_index h) const { return corner_angle(next(h)); }
  /// The cotangent of the angle opposite `h` in its face (0 for a border halfedge).
  FT cotan(Halfedge_index h) const {
    if (dc_.is_border(h)) return FT(0);
    const FT& a = length(h);
    const FT& b = length(next(h));
    const FT& c = length(prev(h));
    return (b * b + c * c - a * a) / (FT(4) * Traits::area(a, b, c));
  }
  /// The cotan weight of `e`: half the sum of the cotangents of its opposite angles.
  FT cotan_weight(Edge_index e) const {
    const Halfedge_index h = halfedge(e);
    return (cotan(h) + cotan(opposite(h))) / FT(2);
  }
  /// The sum of the corner angles at `v`.
  double angle_sum(Vertex_index v) const {
    double s = 0;
    for (const Halfedge_index h : halfedges_around_target(v))
      if (!dc_.is_border(h)) s += corner_angle(h);
    return s;
  }
  /// The angle defect: `2 pi - angle_sum(v)` inside, `pi - angle_sum(v)` on the boundary.
  double angle_defect(Vertex_index v) const {
    return (is_boundary(v) ? std::numbers::pi : 2 * std::numbers::pi) - angle_sum(v);
  }
  /// The circumradius of `f`.
  FT circumradius(Face_index f) const {
    const auto l = side_lengths(f);
    return l[0] * l[1] * l[2] / (FT(4) * Traits::area(l[0], l[1], l[2]));
  }
  /// A layout of `f` in the plane, counterclockwise: `source(halfedge(f))` at
  /// the origin, `target(halfedge(f))` on the positive x axis.
  std::array<Point_2, 3> layout_face(Face_index f) const {
    const auto l = side_lengths(f);
    const auto c = internal::face_layout(l[0], l[1], l[2]);
    return {Point_2(c[0].x, c[0].y), Point_2(c[1].x, c[1].y), Point_2(c[2].x, c[2].y)};
  }
  /// A layout of the diamond of interior edge `e`: `source(halfedge(e))` at the
  /// origin, `target(halfedge(e))` on the positive x axis, the apex of
  /// `face(halfedge(e))` above and the apex of the other face below.
  std::array<Point_2, 4> layout_diamond(Edge_index e) const {
    const Halfedge_index h = halfedge(e), t = opposite(h);
    const FT& l = length(h);
    const auto c = internal::diamond_layout(l, length(prev(h)), length(next(h)), length(next(t)), length(prev(t)));
    return {Point_2(c[0].x, c[0].y), Point_2(c[1].x, c[1].y), Point_2(c[2].x, c[2].y), Point_2(c[3].x, c[3].y)};
  }

  /// @}

  /// \name Predicates
  /// @{

  /// Whether `e` is locally Delaunay: the sum of its opposite angles is at
  /// most pi (exactly, with exact-predicate traits). Boundary edges are.
  bool is_Delaunay(Edge_index e) const {
    const Halfedge_index h = halfedge(e), t = opposite(h);
    if (dc_.is_border(h) || dc_.is_border(t)) return true;
    return Traits::delaunay_sign(length(next(h)), length(prev(h)), length(h), length(next(t)), length(prev(t))) !=
           NEGATIVE;
  }
  /// The number of edges that are not locally Delaunay, ignoring constrained edges.
  size_type number_of_non_Delaunay_edges() const {
    size_type n = 0;
    std::vector<unsigned char> acute_opposite;
    internal::scan_candidate_edges(*this, [this](Edge_index e) { return is_constrained(e); },
                                   [&n](Edge_index, bool non_Delaunay) { n += non_Delaunay; }, acute_opposite);
    return n;
  }
  /// Whether every unconstrained edge is locally Delaunay.
  bool is_Delaunay() const { return number_of_non_Delaunay_edges() == 0; }
  /// Whether the diamond of interior edge `e` is strictly convex (both angles
  /// at the ends of `e` below pi), so that a flip keeps positive areas.
  bool is_strictly_convex(Edge_index e) const {
    const Halfedge_index h = halfedge(e), t = opposite(h);
    // Corner at source(h) = A: sides AB, AC(prev h), BC(next h); AD (next t), BD (prev t).
    const FT &ab = length(h), &bc = length(next(h)), &ca = length(prev(h)), &ad = length(next(t)),
             &db = length(prev(t));
    return Traits::convex_corner_sign(ab, ca, bc, ad, db) == POSITIVE &&
           Traits::convex_corner_sign(ab, bc, ca, db, ad) == POSITIVE;
  }
  /// Why `e` cannot be flipped, or `Flip_status::flipped` if it can.
  Flip_status flip_status(Edge_index e) const {
    if (is_boundary(e)) return Flip_status::boundary;
    if (is_constrained(e)) return Flip_status::constrained;
    if (!dc_.is_flippable(e)) return Flip_status::degree_one;
    if (!is_strictly_convex(e)) return Flip_status::not_strictly_convex;
    return Flip_status::flipped;
  }
  /// Whether `flip(e)` would flip.
  bool can_flip(Edge_index e) const { return flip_status(e) == Flip_status::flipped; }

  /// @}

  /// \name Local operations
  /// @{

  /// Flips `e` if it can (see `flip_status()`), else leaves everything
  /// unchanged. Returns what happened.
  Flip_status flip(Edge_index e) {
    const Flip_status s = flip_status(e);
    if (s != Flip_status::flipped) return s;
    flip_unchecked(e);
    return s;
  }

  /// Flips `e` without checking. \pre `can_flip(e)`.
  void flip_unchecked(Edge_index e) { flip_reading_sides(e); }

private:
  // flip_unchecked(e); returns the lengths of the new diamond's sides
  // next(h), prev(h), next(t), prev(t) (h = halfedge(e), t its opposite), as
  // read before the flip.
  std::array<FT, 4> flip_reading_sides(Edge_index e) {
    const Halfedge_index h = halfedge(e), t = opposite(h);
    const FT bc = length(next(h)), ca = length(prev(h)), ad = length(next(t)), db = length(prev(t));
    FT l = Traits::flipped_length(length(h), bc, ca, ad, db);
    if constexpr (std::is_floating_point_v<FT>) l = internal::flipped_length_keeping_triangles<Traits>(l, ca, ad, db, bc);
    const bool ill_conditioned = internal::flip_needs_length_from_input(*this, corr_, e);
    corr_.before_flip(*this, e);
    dc_.flip(e);
    length_[e.idx()] = l;
    corr_.after_flip(*this, e);
    if (ill_conditioned)
      if (const std::optional<FT> m = internal::length_from_input(*this, corr_, e)) length_[e.idx()] = *m;
    return {ca, ad, db, bc};
  }
  // flip_unchecked(e) then make_flipped_edge_Delaunay(e), sides read once (the Lawson engine's).
  // internal::Core_access also flips with a given length (conformal maps: the metric is then not the input's).
  std::array<FT, 4> flip_for_Delaunay(Edge_index e) {
    const std::array<FT, 4> side = flip_reading_sides(e);
    settle_flipped_length(e, side);
    return side;
  }
  friend struct internal::Core_access;

public:
  /// Inserts a vertex at the point of barycentric coordinates `(b0,b1,b2)`
  /// (with respect to `source(halfedge(f))`, `target(halfedge(f))` and the
  /// third corner; normalized here) strictly inside `f`. Returns it.
  /// \throws Invalid_argument if a coordinate is not positive or the new faces
  ///         would violate the triangle inequality.
  Vertex_index insert_in_face(Face_index f, const std::array<FT, 3>& bary) {
    const FT s = bary[0] + bary[1] + bary[2];
    if (!(bary[0] > FT(0) && bary[1] > FT(0) && bary[2] > FT(0)))
      throw Invalid_argument("insert_in_face needs positive barycentric coordinates");
    const std::array<FT, 3> b{bary[0] / s, bary[1] / s, bary[2] / s};
    const Halfedge_index h0 = halfedge(f), h1 = next(h0), h2 = next(h1);
    const std::array<FT, 3> sides{length(h0), length(h1), length(h2)};
    // Distances to the corners source(h0), target(h0), target(h1).
    const std::array<FT, 3> d{distance_from_point(b, 0, sides), distance_from_point(b, 1, sides),
                              distance_from_point(b, 2, sides)};
    for (int k = 0; k < 3; ++k)
      if (!Traits::strict_triangle_inequality(d[k], d[(k + 1) % 3], std::array<FT, 3>{length(h0), length(h1),
                                                                                      length(h2)}[k]))
        throw Invalid_argument("the inserted point is too close to a side of the face");
    if constexpr (requires { corr_.before_insert_in_face(*this, f, b); }) corr_.before_insert_in_face(*this, f, b);
    const Vertex_index v = dc_.insert_in_face(f);
    grow_edge_data();
    // New edges in creation order join v to source(h0), target(h0), target(h1).
    const Halfedge_index out = dc_.halfedge(v);  // (source(h0) -> v), the twin of the first new edge
    const size_type first = edge(out).idx();
    length_[first] = d[0];
    length_[first + 1] = d[1];
    length_[first + 2] = d[2];
    corr_.after_insert_in_face(*this, v, f);
    return v;
  }

  /// Splits the edge of `h` at parameter `t` in (0,1) from `source(h)` to
  /// `target(h)`. Returns the new vertex. A constrained edge stays
  /// constrained in both halves. Correspondence policies that define
  /// `before_split_edge(tri, h, t)` are told before the split (optional hook).
  /// \throws Invalid_argument if `t` is not in (0,1) or both sides of the
  ///         edge are in one face.
  Vertex_index split_edge(Halfedge_index h, const FT& t) {
    if (!(t > FT(0) && t < FT(1))) throw Invalid_argument("split_edge needs a parameter strictly between 0 and 1");
    const Halfedge_index g = opposite(h);
    if (!dc_.is_border(h) && !dc_.is_border(g) && face(h) == face(g))
      throw Invalid_argument("split_edge: both sides of the edge are in one face");
    const FT l = length(h);
    // Distances from the split point to the apices, in each face.
    const auto apex_distance = [&](Halfedge_index side, const FT& s) -> FT {
      // side runs P -> Q with the point at P + s (Q - P); apex R = target(next(side)).
      return distance_from_point(std::array<FT, 3>{FT(1) - s, s, FT(0)}, 2,
                                 {length(side), length(next(side)), length(prev(side))});
    };
    const bool h_interior = !dc_.is_border(h), g_interior = !dc_.is_border(g);
    const FT dh = h_interior ? apex_distance(h, t) : FT(0);
    const FT dg = g_interior ? apex_distance(g, FT(1) - t) : FT(0);
    const bool c = is_constrained(edge(h));
    // The kept halfedge is interior; orient the parameter along it.
    const Halfedge_index kept = h_interior ? h : g;
    const FT tk = h_interior ? t : FT(1) - t;
    // Optional hook: a policy that must lay out the old face(s) needs the halfedge and parameter before the split.
    if constexpr (requires { corr_.before_split_edge(*this, h, t); }) corr_.before_split_edge(*this, h, t);
    const auto [v, cont] = dc_.split_edge(h);
    grow_edge_data();
    length_[edge(kept).idx()] = tk * l;
    length_[cont.idx()] = (FT(1) - tk) * l;
    constrained_[cont.idx()] = c ? 1 : 0;
    // The remaining new edges (one or two) join v to the apices, created after `cont`.
    const FT d_kept = h_interior ? dh : dg, d_other = h_interior ? dg : dh;
    length_[cont.idx() + 1] = d_kept;
    if (h_interior && g_interior) length_[cont.idx() + 2] = d_other;
    corr_.after_split_edge(*this, v, cont);
    return v;
  }

  /// Multiplies the length of every edge at `v` by `factor` (a loop at `v`
  /// by `factor` squared): the discrete conformal change of scale factor
  /// `u = 2 log(factor)` at `v` alone, which changes the angles at `v` and at
  /// its neighbours but no other length. Returns false, with nothing changed,
  /// when a face at `v` would violate the strict triangle inequality.
  /// Correspondence policies that define `before_scale_vertex(t, v, factor)`
  /// and `after_scale_vertex(t, v, factor)` are told (optional hooks).
  /// \throws Invalid_argument if `factor` is not positive and finite.
  bool scale_vertex(Vertex_index v, const FT& factor) {
    if (!(factor > FT(0)) || !std::isfinite(Traits::to_double(factor)))
      throw Invalid_argument("scale_vertex needs a positive finite factor");
    const auto scaled = [&](Halfedge_index g) -> FT {
      const FT& l = length(g);
      const bool at_source = source(g) == v, at_target = target(g) == v;
      if (at_source && at_target) return l * factor * factor;
      return (at_source || at_target) ? l * factor : l;
    };
    for (const Halfedge_index h : halfedges_around_target(v)) {
      if (!dc_.is_border(h)) {
        const Halfedge_index n = next(h), p = next(n);
        if (!Traits::strict_triangle_inequality(scaled(h), scaled(n), scaled(p))) return false;
      }
    }
    if constexpr (requires { corr_.before_scale_vertex(*this, v, factor); }) corr_.before_scale_vertex(*this, v, factor);
    // Each edge at v once: loops are met twice around v, scale them on the first meeting.
    for (const Halfedge_index h : halfedges_around_target(v)) {
      const Edge_index e = edge(h);
      const bool loop = source(h) == v;
      if (!loop || (h.idx() & 1u) == 0) length_[e.idx()] = loop ? length_[e.idx()] * factor * factor
                                                               : length_[e.idx()] * factor;
    }
    if constexpr (requires { corr_.after_scale_vertex(*this, v, factor); }) corr_.after_scale_vertex(*this, v, factor);
    return true;
  }

  /// Removes vertex `v`: flips edges at `v` (legal flips only) until it has
  /// degree three (interior) or two (boundary), then removes it with its
  /// edges, merging its faces. A boundary vertex that no legal flip brings
  /// below degree three (a straight one, angle sum pi, as made by
  /// `split_edge()`: its last flip would need a diamond with a straight
  /// corner) is removed by joining its two boundary edges into one, of their
  /// summed length. Exact for a flat vertex (angle sum 2 pi, or pi
  /// on the boundary, as for inserted vertices); at a cone the surface's
  /// geometry changes (see the simplification package for flattening).
  /// Returns false, with nothing removed but possibly some flips done, when
  /// no legal flip reduces the degree or the merged face would be degenerate.
  bool remove_vertex(Vertex_index v) {
    if constexpr (requires { corr_.before_remove_vertex_flips(*this, v); }) corr_.before_remove_vertex_flips(*this, v);
    const bool boundary = is_boundary(v);
    const size_type target_degree = boundary ? 2 : 3;
    // Flip the spoke whose flip makes the best-shaped new faces (and, at
    // degree four, the best last face), among those whose rounded new length
    // keeps every new face strictly valid: flipping the first flippable spoke
    // can make a face of nearly zero area that the lengths no longer resolve,
    // or leave a straight corner of the link (which can never be cut off) in a
    // flat last triangle.
    const auto best_shaped = [&](Halfedge_index h, size_type degree) -> std::optional<double> {
      const Edge_index e = edge(h);
      if (is_constrained(e) || source(h) == v || !can_flip(e)) return std::nullopt;
      const double q = internal::spoke_flip_quality(*this, h, !boundary && degree == 4);
      if (!(q > 0)) return std::nullopt;
      return q;
    };
    const internal::Degree_reduction r = internal::reduce_vertex_degree(
        *this, v, target_degree, 4 * std::size_t(number_of_edges()) + 1, best_shaped, [](Edge_index) {});
    if (r == internal::Degree_reduction::no_flippable_spoke)
      return boundary && degree(v) == 3 && join_boundary_edges_at(v);
    if (r == internal::Degree_reduction::out_of_flips) return false;
    if (target_degree == 3) {
      if (!dc_.is_removable_degree_3(v)) return false;
      const Halfedge_index in0 = halfedge(v);
      const Halfedge_index s0 = next(next(in0)), s1 = next(next(dc_.next_around_target(in0)));
      const Halfedge_index s2 = next(next(dc_.next_around_target(dc_.next_around_target(in0))));
      if (!Traits::strict_triangle_inequality(length(s0), length(s1), length(s2))) return false;
      corr_.before_remove_vertex(*this, v);
      const Face_index merged = dc_.remove_degree_3_vertex(v);
      notify_after_remove_vertex(v, merged);
    } else {
      if (!dc_.is_removable_ear(v)) return false;
      const Halfedge_index across = opposite(next(opposite(halfedge(v))));  // the ear's inner side, seen from outside
      corr_.before_remove_vertex(*this, v);
      dc_.remove_ear_vertex(v);
      notify_after_remove_vertex(v, face(across));
    }
    return true;
  }

  /// @}

private:
  // Removes the boundary vertex v of degree three (see remove_vertex()).
  bool join_boundary_edges_at(Vertex_index v) {
    if (!dc_.is_removable_boundary_degree_3(v)) return false;
    const Halfedge_index b_in = halfedge(v), b_out = next(b_in);
    const Halfedge_index a1 = next(opposite(b_out));  // v -> w
    const FT joined = length(b_in) + length(b_out);
    if (!Traits::strict_triangle_inequality(joined, length(next(a1)), length(prev(opposite(a1))))) return false;
    corr_.before_remove_vertex(*this, v);
    const Face_index merged = dc_.remove_boundary_degree_3_vertex(v);
    length_[edge(b_in).idx()] = joined;
    notify_after_remove_vertex(v, merged);
    return true;
  }

  // Optional hook: a policy that records operations (to replay them) needs to know of this step.
  void notify_after_make_flipped_edge_Delaunay(Edge_index e) {
    if constexpr (requires { corr_.after_make_flipped_edge_Delaunay(*this, e); })
      corr_.after_make_flipped_edge_Delaunay(*this, e);
    else
      (void)e;
  }

  // Optional hook after a removal: `f` is the face that now covers the removed
  // vertex's place (the merged face, or for an ear the face across its inner
  // side, null if there is none).
  void notify_after_remove_vertex(Vertex_index v, Face_index f) {
    if constexpr (requires { corr_.after_remove_vertex(*this, v, f); }) corr_.after_remove_vertex(*this, v, f);
    else { (void)v; (void)f; }
  }

public:
  /// \name Algorithms
  /// @{

  /// Lawson's algorithm: flips non-Delaunay edges (a queue seeded with every
  /// edge) until every unconstrained edge is locally Delaunay. Constrained
  /// edges (the internal flags, or the `edge_is_constrained_map` named
  /// parameter, a readable map from `Edge_index` to `bool`) and boundary edges
  /// are never flipped. Returns the number of flips.
  /// \pre Every face satisfies the strict triangle inequality (as checked by
  ///      the default `Geometry_check::strict`; after
  ///      `Geometry_check::allow_degenerate_faces`, call `mollify()` first).
  /// \throws Non_termination when the flips exceed a safety bound (possible
  ///         only with inexact predicates).
  template <class NamedParameters = parameters::Default_named_parameters>
  std::size_t flip_to_Delaunay(const NamedParameters& np = parameters::default_values()) {
    using parameters::get_parameter;
    using parameters::is_default_parameter;
    const auto ecm = get_parameter(np, internal_np::edge_is_constrained);
    const auto is_fixed = [&](Edge_index e) -> bool {
      if constexpr (is_default_parameter<NamedParameters, internal_np::edge_is_constrained_t>::value)
        return is_constrained(e);
      else
        return is_constrained(e) || bool(get(ecm, e));
    };
    return internal::flip_every_edge_to_Delaunay(*this, is_fixed);
  }

  /// After a flip made for the Delaunay property, with rounded lengths: if the
  /// rounded new diagonal fails the (exact) Delaunay test although the exact
  /// diagonal would pass it (nearly cocircular diamonds), moves it down by
  /// at most a few units in the last place until it passes. Without this,
  /// both diagonals of a nearly cocircular diamond can fail the test and
  /// Lawson's algorithm would not reach a Delaunay triangulation of the stored
  /// lengths. Exact constructions need no such step. With exact predicates, a
  /// new diamond of two triangles with the same sides `a`, `b` (a rectangle's
  /// halves) needs no test: its length is kept if it is certainly below
  /// `sqrt(a^2 + b^2)`, else, if within 16 epsilon of that, set a few units in
  /// the last place below it (`internal::double_below_hypotenuse`).
  /// \pre `e` was just flipped: no side of its diamond is `e` itself.
  void make_flipped_edge_Delaunay(Edge_index e) {
    if constexpr (!Traits::has_exact_constructions && std::is_same_v<FT, double>) {
      const Halfedge_index h = halfedge(e), t = opposite(h);
      if (!dc_.is_border(h) && !dc_.is_border(t)) {
        const Halfedge_index hn = next(h), hp = prev(h), tn = next(t), tp = prev(t);
        CGAL_precondition(edge(hn) != e && edge(hp) != e && edge(tn) != e && edge(tp) != e);
        return settle_flipped_length(e, {length(hn), length(hp), length(tn), length(tp)});
      }
    }
    notify_after_make_flipped_edge_Delaunay(e);
  }

private:
  // make_flipped_edge_Delaunay(e), given the lengths of the sides next(h),
  // prev(h), next(t), prev(t) of its diamond (h = halfedge(e), t its opposite).
  void settle_flipped_length(Edge_index e, const std::array<FT, 4>& side) {
    if constexpr (!Traits::has_exact_constructions && std::is_same_v<FT, double>)
      length_[e.idx()] = internal::Delaunay_flipped_length<Traits>(length_[e.idx()], side);
    else
      (void)side;
    notify_after_make_flipped_edge_Delaunay(e);
  }

public:
  /// Intrinsic mollification (Sharp & Crane 2020): adds the smallest
  /// `epsilon >= 0` to every length such that every corner has
  /// `l_ij + l_jk - l_ki >= delta`, with `delta = relative_delta * mean length`.
  /// Returns `epsilon` (0 when nothing had to change). An explicit step:
  /// nothing mollifies silently. \throws Invalid_argument if a new length would leave the supported window
  /// (`2^-200 .. 2^200`, see the constructors); the lengths are then unchanged.
  FT mollify(double relative_delta = 1e-5) {
    if (!(relative_delta > 0) || !std::isfinite(relative_delta))
      throw Invalid_argument("mollify needs a positive finite relative delta");
    const FT eps = internal::mollification_epsilon<Traits>(dc_, length_, relative_delta);
    if (eps > FT(0)) {
      if (const Edge_index e = internal::first_edge_of_unsupported_length<Traits>(dc_, length_, eps); e.is_valid())
        throw Invalid_argument("mollify with relative delta " + std::to_string(relative_delta) + ": " +
                               internal::unsupported_length_message(std::to_string(source(halfedge(e)).idx()),
                                   std::to_string(target(halfedge(e)).idx()), Traits::to_double(length(e) + eps)));
      for (const Edge_index e : edges()) length_[e.idx()] = length_[e.idx()] + eps;
    }
    if constexpr (requires { corr_.after_mollify(*this); }) corr_.after_mollify(*this);
    return eps;
  }

  /// @}

  /// \name Validity
  /// @{

  /// Checks connectivity, positive finite lengths and the strict triangle
  /// inequality in every face. Returns an empty string if valid.
  std::string check_validity() const {
    std::string s = dc_.check_validity();
    if (!s.empty()) return s;
    if (const Edge_index e = internal::first_edge_not_positive_finite<Traits>(dc_, length_); e.is_valid())
      return "edge " + std::to_string(e.idx()) + " has a non-positive or non-finite length";
    if (const Face_index f = internal::first_face_violating_triangle_inequality<Traits>(dc_, length_); f.is_valid())
      return "face " + std::to_string(f.idx()) + " violates the strict triangle inequality";
    return {};
  }
  /// Whether `check_validity()` is empty.
  bool is_valid() const { return check_validity().empty(); }

  /// @}

  /// The correspondence policy.
  const Correspondence& correspondence() const { return corr_; }
  /// The correspondence policy.
  Correspondence& correspondence() { return corr_; }

private:
  template <class L>
  static FT to_FT(const L& x) {
    if constexpr (std::is_same_v<L, FT>) return x;
    else return internal::coordinate_to<FT>(x);
  }

  // Distance from the point of normalized barycentric coordinates b to corner k of a face
  // whose sides are l = {|c0c1|, |c1c2|, |c2c0|}. In floating point, from a layout of
  // the face (its height from the stable area formula): the barycentric form of the
  // squared distance cancels catastrophically in flat faces (a point on a long side
  // near a low apex), the layout loses only about eps * (longest side). Exact number
  // types keep the barycentric form, whose expression has no nested square root.
  static FT distance_from_point(const std::array<FT, 3>& b, int k, const std::array<FT, 3>& l) {
    if constexpr (std::is_floating_point_v<FT>) {
      const internal::Vector_2<FT> c2 = internal::apex_above_base(l[0], l[2], l[1]);
      const FT x = b[1] * l[0] + b[2] * c2.x, y = b[2] * c2.y;
      const FT cx = k == 0 ? FT(0) : (k == 1 ? l[0] : c2.x), cy = k == 2 ? c2.y : FT(0);
      const FT dx = x - cx, dy = y - cy;
      return Traits::sqrt(dx * dx + dy * dy);
    } else {
      std::array<FT, 3> u = b;  // displacement from corner k, components sum to zero
      u[k] = u[k] - FT(1);
      const FT d2 = -(l[0] * l[0] * u[0] * u[1] + l[1] * l[1] * u[1] * u[2] + l[2] * l[2] * u[2] * u[0]);
      return Traits::sqrt(d2 > FT(0) ? d2 : FT(0));
    }
  }

  void grow_edge_data() {
    length_.resize(dc_.edge_capacity(), FT(0));
    constrained_.resize(dc_.edge_capacity(), 0);
  }

  void init(size_type nv, const std::vector<std::array<size_type, 3>>& face_vertices,
            const std::vector<std::array<size_type, 3>>& face_edges, std::vector<FT> lengths, Geometry_check check) {
    if (lengths.size() >= null_index / 2) throw Invalid_argument("too many edges");
    dc_ = Delta_complex(nv, face_vertices, face_edges, static_cast<size_type>(lengths.size()));
    set_geometry(std::move(lengths), check);
  }

  // Installs the lengths on the built connectivity and validates them.
  void set_geometry(std::vector<FT> lengths, Geometry_check check) {
    if (lengths.size() != dc_.edge_capacity()) throw Invalid_argument("one length per edge is needed");
    length_ = std::move(lengths);
    constrained_.assign(length_.size(), 0);
    input_vertices_ = dc_.vertex_capacity();
    // Every edge is a side of a face: the double models' face pass certifies
    // the whole geometry at once; only where it does not are the faces, then
    // the edges, checked one by one (to name the first bad one).
    if (internal::every_face_certainly_strict<Traits>(dc_, length_)) return corr_.on_build(*this);
    if (check == Geometry_check::strict) {
      const Face_index bad = internal::first_face_violating_triangle_inequality<Traits>(dc_, length_);
      if (bad.is_valid()) {
        require_supported_lengths();
        const Halfedge_index h = halfedge(bad);
        throw Invalid_geometry("face " + std::to_string(bad.idx()) + " (vertices " + std::to_string(source(h).idx()) +
                               ", " + std::to_string(target(h).idx()) + ", " + std::to_string(target(next(h)).idx()) +
                               ") is degenerate: its lengths violate the strict triangle inequality");
      }
    }
    require_supported_lengths();
    corr_.on_build(*this);
  }

  // Positive, finite and in the window of internal::is_supported_length.
  void require_supported_lengths() const {
    const Edge_index e = internal::first_edge_of_unsupported_length<Traits>(dc_, length_);
    if (!e.is_valid()) return;
    throw Invalid_geometry(internal::unsupported_length_message(std::to_string(source(halfedge(e)).idx()),
                                                                std::to_string(target(halfedge(e)).idx()),
                                                                Traits::to_double(length(e))));
  }

  Delta_complex dc_;
  std::vector<FT> length_;
  std::vector<unsigned char> constrained_;
  size_type input_vertices_ = 0;
  Correspondence corr_;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTRINSIC_TRIANGULATION_H
