// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_CONFORMAL_NEWTON_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_CONFORMAL_NEWTON_H

// Newton's method on Springborn's energy of the log scale factors with a
// backtracking line search, the triangulation made decorated Delaunay by
// Ptolemy flips after every change of u (Gillespie, Springborn & Crane 2021).
// The scale factors, energy and angles are in Real; the Newton system is
// solved in double (SimplicialLDLT) whatever Real is: the residual is always
// measured in Real, so a step only as accurate as double still converges to
// Real's accuracy, one more iteration per 16 digits.

#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_boundary.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_energy.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

// What the solver is asked, per vertex index: whether u_v is a variable,
// whether its angle sum has a target and which. With `circle_loop` given, the
// targets of its vertices follow the inscribed polygon of its current lengths.
template <class Real>
struct Conformal_problem {
  std::vector<unsigned char> is_free;
  std::vector<unsigned char> has_target;
  std::vector<Real> target;
  std::vector<Halfedge_index> circle_loop;
};

struct Conformal_Newton_report {
  std::size_t iterations = 0;
  std::size_t flips = 0;
  double max_angle_error = 0;
  bool converged = false;
};

// The state reported to a progress callback after each iteration's residual.
struct Conformal_Newton_state {
  std::size_t iteration;
  double max_angle_error;
  std::size_t ptolemy_flips;
  double step;  // the line search's step of the previous iteration (1 for the first)
};

template <class Real>
double max_angle_error(const Conformal_problem<Real>& pb, const std::vector<Real>& sums) {
  using std::abs;
  Real m(0);
  for (std::size_t v = 0; v < sums.size(); ++v)
    if (pb.has_target[v]) m = (std::max)(m, Real(abs(pb.target[v] - sums[v])));
  return static_cast<double>(m);
}

// The Newton step of the circle boundary's whole Jacobian: with the targets
// Theta = pi - A^T theta(L), L = A u + L0 (A: half the incidence of the
// boundary edges), J = H - A^T diag(tau) A + w w^T / s, w = A^T tau,
// s = sum(tau): a sparse symmetric part and a rank-one one, solved by
// Sherman-Morrison. Nothing when the sparse part does not factorize.
template <class Real>
std::optional<Eigen::VectorXd> circle_Newton_step(const Penner_triangulation<Real>& P,
                                                  const Conformal_problem<Real>& pb, const std::vector<long>& column,
                                                  std::vector<Eigen::Triplet<double>> entries,
                                                  const Eigen::VectorXd& g) {
  const Delta_complex& dc = P.complex();
  const Eigen::Index n = g.size();
  std::vector<Real> target = pb.target, tau;
  inscribed_polygon_targets(P, pb.circle_loop, target, &tau);
  Real s(0);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < pb.circle_loop.size(); ++k) {
    s += tau[k];
    const double t = static_cast<double>(tau[k]);
    const long a = column[dc.source(pb.circle_loop[k]).idx()], b = column[dc.target(pb.circle_loop[k]).idx()];
    for (const long i : {a, b}) {
      if (i < 0) continue;
      w[i] += t / 2;
      for (const long j : {a, b})
        if (j >= 0) entries.emplace_back(Eigen::Index(i), Eigen::Index(j), -t / 4);
    }
  }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M);
  if (ldlt.info() != Eigen::Success) return std::nullopt;
  const Eigen::VectorXd x = ldlt.solve(-g), y = ldlt.solve(w);
  const double denominator = static_cast<double>(s) + w.dot(y);
  if (!std::isfinite(denominator) || denominator == 0) return std::nullopt;
  Eigen::VectorXd d = x - y * (w.dot(x) / denominator);
  if (!d.allFinite()) return std::nullopt;
  return d;
}

