// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_HEAT_METHOD_H
#define CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_HEAT_METHOD_H

/// \file Geodesics/Heat_method.h
/// Geodesic distances by the heat method on the intrinsic Delaunay
/// triangulation of a mesh, optionally refined.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/make_common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/to_intrinsic.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/Refinement/Refinement_statistics.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/heat_method_operators.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/shared_ordering_LDLT.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsGeodesics
/// Whose edges give the mean edge length `h` of the heat method's time step
/// `t = m h^2` (named parameter `time_step_edges`).
enum class Time_step_edges {
  input,        ///< the input mesh's edges (the same time step with or without refinement)
  triangulation ///< the edges of the triangulation the heat flows on (after refinement)
};

/// \ingroup PkgIntrinsicTriangulationsGeodesics
/// What building a `Heat_method` did, and how long each step took.
struct Heat_method_statistics {
  std::size_t input_vertices = 0;  ///< vertices of the input
  std::size_t vertices = 0;        ///< vertices of the triangulation the heat flows on
  std::size_t faces = 0;           ///< its faces
  std::size_t flips = 0;           ///< flips of the first flip_to_Delaunay()
  bool refined = false;            ///< whether delaunay_refine() ran
  Refinement_statistics refinement; ///< its statistics (when `refined`)
  double input_mean_edge_length = 0;         ///< mean length of the input's edges
  double triangulation_mean_edge_length = 0; ///< mean length of the final triangulation's edges
  double time_step = 0;            ///< `t = m h^2`
  double build_ms = 0;             ///< building the intrinsic triangulation (with integer coordinates)
  double flip_ms = 0;              ///< flip_to_Delaunay()
  double refine_ms = 0;            ///< delaunay_refine() (0 without refinement)
  double factor_ms = 0;            ///< assembling and factoring the two matrices
};

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// Approximate geodesic distances on a triangle mesh by the heat method of
/// Crane, Weischedel and Wardetzky ("Geodesics in Heat", 2013), computed on
/// the intrinsic Delaunay triangulation of the mesh, optionally refined by
/// intrinsic Delaunay refinement (`delaunay_refine()`). The counterpart of
/// CGAL's `Heat_method_3::Surface_mesh_geodesic_distances_3` in its
/// `Intrinsic_Delaunay` mode, with the same use: add sources, then
/// `estimate_geodesic_distances(vdm)` fills a property map of the input's
/// vertices.
///
/// The triangulation carries integer coordinates (`Integer_coordinates`), so
/// that the input's vertices, which refinement keeps, are read back, and a
/// source at any point of the input surface is located in it. The
/// constructor builds, flips, refines and factors once (Eigen's
/// `SimplicialLDLT` of the heat operator `M + t L` and of the Poisson
/// operator); each call of `estimate_geodesic_distances()` then solves the
/// three steps for the current sources: heat `(M + t L) u = delta`, the unit
/// field `X = -grad u / |grad u|` per face, and `L phi = div X`, shifted so
/// that the distance at the sources is 0 (see below; negative values, a
/// rounding matter, become 0). `L` is the cotan Laplacian and `M` the lumped mass
/// matrix of `Laplacian.h`. On a surface with boundary the heat is the mean
/// of its Neumann solution (the natural condition of the cotan Laplacian) and
/// its Dirichlet solution (zero on the boundary), as the paper suggests; the
/// Poisson step is Neumann's.
///
/// Lengths, flips and refinement use the traits' number type `FT` and
/// predicates; the linear algebra (matrices, layouts of faces, solves) is in
/// `double`.
///
/// A source at a vertex is the unit heat at that vertex; a source at a point
/// of a face (or an edge) is the heat split between the corners of the
/// intrinsic face containing the point by its barycentric coordinates there
/// (the interpolation of a unit source; no vertex is inserted, so the
/// factorization is kept); the constant of the Poisson solution is then
/// fitted at that face's corners, whose distances from the point are straight
/// segments in the face: the smallest over the sources of the barycentric mean
/// of `phi(corner) - |point corner|` is subtracted (for a vertex source,
/// `phi(vertex)`), and the distance at a vertex source is 0.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles;
///         it must outlive this object (its index maps are kept).
/// \tparam Traits a model of `IntrinsicTriangulationTraits`.
template <class TriangleMesh, class Traits = Filtered_intrinsic_traits>
class Heat_method {
public:
  /// The triangulation the heat flows on.
  using Triangulation = Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>;
  /// The length type.
  using FT = typename Traits::FT;
  /// The input's vertex descriptor.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The input's face descriptor.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// A point of the input surface as CGAL's `Polygon_mesh_processing::Face_location`:
  /// a face and barycentric coordinates with respect to `source(halfedge(f))`,
  /// `target(halfedge(f))` and `target(next(halfedge(f)))`.
  using Face_location = std::pair<face_descriptor, std::array<FT, 3>>;

