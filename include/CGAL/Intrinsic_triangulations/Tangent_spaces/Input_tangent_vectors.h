// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_TANGENT_SPACES_INPUT_TANGENT_VECTORS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_TANGENT_SPACES_INPUT_TANGENT_VECTORS_H

/// \file Tangent_spaces/Input_tangent_vectors.h
/// Tangent vectors of the input surface in 3D and in the signposts' angle
/// coordinates, converted both ways.

#include <CGAL/Intrinsic_triangulations/Correspondence/Signposts.h>
#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/input_directions.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// The tangent spaces of the input of a triangulation with `Signposts`, in
/// 3D. A tangent vector at an input location is the complex number
/// `r exp(i phi)`, `phi` a direction in the location's angle coordinates
/// (those of `Signposts`, see its class comment), and a 3D vector of length
/// `r` in the location's tangent plane:
/// - in input face `f`: the face's plane, with the frame `(e1, e2)`, `e1` the
///   unit direction of `halfedge(f)` and `e2 = n x e1` (`n` the face's unit
///   normal, its corners counterclockwise): `phi` is the angle from `e1` towards
///   `e2`, so a 2D vector `(x, y)` in that frame is `z = x + i y`;
/// - on input halfedge `g`: the plane orthogonal to the normalized sum of the
///   unit normals of its one or two faces, `e1` along `g`, `e2 = n x e1`
///   (pointing into `face(g)`);
/// - at input vertex `w`: the plane orthogonal to its area-weighted normal
///   (the sum of the cross products of the corners of its faces). The rescaled
///   angle coordinates map to it piecewise linearly: the input halfedges
///   leaving `w`, at `input_angle(g)`, go to the directions of their
///   projections on the plane, and the wedges between them linearly (on the
///   boundary the exterior directions `(pi, 2 pi)` go linearly to the rest of
///   the circle). This needs the projections to turn counterclockwise around
///   the normal in the order of the halfedges, as on any vertex whose star is a
///   graph over its tangent plane (\pre).
///
/// A 3D vector converted to angle coordinates keeps its length, and its
/// direction is that of its projection on the tangent plane.
///
/// The intrinsic vertices' angle coordinates are those of their input
/// locations (`Signposts::vertex_location()`): the conversion of a vector at an
/// intrinsic vertex is that at its location, and tangent vectors of the
/// smoothest field or of `Angle_coordinates::transport()` become 3D vectors
/// with `to_vector_3(sp.vertex_location(v), z)`.
///
/// \tparam Traits the triangulation's traits.
template <class Traits>
class Input_tangent_spaces {
public:
  /// A 3D vector.
  using Vector_3 = std::array<double, 3>;
  /// A location on the input.
  using Location = Input_location<typename Traits::FT>;

