// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The edges of a simplified triangulation drawn on the input surface for
// `intrinsic view --simplify`. Simplification changes the metric (each removed
// vertex is flattened first), so a coarse edge has no trace on the input; what
// is on the input is the tracked points' map, affine on each input face (the
// prolongation's assumption): an input edge whose ends lie in two coarse faces
// across a coarse edge crosses it where the straight segment between its ends,
// laid out in those two faces, crosses it. In each input face the crossings of
// one coarse edge are joined to each other, or to a corner that is an end of it.

#ifndef INTRINSIC_CLI_VIEW_COARSE_EDGES_H
#define INTRINSIC_CLI_VIEW_COARSE_EDGES_H

#include "cli_common.h"
#include "view_page.h"

#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace {

struct Coarse_edge_drawing {
  std::size_t edges_drawn_whole = 0;  // coarse edges drawn as one polyline from one end to the other
  std::size_t crossings = 0;          // points where an input edge crosses a coarse edge
};

using Plane_point = std::array<double, 2>;

// A face of the coarse triangulation unfolded into the plane of a walk: its
// halfedges from halfedge(face) on, and the position of each one's source.
struct Unfolded_face {
  IT::Face_index face;
  std::array<IT::Halfedge_index, 3> h;
  std::array<Plane_point, 3> source;
};

template <class Tri>
Unfolded_face first_unfolded_face(const Tri& tr, IT::Face_index f) {
  const auto c = tr.layout_face(f);
  const IT::Halfedge_index h0 = tr.halfedge(f);
  Unfolded_face u{f, {h0, tr.next(h0), tr.prev(h0)}, {}};
  for (int m = 0; m < 3; ++m) u.source[m] = {CGAL::to_double(c[m].x()), CGAL::to_double(c[m].y())};
  return u;
}

// The face across side m of `u`, unfolded: the apex left of the shared edge, from the lengths.
template <class Tri>
Unfolded_face unfold_across(const Tri& tr, const Unfolded_face& u, int m) {
  const IT::Halfedge_index ho = tr.opposite(u.h[m]);
  const Plane_point S = u.source[(m + 1) % 3], T = u.source[m];  // source(ho), target(ho)
  const double dx = T[0] - S[0], dy = T[1] - S[1], d = std::hypot(dx, dy);
  const double a = CGAL::to_double(tr.length(tr.prev(ho))), b = CGAL::to_double(tr.length(tr.next(ho)));
  const double x = (a * a - b * b + d * d) / (2 * d), y = std::sqrt((std::max)(a * a - x * x, 0.0));
  const Plane_point apex{S[0] + (x * dx - y * dy) / d, S[1] + (x * dy + y * dx) / d};
  const IT::Halfedge_index h0 = tr.halfedge(tr.face(ho));
  Unfolded_face v{tr.face(ho), {h0, tr.next(h0), tr.prev(h0)}, {}};
  for (int k = 0; k < 3; ++k) v.source[k] = v.h[k] == ho ? S : v.h[k] == tr.next(ho) ? T : apex;
  return v;
}

inline Plane_point at_barycentric(const Unfolded_face& u, const std::array<double, 3>& b) {
  return {b[0] * u.source[0][0] + b[1] * u.source[1][0] + b[2] * u.source[2][0],
          b[0] * u.source[0][1] + b[1] * u.source[1][1] + b[2] * u.source[2][1]};
}

// Where a tracked location is in `u`, if `u` holds it (at a corner for a vertex).
template <class Tri>
std::optional<Plane_point> place_in(const Tri& tr, const Unfolded_face& u, const IT::Surface_location& l) {
  if (!l.vertex.is_valid()) return u.face == l.face ? std::optional(at_barycentric(u, l.bary)) : std::nullopt;
  for (int m = 0; m < 3; ++m)
    if (tr.source(u.h[m]) == l.vertex) return u.source[m];
  return std::nullopt;
}

