// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_NAMED_PARAMETERS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <type_traits>

/// \file Named_parameters.h
/// The package's named parameters: its own tags, the chain `Named_parameters`
/// that adds them (and the CGAL ones the package reads) to a CGAL
/// named-parameter object, the functions in `parameters` that start a chain,
/// and the reader `parameters::get_parameter_or()`.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \cond SKIP_IN_MANUAL
// The tags of the package's options, next to CGAL's (reachable through the
// using-directive, so that `internal_np::vertex_point` still names CGAL's tag
// inside the package). No name of CGAL's list is declared again here.
namespace internal_np {
using namespace CGAL::internal_np;
// Refinement.
enum min_angle_t { min_angle };
enum max_circumradius_t { max_circumradius };
enum sizing_function_t { sizing_function };
enum max_insertions_t { max_insertions };
enum face_is_bad_t { face_is_bad };
enum odt_iterations_t { odt_iterations };
// Simplification.
enum constrained_vertices_t { constrained_vertices };
enum restore_Delaunay_t { restore_Delaunay };
enum max_newton_iterations_t { max_newton_iterations };
enum flattening_tolerance_t { flattening_tolerance };
// Progress of delaunay_refine() and make_common_subdivision().
enum progress_t { progress };
// Heat-method distances.
enum time_step_factor_t { time_step_factor };
enum time_step_edges_t { time_step_edges };
// FlipOut geodesic paths.
enum max_flips_t { max_flips };
enum constrain_path_t { constrain_path };
enum steiner_points_per_edge_t { steiner_points_per_edge };
enum start_paths_t { start_paths };
enum subdivision_rounds_t { subdivision_rounds };
// Discrete conformal maps.
enum angle_tolerance_t { angle_tolerance };
} // namespace internal_np
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// A chain of named parameters: a CGAL `Named_function_parameters` object
/// (it derives from `NP`), so every function taking CGAL named parameters
/// accepts it, whose members add the package's options and the CGAL ones the
/// package reads, and return the longer chain. CGAL's list of named
/// parameters is closed: the members of `CGAL::Named_function_parameters`
/// cannot add the package's options, hence this class. Start a chain with a
/// function of `parameters`, e.g.
/// `parameters::min_angle(30).max_insertions(1000)`, or wrap an existing CGAL
/// object: `Named_parameters<decltype(np)>(np).min_angle(30)`.
///
/// Options of `delaunay_refine()`: `min_angle()`, `max_circumradius()`,
/// `sizing_function()`, `max_insertions()`, `face_is_bad()`,
/// `odt_iterations()`, `edge_is_constrained_map()`. Options of `simplify()`:
/// `get_cost()`, `visitor()`, `constrained_vertices()`, `restore_Delaunay()`,
/// `max_newton_iterations()`, `flattening_tolerance()`. `progress()` is read
/// by `delaunay_refine()` and `make_common_subdivision()`. `Heat_method` reads
/// `time_step_factor()`, `time_step_edges()` and the options of `delaunay_refine()`. The constructors of
/// `Intrinsic_triangulation` read `vertex_point_map()`, `flip_to_Delaunay()`
/// reads `edge_is_constrained_map()`. A function ignores the options it does
/// not read.
///
/// The other members of `CGAL::Named_function_parameters` (CGAL's other
/// names) are inherited: they return a plain CGAL object, which the package's
/// functions still read, but which has no member for the package's options.
///
/// \tparam NP a `CGAL::Named_function_parameters` type.
template <class NP = CGAL::parameters::Default_named_parameters>
class Named_parameters : public NP {
public:
  /// The CGAL named-parameter type this chain is.
  using Base = NP;
  /// Wraps `np`.
  explicit Named_parameters(const NP& np = NP()) : NP(np) {}

  /// \name Options of delaunay_refine()
  /// @{