  /// The tangent spaces of the input of `sp`, with the 3D point of each
  /// input vertex given by `point(Vertex_index w)` (any type with `x()`,
  /// `y()`, `z()`: CGAL points), e.g. the points of the mesh the
  /// triangulation was built from, by vertex index.
  template <class PointFunction>
  Input_tangent_spaces(const Signposts<Traits>& sp, const PointFunction& point) : sp_(&sp) {
    const Delta_complex& in = sp.input();
    p_.resize(in.vertex_capacity());
    for (const Vertex_index w : in.vertices()) {
      const auto q = point(w);
      p_[w.idx()] = {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    }
  }

  /// The unit normal of the tangent plane at `l`.
  Vector_3 normal(const Location& l) const { return frame(l).n; }

  /// The 3D vector of the tangent vector `z` at `l` (see the class comment).
  Vector_3 to_vector_3(const Location& l, const std::complex<double>& z) const {
    const Frame f = frame(l);
    const double r = std::abs(z);
    if (r == 0) return {0, 0, 0};
    const double beta = f.fan.empty() ? std::arg(z) : to_plane_angle(f, internal::wrap_angle(std::arg(z)));
    return add(scaled(f.e1, r * std::cos(beta)), scaled(f.e2, r * std::sin(beta)));
  }

  /// The tangent vector at `l`, in its angle coordinates, of the 3D vector `x`
  /// (see the class comment).
  std::complex<double> from_vector_3(const Location& l, const Vector_3& x) const {
    const Frame f = frame(l);
    const double r = norm(x), a = dot(x, f.e1), b = dot(x, f.e2);
    if (r == 0 || (a == 0 && b == 0)) return 0;
    const double beta = std::atan2(b, a);
    return std::polar(r, f.fan.empty() ? beta : from_plane_angle(f, internal::wrap_angle(beta)));
  }

private:
  struct Frame {
    Vector_3 n{}, e1{}, e2{};
    // At a vertex: the (angle coordinate, plane angle) of each outgoing
    // halfedge, increasing, closed by (2 pi, 2 pi).
    std::vector<std::pair<double, double>> fan;
  };

  static Vector_3 sub(const Vector_3& a, const Vector_3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
  static Vector_3 add(const Vector_3& a, const Vector_3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
  static Vector_3 scaled(const Vector_3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
  static double dot(const Vector_3& a, const Vector_3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static double norm(const Vector_3& a) { return std::sqrt(dot(a, a)); }
  static Vector_3 cross(const Vector_3& a, const Vector_3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  static Vector_3 unit(const Vector_3& a) {
    const double l = norm(a);
    if (!(l > 0)) throw Invalid_geometry("Input_tangent_spaces: a degenerate input face or edge");
    return scaled(a, 1 / l);
  }

  Vector_3 vec(Halfedge_index g) const {
    const Delta_complex& in = sp_->input();
    return sub(p_[in.target(g).idx()], p_[in.source(g).idx()]);
  }
  // Twice the area vector of the face of g (not border).
  Vector_3 face_cross(Halfedge_index g) const { return cross(vec(g), vec(sp_->input().next(g))); }

  Frame frame(const Location& l) const {
    const Delta_complex& in = sp_->input();
    Frame f;
    if (l.is_face()) {
      const Halfedge_index g = in.halfedge(l.face);
      f.n = unit(face_cross(g));
      f.e1 = unit(vec(g));
    } else if (l.is_edge()) {
      const Halfedge_index g = l.halfedge, o = Delta_complex::opposite(g);
      Vector_3 n{0, 0, 0};
      for (const Halfedge_index k : {g, o})
        if (!in.is_border(k)) n = add(n, unit(face_cross(k)));
      f.n = unit(n);
      f.e1 = unit(vec(g));
    } else {
      vertex_frame(l.vertex, f);
      return f;
    }
    f.e2 = cross(f.n, f.e1);
    return f;
  }

  void vertex_frame(Vertex_index w, Frame& f) const {
    const Delta_complex& in = sp_->input();
    const Halfedge_index first = Delta_complex::opposite(in.halfedge(w));
    std::vector<Halfedge_index> out;
    Vector_3 n{0, 0, 0};
    Halfedge_index h = first;
    for (size_type k = 0, d = in.degree(w); k < d; ++k) {
      out.push_back(h);
      if (in.is_border(h)) break;
      n = add(n, face_cross(h));
      h = Delta_complex::opposite(in.prev(h));
      if (h == first) break;
    }
    f.n = unit(n);
    const auto project = [&](const Vector_3& x) { return sub(x, scaled(f.n, dot(x, f.n))); };
    f.e1 = unit(project(vec(first)));
    f.e2 = cross(f.n, f.e1);
    double last = 0;
    for (const Halfedge_index g : out) {
      const Vector_3 x = project(vec(g));
      double beta = g == first ? 0.0 : internal::wrap_angle(std::atan2(dot(x, f.e2), dot(x, f.e1)));
      if (g != first && !(beta > last))
        throw Invalid_geometry("Input_tangent_spaces: the edges at input vertex " + std::to_string(w.idx()) +
                               " do not turn counterclockwise around its normal");
      f.fan.emplace_back(sp_->input_angle(g), beta);
      last = beta;
    }
    f.fan.emplace_back(internal::two_pi, internal::two_pi);
  }

  // Piecewise-linear maps between the angle coordinates and the plane angles.
  template <bool forward> static double interpolate(const Frame& f, double x) {
    const auto key = [](const std::pair<double, double>& p) { return forward ? p.first : p.second; };
    const auto val = [](const std::pair<double, double>& p) { return forward ? p.second : p.first; };
    for (std::size_t k = 0; k + 1 < f.fan.size(); ++k) {
      const double a = key(f.fan[k]), b = key(f.fan[k + 1]);
      if (x >= a && x < b) return val(f.fan[k]) + (x - a) * (val(f.fan[k + 1]) - val(f.fan[k])) / (b - a);
    }
    return val(f.fan.front());
  }
  static double to_plane_angle(const Frame& f, double phi) { return interpolate<true>(f, phi); }
  static double from_plane_angle(const Frame& f, double beta) { return interpolate<false>(f, beta); }

  const Signposts<Traits>* sp_;
  std::vector<Vector_3> p_;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_TANGENT_SPACES_INPUT_TANGENT_VECTORS_H
