// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_TRACKED_POINTS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_TRACKED_POINTS_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Operation_log.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

/// \file Correspondence/Tracked_points.h
/// The correspondence policy that keeps the location of points of the input
/// surface (every input vertex, and points registered by the user) in the
/// current triangulation, through flips, vertex scalings, insertions in faces,
/// edge splits and vertex removals; optionally it records the operation history.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// Where a tracked point is: at a live vertex, or in a face with barycentric
/// coordinates with respect to the corners `source(halfedge(f))`,
/// `target(halfedge(f))` and `target(next(halfedge(f)))`.
struct Surface_location {
  /// The vertex the point is at, or null when it is inside `face`.
  Vertex_index vertex;
  /// The face containing the point (null when the point is at `vertex`).
  Face_index face;
  /// Barycentric coordinates in `face`: nonnegative, summing to 1.
  std::array<double, 3> bary{1.0, 0.0, 0.0};
};

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// A correspondence policy that tracks points of the input surface. Point
/// `i < number_of_input_vertices()` is input vertex `i`: at its vertex while
/// the vertex lives, in a face once it was removed. Further points can be
/// registered with `add_point()`.
///
/// Every point's face and barycentric coordinates are kept current by the
/// local operations: a flip re-expresses the points of its two faces in the
/// two new faces through the 2D layout of the diamond; a removal lays out the
/// faces around the removed vertex and re-expresses their points (and the
/// vertex itself) in the face that replaces them; `scale_vertex()` changes
/// lengths only and keeps barycentric coordinates (the conformal map between
/// the two metrics is affine on each face); `insert_in_face()` re-expresses
/// the points of the split face. Coordinates are computed in `double` and
/// clamped to the face (a point at most rounding errors outside it is moved
/// onto its border). Points are stored per face in intrusive lists, so each
/// operation costs time proportional to the points of the faces it touches.
///
/// `split_edge()` (of an interior or a boundary edge) lays out the one or two
/// faces of the edge with the split point on it, before the split, and
/// re-expresses their points in the new faces.
///
/// When `record_history(true)` was called, the flips, scalings and removals
/// are also appended to `history()`, which `Operation_log::replay()` applies
/// to a copy of the original triangulation.
///
/// \cgalModels `CorrespondencePolicy`
class Tracked_points {
  // A position in a layout of faces.
  using Point = internal::Vector_2<double>;
  // The apex left of P -> Q (stored length `base`), at distance to_P from P and to_Q from Q.
  static Point apex_left_of(Point P, Point Q, double base, double to_P, double to_Q) {
    return internal::apex_left_of<internal::Base_frame::measured_direction_or_x_axis>(P, Q, base, to_P, to_Q);
  }

public:
  /// \name Points
  /// @{

  /// The number of tracked points.
  std::size_t number_of_points() const { return face_.size(); }
  /// The number of input vertices (the first points).
  std::size_t number_of_input_vertices() const { return input_vertices_; }

  /// Registers a point of face `f` of the triangulation `t` at barycentric
  /// coordinates `bary` (with respect to `source(halfedge(f))`,
  /// `target(halfedge(f))`, `target(next(halfedge(f)))`; nonnegative, not all
  /// zero; normalized here). Returns its index.
  /// \throws Invalid_argument for a removed face or bad coordinates.
  template <class Tri>
  std::size_t add_point(const Tri& t, Face_index f, const std::array<double, 3>& bary) {
    if (!f.is_valid() || f.idx() >= t.complex().face_capacity() || t.complex().is_removed(f))
      throw Invalid_argument("add_point: not a face of the triangulation");
    const double s = bary[0] + bary[1] + bary[2];
    if (!(bary[0] >= 0 && bary[1] >= 0 && bary[2] >= 0) || !(s > 0) || !std::isfinite(s))
      throw Invalid_argument("add_point: barycentric coordinates must be nonnegative, finite and not all zero");
    grow_faces(t);
    const std::size_t p = face_.size();
    face_.push_back(null_index);
    bary_.push_back({bary[0] / s, bary[1] / s, bary[2] / s});
    next_.push_back(null_index);
    prev_.push_back(null_index);
    link(p, f.idx());
    return p;
  }

