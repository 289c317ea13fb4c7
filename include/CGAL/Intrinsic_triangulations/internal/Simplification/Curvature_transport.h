// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_CURVATURE_TRANSPORT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_CURVATURE_TRANSPORT_H

// The state behind Simplification::Curvature_transport_cost (the error metric
// of Liu et al. 2023, section 4; see doc/simplification.md): per vertex and
// channel (positive curvature, negative curvature, area) a mass and a tangent
// vector, the centre of the mass the vertex absorbed, in the vertex's angle
// coordinates. Angle coordinates are kept lazily: a vertex stores one
// reference halfedge and its direction; the direction of any other halfedge
// is the reference's plus the corner angles between them, rescaled so the
// angle sum is 2 pi (boundary: the corners plus pi make 2 pi). A scaling
// therefore updates them by itself; only flips and removals, which take a
// reference halfedge away, need the after_flip() / protect_references() hooks.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// A mass and the centre of that mass in a vertex's tangent plane.
struct Transport_channel {
  double mass = 0, x = 0, y = 0;
};
inline constexpr std::size_t transport_channels = 3;  // K+, |K-|, area
using Transport_channels = std::array<Transport_channel, transport_channels>;

// Moves the share `m` of v's channel `tv`, rotated by the angle of cosine c and
// sine s into j's plane and offset by log_j(v) = (lx, ly), onto j's channel
// `tj` (the mass-weighted mean).
inline Transport_channel combine_transported(const Transport_channel& tv, double m, double c, double s, double lx,
                                             double ly, const Transport_channel& tj) {
  const double px = c * tv.x - s * tv.y + lx, py = s * tv.x + c * tv.y + ly;
  const double total = m + tj.mass;
  return {total, (m * px + tj.mass * tj.x) / total, (m * py + tj.mass * tj.y) / total};
}

template <class Tri>
class Curvature_transport {
public:
  using Traits = typename Tri::Traits_type;

  // One spoke v -> j of the vertex being flattened.
  struct Spoke {
    Halfedge_index out;   // v -> j
    size_type j;          // the neighbour
    double phi_v = 0;     // direction of v -> j at v, before the flattening
    double phi_j = 0;     // direction of j -> v at j
    double length = 0;    // |vj| after the flattening
    double share = 0;     // the fraction of v's masses that goes to j
    bool border = false;  // v -> j has no face on its left (the last spoke on the boundary)
    // The rotation into j's coordinates and log_j(v), from the above (set_transport()).
    double cos_theta = 1, sin_theta = 0, log_x = 0, log_y = 0;

    // Parallel transport across the edge: the direction of v -> j at v turned
    // into that of j -> v at j, plus a half turn.
    void set_transport() {
      const double theta = phi_j - phi_v + std::numbers::pi;
      cos_theta = std::cos(theta);
      sin_theta = std::sin(theta);
      log_x = length * std::cos(phi_j);
      log_y = length * std::sin(phi_j);
    }
  };

  bool enabled() const { return !state_.empty(); }
  const Transport_channels& channels(Vertex_index v) const { return state_[v.idx()].ch; }

  // Masses from each vertex's measures (curvature times 1 - w, area over the
  // total area times w, as the authors' code does), zero vectors, and one
  // reference halfedge per vertex (its first on the boundary).
  template <class MeasureOf>
  void initialize(const Tri& t, double area_weight, double total_area, const MeasureOf& measure) {
    state_.assign(t.complex().vertex_capacity(), {});
    for (const Vertex_index v : t.vertices()) {
      const auto& m = measure(v);
      Vertex_state& s = state_[v.idx()];
      s.ch[0].mass = m.positive_curvature * (1 - area_weight);
      s.ch[1].mass = m.negative_curvature * (1 - area_weight);
      s.ch[2].mass = total_area > 0 ? m.area / total_area * area_weight : 0.0;
      s.ref = t.opposite(t.halfedge(v));  // an outgoing halfedge with a face, the first on the boundary
      s.offset = 0;
    }
  }

  // The direction of the outgoing halfedge g in the angle coordinates of source(g).
  double direction(const Tri& t, Halfedge_index g) const {
    const Vertex_index j = t.source(g);
    const Vertex_state& s = state_[j.idx()];
    double at_ref = 0, at_g = 0, sum = 0;
    const bool boundary = walk(t, j, [&](Halfedge_index h, double cum) {
      if (h == s.ref) at_ref = cum;
      if (h == g) at_g = cum;
    }, sum);
    return s.offset + scale(sum, boundary) * (at_g - at_ref);
  }