  /// The minimum angle, in degrees, in (0, 35] (default 25).
  template <class K> auto min_angle(const K& degrees) const { return add<internal_np::min_angle_t>(degrees); }
  /// The maximum circumradius of a face (default: none).
  template <class K> auto max_circumradius(const K& r) const { return add<internal_np::max_circumradius_t>(r); }
  /// A sizing function `double(const Tri&, Face_index)`: the maximum circumradius at face `f`.
  template <class K> auto sizing_function(const K& f) const { return add<internal_np::sizing_function_t>(f); }
  /// The maximum number of vertex insertions (default `20 * n + 100000`).
  template <class K> auto max_insertions(const K& n) const { return add<internal_np::max_insertions_t>(n); }
  /// A predicate `bool(const Tri&, Face_index)`: faces to refine whatever their angles.
  template <class K> auto face_is_bad(const K& p) const { return add<internal_np::face_is_bad_t>(p); }
  /// Iterations of optimal Delaunay smoothing of the inserted vertices (default 0).
  template <class K> auto odt_iterations(const K& n) const { return add<internal_np::odt_iterations_t>(n); }

  /// @}

  /// \name Options of simplify()
  /// @{

  /// CGAL's `get_cost`: the cost of removing a vertex, `double(const Context&, Vertex_index)`
  /// (default `Simplification::Curvature_cost`); pass `std::ref(cost)` to use `cost` itself, not a copy.
  template <class K> auto get_cost(const K& c) const { return add<CGAL::internal_np::get_cost_policy_t>(c); }
  /// CGAL's `visitor`, told of each step (default `Simplification::Default_visitor`); pass
  /// `std::ref(v)` to read a stateful visitor afterwards (a visitor given by value is copied).
  template <class K> auto visitor(const K& v) const { return add<CGAL::internal_np::visitor_t>(v); }
  /// A range of `Vertex_index`: vertices that are never removed (default none).
  template <class K> auto constrained_vertices(const K& r) const { return add<internal_np::constrained_vertices_t>(r); }
  /// Whether to restore the intrinsic Delaunay property around each removal by local flips (default `true`).
  template <class K> auto restore_Delaunay(const K& b) const { return add<internal_np::restore_Delaunay_t>(b); }
  /// The largest number of Newton steps of one flattening (default 100).
  template <class K> auto max_newton_iterations(const K& n) const { return add<internal_np::max_newton_iterations_t>(n); }
  /// The flattening stops when the angle sum is within this many radians of its target (default `1e-12`).
  template <class K> auto flattening_tolerance(const K& x) const { return add<internal_np::flattening_tolerance_t>(x); }

  /// @}

  /// \name Options of Heat_method
  /// @{

  /// The factor `m` of the time step `t = m h^2` (default 1).
  template <class K> auto time_step_factor(const K& m) const { return add<internal_np::time_step_factor_t>(m); }
  /// Which edges' mean length is `h`: a `Time_step_edges` (default `Time_step_edges::input`).
  template <class K> auto time_step_edges(const K& w) const { return add<internal_np::time_step_edges_t>(w); }

  /// @}

  /// \name Options of flip_geodesic_path(), flip_geodesic_loop(), flip_geodesic_network() and flip_geodesic_Bezier_curve()
  /// @{

  /// The largest number of edge flips (default `100 * (number of edges) + 1000`).
  template <class K> auto max_flips(const K& n) const { return add<internal_np::max_flips_t>(n); }
  /// Whether the path's edges stay constrained afterwards (default `true`), so that later flips keep the path.
  template <class K> auto constrain_path(const K& b) const { return add<internal_np::constrain_path_t>(b); }
  /// The Steiner points on an edge of the mean length of the graph whose
  /// shortest path chooses FlipOut's start corridor (default 2; 0: the
  /// shortest edge path; see `flip_geodesic_path()`).
  template <class K> auto steiner_points_per_edge(const K& k) const {
    return add<internal_np::steiner_points_per_edge_t>(k);
  }
  /// How many start paths FlipOut shortens, keeping the shortest geodesic
  /// (default 3; see `flip_geodesic_path()`).
  template <class K> auto start_paths(const K& m) const { return add<internal_np::start_paths_t>(m); }
  /// The rounds of de Casteljau subdivision of `flip_geodesic_Bezier_curve()` (default 4).
  template <class K> auto subdivision_rounds(const K& r) const { return add<internal_np::subdivision_rounds_t>(r); }

