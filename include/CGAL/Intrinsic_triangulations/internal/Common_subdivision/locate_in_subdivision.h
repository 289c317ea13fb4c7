// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_LOCATE_IN_SUBDIVISION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_LOCATE_IN_SUBDIVISION_H

// A point of an input or intrinsic face located among the common subdivision's
// faces inside it, in the barycentric coordinates of that face: the map to the
// other side's coordinates is affine on each subdivision face (both faces are
// flat there), so the point is located in one of them and in a triangle of its
// fan, whose corners then carry it across exactly.

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class FT>
struct Subdivision_point {
  std::size_t face = 0;                    // the subdivision face
  std::array<std::size_t, 3> corners{};    // the fan triangle's corners, indices into the face's vertices
  std::array<FT, 3> lambda{};              // the point's barycentric coordinates in that triangle
};

// `faces`: the subdivision faces inside the face the point is given in; `bary(f, k)`: the coordinates of the
// k-th corner of subdivision face f in that face; `size(f)`: its number of corners; `b`: the point's
// coordinates (normalized). The face chosen is the one the point is deepest inside, so that a point on a
// shared side is given a consistent answer; degenerate fan triangles are skipped. Empty if no face is usable.
template <class Traits, class FT, class Faces, class Bary, class Size>
std::optional<Subdivision_point<FT>> locate_in_subdivision(const Faces& faces, const Bary& bary, const Size& size,
                                                           const std::array<FT, 3>& b) {
  const FT px = b[1], py = b[2];
  // Orientation of (a, b, p) in the plane of the coordinates (b1, b2): an affine image of the face.
  const auto orient = [](const FT& ax, const FT& ay, const FT& bx, const FT& by, const FT& cx, const FT& cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  };
  double best_depth = -std::numeric_limits<double>::infinity();
  std::optional<std::size_t> best;
  for (const std::size_t f : faces) {
    const std::size_t m = size(f);
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < m; ++k) {
      const auto& a = bary(f, k);
      const auto& c = bary(f, (k + 1) % m);
      const double ex = Traits::to_double(c[1] - a[1]), ey = Traits::to_double(c[2] - a[2]);
      const double len = std::sqrt(ex * ex + ey * ey);
      if (!(len > 0)) continue;
      depth = (std::min)(depth, Traits::to_double(orient(a[1], a[2], c[1], c[2], px, py)) / len);
    }
    if (depth > best_depth) {
      best_depth = depth;
      best = f;
    }
  }
  if (!best) return std::nullopt;
  Subdivision_point<FT> r;
  r.face = *best;
  const std::size_t m = size(r.face);
  r.lambda = {FT(1), FT(0), FT(0)};
  std::size_t tri_k = 1;
  double best_min = -std::numeric_limits<double>::infinity();
  const auto& a = bary(r.face, 0);
  for (std::size_t k = 1; k + 1 < m; ++k) {
    const auto& q = bary(r.face, k);
    const auto& c = bary(r.face, k + 1);
    const FT area = orient(a[1], a[2], q[1], q[2], c[1], c[2]);
    if (!(area > FT(0))) continue;
    const std::array<FT, 3> l{orient(px, py, q[1], q[2], c[1], c[2]) / area,
                              orient(a[1], a[2], px, py, c[1], c[2]) / area,
                              orient(a[1], a[2], q[1], q[2], px, py) / area};
    const double mn = (std::min)({Traits::to_double(l[0]), Traits::to_double(l[1]), Traits::to_double(l[2])});
    if (mn > best_min) {
      best_min = mn;
      r.lambda = l;
      tri_k = k;
    }
  }
  r.corners = {0, tri_k % m, (tri_k + 1) % m};
  return r;
}

// The point's coordinates on the other side: the fan triangle's corners' coordinates there, weighted.
template <class FT, class Bary>
std::array<FT, 3> carry_across(const Subdivision_point<FT>& p, const Bary& other) {
  std::array<FT, 3> out{FT(0), FT(0), FT(0)};
  for (int i = 0; i < 3; ++i) {
    const auto& ob = other(p.face, p.corners[i]);
    for (int j = 0; j < 3; ++j) out[j] = out[j] + p.lambda[i] * ob[j];
  }
  return out;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_LOCATE_IN_SUBDIVISION_H