  /// Builds the intrinsic Delaunay triangulation of `tm` (lengths from its
  /// vertex point map), refines it if asked, and factors the matrices.
  ///
  /// \param tm the input mesh (triangles, a valid halfedge graph).
  /// \param np named parameters (a `Named_parameters` chain or a CGAL object):
  ///   - `vertex_point_map`, `vertex_index_map`, `face_index_map`,
  ///     `halfedge_index_map`: as for the constructor of `Intrinsic_triangulation`;
  ///   - `min_angle`, `max_circumradius`, `sizing_function`, `max_insertions`,
  ///     `odt_iterations`, `edge_is_constrained_map`: if any of `min_angle`,
  ///     `max_circumradius`, `sizing_function` is given, the triangulation is
  ///     refined by `delaunay_refine()` with these options (and its defaults for
  ///     the others: a `max_circumradius` alone refines at 25 degrees too);
  ///     without them there is no refinement;
  ///   - `time_step_factor`: `m` in `t = m h^2`, positive (default 1, the paper's);
  ///   - `time_step_edges`: whose mean edge length is `h`, a `Time_step_edges`
  ///     (default `Time_step_edges::input`).
  /// \throws Invalid_connectivity, Invalid_geometry as the construction of the
  ///         triangulation does; Invalid_argument for a bad option;
  ///         Intrinsic_error if a factorization fails.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Heat_method(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values()) {
    using parameters::get_parameter_or;
    using parameters::is_default_parameter;
    using NP = NamedParameters;
    using Clock = std::chrono::steady_clock;
    const auto ms_since = [](Clock::time_point t0) {
      return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    const double factor = get_parameter_or(np, internal_np::time_step_factor, 1.0);
    if (!(factor > 0) || !std::isfinite(factor))
      throw Invalid_argument("Heat_method: the time step factor must be positive and finite");
    const Time_step_edges edges = get_parameter_or(np, internal_np::time_step_edges, Time_step_edges::input);

    const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    vertex_number_ = [vim](vertex_descriptor v) { return std::size_t(get(vim, v)); };
    face_number_ = [fim](face_descriptor f) { return std::size_t(get(fim, f)); };
    for (const vertex_descriptor v : vertices(tm)) input_vertices_.push_back(v);
    std::sort(input_vertices_.begin(), input_vertices_.end(), [&](vertex_descriptor a, vertex_descriptor b) {
      return vertex_number_(a) < vertex_number_(b);
    });
    for (const face_descriptor f : faces(tm)) {
      const auto h = halfedge(f, tm);
      face_corners_.emplace_back(f, std::array<std::size_t, 3>{vertex_number_(source(h, tm)), vertex_number_(target(h, tm)),
                                                               vertex_number_(target(next(h, tm), tm))});
    }
    std::sort(face_corners_.begin(), face_corners_.end(),
              [&](const auto& a, const auto& b) { return face_number_(a.first) < face_number_(b.first); });

    auto t0 = Clock::now();
    tri_ = std::make_unique<Triangulation>(tm, np);
    stats_.build_ms = ms_since(t0);
    stats_.input_vertices = tri_->number_of_vertices();
    stats_.input_mean_edge_length = mean_edge_length(*tri_);

    t0 = Clock::now();
    stats_.flips = tri_->flip_to_Delaunay();
    stats_.flip_ms = ms_since(t0);

    constexpr bool refine = !is_default_parameter<NP, internal_np::min_angle_t>::value ||
                            !is_default_parameter<NP, internal_np::max_circumradius_t>::value ||
                            !is_default_parameter<NP, internal_np::sizing_function_t>::value;
    if constexpr (refine) {
      t0 = Clock::now();
      stats_.refinement = delaunay_refine(*tri_, np);
      stats_.refine_ms = ms_since(t0);
      stats_.refined = true;
    }
    stats_.vertices = tri_->number_of_vertices();
    stats_.faces = tri_->number_of_faces();
    stats_.triangulation_mean_edge_length = mean_edge_length(*tri_);
    const double h =
        edges == Time_step_edges::input ? stats_.input_mean_edge_length : stats_.triangulation_mean_edge_length;
    stats_.time_step = factor * h * h;

    t0 = Clock::now();
    factor_matrices();
    stats_.factor_ms = ms_since(t0);
  }

