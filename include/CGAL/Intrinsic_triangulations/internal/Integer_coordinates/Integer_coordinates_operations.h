// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_INTEGER_COORDINATES_OPERATIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_INTEGER_COORDINATES_OPERATIONS_H

// Out-of-class members of Integer_coordinates (included by Integer_coordinates.h):
// the coordinate updates of insertions and splits, and the validity check.

namespace CGAL {
namespace Intrinsic_triangulations {

template <class Traits>
template <class Tri>
void Integer_coordinates<Traits>::prepare_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b) {
  const Delta_complex& dc = t.complex();
  const Face_point_data d = locate_in_face(t, f, b);
  pending_ = Pending{};
  pending_.location = d.location;
  const Halfedge_index h0 = dc.halfedge(f);
  const std::array<Halfedge_index, 3> hs{h0, dc.next(h0), dc.next(dc.next(h0))};
  for (int q = 0; q < 3; ++q) {
    pending_.n_to_corner[q] = internal::crossings_to_corner(d.counts, d.region, q);
    pending_.r_at_corner[q] = wrap(r_[hs[q]] + shared01(hs[q]) + internal::fans_before(d.counts, d.region, q),
                                   dc.source(hs[q]));
  }
  if (d.location.is_face()) prepare_insert_on_arc(t, hs, d);
}

// A point of an intrinsic face that lies (up to rounding) on an input edge goes
// on that input edge: left in the input face, the new edges would all cross
// the input edge at the same point, a degenerate common subdivision.
template <class Traits>
template <class Tri>
void Integer_coordinates<Traits>::prepare_insert_on_arc(const Tri& t, const std::array<Halfedge_index, 3>& hs,
                                                        const Face_point_data& d) {
  const Location& l = d.location;
  const FT snap(on_input_edge_tolerance);
  int j = 0;
  for (int k = 1; k < 3; ++k)
    if (l.barycentric[k] < l.barycentric[j]) j = k;
  if (!(l.barycentric[j] < snap) || !(l.barycentric[(j + 1) % 3] > snap) || !(l.barycentric[(j + 2) % 3] > snap))
    return;
  // The input halfedge of the located input face opposite corner j: the
  // region of the point is on its left.
  const Halfedge_index g0 = in().complex.halfedge(l.face);
  const std::array<Halfedge_index, 3> sides{g0, in().complex.next(g0), in().complex.next(in().complex.next(g0))};
  const Halfedge_index near = sides[(j + 1) % 3];
  const Counts& F = d.counts;
  const Region& r = d.region;
  // The arcs bounding the region, each with the region across it, the input
  // halfedge entering the face at its end on a side and, for a fan arc, its corner.
  struct Arc {
    Region across;
    Halfedge_index entering;
    int fan_corner;
  };
  std::vector<Arc> arcs;
  const auto corner_arc = [&](int k, std::int64_t level, const Region& across) {
    arcs.push_back(Arc{across, crossing_input_halfedge(t, hs[k], level), -1});
  };
  const auto centre = [&](std::int64_t sub) { Region c; c.sub = sub; return c; };
  const auto strip = [&](int k, std::int64_t level) { Region c; c.corner = k; c.level = level; return c; };
  if (r.corner >= 0) {
    const int k = r.corner;
    if (r.level > 0) corner_arc(k, r.level - 1, strip(k, r.level - 1));
    if (r.level + 1 < F.c[k]) corner_arc(k, r.level, strip(k, r.level + 1));
    else corner_arc(k, r.level, centre(F.fan < 0 ? 0 : (k == (F.fan + 1) % 3 ? 0 : F.e[F.fan])));
  } else {
    for (int k = 0; k < 3; ++k) {
      if (F.c[k] == 0) continue;
      if (F.fan >= 0 && k == (F.fan + 1) % 3 && r.sub != 0) continue;
      if (F.fan >= 0 && k == (F.fan + 2) % 3 && r.sub != F.e[F.fan]) continue;
      corner_arc(k, F.c[k] - 1, strip(k, F.c[k] - 1));
    }
    if (F.fan >= 0) {
      const int k1 = (F.fan + 1) % 3;
      if (r.sub > 0)
        arcs.push_back(Arc{centre(r.sub - 1), crossing_input_halfedge(t, hs[k1], F.c[k1] + r.sub - 1), F.fan});
      if (r.sub < F.e[F.fan])
        arcs.push_back(Arc{centre(r.sub + 1), crossing_input_halfedge(t, hs[k1], F.c[k1] + r.sub), F.fan});
    }
  }
  const Arc* on = nullptr;
  for (const Arc& a : arcs) {
    if (Delta_complex::edge(a.entering) != Delta_complex::edge(near)) continue;
    if (on != nullptr) return;  // the same input edge twice: keep the point in its face
    on = &a;
  }
  if (on == nullptr) return;
  const FT b1 = l.barycentric[(j + 1) % 3], b2 = l.barycentric[(j + 2) % 3];
  pending_.location = Location::on_edge(near, b2 / (b1 + b2));
  pending_.on_arc = true;
  for (int q = 0; q < 3; ++q) {
    const std::int64_t here = internal::crossings_to_corner(F, r, q), there = internal::crossings_to_corner(F, on->across, q);
    pending_.r_at_corner[q] =
        wrap(r_[hs[q]] + shared01(hs[q]) +
                 (std::min)(internal::fans_before(F, r, q), internal::fans_before(F, on->across, q)),
             t.complex().source(hs[q]));
    if (on->fan_corner == q) {
      // v -> corner q runs along the input edge, the way it enters the face.
      pending_.n_to_corner[q] = -1;
      pending_.r_v_corner[q] = on->entering == near ? 0 : 1;
    } else {
      // Input direction 0 at v runs along `near`, its left (the region's side)
      // counterclockwise next: a corner across the arc sees direction 0 first.
      pending_.n_to_corner[q] = (std::min)(here, there);
      pending_.r_v_corner[q] = here > there ? 0 : 1;
    }
  }
}

template <class Traits>
template <class Tri>
void Integer_coordinates<Traits>::finish_insert_in_face(const Tri& t, Vertex_index v, Face_index) {
  const Delta_complex& dc = t.complex();
  grow(dc);
  loc_[v.idx()] = pending_.location;
  ndir_[v.idx()] = number_of_input_directions(v);
  // Delta_complex::insert_in_face: new edges ea, eb, ec (consecutive) join v to
  // corners 0, 1, 2 of the old face; halfedge 2e runs v -> corner, 2e+1 corner -> v.
  const size_type first = Delta_complex::edge(dc.halfedge(v)).idx();
  for (int q = 0; q < 3; ++q) {
    const size_type e = first + q;
    n_[e] = pending_.n_to_corner[q];
    r_[2 * e] = pending_.on_arc ? pending_.r_v_corner[q] : 0;
    r_[2 * e + 1] = pending_.r_at_corner[q];
    shared_[e] = n_[e] < 0 ? input_direction(v, r_[2 * e]).idx() : null_index;
  }
}

template <class Traits>
template <class Tri>
void Integer_coordinates<Traits>::prepare_split(const Tri& t, Halfedge_index h, const FT& param) {
  const Delta_complex& dc = t.complex();
  pending_ = Pending{};
  pending_.h_interior = !dc.is_border(h);
  pending_.twin_interior = !dc.is_border(Delta_complex::opposite(h));
  const std::int64_t n = n_[h.idx() / 2];
  pending_.old_r_twin = r_[Delta_complex::opposite(h)];
  std::int64_t m = 0;
  if (n < 0) {
    pending_.shared_split = true;
    const Halfedge_index g = shared_input_halfedge(h);
    const FT t0 = param_along(dc.source(h), g, true), t1 = param_along(dc.target(h), g, false);
    const FT tv = t0 + param * (t1 - t0);
    Halfedge_index gv = g;
    FT tl = tv;
    if (in().complex.is_border(gv)) { gv = Delta_complex::opposite(g); tl = FT(1) - tv; }
    pending_.location = Location::on_edge(gv, tl);
    pending_.shared_along = g;
    pending_.dir_to_target = (gv == g) ? 0 : 1;
    pending_.n_first = pending_.n_second = -1;
  } else {
    Intrinsic_edge_trace tr;
    internal::Trace_geometry<FT> geo;
    trace_with_layout(t, h, tr, geo);
    while (m < n && tr.crossings[std::size_t(m)].t_intrinsic < param) ++m;
    // A split point where h crosses an input edge (up to rounding) goes on that
    // input edge: left in a face, it would make every new edge at it cross the
    // input edge at the same point, a degenerate subdivision.
    const FT snap(on_input_edge_tolerance);
    for (const std::int64_t q : {m - 1, m}) {
      if (q < 0 || q >= n) continue;
      const Crossing& c = tr.crossings[std::size_t(q)];
      const FT dq = c.t_intrinsic - param;
      if (dq <= snap && -dq <= snap) {
        pending_.on_crossing = q;
        pending_.location = Location::on_edge(c.input_halfedge, c.t_input);
        break;
      }
    }
    if (pending_.on_crossing >= 0) {
      m = pending_.on_crossing;
      pending_.n_first = m;
      pending_.n_second = n - m - 1;
    } else {
      const Vec X = geo.S + param * (geo.T - geo.S);
      const Face_layout& L = geo.faces[std::size_t(m)];
      pending_.location = Location::in_face(L.face, internal::clamp_to_simplex(L.barycentric(X)));
      pending_.n_first = m;
      pending_.n_second = n - m;
    }
  }
  // The apex edges, in each face, as side 0 of that face starting at h (resp. its twin).
  const std::array<Halfedge_index, 2> sides{h, Delta_complex::opposite(h)};
  for (int s = 0; s < 2; ++s) {
    const Halfedge_index x = sides[s];
    if (dc.is_border(x)) continue;
    const std::int64_t mx = (s == 0) ? m : (n < 0 ? 0 : n - m - (pending_.on_crossing >= 0 ? 1 : 0));
    const Counts F = counts(dc, x);
    const Region r = internal::region_on_side0(F, mx);
    const Halfedge_index x2 = dc.next(dc.next(x));
    pending_.n_apex[s] = internal::crossings_to_corner(F, r, 2);
    pending_.r_apex[s] = wrap(r_[x2] + shared01(x2) + internal::fans_before(F, r, 2), dc.source(x2));
    if (pending_.on_crossing >= 0) {
      // The input edge through v: along side 0 from corner 0 its arc is a
      // corner-0 arc (to side 2), a fan arc of the apex (v -> apex runs along
      // it) or a corner-1 arc (to side 1). The apex edge does not cross it.
      const bool fan_of_apex = F.fan == 2 && mx >= F.c[0] && mx < F.c[0] + F.e[2];
      const std::int64_t beyond = internal::crossings_to_corner(F, internal::region_on_side0(F, mx + 1), 2);
      pending_.n_apex[s] = fan_of_apex ? -1 : (std::min)(pending_.n_apex[s], beyond);
      // Input direction 0 at v enters the face of h, direction 1 the twin's:
      // the first of them counterclockwise from v -> apex (inclusive).
      pending_.r_v_apex[s] = (fan_of_apex || mx < F.c[0]) ? s : 1 - s;
    }
  }
}

template <class Traits>
template <class Tri>
void Integer_coordinates<Traits>::finish_split(const Tri& t, Vertex_index v, Edge_index cont) {
  const Delta_complex& dc = t.complex();
  grow(dc);
  loc_[v.idx()] = pending_.location;
  ndir_[v.idx()] = number_of_input_directions(v);
  const Pending& P = pending_;
  // The kept interior halfedge k runs source -> v (the split halfedge h, or its twin
  // when h was a border halfedge); cont's halfedge 2e' runs v -> old target of k.
  const Halfedge_index nb = cont.halfedge();  // v -> b
  const Halfedge_index bn = Delta_complex::opposite(nb);
  const Halfedge_index nc = Delta_complex::halfedge(Edge_index(cont.idx() + 1));  // v -> c (apex of k's face)
  const Halfedge_index kept = dc.prev(nc);                                        // a -> v
  const Halfedge_index kt = Delta_complex::opposite(kept);                        // v -> a
  // Which pending side (0: the split halfedge h) is kept's face.
  const int sk = P.h_interior ? 0 : 1, so = 1 - sk;
  const bool other_face = P.h_interior && P.twin_interior;
  const std::int64_t n_kept = P.h_interior ? P.n_first : P.n_second;
  const std::int64_t n_cont = P.h_interior ? P.n_second : P.n_first;
  n_[kept.idx() / 2] = n_kept;
  n_[cont.idx()] = n_cont;
  n_[nc.idx() / 2] = P.n_apex[sk];
  r_[Delta_complex::opposite(nc)] = P.r_apex[sk];
  r_[nc] = 0;
  if (other_face) {
    const Halfedge_index nd_h = Delta_complex::halfedge(Edge_index(cont.idx() + 2));  // v -> d
    n_[nd_h.idx() / 2] = P.n_apex[so];
    r_[Delta_complex::opposite(nd_h)] = P.r_apex[so];
    r_[nd_h] = 0;
    shared_[nd_h.idx() / 2] = null_index;
  }
  // bn (b -> v) keeps the direction of the old twin of kept (b -> a).
  const std::int64_t old_twin_r = P.h_interior ? P.old_r_twin : r_[kt];
  shared_[nc.idx() / 2] = null_index;
  if (P.shared_split) {
    // Directions at v: towards b (target of kept) and towards a.
    const Halfedge_index g_kept = shared_input_halfedge(kept);  // along kept, a -> b direction
    const std::int64_t to_b = (g_kept == P.location.halfedge) ? 0 : 1;
    r_[bn] = old_twin_r;
    r_[nb] = to_b;
    r_[kt] = 1 - to_b;
    r_[nc] = 1 - to_b;  // next counterclockwise after v -> c is v -> a
    if (other_face) r_[Delta_complex::halfedge(Edge_index(cont.idx() + 2))] = to_b;
    shared_[cont.idx()] = g_kept.idx();  // 2e' runs v -> b, like kept
  } else if (P.on_crossing >= 0) {
    // v on the input edge it was split at (an edge not shared, so both faces
    // interior and kept = source(h) -> v): direction 0 enters the face of h.
    const Halfedge_index g = P.location.halfedge;
    r_[bn] = old_twin_r;
    r_[nb] = 0;  // v -> target(h): the next direction counterclockwise is 0
    r_[kt] = 1;  // v -> source(h): then comes direction 1
    shared_[cont.idx()] = null_index;
    r_[nc] = P.r_v_apex[0];
    if (P.n_apex[0] < 0) shared_[nc.idx() / 2] = g.idx();
    const Halfedge_index nd_h = Delta_complex::halfedge(Edge_index(cont.idx() + 2));
    r_[nd_h] = P.r_v_apex[1];
    if (P.n_apex[1] < 0) shared_[nd_h.idx() / 2] = Delta_complex::opposite(g).idx();
  } else {
    r_[bn] = old_twin_r;
    r_[nb] = 0;
    r_[kt] = 0;
    shared_[cont.idx()] = null_index;
  }
}

template <class Traits>
template <class Tri>
std::string Integer_coordinates<Traits>::check_validity(const Tri& t) const {
  const Delta_complex& dc = t.complex();
  if (n_.size() < dc.edge_capacity() || r_.size() < dc.halfedge_capacity() || shared_.size() < dc.edge_capacity() ||
      loc_.size() < dc.vertex_capacity())
    return "integer coordinates: arrays smaller than the triangulation";
  const auto str = [](auto i) { return std::to_string(i.idx()); };
  for (const Edge_index e : dc.edges()) {
    const std::int64_t n = n_[e.idx()];
    if (n < -1) return "edge " + str(e) + ": normal coordinate below -1";
    if ((n < 0) != (shared_[e.idx()] != null_index)) return "edge " + str(e) + ": shared flag and -1 disagree";
    if (dc.is_border(e) && n != -1) return "boundary edge " + str(e) + " is not shared";
    if (n < 0) {
      for (const Halfedge_index h : {Delta_complex::halfedge(e), Delta_complex::opposite(Delta_complex::halfedge(e))}) {
        const Vertex_index s = dc.source(h);
        if (nd(s) <= 0) return "shared edge " + str(e) + " at a vertex without input directions";
        if (r_[h] < 0 || r_[h] >= nd(s)) return "halfedge " + str(h) + ": roundabout out of range";
        if (input_direction(s, r_[h]) != shared_input_halfedge(h))
          return "shared halfedge " + str(h) + ": its roundabout is not its input halfedge";
      }
    }
  }
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h0 = dc.halfedge(f);
    const Halfedge_index hs[3] = {h0, dc.next(h0), dc.next(dc.next(h0))};
    const std::int64_t a = n_[hs[0].idx() / 2], b = n_[hs[1].idx() / 2], c = n_[hs[2].idx() / 2];
    if (!Counts::admissible(a, b, c)) return "face " + str(f) + ": odd sum of normal coordinates";
    const Counts F = Counts::from(a, b, c);
    if (F.fan >= 0 && nd(dc.source(hs[F.fan])) <= 0)
      return "face " + str(f) + ": arcs end at a vertex without input directions";
  }
  for (const Vertex_index v : dc.vertices()) {
    const std::int64_t d = nd(v);
    const Halfedge_index first = Delta_complex::opposite(dc.halfedge(v));
    const bool boundary = dc.is_border(v);
    if (boundary && r_[first] != 0) return "boundary vertex " + str(v) + ": first roundabout is not 0";
    std::int64_t total = 0;
    Halfedge_index x = first;
    for (size_type guard = 0;; ++guard) {
      if (guard > dc.halfedge_capacity()) return "vertex " + str(v) + ": corrupt fan";
      if (r_[x] < 0 || (d > 0 && r_[x] >= d) || (d == 0 && r_[x] != 0))
        return "halfedge " + str(x) + ": roundabout out of range";
      if (dc.is_border(x)) { total += shared01(x); break; }
      const Counts F = counts(dc, x);
      const std::int64_t between = shared01(x) + (F.fan == 0 ? F.e[0] : 0);
      total += between;
      const Halfedge_index y = Delta_complex::opposite(dc.prev(x));
      if (!dc.is_border(y) || boundary) {
        if (y != first && r_[y] != wrap(r_[x] + between, v))
          return "halfedge " + str(y) + ": roundabout " + std::to_string(r_[y]) + " expected " +
                 std::to_string(wrap(r_[x] + between, v));
      }
      if (y == first) {
        if (r_[first] != wrap(r_[x] + between, v)) return "vertex " + str(v) + ": roundabouts do not close up";
        break;
      }
      x = y;
    }
    if (total != d)
      return "vertex " + str(v) + ": " + std::to_string(total) + " input edges end there, expected " +
             std::to_string(d);
  }
  return {};
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_INTEGER_COORDINATES_OPERATIONS_H
