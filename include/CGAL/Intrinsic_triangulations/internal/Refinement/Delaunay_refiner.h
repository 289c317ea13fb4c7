// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_DELAUNAY_REFINER_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_DELAUNAY_REFINER_H

// Chew's second algorithm on an intrinsic triangulation: the work behind
// delaunay_refine() (see doc/refinement.md). Every change goes through the
// triangulation's public operations (insert_in_face, split_edge,
// remove_vertex, flips), so any correspondence policy follows it.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/Refinement/Refinement_statistics.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/local_Delaunay_flips.h>
#include <CGAL/Intrinsic_triangulations/internal/Refinement/dyadic_steiner_points.h>
#include <CGAL/Intrinsic_triangulations/internal/Refinement/segments.h>
#include <CGAL/Intrinsic_triangulations/trace_straight_line.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class Tri>
struct Refinement_settings {
  double min_angle_rad = 25 * std::numbers::pi / 180;
  double max_circumradius = std::numeric_limits<double>::infinity();
  std::function<double(const Tri&, Face_index)> sizing;  // maximum circumradius at a face; may be empty
  std::function<bool(const Tri&, Face_index)> face_is_bad;  // user predicate; may be empty
  std::size_t max_insertions = 0;
};

template <class Tri, class Progress = No_progress>
class Delaunay_refiner {
  using Traits = typename Tri::Traits_type;
  using FT = typename Tri::FT;
  using P = Vector_2<double>;

public:
  // The angle below which an input vertex's sector (between consecutive
  // segments, or its whole cone angle) makes nearby faces exempt.
  static constexpr double small_input_angle = std::numbers::pi / 3;

  Delaunay_refiner(Tri& t, Refinement_settings<Tri> s, Progress progress = Progress())
      : t_(t), s_(std::move(s)), flipper_(t), progress_(std::move(progress)) {}

  Refinement_statistics run() {
    compute_small_input_vertices();
    stats_.flips += t_.flip_to_Delaunay();
    for (const Face_index f : t_.faces()) consider(f);
    report_progress();
    std::size_t steps = 0;
    while (!queue_.empty()) {
      const Queue_entry top = queue_.top();
      queue_.pop();
      const Face_index f(top.face);
      if (t_.complex().is_removed(f)) continue;
      const Evaluation ev = evaluate(f);
      if (!ev.bad) continue;
      // A flip or a removal may have reshaped the face since it was queued:
      // queue it again under its current key, so that faces go in key order.
      if (ev.bucket != top.bucket || ev.area != top.area) {
        queue_.push({ev.bucket, ev.area, top.face});
        continue;
      }
      if (insertions() >= s_.max_insertions) {
        stats_.max_insertions_reached = true;
        break;
      }
      refine_face(f, ev);
      enqueue_touched();
      if constexpr (reports_progress_v<Progress>)
        if ((++steps & 63) == 0) report_progress();
    }
    (void)steps;
    stats_.flips += t_.flip_to_Delaunay();  // a no-op unless rounding left an edge behind
    report_progress();
    return stats_;
  }

  // Quality of a face against the criteria: bad (to refine), exempt (bad by
  // angle only, and covered by the exemption rule), the reason, and its key in
  // the queue (the bucket of its smallest angle, its area).
  struct Evaluation {
    bool bad = false;
    bool angle_bad = false;
    Refinement_exemption exemption = Refinement_exemption::none;
    double bucket = 0;
    double area = 0;
    double min_angle = 0;
  };

  // Width of the buckets of smallest angle that order the queue. Bad faces
  // are refined smallest angle first, by buckets of half a degree, and
  // largest first within a bucket: measured on the corpus (doc/refinement.md),
  // this inserts fewer vertices than a strict smallest-angle-first order
  // (which overrefines some surfaces at 30 degrees) and than a largest-first
  // order.
  static constexpr double angle_bucket_rad = 0.5 * std::numbers::pi / 180;