  /// Where point `p` is now.
  Surface_location location(std::size_t p) const {
    Surface_location l;
    if (face_[p] == null_index) {
      l.vertex = Vertex_index(static_cast<size_type>(p));
    } else {
      l.face = Face_index(face_[p]);
      l.bary = bary_[p];
    }
    return l;
  }

  /// The points in face `f`, by calling `fn(point_index)` for each.
  template <class Fn>
  void for_each_point_in_face(Face_index f, Fn&& fn) const {
    if (f.idx() >= head_.size()) return;
    for (size_type p = head_[f.idx()]; p != null_index; p = next_[p]) fn(std::size_t(p));
  }

  /// @}

  /// \name History
  /// @{

  /// Whether the operations are recorded into `history()` from now on.
  void record_history(bool on) { recording_ = on; }
  /// Whether the operations are recorded.
  bool is_recording_history() const { return recording_; }
  /// The recorded operations.
  const Operation_log& history() const { return log_; }

  /// @}

  /// \name Hooks (called by the triangulation)
  /// @{

  /// Every input vertex is a point at its vertex; no other point.
  template <class Tri> void on_build(const Tri& t) {
    input_vertices_ = t.complex().vertex_capacity();
    face_.assign(input_vertices_, null_index);
    bary_.assign(input_vertices_, {1.0, 0.0, 0.0});
    next_.assign(input_vertices_, null_index);
    prev_.assign(input_vertices_, null_index);
    head_.assign(t.complex().face_capacity(), null_index);
    log_.clear();
  }

  /// Lays out the diamond of `e` and takes its points out of their faces.
  template <class Tri> void before_flip(const Tri& t, Edge_index e) {
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const double l = len(t, h);
    diamond_ =
        internal::diamond_layout(l, len(t, t.prev(h)), len(t, t.next(h)), len(t, t.next(o)), len(t, t.prev(o)));
    scratch_.clear();
    // Face of h: h (a->b), next (b->c), prev (c->a); face of o: o (b->a), next (a->d), prev (d->b).
    take_face_points(t, h, diamond_[0], diamond_[1], diamond_[2]);
    take_face_points(t, o, diamond_[1], diamond_[0], diamond_[3]);
  }

  /// Puts the points taken by `before_flip()` into the two new faces.
  template <class Tri> void after_flip(const Tri& t, Edge_index e) {
    if (recording_) log_.push_back({Operation_kind::flip, e.idx()});
    if (scratch_.empty()) return;
    // Now h runs d -> c with a third, o runs c -> d with b third.
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const auto& [a, b, c, d] = diamond_;
    place_points(t, std::array{t.face(h), t.face(o)}, std::array{h, o},
                 std::array{std::array{d, c, a}, std::array{c, d, b}}, 2);
  }

  /// Records the Delaunay adjustment of a flipped edge (lengths only).
  template <class Tri> void after_make_flipped_edge_Delaunay(const Tri&, Edge_index e) {
    if (recording_) log_.push_back({Operation_kind::make_flipped_edge_Delaunay, e.idx()});
  }

  /// Lengths only change: barycentric coordinates are kept.
  template <class Tri, class FT> void before_scale_vertex(const Tri&, Vertex_index, const FT&) {}

  /// Records the scaling.
  template <class Tri, class FT> void after_scale_vertex(const Tri&, Vertex_index v, const FT& factor) {
    if (recording_) log_.push_back({Operation_kind::scale_vertex, v.idx(), Tri::Traits_type::to_double(factor)});
  }

