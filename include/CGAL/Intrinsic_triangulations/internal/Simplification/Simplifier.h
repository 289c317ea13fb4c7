// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_SIMPLIFIER_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_SIMPLIFIER_H

// The work behind simplify() (see doc/simplification.md): the queue of
// vertices by cost, the flattening of one vertex, its removal and the local
// restoration of the Delaunay property, all through the triangulation's
// public operations so that any correspondence policy follows.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Simplification_policies.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/Lawson_flips.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/reduce_vertex_degree.h>
#include <CGAL/Intrinsic_triangulations/internal/Simplification/Curvature_transport.h>
#include <CGAL/Intrinsic_triangulations/internal/Simplification/Indexed_heap.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// Whether a cost needs the curvature-transport states (Curvature_transport_cost
// and costs derived from it): the simplifier keeps them only then.
template <class Cost>
inline constexpr bool uses_curvature_transport_v = requires { requires Cost::uses_curvature_transport; };

// The state of one simplification: measures, queue, scratch buffers. All
// buffers are sized once, so the loop does not allocate; the queue holds each
// candidate once and its keys are updated in place.
template <class Tri>
class Simplifier {
public:
  using Traits = typename Tri::Traits_type;
  using FT = typename Tri::FT;

  explicit Simplifier(Tri& t) : t_(t) {}

  // The cost's view.
  const Simplification::Vertex_measures& measures(Vertex_index v) const { return state_[v.idx()].measures; }
  double total_area() const { return total_area_; }
  const Tri& triangulation() const { return t_; }
  template <class Fn>
  void for_each_neighbor(Vertex_index v, Fn&& fn) const {
    for (const Halfedge_index h : t_.halfedges_around_target(v)) fn(len(h));
  }
  // The curvature-transport cost of v (Simplification::Curvature_transport_cost):
  // v flattened on a copy of its fan, its masses moved as the removal would.
  double curvature_transport_cost(Vertex_index v) const {
    if (!transport_.enabled())
      throw Invalid_argument("simplify: Curvature_transport_cost is only supported as the cost itself");
    constexpr double infinite = std::numeric_limits<double>::infinity();
    if (!gather_fan(v, cost_fan_)) return infinite;
    const bool boundary = t_.is_boundary(v);
    if (!boundary && cost_fan_.size() < 3) return infinite;
    const double factor = flattening_factor(cost_fan_, boundary, newton_iterations_, tolerance_);
    if (!(factor > 0) || !transport_.gather(t_, v, factor)) return infinite;
    return transport_.cost(v);
  }
  // The curvature-transport states (empty unless the cost uses them).
  const Curvature_transport<Tri>& curvature_transport() const { return transport_; }