  Heat_method(const Heat_method&) = delete;
  Heat_method& operator=(const Heat_method&) = delete;

  /// \name Sources
  /// @{

  /// Adds the input vertex `v` as a source; returns `false` if it already is one.
  bool add_source(vertex_descriptor v) { return add_input_location(Input_location<FT>::at_vertex(input_vertex(v))); }

  /// Adds the point `p` of the input surface as a source (a face and
  /// barycentric coordinates, as `Polygon_mesh_processing::locate()` gives);
  /// returns `false` if it already is one.
  /// \throws Invalid_argument if the face is not one of the input or the coordinates do not sum to a positive number.
  bool add_source(const Face_location& p) {
    const std::size_t F = face_number_(p.first);
    if (F >= face_corners_.size()) throw Invalid_argument("Heat_method: the source's face is not a face of the input");
    // Our input face's corners need not start where the mesh's halfedge(f) does.
    const auto& dc = tri_->correspondence().input();
    const Halfedge_index h = dc.halfedge(Face_index(size_type(F)));
    const std::array<std::size_t, 3> ours{dc.source(h).idx(), dc.target(h).idx(), dc.target(dc.next(h)).idx()};
    const auto& theirs = face_corners_[F].second;
    std::array<FT, 3> b{FT(0), FT(0), FT(0)};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (ours[i] == theirs[j]) b[i] = p.second[j];
    return add_input_location(Input_location<FT>::in_face(Face_index(size_type(F)), b));
  }

  /// Adds the point `p` of the input surface as a source, given in the
  /// indices of the input's Delta-complex (`triangulation().correspondence().input()`:
  /// vertex and face numbers of the index maps); returns `false` if it already is one.
  /// \throws Invalid_argument if `p` names no element of the input.
  bool add_source(const Input_location<FT>& p) { return add_input_location(p); }

  /// Adds every vertex (or location) of `range` as a source.
  template <class Range> void add_sources(const Range& range) {
    for (const auto& s : range) add_source(s);
  }

  /// Removes the source at input vertex `v`; returns `false` if it was none.
  bool remove_source(vertex_descriptor v) {
    const Vertex_index w = input_vertex(v);
    const auto it = std::find_if(sources_.begin(), sources_.end(),
                                 [&](const Source& s) { return s.input.is_vertex() && s.input.vertex == w; });
    if (it == sources_.end()) return false;
    sources_.erase(it);
    return true;
  }

  /// Removes every source.
  void clear_sources() { sources_.clear(); }

  /// The sources, as points of the input (in the indices of the input's Delta-complex).
  std::vector<Input_location<FT>> sources() const {
    std::vector<Input_location<FT>> out;
    for (const Source& s : sources_) out.push_back(s.input);
    return out;
  }

  /// @}

  /// \name Distances
  /// @{

