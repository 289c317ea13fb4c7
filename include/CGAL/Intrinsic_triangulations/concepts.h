// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONCEPTS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONCEPTS_H

#include <CGAL/enum.h>

#include <concepts>

/// \file concepts.h
/// The C++20 concepts of the package. Their documentation in CGAL's form is
/// in `doc/concepts.md`.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConcepts
///
/// The number traits of an intrinsic triangulation: the length type and every
/// predicate and construction computed from edge lengths. See
/// `doc/concepts.md` for the semantics of each member.
template <class T>
concept IntrinsicTriangulationTraits = requires(const typename T::FT& x, double d) {
  typename T::FT;
  { T::name() } -> std::convertible_to<const char*>;
  { T::has_exact_predicates } -> std::convertible_to<bool>;
  { T::has_exact_constructions } -> std::convertible_to<bool>;
  { T::to_double(x) } -> std::convertible_to<double>;
  { T::from_double(d) } -> std::convertible_to<typename T::FT>;
  { T::sqrt(x) } -> std::convertible_to<typename T::FT>;
  { T::area(x, x, x) } -> std::convertible_to<typename T::FT>;
  { T::flipped_length(x, x, x, x, x) } -> std::convertible_to<typename T::FT>;
  { T::delaunay_sign(x, x, x, x, x) } -> std::convertible_to<CGAL::Sign>;
  { T::convex_corner_sign(x, x, x, x, x) } -> std::convertible_to<CGAL::Sign>;
  { T::strict_triangle_inequality(x, x, x) } -> std::convertible_to<bool>;
};

/// \ingroup PkgIntrinsicTriangulationsConcepts
///
/// A correspondence policy: told of every local operation of the
/// triangulation `Tri`, through the hooks below, so that it can keep its own
/// data (integer coordinates, signposts, an operation log) current. The hooks
/// are static in the sense of compile-time dispatch: no virtual call.
///
/// Optional hooks, called only when the policy defines them (detected at
/// compile time, so that older policies stay models):
/// `before_scale_vertex(t, v, factor)` and `after_scale_vertex(t, v, factor)`
/// around `Intrinsic_triangulation::scale_vertex()`,
/// `before_split_edge(t, h, s)` before `Intrinsic_triangulation::split_edge(h, s)`
/// (`h` the halfedge given to it, `s` the parameter along `h` from its source),
/// `after_remove_vertex(t, v, f)` after a vertex removal (`f`: the face now
/// covering the removed vertex's place), and
/// `after_make_flipped_edge_Delaunay(t, e)` at the end of
/// `Intrinsic_triangulation::make_flipped_edge_Delaunay()`.
/// More optional hooks:
/// `before_insert_in_face(t, f, b)` (normalized barycentric coordinates `b`),
/// `before_split_edge(t, h, param)`, `before_remove_vertex_flips(t, v)`, `after_mollify(t)` and
/// `length_on_input(t, e)` (a better length for an edge made by an ill-conditioned flip)
/// (see `doc/Concepts/CorrespondencePolicy.h`).
template <class P, class Tri>
concept CorrespondencePolicy =
    requires(P& p, const Tri& t, typename Tri::Edge_index e, typename Tri::Vertex_index v,
             typename Tri::Face_index f) {
      { p.on_build(t) };
      { p.before_flip(t, e) };
      { p.after_flip(t, e) };
      { p.after_insert_in_face(t, v, f) };
      { p.after_split_edge(t, v, e) };
      { p.before_remove_vertex(t, v) };
    };

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
