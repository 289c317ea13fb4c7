// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LAWSON_FLIPS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LAWSON_FLIPS_H

// Lawson's algorithm, once: a loop over a queue of candidate edges that flips
// the non-Delaunay ones and queues the sides of each flipped diamond. Its
// users differ only in the seed, the queue (each edge at most once, or a
// plain stack), the edges that are fixed, the bound on the flips and what
// reaching it means, and what they note of each flip:
// - flip_to_Delaunay(): seeded by a scan of every edge (scan_candidate_edges),
//   with the scan's speed machinery kept through the flips;
// - Local_Delaunay_flipper (refinement, smoothing): seeded around a change;
// - the simplifier's restoration after a removal: seeded with the link.
// Templated on the triangulation and the policies, so that it inlines into
// each caller as the loops written out did.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/length_formulas.h>

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// What the engine needs of the core beyond its public API: one flip made for
// the Delaunay property (flip_unchecked() then make_flipped_edge_Delaunay(),
// with the four side lengths read once and handed back). A friend of the
// core rather than a public member, so that the public API stays as it is and
// nothing but the engine can write a length without the guard.
//
// And, for the conformal maps' correspondence (Conformal/), a flip whose new
// length is given (a Ptolemy flip of a decorated metric, computed elsewhere)
// and the assignment of final lengths. After them the metric is not the
// input's: the policy's Euclidean trace() and length_on_input() measure the
// input's geometry and do not apply; only the combinatorial updates
// (before_flip / after_flip) are meaningful. No convexity check, no guard.
struct Core_access {
  template <class Tri>
  static std::array<typename Tri::FT, 4> flip_for_Delaunay(Tri& t, Edge_index e) {
    return t.flip_for_Delaunay(e);
  }
  // The policy's hooks around the combinatorial flip, l stored as the new length.
  template <class Tri>
  static void flip_with_length(Tri& t, Edge_index e, const typename Tri::FT& l) {
    t.corr_.before_flip(t, e);
    t.dc_.flip(e);
    t.length_[e.idx()] = l;
    t.corr_.after_flip(t, e);
  }
  // Every edge's length replaced (per edge index; no check of the triangle inequality).
  template <class Tri>
  static void assign_lengths(Tri& t, const std::vector<typename Tri::FT>& l) {
    if (l.size() != t.length_.size())
      throw Invalid_argument("assign_lengths: " + std::to_string(l.size()) + " lengths for " +
                             std::to_string(t.length_.size()) + " edges");
    t.length_ = l;
  }
};

// The scan's marks (double lengths): acute_opposite[h] says that the angle
// opposite h in its face is certainly acute. Marks the halfedges h of a face,
// of lengths l.
inline void mark_acute_corners(std::vector<unsigned char>& acute_opposite, const std::array<Halfedge_index, 3>& h,
                               const std::array<double, 3>& l) {
  const std::array<bool, 3> acute = certainly_acute_corners(l[0], l[1], l[2]);
  for (int k = 0; k < 3; ++k) acute_opposite[h[k].idx()] = acute[k];
}
// Whether both angles opposite edge e are marked: e is then Delaunay for any
// correct predicate.
inline bool both_opposite_angles_marked(const std::vector<unsigned char>& acute_opposite, size_type e) {
  return acute_opposite[2 * std::size_t(e)] & acute_opposite[2 * std::size_t(e) + 1];
}

// The scan: calls `tested(e, non_Delaunay)`, in index order, for every live
// edge of t that is not `is_fixed(e)` and that it cannot settle without the
// traits' predicate; the edges it skips are locally Delaunay. With double
// lengths, an edge whose two opposite angles are certainly acute
// (u^2 + v^2 - w^2 above its rounding error bound) is Delaunay for any correct
// predicate: a pass over the faces marks the halfedges whose opposite angle
// is certainly acute (three lengths read per face, where a pass over the
// edges reads five per edge), and only the other edges go through the
// predicate. The scan is most of flip_to_Delaunay on nearly Delaunay inputs.
// With double lengths, `acute_opposite` receives the marks (per halfedge).
template <class Tri, class IsFixed, class Tested>
void scan_candidate_edges(const Tri& t, const IsFixed& is_fixed, const Tested& tested,
                          std::vector<unsigned char>& acute_opposite) {
  using FT = typename Tri::FT;
  const Delta_complex& dc = t.complex();
  const size_type ne = dc.edge_capacity();
  if constexpr (std::is_same_v<FT, double>) {
    const std::vector<FT>& length = t.lengths();
    acute_opposite.assign(2 * std::size_t(ne), 0);
    const size_type nf = dc.face_capacity();
    for (size_type f = 0; f < nf; ++f) {
      const Face_index fi(f);
      if (dc.is_removed(fi)) continue;
      const Halfedge_index h0 = dc.halfedge(fi), h1 = dc.next(h0), h2 = dc.next(h1);
      mark_acute_corners(acute_opposite, {h0, h1, h2},
                         {length[h0.idx() / 2], length[h1.idx() / 2], length[h2.idx() / 2]});
    }
  }
  const auto test = [&](size_type e) {
    const Edge_index ei(e);
    if (dc.is_removed(ei) || is_fixed(ei)) return;
    tested(ei, !t.is_Delaunay(ei));
  };
  if constexpr (std::is_same_v<FT, double>) {
    // The edges left to test, listed without a branch (on CAD meshes they
    // alternate irregularly with the edges the marks settle).
    const auto candidates = std::make_unique_for_overwrite<size_type[]>(ne);
    size_type n = 0;
    for (size_type e = 0; e < ne; ++e) {
      candidates[n] = e;
      n += !both_opposite_angles_marked(acute_opposite, e);
    }
    for (size_type i = 0; i < n; ++i) test(candidates[i]);
  } else {
    for (size_type e = 0; e < ne; ++e) test(e);
  }
}