  /// Writes the estimated geodesic distance of every input vertex from the
  /// nearest source into `vdm`, a writable property map
  /// `vertex_descriptor -> double` (or any type a `double` converts to).
  /// The values on a connected component without a source have no meaning.
  /// \throws Invalid_argument if there is no source.
  template <class VertexDistanceMap>
  void estimate_geodesic_distances(VertexDistanceMap vdm) const {
    using Value = typename boost::property_traits<VertexDistanceMap>::value_type;
    const Eigen::VectorXd phi = distances();
    for (std::size_t i = 0; i < input_vertices_.size(); ++i) put(vdm, input_vertices_[i], Value(phi[Eigen::Index(i)]));
  }

  /// The estimated distance of every vertex of the triangulation (input
  /// vertices first, at their input numbers, then the inserted ones; removed
  /// vertices of refinement get 0) from the nearest source.
  /// \throws Invalid_argument if there is no source.
  Eigen::VectorXd distances() const {
    if (sources_.empty()) throw Invalid_argument("Heat_method: no source");
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(n_);
    for (const Source& s : sources_)
      for (int k = 0; k < s.count; ++k) delta[s.vertex[k]] += s.weight[k];
    Eigen::VectorXd u = heat_.solve(delta);
    if (heat_.info() != Eigen::Success) throw Intrinsic_error("Heat_method: the heat solve failed");
    if (has_boundary_) {
      // The paper's boundary condition: the mean of the Neumann and the Dirichlet (zero on the boundary) heat.
      Eigen::VectorXd delta_D = interior_ * delta;
      const Eigen::VectorXd u_D = heat_Dirichlet_.solve(delta_D);
      if (heat_Dirichlet_.info() != Eigen::Success) throw Intrinsic_error("Heat_method: the heat solve failed");
      u = 0.5 * (u + u_D);
    }
    const Eigen::VectorXd b = internal::heat_divergence(faces_, u);
    Eigen::VectorXd phi = poisson_.solve(b);
    if (poisson_.info() != Eigen::Success) throw Intrinsic_error("Heat_method: the Poisson solve failed");
    double shift = std::numeric_limits<double>::infinity();
    for (const Source& s : sources_) {
      double v = 0;
      for (int k = 0; k < s.count; ++k) v += s.weight[k] * (phi[s.vertex[k]] - s.corner_distance[k]);
      shift = (std::min)(shift, v);
    }
    for (Eigen::Index i = 0; i < n_; ++i) phi[i] = (std::max)(phi[i] - shift, 0.0);
    for (const Source& s : sources_)
      if (s.input.is_vertex()) phi[s.vertex[0]] = 0;  // with several sources the shift fits only the lowest
    for (const Eigen::Index i : removed_) phi[i] = 0;
    return phi;
  }

  /// @}

  /// \name Access
  /// @{

  /// The triangulation the heat flows on (intrinsic Delaunay, refined if asked).
  const Triangulation& triangulation() const { return *tri_; }
  /// What the construction did.
  const Heat_method_statistics& statistics() const { return stats_; }
  /// The time step `t`.
  double time_step() const { return stats_.time_step; }

  /// @}

private:
  struct Source {
    Input_location<FT> input;
    std::array<Eigen::Index, 3> vertex{};
    std::array<double, 3> weight{};
    std::array<double, 3> corner_distance{};  // from the point to each corner, in its face
    int count = 0;
  };

  static double mean_edge_length(const Triangulation& t) {
    double sum = 0;
    for (const Edge_index e : t.edges()) sum += Traits::to_double(t.length(e));
    return t.number_of_edges() > 0 ? sum / double(t.number_of_edges()) : 0;
  }

  Vertex_index input_vertex(vertex_descriptor v) const {
    const std::size_t i = vertex_number_(v);
    if (i >= input_vertices_.size()) throw Invalid_argument("Heat_method: the source is not a vertex of the input");
    return Vertex_index(size_type(i));
  }

  static bool same_location(const Input_location<FT>& a, const Input_location<FT>& b) {
    if (a.kind != b.kind) return false;
    if (a.is_vertex()) return a.vertex == b.vertex;
    if (a.is_edge()) return a.halfedge == b.halfedge && a.t == b.t;
    return a.face == b.face && a.barycentric == b.barycentric;
  }

