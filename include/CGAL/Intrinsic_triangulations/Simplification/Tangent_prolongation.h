// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_TANGENT_PROLONGATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_TANGENT_PROLONGATION_H

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>

#include <Eigen/Sparse>

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <string>
#include <numbers>
#include <vector>

/// \file Simplification/Tangent_prolongation.h
/// The complex prolongation of tangent vectors from a coarse (simplified)
/// triangulation to the vertices of its input, through `Tracked_points`.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// For each input vertex, the tracked point that marks its reference
/// direction (made by `add_tangent_reference_points()`).
struct Tangent_reference_points {
  /// `point[i]`: the index in `Tracked_points` of the reference point of input vertex `i`.
  std::vector<std::size_t> point;
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// Registers, for each input vertex `v`, a tracked point on its reference
/// halfedge `r = opposite(halfedge(v))` (outgoing from `v`), at `fraction` of
/// its length from `v`. Its location in a later triangulation gives the
/// direction of the input vertex's reference in the faces there (used by
/// `tangent_prolongation_matrix()`). Call it on the triangulation as built,
/// before any operation.
/// \throws Invalid_argument if `t` was already changed or `fraction` is not in (0,1).
template <class Traits>
Tangent_reference_points add_tangent_reference_points(Intrinsic_triangulation<Traits, Tracked_points>& t,
                                                      double fraction = 0.25) {
  if (!(fraction > 0 && fraction < 1)) throw Invalid_argument("add_tangent_reference_points: fraction not in (0,1)");
  if (t.complex().vertex_capacity() != t.number_of_input_vertices() ||
      t.number_of_faces() != t.complex().face_capacity() ||
      t.correspondence().number_of_points() != t.number_of_input_vertices())
    throw Invalid_argument("add_tangent_reference_points: call it on the triangulation as built, before any operation "
                           "or added point");
  Tangent_reference_points refs;
  refs.point.resize(t.number_of_input_vertices());
  for (const Vertex_index v : t.vertices()) {
    const Halfedge_index r = t.opposite(t.halfedge(v));  // interior: halfedge(v) is the border one on the boundary
    const Face_index f = t.face(r);
    const Halfedge_index hf = t.halfedge(f);
    // Coordinates along r: (1 - fraction) at source(r) = v, fraction at target(r).
    std::array<double, 3> b{0, 0, 0};
    const int at_source = hf == r ? 0 : (t.next(hf) == r ? 1 : 2);
    b[at_source] = 1 - fraction;
    b[(at_source + 1) % 3] = fraction;
    refs.point[v.idx()] = t.correspondence().add_point(t, f, b);
  }
  return refs;
}

namespace internal {

// Faces laid out in one plane by unfolding across edges from a start face
// (its layout: source(halfedge(f)) at the origin, target on the +x axis).
template <class Tri>
class Face_unfolding {
  using Point = Vector_2<double>;

public:
  Face_unfolding(const Tri& t, Face_index start) : t_(t) {
    const auto l = sides(start);
    add(start, face_layout(l[0], l[1], l[2]));
  }

  // The corners (in the order of halfedge(f)) of f in the layout, unfolding
  // breadth-first up to `limit` faces; false if f was not reached.
  bool corners(Face_index f, std::array<Point, 3>& out, std::size_t limit = 256) {
    while (true) {
      for (std::size_t k = 0; k < faces_.size(); ++k)
        if (faces_[k] == f) { out = corners_[k]; return true; }
      if (next_ >= faces_.size() || faces_.size() >= limit) return false;
      expand(next_++);
    }
  }

private:
  std::array<double, 3> sides(Face_index f) const {
    const Halfedge_index h = t_.halfedge(f);
    return {len(h), len(t_.next(h)), len(t_.prev(h))};
  }
  double len(Halfedge_index h) const { return Tri::Traits_type::to_double(t_.length(h)); }
  void add(Face_index f, const std::array<Point, 3>& c) { faces_.push_back(f); corners_.push_back(c); }
  bool seen(Face_index f) const {
    for (const Face_index g : faces_)
      if (g == f) return true;
    return false;
  }
  void expand(std::size_t k) {
    const Face_index f = faces_[k];
    Halfedge_index h = t_.halfedge(f);
    for (int i = 0; i < 3; ++i, h = t_.next(h)) {
      const Halfedge_index o = t_.opposite(h);
      if (t_.complex().is_border(o)) continue;
      const Face_index g = t_.face(o);
      if (seen(g)) continue;
      // h runs corners_[k][i] -> corners_[k][(i+1)%3]; o runs back, its apex left of it.
      const Point ps = corners_[k][(i + 1) % 3], pt = corners_[k][i];
      const Point apex =
          apex_left_of<Base_frame::measured_direction_or_x_axis>(ps, pt, len(o), len(t_.prev(o)), len(t_.next(o)));
      const Halfedge_index hg = t_.halfedge(g);
      std::array<Point, 3> c;
      if (hg == o) c = {ps, pt, apex};
      else if (hg == t_.next(o)) c = {pt, apex, ps};
      else c = {apex, ps, pt};
      add(g, c);
    }
  }