  /// Re-expresses the points of the split face `f` in its three new faces.
  template <class Tri> void after_insert_in_face(const Tri& t, Vertex_index v, Face_index f) {
    grow_faces(t);
    (void)v;
    if (head_[f.idx()] == null_index) return;
    // f kept its side halfedge(f) = h0 (a -> b) and the new faces (the last
    // two) hold the old sides h1 (b -> c) and h2 (c -> a), as their halfedges.
    const size_type nf = t.complex().face_capacity();
    const Face_index f1(nf - 2), f2(nf - 1);
    const Halfedge_index h0 = t.halfedge(f), h1 = t.halfedge(f1), h2 = t.halfedge(f2);
    const Halfedge_index b_to_v = t.next(h0), v_to_a = t.next(b_to_v);
    const double l01 = len(t, h0);
    const auto [a, b, c] = internal::face_layout(l01, len(t, h1), len(t, h2));
    const Point pv = internal::apex_above_base(l01, len(t, v_to_a), len(t, b_to_v));
    scratch_.clear();
    take_points_with_corners(f.idx(), a, b, c);
    place_points(t, std::array{f, f1, f2}, std::array{h0, h1, h2},
                 std::array{std::array{a, b, pv}, std::array{b, c, pv}, std::array{c, a, pv}}, 3);
  }

  /// Lays out the one or two faces of the edge of `h` (split at parameter
  /// `param` along `h` from its source) and takes their points out of them.
  template <class Tri, class FT> void before_split_edge(const Tri& t, Halfedge_index h, const FT& param) {
    grow_faces(t);
    // The triangulation keeps the interior side: orient the layout along it.
    const bool h_border = t.complex().is_border(h);
    const Halfedge_index kept = h_border ? t.opposite(h) : h, o = t.opposite(kept);
    const double s = Tri::Traits_type::to_double(param), tk = h_border ? 1 - s : s;
    const double l = len(t, kept);
    // kept runs a -> b with apex c; o runs b -> a with apex d (below the x axis).
    const auto [a, b, c] = internal::face_layout(l, len(t, t.next(kept)), len(t, t.prev(kept)));
    const Point n{tk * l, 0};
    split_other_interior_ = !t.complex().is_border(o);
    Point d{0, 0};
    if (split_other_interior_) d = internal::apex_below_base(l, len(t, t.next(o)), len(t, t.prev(o)));
    split_sides_ = {kept, t.next(kept), o, split_other_interior_ ? t.next(o) : o,
                    split_other_interior_ ? t.prev(o) : o};
    split_corners_ = {std::array{a, n, c}, std::array{b, c, n}, std::array{a, d, n}, std::array{d, b, n}};
    scratch_.clear();
    take_face_points(t, kept, a, b, c);
    if (split_other_interior_) take_face_points(t, o, b, a, d);
  }

  /// Puts the points taken by `before_split_edge()` into the two or four
  /// faces around the new vertex `v`.
  template <class Tri> void after_split_edge(const Tri& t, Vertex_index, Edge_index) {
    grow_faces(t);
    if (scratch_.empty()) return;
    // The sides kept their roles: kept (a -> v), next(kept) (b -> c), next(o) (a -> d), prev(o) (d -> b).
    const auto& [kept, h1, o, t1, t2] = split_sides_;
    (void)o;
    if (split_other_interior_)
      place_points(t, std::array{t.face(kept), t.face(h1), t.face(t1), t.face(t2)}, std::array{kept, h1, t1, t2},
                   split_corners_, 4);
    else
      place_points(t, std::array{t.face(kept), t.face(h1)}, std::array{kept, h1},
                   std::array{split_corners_[0], split_corners_[1]}, 2);
  }

