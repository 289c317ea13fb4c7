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
#include <CGAL/Intrinsic_triangulations/internal/Signposts/lazy_arrays.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

inline constexpr double two_pi = 2 * std::numbers::pi;

// x brought into [0, 2 pi).
inline double wrap_angle(double x) {
  // fmod is exact: within (-2 pi, 2 pi) it returns x itself, so the call is skipped there.
  if (!(x > -two_pi && x < two_pi)) x = std::fmod(x, two_pi);
  if (x < 0) x += two_pi;
  return x < two_pi ? x : 0.0;
}

// The directions of a vertex are computed when a walk, a query or an
// operation first reaches it (`star`), by the same code in the same order as
// for every vertex at once: the values do not depend on when they are made.
// The const readers fill these caches, so they are not thread safe.
template <class FT>
class Signpost_input {
public:
  Delta_complex mesh;
  std::vector<FT> length;  // per input edge, as given

  // The lengths in double (the walks' layouts): `length` itself when FT is double.
  const std::vector<double>& len() const {
    if constexpr (std::is_same_v<FT, double>) return length;
    else return len_;
  }

  template <class Lengths, class ToDouble>
  void build(const Delta_complex& dc, const Lengths& lengths, ToDouble to_double) {
    mesh = dc;
    length.assign(lengths.begin(), lengths.end());
    if constexpr (!std::is_same_v<FT, double>) {
      len_.resize(length.size());
      for (std::size_t e = 0; e < length.size(); ++e) len_[e] = to_double(length[e]);
    } else {
      (void)to_double;
    }
    angle_ = Zeroed_vector<double>(mesh.halfedge_capacity());
    angle_sum_ = Zeroed_vector<double>(mesh.vertex_capacity());
    ready_ = Zeroed_vector<unsigned char>(mesh.vertex_capacity());
  }

  // The direction of input halfedge g at its source (0 for a removed one).
  double angle(Halfedge_index g) const {
    star(mesh.source(g));
    return angle_[g.idx()];
  }
  // The sum of the corner angles at input vertex w.
  double angle_sum(Vertex_index w) const {
    star(w);
    return angle_sum_[w.idx()];
  }
  // Factor from true angles at input vertex w to its rescaled coordinates.
  double rescale(Vertex_index w) const {
    return (mesh.is_border(w) ? std::numbers::pi : two_pi) / angle_sum(w);
  }

  // The corner angle of face(h) at source(h), between h and the side before it.
  double corner_at_source(Halfedge_index h) const {
    const Halfedge_index p = mesh.prev(h);
    const std::vector<double>& l = len();
    return corner_angle(l[mesh.next(h).idx() / 2], l[h.idx() / 2], l[p.idx() / 2]);
  }

  // Calls f(g) for the outgoing halfedges g of w, counterclockwise from the
  // reference (the opposite of halfedge(w)); on the boundary the outgoing
  // border halfedge is the last.
  template <class F> void for_each_out(Vertex_index w, F f) const {
    const Halfedge_index first = Delta_complex::opposite(mesh.halfedge(w));
    Halfedge_index h = first;
    // One walk around w (the mesh is valid: it ends at first or at the border).
    for (;;) {
      f(h);
      if (mesh.is_border(h)) break;  // the outgoing border halfedge ends a boundary vertex's fan
      h = Delta_complex::opposite(mesh.prev(h));
      if (h == first) break;
    }
  }

  // The outgoing halfedge of w whose wedge (up to the next one
  // counterclockwise) holds direction phi: the last one at or before phi.
  Halfedge_index wedge_at(Vertex_index w, double phi) const {
    const std::vector<Halfedge_index>& out = out_of(w);
    const auto b = out.begin(), e = out.end();
    auto it = std::upper_bound(b, e, phi, [&](double x, Halfedge_index h) { return x < angle_[h.idx()]; });
    if (it == b) return *b;
    --it;
    // A boundary vertex's last direction (its border halfedge) starts no wedge.
    if (mesh.is_border(*it) && it != b) --it;
    return *it;
  }

  // The outgoing halfedge of w along direction phi exactly, or null.
  Halfedge_index along(Vertex_index w, double phi) const {
    const std::vector<Halfedge_index>& out = out_of(w);
    const auto b = out.begin(), e = out.end();
    auto it = std::lower_bound(b, e, phi, [&](Halfedge_index h, double x) { return angle_[h.idx()] < x; });
    if (it != e && angle_[it->idx()] == phi) return *it;
    return Halfedge_index();
  }

  // Makes the directions of w's outgoing halfedges and w's angle sum.
  void star(Vertex_index w) const {
    if (!w.is_valid() || ready_[w.idx()]) return;
    ready_[w.idx()] = 1;
    if (mesh.is_removed(w)) return;
    double sum = 0;
    out_.clear();
    cumulative_.clear();
    for_each_out(w, [&](Halfedge_index h) {
      out_.push_back(h);
      cumulative_.push_back(sum);
      if (!mesh.is_border(h)) sum += corner_at_source(h);
    });
    angle_sum_[w.idx()] = sum;
    const bool boundary = mesh.is_border(w);
    const double s = (boundary ? std::numbers::pi : two_pi) / sum;
    for (std::size_t k = 0; k < cumulative_.size(); ++k) angle_[out_[k].idx()] = cumulative_[k] * s;
    if (boundary) angle_[out_.back().idx()] = std::numbers::pi;
  }

  // Every vertex's directions (per input halfedge), as one array.
  std::vector<double> all_angles() const {
    for (size_type w = 0; w < mesh.vertex_capacity(); ++w) star(Vertex_index(w));
    return std::vector<double>(angle_.begin(), angle_.end());
  }

private:
  // w's outgoing halfedges in order, with their directions made.
  const std::vector<Halfedge_index>& out_of(Vertex_index w) const {
    star(w);
    out_.clear();
    for_each_out(w, [&](Halfedge_index h) { out_.push_back(h); });
    return out_;
  }

  std::vector<double> len_;                         // the lengths in double, when FT is not double
  mutable Zeroed_vector<double> angle_;             // per input halfedge, made with its source's star
  mutable Zeroed_vector<double> angle_sum_;         // per input vertex
  mutable Zeroed_vector<unsigned char> ready_;      // per input vertex: its star is made
  mutable std::vector<Halfedge_index> out_;         // scratch: a star's halfedges
  mutable std::vector<double> cumulative_;          // scratch: a star's cumulative angles
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_INPUT_DIRECTIONS_H