  template <class Stop, class Params>
  Simplification_result run(const Stop& stop, Params& params) {
    using namespace Simplification;
    if (!(params.flattening_tolerance > 0) || !std::isfinite(params.flattening_tolerance))
      throw Invalid_argument("simplify: the flattening tolerance must be positive and finite");
    if (params.max_newton_iterations < 1)
      throw Invalid_argument("simplify: at least one Newton iteration is needed");
    const Delta_complex& dc = t_.complex();
    const size_type nv = dc.vertex_capacity();
    state_.assign(nv, {});
    for (const Vertex_index v : params.constrained_vertices) {
      if (!v.is_valid() || v.idx() >= nv || dc.is_removed(v))
        throw Invalid_argument("simplify: a constrained vertex is not a vertex of the triangulation");
      state_[v.idx()].constrained = 1;
    }
    if (std::string msg = t_.check_validity(); !msg.empty())
      throw Invalid_argument("simplify: the triangulation is not valid: " + msg);

    total_area_ = 0;
    for (const Face_index f : t_.faces()) {
      const double a = Traits::to_double(t_.face_area(f));
      total_area_ += a;
      const Halfedge_index h = t_.halfedge(f);
      for (const Halfedge_index g : {h, t_.next(h), t_.prev(h)}) state_[t_.target(g).idx()].measures.area += a / 3;
    }
    for (const Vertex_index v : t_.vertices()) {
      const double k = t_.angle_defect(v);
      (k >= 0 ? state_[v.idx()].measures.positive_curvature : state_[v.idx()].measures.negative_curvature) += std::abs(k);
    }
    newton_iterations_ = params.max_newton_iterations;
    tolerance_ = params.flattening_tolerance;
    epoch_ = 0;
    queued_.assign(dc.edge_capacity(), 0);
    heap_.reset(nv);

    Simplification_result res;
    res.initial_vertices = t_.number_of_vertices();
    // Removals keep the Delaunay property locally: start from a Delaunay triangulation.
    if (params.restore_Delaunay) res.Delaunay_flips += t_.flip_to_Delaunay();
    using Cost = std::remove_cvref_t<decltype(params.cost)>;
    constexpr bool transport = uses_curvature_transport_v<Cost>;
    if constexpr (transport)
      transport_.initialize(t_, double(params.cost.area_weight), total_area_,
                            [this](Vertex_index u) -> const Vertex_measures& { return state_[u.idx()].measures; });
    for (const Vertex_index v : t_.vertices())
      if (!state_[v.idx()].constrained) heap_.push_unordered(v.idx(), params.cost(*this, v));
    heap_.make_heap();
    params.visitor.on_started(t_);
    // The optional hook on_progress(t, progress) of the visitor, every 64 vertices taken.
    using Visitor = std::remove_reference_t<decltype(params.visitor)>;
    constexpr bool reports = requires(Visitor& vis, const Tri& tr, const Simplification_progress& p) {
      vis.on_progress(tr, p);
    };
    const auto report_progress = [&] {
      if constexpr (reports) {
        Simplification_progress p;
        p.removed_vertices = res.removed_vertices;
        p.skipped_vertices = res.skipped_vertices();
        p.vertices = t_.number_of_vertices();
        p.initial_vertices = res.initial_vertices;
        if constexpr (requires { stop.target_vertices(res.initial_vertices); })
          p.target_vertices = std::size_t(stop.target_vertices(res.initial_vertices));
        params.visitor.on_progress(std::as_const(t_), std::as_const(p));
      }
    };
    report_progress();
    std::size_t steps = 0;

    while (!heap_.empty()) {
      const Vertex_index v(heap_.top());
      const double cost = heap_.top_key();
      if (stop(cost, std::size_t(t_.number_of_vertices()), res.initial_vertices)) break;
      heap_.pop();
      params.visitor.on_selected(t_, v, cost);
      dirty_.clear();
      last_flips_ = 0;
      const int reason = try_remove<transport>(v, params);
      res.Delaunay_flips += last_flips_;
      if (reason >= 0) {
        state_[v.idx()].failed = 1;
        ++res.skipped[std::size_t(reason)];
        params.visitor.on_skipped(t_, v, Skip_reason(reason));
      } else {
        ++res.removed_vertices;
        res.last_cost = cost;
        params.visitor.on_removed(t_, v);
      }
      // New costs for the vertices whose one ring changed.
      for (const size_type u : dirty_) {
        if (dc.is_removed(Vertex_index(u)) || state_[u].constrained || state_[u].failed) continue;
        heap_.update(u, params.cost(*this, Vertex_index(u)));
      }
      if constexpr (reports)
        if ((++steps & 63) == 0) report_progress();
    }
    (void)steps;
    res.vertices = t_.number_of_vertices();
    report_progress();
    params.visitor.on_finished(t_);
    return res;
  }

private:
  struct Corner {
    double a, b, c;  // the two sides at the vertex and the opposite side
  };

  double len(Halfedge_index h) const { return Traits::to_double(t_.length(h)); }

  void mark_dirty(Vertex_index u) {
    if (state_[u.idx()].mark != epoch_) {
      state_[u.idx()].mark = epoch_;
      dirty_.push_back(u.idx());
    }
  }

  // The sum of the corner angles at the vertex with its incident lengths scaled by exp(u).
  static double angle_sum(const std::vector<Corner>& fan, double u, double* derivative) {
    const double s = std::exp(u);
    double sum = 0, d = 0;
    for (const Corner& k : fan) {
      const double a = s * k.a, b = s * k.b;
      const double area = triangle_area(a, b, k.c);
      sum += corner_angle(k.c, a, b);
      d -= k.c * k.c / (2 * area);
    }
    if (derivative) *derivative = d;
    return sum;
  }