  /// Lays out the faces around `v` and takes their points (and `v` itself,
  /// when it is an input vertex) out of them.
  template <class Tri> void before_remove_vertex(const Tri& t, Vertex_index v) {
    scratch_.clear();
    corners_.clear();
    const Halfedge_index in0 = t.halfedge(v);
    if (!t.is_boundary(v)) {
      // Fan u0 -> v, u1 -> v, u2 -> v: each face (u_k, v, u_{k+1}) laid out on the previous one.
      Point pu{0, 0};
      const Point pv{len(t, in0), 0};
      Halfedge_index in = in0;
      for (int k = 0; k < 3; ++k) {
        const Point apex = apex_left_of(pu, pv, len(t, in), len(t, t.prev(in)), len(t, t.next(in)));
        take_face_points(t, in, pu, pv, apex);
        remember_target(t.next(t.next(in)), pu);  // side y_k -> u_k
        pu = apex;
        in = t.opposite(t.next(in));
      }
      take_vertex(v, pv);
    } else if (t.degree(v) == 2) {
      // Ear: b_in (x -> v) border; its face is (v -> x, x -> y, y -> v), then the face across x -> y.
      const Halfedge_index vx = t.opposite(in0), side = t.next(vx), across = t.opposite(side);
      const Point px{0, 0}, py{len(t, side), 0};
      const Point pv = internal::apex_above_base(len(t, side), len(t, vx), len(t, t.next(side)));
      take_face_points(t, side, px, py, pv);
      take_vertex(v, pv);
      remember_target(side, py);
      remember_target(vx, px);
      if (!t.complex().is_border(across)) {
        const Point q = apex_left_of(py, px, len(t, across), len(t, t.prev(across)), len(t, t.next(across)));
        remember_target(across, px);
        remember_target(t.next(across), q);
        remember_target(t.prev(across), py);
      }
    } else {
      // Boundary vertex of degree three: faces (y, v, w) with a1 = v -> w, and (w, v, x).
      const Halfedge_index b_out = t.next(in0), i_in = t.opposite(b_out), a1 = t.next(i_in), a2 = t.opposite(a1);
      const Point pv{0, 0}, pw{len(t, a1), 0};
      const Point py = apex_left_of(pv, pw, len(t, a1), len(t, t.prev(a1)), len(t, t.next(a1)));
      const Point px = apex_left_of(pw, pv, len(t, a2), len(t, t.prev(a2)), len(t, t.next(a2)));
      take_face_points(t, a1, pv, pw, py);
      take_face_points(t, a2, pw, pv, px);
      take_vertex(v, pv);
      remember_target(t.next(a2), px);  // v -> x, becomes y -> x
      remember_target(t.next(t.next(a2)), pw);  // x -> w
      remember_target(t.next(a1), py);  // w -> y
    }
    if (recording_) log_.push_back({Operation_kind::remove_vertex, v.idx()});
  }

  /// Puts the points taken by `before_remove_vertex()` into the face `f` now covering the place.
  template <class Tri> void after_remove_vertex(const Tri& t, Vertex_index, Face_index f) {
    if (scratch_.empty()) return;
    if (!f.is_valid()) {
      // An ear alone in its component: nowhere to go; the points stay at their last face's place.
      throw Invalid_argument("tracked points: removed the last face of a component");
    }
    const Halfedge_index h = t.halfedge(f);
    const std::array<Point, 3> c{corner_position(t.prev(h)), corner_position(h), corner_position(t.next(h))};
    place_points(t, std::array{f}, std::array{h}, std::array<std::array<Point, 3>, 1>{c}, 1);
  }

  /// @}

private:
  struct Taken { size_type point; Point pos; };
  struct Corner { size_type halfedge; Point pos; };

  template <class Tri> static double len(const Tri& t, Halfedge_index h) {
    return Tri::Traits_type::to_double(t.length(h));
  }

  template <class Tri> void grow_faces(const Tri& t) {
    if (head_.size() < t.complex().face_capacity()) head_.resize(t.complex().face_capacity(), null_index);
  }

  void link(std::size_t p, size_type f) {
    face_[p] = f;
    prev_[p] = null_index;
    next_[p] = head_[f];
    if (head_[f] != null_index) prev_[head_[f]] = static_cast<size_type>(p);
    head_[f] = static_cast<size_type>(p);
  }
  void unlink(std::size_t p) {
    const size_type f = face_[p];
    if (prev_[p] != null_index) next_[prev_[p]] = next_[p];
    else head_[f] = next_[p];
    if (next_[p] != null_index) prev_[next_[p]] = prev_[p];
    face_[p] = null_index;
  }

