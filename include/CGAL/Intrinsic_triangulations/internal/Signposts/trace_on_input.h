// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_TRACE_ON_INPUT_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_TRACE_ON_INPUT_H

// A straight line walked over the input surface of the signposts from a
// surface point in a direction, by unfolding the input faces it crosses into
// the plane of the first (internal/Geometry/face_unfolding.h). Which side of
// the line a laid-out corner lies on is CGAL's exact orientation of the
// corner against two points of the line, so that the walk's decisions agree
// with each other; a corner exactly on the line is a vertex the line passes
// through, and a direction along an input edge (the stored angle of an input
// halfedge, or 0 or pi on an edge) runs along that edge, without a layout.

#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/trace_straight_line.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/Vector_2.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/barycentric.h>
#include <CGAL/Intrinsic_triangulations/internal/Geometry/face_unfolding.h>
#include <CGAL/Intrinsic_triangulations/internal/Signposts/input_directions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// The result of a straight line traced over the input
/// (`Signposts::trace_on_input()`, `Signposts::trace()`).
template <class FT>
struct Input_trace {
  /// How it ended: `reached` (the whole distance), `blocked` (at the boundary,
  /// or at a boundary vertex the line ran into), `step_limit`.
  Trace_status status = Trace_status::reached;
  /// Where it ended.
  Input_location<FT> end;
  /// The direction at `end` pointing back along the line, in the angle
  /// coordinates of `end` (see `Signposts`).
  double direction_back = 0;
  /// The distance walked.
  double distance = 0;
  /// The input edges crossed transversally, in order; `t_intrinsic` is the
  /// fraction of the requested distance at the crossing.
  std::vector<Input_edge_crossing<FT>> crossings;
  /// The number of input vertices the line ran through (and went on straight,
  /// in their rescaled angle coordinates).
  std::size_t vertices_passed = 0;
};

namespace internal {

// A line ending this close to a vertex it runs into (relative to its length)
// ends at the vertex: the end of a traced intrinsic edge is its target, up to
// the rounding of the walk.
inline constexpr double arrival_tolerance = 1e-12;
// An end whose barycentric coordinate in its input face is below this is on
// the input edge opposite that corner.
inline constexpr double on_input_edge_tolerance = 1e-10;

template <class FT>
class Input_line_walk {
  using P = Vector_2<double>;
  using Face = Laid_out_face<double>;
  using Location = Surface_point<FT>;

public:
  // Without `record_crossings` the result has no crossings (locating a point needs only the end).
  Input_line_walk(const Signpost_input<FT>& in, std::size_t max_steps, bool record_crossings = true)
      : in_(in), budget_(max_steps), record_(record_crossings) {}

  Input_trace<FT> run(Location start, double phi, double distance) {
    total_ = distance;
    start = normalized(start, phi);
    if (!(distance > 0)) {
      r_.end = start;
      r_.direction_back = phi;
      return r_;
    }
    double rem = distance;
    for (;;) {
      bool more = false;
      if (start.is_vertex()) {
        more = leave_vertex(start.vertex, phi, rem);
      } else if (start.is_edge()) {
        more = leave_edge_point(start, phi, rem);
      } else {
        const Face F = lay_out_face<double>(in_.mesh, in_.len(), start.face);
        const std::array<double, 3> b{to_double(start.barycentric[0]), to_double(start.barycentric[1]),
                                      to_double(start.barycentric[2])};
        more = leave_face_point(F, point_at(F.corner, b), P{std::cos(phi), std::sin(phi)}, rem);
      }
      if (!more) return r_;
      // A vertex the line ran through: go on from it.
      start = Location::at_vertex(next_vertex_);
      phi = next_phi_;
      rem = next_rem_;
    }
  }

private:
  static double to_double(const FT& x) { return CGAL::to_double(x); }
  static double angle_of(const P& v) { return std::atan2(v.y, v.x); }
  static P unit(const P& v) { return (1 / std::hypot(v.x, v.y)) * v; }
  static P rotate(const P& u, double a) {
    const double c = std::cos(a), s = std::sin(a);
    return {u.x * c - u.y * s, u.x * s + u.y * c};
  }
  static P side_direction(const Face& F, int k) { return unit(F.corner[(k + 1) % 3] - F.corner[k]); }