  Evaluation evaluate(Face_index f) const {
    Evaluation ev;
    const Halfedge_index h0 = t_.halfedge(f), h1 = t_.next(h0), h2 = t_.next(h1);
    const double a = len(h0), b = len(h1), c = len(h2);
    const double area = internal::triangle_area(a, b, c);
    const double R = area > 0 ? a * b * c / (4 * area) : std::numeric_limits<double>::infinity();
    // The smallest angle is opposite the shortest side; atan2 of the same
    // quantities as corner_angle(), so that the test agrees with the reported angles.
    double s0 = a, s1 = b, s2 = c;
    if (s1 < s0) std::swap(s0, s1);
    if (s2 < s0) std::swap(s0, s2);
    ev.min_angle = std::atan2(4 * area, s1 * s1 + s2 * s2 - s0 * s0);
    // A key that compares equal to itself (no NaN), or the face would be queued again forever.
    ev.bucket = std::isnan(ev.min_angle) ? -std::numeric_limits<double>::infinity()
                                         : std::floor(ev.min_angle / angle_bucket_rad);
    ev.area = std::isnan(area) ? 0.0 : area;
    ev.angle_bad = ev.min_angle < s_.min_angle_rad;
    bool other_bad = R > s_.max_circumradius;
    if (!other_bad && s_.sizing) other_bad = R > s_.sizing(t_, f);
    if (!other_bad && s_.face_is_bad) other_bad = s_.face_is_bad(t_, f);
    if (ev.angle_bad && !other_bad) ev.exemption = exemption(f);
    ev.bad = other_bad || (ev.angle_bad && ev.exemption == Refinement_exemption::none);
    return ev;
  }

  // The exemption rule (documented in delaunay_refine.h and doc/refinement.md).
  Refinement_exemption exemption(Face_index f) const {
    const Halfedge_index h0 = t_.halfedge(f);
    const std::array<Halfedge_index, 3> in{h0, t_.next(h0), t_.prev(h0)};
    for (const Halfedge_index h : in) {
      const Vertex_index v = t_.target(h);
      if (t_.is_input_vertex(v) && small_[v.idx()] && sector_angle(h) < small_input_angle * (1 - 1e-9))
        return Refinement_exemption::small_input_angle_corner;
    }
    // Shortest side between two segment vertices on distinct segments meeting at a small input angle.
    Halfedge_index s = in[0];
    for (const Halfedge_index h : in)
      if (len(h) < len(s)) s = h;
    const Vertex_index u = t_.source(s), w = t_.target(s);
    if (!is_segment_vertex(u) || !is_segment_vertex(w)) return Refinement_exemption::none;
    const auto cu = chains_of(u), cw = chains_of(w);
    for (const auto& x : cu)
      for (const auto& y : cw) {
        if (x == y) continue;
        for (const size_type a : {x[0], x[1]})
          if ((a == y[0] || a == y[1]) && a != u.idx() && a != w.idx() && small_[a])
            return Refinement_exemption::small_input_angle_segments;
      }
    return Refinement_exemption::none;
  }

private:
  double len(Halfedge_index h) const { return Traits::to_double(t_.length(h)); }
  bool is_segment(Edge_index e) const { return internal::is_segment(t_, e); }
  bool is_segment_vertex(Vertex_index v) const { return internal::is_segment_vertex(t_, v); }
  void report_progress() {
    if constexpr (reports_progress_v<Progress>) {
      Refinement_progress p;
      p.inserted_vertices = stats_.circumcenter_insertions + stats_.segment_splits;
      p.segment_splits = stats_.segment_splits;
      p.removed_vertices = stats_.removed_vertices;
      p.bad_faces_queued = queue_.size();
      p.max_insertions = s_.max_insertions;
      progress_(std::as_const(p));
    }
  }
  std::size_t insertions() const {
    return stats_.circumcenter_insertions + stats_.segment_splits + stats_.rejected_circumcenters;
  }

  // The angle of the sector at target(h) between the segments (or boundary)
  // around the corner of face(h) at target(h); the whole angle sum when no
  // segment ends there. The corners summed are appended to `visited`.
  double sector_angle(Halfedge_index h, std::vector<Halfedge_index>* visited = nullptr) const {
    const auto& dc = t_.complex();
    double sum = t_.corner_angle(h);
    if (visited) visited->push_back(h);
    const size_type bound = t_.degree(t_.target(h)) + 1;
    // Clockwise: across next(h).
    Halfedge_index g = h;
    bool closed = false;
    for (size_type k = 0; k < bound; ++k) {
      if (is_segment(Tri::edge(t_.next(g)))) break;
      g = dc.next_around_target(g);
      if (g == h) { closed = true; break; }
      sum += t_.corner_angle(g);
      if (visited) visited->push_back(g);
    }
    if (closed) return sum;
    // Counterclockwise: across h.
    g = h;
    for (size_type k = 0; k < bound; ++k) {
      if (is_segment(Tri::edge(g))) break;
      g = t_.prev(Tri::opposite(g));
      if (g == h) break;
      sum += t_.corner_angle(g);
      if (visited) visited->push_back(g);
    }
    return sum;
  }