  // The spokes of v with their shares and directions, for the flattening of v
  // by `factor` (the lengths at v are those before the flattening): v's
  // directions before it, j's directions and lengths as they are now (the
  // cost, as the authors' pre-flattening cost) until refresh_after_scaling().
  // Returns false if v has a loop.
  bool gather(const Tri& t, Vertex_index v, double factor) {
    spokes_.clear();
    double sum = 0;
    const bool boundary = walk(t, v, [&](Halfedge_index h, double cum) {
      Spoke sp;
      sp.out = h;
      sp.j = t.target(h).idx();
      sp.phi_v = cum;
      sp.length = factor * len(t, h);
      sp.border = t.complex().is_border(h);
      spokes_.push_back(sp);
    }, sum);
    const Vertex_state& sv = state_[v.idx()];
    const double sc = scale(sum, boundary);
    double at_ref = 0;
    for (const Spoke& sp : spokes_)
      if (sp.out == sv.ref) at_ref = sp.phi_v;
    for (Spoke& sp : spokes_) {
      if (sp.j == v.idx()) return false;
      sp.phi_v = sv.offset + sc * (sp.phi_v - at_ref);
    }
    // Flattened, a boundary vertex spans pi: the authors' code takes that
    // range, not the direction before the flattening, for its last spoke.
    if (boundary && spokes_.size() > 1) spokes_.back().phi_v = spokes_.front().phi_v + std::numbers::pi;
    // The change of the angle sum of each neighbour: only its corners in the
    // faces of v change (face i holds the corners of spokes i and i + 1).
    delta_.assign(spokes_.size(), 0.0);
    const std::size_t n = spokes_.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (spokes_[i].border) continue;
      const Halfedge_index g = spokes_[i].out;
      const double vk = len(t, g), km = len(t, t.next(g)), mv = len(t, t.prev(g));
      delta_[i] += corner_angle(factor * mv, factor * vk, km) - corner_angle(mv, vk, km);
      delta_[(i + 1) % n] += corner_angle(factor * vk, km, factor * mv) - corner_angle(vk, km, mv);
    }
    // A neighbour met at two spokes changes by both.
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double d = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (spokes_[k].j == spokes_[i].j) d += delta_[k];
      spokes_[i].share = std::abs(d);
      total += spokes_[i].share;
    }
    for (Spoke& sp : spokes_) sp.share = total > 0 ? sp.share / total : 1.0 / double(n);
    for (Spoke& sp : spokes_) {
      sp.phi_j = direction(t, t.opposite(sp.out));
      sp.set_transport();
    }
    return true;
  }

  // After the scaling of v: the neighbours' directions and the lengths as
  // they are now (the authors' transport after update_angular_coordinate).
  void refresh_after_scaling(const Tri& t) {
    for (Spoke& sp : spokes_) {
      sp.phi_j = direction(t, t.opposite(sp.out));
      sp.length = len(t, sp.out);
      sp.set_transport();
    }
  }

  // The cost of moving v's masses along the gathered spokes: the sum over
  // spokes and channels of the new mass times the length of the new vector.
  double cost(Vertex_index v) const {
    const Transport_channels& cv = state_[v.idx()].ch;
    double c = 0;
    for (const Spoke& sp : spokes_) {
      const Transport_channels& cj = state_[sp.j].ch;
      for (std::size_t k = 0; k < transport_channels; ++k) {
        const double m = cv[k].mass * sp.share;
        if (m == 0) continue;
        const Transport_channel r = transported(cv[k], m, sp, cj[k]);
        c += r.mass * std::hypot(r.x, r.y);
      }
    }
    return c;
  }

  // The new states of the neighbours, applied spoke after spoke (a neighbour
  // met twice receives twice), kept apart until commit().
  void stage(Vertex_index v) {
    staged_.clear();
    const Transport_channels& cv = state_[v.idx()].ch;
    for (const Spoke& sp : spokes_) {
      std::size_t at = staged_.size();
      for (std::size_t i = 0; i < staged_.size(); ++i)
        if (staged_[i].first == sp.j) at = i;
      if (at == staged_.size()) staged_.emplace_back(sp.j, state_[sp.j].ch);
      Transport_channels& cj = staged_[at].second;
      for (std::size_t k = 0; k < transport_channels; ++k) {
        const double m = cv[k].mass * sp.share;
        if (m != 0) cj[k] = transported(cv[k], m, sp, cj[k]);
      }
    }
  }

  void commit(Vertex_index v) {
    for (const auto& [j, ch] : staged_) state_[j].ch = ch;
    state_[v.idx()].ch = {};
  }

  // Before v's spokes are flipped and v removed (remove_vertex() may flip
  // without telling): every neighbour whose reference is a spoke of v moves
  // it to one of its halfedges that is not.
  void protect_references(const Tri& t, Vertex_index v) {
    for (const Spoke& sp : spokes_) {
      Vertex_state& s = state_[sp.j];
      if (t.target(s.ref) != v) continue;
      Halfedge_index other;
      double sum = 0;
      walk(t, Vertex_index(sp.j), [&](Halfedge_index h, double) {
        if (!other.is_valid() && t.target(h) != v) other = h;
      }, sum);
      if (!other.is_valid()) continue;  // every halfedge of j goes to v: nothing to keep
      const double phi = direction(t, other);
      s.ref = other;
      s.offset = phi;
    }
  }

  // After edge e was flipped: a vertex whose reference was e (one of the old
  // diagonal's ends x, y, now opposite the new diagonal) takes the side that
  // starts its new corner, whose direction is the old one minus the corner
  // angle between them in the old triangle (laid out from the new diamond).
  void after_flip(const Tri& t, Edge_index e) {
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    for (const Halfedge_index f : {h, o}) {
      const Halfedge_index side = t.prev(f);  // x -> source(f), x the old diagonal's end in face(f)
      const Vertex_index x = t.source(side);
      Vertex_state& s = state_[x.idx()];
      if ((s.ref != h && s.ref != o) || t.source(s.ref) == x) continue;
      const Halfedge_index g = t.opposite(f);
      // New diamond: b = source(f), d = target(f); x beside face(f), y beside face(g).
      const double bd = len(t, f), bx = len(t, side), dx = len(t, t.next(f));
      const double by = len(t, t.next(g)), dy = len(t, t.prev(g));
      const double xa = (bd * bd + bx * bx - dx * dx) / (2 * bd), ya = (bd * bd + by * by - dy * dy) / (2 * bd);
      const double xh = std::sqrt((std::max)(0.0, bx * bx - xa * xa)), yh = std::sqrt((std::max)(0.0, by * by - ya * ya));
      const double xy = std::hypot(xa - ya, xh + yh);  // the old diagonal
      const double beta = corner_angle(by, bx, xy);     // at x, from x -> b to the old x -> y
      s.ref = side;  // first, so that the walk inside starts from a halfedge of x
      double sum = 0;
      const bool boundary = walk(t, x, [](Halfedge_index, double) {}, sum);
      s.offset -= scale(sum, boundary) * beta;
    }
  }

  const std::vector<Spoke>& spokes() const { return spokes_; }
  // The halfedge whose direction is `offset` in v's angle coordinates (tests
  // set states in these coordinates).
  Halfedge_index reference(Vertex_index v) const { return state_[v.idx()].ref; }
  double reference_direction(Vertex_index v) const { return state_[v.idx()].offset; }
  void set_channels(Vertex_index v, const Transport_channels& ch) { state_[v.idx()].ch = ch; }

