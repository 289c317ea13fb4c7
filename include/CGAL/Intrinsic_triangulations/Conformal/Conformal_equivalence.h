// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_EQUIVALENCE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_EQUIVALENCE_H

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_target.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Conformal_Newton.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_boundary.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

/// \file Conformal_equivalence.h
/// Discrete conformal equivalence (Gillespie, Springborn & Crane,
/// "Discrete conformal equivalence of polyhedral surfaces", 2021):
/// `conformal_equivalence()` and its result.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The state of `conformal_equivalence()` told to its `progress()` callback
/// after each Newton iteration's residual is known.
struct Conformal_progress {
  std::size_t newton_iterations;  ///< Newton steps taken so far
  double max_angle_error;         ///< the largest |angle sum - target| now
  std::size_t ptolemy_flips;      ///< Ptolemy flips so far
  double step;                    ///< the line search's step length of the last iteration
};

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The result of `conformal_equivalence()`.
/// \tparam Real the floating type of the solver.
template <class Real>
struct Conformal_equivalence_result {
  /// The final connectivity, the log lengths without the scale factors
  /// (changed only by the Ptolemy flips) and the log scale factors `u` per
  /// vertex index; `triangulation.current_length(h)` is the final length.
  internal::Penner_triangulation<Real> triangulation;
  /// Every Ptolemy flip in order: replaying them with `Delta_complex::flip` on
  /// a copy of the input's `complex()` gives `triangulation.complex()`.
  std::vector<Edge_index> flips;
  std::size_t newton_iterations = 0;  ///< Newton steps taken
  std::size_t ptolemy_flips = 0;      ///< `flips.size()`
  /// The largest |angle sum - target| over the vertices with a target angle
  /// sum, from the final lengths (with the circle boundary, against the targets
  /// of the final boundary lengths).
  double max_angle_error = 0;
  bool converged = false;  ///< whether `max_angle_error` reached the tolerance
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Real>
Conformal_problem<Real> conformal_problem(const Penner_triangulation<Real>& P, const Conformal_target& target) {
  const Delta_complex& dc = P.complex();
  const Real pi = boost::math::constants::pi<Real>();
  const std::size_t nv = dc.vertex_capacity();
  Conformal_problem<Real> pb;
  pb.is_free.assign(nv, 0);
  pb.has_target.assign(nv, 0);
  pb.target.assign(nv, Real(0));
  const Surface_topology topo = surface_topology(dc);
  if (topo.components != 1)
    throw Invalid_argument("conformal_equivalence: the surface has " + std::to_string(topo.components) +
                           " connected components; solve for each component separately");
  if (target.disk_boundary) {
    if (topo.border_loops.size() != 1 || topo.euler_characteristic != 1)
      throw Invalid_argument("conformal_equivalence: the disk target needs a topological disk (one boundary loop, "
                             "genus 0); this surface has " + std::to_string(topo.border_loops.size()) +
                             " boundary loops and Euler characteristic " +
                             std::to_string(topo.euler_characteristic) + "; cut it into a disk first");
    if (!target.fixed_scale_factors.empty() || !target.angle_sum.empty())
      throw Invalid_argument("conformal_equivalence: the disk target takes no angle sums or fixed scale factors; "
                             "use Conformal_target::angle_sums() for those");
    const bool circle = *target.disk_boundary == Disk_boundary::circle;
    for (const Vertex_index v : dc.vertices()) {
      const bool border = dc.is_border(v);
      pb.is_free[v.idx()] = !border || circle;
      pb.has_target[v.idx()] = !border || circle;
      pb.target[v.idx()] = Real(2) * pi;
    }
    if (circle) {
      // The solutions form a three-dimensional family (scaling and the Moebius
      // maps of the disk change u and keep the circle): u = 0 at three
      // boundary vertices, a third of the boundary's length apart, picks one.
      // Their angle sums are met at convergence and measured like the others.
      pb.circle_loop = topo.border_loops.front();
      std::vector<double> arc;
      double total = 0;
      for (const Halfedge_index h : pb.circle_loop) {
        arc.push_back(total);
        total += std::exp(static_cast<double>(P.current_log_length(h) - P.current_log_length(pb.circle_loop[0])));
      }
      std::size_t k = 0;
      for (int third = 0; third < 3; ++third) {
        while (k + 1 < arc.size() && arc[k] < total * third / 3) ++k;
        pb.is_free[dc.target(pb.circle_loop[k]).idx()] = 0;
      }
    }
    return pb;
  }
  if (target.angle_sum.size() != nv)
    throw Invalid_argument("conformal_equivalence: " + std::to_string(target.angle_sum.size()) +
                           " target angle sums for a triangulation of vertex capacity " + std::to_string(nv) +
                           "; give one per vertex index");
  for (const Vertex_index v : dc.vertices()) {
    const double a = target.angle_sum[v.idx()];
    if (!std::isfinite(a) || !(a > 0))
      throw Invalid_argument("conformal_equivalence: the target angle sum of vertex " + std::to_string(v.idx()) +
                             " is not a positive number");
    pb.is_free[v.idx()] = 1;
    pb.has_target[v.idx()] = 1;
    pb.target[v.idx()] = Real(a);
  }
  for (const auto& [v, u] : target.fixed_scale_factors) {
    if (v.idx() >= nv || dc.is_removed(v) || !std::isfinite(u))
      throw Invalid_argument("conformal_equivalence: a fixed scale factor names no vertex or is not finite");
    pb.is_free[v.idx()] = 0;
    pb.has_target[v.idx()] = 0;
  }
  if (target.fixed_scale_factors.empty()) {
    // Gauss-Bonnet: the only flat-cone metrics have total curvature 2 pi chi.
    const double two_pi = 2 * boost::math::constants::pi<double>();
    double curvature = 0, scale = 0;
    for (const Vertex_index v : dc.vertices()) {
      curvature += (dc.is_border(v) ? two_pi / 2 : two_pi) - target.angle_sum[v.idx()];
      scale += std::abs(target.angle_sum[v.idx()]);
    }
    const double expected = two_pi * double(topo.euler_characteristic);
    if (std::abs(curvature - expected) > 1e-12 * scale + 1e-12)
      throw Invalid_argument("conformal_equivalence: the target angle sums violate Gauss-Bonnet: total curvature " +
                             std::to_string(curvature) + " instead of 2 pi chi = " + std::to_string(expected) +
                             "; change the targets or fix a scale factor");
    pb.is_free[(*dc.vertices().begin()).idx()] = 0;  // the solution is unique up to a constant
  }
  return pb;
}

} // namespace internal
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsConformal
/// Computes log scale factors `u` per vertex such that the discretely
/// conformally equivalent metric of `t` (lengths `exp((u_i + u_j) / 2) l_ij`
/// after Ptolemy flips to the decorated Delaunay triangulation) has the target
/// angle sums: Newton's method on Springborn's convex energy with a
/// backtracking line search, the decorated Delaunay property restored by
/// Ptolemy flips after every change of `u`. See \ref conformal.
///
/// \tparam Real the floating type of the scale factors, log lengths, angles
///   and energy: `double`, `long double`, or a multiprecision type such as
///   `boost::multiprecision::mpfr_float_100` (the Newton system is solved in
///   `double` whatever `Real` is; the residual is measured in `Real`).
/// \param t any intrinsic triangulation; its lengths are read through
///   `Traits::to_double`. It is not changed.
/// \param target the target angle sums, fixed scale factors, or disk target.
/// \param np optional named parameters: `angle_tolerance()` (radians, default
///   `1e-12`), `max_newton_iterations()` (default 200), `progress()` (a callback
///   `void(const Conformal_progress&)`).
/// \throws Invalid_argument when the target does not fit the surface (topology, Gauss-Bonnet, sizes, signs).
/// With `Disk_boundary::circle` the solve starts from the solution with the boundary lengths kept.
/// `flips` also holds the flips of rejected trial steps of the line search (they are part of the
/// connectivity's history). A boundary edge is never flipped (the solver does not work on the disk's double;
/// `conformal_disk_double()` does).
/// \throws Invalid_geometry when a face of the final triangulation fails the triangle inequality: a corner
///   opposite a boundary edge that reached pi, or rounding of extreme scale factors (use a wider `Real`).
/// \throws Non_termination when no Newton matrix can be factorized.
template <class Real = double, class Traits, class Correspondence,
          class NamedParameters = parameters::Default_named_parameters>