// The coarse edges the input edge from `from` to `to` crosses, with the
// parameter along it: the straight segment between them in the shortest chain
// of faces (at most `max_faces`) unfolded from a face holding `from` to one
// holding `to` that the segment crosses side after side. Empty if none.
template <class Tri>
std::vector<std::pair<IT::Edge_index, double>> coarse_crossings(const Tri& tr, const IT::Surface_location& from,
                                                                const IT::Surface_location& to) {
  constexpr int max_faces = 5;
  std::vector<Unfolded_face> starts;
  if (from.vertex.is_valid()) {
    for (const IT::Halfedge_index h : tr.halfedges_around_target(from.vertex))
      if (tr.face(h).is_valid()) starts.push_back(first_unfolded_face(tr, tr.face(h)));
  } else {
    starts.push_back(first_unfolded_face(tr, from.face));
  }
  std::vector<std::pair<Unfolded_face, int>> chain;  // the faces walked and the side left by
  std::vector<std::pair<IT::Edge_index, double>> found;
  const auto segment_crosses_chain = [&](const Plane_point& P, const Plane_point& Q) {
    found.clear();
    double previous = 0;
    for (const auto& [u, m] : chain) {
      const Plane_point A = u.source[m], B = u.source[(m + 1) % 3];
      const double rx = Q[0] - P[0], ry = Q[1] - P[1], ex = B[0] - A[0], ey = B[1] - A[1];
      const double den = rx * ey - ry * ex;
      if (den == 0) return false;
      const double t = ((A[0] - P[0]) * ey - (A[1] - P[1]) * ex) / den;
      const double sp = ((A[0] - P[0]) * ry - (A[1] - P[1]) * rx) / den;
      if (!(sp >= -1e-9 && sp <= 1 + 1e-9 && t > 1e-9 && t < 1 - 1e-9 && t >= previous)) return false;
      found.emplace_back(Tri::edge(u.h[m]), t);
      previous = t;
    }
    return true;
  };
  // Depth-first up to `depth` sides crossed, never back across the side just crossed.
  const auto search = [&](const auto& self, const Unfolded_face& u, const Plane_point& P, int depth,
                          IT::Halfedge_index entered_by) -> bool {
    if (const std::optional<Plane_point> Q = place_in(tr, u, to)) {
      if (segment_crosses_chain(P, *Q)) return true;
    }
    if (depth == 0) return false;
    for (int m = 0; m < 3; ++m) {
      const IT::Halfedge_index ho = tr.opposite(u.h[m]);
      if (ho == entered_by || !tr.face(ho).is_valid()) continue;
      chain.emplace_back(u, m);
      if (self(self, unfold_across(tr, u, m), P, depth - 1, u.h[m])) return true;
      chain.pop_back();
    }
    return false;
  };
  for (int depth = 0; depth < max_faces; ++depth)
    for (const Unfolded_face& u : starts) {
      const std::optional<Plane_point> P = place_in(tr, u, from);
      chain.clear();
      if (P && search(search, u, *P, depth, IT::Halfedge_index())) return found;
    }
  return {};
}

