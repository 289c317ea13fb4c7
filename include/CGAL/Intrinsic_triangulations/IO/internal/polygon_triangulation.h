// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_POLYGON_TRIANGULATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_POLYGON_TRIANGULATION_H

// Deterministic triangulation of the polygonal faces of the soup by ear
// clipping. It runs on the soup, before the mesh exists, so that the result
// depends on the file alone (same file, same triangles) and so that a diagonal
// that would duplicate an edge of another face, making the soup non-manifold,
// is never chosen. Corners are classified with exact 2D orientation
// predicates in the plane of the polygon (chosen from its Newell normal);
// the shortest admissible diagonal is cut first, with a combinatorial
// fallback for degenerate, non-planar or self-overlapping polygons.

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

class Polygon_triangulator {
public:
  using Edge = std::pair<std::size_t, std::size_t>;

  Polygon_triangulator(const std::vector<Soup_point>& points,
                       std::unordered_set<Edge, Pair_hash>& edges)
      : pts_(points), edges_(edges) {}

  // Appends the triangles of `poly` (orientation preserved) to `out`.
  // Returns false if no triangulation without a duplicated edge exists for
  // the ear-clipping strategy; sets `degenerate` if a fallback ear was used.
  bool operator()(const Soup_polygon& poly, std::vector<Soup_polygon>& out, bool& degenerate) {
    const std::size_t n = poly.size();
    degenerate = false;
    poly_ = &poly;
    // projection plane from the Newell normal (relative to the first vertex)
    double nrm[3] = {0, 0, 0};
    const Soup_point& o = pts_[poly[0]];
    for (std::size_t i = 0; i < n; ++i) {
      const Soup_point& a = pts_[poly[i]];
      const Soup_point& c = pts_[poly[(i + 1) % n]];
      const double ax = a.x() - o.x(), ay = a.y() - o.y(), az = a.z() - o.z();
      const double cx = c.x() - o.x(), cy = c.y() - o.y(), cz = c.z() - o.z();
      nrm[0] += (ay - cy) * (az + cz);
      nrm[1] += (az - cz) * (ax + cx);
      nrm[2] += (ax - cx) * (ay + cy);
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(nrm[a]) > std::abs(nrm[axis])) axis = a;
    sign_ = (nrm[axis] > 0) ? CGAL::LEFT_TURN : (nrm[axis] < 0 ? CGAL::RIGHT_TURN : CGAL::COLLINEAR);
    p2_.clear();
    p2_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Soup_point& a = pts_[poly[i]];
      // cyclic choice of the two kept coordinates, so that the projected
      // orientation has the sign of the dropped normal component
      if (axis == 0) p2_.emplace_back(a.y(), a.z());
      else if (axis == 1) p2_.emplace_back(a.z(), a.x());
      else p2_.emplace_back(a.x(), a.y());
    }
    prev_.resize(n);
    next_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
    alive_.assign(n, 1);
    cls_.assign(n, 0);
    len_.assign(n, 0.0);
    std::size_t remaining = n;
    std::size_t start = 0;  // some alive corner
    for (std::size_t i = 0; i < n; ++i) classify(i);
    while (remaining > 3) {
      // best candidate: lowest class, then shortest diagonal, then lowest position
      std::size_t best = n;
      for (std::size_t i = start, cnt = 0; cnt < remaining; i = next_[i], ++cnt)
        if (cls_[i] < 4 && (best == n || cls_[i] < cls_[best] ||
                            (cls_[i] == cls_[best] && (len_[i] < len_[best] ||
                                                       (len_[i] == len_[best] && i < best)))))
          best = i;
      if (best == n) return false;
      if (cls_[best] != 0) {
        // cached classes may be stale: recompute everything before using a fallback
        bool changed = false;
        for (std::size_t i = start, cnt = 0; cnt < remaining; i = next_[i], ++cnt) {
          const int old = cls_[i];
          classify(i);
          changed = changed || (cls_[i] != old);
        }
        if (changed) continue;
        degenerate = true;
      } else {
        const int old = cls_[best];
        classify(best);  // re-validate
        if (cls_[best] != old) continue;
      }
      const std::size_t a = prev_[best], c = next_[best];
      out.push_back(Soup_polygon{poly[a], poly[best], poly[c]});
      edges_.insert(key(poly[a], poly[c]));
      alive_[best] = 0;
      next_[a] = c;
      prev_[c] = a;
      --remaining;
      start = a;
      classify(a);
      classify(c);
    }
    const std::size_t a = start, b = next_[a], c = next_[b];
    // emit the last triangle starting from its lowest original position for determinism
    std::array<std::size_t, 3> tri{a, b, c};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.push_back(Soup_polygon{poly[tri[0]], poly[tri[1]], poly[tri[2]]});
    return true;
  }

  static Edge key(std::size_t a, std::size_t b) { return a < b ? Edge(a, b) : Edge(b, a); }