// A queue that holds each edge at most once (state[e] != not_queued while e
// is in it). An edge queued as queued_non_Delaunay (by a scan) is not tested
// again when popped unless a flip changed its diamond meanwhile (it is then a
// side of the flipped diamond, marked for a test). With `acute_opposite` (the
// scan's marks, double lengths), the marks are kept current through the flips
// (only the two new faces change) and a side of a flipped diamond with both
// marks is Delaunay for any correct predicate and is not queued: on CAD
// meshes nearly every side is.
template <bool keeps_marks>
class Unique_edge_queue {
public:
  enum : unsigned char { not_queued, queued_to_test, queued_non_Delaunay };

  Unique_edge_queue(std::vector<Edge_index>& stack, std::vector<unsigned char>& state,
                    std::vector<unsigned char>* acute_opposite = nullptr)
      : stack_(stack), state_(state), acute_opposite_(acute_opposite) {}

  bool empty() const { return stack_.empty(); }
  // The next edge, and whether it is known non-Delaunay.
  std::pair<Edge_index, bool> pop() {
    const Edge_index e = stack_.back();
    stack_.pop_back();
    const bool known_non_Delaunay = state_[e.idx()] == queued_non_Delaunay;
    state_[e.idx()] = not_queued;
    return {e, known_non_Delaunay};
  }
  bool certainly_Delaunay(Edge_index e) const {
    if constexpr (keeps_marks) return both_opposite_angles_marked(*acute_opposite_, e.idx());
    else { (void)e; return false; }
  }
  // After the flip of e = edge(h): its diamond's sides are side = {next(h),
  // prev(h), next(o), prev(o)} (o = opposite(h)), of lengths side_length.
  template <class Tri>
  void after_flip(const Tri& t, Edge_index e, Halfedge_index h, Halfedge_index o,
                  const std::array<Halfedge_index, 4>& side, const std::array<typename Tri::FT, 4>& side_length) {
    if constexpr (keeps_marks) {
      const double l = t.length(e);
      mark_acute_corners(*acute_opposite_, {h, side[0], side[1]}, {l, side_length[0], side_length[1]});
      mark_acute_corners(*acute_opposite_, {o, side[2], side[3]}, {l, side_length[2], side_length[3]});
    } else {
      (void)t; (void)e; (void)h; (void)o; (void)side; (void)side_length;
    }
  }
  // Queues e (a side of a flipped diamond) for a test, unless it is queued already.
  void push(Edge_index e) {
    unsigned char& s = state_[e.idx()];
    if (s == not_queued) {
      if (certainly_Delaunay(e)) return;
      stack_.push_back(e);
    }
    s = queued_to_test;
  }
  void clear() {
    for (const Edge_index r : stack_) state_[r.idx()] = not_queued;
    stack_.clear();
  }

private:
  std::vector<Edge_index>& stack_;
  std::vector<unsigned char>& state_;
  std::vector<unsigned char>* acute_opposite_;
};

// A plain stack: an edge may be in it several times, and is tested each time.
class Edge_stack {
public:
  explicit Edge_stack(std::vector<Edge_index>& stack) : stack_(stack) {}
  bool empty() const { return stack_.empty(); }
  std::pair<Edge_index, bool> pop() {
    const Edge_index e = stack_.back();
    stack_.pop_back();
    return {e, false};
  }
  static bool certainly_Delaunay(Edge_index) { return false; }
  template <class Tri>
  void after_flip(const Tri&, Edge_index, Halfedge_index, Halfedge_index, const std::array<Halfedge_index, 4>&,
                  const std::array<typename Tri::FT, 4>&) {}
  void push(Edge_index e) { stack_.push_back(e); }
  void clear() { stack_.clear(); }

private:
  std::vector<Edge_index>& stack_;
};