  // Every corner of a sector has the sector's angle: one sum per sector, not
  // per corner (a vertex without segments is one sector of degree corners).
  void compute_small_input_vertices() {
    small_.assign(t_.number_of_input_vertices(), 0);
    std::vector<Halfedge_index> summed;
    for (const Vertex_index v : t_.vertices()) {
      if (!t_.is_input_vertex(v)) continue;
      summed.clear();
      for (const Halfedge_index h : t_.halfedges_around_target(v)) {
        if (t_.complex().is_border(h) || std::find(summed.begin(), summed.end(), h) != summed.end()) continue;
        if (sector_angle(h, &summed) < small_input_angle * (1 - 1e-9)) {
          small_[v.idx()] = 1;
          break;
        }
      }
    }
  }

  // The original segments (pairs of input vertices, sorted) a segment vertex lies on.
  std::vector<std::array<size_type, 2>> chains_of(Vertex_index v) const {
    std::vector<std::array<size_type, 2>> out;
    if (!t_.is_input_vertex(v)) {
      if (v.idx() < chain_.size() && chain_[v.idx()][0] != null_index) out.push_back(chain_[v.idx()]);
      return out;
    }
    for (const Halfedge_index h : t_.halfedges_around_target(v)) {
      if (is_segment(Tri::edge(h))) {
        const Vertex_index w = t_.source(h);
        if (t_.is_input_vertex(w)) out.push_back(sorted(v.idx(), w.idx()));
        else if (w.idx() < chain_.size() && chain_[w.idx()][0] != null_index) out.push_back(chain_[w.idx()]);
      }
    }
    return out;
  }
  static std::array<size_type, 2> sorted(size_type a, size_type b) { return {(std::min)(a, b), (std::max)(a, b)}; }

  void consider(Face_index f) {
    if (t_.complex().is_removed(f)) return;
    const Evaluation ev = evaluate(f);
    if (ev.bad) queue_.push({ev.bucket, ev.area, f.idx()});
  }
  void enqueue_touched() {
    for (const Face_index f : touched_)
      if (f.is_valid()) consider(f);
    touched_.clear();
  }
  void touch_star(Vertex_index v) {
    if (t_.complex().is_removed(v)) return;
    for (const Face_index f : t_.faces_around_target(v))
      if (f.is_valid()) touched_.push_back(f);
  }
  void flip_around_new_vertex(Vertex_index v) {
    flipper_.push_link_of(v);
    stats_.flips += flipper_.run(touched_);
    touch_star(v);
  }

  // ---- one step of Chew's algorithm on a bad face ----
  void refine_face(Face_index f, const Evaluation& ev) {
    const Halfedge_index h0 = t_.halfedge(f), h1 = t_.next(h0), h2 = t_.next(h1);
    const double l0 = len(h0), l1 = len(h1), l2 = len(h2);
    const auto [c0, c1, c2] = face_layout(l0, l1, l2);
    const std::optional<P> cc = circumcenter_with_origin(c1, c2);
    if (!cc) { ++stats_.skipped_faces; return; }
    // How far the inserted point may lie from the circumcenter (c0 is the origin).
    double tolerance = 0;
    if constexpr (rounds_steiner_points_v<Traits>)
      tolerance = circumcenter_tolerance(std::hypot(cc->x, cc->y), (std::min)({l0, l1, l2}), ev.angle_bad,
                                         s_.min_angle_rad);
    const P dir = *cc - (c0 + c1 + c2) / 3.0;  // from the centroid
    const double dist = std::hypot(dir.x, dir.y);
    const Trace_result r = trace_straight_line(t_, f, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {dir.x, dir.y}, dist,
                                               [&](Edge_index e) { return t_.is_constrained(e); });
    switch (r.status) {
    case Trace_status::blocked:
      ++stats_.rejected_circumcenters;
      split_segment(Tri::edge(r.blocking_halfedge));
      return;
    case Trace_status::step_limit: ++stats_.skipped_faces; return;
    case Trace_status::reached: insert_circumcenter(r.face, r.barycentric, tolerance); return;
    }
  }

