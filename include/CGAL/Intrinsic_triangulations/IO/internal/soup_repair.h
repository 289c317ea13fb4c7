// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_REPAIR_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_REPAIR_H

// Connectivity repair of the soup, keeping the file order: CGAL's repair and
// orientation steps are run one at a time and the file origin of every point
// and polygon is carried through each of them, so that output elements follow
// file order and map back to file elements. With repair disabled, the first
// problem a repair would fix is reported instead (`diagnose_connectivity()`).

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

// ---------------------------------------------------------------------------
// The faces using each vertex pair of the soup (the first two, with whether
// each runs from the smaller index to the larger) and how many use it.
struct Edge_use { std::size_t count = 0; std::size_t face[2] = {0, 0}; bool forward[2] = {false, false}; };

inline std::unordered_map<std::pair<std::size_t, std::size_t>, Edge_use, Pair_hash> edge_uses(const Soup& soup) {
  std::unordered_map<std::pair<std::size_t, std::size_t>, Edge_use, Pair_hash> edges;
  edges.reserve(soup.polygons.size() * 2);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Soup_polygon& poly = soup.polygons[f];
    for (std::size_t t = 0; t < poly.size(); ++t) {
      const std::size_t a = poly[t], c = poly[(t + 1) % poly.size()];
      Edge_use& u = edges[a < c ? std::make_pair(a, c) : std::make_pair(c, a)];
      if (u.count < 2) { u.face[u.count] = f; u.forward[u.count] = a < c; }
      ++u.count;
    }
  }
  return edges;
}

// Orientability: across every edge of exactly two faces, the faces are given
// the relative orientation that makes them agree; a cycle of faces that cannot
// agree (a Moebius strip) makes the surface non-orientable. Finds one such
// edge (its two faces and vertices), or returns false.
struct Non_orientable_edge { std::size_t face[2] = {0, 0}; std::size_t vertex[2] = {0, 0}; };

inline bool find_non_orientable_edge(const Soup& soup, Non_orientable_edge& out) {
  const auto edges = edge_uses(soup);
  // per face, its neighbours across two-face edges and whether one of the two must be reversed
  struct Link { std::size_t other; bool flip; std::pair<std::size_t, std::size_t> edge; };
  std::vector<std::vector<Link>> links(soup.polygons.size());
  for (const auto& kv : edges) {
    const Edge_use& u = kv.second;
    if (u.count != 2 || u.face[0] == u.face[1]) continue;
    const bool flip = u.forward[0] == u.forward[1];
    links[u.face[0]].push_back({u.face[1], flip, kv.first});
    links[u.face[1]].push_back({u.face[0], flip, kv.first});
  }
  std::vector<signed char> reversed(soup.polygons.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < soup.polygons.size(); ++seed) {
    if (reversed[seed] != -1) continue;
    reversed[seed] = 0;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      for (const Link& l : links[f]) {
        const signed char want = static_cast<signed char>(reversed[f] ^ (l.flip ? 1 : 0));
        if (reversed[l.other] == -1) {
          reversed[l.other] = want;
          stack.push_back(l.other);
        } else if (reversed[l.other] != want) {
          out.face[0] = std::min(f, l.other);
          out.face[1] = std::max(f, l.other);
          out.vertex[0] = l.edge.first;
          out.vertex[1] = l.edge.second;
          return true;
        }
      }
    }
  }
  return false;
}

inline std::string non_orientable_message(const Soup& soup, const Non_orientable_edge& ne) {
  return "the surface is not orientable (like a Moebius strip): faces " +
         std::to_string(soup.polygon_origin[ne.face[0]]) + " and " + std::to_string(soup.polygon_origin[ne.face[1]]) +
         " cannot be oriented consistently with the faces around them (edge between vertices " +
         std::to_string(soup.point_origin[ne.vertex[0]]) + " and " + std::to_string(soup.point_origin[ne.vertex[1]]) +
         ")";
}

// ---------------------------------------------------------------------------
// Connectivity diagnosis, used when repair is disabled

