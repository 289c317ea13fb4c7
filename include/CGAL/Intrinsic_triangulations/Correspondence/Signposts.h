// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_SIGNPOSTS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_SIGNPOSTS_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/triangle_layout.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/input_directions.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/trace_on_input.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

/// \file Correspondence/Signposts.h
/// The signpost correspondence policy (Sharp, Soliman and Crane, "Navigating
/// Intrinsic Triangulations", 2019): a direction angle per halfedge and an
/// input location per vertex, updated by every local operation.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The correspondence policy that keeps signposts: it relates the intrinsic
/// triangulation to its input, the triangulation as it was when built
/// (`on_build`), by the direction of every intrinsic halfedge at its source
/// and the input location of every intrinsic vertex.
///
/// **Angle coordinates.** A direction at a point of the input is an angle in
/// the coordinates of the point's location (`vertex_location()`):
/// - at an input vertex `w`: its *rescaled* angle coordinates, the true angle
///   from the reference direction times `2 pi / angle sum` (`pi / angle sum`
///   on the boundary), so that they run over `[0, 2 pi)` (`[0, pi]`). The
///   reference (angle 0) is the opposite of the input's `halfedge(w)`; on the
///   boundary that is the interior side of the incoming border edge, and the
///   outgoing border halfedge is at `pi`. `input_angle()` gives the angle of
///   each input halfedge at its source;
/// - on an input edge (`Kind::edge` with halfedge `g`): the angle from `g`'s
///   direction, counterclockwise, `(0, pi)` entering `face(g)` and
///   `(pi, 2 pi)` entering the face of its opposite;
/// - in an input face `f` (`Kind::face`): the angle from the direction of
///   `halfedge(f)` in the face's plane.
///
/// **What it stores.** Per intrinsic halfedge `h`, `angle(h)`: the direction
/// of `h` at `source(h)` in that vertex's angle coordinates. Per intrinsic
/// vertex, `vertex_location()`: an input vertex at itself, an inserted vertex
/// on an input edge or in an input face.
///
/// **Updates.** A flip gives the new diagonal's directions from the layout of
/// the diamond (the old sides' directions plus the corner angles, rescaled).
/// An insertion in a face or a split of an edge locates the new vertex by
/// tracing a straight line over the input (`trace_on_input()`) from its
/// nearest neighbour along the new edge, and sets its directions from the
/// arrival direction and the layout of the split face(s); the split of an
/// edge that runs along an input edge (`shared_input_halfedge()`) puts the
/// vertex on that input edge by interpolating its ends' parameters, with no
/// trace. The removal of an inserted vertex keeps the other directions (a
/// joined boundary edge takes the direction of the removed half). The
/// triangulation's decisions never depend on the signposts: with the same
/// operations, a triangulation with signposts has the same connectivity and
/// lengths, bit for bit, as one with any other policy.
///
/// Angles and traces are computed in `double` from the lengths, whatever the
/// number type; the side of a traced line each input vertex lies on is CGAL's
/// exact orientation predicate on the unfolded layout.
///
/// **Lazy directions.** The directions of an input vertex's halfedges are
/// computed when an operation, a walk or a query first needs them, and kept:
/// the const queries fill that cache, so one `Signposts` must not be queried
/// from two threads at once.
///
/// **Not supported.** Input vertices cannot be removed (`Invalid_argument`).
/// `scale_vertex()` changes the metric, after which the signposts describe
/// the input no longer (no hook is defined for it). `mollify()` right after
/// construction makes the mollified lengths the input's.
///
/// \tparam Traits the traits of the triangulation.
/// \cgalModels `CorrespondencePolicy`
template <class Traits>
class Signposts {
public:
  /// The length type.
  using FT = typename Traits::FT;
  /// A point of the input.
  using Location = Input_location<FT>;
  /// A line traced over the input.
  using Trace = Input_trace<FT>;

  /// \name Hooks (see `CorrespondencePolicy`)
  /// @{

  /// Records the input (connectivity and lengths; the directions of its
  /// halfedges are made when first needed); every vertex at its input vertex.
  template <class Tri> void on_build(const Tri& t) {
    input_.build(t.complex(), t.lengths(), [](const FT& x) { return Traits::to_double(x); });
    input_vertices_ = t.complex().vertex_capacity();
    input_halfedges_ = t.complex().halfedge_capacity();
    angle_ = internal::Growing_array<double>(input_halfedges_);
    changed_edge_ = internal::Zeroed_vector<unsigned char>(input_halfedges_ / 2);
    inserted_loc_.clear();
    changed_ = false;
  }