  /// @}

  /// \name Options of conformal_equivalence()
  /// @{

  /// Newton's method stops when every prescribed angle sum is met within this many radians (default `1e-12`).
  /// `conformal_equivalence()` also reads `max_newton_iterations()` (default 200) and `progress()`.
  template <class K> auto angle_tolerance(const K& x) const { return add<internal_np::angle_tolerance_t>(x); }

  /// @}

  /// \name Progress of long work
  /// @{

  /// A callback told of the progress of `delaunay_refine()` (called as
  /// `f(const Refinement_progress&)`) and of `make_common_subdivision()`
  /// (`f(const Common_subdivision_progress&)`): once at the start, every few
  /// dozen steps, and once at the end with the totals. Without it no progress
  /// is computed at all. Given by value it is copied; pass `std::ref(f)` to
  /// read a stateful callback afterwards. (`simplify()` reports its progress
  /// to its visitor: `on_progress()`, see `Simplification::Default_visitor`.)
  template <class K> auto progress(const K& f) const { return add<internal_np::progress_t>(f); }

  /// @}

  /// \name CGAL options read by the package
  /// @{

  /// CGAL's `edge_is_constrained_map`: a readable map `Edge_index -> bool`.
  template <class K> auto edge_is_constrained_map(const K& m) const {
    return add<CGAL::internal_np::edge_is_constrained_t>(m);
  }
  /// CGAL's `vertex_point_map`: the points of an input mesh's vertices.
  template <class K> auto vertex_point_map(const K& m) const { return add<CGAL::internal_np::vertex_point_t>(m); }