struct Recording_orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  struct State {
    std::set<std::pair<std::size_t, std::size_t>> non_manifold_edges;
    std::vector<std::pair<std::size_t, std::size_t>> non_manifold_vertices;  // (vertex, number of fans)
    std::vector<std::size_t> reversed;
    std::vector<std::pair<std::size_t, std::size_t>> duplicated;  // (old, new)
  };
  State* state;
  explicit Recording_orientation_visitor(State* s = nullptr) : state(s) {}
  void non_manifold_edge(std::size_t i, std::size_t j, std::size_t) {
    state->non_manifold_edges.insert(i < j ? std::make_pair(i, j) : std::make_pair(j, i));
  }
  void non_manifold_vertex(std::size_t v, std::size_t nb_fans) {
    state->non_manifold_vertices.emplace_back(v, nb_fans);
  }
  void duplicated_vertex(std::size_t v_old, std::size_t v_new) { state->duplicated.emplace_back(v_old, v_new); }
  void polygon_orientation_reversed(std::size_t p) { state->reversed.push_back(p); }
};

[[noreturn]] inline void diagnose_connectivity(const std::string& path, const Soup& soup) {
  const std::string hint = " (repair is disabled)";
  // 1. repeated vertex inside a face
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    std::vector<std::size_t> s = soup.polygons[f];
    std::sort(s.begin(), s.end());
    const auto it = std::adjacent_find(s.begin(), s.end());
    if (it != s.end())
      fail<Invalid_connectivity>(path, "degenerate face " + std::to_string(soup.polygon_origin[f]) +
                                           ": vertex " + std::to_string(soup.point_origin[*it]) +
                                           " appears twice in it" + hint, Remedy::repair);
  }
  // 2. duplicate faces
  {
    std::map<std::vector<std::size_t>, std::size_t> seen;
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
      std::vector<std::size_t> s = soup.polygons[f];
      std::sort(s.begin(), s.end());
      const auto ins = seen.emplace(std::move(s), f);
      if (!ins.second)
        fail<Invalid_connectivity>(path, "duplicate faces " + std::to_string(soup.polygon_origin[ins.first->second]) +
                                             " and " + std::to_string(soup.polygon_origin[f]) +
                                             " have the same vertices" + hint, Remedy::repair);
    }
  }
  // 3. non-manifold edges and inconsistent orientation
  {
    const auto edges = edge_uses(soup);
    const std::pair<const std::pair<std::size_t, std::size_t>, Edge_use>* bad_orientation = nullptr;
    std::pair<std::size_t, std::size_t> worst_edge{0, 0};
    std::size_t worst = 0;
    for (const auto& kv : edges) {
      if (kv.second.count > 2) {
        if (kv.second.count > worst || (kv.second.count == worst && kv.first < worst_edge)) {
          worst = kv.second.count;
          worst_edge = kv.first;
        }
      } else if (kv.second.count == 2 && kv.second.forward[0] == kv.second.forward[1]) {
        if (!bad_orientation || kv.first < bad_orientation->first) bad_orientation = &kv;
      }
    }
    if (worst > 2)
      fail<Invalid_connectivity>(path, "non-manifold edge between vertices " +
                                           std::to_string(soup.point_origin[worst_edge.first]) + " and " +
                                           std::to_string(soup.point_origin[worst_edge.second]) +
                                           ": it is shared by " + std::to_string(worst) + " faces" + hint,
                                 Remedy::split_non_manifold);
    Non_orientable_edge ne;
    if (bad_orientation && find_non_orientable_edge(soup, ne))
      fail<Invalid_connectivity>(path, non_orientable_message(soup, ne) + hint, Remedy::split_non_manifold);
    if (bad_orientation) {
      const auto& u = bad_orientation->second;
      std::size_t a = bad_orientation->first.first, c = bad_orientation->first.second;
      if (!u.forward[0]) std::swap(a, c);
      fail<Invalid_connectivity>(path, "inconsistent orientation: faces " +
                                           std::to_string(soup.polygon_origin[u.face[0]]) + " and " +
                                           std::to_string(soup.polygon_origin[u.face[1]]) +
                                           " both traverse the edge from vertex " +
                                           std::to_string(soup.point_origin[a]) + " to vertex " +
                                           std::to_string(soup.point_origin[c]) + hint, Remedy::repair);
    }
  }
  // 4. non-manifold vertices (found by CGAL's orienter on a copy)
  {
    std::vector<Soup_point> pts = soup.points;
    std::vector<Soup_polygon> polys = soup.polygons;
    Recording_orientation_visitor::State st;
    CGAL::Polygon_mesh_processing::orient_polygon_soup(
        pts, polys, CGAL::parameters::visitor(Recording_orientation_visitor(&st)));
    if (!st.non_manifold_vertices.empty()) {
      const auto& nm = st.non_manifold_vertices.front();
      fail<Invalid_connectivity>(path, "non-manifold vertex " + std::to_string(soup.point_origin[nm.first]) +
                                           ": its incident faces form " + std::to_string(nm.second) +
                                           " separate fans" + hint, Remedy::split_non_manifold);
    }
  }
  fail<Invalid_connectivity>(path, "the faces do not form a valid oriented manifold polygon mesh" + hint,
                             Remedy::repair);
}