  // A location at a vertex given as an edge end or a face corner becomes that
  // vertex; the direction is then taken in the vertex's coordinates.
  Location normalized(Location s, double& phi) const {
    if (s.is_edge()) {
      if (s.t <= FT(0)) return Location::at_vertex(in_.mesh.source(s.halfedge));
      if (s.t >= FT(1)) return Location::at_vertex(in_.mesh.target(s.halfedge));
      if (in_.mesh.is_border(s.halfedge)) {  // use the interior side; its frame is turned by pi
        phi = wrap_angle(phi + std::numbers::pi);
        return Location::on_edge(Delta_complex::opposite(s.halfedge), FT(1) - s.t);
      }
    } else if (s.is_face()) {
      const Halfedge_index h = in_.mesh.halfedge(s.face);
      const std::array<Halfedge_index, 3> side{h, in_.mesh.next(h), in_.mesh.prev(h)};
      for (int k = 0; k < 3; ++k)
        if (s.barycentric[k] >= FT(1)) return Location::at_vertex(in_.mesh.source(side[k]));
    }
    return s;
  }

  // The line of the current leg, for the exact side tests.
  void set_line(const P& o, const P& d, double scale) {
    o_ = o;
    d_ = d;
    q_ = o + scale * d;
  }
  int side_of(const P& c) const {
    using K = CGAL::Epick;
    return int(CGAL::orientation(K::Point_2(o_.x, o_.y), K::Point_2(q_.x, q_.y), K::Point_2(c.x, c.y)));
  }
  static double scale_of(const Face& F) {
    return (std::max)({std::hypot(F.corner[1].x - F.corner[0].x, F.corner[1].y - F.corner[0].y),
                       std::hypot(F.corner[2].x - F.corner[1].x, F.corner[2].y - F.corner[1].y),
                       std::hypot(F.corner[0].x - F.corner[2].x, F.corner[0].y - F.corner[2].y)});
  }

  bool leave_vertex(Vertex_index w, double phi, double rem) {
    if (const Halfedge_index g = in_.along(w, phi); g.is_valid()) return along_edge(g, 0, rem);
    const Halfedge_index g = in_.wedge_at(w, phi);
    const Face F = lay_out_face<double>(in_.mesh, in_.len(), in_.mesh.face(g));
    const int k = F.index_of(g);
    const double psi = (phi - in_.angle(g) + (phi < in_.angle(g) ? two_pi : 0.0)) / in_.rescale(w);
    const P o = F.corner[k], d = rotate(side_direction(F, k), psi);
    set_line(o, d, scale_of(F));
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    // Rounding of the rotation may put the line along a side of the wedge.
    if (side_of(F.corner[a]) >= 0) return along_edge(F.side[k], 0, rem);
    if (side_of(F.corner[b]) <= 0) return along_edge(Delta_complex::opposite(F.side[b]), 0, rem);
    return walk(F, a, rem);
  }

  bool leave_edge_point(const Location& s, double phi, double rem) {
    const Halfedge_index g = s.halfedge;
    const double t = to_double(s.t), L = in_.len()[g.idx() / 2];
    if (phi == 0) return along_edge(g, t * L, rem);
    if (phi == std::numbers::pi) return along_edge(Delta_complex::opposite(g), (1 - t) * L, rem);
    const bool first_side = phi < std::numbers::pi;
    const Halfedge_index side = first_side ? g : Delta_complex::opposite(g);
    if (in_.mesh.is_border(side)) return stop(Trace_status::blocked, s, phi, 0);
    const Face F = lay_out_face<double>(in_.mesh, in_.len(), in_.mesh.face(side));
    const int k = F.index_of(side);
    const double tk = first_side ? t : 1 - t;
    const P o = F.corner[k] + tk * (F.corner[(k + 1) % 3] - F.corner[k]);
    const P d = rotate(side_direction(F, k), first_side ? phi : phi - std::numbers::pi);
    set_line(o, d, scale_of(F));
    const int a = (k + 1) % 3, b = k, c = (k + 2) % 3;
    if (side_of(F.corner[a]) >= 0) return along_edge(side, tk * L, rem);
    if (side_of(F.corner[b]) <= 0) return along_edge(Delta_complex::opposite(side), (1 - tk) * L, rem);
    return enter_past_apex(F, a, b, c, rem);
  }