  // Takes the points of face(g), whose halfedge g runs from P to Q with apex A.
  template <class Tri>
  void take_face_points(const Tri& t, Halfedge_index g, Point P, Point Q, Point A) {
    const Face_index f = t.face(g);
    if (head_[f.idx()] == null_index) return;
    // Corners in the order of halfedge(f): sources of hf, next(hf), prev(hf).
    const Halfedge_index hf = t.halfedge(f);
    std::array<Point, 3> c;
    if (hf == g) c = {P, Q, A};
    else if (hf == t.next(g)) c = {Q, A, P};
    else c = {A, P, Q};
    take_points_with_corners(f.idx(), c[0], c[1], c[2]);
  }
  void take_points_with_corners(size_type f, Point c0, Point c1, Point c2) {
    for (size_type p = head_[f]; p != null_index;) {
      const size_type nx = next_[p];
      scratch_.push_back({p, internal::point_at(std::array{c0, c1, c2}, bary_[p])});
      face_[p] = null_index;
      p = nx;
    }
    head_[f] = null_index;
  }
  void take_vertex(Vertex_index v, Point pos) {
    if (v.idx() < input_vertices_ && face_[v.idx()] == null_index) scratch_.push_back({v.idx(), pos});
  }
  void remember_target(Halfedge_index h, Point pos) { corners_.push_back({h.idx(), pos}); }
  Point corner_position(Halfedge_index h) const {
    for (const Corner& c : corners_)
      if (c.halfedge == h.idx()) return c.pos;
    return corners_.empty() ? Point{0, 0} : corners_.front().pos;  // not reached for valid removals
  }

  // Puts each taken point into the candidate face (one of `n`) where its
  // barycentric coordinates are the least negative; corners given in the
  // order of halfedge(face) which must equal the given halfedges.
  template <class Tri, std::size_t N>
  void place_points(const Tri& t, std::array<Face_index, N> faces, std::array<Halfedge_index, N> sides,
                    std::array<std::array<Point, 3>, N> corners, std::size_t n) {
    // Rotate each candidate's corners to the order of halfedge(face).
    for (std::size_t k = 0; k < n; ++k) {
      const Halfedge_index hf = t.halfedge(faces[k]);
      if (hf == t.next(sides[k])) corners[k] = {corners[k][1], corners[k][2], corners[k][0]};
      else if (hf != sides[k]) corners[k] = {corners[k][2], corners[k][0], corners[k][1]};
    }
    // A candidate whose layout is degenerate to rounding (a flip at a
    // straight boundary vertex can make a sliver ear of nearly zero area) gives
    // meaningless coordinates: use it only when every candidate is one.
    std::array<bool, N> usable{};
    bool any_usable = false;
    for (std::size_t k = 0; k < n; ++k) {
      const auto& [p, q, r] = corners[k];
      const double d = internal::twice_signed_area(p, q, r);
      const double longest = (std::max)(
          {internal::squared_distance(p, q), internal::squared_distance(q, r), internal::squared_distance(r, p)});
      usable[k] = std::abs(d) > 1e-10 * longest;
      any_usable = any_usable || usable[k];
    }
    for (const Taken& tk : scratch_) {
      std::size_t best = 0;
      std::array<double, 3> best_b{1.0 / 3, 1.0 / 3, 1.0 / 3};
      double best_min = -std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < n; ++k) {
        if (any_usable && !usable[k]) continue;
        const auto b = internal::barycentric_or_nearest_corner(corners[k], tk.pos);
        const double m = (std::min)({b[0], b[1], b[2]});
        if (m > best_min) { best_min = m; best = k; best_b = b; }
        if (m >= 0) break;
      }
      bary_[tk.point] = internal::clamp_to_simplex_or_centroid(best_b);
      link(tk.point, faces[best].idx());
    }
    scratch_.clear();
  }

  std::vector<size_type> face_;                 // per point: its face, null when at its vertex
  std::vector<std::array<double, 3>> bary_;     // per point
  std::vector<size_type> next_, prev_;          // per point: intrusive list of its face
  std::vector<size_type> head_;                 // per face: first point
  std::size_t input_vertices_ = 0;
  std::array<Point, 4> diamond_{};
  std::array<Halfedge_index, 5> split_sides_{};
  std::array<std::array<Point, 3>, 4> split_corners_{};
  bool split_other_interior_ = false;
  std::vector<Taken> scratch_;
  std::vector<Corner> corners_;
  bool recording_ = false;
  Operation_log log_;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_TRACKED_POINTS_H
