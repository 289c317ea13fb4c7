// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_SIMPLIFICATION_POLICIES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_SIMPLIFICATION_POLICIES_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>

/// \file Simplification/Simplification_policies.h
/// The policies of `simplify()`: costs, stop predicates, the visitor, the
/// reasons for which a vertex is skipped, and what a simplification reports.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace Simplification {

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// Why a vertex chosen for removal was left in the triangulation.
enum class Skip_reason : unsigned char {
  loop,               ///< an edge at the vertex is a loop (its neighbourhood is not a simple fan)
  flattening_failed,  ///< no scale factor flattens the vertex while keeping its faces valid
  not_removable,      ///< flips could not bring it to degree three (an ear on the boundary), or the merged face would be degenerate
  last_face           ///< removing it would remove the last face of its component
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// The number of `Skip_reason` values.
inline constexpr std::size_t number_of_skip_reasons = 4;

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// The name of a skip reason, as used in the CLI's JSON (`skipped.loop`, ...).
inline const char* to_string(Skip_reason r) {
  switch (r) {
  case Skip_reason::loop: return "loop";
  case Skip_reason::flattening_failed: return "flattening_failed";
  case Skip_reason::not_removable: return "not_removable";
  case Skip_reason::last_face: return "last_face";
  }
  return "unknown";
}

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// What a cost sees of a candidate vertex `v`: its one ring (through
/// `for_each_neighbor`), and the curvature and area it carries. Each vertex
/// starts with its own angle defect (split into a positive and a negative
/// part) and a third of the area of its faces; when a vertex is removed, its
/// masses are handed to its neighbours (weights proportional to the inverse
/// distances), so a vertex carries the curvature and area of the vertices
/// removed near it: the *memory* of the metric.
struct Vertex_measures {
  double positive_curvature = 0;  ///< Positive angle defect carried (>= 0).
  double negative_curvature = 0;  ///< Magnitude of the negative angle defect carried (>= 0).
  double area = 0;                ///< Area carried.
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// The transport cost of the measures of a vertex onto its neighbours: each
/// neighbour `j` at distance `l_j` receives the fraction
/// `w_j = (1/l_j) / sum_k (1/l_k)`, and moving a mass `m` costs
/// `m * sum_j w_j l_j^2`. `Context` is the simplifier's view (see
/// `simplify()`), which provides `for_each_neighbor(v, fn(l))`.
template <class Context>
double transport_distance_squared(const Context& ctx, Vertex_index v) {
  double inv = 0, weighted = 0;
  ctx.for_each_neighbor(v, [&](double l) {
    inv += 1.0 / l;
    weighted += l;  // (1/l) * l^2
  });
  return inv > 0 ? weighted / inv : 0.0;
}

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// The curvature cost (the default): the transport cost of the positive and
/// of the negative curvature the vertex carries, added (tracked apart, so
/// that nearby positive and negative curvature do not cancel).
struct Curvature_cost {
  /// The cost of removing `v`.
  template <class Context>
  double operator()(const Context& ctx, Vertex_index v) const {
    const Vertex_measures& m = ctx.measures(v);
    return (m.positive_curvature + m.negative_curvature) * transport_distance_squared(ctx, v);
  }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// The area cost: the transport cost of the area the vertex carries,
/// normalized by `4 pi / total area` so that it is comparable with the
/// curvature cost (a sphere carries `4 pi` of either).
struct Area_cost {
  /// The cost of removing `v`.
  template <class Context>
  double operator()(const Context& ctx, Vertex_index v) const {
    return ctx.measures(v).area * (4 * std::numbers::pi / ctx.total_area()) * transport_distance_squared(ctx, v);
  }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// A weighted mixture of two costs: `(1 - w) * first + w * second`.
template <class First = Curvature_cost, class Second = Area_cost>
struct Mixed_cost {
  /// The weight of the second cost, in [0, 1].
  double weight = 0.5;
  /// The first cost.
  First first{};
  /// The second cost.
  Second second{};
  /// Builds the mixture; \throws Invalid_argument unless `0 <= w <= 1`.
  explicit Mixed_cost(double w = 0.5, First a = First{}, Second b = Second{}) : weight(w), first(a), second(b) {
    if (!(w >= 0 && w <= 1)) throw Invalid_argument("Mixed_cost: the weight must be in [0, 1]");
  }
  /// The cost of removing `v`.
  template <class Context>
  double operator()(const Context& ctx, Vertex_index v) const {
    return (1 - weight) * first(ctx, v) + weight * second(ctx, v);
  }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// The error metric of the paper (Liu et al. 2023, section 4), *curvature
/// transport*: each vertex carries, in three channels (positive curvature,
/// magnitude of negative curvature, area), a mass and a tangent vector, the
/// centre of the mass it absorbed, in its angle coordinates. Flattening `v`
/// changes the angle defects of its neighbours; neighbour `j` receives the
/// share `a_j = |dK_j| / sum_k |dK_k|` of each of v's masses, with v's vector
/// turned into j's angle coordinates (parallel transport across the edge) and
/// moved by the position of `v` seen from `j`; j's new vector is the
/// mass-weighted mean of that and its own. The cost of removing `v` is the
/// sum over its neighbours and the channels of the new mass times the length
/// of the new vector. The channels are mixed by the initial masses: the
/// curvature channels start with the angle defect times `1 - area_weight`,
/// the area channel with the vertex's area over the total area times
/// `area_weight` (0: pure curvature, the authors' default). The simplifier
/// keeps these states (and the angle coordinates) only when the cost is this
/// one or derives from it; it cannot be nested in `Mixed_cost`. See
/// \ref simplification.
struct Curvature_transport_cost {
  /// Tells `simplify()` to keep the transport states.
  static constexpr bool uses_curvature_transport = true;
  /// The mixture weight of the area channel, in [0, 1].
  double area_weight = 0;
  /// \throws Invalid_argument unless `0 <= w <= 1`.
  explicit Curvature_transport_cost(double w = 0) : area_weight(w) {
    if (!(w >= 0 && w <= 1)) throw Invalid_argument("Curvature_transport_cost: the area weight must be in [0, 1]");
  }
  /// The cost of removing `v` (infinite if `v` cannot be flattened).
  template <class Context>
  double operator()(const Context& ctx, Vertex_index v) const {
    return ctx.curvature_transport_cost(v);
  }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// Stops when at most `count` vertices are left.
struct Stop_at_vertex_count {
  /// The target number of vertices (at least 1).
  std::size_t count;
  /// \throws Invalid_argument if `count` is 0.
  explicit Stop_at_vertex_count(std::size_t n) : count(n) {
    if (n == 0) throw Invalid_argument("Stop_at_vertex_count: the target must be at least one vertex");
  }
  /// Whether to stop before removing a vertex of cost `cost`.
  bool operator()(double /*cost*/, std::size_t vertices, std::size_t /*initial_vertices*/) const {
    return vertices <= count;
  }
  /// The number of vertices it stops at (for `Simplification_progress::target_vertices`).
  std::size_t target_vertices(std::size_t /*initial_vertices*/) const { return count; }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// Stops when at most `ratio` times the initial number of vertices are left.
struct Stop_at_vertex_ratio {
  /// The ratio, in (0, 1].
  double ratio;
  /// \throws Invalid_argument unless `0 < r <= 1`.
  explicit Stop_at_vertex_ratio(double r) : ratio(r) {
    if (!(r > 0 && r <= 1)) throw Invalid_argument("Stop_at_vertex_ratio: the ratio must be in (0, 1]");
  }
  /// Whether to stop before removing a vertex of cost `cost`.
  bool operator()(double /*cost*/, std::size_t vertices, std::size_t initial_vertices) const {
    return double(vertices) <= ratio * double(initial_vertices);
  }
  /// The number of vertices it stops at (for `Simplification_progress::target_vertices`).
  std::size_t target_vertices(std::size_t initial_vertices) const {
    return std::size_t(std::floor(ratio * double(initial_vertices)));
  }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// Stops when the cheapest vertex costs more than `max_cost`.
struct Stop_at_cost {
  /// The largest cost removed.
  double max_cost;
  /// \throws Invalid_argument if `c` is negative or NaN.
  explicit Stop_at_cost(double c) : max_cost(c) {
    if (!(c >= 0)) throw Invalid_argument("Stop_at_cost: the maximum cost must be nonnegative");
  }
  /// Whether to stop before removing a vertex of cost `cost`.
  bool operator()(double cost, std::size_t /*vertices*/, std::size_t /*initial_vertices*/) const {
    return cost > max_cost;
  }
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// What `simplify()` tells a visitor that has the optional member
/// `on_progress(const Tri&, const Simplification_progress&)`: once after
/// `on_started()`, every 64 vertices taken from the queue, and once before
/// `on_finished()`, where the counts equal those of the returned
/// `Simplification_result`. The counts never decrease.
struct Simplification_progress {
  std::size_t removed_vertices = 0;  ///< vertices removed so far
  std::size_t skipped_vertices = 0;  ///< vertices left in place so far (see `Skip_reason`)
  std::size_t vertices = 0;          ///< vertices now
  std::size_t initial_vertices = 0;  ///< vertices before
  /// The number of vertices the stop predicate stops at, if it has a member
  /// `target_vertices(initial_vertices)` (`Stop_at_vertex_count`,
  /// `Stop_at_vertex_ratio`); else 0 (unknown).
  std::size_t target_vertices = 0;
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// The visitor that does nothing; derive from it and hide the members you
/// need. A visitor may also have `on_progress(const Tri&, const
/// Simplification_progress&)` (optional, not in this class: without it no
/// progress is computed).
struct Default_visitor {
  /// Called once before the first removal.
  template <class Tri> void on_started(const Tri&) {}
  /// Called when `v` is taken from the queue with its cost.
  template <class Tri> void on_selected(const Tri&, Vertex_index, double) {}
  /// Called after `v` was removed.
  template <class Tri> void on_removed(const Tri&, Vertex_index) {}
  /// Called when `v` is skipped, with the reason.
  template <class Tri> void on_skipped(const Tri&, Vertex_index, Skip_reason) {}
  /// Called once at the end.
  template <class Tri> void on_finished(const Tri&) {}
};

/// \ingroup PkgIntrinsicTriangulationsConcepts
/// The cost of removing a vertex, given the simplifier's view `Context` of the
/// triangulation (the concept page `SimplificationCost`).
template <class C, class Context>
concept SimplificationCost = requires(const C& c, const Context& ctx, Vertex_index v) {
  { c(ctx, v) } -> std::convertible_to<double>;
};

/// \ingroup PkgIntrinsicTriangulationsConcepts
/// When `simplify()` stops (the concept page `SimplificationStopPredicate`).
template <class S>
concept SimplificationStopPredicate = requires(const S& s, double cost, std::size_t n) {
  { s(cost, n, n) } -> std::convertible_to<bool>;
};

/// \ingroup PkgIntrinsicTriangulationsConcepts
/// What `simplify()` reports as it goes, for the triangulation `Tri` (the
/// concept page `SimplificationVisitor`).
template <class V, class Tri>
concept SimplificationVisitor = requires(V& vis, const Tri& t, Vertex_index v, double cost, Skip_reason r) {
  { vis.on_started(t) };
  { vis.on_selected(t, v, cost) };
  { vis.on_removed(t, v) };
  { vis.on_skipped(t, v, r) };
  { vis.on_finished(t) };
};

} // namespace Simplification

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// What `simplify()` did.
struct Simplification_result {
  std::size_t initial_vertices = 0;  ///< Vertices before.
  std::size_t vertices = 0;          ///< Vertices after.
  std::size_t removed_vertices = 0;  ///< Vertices removed.
  /// Vertices skipped, by `Simplification::Skip_reason` (each skipped vertex once).
  std::array<std::size_t, Simplification::number_of_skip_reasons> skipped{};
  std::size_t Delaunay_flips = 0;    ///< Flips made to restore the Delaunay property.
  double last_cost = 0;              ///< The cost of the last vertex removed.
  /// The number of skipped vertices.
  std::size_t skipped_vertices() const {
    std::size_t n = 0;
    for (const std::size_t s : skipped) n += s;
    return n;
  }
};
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_SIMPLIFICATION_POLICIES_H