  bool leave_face_point(const Face& F, const P& o, const P& d, double rem) {
    set_line(o, d, scale_of(F));
    const std::array<int, 3> s{side_of(F.corner[0]), side_of(F.corner[1]), side_of(F.corner[2])};
    for (int k = 0; k < 3; ++k)
      if (s[k] < 0 && s[(k + 1) % 3] > 0) return walk(F, k, rem);
    for (int k = 0; k < 3; ++k)
      if (s[k] == 0 && dot(F.corner[k] - o, d) > 0) return through_corner(F, k, rem);
    return end_in_face(F, rem);  // a line that leaves no side: the start is the end
  }

  // In F entered across the side from corner b (left) to corner a (right),
  // the line leaves by the side beside apex c that it crosses, or through c.
  bool enter_past_apex(const Face& F, int a, int b, int c, double rem) {
    const int sc = side_of(F.corner[c]);
    if (sc > 0) return walk(F, a, rem);  // side a -> c
    if (sc < 0) return walk(F, c, rem);  // side c -> b
    (void)b;
    return through_corner(F, c, rem);
  }

  // The line leaves F through its corner k, unless it ends before.
  bool through_corner(const Face& F, int k, double rem) {
    const double along = dot(F.corner[k] - o_, d_);
    if (along >= rem) return end_in_face(F, rem);
    const bool arrives = rem - along <= arrival_tolerance * total_;
    const Halfedge_index side = F.side[k];
    const Vertex_index w = in_.mesh.source(side);
    double psi = wrap_angle(angle_of(P{-d_.x, -d_.y}) - angle_of(side_direction(F, k)));
    const double corner = in_.corner_at_source(side);
    if (psi > corner) psi = psi > corner + (two_pi - corner) / 2 ? 0.0 : corner;  // rounding out of the corner
    const double back = in_.angle(side) + in_.rescale(w) * psi;
    if (arrives) return stop(Trace_status::reached, Location::at_vertex(w), back, total_);
    return through_vertex(w, back, rem - along);
  }

  bool through_vertex(Vertex_index w, double back, double rem) {
    ++r_.vertices_passed;
    if (in_.mesh.is_border(w)) {
      r_.status = Trace_status::blocked;
      r_.end = Location::at_vertex(w);
      r_.direction_back = back;
      r_.distance = total_ - rem;
      return false;
    }
    if (budget_ == 0) return stop(Trace_status::step_limit, Location::at_vertex(w), back, total_ - rem);
    --budget_;
    next_vertex_ = w;
    next_phi_ = wrap_angle(back + std::numbers::pi);
    next_rem_ = rem;
    return true;
  }

  // Along input halfedge g from distance `offset` past its source.
  bool along_edge(Halfedge_index g, double offset, double rem) {
    const double L = in_.len()[g.idx() / 2], reach = offset + rem;
    const auto edge_point = [&](double x) {
      return in_.mesh.is_border(g) ? Location::on_edge(Delta_complex::opposite(g), FT(1 - x / L))
                                   : Location::on_edge(g, FT(x / L));
    };
    const double back_on_edge = in_.mesh.is_border(g) ? 0.0 : std::numbers::pi;
    const double slack = arrival_tolerance * total_;
    if (reach < L - slack) return stop(Trace_status::reached, edge_point(reach), back_on_edge, total_);
    const Vertex_index w = in_.mesh.target(g);
    const double back = in_.angle(Delta_complex::opposite(g));
    if (reach <= L + slack) return stop(Trace_status::reached, Location::at_vertex(w), back, total_);
    return through_vertex(w, back, reach - L);
  }