  bool add_input_location(const Input_location<FT>& p) {
    for (const Source& s : sources_)
      if (same_location(s.input, p)) return false;
    Source s;
    s.input = p;
    const Delta_complex& input = tri_->correspondence().input();
    if (p.is_vertex()) {
      if (!p.vertex.is_valid() || p.vertex.idx() >= input_vertices_.size())
        throw Invalid_argument("Heat_method: the source is not a vertex of the input");
      s.vertex[0] = Eigen::Index(p.vertex.idx());  // input vertices keep their numbers in the triangulation
      s.weight[0] = 1;
      s.count = 1;
    } else {
      Face_index F = p.face;
      std::array<FT, 3> b = p.barycentric;
      if (p.is_edge()) {
        if (!p.halfedge.is_valid() || p.halfedge.idx() >= input.halfedge_capacity())
          throw Invalid_argument("Heat_method: the source's halfedge is not one of the input");
        Halfedge_index h = p.halfedge;
        FT t = p.t;
        if (!input.face(h).is_valid()) {  // a border halfedge: the point of its twin
          h = Delta_complex::opposite(h);
          t = FT(1) - t;
        }
        F = input.face(h);
        const Halfedge_index g = input.halfedge(F);
        // The point (1 - t) source(h) + t target(h), in F's corner order.
        const int k = g == h ? 0 : input.next(g) == h ? 1 : 2;
        b = {FT(0), FT(0), FT(0)};
        b[k] = FT(1) - t;
        b[(k + 1) % 3] = t;
      }
      if (!F.is_valid() || F.idx() >= input.face_capacity() || input.is_removed(F))
        throw Invalid_argument("Heat_method: the source's face is not a face of the input");
      if (!subdivision_) subdivision_ = std::make_unique<Common_subdivision<Triangulation>>(make_common_subdivision(*tri_));
      const Intrinsic_location<FT> q = to_intrinsic(*subdivision_, F, b);
      if (q.is_vertex()) {
        s.vertex[0] = Eigen::Index(q.vertex.idx());
        s.weight[0] = 1;
        s.count = 1;
      } else {
        const Halfedge_index h = tri_->halfedge(q.face);
        s.vertex = {Eigen::Index(tri_->source(h).idx()), Eigen::Index(tri_->target(h).idx()),
                    Eigen::Index(tri_->target(tri_->next(h)).idx())};
        for (int k = 0; k < 3; ++k) s.weight[k] = Traits::to_double(q.barycentric[k]);
        s.count = 3;
        // The distances from the point to the corners are straight in the face's layout.
        const double a = Traits::to_double(tri_->length(h)), bl = Traits::to_double(tri_->length(tri_->next(h))),
                     c = Traits::to_double(tri_->length(tri_->prev(h)));
        const double x2 = (a * a + c * c - bl * bl) / (2 * a), y2 = 2 * Traits::to_double(tri_->face_area(q.face)) / a;
        const double px = s.weight[1] * a + s.weight[2] * x2, py = s.weight[2] * y2;
        s.corner_distance = {std::hypot(px, py), std::hypot(px - a, py), std::hypot(px - x2, py - y2)};
      }
    }
    sources_.push_back(s);
    return true;
  }

