// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_DISK_DOUBLE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_DISK_DOUBLE_H

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_disk_double_map.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_equivalence.h>
#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_target.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Conformal_Newton.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_boundary.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_energy.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/disk_double.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/double_seam.h>

#include <boost/math/constants/constants.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

/// \file Conformal_disk_double.h
/// The flat disk solved on the disk's double (a closed sphere):
/// `conformal_disk_double()` and its result.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The result of `conformal_disk_double()`.
/// \tparam Real the floating type of the solver.
template <class Real>
struct Conformal_disk_double_result {
  /// The double (two copies of the disk glued along the boundary, the second
  /// reversed) and its correspondence with the disk; the solve's input is
  /// `internal::make_disk_double()` of the disk.
  internal::Disk_double double_map;
  /// The solution on the double: final connectivity, log lengths, `u`, and
  /// the flips (replayable on the double's complex), Newton iterations over
  /// all the boundary updates, the angle error against the last targets.
  Conformal_equivalence_result<Real> solution;
  /// Per seam vertex (`double_map.seam_vertices`): the turning angle `kappa`
  /// of the disk's boundary there; the double has the angle sum `2 pi - 2 kappa`.
  std::vector<double> boundary_turning;
  /// Circle: how many times the turning angles were recomputed from the seam.
  std::size_t boundary_updates = 0;
  /// Circle: the largest |kappa - kappa(L)|, `kappa(L)` the turning angles of
  /// the polygon of the final seam lengths inscribed in a circle (0 otherwise).
  double max_boundary_error = 0;
  /// The largest |u_v - u_v'| over the vertices and their mirror images.
  double max_asymmetry = 0;
  /// Whether the angle error and (circle) the boundary error reached the tolerance.
  bool converged = false;
};

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The flat disk of `conformal_equivalence()`'s disk targets, solved on the
/// disk's double, where the decorated Delaunay triangulation may flip the
/// edges of the disk's boundary (the seam) and satisfies the triangle
/// inequality. A turning angle `kappa_i` at boundary vertex `i` is a cone of
/// angle sum `2 pi - 2 kappa_i` of the double; interior vertices of both copies
/// are flat; the solution is symmetric under the swap of the copies.
/// - `Disk_boundary::fixed_lengths`: `u = 0` on the boundary (Dirichlet), the
///   boundary angle sums free.
/// - `Disk_boundary::circle`: the turning angles of the polygon of the seam
///   lengths inscribed in a circle, `kappa_i = (theta_{i-1} + theta_i) / 2`, a
///   fixed point reached by recomputing them from the seam of the solution and
///   solving again from there (each solve a few Newton steps from the last).
///
/// `t` is any disk (connected, one boundary loop, genus 0); its lengths are
/// read through `Traits::to_double`. Named parameters as for
/// `conformal_equivalence()`, and `max_newton_iterations()` bounds the Newton
/// steps of all solves together.
/// \throws Invalid_argument if `t` is not a topological disk or the tolerance is not positive.
/// \throws Invalid_geometry if a face of the final triangulation fails the triangle inequality.
/// \throws Non_termination when no Newton matrix can be factorized.
template <class Real = double, class Traits, class Correspondence,
          class NamedParameters = parameters::Default_named_parameters>