  // With exact lengths the point is rounded to short dyadic coordinates that
  // keep it within `tolerance` of b (dyadic_steiner_points.h).
  void insert_circumcenter(Face_index f, std::array<double, 3> b, double tolerance) {
    // A point this close (in barycentric coordinates) to a side is put on the
    // side: inserted in the face, the sliver next to the side would have an
    // area known only to about sqrt(eps) times the face's (its height is below
    // what the rounded lengths resolve), and the total area would drift.
    constexpr double on_side = 1e-4;
    for (double& x : b) x = (std::max)(x, 0.0);
    const double sum = b[0] + b[1] + b[2];
    for (double& x : b) x /= sum;
    int small_count = 0, k_min = 0;
    for (int k = 0; k < 3; ++k) {
      if (b[k] < on_side) ++small_count;
      if (b[k] < b[k_min]) k_min = k;
    }
    if (small_count >= 2) { ++stats_.skipped_faces; return; }  // at a vertex: nothing to insert
    Vertex_index v;
    if (small_count == 0) {
      if constexpr (rounds_steiner_points_v<Traits>) {
        const Halfedge_index g = t_.halfedge(f);
        b = dyadic_barycentric(b, (std::max)({len(g), len(t_.next(g)), len(t_.prev(g))}), tolerance, on_side);
      }
      try {
        v = t_.insert_in_face(f, {Traits::from_double(b[0]), Traits::from_double(b[1]), Traits::from_double(b[2])});
      } catch (const Invalid_argument&) {
        v = Vertex_index();  // too close to a side: split that side instead
      }
    }
    if (!v.is_valid()) {
      // On (or next to) the side opposite corner k_min.
      const Halfedge_index h0 = t_.halfedge(f);
      const std::array<Halfedge_index, 3> side{t_.next(h0), t_.prev(h0), h0};  // opposite corner 0, 1, 2
      const Halfedge_index s = side[k_min];
      if (is_segment(Tri::edge(s))) {
        ++stats_.rejected_circumcenters;
        split_segment(Tri::edge(s));
        return;
      }
      // Parameter from source(s): corners of s are (k_min+1, k_min+2).
      const double bs = b[(k_min + 1) % 3], bt = b[(k_min + 2) % 3];
      double par = bt / (bs + bt);
      par = (std::min)((std::max)(par, 1e-6), 1 - 1e-6);
      if constexpr (rounds_steiner_points_v<Traits>) par = dyadic_parameter(par, len(s), tolerance, 1e-6, 1 - 1e-6);
      try {
        v = t_.split_edge(s, Traits::from_double(par));
      } catch (const Invalid_argument&) {
        ++stats_.skipped_faces;
        return;
      }
    }
    // Chew's rule: a segment is split only when it hides the circumcenter
    // from its face (the walk was blocked, refine_face()); a visible
    // circumcenter is kept even inside a segment's diametral circle, since
    // rejecting it and splitting that segment as well (Ruppert's rule) was
    // measured to insert more vertices on surfaces with many boundary edges.
    flip_around_new_vertex(v);
    ++stats_.circumcenter_insertions;
  }

  // Removes an inserted vertex and restores the Delaunay property around it.
  bool remove_free_vertex(Vertex_index v) {
    std::vector<Vertex_index> ring;
    for (const Vertex_index u : t_.vertices_around_target(v)) ring.push_back(u);
    if (!remove_flat_vertex(t_, v, stats_.flips)) {
      for (const Vertex_index u : ring) flipper_.push_edges_around(u);  // remove_vertex may have flipped
      stats_.flips += flipper_.run(touched_);
      return false;
    }
    for (const Vertex_index u : ring) flipper_.push_edges_around(u);
    stats_.flips += flipper_.run(touched_);
    for (const Vertex_index u : ring) touch_star(u);
    return true;
  }

  // Splits segment e at its midpoint, then removes the inserted free vertices
  // within its diametral circle (Chew).
  void split_segment(Edge_index e) {
    const Halfedge_index h = Tri::halfedge(e);
    const Vertex_index x = t_.source(h), y = t_.target(h);
    const double radius = len(h) / 2;
    Vertex_index v;
    try {
      v = t_.split_edge(h, FT(1) / FT(2));
    } catch (const Invalid_argument&) {
      ++stats_.skipped_faces;
      return;
    }
    ++stats_.segment_splits;
    if (chain_.size() <= v.idx()) chain_.resize(std::size_t(v.idx()) + 1, {null_index, null_index});
    if (!t_.is_input_vertex(x) && x.idx() < chain_.size()) chain_[v.idx()] = chain_[x.idx()];
    else if (!t_.is_input_vertex(y) && y.idx() < chain_.size()) chain_[v.idx()] = chain_[y.idx()];
    else chain_[v.idx()] = sorted(x.idx(), y.idx());
    flip_around_new_vertex(v);
    for (const Vertex_index u : free_vertices_within(v, radius))
      if (!t_.complex().is_removed(u) && remove_free_vertex(u)) ++stats_.removed_vertices;
    touch_star(v);
  }