private:
  struct Vertex_state {
    Transport_channels ch{};
    Halfedge_index ref;
    double offset = 0;
  };

  static double len(const Tri& t, Halfedge_index h) { return Traits::to_double(t.length(h)); }
  static double scale(double sum, bool boundary) {
    return 2 * std::numbers::pi / (boundary ? sum + std::numbers::pi : sum);
  }
  static Transport_channel transported(const Transport_channel& tv, double m, const Spoke& sp,
                                       const Transport_channel& tj) {
    return combine_transported(tv, m, sp.cos_theta, sp.sin_theta, sp.log_x, sp.log_y, tj);
  }

  // Visits the outgoing halfedges of j counterclockwise with the sum of the
  // corner angles before each (from the first one on the boundary, which has
  // the border on its right; from the reference inside), the last one on the
  // boundary being the border halfedge. `sum` gets the angle sum.
  template <class Fn>
  bool walk(const Tri& t, Vertex_index j, const Fn& fn, double& sum) const {
    const auto& dc = t.complex();
    const bool boundary = dc.is_border(j);
    const Halfedge_index start = boundary ? t.opposite(t.halfedge(j)) : state_[j.idx()].ref;
    Halfedge_index h = start;
    double cum = 0;
    const std::size_t bound = std::size_t(dc.degree(j)) + 1;
    for (std::size_t i = 0; i < bound; ++i) {
      fn(h, cum);
      if (dc.is_border(h)) break;
      cum += corner_angle(len(t, t.next(h)), len(t, h), len(t, t.prev(h)));
      h = t.opposite(t.prev(h));
      if (h == start) break;
    }
    sum = cum;
    return boundary;
  }

  std::vector<Vertex_state> state_;
  std::vector<Spoke> spokes_;
  std::vector<double> delta_;
  std::vector<std::pair<size_type, Transport_channels>> staged_;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_CURVATURE_TRANSPORT_H
