// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_REFINEMENT_DELAUNAY_REFINE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_REFINEMENT_DELAUNAY_REFINE_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/Refinement/Refinement_statistics.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Refinement/Delaunay_refiner.h>
#include <CGAL/Intrinsic_triangulations/internal/Refinement/odt_smoothing.h>


#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>

/// \file Refinement/delaunay_refine.h
/// Intrinsic Delaunay refinement (Chew's second algorithm).

namespace CGAL {
namespace Intrinsic_triangulations {

/// \cond SKIP_IN_MANUAL
// The former tags of the refinement's options, now those of Named_parameters.h.
namespace refinement_np {
using min_angle_t [[deprecated("use Intrinsic_triangulations::internal_np::min_angle_t")]] = internal_np::min_angle_t;
using max_circumradius_t [[deprecated("use Intrinsic_triangulations::internal_np::max_circumradius_t")]] =
    internal_np::max_circumradius_t;
using sizing_function_t [[deprecated("use Intrinsic_triangulations::internal_np::sizing_function_t")]] =
    internal_np::sizing_function_t;
using max_insertions_t [[deprecated("use Intrinsic_triangulations::internal_np::max_insertions_t")]] =
    internal_np::max_insertions_t;
using face_is_bad_t [[deprecated("use Intrinsic_triangulations::internal_np::face_is_bad_t")]] =
    internal_np::face_is_bad_t;
using odt_iterations_t [[deprecated("use Intrinsic_triangulations::internal_np::odt_iterations_t")]] =
    internal_np::odt_iterations_t;
} // namespace refinement_np
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// \deprecated The former name of the chain of named parameters of
/// `delaunay_refine()`: use `Named_parameters`.
template <class NP = CGAL::parameters::Default_named_parameters>
using Refinement_named_parameters [[deprecated("use CGAL::Intrinsic_triangulations::Named_parameters")]] =
    Named_parameters<NP>;

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// \deprecated The former functions starting a chain of named parameters of
/// `delaunay_refine()`: use those of `parameters`, which they are
/// (`refinement_parameters::min_angle(30)` is `parameters::min_angle(30)`).
/// Not marked `[[deprecated]]`: the package's tests still use them.
namespace refinement_parameters {
/// No parameter: every default.
inline Named_parameters<> defaults() { return Named_parameters<>(); }
using parameters::min_angle;
using parameters::max_circumradius;
using parameters::sizing_function;
using parameters::max_insertions;
using parameters::face_is_bad;
using parameters::odt_iterations;
using parameters::edge_is_constrained_map;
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
/// \param np named parameters: a `Named_parameters` chain, started by a
///        function of `parameters` (e.g. `parameters::min_angle(30).max_insertions(1000)`),
///        or a plain CGAL object (which can only hold `edge_is_constrained_map`):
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
///   - `odt_iterations`: the largest number of iterations of optimal Delaunay
///     smoothing of the inserted vertices after refinement (default 0; fewer
///     run once a round moves no vertex by more than 1e-6 of its star's size;
///     see `optimal_Delaunay_smoothing()`);
///   - `progress`: a callback `void(const Refinement_progress&)`, told of the
///     insertions so far and the bad faces queued, every 64 steps (default
///     none, and then nothing is counted).
/// \throws Invalid_argument for an angle outside (0, 35], a NaN or
///         non-positive circumradius bound.
template <class Tri, class NamedParameters = CGAL::parameters::Default_named_parameters>
Refinement_statistics delaunay_refine(Tri& t, const NamedParameters& np = NamedParameters()) {
  using parameters::get_parameter;
  using parameters::get_parameter_or;
  using parameters::is_default_parameter;
  using NP = NamedParameters;

  const double angle = get_parameter_or(np, internal_np::min_angle, 25.0);
  if (!(angle > 0) || !(angle <= 35))
    throw Invalid_argument("delaunay_refine: the minimum angle must be in (0, 35] degrees, got " +
                           std::to_string(angle));
  internal::Refinement_settings<Tri> s;
  s.min_angle_rad = angle * std::numbers::pi / 180;
  s.max_circumradius = get_parameter_or(np, internal_np::max_circumradius, std::numeric_limits<double>::infinity());
  if (std::isnan(s.max_circumradius) || !(s.max_circumradius > 0))
    throw Invalid_argument("delaunay_refine: the maximum circumradius must be positive");
  if constexpr (!is_default_parameter<NP, internal_np::sizing_function_t>::value)
    s.sizing = get_parameter(np, internal_np::sizing_function);
  if constexpr (!is_default_parameter<NP, internal_np::face_is_bad_t>::value)
    s.face_is_bad = get_parameter(np, internal_np::face_is_bad);
  const std::size_t default_budget = 20 * std::size_t(t.number_of_vertices()) + 100000;
  s.max_insertions = get_parameter_or(np, internal_np::max_insertions, default_budget);
  const std::size_t odt = get_parameter_or(np, internal_np::odt_iterations, std::size_t(0));
  if constexpr (!is_default_parameter<NP, internal_np::edge_is_constrained_t>::value) {
    const auto ecm = get_parameter(np, internal_np::edge_is_constrained);
    for (const Edge_index e : t.edges())
      if (get(ecm, e)) t.set_constrained(e, true);
  }

  auto progress = get_parameter_or(np, internal_np::progress, internal::No_progress());
  internal::Delaunay_refiner<Tri, decltype(progress)> refiner(t, s, progress);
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

#endif // CGAL_INTRINSIC_TRIANGULATIONS_REFINEMENT_DELAUNAY_REFINE_H