// Appends the coarse edges of `tr` (a simplification of `mesh` with tracked
// points; the scene's points 0 .. n-1 are the input vertices) to `s` as polylines.
template <class Tri>
Coarse_edge_drawing add_coarse_edges_on_input(const Tri& tr, const Mesh& mesh, const Input_scale& scale,
                                              View_scene& s) {
  const auto& corr = tr.correspondence();
  const std::size_t n = corr.number_of_input_vertices();
  std::vector<IT::Surface_location> loc(n);
  for (std::size_t p = 0; p < n; ++p) loc[p] = corr.location(p);

  Coarse_edge_drawing out;
  // Per coarse edge, the segments drawn of it (pairs of scene points).
  std::map<std::size_t, std::vector<std::pair<std::uint32_t, std::uint32_t>>> segments;
  // Per input edge, its crossings: (coarse edge, scene point).
  std::vector<std::vector<std::pair<std::size_t, std::uint32_t>>> crossing(mesh.number_of_edges());

  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    const std::size_t i = mesh.source(h).idx(), j = mesh.target(h).idx();
    const IT::Surface_location &li = loc[i], &lj = loc[j];
    if (li.vertex.is_valid() && lj.vertex.is_valid()) {
      // Both ends kept: the input edge is a piece of the coarse edge between them, if there is one.
      for (const IT::Halfedge_index ch : tr.halfedges_around_target(lj.vertex))
        if (tr.source(ch) == li.vertex) {
          segments[Tri::edge(ch).idx()].emplace_back(std::uint32_t(i), std::uint32_t(j));
          break;
        }
      continue;
    }
    if (!li.vertex.is_valid() && li.face == lj.face) continue;
    const auto& a = mesh.point(mesh.source(h));
    const auto& b = mesh.point(mesh.target(h));
    for (const auto& [ce, t] : coarse_crossings(tr, li, lj)) {
      const auto id = static_cast<std::uint32_t>(s.positions.size() / 3);
      for (int c = 0; c < 3; ++c)
        s.positions.push_back(
            static_cast<float>(scale.to_file((1 - t) * CGAL::to_double(a[c]) + t * CGAL::to_double(b[c]))));
      crossing[e.idx()].emplace_back(ce.idx(), id);
      ++out.crossings;
    }
  }

  // In each input face: the crossings of one coarse edge joined, or joined to a corner at one of its ends.
  for (const auto f : mesh.faces()) {
    std::vector<std::pair<std::size_t, std::uint32_t>> here;
    std::vector<std::uint32_t> corners;
    for (const auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      for (const auto& c : crossing[mesh.edge(h).idx()]) here.push_back(c);
      corners.push_back(static_cast<std::uint32_t>(mesh.target(h).idx()));
    }
    for (std::size_t a = 0; a < here.size(); ++a) {
      bool paired = false;
      for (std::size_t b = 0; b < here.size(); ++b)
        if (b != a && here[b].first == here[a].first) {
          paired = true;
          if (a < b) segments[here[a].first].emplace_back(here[a].second, here[b].second);
        }
      if (paired) continue;
      const IT::Halfedge_index ch = Tri::halfedge(IT::Edge_index(here[a].first));
      for (const std::uint32_t v : corners)
        if (loc[v].vertex.is_valid() && (loc[v].vertex == tr.source(ch) || loc[v].vertex == tr.target(ch))) {
          segments[here[a].first].emplace_back(v, here[a].second);
          break;
        }
    }
  }

  // Each coarse edge's segments chained into polylines, from its source where it can be.
  for (const IT::Edge_index ce : tr.edges()) {
    const auto it = segments.find(ce.idx());
    if (it == segments.end()) continue;
    const auto& seg = it->second;
    std::multimap<std::uint32_t, std::size_t> at;  // point -> segments touching it
    for (std::size_t k = 0; k < seg.size(); ++k) {
      at.emplace(seg[k].first, k);
      at.emplace(seg[k].second, k);
    }
    std::vector<char> used(seg.size(), 0);
    const auto walk = [&](std::uint32_t from) {
      std::vector<std::uint32_t> line{from};
      for (bool moved = true; moved;) {
        moved = false;
        for (auto [b, e] = at.equal_range(line.back()); b != e; ++b) {
          if (used[b->second]) continue;
          used[b->second] = 1;
          const auto& sg = seg[b->second];
          line.push_back(sg.first == line.back() ? sg.second : sg.first);
          moved = true;
          break;
        }
      }
      return line;
    };
    const IT::Halfedge_index ch = Tri::halfedge(ce);
    const auto source = static_cast<std::uint32_t>(tr.source(ch).idx());
    const auto target = static_cast<std::uint32_t>(tr.target(ch).idx());
    std::vector<std::vector<std::uint32_t>> lines;
    if (at.count(source) > 0) lines.push_back(walk(source));
    for (std::size_t k = 0; k < seg.size(); ++k)
      if (!used[k]) lines.push_back(walk(at.count(seg[k].first) == 1 ? seg[k].first : seg[k].second));
    if (lines.size() == 1 && lines[0].front() == source && lines[0].back() == target) ++out.edges_drawn_whole;
    for (const auto& line : lines) {
      if (line.size() < 2) continue;
      s.edge_points.insert(s.edge_points.end(), line.begin(), line.end());
      s.edge_offsets.push_back(static_cast<std::uint32_t>(s.edge_points.size()));
    }
  }
  return out;
}

} // namespace

#endif
