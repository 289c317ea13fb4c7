// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONCEPTS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONCEPTS_H

#include <CGAL/enum.h>

#include <concepts>

/// \file concepts.h
/// The C++20 concepts of the core: the traits and the correspondence policy.
/// Each checks the syntax of the required members; their meaning, and the
/// optional members, are documented once, in the concept pages of
/// `doc/Concepts/` (the manual's Concepts group). The concepts of the
/// simplification's policies are beside their models, in
/// `Simplification_policies.h`.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConcepts
/// The number traits of an intrinsic triangulation: the length type and every
/// predicate and construction computed from edge lengths (the concept page
/// `IntrinsicTriangulationTraits`).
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
/// A correspondence policy of the triangulation `Tri`: told of every local
/// operation through hooks resolved at compile time (the concept page
/// `CorrespondencePolicy`, which also lists the optional hooks).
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