Conformal_disk_double_result<Real> conformal_disk_double(const Intrinsic_triangulation<Traits, Correspondence>& t,
                                                         Disk_boundary boundary,
                                                         const NamedParameters& np = parameters::default_values()) {
  using std::abs;
  using std::log;
  using parameters::get_parameter_or;
  const double tolerance = get_parameter_or(np, internal_np::angle_tolerance, 1e-12);
  const std::size_t max_iterations = get_parameter_or(np, internal_np::max_newton_iterations, std::size_t(200));
  if (!(tolerance > 0))
    throw Invalid_argument("conformal_disk_double: the angle tolerance must be positive");
  auto progress = get_parameter_or(np, internal_np::progress, internal::No_progress());
  const Real pi = boost::math::constants::pi<Real>();

  auto built = internal::make_disk_double<Intrinsic_triangulation<Traits>>(t);
  const Intrinsic_triangulation<Traits>& dbl = built.first;
  internal::Disk_double& D = built.second;
  Conformal_disk_double_result<Real> result;
  const Delta_complex& dc0 = dbl.complex();
  std::vector<Real> log_length;
  log_length.reserve(dc0.edge_capacity());
  for (std::size_t e = 0; e < dc0.edge_capacity(); ++e)
    log_length.push_back(Real(log(Real(Traits::to_double(dbl.length(Edge_index(static_cast<size_type>(e))))))));
  auto& sol = result.solution;
  sol.triangulation = internal::Penner_triangulation<Real>(dc0, std::move(log_length));
  const internal::Penner_triangulation<Real>& P = sol.triangulation;

  const std::size_t nv = dc0.vertex_capacity(), n = D.seam_vertices.size();
  internal::Conformal_problem<Real> pb;
  pb.is_free.assign(nv, 1);
  pb.has_target.assign(nv, 1);
  pb.target.assign(nv, Real(2) * pi);
  const bool circle = boundary == Disk_boundary::circle;
  std::vector<Real> kappa(n, Real(0));
  const auto kappa_of = [&](const std::vector<Real>& log_L) {
    const std::vector<Real> theta = internal::inscribed_polygon_angles(log_L);
    std::vector<Real> k(n);
    for (std::size_t i = 0; i < n; ++i) k[i] = (theta[(i + n - 1) % n] + theta[i]) / Real(2);
    return k;
  };
  if (circle) {
    std::vector<Real> log_L(n);
    for (std::size_t i = 0; i < n; ++i) log_L[i] = Real(log(Real(D.seam_input_lengths[i])));
    kappa = kappa_of(log_L);
    for (std::size_t i = 0; i < n; ++i) pb.target[D.seam_vertices[i].idx()] = Real(2) * pi - Real(2) * kappa[i];
    pb.is_free[D.seam_vertices[0].idx()] = 0;  // unique up to a constant (and symmetric)
  } else {
    for (const Vertex_index v : D.seam_vertices) pb.is_free[v.idx()] = pb.has_target[v.idx()] = 0;
  }

  std::size_t iterations = 0;
  internal::Conformal_Newton_report r;
  // Circle: the first solve only gives the first seam lengths, to 1e-4.
  double inner_tolerance = circle ? (std::max)(tolerance, 1e-4) : tolerance;
  const auto solve = [&] {
    r = internal::conformal_Newton(
        sol.triangulation, pb, inner_tolerance, max_iterations - iterations,
        [&](Edge_index e) { sol.flips.push_back(e); },
        [&](const internal::Conformal_Newton_state& s) {
          if constexpr (internal::reports_progress_v<decltype(progress)>)
            progress(Conformal_progress{iterations + s.iteration, s.max_angle_error, sol.flips.size(), s.step});
          else
            (void)s;
        });
    iterations += r.iterations;
  };
  solve();
  bool boundary_ok = true;
  if (circle) {
    // The fixed point kappa = G(kappa) of the inscribed polygon, G the turning
    // angles of the seam of the solution for the cones kappa: Anderson's
    // acceleration of the iteration (plain iteration converges linearly, slowly),
    // each solve continuing from the last u.
    std::vector<Real> log_L;
    std::vector<std::vector<Real>> ks, gs;  // the last iterates and their images
    const std::size_t depth = 5;
    for (;;) {
      if (!internal::seam_log_lengths(P, D, log_L)) {
        // Ties of the Delaunay condition left no face at a seam vertex mapped
        // to itself: the seam lengths from the layout of the original half.
        const std::vector<std::array<double, 3>> no_points(t.complex().vertex_capacity(), {0.0, 0.0, 0.0});
        const Conformal_disk_map map =
            conformal_disk_double_map(t, no_points, D, P, std::span<const Edge_index>(sol.flips));
        for (std::size_t i = 0; i < n && boundary_ok; ++i) {
          const auto& p = map.vertex_uv[D.disk_vertex[D.seam_vertices[i].idx()].idx()];
          const auto& q = map.vertex_uv[D.disk_vertex[D.seam_vertices[(i + 1) % n].idx()].idx()];
          const double d = std::hypot(p[0] - q[0], p[1] - q[1]);
          boundary_ok = map.unmapped_polygons == 0 && d > 0 && std::isfinite(d);
          log_L[i] = Real(std::log(d)) + Real(map.log_scale);
        }
        if (!boundary_ok) break;
      }
      const std::vector<Real> g = kappa_of(log_L);
      Real err(0);
      for (std::size_t i = 0; i < n; ++i) err = (std::max)(err, Real(abs(g[i] - kappa[i])));
      result.max_boundary_error = static_cast<double>(err);
      if (!r.converged || iterations >= max_iterations) break;
      if (err <= Real(tolerance) / Real(2)) {
        if (inner_tolerance == tolerance) break;
        inner_tolerance = tolerance;  // the last solve to the tolerance, from the fixed point
        ++result.boundary_updates;
        solve();
        continue;
      }
      // Far from the fixed point the solves need not be accurate: solved to a
      // fraction of the boundary's error, the last one to the tolerance.
      inner_tolerance = (std::max)(tolerance, 1e-3 * static_cast<double>(err));
      ks.push_back(kappa);
      gs.push_back(g);
      if (ks.size() > depth + 1) {
        ks.erase(ks.begin());
        gs.erase(gs.begin());
      }
      std::vector<Real> next = g;
      if (ks.size() >= 2) {
        // min |f_k - dF gamma|, f = G(kappa) - kappa, dF the differences of
        // consecutive f; kappa' = G_k - dG gamma (weights summing to one: the
        // sum 2 pi of the turning angles is kept).
        const std::size_t m = ks.size() - 1;
        Eigen::MatrixXd dF(n, m);
        Eigen::VectorXd fk(n);
        for (std::size_t i = 0; i < n; ++i) {
          fk[Eigen::Index(i)] = static_cast<double>(gs[m][i] - ks[m][i]);
          for (std::size_t j = 0; j < m; ++j)
            dF(Eigen::Index(i), Eigen::Index(j)) =
                static_cast<double>((gs[j + 1][i] - ks[j + 1][i]) - (gs[j][i] - ks[j][i]));
        }
        const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(fk);
        bool valid = gamma.allFinite();
        for (std::size_t i = 0; i < n && valid; ++i) {
          for (std::size_t j = 0; j < m; ++j) next[i] -= Real(gamma[Eigen::Index(j)]) * (gs[j + 1][i] - gs[j][i]);
          valid = next[i] > Real(0) && next[i] < pi;
        }
        if (!valid) {  // the extrapolation left the admissible cones: the plain step, history restarted
          next = g;
          ks.clear();
          gs.clear();
        }
      }
      kappa = next;
      for (std::size_t i = 0; i < n; ++i) pb.target[D.seam_vertices[i].idx()] = Real(2) * pi - Real(2) * kappa[i];
      ++result.boundary_updates;
      solve();
    }
  }
  for (std::size_t i = 0; i < n; ++i) result.boundary_turning.push_back(static_cast<double>(kappa[i]));
  for (const Vertex_index v : P.complex().vertices())
    result.max_asymmetry = (std::max)(
        result.max_asymmetry,
        static_cast<double>(abs(P.scale_factor(v) - P.scale_factor(D.mirror_vertex[v.idx()]))));
  const Face_index bad = internal::first_face_failing_triangle_inequality(P);
  if (bad != Face_index())
    throw Invalid_geometry("conformal_disk_double: face " + std::to_string(bad.idx()) +
                           " of the final triangulation of the double fails the triangle inequality in the number "
                           "type of the solver; solve with Real = long double or a multiprecision type");
  sol.newton_iterations = iterations;
  sol.ptolemy_flips = sol.flips.size();
  sol.max_angle_error = r.max_angle_error;
  sol.converged = r.converged;
  result.converged = r.converged && boundary_ok && result.max_boundary_error <= tolerance;
  result.double_map = std::move(D);
  return result;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
