// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_TANGENT_SPACES_CONNECTION_LAPLACIAN_H
#define CGAL_INTRINSIC_TRIANGULATIONS_TANGENT_SPACES_CONNECTION_LAPLACIAN_H

/// \file Tangent_spaces/Connection_Laplacian.h
/// Tangent vectors at the vertices of an intrinsic triangulation: the angle
/// coordinates of each vertex, parallel transport along edges, the connection
/// Laplacian, the smoothest vector field and the vector heat method.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/input_directions.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <complex>
#include <concepts>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The angle coordinates of the vertices of an intrinsic triangulation: the
/// tangent space of vertex `v` is the complex plane, a tangent vector the
/// complex number `r exp(i phi)` of length `r` and direction `phi` in `v`'s
/// angle coordinates. Those are *rescaled* at a vertex that is not flat: a
/// true angle (measured in the faces around `v`) times `scale(v)`, which is
/// `2 pi / angle sum` (`pi / angle sum` on the boundary), so that the
/// directions at `v` run over `[0, 2 pi)` (`[0, pi]` on the boundary).
/// `direction(h)` is the direction of halfedge `h` at its source.
///
/// **Parallel transport** along halfedge `h` from `i = source(h)` to
/// `j = target(h)` keeps the angle to the edge, measured in the rescaled
/// coordinates of each end: a direction `phi` at `i` becomes
/// `phi - direction(h) + direction(opposite(h)) + pi` at `j`, i.e. the vector
/// `z` at `i` becomes `transport_rotation(h) * z` at `j`. Around a face the
/// transport turns by the sum over its corners of the corner angle `a` times
/// `scale - 1` (modulo `2 pi`), which sums over the faces to the total angle
/// defect, `2 pi` times the Euler characteristic: it is flat where every
/// vertex is (`scale == 1`), and the curvature of a vertex is spread over its
/// corners in proportion to their angles.
///
/// Made by `angle_coordinates()` (from the correspondence's signposts when it
/// keeps them, otherwise from the lengths) or
/// `angle_coordinates_from_lengths()`.
class Angle_coordinates {
public:
  /// Empty coordinates.
  Angle_coordinates() = default;
  /// The coordinates given by the direction of every halfedge at its source
  /// (indexed by halfedge index) and the scale of every vertex (by vertex index).
  Angle_coordinates(std::vector<double> direction, std::vector<double> scale)
      : direction_(std::move(direction)), scale_(std::move(scale)) {}

  /// The direction of halfedge `h` at its source, in the source's angle coordinates.
  double direction(Halfedge_index h) const { return direction_[h.idx()]; }
  /// The factor from true angles at `v` to its angle coordinates.
  double scale(Vertex_index v) const { return scale_[v.idx()]; }
  /// The angle by which parallel transport along `h` turns a direction of
  /// `source(h)` into one of `target(h)`, in `[0, 2 pi)`.
  double transport_angle(Halfedge_index h) const {
    return internal::wrap_angle(direction_[h.idx() ^ 1] - direction_[h.idx()] + std::numbers::pi);
  }
  /// `exp(i transport_angle(h))`.
  std::complex<double> transport_rotation(Halfedge_index h) const { return std::polar(1.0, transport_angle(h)); }
  /// The tangent vector `z` at `source(h)` transported along `h` to `target(h)`.
  std::complex<double> transport(Halfedge_index h, const std::complex<double>& z) const {
    return transport_rotation(h) * z;
  }

private:
  std::vector<double> direction_;  // per halfedge
  std::vector<double> scale_;      // per vertex
};