  void factor_matrices() {
    const Triangulation& t = *tri_;
    n_ = Eigen::Index(t.complex().vertex_capacity());
    faces_ = internal::heat_faces(t);
    const Eigen::SparseMatrix<double> L = cotan_Laplacian(t);
    const Eigen::SparseMatrix<double> M = lumped_mass_matrix(t);
    // A vertex removed by refinement has an empty row: a unit diagonal there keeps both systems regular.
    Eigen::SparseMatrix<double> unit(n_, n_);
    std::vector<Eigen::Triplet<double>> ones;
    double diag_L = 0, diag_M = 0;
    for (Eigen::Index i = 0; i < n_; ++i) {
      if (M.coeff(i, i) == 0) {
        ones.emplace_back(i, i, 1.0);
        removed_.push_back(i);
      }
      diag_L += L.coeff(i, i);
      diag_M += M.coeff(i, i);
    }
    unit.setFromTriplets(ones.begin(), ones.end());
    const Eigen::SparseMatrix<double> A = M + stats_.time_step * L + unit;
    ordering_ = std::make_unique<internal::Fill_reducing_ordering>(A);
    heat_.compute(A, *ordering_);
    if (heat_.info() != Eigen::Success) throw Intrinsic_error("Heat_method: factoring the heat operator failed");
    // The Dirichlet heat operator: boundary vertices decoupled, with a unit diagonal (their heat is 0).
    interior_.resize(n_, n_);
    std::vector<Eigen::Triplet<double>> inner, border;
    for (const Vertex_index v : t.vertices()) {
      if (t.is_boundary(v)) border.emplace_back(v.idx(), v.idx(), 1.0);
      else inner.emplace_back(v.idx(), v.idx(), 1.0);
    }
    has_boundary_ = !border.empty();
    if (has_boundary_) {
      interior_.setFromTriplets(inner.begin(), inner.end());
      Eigen::SparseMatrix<double> boundary(n_, n_);
      boundary.setFromTriplets(border.begin(), border.end());
      // Its pattern is a part of A's, so A's ordering makes no more fill than in A.
      heat_Dirichlet_.compute(Eigen::SparseMatrix<double>(interior_ * A * interior_) + boundary + unit, *ordering_);
      if (heat_Dirichlet_.info() != Eigen::Success)
        throw Intrinsic_error("Heat_method: factoring the heat operator failed");
    }
    // L is singular (constants); L + eps M has the same solution with M-mean zero for a right-hand side summing
    // to zero on each component, whatever eps > 0: eps only needs to be small beside L and large beside rounding.
    const double eps = diag_M > 0 ? 1e-10 * diag_L / diag_M : 1e-10;
    poisson_.compute(L + eps * M + unit, *ordering_);  // the pattern of A
    if (poisson_.info() != Eigen::Success) throw Intrinsic_error("Heat_method: factoring the Poisson operator failed");
  }

  std::unique_ptr<Triangulation> tri_;
  mutable std::unique_ptr<Common_subdivision<Triangulation>> subdivision_;  // built at the first surface-point source
  std::function<std::size_t(vertex_descriptor)> vertex_number_;
  std::function<std::size_t(face_descriptor)> face_number_;
  std::vector<vertex_descriptor> input_vertices_;  // by vertex number
  std::vector<std::pair<face_descriptor, std::array<std::size_t, 3>>> face_corners_;  // by face number
  std::vector<Source> sources_;
  std::vector<internal::Heat_face> faces_;
  std::vector<Eigen::Index> removed_;
  Eigen::Index n_ = 0;
  std::unique_ptr<internal::Fill_reducing_ordering> ordering_;  // of A, shared by the three factorizations
  internal::Ordered_LDLT heat_, heat_Dirichlet_, poisson_;
  Eigen::SparseMatrix<double> interior_;  // the projection on the interior vertices
  bool has_boundary_ = false;
  Heat_method_statistics stats_;
};

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The heat method's distances from the vertex `source` of `tm` into `vdm`,
/// as `CGAL::Heat_method_3::estimate_geodesic_distances()`: builds a
/// `Heat_method` with `np` (see its constructor) and solves once.
template <class TriangleMesh, class VertexDistanceMap, class NamedParameters = parameters::Default_named_parameters>
void estimate_geodesic_distances(const TriangleMesh& tm, VertexDistanceMap vdm,
                                 typename boost::graph_traits<TriangleMesh>::vertex_descriptor source,
                                 const NamedParameters& np = parameters::default_values()) {
  Heat_method<TriangleMesh> hm(tm, np);
  hm.add_source(source);
  hm.estimate_geodesic_distances(vdm);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_HEAT_METHOD_H