Conformal_equivalence_result<Real> conformal_equivalence(const Intrinsic_triangulation<Traits, Correspondence>& t,
                                                         const Conformal_target& target,
                                                         const NamedParameters& np = parameters::default_values()) {
  using std::log;
  using parameters::get_parameter_or;
  const double tolerance = get_parameter_or(np, internal_np::angle_tolerance, 1e-12);
  const std::size_t max_iterations = get_parameter_or(np, internal_np::max_newton_iterations, std::size_t(200));
  if (!(tolerance > 0))
    throw Invalid_argument("conformal_equivalence: the angle tolerance must be positive");
  auto progress = get_parameter_or(np, internal_np::progress, internal::No_progress());

  const Delta_complex& dc = t.complex();
  std::vector<Real> log_length;
  log_length.reserve(dc.edge_capacity());
  for (std::size_t e = 0; e < dc.edge_capacity(); ++e) {
    const Edge_index ei(static_cast<size_type>(e));
    log_length.push_back(dc.is_removed(ei) ? Real(0) : Real(log(Real(Traits::to_double(t.length(ei))))));
  }
  Conformal_equivalence_result<Real> result;
  result.triangulation = internal::Penner_triangulation<Real>(dc, std::move(log_length));
  internal::Conformal_problem<Real> pb = internal::conformal_problem(result.triangulation, target);
  for (const auto& [v, u] : target.fixed_scale_factors) result.triangulation.set_scale_factor(v, Real(u));

  std::size_t iterations = 0, flips_before = 0;
  const auto solve = [&](internal::Conformal_problem<Real>& problem) {
    return internal::conformal_Newton(
        result.triangulation, problem, tolerance, max_iterations, [&](Edge_index e) { result.flips.push_back(e); },
        [&](const internal::Conformal_Newton_state& s) {
          if constexpr (internal::reports_progress_v<decltype(progress)>)
            progress(Conformal_progress{iterations + s.iteration, s.max_angle_error, flips_before + s.ptolemy_flips,
                                        s.step});
          else
            (void)s;
        });
  };
  if (!pb.circle_loop.empty()) {
    // The circle's targets move with the boundary lengths, and from u = 0
    // Newton often stalls; from the flat disk with the boundary lengths kept
    // (a convex problem) it converges more often: that disk first.
    internal::Conformal_problem<Real> fixed =
        internal::conformal_problem(result.triangulation, Conformal_target::disk(Disk_boundary::fixed_lengths));
    iterations = solve(fixed).iterations;
    flips_before = result.flips.size();
  }
  const internal::Conformal_Newton_report r = solve(pb);
  const Face_index bad = internal::first_face_failing_triangle_inequality(result.triangulation);
  if (bad != Face_index()) {
    const Delta_complex& fc = result.triangulation.complex();
    const Halfedge_index h = fc.halfedge(bad);
    const bool at_border = fc.is_border(fc.opposite(h)) || fc.is_border(fc.opposite(fc.next(h))) ||
                           fc.is_border(fc.opposite(fc.prev(h)));
    throw Invalid_geometry(
        "conformal_equivalence: face " + std::to_string(bad.idx()) +
        " of the final triangulation fails the triangle inequality" +
        (at_border ? std::string(": its corner opposite a boundary edge reached pi (the decorated Delaunay "
                                 "triangulation of a surface with boundary needs flips across the boundary, in its "
                                 "double, which this solver does not do); split the boundary edges of obtuse "
                                 "boundary corners of the input, or refine it, and solve again")
                   : std::string(" in the number type of the solver; solve with Real = long double or a "
                                 "multiprecision type")));
  }
  result.newton_iterations = iterations + r.iterations;
  result.ptolemy_flips = result.flips.size();
  result.max_angle_error = r.max_angle_error;
  result.converged = r.converged;
  return result;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