  // The scale factor that flattens v (angle sum 2 pi inside, pi on the
  // boundary): Newton's method on log(factor), kept inside the bracket where
  // every face is valid and the sign of the residual is known, bisecting when
  // a step leaves it. Returns 0 when it fails.
  static double flattening_factor(const std::vector<Corner>& fan, bool boundary, int max_newton_iterations,
                                  double flattening_tolerance) {
    const double target = boundary ? std::numbers::pi : 2 * std::numbers::pi;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (const Corner& k : fan) {
      lo = (std::max)(lo, std::log(k.c / (k.a + k.b)));
      if (k.a != k.b) hi = (std::min)(hi, std::log(k.c / std::abs(k.a - k.b)));
    }
    if (!(lo < 0 && 0 < hi)) return 0;  // the current lengths are not a valid fan
    double u = 0;
    for (int it = 0; it < max_newton_iterations; ++it) {
      double d = 0;
      const double r = angle_sum(fan, u, &d) - target;
      if (!std::isfinite(r)) return 0;
      if (std::abs(r) <= flattening_tolerance) return std::exp(u);
      // The angle sum decreases with u.
      if (r > 0) lo = u; else hi = u;
      double next = (d < 0 && std::isfinite(d)) ? u - r / d : std::numeric_limits<double>::quiet_NaN();
      if (!(next > lo && next < hi)) {
        if (std::isfinite(lo) && std::isfinite(hi)) next = 0.5 * (lo + hi);
        else if (std::isfinite(lo)) next = (std::max)(lo + 1.0, u + 1.0);
        else next = (std::min)(hi - 1.0, u - 1.0);
      }
      if (next == u) break;
      u = next;
    }
    return 0;
  }

  // The corners of v's faces (the cost's copy of the fan); false if v has a loop.
  bool gather_fan(Vertex_index v, std::vector<Corner>& fan) const {
    fan.clear();
    for (const Halfedge_index h : t_.halfedges_around_target(v)) {
      if (t_.source(h) == v) return false;
      if (!t_.complex().is_border(h)) {
        const Halfedge_index n = t_.next(h);
        fan.push_back({len(h), len(n), len(t_.next(n))});
      }
    }
    return true;
  }

  // Tries to remove v; returns -1 on success, else the skip reason.
  template <bool Transport, class Params>
  int try_remove(Vertex_index v, Params& params) {
    using Simplification::Skip_reason;
    const Delta_complex& dc = t_.complex();
    const bool boundary = t_.is_boundary(v);
    fan_.clear();
    ring_.clear();
    sides_.clear();
    const Halfedge_index h0 = t_.halfedge(v);
    for (const Halfedge_index h : t_.halfedges_around_target(h0)) {
      if (t_.source(h) == v) return int(Skip_reason::loop);
      ring_.push_back({t_.source(h).idx(), 0.0});
      if (!dc.is_border(h)) {
        const Halfedge_index n = t_.next(h);
        fan_.push_back({len(h), len(n), len(t_.next(n))});
        sides_.push_back(t_.edge(t_.next(n)));  // the side of the link polygon opposite v
      }
    }
    if (!boundary && fan_.size() < 3) return int(Skip_reason::not_removable);
    if (boundary && fan_.size() == 1) {
      // An ear: removable only if the face across its inner side exists.
      const Halfedge_index across = t_.opposite(t_.next(t_.opposite(h0)));
      if (dc.is_border(across)) return int(Skip_reason::last_face);
    }
    const double factor = flattening_factor(fan_, boundary, params.max_newton_iterations, params.flattening_tolerance);
    if (!(factor > 0)) return int(Skip_reason::flattening_failed);
    // The transport's shares and v's directions are those of the fan before the scaling.
    if constexpr (Transport)
      if (!transport_.gather(t_, v, factor)) return int(Skip_reason::loop);
    if (!t_.scale_vertex(v, FT(Traits::from_double(factor)))) return int(Skip_reason::flattening_failed);
    if constexpr (Transport) {
      transport_.refresh_after_scaling(t_);
      transport_.stage(v);
      transport_.protect_references(t_, v);
    }
    // Neighbour weights from the flattened lengths (inverse distances).
    double inv_sum = 0;
    {
      std::size_t k = 0;
      for (const Halfedge_index h : t_.halfedges_around_target(h0)) {
        ring_[k].second = 1.0 / len(h);
        inv_sum += ring_[k].second;
        ++k;
      }
    }
    ++epoch_;
    dirty_.clear();
    reduce_degree<Transport>(v, boundary);
    // Inside, remove_vertex() must find degree three (its own greedy flips would
    // not be seen by the Delaunay restoration); on the boundary it may still
    // flip the last interior edge into an ear's side, which becomes a border edge.
    if (dc.degree(v) > 3 || !t_.remove_vertex(v)) {
      // Leave the vertex with its curvature: undo the scaling on its current
      // edges if they allow it, and make the flipped neighbourhood Delaunay again.
      if (!dc.is_removed(v)) t_.scale_vertex(v, FT(Traits::from_double(1.0 / factor)));
      for (const auto& entry : ring_) mark_dirty(Vertex_index(entry.first));
      if (!dc.is_removed(v))
        for (const Halfedge_index g : t_.halfedges_around_target(v)) sides_.push_back(t_.edge(g));
      last_flips_ = params.restore_Delaunay ? restore_Delaunay_around_ring<Transport>() : 0;
      return int(Skip_reason::not_removable);
    }
    if constexpr (Transport) transport_.commit(v);
    // Hand the measures on to the neighbours.
    const Simplification::Vertex_measures m = state_[v.idx()].measures;
    for (const auto& [u, w] : ring_) {
      const double f = w / inv_sum;
      auto& mu = state_[u].measures;
      mu.positive_curvature += f * m.positive_curvature;
      mu.negative_curvature += f * m.negative_curvature;
      mu.area += f * m.area;
      mark_dirty(Vertex_index(u));
    }
    last_flips_ = params.restore_Delaunay ? restore_Delaunay_around_ring<Transport>() : 0;
    return -1;
  }