  /// @}

private:
  template <class Tag, class K>
  Named_parameters<CGAL::Named_function_parameters<K, Tag, NP>> add(const K& k) const {
    using Longer = CGAL::Named_function_parameters<K, Tag, NP>;
    return Named_parameters<Longer>(Longer(k, *this));
  }
};

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The functions starting a chain of `Named_parameters`, one per member, and
/// the reader `get_parameter_or()`. CGAL's own functions of
/// `CGAL::parameters` are reachable here too (a using-directive), so
/// `parameters::default_values()` or `parameters::geom_traits(k)` give CGAL's
/// plain objects.
namespace parameters {
using namespace CGAL::parameters;

/// See `Named_parameters::min_angle()`.
template <class K> auto min_angle(const K& k) { return Named_parameters<>().min_angle(k); }
/// See `Named_parameters::max_circumradius()`.
template <class K> auto max_circumradius(const K& k) { return Named_parameters<>().max_circumradius(k); }
/// See `Named_parameters::sizing_function()`.
template <class K> auto sizing_function(const K& k) { return Named_parameters<>().sizing_function(k); }
/// See `Named_parameters::max_insertions()`.
template <class K> auto max_insertions(const K& k) { return Named_parameters<>().max_insertions(k); }
/// See `Named_parameters::face_is_bad()`.
template <class K> auto face_is_bad(const K& k) { return Named_parameters<>().face_is_bad(k); }
/// See `Named_parameters::odt_iterations()`.
template <class K> auto odt_iterations(const K& k) { return Named_parameters<>().odt_iterations(k); }
/// See `Named_parameters::get_cost()`.
template <class K> auto get_cost(const K& k) { return Named_parameters<>().get_cost(k); }
/// See `Named_parameters::visitor()`.
template <class K> auto visitor(const K& k) { return Named_parameters<>().visitor(k); }
/// See `Named_parameters::constrained_vertices()`.
template <class K> auto constrained_vertices(const K& k) { return Named_parameters<>().constrained_vertices(k); }
/// See `Named_parameters::restore_Delaunay()`.
template <class K> auto restore_Delaunay(const K& k) { return Named_parameters<>().restore_Delaunay(k); }
/// See `Named_parameters::max_newton_iterations()`.
template <class K> auto max_newton_iterations(const K& k) { return Named_parameters<>().max_newton_iterations(k); }
/// See `Named_parameters::flattening_tolerance()`.
template <class K> auto flattening_tolerance(const K& k) { return Named_parameters<>().flattening_tolerance(k); }
/// See `Named_parameters::time_step_factor()`.
template <class K> auto time_step_factor(const K& k) { return Named_parameters<>().time_step_factor(k); }
/// See `Named_parameters::time_step_edges()`.
template <class K> auto time_step_edges(const K& k) { return Named_parameters<>().time_step_edges(k); }
/// See `Named_parameters::max_flips()`.
template <class K> auto max_flips(const K& k) { return Named_parameters<>().max_flips(k); }
/// See `Named_parameters::constrain_path()`.
template <class K> auto constrain_path(const K& k) { return Named_parameters<>().constrain_path(k); }
/// See `Named_parameters::start_paths()`.
template <class K> auto start_paths(const K& m) { return Named_parameters<>().start_paths(m); }
/// See `Named_parameters::subdivision_rounds()`.
template <class K> auto subdivision_rounds(const K& r) { return Named_parameters<>().subdivision_rounds(r); }
/// See `Named_parameters::steiner_points_per_edge()`.
template <class K> auto steiner_points_per_edge(const K& k) {
  return Named_parameters<>().steiner_points_per_edge(k);
}
/// See `Named_parameters::angle_tolerance()`.
template <class K> auto angle_tolerance(const K& k) { return Named_parameters<>().angle_tolerance(k); }
/// See `Named_parameters::progress()`.
template <class K> auto progress(const K& k) { return Named_parameters<>().progress(k); }
/// See `Named_parameters::edge_is_constrained_map()`.
template <class K> auto edge_is_constrained_map(const K& k) { return Named_parameters<>().edge_is_constrained_map(k); }
/// See `Named_parameters::vertex_point_map()`.
template <class K> auto vertex_point_map(const K& k) { return Named_parameters<>().vertex_point_map(k); }

/// The value of the option `tag` in `np`, or `default_value` if `np` does not
/// have it. `np` is a plain CGAL named-parameter object or a
/// `Named_parameters` chain; `tag` a tag of CGAL's list
/// (`CGAL::internal_np::edge_is_constrained`) or of the package's
/// (`Intrinsic_triangulations::internal_np::min_angle`, same name as the
/// option). The value is returned by copy, as the option's own type if given,
/// else as the default's.
template <class NamedParameters, class Tag, class Default>
auto get_parameter_or(const NamedParameters& np, Tag tag, const Default& default_value) {
  if constexpr (is_default_parameter<NamedParameters, Tag>::value) {
    (void)np;
    (void)tag;
    return default_value;
  } else {
    (void)default_value;
    return get_parameter(np, tag);
  }
}

} // namespace parameters

/// \cond SKIP_IN_MANUAL
namespace internal {
// Whether T is a CGAL named-parameter object (a Named_parameters chain is one).
template <class T, class Tag, class Base>
std::true_type is_named_function_parameters_test(const CGAL::Named_function_parameters<T, Tag, Base>*);
std::false_type is_named_function_parameters_test(...);
template <class T>
inline constexpr bool is_named_function_parameters_v =
    decltype(is_named_function_parameters_test(static_cast<const T*>(nullptr)))::value;

// The progress callback when none is given: its type tells the algorithms at
// compile time that nobody listens, so they count nothing.
struct No_progress {
  template <class Report> void operator()(const Report&) const {}
};
template <class P>
inline constexpr bool reports_progress_v = !std::is_same_v<std::remove_cvref_t<P>, No_progress>;
} // namespace internal
/// \endcond

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_NAMED_PARAMETERS_H