  const Tri& t_;
  std::vector<Face_index> faces_;
  std::vector<std::array<Point, 3>> corners_;
  std::size_t next_ = 0;
};

// The angle of the outgoing halfedge `out` (source c) in c's tangent frame:
// the corner angles summed counterclockwise from c's reference
// opposite(halfedge(c)), times 2 pi (pi on the boundary) / angle sum.
template <class Tri>
double frame_angle(const Tri& t, Halfedge_index out) {
  const Vertex_index c = t.source(out);
  Halfedge_index r = t.opposite(t.halfedge(c));
  double a = 0;
  for (size_type guard = 0; r != out && guard <= t.degree(c); ++guard) {
    a += t.corner_angle(t.prev(r));
    r = t.opposite(t.prev(r));
  }
  const double full = t.is_boundary(c) ? std::numbers::pi : 2 * std::numbers::pi;
  return a * full / t.angle_sum(c);
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// The complex prolongation of tangent vectors (input vertices x coarse
/// vertices, columns numbered as in `prolongation_matrix()`).
///
/// **Tangent frames.** A tangent vector at a vertex `c` is the complex number
/// `r exp(i psi)`: length `r`, angle `psi` counterclockwise from the
/// reference direction, the outgoing halfedge `opposite(halfedge(c))`, with
/// the angles around `c` rescaled by `2 pi / angle_sum(c)` (`pi /
/// angle_sum(c)` on the boundary) so that a full turn is `2 pi` (half a turn
/// `pi`). Input vertices use the same convention in the input triangulation
/// (their `halfedge()` as built); coarse vertices in `t`.
///
/// **Rows.** Input vertex `i` lies in a face of `t` with barycentric
/// coordinates `b_k` (or is still vertex `c` of `t`: then one corner with
/// `b = 1`). A coarse vector `z` at corner `k` is transported into the face's
/// layout (rotated so that the corner's edges match their frame angles), and
/// read in the input vertex's frame, whose reference direction in the layout
/// is that from the input vertex to its reference point (see
/// `add_tangent_reference_points()`; the faces between them are unfolded).
/// So `P(i, k) = b_k exp(i (beta_k - phi_k - gamma_i))`, with `beta_k` and
/// `phi_k` the layout and frame angles of the corner's outgoing edge and
/// `gamma_i` the layout angle of the input vertex's reference. The moduli of
/// a row sum to 1. The input vertex's own rescaling is taken as the identity
/// at its (flattened) place. On a flat mesh a constant vector field is
/// prolonged exactly; on a curved one the reference direction is a finite
/// difference (to the reference point).
/// \throws Invalid_argument if `refs` does not belong to `t` (wrong size).
template <class Traits>
Eigen::SparseMatrix<std::complex<double>>
tangent_prolongation_matrix(const Intrinsic_triangulation<Traits, Tracked_points>& t,
                            const Tangent_reference_points& refs,
                            Prolongation_columns columns = Prolongation_columns::live_vertices) {
  using Tri = Intrinsic_triangulation<Traits, Tracked_points>;
  const Tracked_points& tp = t.correspondence();
  if (refs.point.size() != tp.number_of_input_vertices())
    throw Invalid_argument("tangent_prolongation_matrix: reference points of another triangulation");
  Eigen::Index ncols = 0;
  const std::vector<Eigen::Index> col = internal::prolongation_column_of_vertex(t, columns, ncols);
  const Eigen::Index rows = Eigen::Index(tp.number_of_input_vertices());
  std::vector<Eigen::Triplet<std::complex<double>>> trip;
  trip.reserve(3 * std::size_t(rows));
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Surface_location l = tp.location(std::size_t(i));
    // The face holding the input vertex (for a live vertex, the face of its reference halfedge) and the
    // coordinates there.
    Face_index f;
    std::array<double, 3> b{0, 0, 0};
    if (l.vertex.is_valid()) {
      const Halfedge_index r = t.opposite(t.halfedge(l.vertex));
      f = t.face(r);
      const Halfedge_index hf = t.halfedge(f);
      b[hf == r ? 0 : (t.next(hf) == r ? 1 : 2)] = 1;
    } else {
      f = l.face;
      b = l.bary;
    }
    internal::Face_unfolding<Tri> unfolding(t, f);
    std::array<internal::Vector_2<double>, 3> cf;
    unfolding.corners(f, cf);
    const internal::Vector_2<double> p = internal::point_at(cf, b);
    const Surface_location lr = tp.location(refs.point[std::size_t(i)]);
    std::array<internal::Vector_2<double>, 3> cr;
    if (!lr.face.is_valid() || !unfolding.corners(lr.face, cr))
      throw Invalid_argument("tangent_prolongation_matrix: the reference point of input vertex " +
                             std::to_string(i) + " is too far from it");
    const internal::Vector_2<double> q = internal::point_at(cr, lr.bary);
    const double gamma = std::atan2(q.y - p.y, q.x - p.x);
    Halfedge_index h = t.halfedge(f);
    for (int k = 0; k < 3; ++k, h = t.next(h)) {
      if (!(b[k] > 0)) continue;
      const internal::Vector_2<double> from = cf[k], to = cf[(k + 1) % 3];
      const double beta = std::atan2(to.y - from.y, to.x - from.x);
      const double phi = internal::frame_angle(t, h);
      trip.emplace_back(i, col[t.source(h).idx()], std::polar(b[k], beta - phi - gamma));
    }
  }
  Eigen::SparseMatrix<std::complex<double>> P(rows, ncols);
  P.setFromTriplets(trip.begin(), trip.end());
  return P;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_TANGENT_PROLONGATION_H