  // Walks from the current face, which the line leaves by side k (corner k
  // right of the line, corner k+1 left of it).
  bool walk(Face cur, int k, double rem) {
    for (;;) {
      const P A = cur.corner[k], B = cur.corner[(k + 1) % 3];
      const double oA = cross(d_, A - o_), oB = cross(d_, B - o_);
      double s = oA / (oA - oB);
      if (!(s >= 0)) s = 0;
      if (!(s <= 1)) s = 1;
      const P x = A + s * (B - A);
      const double along = dot(x - o_, d_);
      // A crossing at the end (up to rounding) is not one: the end is on the side.
      if (along >= rem - arrival_tolerance * total_) return end_in_face(cur, rem);
      const Halfedge_index g = cur.side[k], og = Delta_complex::opposite(g);
      // The direction back, made only where the walk stops on this side.
      const auto back = [&] { return wrap_angle(angle_of(P{-d_.x, -d_.y}) - angle_of(side_direction(cur, k))); };
      if (in_.mesh.is_border(og))
        return stop(Trace_status::blocked, Location::on_edge(g, FT(s)), back(), total_ - rem + (std::max)(along, 0.0));
      if (budget_ == 0)
        return stop(Trace_status::step_limit, Location::on_edge(g, FT(s)), back(),
                    total_ - rem + (std::max)(along, 0.0));
      --budget_;
      if (record_) r_.crossings.push_back({g, FT(s), FT((total_ - rem + along) / total_)});
      const Face next = unfold_across(in_.mesh, in_.len(), cur, g, k);
      const int j = next.index_of(og);
      // In `next`, og runs B -> A: corner j is B (left), j+1 is A (right), j+2 the apex.
      const int c = (j + 2) % 3, sc = side_of(next.corner[c]);
      if (sc == 0) return through_corner(next, c, rem);
      k = sc > 0 ? (j + 1) % 3 : c;
      cur = next;
    }
  }

  bool end_in_face(const Face& F, double rem) {
    const P e = o_ + rem * d_;
    const std::array<double, 3> b = clamp_to_simplex_or_centroid(F.barycentric(e));
    const P back_direction{-d_.x, -d_.y};
    // An end this close to an interior input edge is on it (as the integer
    // coordinates place their vertices): side k + 1, opposite corner k.
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      const Halfedge_index side = F.side[j];
      if (b[k] < on_input_edge_tolerance && !in_.mesh.is_border(Delta_complex::opposite(side))) {
        const double x = b[(k + 2) % 3] / (b[j] + b[(k + 2) % 3]);
        if (!(x > 0 && x < 1)) break;
        const double back = wrap_angle(angle_of(back_direction) - angle_of(side_direction(F, j)));
        return stop(Trace_status::reached, Location::on_edge(side, FT(x)), back, total_);
      }
    }
    const double back = wrap_angle(angle_of(back_direction) - angle_of(side_direction(F, 0)));
    return stop(Trace_status::reached, Location::in_face(F.face, {FT(b[0]), FT(b[1]), FT(b[2])}), back, total_);
  }

  bool stop(Trace_status status, const Location& end, double back, double distance) {
    r_.status = status;
    r_.end = end;
    r_.direction_back = back;
    r_.distance = distance;
    return false;
  }

  const Signpost_input<FT>& in_;
  std::size_t budget_;
  bool record_;
  Input_trace<FT> r_;
  double total_ = 0;
  P o_{}, d_{}, q_{};
  Vertex_index next_vertex_{};
  double next_phi_ = 0, next_rem_ = 0;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_TRACE_ON_INPUT_H