template <class Real, class OnFlip, class Progress>
Conformal_Newton_report conformal_Newton(Penner_triangulation<Real>& P, Conformal_problem<Real>& pb,
                                         double tolerance, std::size_t max_iterations, OnFlip&& on_flip,
                                         Progress&& progress) {
  using std::abs;
  const Delta_complex& dc = P.complex();
  Conformal_Newton_report report;
  std::vector<long> column(dc.vertex_capacity(), -1);
  std::vector<Vertex_index> variable;
  for (const Vertex_index v : dc.vertices())
    if (pb.is_free[v.idx()]) {
      column[v.idx()] = long(variable.size());
      variable.push_back(v);
    }
  const Eigen::Index n = Eigen::Index(variable.size());
  const auto update_targets = [&] {
    if (!pb.circle_loop.empty()) inscribed_polygon_targets(P, pb.circle_loop, pb.target);
  };
  // The squared residual over every vertex with a target, pinned ones included:
  // with the circle, the equations of the free vertices alone have solutions
  // that are none of the whole system.
  const auto gradient_norm = [&](const std::vector<Real>& sums) -> Real {
    Real s(0);
    for (const Vertex_index v : dc.vertices())
      if (pb.has_target[v.idx()]) s += (pb.target[v.idx()] - sums[v.idx()]) * (pb.target[v.idx()] - sums[v.idx()]);
    return s;
  };

  report.flips += P.make_Delaunay(on_flip);
  update_targets();
  std::vector<Real> sums = angle_sums(P);
  double step = 1;
  double best_error = std::numeric_limits<double>::infinity();
  int stalled = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  for (;;) {
    report.max_angle_error = max_angle_error(pb, sums);
    progress(Conformal_Newton_state{report.iterations, report.max_angle_error, report.flips, step});
    if (report.max_angle_error <= tolerance) {
      report.converged = true;
      break;
    }
    if (report.iterations >= max_iterations || n == 0) break;
    ++report.iterations;

    // The Newton direction d solves H d = -(target - sums) in double, H the
    // exact Hessian; where it is not a descent direction (H indefinite: an
    // obtuse corner opposite a boundary edge), H with those weights clamped.
    Eigen::VectorXd g(n);
    for (Eigen::Index i = 0; i < n; ++i)
      g[i] = static_cast<double>(pb.target[variable[std::size_t(i)].idx()] - sums[variable[std::size_t(i)].idx()]);
    const auto Hessian_entries = [&](bool clamp) {
      std::vector<Eigen::Triplet<double>> out;
      conformal_Hessian(
          P, column,
          [&](long i, long j, const Real& w) { out.emplace_back(Eigen::Index(i), Eigen::Index(j), static_cast<double>(w)); },
          clamp);
      return out;
    };
    const auto Newton_direction = [&](const std::vector<Eigen::Triplet<double>>& e) -> std::optional<Eigen::VectorXd> {
      Eigen::SparseMatrix<double> H(n, n);
      H.setFromTriplets(e.begin(), e.end());
      ldlt.compute(H);  // the pattern changes with the flips
      if (ldlt.info() != Eigen::Success) return std::nullopt;
      Eigen::VectorXd x = ldlt.solve(-g);
      if (!x.allFinite() || !(x.dot(g) < 0)) return std::nullopt;
      return x;
    };
    const std::vector<Eigen::Triplet<double>> entries = Hessian_entries(false);
    std::optional<Eigen::VectorXd> direction = Newton_direction(entries);
    if (!direction) direction = Newton_direction(Hessian_entries(true));
    if (!direction)
      throw Non_termination("conformal_equivalence: the cotan Laplacian of the current metric could not be "
                            "factorized (degenerate faces cut the surface apart?); solve with a wider Real, or "
                            "refine the input first");
    const Eigen::VectorXd& d = *direction;
    std::vector<Real> u0(n);
    for (Eigen::Index i = 0; i < n; ++i) u0[std::size_t(i)] = P.scale_factor(variable[std::size_t(i)]);
    const std::vector<Real> target0 = pb.target;
    const Real g0 = gradient_norm(sums);
    const auto set_u = [&](const Real& t, const Eigen::VectorXd& dir) {
      for (Eigen::Index i = 0; i < n; ++i)
        P.set_scale_factor(variable[std::size_t(i)], u0[std::size_t(i)] + t * Real(dir[i]));
      report.flips += P.make_Delaunay(on_flip);
    };
    // The targets and angle sums at a trial point; false where the circle
    // targets do not exist (a boundary edge longer than the rest of the
    // boundary): such a point is rejected like one that does not descend.
    const auto trial_state = [&](std::vector<Real>& trial) {
      try {
        update_targets();
      } catch (const Intrinsic_error&) {
        pb.target = target0;
        return false;
      }
      trial = angle_sums(P);
      return true;
    };
    std::vector<Real> trial;
    bool accepted = false;

    // With the circle boundary the targets move with u, and the step of d
    // (targets held fixed) converges only linearly. The step of the whole
    // Jacobian is tried first, taken if it reduces the residual.
    if (!pb.circle_loop.empty()) {
      const std::optional<Eigen::VectorXd> full = circle_Newton_step(P, pb, column, entries, g);
      if (full) {
        set_u(Real(1), *full);
        accepted = trial_state(trial) && gradient_norm(trial) < g0;
        if (accepted) step = 1;
        else pb.target = target0;
      }
    }

    // Backtracking on the energy of the targets at u0 (Armijo's rule; slope =
    // g.d = -g.H^-1.g is its change to first order per unit step). Near the
    // minimum the energy's change drowns in its rounding; a step is then taken
    // when it reduces the residual instead.
    if (!accepted) {
      Real magnitude(0);
      const Real E0 = conformal_energy(P, target0, pb.is_free, &magnitude);
      Real slope(0);
      for (Eigen::Index i = 0; i < n; ++i) slope += Real(g[i]) * Real(d[i]);
      Real t(1);
      for (int halvings = 0; halvings < 60 && !accepted; ++halvings, t /= Real(2)) {
        set_u(t, d);
        const Real E1 = conformal_energy(P, target0, pb.is_free);
        const bool decrease = E1 <= E0 + Real(1e-4) * t * slope;
        const bool within_rounding = abs(E1 - E0) <= Real(64) * std::numeric_limits<Real>::epsilon() * magnitude;
        if (decrease || within_rounding) {
          accepted = trial_state(trial) && (decrease || gradient_norm(trial) < g0);
          if (!accepted) pb.target = target0;
        }
        if (accepted) step = static_cast<double>(t);
      }
    }
    if (!accepted) {
      // No decrease along the direction: the rounding floor. Back to u0.
      set_u(Real(0), d);
      pb.target = target0;
      report.converged = report.max_angle_error <= tolerance;
      break;
    }
    sums = std::move(trial);
    // Stagnation: ten iterations without halving the best error so far.
    const double e = max_angle_error(pb, sums);
    if (e < best_error / 2) {
      best_error = e;
      stalled = 0;
    } else if (++stalled >= 10) {
      report.max_angle_error = e;
      report.converged = e <= tolerance;
      break;
    }
  }
  return report;
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