// ---------------------------------------------------------------------------
// Repair, with tracking of the file origin of every point and polygon

// What `repair_soup()` changed; the driver copies it into the matching fields
// of `Read_report` (kept apart so that this header does not depend on the
// public types).
struct Repair_counts {
  std::size_t merged_duplicate_points = 0;
  std::size_t simplified_polygons = 0;
  std::size_t split_pinched_polygons = 0;
  std::size_t removed_degenerate_polygons = 0;
  std::size_t removed_duplicate_polygons = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t reoriented_polygons = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t duplicated_vertices = 0;
};

// Runs the steps of `CGAL::Polygon_mesh_processing::repair_polygon_soup()` one
// at a time rather than the function itself, which reports nothing about
// where points and polygons went: the file origins are updated after each
// step, and split or removed polygons leave the others in file order. Then
// `orient_polygon_soup()`, whose visitor reports the vertex copies it makes
// (unless `orient` is false: the tufted reading keeps non-manifold simplices).
inline Repair_counts repair_soup(const std::string& path, Soup& soup, bool allow_non_manifold_vertex_split,
                                 bool orient = true) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Soup_kernel traits;
  Repair_counts rep;

  // 1. merge duplicate points (CGAL keeps the first occurrence, in order)
  {
    const std::vector<Soup_point> before = soup.points;
    const std::vector<std::size_t> origin_before = soup.point_origin;
    rep.merged_duplicate_points = PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.polygons);
    if (rep.merged_duplicate_points > 0) {
      std::map<Soup_point, std::size_t, Soup_kernel::Less_xyz_3> index_of(traits.less_xyz_3_object());
      for (std::size_t k = 0; k < soup.points.size(); ++k) index_of.emplace(soup.points[k], k);
      std::vector<std::size_t> origin(soup.points.size(), std::size_t(-1));
      for (std::size_t i = 0; i < before.size(); ++i) {
        std::size_t& o = origin[index_of.at(before[i])];
        if (o == std::size_t(-1)) o = origin_before[i];
      }
      soup.point_origin = std::move(origin);
    }
  }
  // 2. remove consecutive repeated vertices inside polygons
  rep.simplified_polygons = PMP::internal::simplify_polygons_in_polygon_soup(soup.points, soup.polygons, traits);
  // 3. split pinched polygons (a vertex met twice); the pieces stay in place
  {
    std::vector<Soup_polygon> polys;
    std::vector<std::size_t> origin;
    polys.reserve(soup.polygons.size());
    origin.reserve(soup.polygons.size());
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
      Soup_polygon& poly = soup.polygons[f];
      bool pinched = false;
      if (poly.size() > 3) {
        std::vector<std::size_t> s = poly;
        std::sort(s.begin(), s.end());
        pinched = std::adjacent_find(s.begin(), s.end()) != s.end();
      }
      if (!pinched) {
        polys.push_back(std::move(poly));
        origin.push_back(soup.polygon_origin[f]);
        continue;
      }
      std::vector<Soup_polygon> pieces(1, poly);
      rep.split_pinched_polygons +=
          PMP::internal::split_pinched_polygons_in_polygon_soup(soup.points, pieces, traits);
      for (Soup_polygon& piece : pieces) {
        polys.push_back(std::move(piece));
        origin.push_back(soup.polygon_origin[f]);
      }
    }
    soup.polygons = std::move(polys);
    soup.polygon_origin = std::move(origin);
  }
  // 4. remove polygons with fewer than 3 vertices (order preserving)
  {
    std::vector<std::size_t> origin;
    origin.reserve(soup.polygons.size());
    for (std::size_t f = 0; f < soup.polygons.size(); ++f)
      if (soup.polygons[f].size() > 2) origin.push_back(soup.polygon_origin[f]);
    rep.removed_degenerate_polygons = PMP::internal::remove_invalid_polygons_in_polygon_soup(soup.points, soup.polygons);
    soup.polygon_origin = std::move(origin);
  }
  // 5. remove duplicate polygons (same vertex set, either orientation), keeping the first
  {
    std::vector<std::vector<std::size_t>> groups;
    PMP::internal::collect_duplicate_polygons(soup.points, soup.polygons, std::back_inserter(groups), traits,
                                              false);
    if (!groups.empty()) {
      std::vector<char> remove(soup.polygons.size(), 0);
      for (const auto& g : groups) {
        const std::size_t keep = *std::min_element(g.begin(), g.end());
        for (std::size_t f : g)
          if (f != keep) remove[f] = 1;
      }
      std::vector<Soup_polygon> polys;
      std::vector<std::size_t> origin;
      for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
        if (remove[f]) { ++rep.removed_duplicate_polygons; continue; }
        polys.push_back(std::move(soup.polygons[f]));
        origin.push_back(soup.polygon_origin[f]);
      }
      soup.polygons = std::move(polys);
      soup.polygon_origin = std::move(origin);
    }
  }
  if (soup.polygons.empty())
    fail<Invalid_connectivity>(path, "no valid face is left after removing degenerate and duplicate faces");

  // 6. orientation and non-manifold simplices
  if (orient && !is_oriented_manifold_soup(soup.polygons)) {
    // before the orientation, which cuts a non-orientable surface open
    Non_orientable_edge ne;
    const bool non_orientable = !allow_non_manifold_vertex_split && find_non_orientable_edge(soup, ne);
    Recording_orientation_visitor::State st;
    PMP::orient_polygon_soup(soup.points, soup.polygons,
                             CGAL::parameters::visitor(Recording_orientation_visitor(&st)));
    rep.non_manifold_edges = st.non_manifold_edges.size();
    rep.reoriented_polygons = st.reversed.size();
    rep.non_manifold_vertices = st.non_manifold_vertices.size();
    rep.duplicated_vertices = st.duplicated.size();
    for (const auto& d : st.duplicated) {
      if (d.second != soup.point_origin.size())
        fail<Invalid_connectivity>(path, "internal error: unexpected vertex duplication order");
      soup.point_origin.push_back(soup.point_origin[d.first]);
    }
    if (!allow_non_manifold_vertex_split && !st.duplicated.empty()) {
      const std::string option =
          " (Read_options::allow_non_manifold_vertex_split)";
      if (st.non_manifold_edges.empty() && non_orientable)
        fail<Invalid_connectivity>(path, non_orientable_message(soup, ne) +
                                             ": it can only be read cut open along a seam, by duplicating vertices, "
                                             "which is not allowed" + option, Remedy::split_non_manifold);
      const auto& nm = st.non_manifold_vertices.front();
      std::string why;
      if (!st.non_manifold_edges.empty()) {
        const auto& ne = *st.non_manifold_edges.begin();
        why = " (separating the faces around the non-manifold edge between vertices " +
              std::to_string(soup.point_origin[ne.first]) + " and " + std::to_string(soup.point_origin[ne.second]) +
              ")";
      }
      fail<Invalid_connectivity>(path, "non-manifold vertex " + std::to_string(soup.point_origin[nm.first]) +
                                           " would have to be split" + why +
                                           ", which is not allowed" + option, Remedy::split_non_manifold);
    }
    if (!is_oriented_manifold_soup(soup.polygons))
      fail<Invalid_connectivity>(path, "the faces could not be repaired into an oriented manifold polygon mesh");
  }
  return rep;
}

// Drops points used by no polygon, keeping the order of the others.
inline std::size_t remove_isolated_points(Soup& soup) {
  std::vector<std::size_t> new_index(soup.points.size(), std::size_t(-1));
  for (const Soup_polygon& poly : soup.polygons)
    for (std::size_t id : poly) new_index[id] = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < new_index.size(); ++i)
    if (new_index[i] == 0) new_index[i] = n++;
  const std::size_t removed = soup.points.size() - n;
  if (removed == 0) return 0;
  std::vector<Soup_point> pts;
  std::vector<std::size_t> origin;
  pts.reserve(n);
  origin.reserve(n);
  for (std::size_t i = 0; i < new_index.size(); ++i)
    if (new_index[i] != std::size_t(-1)) {
      pts.push_back(soup.points[i]);
      origin.push_back(soup.point_origin[i]);
    }
  for (Soup_polygon& poly : soup.polygons)
    for (std::size_t& id : poly) id = new_index[id];
  soup.points = std::move(pts);
  soup.point_origin = std::move(origin);
  return removed;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_SOUP_REPAIR_H
