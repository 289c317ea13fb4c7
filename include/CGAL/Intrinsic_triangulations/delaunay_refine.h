// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_DELAUNAY_REFINE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_DELAUNAY_REFINE_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Refinement_statistics.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Delaunay_refiner.h>
#include <CGAL/Intrinsic_triangulations/internal/odt_smoothing.h>

#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>

/// \file delaunay_refine.h
/// Intrinsic Delaunay refinement (Chew's second algorithm).

namespace CGAL {
namespace Intrinsic_triangulations {

namespace refinement_np {
/// \cond SKIP_IN_MANUAL
struct min_angle_t {};
struct max_circumradius_t {};
struct sizing_function_t {};
struct max_insertions_t {};
struct face_is_bad_t {};
struct odt_iterations_t {};
/// \endcond
} // namespace refinement_np

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// A chain of named parameters for `delaunay_refine()`: CGAL's
/// `Named_function_parameters` with the refinement's own tags. Start a chain
/// with a function of `refinement_parameters` and extend it with the members,
/// e.g. `refinement_parameters::min_angle(30).max_circumradius(0.1)`.
template <class NP = CGAL::parameters::Default_named_parameters>
class Refinement_named_parameters {
public:
  /// The underlying CGAL named parameters.
  using Base = NP;
  /// Wraps `np`.
  explicit Refinement_named_parameters(const NP& np = NP()) : np_(np) {}
  /// The underlying CGAL named parameters.
  const NP& base() const { return np_; }

