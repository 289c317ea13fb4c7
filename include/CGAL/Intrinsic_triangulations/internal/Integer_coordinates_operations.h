// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_OPERATIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_OPERATIONS_H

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
    shared_[e] = null_index;
    r_[2 * e] = 0;
    r_[2 * e + 1] = pending_.r_at_corner[q];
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
    if (input_.is_border(gv)) { gv = Delta_complex::opposite(g); tl = FT(1) - tv; }
    pending_.location = Location::on_edge(gv, tl);
    pending_.shared_along = g;
    pending_.dir_to_target = (gv == g) ? 0 : 1;
    pending_.n_first = pending_.n_second = -1;
  } else {
    Intrinsic_edge_trace tr;
    internal::Trace_geometry<FT> geo;
    trace_with_layout(t, h, tr, geo);
    while (m < n && tr.crossings[std::size_t(m)].t_intrinsic < param) ++m;
    const Vec X = geo.S + param * (geo.T - geo.S);
    const Face_layout& L = geo.faces[std::size_t(m)];
    std::array<FT, 3> b = L.barycentric(X);
    FT s(0);
    for (FT& x : b) { if (x < FT(0)) x = FT(0); s = s + x; }
    for (FT& x : b) x = x / s;
    pending_.location = Location::in_face(L.face, b);
    pending_.n_first = m;
    pending_.n_second = n - m;
  }
  // The apex edges, in each face, as side 0 of that face starting at h (resp. its twin).
  const std::array<Halfedge_index, 2> sides{h, Delta_complex::opposite(h)};
  for (int s = 0; s < 2; ++s) {
    const Halfedge_index x = sides[s];
    if (dc.is_border(x)) continue;
    const std::int64_t mx = (s == 0) ? m : (n < 0 ? 0 : n - m);
    const Counts F = counts(dc, x);
    const Region r = internal::region_on_side0(F, mx);
    const Halfedge_index x2 = dc.next(dc.next(x));
    pending_.n_apex[s] = internal::crossings_to_corner(F, r, 2);
    pending_.r_apex[s] = wrap(r_[x2] + shared01(x2) + internal::fans_before(F, r, 2), dc.source(x2));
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

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_OPERATIONS_H