  /// Computes the directions of the flipped diagonal from the diamond's layout.
  template <class Tri> void before_flip(const Tri& t, Edge_index e) {
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    const auto q = internal::diamond_layout(len(t, h), len(t, t.prev(h)), len(t, t.next(h)), len(t, t.next(o)),
                                            len(t, t.prev(o)));
    // h: A -> B with apex C above, o: B -> A with apex D below; the new h runs D -> C, o runs C -> D.
    const Halfedge_index db = t.prev(o), ca = t.prev(h);
    flip_angles_ = {direction_at(t, t.source(db), direction(db) + rescale(t.source(db)) * ccw(q[1] - q[3], q[2] - q[3])),
                    direction_at(t, t.source(ca), direction(ca) + rescale(t.source(ca)) * ccw(q[0] - q[2], q[3] - q[2]))};
  }
  /// Installs the directions computed by `before_flip`.
  template <class Tri> void after_flip(const Tri& t, Edge_index e) {
    const Halfedge_index h = t.halfedge(e);
    if (e.idx() < changed_edge_.size()) changed_edge_[e.idx()] = 1;  // both directions are new
    angle_[h.idx()] = flip_angles_[0];
    angle_[t.opposite(h).idx()] = flip_angles_[1];
    snap_to_input_edge(t, h);
    snap_to_input_edge(t, t.opposite(h));
    changed_ = true;
  }