  /// The minimum angle, in degrees, in (0, 35] (default 25).
  template <class K> auto min_angle(const K& degrees) const { return add<refinement_np::min_angle_t>(degrees); }
  /// The maximum circumradius of a face (default: none).
  template <class K> auto max_circumradius(const K& r) const { return add<refinement_np::max_circumradius_t>(r); }
  /// A sizing function `double(const Tri&, Face_index)`: the maximum circumradius at face `f`.
  template <class K> auto sizing_function(const K& f) const { return add<refinement_np::sizing_function_t>(f); }
  /// The maximum number of vertex insertions (default `20 * n + 100000`).
  template <class K> auto max_insertions(const K& n) const { return add<refinement_np::max_insertions_t>(n); }
  /// A predicate `bool(const Tri&, Face_index)`: faces to refine whatever their angles.
  template <class K> auto face_is_bad(const K& p) const { return add<refinement_np::face_is_bad_t>(p); }
  /// Iterations of optimal Delaunay smoothing of the inserted vertices (default 0).
  template <class K> auto odt_iterations(const K& n) const { return add<refinement_np::odt_iterations_t>(n); }
  /// CGAL's `edge_is_constrained_map`: a readable map `Edge_index -> bool`.
  template <class K> auto edge_is_constrained_map(const K& m) const {
    return add<CGAL::internal_np::edge_is_constrained_t>(m);
  }

private:
  template <class Tag, class K>
  Refinement_named_parameters<CGAL::Named_function_parameters<K, Tag, NP>> add(const K& k) const {
    return Refinement_named_parameters<CGAL::Named_function_parameters<K, Tag, NP>>(
        CGAL::Named_function_parameters<K, Tag, NP>(k, np_));
  }
  NP np_;
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The functions starting a chain of `Refinement_named_parameters`.
namespace refinement_parameters {
/// No parameter: every default.
inline Refinement_named_parameters<> defaults() { return Refinement_named_parameters<>(); }
/// See `Refinement_named_parameters::min_angle()`.
template <class K> auto min_angle(const K& k) { return defaults().min_angle(k); }
/// See `Refinement_named_parameters::max_circumradius()`.
template <class K> auto max_circumradius(const K& k) { return defaults().max_circumradius(k); }
/// See `Refinement_named_parameters::sizing_function()`.
template <class K> auto sizing_function(const K& k) { return defaults().sizing_function(k); }
/// See `Refinement_named_parameters::max_insertions()`.
template <class K> auto max_insertions(const K& k) { return defaults().max_insertions(k); }
/// See `Refinement_named_parameters::face_is_bad()`.
template <class K> auto face_is_bad(const K& k) { return defaults().face_is_bad(k); }
/// See `Refinement_named_parameters::odt_iterations()`.
template <class K> auto odt_iterations(const K& k) { return defaults().odt_iterations(k); }
/// See `Refinement_named_parameters::edge_is_constrained_map()`.
template <class K> auto edge_is_constrained_map(const K& k) { return defaults().edge_is_constrained_map(k); }
} // namespace refinement_parameters

namespace internal {

template <class Tri>
Face_quality_summary face_quality(const Tri& t) {
  Face_quality_summary q;
  const double deg = 180 / std::numbers::pi;
  double min_a = std::numeric_limits<double>::infinity(), max_a = 0, sum_min = 0, below = 0;
  double amin = std::numeric_limits<double>::infinity(), amax = 0, asum = 0, asum2 = 0;
  for (const Face_index f : t.faces()) {
    const Halfedge_index h0 = t.halfedge(f), h1 = t.next(h0), h2 = t.next(h1);
    const double a0 = t.corner_angle(h0), a1 = t.corner_angle(h1), a2 = t.corner_angle(h2);
    const double lo = (std::min)({a0, a1, a2}), hi = (std::max)({a0, a1, a2});
    min_a = (std::min)(min_a, lo);
    max_a = (std::max)(max_a, hi);
    sum_min += lo;
    if (lo * deg < 30) ++below;
    const double area = Tri::Traits_type::to_double(t.face_area(f));
    amin = (std::min)(amin, area);
    amax = (std::max)(amax, area);
    asum += area;
    asum2 += area * area;
    ++q.faces;
  }
  if (q.faces == 0) return q;
  const double n = double(q.faces);
  q.min_angle_deg = min_a * deg;
  q.max_angle_deg = max_a * deg;
  q.mean_min_angle_deg = sum_min / n * deg;
  q.faces_below_30_deg = below / n;
  q.area_ratio = amin > 0 ? amax / amin : std::numeric_limits<double>::infinity();
  const double mean = asum / n;
  q.area_cv = mean > 0 ? std::sqrt((std::max)(asum2 / n - mean * mean, 0.0)) / mean : 0;
  return q;
}

template <class NP>
const auto& unwrap_refinement_parameters(const NP& np) { return np; }
template <class NP>
const auto& unwrap_refinement_parameters(const Refinement_named_parameters<NP>& np) { return np.base(); }

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Intrinsic Delaunay refinement by Chew's second algorithm: inserts vertices
/// into `t` until every face that the guarantee covers has all its angles at
/// least the bound, and satisfies the size criteria; `t` ends as a
/// constrained Delaunay triangulation (boundary and constrained edges kept as
/// segments, split but never flipped).
///
/// Each step takes a bad face (smallest angle first, by buckets of half a
/// degree, largest area first within a bucket) and walks the straight line
/// from its centroid to its circumcenter (`trace_straight_line()`). If a
/// boundary or constrained segment blocks the walk (the circumcenter is not
/// visible from the face: Chew's rule), that segment is split at its midpoint
/// instead, as it is when the circumcenter lies on a segment. Otherwise the
/// circumcenter is inserted (`insert_in_face()`, or `split_edge()` if it lies
/// on an edge) and the triangulation is flipped to Delaunay around it. After each segment split, the
/// inserted vertices strictly inside the segment's diametral circle (found by
/// unfolding the faces around the midpoint, not across segments) are
/// removed, except vertices on segments. Input vertices are never removed.
///
/// **Exemption rule.** A face below the angle bound is left alone (and
/// counted in the statistics by reason) in exactly two cases, the small input
/// angles where no refinement can terminate:
///  - it has a corner at an input vertex whose *sector* at that corner (the
///    angle between the consecutive boundary or constrained edges around the
///    corner, or the whole cone angle of an interior vertex with no such
///    edge) is below 60 degrees (`Refinement_exemption::small_input_angle_corner`);
///  - its shortest side joins two vertices lying on two distinct segments
///    (original boundary or constrained edges, before splitting) that share an
///    input vertex with a sector below 60 degrees, neither of the two being
///    that vertex (`Refinement_exemption::small_input_angle_segments`; this is
///    Shewchuk's rule for small input angles).
///
/// Exempt faces are still refined for size (`max_circumradius`,
/// `sizing_function`) and by the user predicate. With every sector and cone
/// angle at least 60 degrees nothing is exempt, and bounds up to 30 degrees
/// terminate (Chew's bound for his second algorithm); above 30 (up to 35)
/// termination is not guaranteed, the insertion budget then stops it.
///
/// \tparam Tri an `Intrinsic_triangulation` (any traits, any correspondence policy).
/// \param t the triangulation, refined in place; edges marked by
///        `edge_is_constrained_map` become constrained in `t`.
/// \param np `Refinement_named_parameters` (see `refinement_parameters`) or
///        CGAL named parameters (only `edge_is_constrained_map` is read from those):
///   - `min_angle`: degrees, in (0, 35], default 25;
///   - `max_circumradius`: a face with a larger circumradius is bad (default none);
///   - `sizing_function`: `double(const Tri&, Face_index)`, the largest
///     circumradius allowed at a face (default none). It receives the
///     triangulation and the face: with a correspondence policy that knows
///     positions on the input, a position-based sizing is an adapter over it;
///   - `face_is_bad`: `bool(const Tri&, Face_index)`, faces to refine anyway;
///   - `max_insertions`: the budget of vertex insertions (default `20 n + 100000`
///     for `n` vertices); `Refinement_statistics::max_insertions_reached` tells
///     whether it stopped the refinement;
///   - `edge_is_constrained_map`: segments besides the boundary;
///   - `odt_iterations`: iterations of optimal Delaunay smoothing of the
///     inserted vertices after refinement (default 0; see
///     `optimal_Delaunay_smoothing()`).
/// \throws Invalid_argument for an angle outside (0, 35], a NaN or
///         non-positive circumradius bound.
template <class Tri, class NamedParameters = CGAL::parameters::Default_named_parameters>
Refinement_statistics delaunay_refine(Tri& t, const NamedParameters& np = NamedParameters()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  const auto& params = internal::unwrap_refinement_parameters(np);
  using NP = std::remove_cvref_t<decltype(params)>;

  const double angle = choose_parameter(get_parameter(params, refinement_np::min_angle_t()), 25.0);
  if (!(angle > 0) || !(angle <= 35))
    throw Invalid_argument("delaunay_refine: the minimum angle must be in (0, 35] degrees, got " +
                           std::to_string(angle));
  internal::Refinement_settings<Tri> s;
  s.min_angle_rad = angle * std::numbers::pi / 180;
  s.max_circumradius = choose_parameter(get_parameter(params, refinement_np::max_circumradius_t()),
                                        std::numeric_limits<double>::infinity());
  if (std::isnan(s.max_circumradius) || !(s.max_circumradius > 0))
    throw Invalid_argument("delaunay_refine: the maximum circumradius must be positive");
  if constexpr (!is_default_parameter<NP, refinement_np::sizing_function_t>::value)
    s.sizing = get_parameter(params, refinement_np::sizing_function_t());
  if constexpr (!is_default_parameter<NP, refinement_np::face_is_bad_t>::value)
    s.face_is_bad = get_parameter(params, refinement_np::face_is_bad_t());
  const std::size_t default_budget = 20 * std::size_t(t.number_of_vertices()) + 100000;
  s.max_insertions = choose_parameter(get_parameter(params, refinement_np::max_insertions_t()), default_budget);
  const std::size_t odt = choose_parameter(get_parameter(params, refinement_np::odt_iterations_t()), std::size_t(0));
  if constexpr (!is_default_parameter<NP, CGAL::internal_np::edge_is_constrained_t>::value) {
    const auto ecm = get_parameter(params, CGAL::internal_np::edge_is_constrained);
    for (const Edge_index e : t.edges())
      if (get(ecm, e)) t.set_constrained(e, true);
  }

  internal::Delaunay_refiner<Tri> refiner(t, s);
  Refinement_statistics st = refiner.run();
  if (odt > 0) {
    st.before_odt = internal::face_quality(t);
    internal::optimal_Delaunay_smoothing(t, odt, st);
    st.after_odt = internal::face_quality(t);
  }
  st.inserted_vertices = st.circumcenter_insertions + st.segment_splits;

  // Final statistics.
  const double deg = 180 / std::numbers::pi;
  double min_all = std::numeric_limits<double>::infinity(), min_refinable = min_all;
  for (const Face_index f : t.faces()) {
    const auto ev = refiner.evaluate(f);
    min_all = (std::min)(min_all, ev.min_angle);
    if (ev.angle_bad && ev.exemption == Refinement_exemption::small_input_angle_corner)
      ++st.exempt_small_input_angle_corner;
    else if (ev.angle_bad && ev.exemption == Refinement_exemption::small_input_angle_segments)
      ++st.exempt_small_input_angle_segments;
    else
      min_refinable = (std::min)(min_refinable, ev.min_angle);
    if (ev.bad) ++st.bad_faces_left;
  }
  st.min_angle_deg = std::isfinite(min_all) ? min_all * deg : std::numeric_limits<double>::quiet_NaN();
  st.min_angle_refinable_deg =
      std::isfinite(min_refinable) ? min_refinable * deg : std::numeric_limits<double>::quiet_NaN();
  return st;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_DELAUNAY_REFINE_H
