// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_HEAT_METHOD_OPERATORS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_HEAT_METHOD_OPERATORS_H

// The per-face operators of the heat method on an intrinsic triangulation: the
// gradient of a piecewise-linear function, its normalization, and the
// integrated divergence of the resulting face vector field, all from a planar
// layout of each face computed from its three lengths (in double: the linear
// algebra of the method is in double).

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <Eigen/Core>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// One face: its corners (intrinsic vertex indices, counterclockwise) and, for
// each corner i, the side opposite it turned by a quarter turn towards the
// corner, divided by twice the area: the gradient of the hat function of
// corner i on the face. `area` weighs the face in the divergence.
struct Heat_face {
  std::array<Eigen::Index, 3> corner{};
  std::array<std::array<double, 2>, 3> hat_gradient{};
  double area = 0;
};

// The faces of `t` laid out in the plane from their side lengths: corner 0 at
// the origin, corner 1 on the positive x axis, corner 2 above it (its height
// from the traits' area, which is accurate on needles where the cosine law
// is not).
template <class Tri>
std::vector<Heat_face> heat_faces(const Tri& t) {
  using Traits = typename Tri::Traits_type;
  std::vector<Heat_face> out;
  out.reserve(t.number_of_faces());
  for (const Face_index f : t.faces()) {
    const Halfedge_index h0 = t.halfedge(f), h1 = t.next(h0), h2 = t.next(h1);
    const double a = Traits::to_double(t.length(h0));  // corner 0 to corner 1
    const double b = Traits::to_double(t.length(h1));  // corner 1 to corner 2
    const double c = Traits::to_double(t.length(h2));  // corner 2 to corner 0
    Heat_face hf;
    hf.corner = {Eigen::Index(t.source(h0).idx()), Eigen::Index(t.target(h0).idx()),
                 Eigen::Index(t.target(h1).idx())};
    hf.area = Traits::to_double(t.face_area(f));
    const double x2 = (a * a + c * c - b * b) / (2 * a), y2 = 2 * hf.area / a;
    const std::array<std::array<double, 2>, 3> p{{{0.0, 0.0}, {a, 0.0}, {x2, y2}}};
    for (int i = 0; i < 3; ++i) {
      const auto& q = p[(i + 1) % 3];
      const auto& r = p[(i + 2) % 3];
      // The side q -> r is counterclockwise; turned by +90 degrees it points into the face, towards corner i.
      const double ex = r[0] - q[0], ey = r[1] - q[1];
      const double s = hf.area > 0 ? 1 / (2 * hf.area) : 0;
      hf.hat_gradient[i] = {-ey * s, ex * s};
    }
    out.push_back(hf);
  }
  return out;
}

// The right-hand side of the Poisson step: for the heat `u` (per intrinsic
// vertex), the unit field X = -grad u / |grad u| on each face, and per vertex
// i the integral of X . grad(hat_i), so that the solution phi of L phi = b
// has grad phi closest to X in the least-squares sense. Faces where u is
// constant (to double precision) contribute nothing.
inline Eigen::VectorXd heat_divergence(const std::vector<Heat_face>& faces, const Eigen::VectorXd& u) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(u.size());
  for (const Heat_face& f : faces) {
    double gx = 0, gy = 0;
    for (int i = 0; i < 3; ++i) {
      gx += u[f.corner[i]] * f.hat_gradient[i][0];
      gy += u[f.corner[i]] * f.hat_gradient[i][1];
    }
    const double norm = std::hypot(gx, gy);
    if (!(norm > 0) || !std::isfinite(norm)) continue;
    const double xx = -gx / norm, xy = -gy / norm;
    for (int i = 0; i < 3; ++i)
      b[f.corner[i]] += f.area * (xx * f.hat_gradient[i][0] + xy * f.hat_gradient[i][1]);
  }
  return b;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_HEAT_METHOD_OPERATORS_H