private:
  // Class of corner i: 0 strictly convex ear with no other vertex in the
  // closed triangle, 1 strictly convex non-empty, 2 collinear, 3 reflex,
  // 4 not allowed (the diagonal already exists as an edge).
  void classify(std::size_t i) {
    const Soup_polygon& poly = *poly_;
    const std::size_t a = prev_[i], c = next_[i];
    if (edges_.count(key(poly[a], poly[c]))) { cls_[i] = 4; return; }
    const Soup_point& pa = pts_[poly[a]];
    const Soup_point& pc = pts_[poly[c]];
    len_[i] = CGAL::to_double(CGAL::squared_distance(pa, pc));
    const auto orient = CGAL::orientation(p2_[a], p2_[i], p2_[c]);
    if (sign_ == CGAL::COLLINEAR || orient == CGAL::COLLINEAR) { cls_[i] = 2; return; }
    if (orient != sign_) { cls_[i] = 3; return; }
    for (std::size_t w = next_[c]; w != a; w = next_[w]) {
      const auto o1 = CGAL::orientation(p2_[a], p2_[i], p2_[w]);
      const auto o2 = CGAL::orientation(p2_[i], p2_[c], p2_[w]);
      const auto o3 = CGAL::orientation(p2_[c], p2_[a], p2_[w]);
      const auto opp = (sign_ == CGAL::LEFT_TURN) ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN;
      if (o1 != opp && o2 != opp && o3 != opp) { cls_[i] = 1; return; }
    }
    cls_[i] = 0;
  }

  const std::vector<Soup_point>& pts_;
  std::unordered_set<Edge, Pair_hash>& edges_;
  const Soup_polygon* poly_ = nullptr;
  CGAL::Orientation sign_ = CGAL::COLLINEAR;
  std::vector<Soup_kernel::Point_2> p2_;
  std::vector<std::size_t> prev_, next_;
  std::vector<char> alive_;
  std::vector<int> cls_;
  std::vector<double> len_;
};

// What `triangulate_soup()` did; the driver copies it into the matching fields
// of `Read_report`.
struct Triangulation_counts {
  std::size_t triangulated_polygons = 0;
  std::size_t degenerate_polygon_triangulations = 0;
};

// Replaces every face with more than 3 vertices by its triangles, in place:
// the triangles of a polygon are consecutive and keep its file origin.
inline Triangulation_counts triangulate_soup(const std::string& path, Soup& soup) {
  Triangulation_counts rep;
  bool any = false;
  for (const Soup_polygon& poly : soup.polygons)
    if (poly.size() > 3) { any = true; break; }
  if (!any) return rep;
  std::unordered_set<Polygon_triangulator::Edge, Pair_hash> edges;
  edges.reserve(soup.polygons.size() * 3);
  for (const Soup_polygon& poly : soup.polygons)
    for (std::size_t t = 0; t < poly.size(); ++t)
      edges.insert(Polygon_triangulator::key(poly[t], poly[(t + 1) % poly.size()]));
  Polygon_triangulator triangulate(soup.points, edges);
  std::vector<Soup_polygon> tris;
  std::vector<std::size_t> origin;
  tris.reserve(soup.polygons.size() * 2);
  origin.reserve(soup.polygons.size() * 2);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    Soup_polygon& poly = soup.polygons[f];
    if (poly.size() == 3) {
      tris.push_back(std::move(poly));
      origin.push_back(soup.polygon_origin[f]);
      continue;
    }
    const std::size_t before = tris.size();
    bool degenerate = false;
    if (!triangulate(poly, tris, degenerate))
      fail<Invalid_connectivity>(path, "face " + std::to_string(soup.polygon_origin[f]) + " (" +
                                           std::to_string(poly.size()) +
                                           " vertices) cannot be triangulated without duplicating an "
                                           "existing edge");
    ++rep.triangulated_polygons;
    if (degenerate) ++rep.degenerate_polygon_triangulations;
    origin.insert(origin.end(), tris.size() - before, soup.polygon_origin[f]);
  }
  soup.polygons = std::move(tris);
  soup.polygon_origin = std::move(origin);
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons))
    fail<Invalid_connectivity>(path, "triangulating the polygonal faces did not give a valid triangle mesh");
  return rep;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_POLYGON_TRIANGULATION_H