  /// Lays out the face and the new vertex.
  template <class Tri> void before_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b) {
    const Halfedge_index h0 = t.halfedge(f), h1 = t.next(h0), h2 = t.next(h1);
    const auto c = internal::face_layout(len(t, h0), len(t, h1), len(t, h2));
    pending_ = {};
    pending_.corner = {c[0], c[1], c[2], Point{}};
    pending_.side = {h0, h1, h2, Halfedge_index()};
    pending_.p = internal::point_at(c, std::array<double, 3>{Traits::to_double(b[0]), Traits::to_double(b[1]),
                                                             Traits::to_double(b[2])});
  }
  /// Locates the new vertex by a trace from its nearest corner and sets the
  /// directions of the new edges.
  template <class Tri> void after_insert_in_face(const Tri& t, Vertex_index v, Face_index) {
    grow(t);
    const Pending& P = pending_;
    const size_type first = t.edge(t.halfedge(v)).idx();  // the new edges go to corners 0, 1, 2
    std::array<Halfedge_index, 3> from_corner, to_corner;
    for (int k = 0; k < 3; ++k) {
      to_corner[k] = Halfedge_index(2 * (first + k));
      from_corner[k] = Halfedge_index(2 * (first + k) + 1);
      const Halfedge_index side = P.side[k];  // corner k -> corner k+1
      const Vertex_index x = t.source(side);
      angle_[from_corner[k].idx()] = direction_at(
          t, x, direction(side) + rescale(x) * ccw(P.corner[(k + 1) % 3] - P.corner[k], P.p - P.corner[k]));
    }
    int u = 0;
    for (int k = 1; k < 3; ++k)
      if (internal::squared_distance(P.corner[k], P.p) < internal::squared_distance(P.corner[u], P.p)) u = k;
    place_new_vertex(t, v, from_corner[u], std::array<Halfedge_index, 4>{to_corner[0], to_corner[1], to_corner[2]},
                     3, u);
    for (int k = 0; k < 3; ++k) {
      snap_to_input_edge(t, to_corner[k]);
      snap_to_input_edge(t, from_corner[k]);
    }
    changed_ = true;
  }

  /// Lays out the one or two faces of the split edge with the split point.
  template <class Tri> void before_split_edge(const Tri& t, Halfedge_index h, const FT& param) {
    const bool h_border = t.complex().is_border(h);
    const Halfedge_index kept = h_border ? t.opposite(h) : h, o = t.opposite(kept);
    const double s = Traits::to_double(param), tk = h_border ? 1 - s : s, l = len(t, kept);
    pending_ = {};
    pending_.kept = kept;
    pending_.tk = tk;
    pending_.other_interior = !t.complex().is_border(o);
    // kept: A -> B with apex C above; o: B -> A with apex D below (when interior).
    const auto c = internal::face_layout(l, len(t, t.next(kept)), len(t, t.prev(kept)));
    pending_.corner = {c[0], c[1], c[2], Point{}};
    pending_.side = {kept, t.prev(kept), o, Halfedge_index()};
    if (pending_.other_interior) {
      pending_.corner[3] = internal::apex_below_base(l, len(t, t.next(o)), len(t, t.prev(o)));
      pending_.side[3] = t.prev(o);
    }
    pending_.p = Point{tk * l, 0};
    pending_.old_twin_angle = direction(o);
    pending_.shared = shared_input_halfedge(t, kept);
  }
  /// Locates the new vertex (on the input edge the split edge runs along, or
  /// by a trace from its nearer end) and sets the directions of the new edges.
  template <class Tri> void after_split_edge(const Tri& t, Vertex_index v, Edge_index cont) {
    grow(t);
    const Pending& P = pending_;
    const Halfedge_index kept = P.kept, back_to_a = t.opposite(kept);
    const Halfedge_index to_b(2 * cont.idx()), from_b(2 * cont.idx() + 1);
    const Halfedge_index to_c(2 * (cont.idx() + 1)), from_c(2 * (cont.idx() + 1) + 1);
    own_directions(Delta_complex::edge(kept));  // back_to_a, its other half, gets a new one
    angle_[from_b.idx()] = P.old_twin_angle;
    const Halfedge_index ca = P.side[1];
    angle_[from_c.idx()] = direction_at(t, t.source(ca), direction(ca) + rescale(t.source(ca)) *
                                                                          ccw(P.corner[0] - P.corner[2],
                                                                              P.p - P.corner[2]));
    // v's outgoing halfedges, by the corner they go to: A (0), B (1), C (2), D (3).
    std::array<Halfedge_index, 4> out{back_to_a, to_b, to_c, Halfedge_index()};
    std::size_t n = 3;
    if (P.other_interior) {
      const Halfedge_index to_d(2 * (cont.idx() + 2)), from_d(2 * (cont.idx() + 2) + 1);
      const Halfedge_index db = P.side[3];
      angle_[from_d.idx()] = direction_at(t, t.source(db), direction(db) + rescale(t.source(db)) *
                                                                            ccw(P.corner[1] - P.corner[3],
                                                                                P.p - P.corner[3]));
      out[3] = to_d;
      n = 4;
    }
    changed_ = true;
    if (P.shared.is_valid() && place_on_shared_edge(t, v, out, n)) return;
    // Trace from the nearer end: from A along kept, or from B along its old twin (now from_b).
    const bool from_a = P.tk <= 0.5;
    place_new_vertex(t, v, from_a ? kept : from_b, out, n, from_a ? 0 : 1);
    for (std::size_t k = 0; k < n; ++k) {
      snap_to_input_edge(t, out[k]);
      snap_to_input_edge(t, t.opposite(out[k]));
    }
  }

  /// Refuses the removal of an input vertex.
  /// \throws Invalid_argument if `v` is an input vertex.
  template <class Tri> void before_remove_vertex_flips(const Tri&, Vertex_index v) {
    if (v.idx() >= input_vertices_ + inserted_loc_.size() || vertex_location(v).is_vertex())
      throw Invalid_argument("remove_vertex: vertex " + std::to_string(v.idx()) +
                             " is an input vertex; only inserted vertices can be removed");
  }
  /// When two boundary edges are joined, the kept halfedge takes the
  /// direction of the removed one at the far end.
  template <class Tri> void before_remove_vertex(const Tri& t, Vertex_index v) {
    if (t.is_boundary(v) && t.degree(v) == 3) {
      const Halfedge_index b_in = t.halfedge(v), b_out = t.next(b_in);
      const double a = direction(t.opposite(b_out));
      own_directions(Delta_complex::edge(b_in));
      angle_[t.opposite(b_in).idx()] = a;
    }
    changed_ = true;
  }

  /// After `mollify()` with no operation since `on_build`: the mollified
  /// lengths become the input's.
  template <class Tri> void after_mollify(const Tri& t) {
    if (!changed_) on_build(t);
  }

  /// @}

  /// \name The input
  /// @{

  /// The input's connectivity (the triangulation when it was built).
  const Delta_complex& input() const { return input_.mesh; }
  /// The length of input edge `e`.
  const FT& input_length(Edge_index e) const { return input_.length[e.idx()]; }
  /// The direction of input halfedge `g` at its source, in that input vertex's rescaled angle coordinates.
  double input_angle(Halfedge_index g) const { return input_.angle(g); }
  /// The sum of the input's corner angles at input vertex `w`.
  double input_angle_sum(Vertex_index w) const { return input_.angle_sum(w); }

  /// @}

  /// \name Signposts
  /// @{

  /// The direction of intrinsic halfedge `h` at its source, in the angle
  /// coordinates of its source's location.
  double angle(Halfedge_index h) const { return direction(h); }
  /// Where intrinsic vertex `v` lies on the input.
  Location vertex_location(Vertex_index v) const {
    return v.idx() < input_vertices_ ? Location::at_vertex(v) : inserted_loc_[v.idx() - input_vertices_];
  }
  /// The factor from true angles at intrinsic vertex `v` to its angle
  /// coordinates: `2 pi / angle sum` (`pi / angle sum` on the boundary) at an
  /// input vertex, 1 elsewhere.
  double angle_scale(Vertex_index v) const { return rescale(v); }
  /// The input halfedge that intrinsic halfedge `h` runs along, in the same
  /// direction, or null: the one whose direction at `h`'s source is `h`'s,
  /// exactly (as for the edges never flipped and their split parts).
  template <class Tri> Halfedge_index shared_input_halfedge(const Tri& t, Halfedge_index h) const {
    const Location l = vertex_location(t.source(h));
    const double a = direction(h);
    if (l.is_vertex()) return input_.along(l.vertex, a);
    if (l.is_edge()) {
      if (a == 0) return l.halfedge;
      if (a == std::numbers::pi) return Delta_complex::opposite(l.halfedge);
    }
    return Halfedge_index();
  }

  /// @}

  /// \name Tracing
  /// @{

  /// Traces the straight line over the input from `start` in direction
  /// `direction` (in the angle coordinates of `start`; a location on an edge
  /// at `t = 0` or `1`, or at a face corner, is that vertex and takes its
  /// coordinates) for `distance`. Input faces are unfolded across the edges it
  /// crosses; it runs along an input edge when its direction is that edge's
  /// exactly; through an input vertex it passes on straight in the vertex's
  /// rescaled coordinates (`direction_back + pi`), and it stops at the
  /// boundary, at a boundary vertex, or after `max_steps` faces (default four
  /// times the input's faces plus 64).
  /// \throws Invalid_argument for a location that is not one of the input
  ///         (index out of range, parameter or coordinates not finite), or a
  ///         direction or distance that is not finite.
  Trace trace_on_input(const Location& start, double direction, double distance, std::size_t max_steps = 0) const {
    return walk_on_input(start, direction, distance, max_steps, true);
  }

  /// The trace of intrinsic halfedge `h` over the input: from the location of
  /// its source along `angle(h)` for its length. Its end is the location of
  /// `target(h)` up to rounding. A straight line into a vertex crosses no
  /// input edge of that vertex on its last stretch, nor one into a point of an
  /// input edge that edge (in the planar unfolding of the faces around the
  /// end, both would be segments of the line); crossings of those edges right
  /// after the start or right before the end are rounding (a line passing
  /// beside its end), and are not in the result.
  template <class Tri> Trace trace(const Tri& t, Halfedge_index h) const {
    const Location source = vertex_location(t.source(h)), target = vertex_location(t.target(h));
    Trace tr = trace_on_input(source, direction(h), len(t, h));
    const auto at = [&](const Location& l, Halfedge_index g) {
      if (l.is_vertex()) return input_.mesh.source(g) == l.vertex || input_.mesh.target(g) == l.vertex;
      return l.is_edge() && Delta_complex::edge(g) == Delta_complex::edge(l.halfedge);
    };
    while (!tr.crossings.empty() && at(target, tr.crossings.back().input_halfedge)) tr.crossings.pop_back();
    std::size_t k = 0;
    while (k < tr.crossings.size() && at(source, tr.crossings[k].input_halfedge)) ++k;
    tr.crossings.erase(tr.crossings.begin(), tr.crossings.begin() + std::ptrdiff_t(k));
    return tr;
  }

  /// @}