/// \cond SKIP_IN_MANUAL
namespace internal {
template <class C>
concept Has_signpost_angles = requires(const C& c, Halfedge_index h, Vertex_index v) {
  { c.angle(h) } -> std::convertible_to<double>;
  { c.angle_scale(v) } -> std::convertible_to<double>;
  c.vertex_location(v);
};
} // namespace internal
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Angle coordinates of `t` from its lengths alone: at each vertex `v` the
/// reference (direction 0) is `opposite(halfedge(v))` (on the boundary the
/// interior side of the incoming border edge), the other halfedges leaving
/// `v` follow counterclockwise at the cumulative corner angles, rescaled by
/// `2 pi / angle sum` (`pi / angle sum` on the boundary, where the outgoing
/// border halfedge is at `pi`). Right after the construction from an input
/// these are the input's coordinates of `Signposts` (the same convention);
/// after flips the reference of a vertex may be another edge.
template <class T, class C>
Angle_coordinates angle_coordinates_from_lengths(const Intrinsic_triangulation<T, C>& t) {
  internal::Signpost_input<typename T::FT> frames;
  frames.build(t.complex(), t.lengths(), [](const typename T::FT& x) { return T::to_double(x); });
  std::vector<double> scale(t.complex().vertex_capacity(), 1.0);
  for (const Vertex_index v : t.vertices())
    if (frames.angle_sum(v) > 0) scale[v.idx()] = frames.rescale(v);
  return Angle_coordinates(frames.all_angles(), std::move(scale));
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The angle coordinates of `t`: with a correspondence that keeps signposts
/// (`Signposts`), its directions (`angle(h)`, `angle_scale(v)`), which agree
/// with the input's tangent spaces (see `Tangent_spaces/Input_tangent_vectors.h`);
/// otherwise `angle_coordinates_from_lengths(t)`.
template <class T, class C>
Angle_coordinates angle_coordinates(const Intrinsic_triangulation<T, C>& t) {
  if constexpr (internal::Has_signpost_angles<C>) {
    const C& sp = t.correspondence();
    std::vector<double> direction(t.complex().halfedge_capacity(), 0.0), scale(t.complex().vertex_capacity(), 1.0);
    for (const Edge_index e : t.edges())
      for (const Halfedge_index h : {t.halfedge(e), t.opposite(t.halfedge(e))}) direction[h.idx()] = sp.angle(h);
    for (const Vertex_index v : t.vertices()) scale[v.idx()] = sp.angle_scale(v);
    return Angle_coordinates(std::move(direction), std::move(scale));
  } else {
    return angle_coordinates_from_lengths(t);
  }
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The connection Laplacian of `t` in the angle coordinates `ac`: the
/// Hermitian matrix `A` (rows and columns by vertex index, size
/// `complex().vertex_capacity()`) of the vector Dirichlet energy
/// `z^H A z = sum over the edges h: i -> j of w_ij |z_j - r_h z_i|^2`, with
/// `w_ij` the cotan weight of the edge and `r_h = ac.transport_rotation(h)`:
/// `A(i,i)` sums the weights at `i`, `A(j,i) = -w_ij r_h`,
/// `A(i,j) = -w_ij conj(r_h)`, summed over multiple edges; a loop adds
/// `w (2 - r - conj(r))` to its vertex. It is positive semi-definite when
/// every weight is non-negative (on an intrinsic Delaunay triangulation);
/// with a trivial connection it is `cotan_Laplacian(t)`.
template <class T, class C>
Eigen::SparseMatrix<std::complex<double>> connection_Laplacian(const Intrinsic_triangulation<T, C>& t,
                                                              const Angle_coordinates& ac) {
  using Z = std::complex<double>;
  const Eigen::Index n = t.complex().vertex_capacity();
  std::vector<Eigen::Triplet<Z>> trip;
  trip.reserve(4 * std::size_t(t.number_of_edges()));
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const Eigen::Index i = t.source(h).idx(), j = t.target(h).idx();
    const double w = T::to_double(t.cotan_weight(e));
    const Z r = ac.transport_rotation(h);
    trip.emplace_back(i, i, Z(w));
    trip.emplace_back(j, j, Z(w));
    trip.emplace_back(j, i, -w * r);
    trip.emplace_back(i, j, -w * std::conj(r));
  }
  Eigen::SparseMatrix<Z> A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  return A;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// `connection_Laplacian(t, angle_coordinates(t))`.
template <class T, class C>
Eigen::SparseMatrix<std::complex<double>> connection_Laplacian(const Intrinsic_triangulation<T, C>& t) {
  return connection_Laplacian(t, angle_coordinates(t));
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The vector energy `sum over the edges h: i -> j of w_ij |z_j - r_h z_i|^2`
/// of the field `z` (one complex number per vertex index), as
/// `connection_Laplacian()` defines it, summed edge by edge.
template <class T, class C>
double vector_Dirichlet_energy(const Intrinsic_triangulation<T, C>& t, const Angle_coordinates& ac,
                               const Eigen::VectorXcd& z) {
  double s = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    s += T::to_double(t.cotan_weight(e)) * std::norm(z[t.target(h).idx()] - ac.transport(h, z[t.source(h).idx()]));
  }
  return s;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The number of edges `h: i -> j` (not loops) along which the field `z` is
/// *flipped*: `z_i` transported to `j` makes an obtuse angle with `z_j`
/// (`Re(conj(z_j) r_h z_i) < 0`).
template <class T, class C>
std::size_t count_flipped_edges(const Intrinsic_triangulation<T, C>& t, const Angle_coordinates& ac,
                                const Eigen::VectorXcd& z) {
  std::size_t n = 0;
  for (const Edge_index e : t.edges()) {
    const Halfedge_index h = t.halfedge(e);
    const Vertex_index i = t.source(h), j = t.target(h);
    if (i != j && (std::conj(z[j.idx()]) * ac.transport(h, z[i.idx()])).real() < 0) ++n;
  }
  return n;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The smoothest vector field of `t` in the angle coordinates `ac`: the
/// eigenvector of the smallest eigenvalue of `A z = lambda M z`, with `A` the
/// connection Laplacian and `M` the lumped mass matrix, normalized to
/// `z^H M z = 1` (its phase is arbitrary; for a multiple eigenvalue it is one
/// vector of the eigenspace). One complex number per vertex index (0 at
/// removed vertices).
///
/// Computed by inverse iteration on `A - sigma M` (an `Eigen::SimplicialLDLT`
/// factorization), from a fixed pseudo-random start, with `sigma = -1e-8 s`
/// (`s` the largest `A(i,i) / M(i,i)`) when `A - sigma M` is positive definite
/// (always when every cotan weight is non-negative; the signs of the
/// factorization's diagonal tell), else (a negative eigenvalue, possible with
/// negative weights) a shift just below the smallest eigenvalue, found by
/// bisection between the Gershgorin lower bound of the eigenvalues and
/// `-1e-8 s` on the signs of the factorization (a dozen or two more
/// factorizations).
///
/// Named parameters `np` (optional): `number_of_iterations` (CGAL's; the
/// number of inverse iterations, default 50).
/// \throws Invalid_argument if the triangulation has no face.
/// \throws Invalid_geometry if the factorization fails.
template <class T, class C, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::VectorXcd smoothest_vector_field(const Intrinsic_triangulation<T, C>& t, const Angle_coordinates& ac,
                                        const NamedParameters& np = CGAL::parameters::default_values()) {
  using Z = std::complex<double>;
  const int iterations = int(parameters::get_parameter_or(np, CGAL::internal_np::number_of_iterations, 50));
  if (t.number_of_faces() == 0) throw Invalid_argument("smoothest_vector_field: the triangulation has no face");
  const Eigen::SparseMatrix<Z> A = connection_Laplacian(t, ac);
  const Eigen::SparseMatrix<double> M = lumped_mass_matrix(t);
  const Eigen::Index n = A.rows();
  Eigen::VectorXd m = M.diagonal();
  // Gershgorin: every eigenvalue of M^-1 A is at least min_i (A_ii - sum_j |A_ij|) / m_i.
  std::vector<double> diag(std::size_t(n), 0.0), off(std::size_t(n), 0.0);
  for (Eigen::Index k = 0; k < A.outerSize(); ++k)
    for (typename Eigen::SparseMatrix<Z>::InnerIterator it(A, k); it; ++it) {
      if (it.row() == it.col()) diag[std::size_t(it.row())] += it.value().real();
      else off[std::size_t(it.row())] += std::abs(it.value());
    }
  double lower = 0, largest = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (m[i] > 0) {
      lower = (std::min)(lower, (diag[std::size_t(i)] - off[std::size_t(i)]) / m[i]);
      largest = (std::max)(largest, diag[std::size_t(i)] / m[i]);
    }
  const double tiny = 1e-8 * (largest > 0 ? largest : 1.0);
  // A - sigma M, with 1 on the rows of vertices without mass; positive definite iff sigma is below every eigenvalue.
  const auto shifted = [&](double sigma) {
    std::vector<Eigen::Triplet<Z>> trip;
    trip.reserve(std::size_t(n));
    for (Eigen::Index i = 0; i < n; ++i) trip.emplace_back(i, i, Z(m[i] > 0 ? -sigma * m[i] : 1.0));
    Eigen::SparseMatrix<Z> S(n, n);
    S.setFromTriplets(trip.begin(), trip.end());
    S += A;
    return S;
  };
  // First just below 0. If A - sigma M is not positive definite there (the LDLT's D has a non-positive entry:
  // Sylvester's law of inertia), the smallest eigenvalue is below: bisect between the Gershgorin bound, where it
  // is positive definite, and -tiny, to a shift just below the smallest eigenvalue.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Z>> solver;
  const auto definite = [&](double sigma) {
    solver.compute(shifted(sigma));
    return solver.info() == Eigen::Success && (solver.vectorD().real().array() > 0).all();
  };
  if (!definite(-tiny)) {
    double lo = lower - tiny, hi = -tiny;
    for (int k = 0; k < 60 && hi - lo > 1e-3 * (std::abs(lo) + std::abs(hi)); ++k) {
      const double mid = (lo + hi) / 2;
      (definite(mid) ? lo : hi) = mid;
    }
    if (!definite(lo))
      throw Invalid_geometry("smoothest_vector_field: the factorization of the shifted connection Laplacian failed");
  }
  std::mt19937 rng(12345);
  Eigen::VectorXcd z(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = double(rng()) / 4294967296.0 - 0.5, b = double(rng()) / 4294967296.0 - 0.5;
    z[i] = m[i] > 0 ? Z(a, b) : Z(0);
  }
  const auto normalize = [&](Eigen::VectorXcd& x) {
    double s = 0;
    for (Eigen::Index i = 0; i < n; ++i) s += m[i] * std::norm(x[i]);
    if (!(s > 0) || !std::isfinite(s))
      throw Invalid_geometry("smoothest_vector_field: the inverse iteration broke down");
    x /= std::sqrt(s);
  };
  normalize(z);
  for (int k = 0; k < iterations; ++k) {
    Eigen::VectorXcd b(n);
    for (Eigen::Index i = 0; i < n; ++i) b[i] = m[i] * z[i];
    z = solver.solve(b);
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(m[i] > 0)) z[i] = 0;
    normalize(z);
  }
  return z;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// `smoothest_vector_field(t, angle_coordinates(t), np)`.
template <class T, class C, class NamedParameters = CGAL::parameters::Default_named_parameters>
  requires(!std::is_same_v<NamedParameters, Angle_coordinates>)
Eigen::VectorXcd smoothest_vector_field(const Intrinsic_triangulation<T, C>& t,
                                        const NamedParameters& np = CGAL::parameters::default_values()) {
  return smoothest_vector_field(t, angle_coordinates(t), np);
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The vector heat method (Sharp, Soliman and Crane 2019) from several
/// sources: tangent vectors `sources[k].second` at vertices
/// `sources[k].first` (vectors at the same vertex add up), transported to
/// every vertex. One backward Euler step of the vector heat flow,
/// `(M + tau A) Y = M X0` (`A` the connection Laplacian in `ac`, `M` the lumped
/// mass matrix, `X0` the source vectors), gives the directions `Y_i / |Y_i|`;
/// two steps of the scalar heat flow with the same `tau` (`L` the cotan
/// Laplacian), `(M + tau L) u = M |X0|` and `(M + tau L) phi = M 1_S` (`1_S`
/// one at the sources), give the lengths `u_i / phi_i`, which interpolate the
/// sources' lengths by the heat kernel. 0 where `Y_i` or `phi_i` is 0 and at
/// removed vertices. With a single source vertex the lengths are that
/// vector's, and the scalar solves are not made. The result approximates, at
/// each vertex, the transport from the nearest sources along the shortest
/// geodesics; on a flat surface without holonomy, with sources of one
/// direction, it is the parallel field of that direction.
///
/// Named parameters `np` (optional): `time_step_factor` (`tau` is it times
/// the squared mean edge length; default 1).
/// \throws Invalid_argument if `sources` is empty, a source is not a vertex of
///         `t`, or a vector is 0 or not finite.
/// \throws Invalid_geometry if a factorization fails.
template <class T, class C, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::VectorXcd vector_heat_transport(const Intrinsic_triangulation<T, C>& t, const Angle_coordinates& ac,
                                       const std::vector<std::pair<Vertex_index, std::complex<double>>>& sources,
                                       const NamedParameters& np = CGAL::parameters::default_values()) {
  using Z = std::complex<double>;
  const double factor = double(parameters::get_parameter_or(np, internal_np::time_step_factor, 1.0));
  if (sources.empty()) throw Invalid_argument("vector_heat_transport: no source");
  for (const auto& [v, z] : sources) {
    if (v.idx() >= t.complex().vertex_capacity() || t.complex().is_removed(v))
      throw Invalid_argument("vector_heat_transport: the source " + std::to_string(v.idx()) +
                             " is not a vertex of the triangulation");
    if (!(std::abs(z) > 0) || !std::isfinite(std::abs(z)))
      throw Invalid_argument("vector_heat_transport: the vector must be finite and not 0");
  }
  if (!(factor > 0)) throw Invalid_argument("vector_heat_transport: time_step_factor must be positive");
  double mean = 0;
  for (const Edge_index e : t.edges()) mean += T::to_double(t.length(t.halfedge(e)));
  mean /= double(t.number_of_edges());
  const double tau = factor * mean * mean;
  const Eigen::SparseMatrix<double> M = lumped_mass_matrix(t);
  const Eigen::Index n = M.rows();
  const Eigen::VectorXd m = M.diagonal();
  // Rows of removed vertices (no mass, no neighbours) get 1 on the diagonal, so that both matrices factor.
  const auto mass_plus = [&]<class Scalar>(const Eigen::SparseMatrix<Scalar>& K) {
    std::vector<Eigen::Triplet<Scalar>> trip;
    trip.reserve(std::size_t(n));
    for (Eigen::Index i = 0; i < n; ++i) trip.emplace_back(i, i, Scalar(m[i] > 0 ? m[i] : 1.0));
    Eigen::SparseMatrix<Scalar> S(n, n);
    S.setFromTriplets(trip.begin(), trip.end());
    S += tau * K;
    return S;
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Z>> solver(mass_plus(connection_Laplacian(t, ac)));
  if (solver.info() != Eigen::Success)
    throw Invalid_geometry("vector_heat_transport: the factorization of M + tau A failed");
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n);
  Eigen::VectorXd lengths = Eigen::VectorXd::Zero(n), indicator = Eigen::VectorXd::Zero(n);
  for (const auto& [v, z] : sources) {
    b[v.idx()] += m[v.idx()] * z;
    lengths[v.idx()] += m[v.idx()] * std::abs(z);
    indicator[v.idx()] = m[v.idx()];
  }
  Eigen::VectorXcd y = solver.solve(b);
  const bool one_vertex = std::all_of(sources.begin(), sources.end(),
                                      [&](const auto& s) { return s.first == sources.front().first; });
  Eigen::VectorXd r;
  if (one_vertex) {
    Z total(0);
    for (const auto& s : sources) total += s.second;
    r = Eigen::VectorXd::Constant(n, std::abs(total));
  } else {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> scalar(mass_plus(cotan_Laplacian(t)));
    if (scalar.info() != Eigen::Success)
      throw Invalid_geometry("vector_heat_transport: the factorization of M + tau L failed");
    const Eigen::VectorXd u = scalar.solve(lengths), phi = scalar.solve(indicator);
    r = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i)
      if (phi[i] > 0) r[i] = u[i] / phi[i];
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = std::abs(y[i]);
    y[i] = m[i] > 0 && a > 0 ? y[i] * (r[i] / a) : Z(0);
  }
  return y;
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Parallel transport of the tangent vector `z0` at vertex `source` to every
/// vertex by the vector heat method: `vector_heat_transport()` above with
/// the one source, that is `(M + tau A) Y = M z0 e_source`, then
/// `X_i = |z0| Y_i / |Y_i|`. The result approximates the transport along the
/// shortest geodesics from the source; on a flat surface without holonomy it
/// is the parallel field.
///
/// Named parameters `np` (optional): `time_step_factor` (`tau` is it times
/// the squared mean edge length; default 1).
/// \throws Invalid_argument if `source` is not a vertex of `t`, or `z0` is 0 or not finite.
/// \throws Invalid_geometry if the factorization fails.
template <class T, class C, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::VectorXcd vector_heat_transport(const Intrinsic_triangulation<T, C>& t, const Angle_coordinates& ac,
                                       Vertex_index source, const std::complex<double>& z0,
                                       const NamedParameters& np = CGAL::parameters::default_values()) {
  return vector_heat_transport(t, ac, std::vector<std::pair<Vertex_index, std::complex<double>>>{{source, z0}}, np);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_TANGENT_SPACES_CONNECTION_LAPLACIAN_H
