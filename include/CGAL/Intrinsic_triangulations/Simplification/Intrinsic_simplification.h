// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_INTRINSIC_SIMPLIFICATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_INTRINSIC_SIMPLIFICATION_H

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Simplification_policies.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Simplification/Simplifier.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

/// \file Simplification/Intrinsic_simplification.h
/// Intrinsic simplification (after Liu, Gillespie, Chislett, Sharp, Jacobson
/// and Crane 2023, "Surface Simplification using Intrinsic Error Metrics"):
/// original vertices are removed one by one, cheapest first, by flattening
/// them with a discrete conformal change and removing them intrinsically.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// \deprecated The former parameters of `simplify()`, still accepted in place
/// of named parameters: use `parameters::get_cost()`, `parameters::visitor()`,
/// `parameters::constrained_vertices()`, `parameters::restore_Delaunay()`,
/// `parameters::max_newton_iterations()`, `parameters::flattening_tolerance()`
/// (see `Named_parameters`). Not marked `[[deprecated]]`: the package's tests
/// still use it.
/// \tparam Cost a cost: `double operator()(const Context&, Vertex_index) const`
///         (see `Simplification::Curvature_cost`).
/// \tparam Visitor see `Simplification::Default_visitor`.
template <class Cost = Simplification::Curvature_cost, class Visitor = Simplification::Default_visitor>
struct Simplification_parameters {
  /// The cost of removing a vertex (smaller is removed first).
  Cost cost{};
  /// Told of each step.
  Visitor visitor{};
  /// Vertices that are never removed.
  std::vector<Vertex_index> constrained_vertices{};
  /// Restore the intrinsic Delaunay property around each removal by local flips.
  bool restore_Delaunay = true;
  /// The largest number of Newton steps of one flattening.
  int max_newton_iterations = 100;
  /// The flattening stops when the angle sum is within this many radians of its target.
  double flattening_tolerance = 1e-12;
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// Simplifies `t` by removing vertices, cheapest first by the cost (`get_cost`),
/// until `stop(cost, vertices, initial_vertices)` returns true (see
/// `Simplification::Stop_at_vertex_count`, `Simplification::Stop_at_vertex_ratio`,
/// `Simplification::Stop_at_cost`) or no vertex is left to try. The API
/// follows CGAL's `Surface_mesh_simplification::edge_collapse()`.
///
/// Each removal: the vertex is flattened by a discrete conformal change of
/// its one scale factor (`Intrinsic_triangulation::scale_vertex()`: the
/// lengths at the vertex are scaled until its angle sum is 2 pi, or pi on the
/// boundary; the lengths of the outer edges are kept, so its curvature moves
/// to its neighbours and the total curvature is preserved), then
/// `Intrinsic_triangulation::remove_vertex()` flips it to degree three (an
/// ear, or a degree-three straight vertex, on the boundary) and removes it,
/// and local Lawson flips restore the intrinsic Delaunay property. A vertex
/// whose removal is impossible is left in place, counted by reason in the
/// result, and never tried again; the triangulation stays valid (strict
/// triangle inequality in every face). Constrained vertices and removed
/// vertices are never removed. Each removal costs time proportional to the
/// size of the neighbourhood plus a logarithmic queue update per changed
/// neighbour (a 4-ary heap with positions, keys updated in place; buffers
/// allocated once).
///
/// With `Tracked_points` as the correspondence policy, every input vertex
/// keeps its location in the coarse triangulation (see `prolongation_matrix()`).
///
/// Any traits class works; what it decides exactly (see \ref simplification,
/// section Kernels): every predicate goes through `Traits` on the stored
/// lengths, so with exact predicates (`Filtered_intrinsic_traits`,
/// `Exact_intrinsic_traits`) the Delaunay tests of the flips, the strict
/// convexity of a diamond before a flip and the strict triangle inequality of
/// every face a scaling or a removal makes are exact, and the result is
/// Delaunay by the traits' predicate; with `Exact_intrinsic_traits` the new
/// lengths are exact too (flipped diagonals, scaled lengths, joined boundary
/// edges). The flattening is approximate with every traits class: the factor
/// that makes the angle sum exactly `2 pi` solves an equation in arc cosines of
/// the lengths, which `+ - * /` and square roots do not solve, so Newton's
/// method finds it in `double` on `Traits::to_double()` of the lengths (to
/// `flattening_tolerance`), and the lengths at the vertex are multiplied by
/// `Traits::from_double()` of that rounded factor, exactly with the exact
/// traits. Costs, measures and tracked points are `double` with every traits
/// class.
///
/// \param t the triangulation, simplified in place.
/// \param stop the stop predicate.
/// \param np named parameters (a `Named_parameters` chain started by a
///        function of `parameters`, or a plain CGAL object):
///   - `get_cost` (CGAL's name): `double(const Context&, Vertex_index)`, the cost of
///     removing a vertex (default `Simplification::Curvature_cost`);
///   - `visitor` (CGAL's name): told of each step (default
///     `Simplification::Default_visitor`); given by value it is copied, pass
///     `std::ref(v)` to read a stateful visitor afterwards; a visitor with a
///     member `on_progress(const Tri&, const Simplification::Simplification_progress&)`
///     is told the removals so far and the target every 64 vertices;
///   - `constrained_vertices`: a range of `Vertex_index`, never removed (default none);
///   - `restore_Delaunay`: restore the intrinsic Delaunay property around each
///     removal by local flips (default `true`);
///   - `max_newton_iterations`: the largest number of Newton steps of one
///     flattening (default 100);
///   - `flattening_tolerance`: the flattening stops when the angle sum is
///     within this many radians of its target (default `1e-12`).
///
/// The deprecated form `simplify(t, stop, params)` with a
/// `Simplification_parameters` object (taken by forwarding reference: its
/// visitor is the caller's) is still accepted.
///
/// \throws Invalid_argument for bad parameters, a constrained vertex that is
///         not a vertex of `t`, or an invalid `t`.
template <class Traits, class Correspondence, class Stop,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Simplification::SimplificationStopPredicate<Stop> &&
           internal::is_named_function_parameters_v<NamedParameters>
Simplification_result simplify(Intrinsic_triangulation<Traits, Correspondence>& t, const Stop& stop,
                               const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::get_parameter_or;
  using parameters::get_parameter_reference;
  using parameters::is_default_parameter;
  using NP = NamedParameters;
  // A cost or visitor given as std::ref(x) is x itself, any other one a local copy.
  const auto reference_or_copy = [&](auto tag, auto default_value) -> decltype(auto) {
    if constexpr (is_default_parameter<NP, decltype(tag)>::value) return default_value;
    else return get_parameter_reference(np, tag);
  };
  decltype(auto) cost = reference_or_copy(CGAL::internal_np::get_cost_policy, Simplification::Curvature_cost{});
  decltype(auto) visitor = reference_or_copy(CGAL::internal_np::visitor, Simplification::Default_visitor{});
  const auto constrained = get_parameter_or(np, internal_np::constrained_vertices, std::vector<Vertex_index>{});
  internal::Simplification_settings<std::remove_reference_t<decltype(cost)>,
                                    std::remove_reference_t<decltype(visitor)>, decltype(constrained)>
      settings{cost,
               visitor,
               constrained,
               bool(get_parameter_or(np, internal_np::restore_Delaunay, true)),
               int(get_parameter_or(np, internal_np::max_newton_iterations, 100)),
               double(get_parameter_or(np, internal_np::flattening_tolerance, 1e-12))};
  internal::Simplifier<Intrinsic_triangulation<Traits, Correspondence>> s(t);
  return s.run(stop, settings);
}

/// \cond SKIP_IN_MANUAL
// The deprecated form: a Simplification_parameters object (or any object with
// its members), taken by forwarding reference as before.
template <class Traits, class Correspondence, class Stop, class Params>
  requires Simplification::SimplificationStopPredicate<Stop> &&
           (!internal::is_named_function_parameters_v<std::remove_cvref_t<Params>>)
Simplification_result simplify(Intrinsic_triangulation<Traits, Correspondence>& t, const Stop& stop,
                               Params&& params) {
  internal::Simplifier<Intrinsic_triangulation<Traits, Correspondence>> s(t);
  return s.run(stop, params);
}
/// \endcond

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_INTRINSIC_SIMPLIFICATION_H
