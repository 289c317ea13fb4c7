// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_INPUT_DIRECTIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_INPUT_DIRECTIONS_H

// The input surface of the signposts: its connectivity and lengths, and at each
// input vertex its outgoing halfedges in counterclockwise order with their
// direction angles in the vertex's rescaled angle coordinates (the angle sum
// normalized to 2 pi, or to pi on the boundary; zero along the opposite of the
// vertex's halfedge, so that on the boundary the order runs through the
// interior from the incoming border edge's interior side, at 0, to the
// outgoing border halfedge, at pi).

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

inline constexpr double two_pi = 2 * std::numbers::pi;

// x brought into [0, 2 pi).
inline double wrap_angle(double x) {
  x = std::fmod(x, two_pi);
  if (x < 0) x += two_pi;
  return x < two_pi ? x : 0.0;
}

template <class FT>
struct Signpost_input {
  Delta_complex mesh;
  std::vector<FT> length;                 // per input edge, as given
  std::vector<double> len;                // the same in double (the walks' layouts)
  std::vector<double> angle;              // per input halfedge: its direction at its source
  std::vector<double> angle_sum;          // per input vertex: the sum of its corner angles
  std::vector<size_type> first_out;       // per input vertex: its range in `out`
  std::vector<Halfedge_index> out;        // the outgoing halfedges, counterclockwise from the reference

  // The corner angle of face(h) at source(h), between h and the side before it.
  double corner_at_source(Halfedge_index h) const {
    const Halfedge_index p = mesh.prev(h);
    return corner_angle(len[mesh.next(h).idx() / 2], len[h.idx() / 2], len[p.idx() / 2]);
  }

  // Factor from true angles at input vertex w to its rescaled coordinates.
  double rescale(Vertex_index w) const {
    return (mesh.is_border(w) ? std::numbers::pi : two_pi) / angle_sum[w.idx()];
  }

  template <class Lengths, class ToDouble>
  void build(const Delta_complex& dc, const Lengths& lengths, ToDouble to_double) {
    mesh = dc;
    length.assign(lengths.begin(), lengths.end());
    len.resize(length.size());
    for (std::size_t e = 0; e < length.size(); ++e) len[e] = to_double(length[e]);
    const size_type nv = mesh.vertex_capacity();
    angle.assign(mesh.halfedge_capacity(), 0.0);
    angle_sum.assign(nv, 0.0);
    first_out.assign(nv + 1, 0);
    out.clear();
    out.reserve(mesh.halfedge_capacity());
    std::vector<double> cumulative;
    for (size_type vi = 0; vi < nv; ++vi) {
      first_out[vi] = size_type(out.size());
      const Vertex_index v(vi);
      if (mesh.is_removed(v)) continue;
      const Halfedge_index first = Delta_complex::opposite(mesh.halfedge(v));
      Halfedge_index h = first;
      double sum = 0;
      cumulative.clear();
      // One walk around v (the mesh is valid: it ends at first or at the border).
      for (;;) {
        out.push_back(h);
        cumulative.push_back(sum);
        if (mesh.is_border(h)) break;  // the outgoing border halfedge ends a boundary vertex's fan
        sum += corner_at_source(h);
        h = Delta_complex::opposite(mesh.prev(h));
        if (h == first) break;
      }
      angle_sum[vi] = sum;
      const bool boundary = mesh.is_border(v);
      const double s = (boundary ? std::numbers::pi : two_pi) / sum;
      for (std::size_t k = 0; k < cumulative.size(); ++k)
        angle[out[first_out[vi] + k].idx()] = cumulative[k] * s;
      if (boundary) angle[out.back().idx()] = std::numbers::pi;
    }
    first_out[nv] = size_type(out.size());
  }

  // The outgoing halfedge of w whose wedge (up to the next one
  // counterclockwise) holds direction phi: the last one at or before phi.
  Halfedge_index wedge_at(Vertex_index w, double phi) const {
    const auto b = out.begin() + first_out[w.idx()], e = out.begin() + first_out[w.idx() + 1];
    auto it = std::upper_bound(b, e, phi, [&](double x, Halfedge_index h) { return x < angle[h.idx()]; });
    if (it == b) return *b;
    --it;
    // A boundary vertex's last direction (its border halfedge) starts no wedge.
    if (mesh.is_border(*it) && it != b) --it;
    return *it;
  }

  // The outgoing halfedge of w along direction phi exactly, or null.
  Halfedge_index along(Vertex_index w, double phi) const {
    const auto b = out.begin() + first_out[w.idx()], e = out.begin() + first_out[w.idx() + 1];
    auto it = std::lower_bound(b, e, phi, [&](Halfedge_index h, double x) { return angle[h.idx()] < x; });
    if (it != e && angle[it->idx()] == phi) return *it;
    return Halfedge_index();
  }
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_INPUT_DIRECTIONS_H