private:
  using Point = internal::Vector_2<double>;

  struct Pending {
    std::array<Point, 4> corner{};          // the layout: insertion a, b, c; split A, B, C, D
    std::array<Halfedge_index, 4> side{};   // insertion: the sides from corners 0, 1, 2; split: kept, C -> A, o, D -> B
    Point p{};                              // the new vertex in the layout
    Halfedge_index kept{};                  // split: the interior halfedge kept
    double tk = 0;                          // split: the parameter along kept
    bool other_interior = false;
    double old_twin_angle = 0;              // split: the direction of B -> A at B
    Halfedge_index shared{};                // split: the input halfedge kept runs along
  };

  template <class Tri> static double len(const Tri& t, Halfedge_index h) { return Traits::to_double(t.length(h)); }
  // The counterclockwise angle from u to w.
  static double ccw(const Point& u, const Point& w) {
    return std::atan2(internal::cross(u, w), internal::dot(u, w));
  }
  static double heading(const Point& u) { return std::atan2(u.y, u.x); }

  void require_input_location(const Location& l) const {
    const Delta_complex& in = input_.mesh;
    const auto finite = [](const FT& x) { return std::isfinite(Traits::to_double(x)); };
    bool ok = false;
    if (l.is_vertex()) ok = l.vertex.idx() < in.vertex_capacity();
    else if (l.is_edge()) ok = l.halfedge.idx() < in.halfedge_capacity() && finite(l.t);
    else if (l.is_face())
      ok = l.face.idx() < in.face_capacity() && finite(l.barycentric[0]) && finite(l.barycentric[1]) &&
           finite(l.barycentric[2]);
    if (!ok) throw Invalid_argument("trace_on_input: the start is not a location of the input");
  }

  Trace walk_on_input(const Location& start, double direction, double distance, std::size_t max_steps,
                      bool record_crossings) const {
    require_input_location(start);
    if (!std::isfinite(direction) || !std::isfinite(distance))
      throw Invalid_argument("trace_on_input needs a finite direction and distance");
    if (max_steps == 0) max_steps = 4 * std::size_t(input_.mesh.number_of_faces()) + 64;
    internal::Input_line_walk<FT> walk(input_, max_steps, record_crossings);
    return walk.run(start, direction, distance);
  }

  double rescale(Vertex_index v) const {
    if (v.idx() < input_vertices_) return input_.rescale(v);
    const Location& l = inserted_loc_[v.idx() - input_vertices_];
    return l.is_vertex() ? input_.rescale(l.vertex) : 1.0;
  }

  // The direction of intrinsic halfedge h: an input edge no operation has
  // changed keeps its ends and directions, the input's; the others' are in angle_.
  double direction(Halfedge_index h) const {
    if (h.idx() < input_halfedges_ && !changed_edge_[h.idx() / 2]) return input_.angle(h);
    return angle_[h.idx()];
  }
  // Before one direction of input edge e changes: both into angle_.
  void own_directions(Edge_index e) {
    if (e.idx() >= changed_edge_.size() || changed_edge_[e.idx()]) return;
    const Halfedge_index h = Delta_complex::halfedge(e), o = Delta_complex::opposite(h);
    angle_[h.idx()] = input_.angle(h);
    angle_[o.idx()] = input_.angle(o);
    changed_edge_[e.idx()] = 1;
  }
  Location& inserted_location(Vertex_index v) { return inserted_loc_[v.idx() - input_vertices_]; }
  // x as a direction at v: in [0, 2 pi), or within [0, pi] on the boundary.
  template <class Tri> static double direction_at(const Tri& t, Vertex_index v, double x) {
    if (!t.is_boundary(v)) return internal::wrap_angle(x);
    return (std::clamp)(x, 0.0, std::numbers::pi);
  }

  template <class Tri> void grow(const Tri& t) {
    angle_.resize(t.complex().halfedge_capacity());
    inserted_loc_.resize(t.complex().vertex_capacity() - input_vertices_);
  }

  // Locates v by tracing `along` (from the vertex at layout corner `u` to v)
  // and sets the directions of v's outgoing halfedges `out[k]`, which go to
  // layout corner k.
  template <class Tri>
  void place_new_vertex(const Tri& t, Vertex_index v, Halfedge_index along, const std::array<Halfedge_index, 4>& out,
                        std::size_t n, int u) {
    // trace(t, along) without its crossings: they do not change where it ends.
    const Trace tr = walk_on_input(vertex_location(t.source(along)), direction(along), len(t, along), 0, false);
    inserted_location(v) = tr.end;
    set_directions_at(t, v, tr.direction_back, out, n, u);
  }
  // v's directions: out[u] (to corner u) at `base`, the others turned by the layout's angles at v.
  template <class Tri>
  void set_directions_at(const Tri& t, Vertex_index v, double base, const std::array<Halfedge_index, 4>& out,
                         std::size_t n, int u) {
    const Pending& P = pending_;
    const double s = rescale(v), ref = heading(P.corner[u] - P.p);
    for (std::size_t k = 0; k < n; ++k)
      angle_[out[k].idx()] =
          int(k) == u ? base : direction_at(t, v, base + s * internal::wrap_angle(heading(P.corner[k] - P.p) - ref));
  }

  // A new halfedge whose direction is within rounding of an input halfedge's
  // (or of 0 or pi on an input edge), and whose target lies at that input
  // halfedge's target or on its edge, runs along it: it takes its direction
  // exactly, so that `shared_input_halfedge()` sees it.
  template <class Tri> void snap_to_input_edge(const Tri& t, Halfedge_index h) {
    const Location from = vertex_location(t.source(h)), to = vertex_location(t.target(h));
    const double a = direction(h);
    const auto ends_on = [&](Halfedge_index g) {
      return (to.is_vertex() && to.vertex == input_.mesh.target(g)) ||
             (to.is_edge() && Delta_complex::edge(to.halfedge) == Delta_complex::edge(g));
    };
    const auto close = [&](double x, double y) {
      const double d = std::abs(x - y);
      return (std::min)(d, internal::two_pi - d) <= snap_tolerance;
    };
    if (to.is_face()) return;  // on no input edge
    if (from.is_vertex()) {
      // The first of the input star's halfedges, counterclockwise from the reference.
      bool done = false;
      input_.for_each_out(from.vertex, [&](Halfedge_index g) {
        if (done || !ends_on(g)) return;
        const double x = input_.angle(g);
        if (close(a, x)) {
          angle_[h.idx()] = x;
          done = true;
        }
      });
    } else if (from.is_edge()) {
      for (const double x : {0.0, std::numbers::pi}) {
        const Halfedge_index g = x == 0 ? from.halfedge : Delta_complex::opposite(from.halfedge);
        if (ends_on(g) && close(a, x)) {
          angle_[h.idx()] = x;
          return;
        }
      }
    }
  }
  static constexpr double snap_tolerance = 1e-9;

  // The parameter of an input location along input halfedge g (it must lie on
  // g's edge); `at_end` chooses the end of a loop.
  double param_on(const Location& l, Halfedge_index g, bool at_end) const {
    if (l.is_vertex()) {
      const bool s = l.vertex == input_.mesh.source(g), e = l.vertex == input_.mesh.target(g);
      if (s && e) return at_end ? 1.0 : 0.0;
      return s ? 0.0 : (e ? 1.0 : -1.0);
    }
    if (l.is_edge()) {
      if (l.halfedge == g) return Traits::to_double(l.t);
      if (l.halfedge == Delta_complex::opposite(g)) return 1 - Traits::to_double(l.t);
    }
    return -1.0;
  }

  // The split of an edge along input halfedge g: v on g between its ends.
  template <class Tri>
  bool place_on_shared_edge(const Tri& t, Vertex_index v, const std::array<Halfedge_index, 4>& out, std::size_t n) {
    const Pending& P = pending_;
    const Halfedge_index g = P.shared;
    const double pa = param_on(vertex_location(t.source(P.kept)), g, false);
    const double pb = param_on(vertex_location(t.target(out[1])), g, true);
    if (!(pa >= 0 && pb >= 0 && pb > pa)) return false;
    double tv = pa + P.tk * (pb - pa);
    if (!(tv > pa && tv < pb)) tv = (pa + pb) / 2;
    inserted_location(v) = Location::on_edge(g, FT(tv));
    // In g's frame v -> B is at 0 and the layout's x axis is along g.
    set_directions_at(t, v, 0.0, out, n, 1);
    return true;
  }

  internal::Signpost_input<FT> input_;
  size_type input_vertices_ = 0, input_halfedges_ = 0;  // the input's capacities (inserted ones come after)
  internal::Growing_array<double> angle_;  // per intrinsic halfedge (see direction())
  internal::Zeroed_vector<unsigned char> changed_edge_;  // per input edge: its directions are in angle_
  std::vector<Location> inserted_loc_;     // per inserted vertex, from input_vertices_ on
  std::array<double, 2> flip_angles_{};
  Pending pending_;
  bool changed_ = false;
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// An intrinsic triangulation with signposts.
template <class Traits = Filtered_intrinsic_traits>
using Signpost_triangulation = Intrinsic_triangulation<Traits, Signposts<Traits>>;

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_SIGNPOSTS_H