  // Flips the edges at v, best ear first, until v has degree three (inside)
  // or two (boundary): each flip cuts the ear of the link polygon with the
  // smallest angle, which keeps the new triangles away from slivers (a
  // greedy order makes needles whose lengths carry errors of the order of
  // the square root of the machine epsilon). remove_vertex() finishes.
  template <bool Transport>
  void reduce_degree(Vertex_index v, bool boundary) {
    const auto best_ear = [this](Halfedge_index h, size_type) -> std::optional<double> {
      const Edge_index e = t_.edge(h);
      if (t_.is_boundary(e) || t_.is_constrained(e) || !t_.can_flip(e)) return std::nullopt;
      const double a = link_angle_at_source(t_, h);
      if (!(a < std::numeric_limits<double>::infinity())) return std::nullopt;
      return -a;
    };
    reduce_vertex_degree(t_, v, boundary ? 2 : 3, 4 * fan_.size() + 8, best_ear, [this](Edge_index e) {
      sides_.push_back(e);  // now a diagonal of the link polygon
      if constexpr (Transport) transport_.after_flip(t_, e);
    });
  }

  // Lawson flips seeded with the edges whose faces changed: the sides of the
  // link polygon of the removed vertex and the diagonals flipped inside it
  // (edges farther away kept both their faces, hence their Delaunay status).
  // The bound, reachable only with inexact predicates, leaves the rest as it is.
  template <bool Transport>
  std::size_t restore_Delaunay_around_ring() {
    const Delta_complex& dc = t_.complex();
    stack_.clear();
    Unique_edge_queue<false> queue(stack_, queued_);
    for (const Edge_index e : sides_)
      if (!dc.is_removed(e)) queue.push(e);
    const Flip_bound bound = Flip_bound::for_candidates(stack_.size());
    return run_Lawson_flips(t_, queue, [this](Edge_index e) { return t_.is_constrained(e); }, bound,
                            [this](Halfedge_index h, Halfedge_index, const std::array<Halfedge_index, 4>& side) {
                              for (const Halfedge_index g : side) mark_dirty(t_.target(g));
                              if constexpr (Transport) transport_.after_flip(t_, t_.edge(h));
                            })
        .flips;
  }

  Tri& t_;
  // Everything the loop reads per vertex, together: one cache line per visit.
  struct Vertex_state {
    Simplification::Vertex_measures measures;
    size_type mark = 0;
    unsigned char constrained = 0, failed = 0;
  };
  std::vector<Vertex_state> state_;
  double total_area_ = 0;
  std::vector<unsigned char> queued_;
  std::vector<size_type> dirty_;
  size_type epoch_ = 0;
  Indexed_heap heap_;
  std::vector<Corner> fan_;
  // Only with a curvature-transport cost: its states, and the cost's scratch fan.
  mutable Curvature_transport<Tri> transport_;
  mutable std::vector<Corner> cost_fan_;
  int newton_iterations_ = 100;
  double tolerance_ = 1e-12;
  std::vector<std::pair<size_type, double>> ring_;
  std::vector<Edge_index> stack_, sides_;
  std::size_t last_flips_ = 0;
};


// What simplify() hands the simplifier from named parameters: the members of
// Simplification_parameters, the cost and the visitor by reference.
template <class Cost, class Visitor, class Vertices>
struct Simplification_settings {
  Cost& cost;
  Visitor& visitor;
  const Vertices& constrained_vertices;
  bool restore_Delaunay;
  int max_newton_iterations;
  double flattening_tolerance;
};

} // namespace internal

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_SIMPLIFIER_H