// The bound on the number of flips (only inexact predicates can cycle) and
// what reaching it means.
struct Flip_bound {
  std::size_t max_flips;
  // With a name: the flip past the bound is made, then Non_termination("<name>
  // exceeded <max_flips> flips") is thrown. Without: the loop stops before that
  // flip and empties the queue, leaving the rest as it is.
  const char* throws_as = nullptr;

  // The bound of every Lawson loop: 1000 flips per candidate edge, plus room
  // for tiny inputs: only a cycle of inexact predicates gets there.
  static Flip_bound for_candidates(std::size_t candidates, const char* throws_as = nullptr) {
    return {1000 * (candidates + 10), throws_as};
  }
};

struct Lawson_outcome {
  std::size_t flips = 0;
  bool reached_bound = false;
};

// Pops edges from `queue` until it is empty; flips each non-Delaunay one that
// is not `is_fixed` and whose diamond allows it, with the guard of
// make_flipped_edge_Delaunay(); calls `on_flip(h, o, side)` (h = halfedge(e),
// o its opposite, side = {next(h), prev(h), next(o), prev(o)}, after the flip)
// and queues the sides.
template <class Tri, class Queue, class IsFixed, class OnFlip>
Lawson_outcome run_Lawson_flips(Tri& t, Queue& queue, const IsFixed& is_fixed, const Flip_bound& bound,
                                const OnFlip& on_flip) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  const Delta_complex& dc = t.complex();
  Lawson_outcome outcome;
  while (!queue.empty()) {
    const auto [e, known_non_Delaunay] = queue.pop();
    if (!known_non_Delaunay && (is_fixed(e) || queue.certainly_Delaunay(e) || t.is_Delaunay(e))) continue;
    if (!dc.is_flippable(e)) continue;
    // With exact predicates a non-Delaunay diamond is strictly convex: its
    // angles at the ends of e sum to 2 pi minus the two opposite angles,
    // which exceed pi. Inexact predicates can disagree with each other.
    if constexpr (!Traits::has_exact_predicates)
      if (!t.is_strictly_convex(e)) continue;
    if (!bound.throws_as && outcome.flips == bound.max_flips) {
      queue.clear();
      outcome.reached_bound = true;
      return outcome;
    }
    const std::array<FT, 4> side_length = Core_access::flip_for_Delaunay(t, e);
    if (++outcome.flips > bound.max_flips)
      throw Non_termination(std::string(bound.throws_as) + " exceeded " + std::to_string(bound.max_flips) + " flips");
    const Halfedge_index h = Delta_complex::halfedge(e), o = Delta_complex::opposite(h);
    const std::array<Halfedge_index, 4> side{dc.next(h), dc.prev(h), dc.next(o), dc.prev(o)};
    queue.after_flip(t, e, h, o, side, side_length);
    on_flip(h, o, side);
    for (const Halfedge_index g : side) queue.push(Delta_complex::edge(g));
  }
  return outcome;
}

// Lawson's algorithm seeded with every edge of t (flip_to_Delaunay()).
// Seeding the queue with every edge is the same as checking every edge once
// and queueing the failures: cheaper on nearly Delaunay inputs.
template <class Tri, class IsFixed>
std::size_t flip_every_edge_to_Delaunay(Tri& t, const IsFixed& is_fixed) {
  using Queue = Unique_edge_queue<std::is_same_v<typename Tri::FT, double>>;
  const size_type ne = t.complex().edge_capacity();
  std::vector<unsigned char> state(ne, Queue::not_queued);
  std::vector<Edge_index> stack;
  std::vector<unsigned char> acute_opposite;
  {
    // Seeded without a branch on the outcome (a coin toss for the nearly
    // cocircular diagonals of CAD meshes).
    const auto found = std::make_unique_for_overwrite<size_type[]>(ne);
    std::size_t seeded = 0;
    scan_candidate_edges(t, is_fixed, [&](Edge_index e, bool non_Delaunay) {
      found[seeded] = e.idx();
      seeded += non_Delaunay;
      state[e.idx()] = static_cast<unsigned char>(non_Delaunay * Queue::queued_non_Delaunay);
    }, acute_opposite);
    stack.reserve(seeded + 64);
    for (std::size_t i = 0; i < seeded; ++i) stack.push_back(Edge_index(found[i]));
  }
  Queue queue(stack, state, &acute_opposite);
  const Flip_bound bound = Flip_bound::for_candidates(std::size_t(t.number_of_edges()), "flip_to_Delaunay");
  return run_Lawson_flips(t, queue, is_fixed, bound,
                          [](Halfedge_index, Halfedge_index, const std::array<Halfedge_index, 4>&) {})
      .flips;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