  // Inserted vertices off segments at distance < r from v, found by unfolding
  // the faces around v into its tangent plane, without crossing segments.
  std::vector<Vertex_index> free_vertices_within(Vertex_index v, double r) {
    std::vector<Vertex_index> out;
    struct Item { Face_index f; std::array<P, 3> corner; };  // corners by the order of halfedge(f)
    std::vector<Item> queue;
    visited_.resize(t_.complex().face_capacity(), 0);
    std::vector<Face_index> marked;
    const auto corner_slot = [&](Face_index f, Halfedge_index src_of) {  // index of the side leaving corner k
      const Halfedge_index fh = t_.halfedge(f);
      return src_of == fh ? 0 : src_of == t_.next(fh) ? 1 : 2;
    };
    // The star of v, laid out around the origin.
    {
      double beta = 0;
      for (const Halfedge_index h : t_.halfedges_around_target(v)) {
        const Face_index f = t_.face(h);
        if (f.is_valid() && !visited_[f.idx()]) {
          const double corner = t_.corner_angle(h);
          const Halfedge_index n = t_.next(h), p = t_.next(n);
          const P pp{len(h) * std::cos(beta), len(h) * std::sin(beta)};
          const P qq{len(n) * std::cos(beta - corner), len(n) * std::sin(beta - corner)};
          Item it{f, {}};
          it.corner[corner_slot(f, h)] = pp;        // source(h) = p
          it.corner[corner_slot(f, n)] = P{0, 0};   // source(next h) = v
          it.corner[corner_slot(f, p)] = qq;        // source(prev h) = q
          visited_[f.idx()] = 1;
          marked.push_back(f);
          queue.push_back(it);
          beta -= corner;
        }
      }
    }
    const std::size_t max_faces = 4096;
    for (std::size_t i = 0; i < queue.size() && queue.size() < max_faces; ++i) {
      const Item it = queue[i];
      const Halfedge_index fh = t_.halfedge(it.f);
      const std::array<Halfedge_index, 3> side{fh, t_.next(fh), t_.next(t_.next(fh))};
      for (int k = 0; k < 3; ++k) {
        const Vertex_index u = t_.source(side[k]);
        const double du = std::hypot(it.corner[k].x, it.corner[k].y);
        if (u != v && du < r * (1 - 1e-9) && !t_.is_input_vertex(u) && !is_segment_vertex(u) &&
            std::find(out.begin(), out.end(), u) == out.end())
          out.push_back(u);
      }
      for (int k = 0; k < 3; ++k) {
        const Halfedge_index g = Tri::opposite(side[k]);
        const Face_index nf = t_.face(g);
        if (!nf.is_valid() || visited_[nf.idx()] || is_segment(Tri::edge(g))) continue;
        const P& a = it.corner[k];
        const P& b = it.corner[(k + 1) % 3];
        if (distance_to_segment(a, b) >= r) continue;
        // g runs b -> a in nf; nf lies left of g.
        const P apex = apex_left_of<Base_frame::measured_direction>(b, a, len(g), len(t_.prev(g)), len(t_.next(g)));
        Item ni{nf, {}};
        ni.corner[corner_slot(nf, g)] = b;
        ni.corner[corner_slot(nf, t_.next(g))] = a;
        ni.corner[corner_slot(nf, t_.prev(g))] = apex;
        visited_[nf.idx()] = 1;
        marked.push_back(nf);
        queue.push_back(ni);
      }
    }
    for (const Face_index f : marked) visited_[f.idx()] = 0;
    return out;
  }
  static double distance_to_segment(const P& a, const P& b) {  // from the origin
    const P d = b - a;
    const double l2 = dot(d, d);
    double s = l2 > 0 ? -dot(a, d) / l2 : 0;
    s = (std::min)((std::max)(s, 0.0), 1.0);
    const P x = a + s * d;
    return std::hypot(x.x, x.y);
  }

  Tri& t_;
  Refinement_settings<Tri> s_;
  Local_Delaunay_flipper<Tri> flipper_;
  Refinement_statistics stats_;
  [[no_unique_address]] Progress progress_;
  // The top is the face of the smallest angle bucket, then of the largest area.
  struct Queue_entry {
    double bucket;
    double area;
    size_type face;
    bool operator<(const Queue_entry& o) const {
      if (bucket != o.bucket) return bucket > o.bucket;
      if (area != o.area) return area < o.area;
      return face < o.face;
    }
  };
  std::priority_queue<Queue_entry> queue_;
  std::vector<Face_index> touched_;
  std::vector<unsigned char> small_;                 // by input vertex: some sector below 60 degrees
  std::vector<std::array<size_type, 2>> chain_;      // by split vertex: its original segment
  std::vector<unsigned char> visited_;               // scratch, by face
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
