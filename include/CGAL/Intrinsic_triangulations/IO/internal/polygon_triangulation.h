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
// fallback for degenerate, non-planar or self-overlapping polygons. That is
// quadratic in the number of vertices: a polygon with more than
// `large_polygon_vertices` vertices whose projection is simple is instead the
// inside of a constrained Delaunay triangulation of its projection
// (n log n), and one that is not simple is ear-clipped only up to
// `max_ear_clipped_vertices` vertices, refused beyond.

#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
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

constexpr std::size_t large_polygon_vertices = 1000;
constexpr std::size_t max_ear_clipped_vertices = 5000;

// The triangles of a polygon whose projection `p2` (of orientation `sign`) is
// simple, as the inside of the constrained Delaunay triangulation of its
// sides, with the polygon's orientation; false (and nothing appended) if the
// projection is not simple (sides crossing or touching, repeated points) or a
// diagonal would duplicate an edge of `edges`.
template <class Edge_set>
bool triangulate_simple_projection(const Soup_polygon& poly, const std::vector<Soup_kernel::Point_2>& p2,
                                   CGAL::Orientation sign, const Edge_set& edges,
                                   std::vector<Soup_polygon>& out) {
  using K = Soup_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
  using Fbb = CGAL::Triangulation_face_base_with_info_2<int, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  const std::size_t n = poly.size();
  if (sign == CGAL::COLLINEAR) return false;
  CDT cdt;
  std::vector<std::pair<K::Point_2, std::size_t>> with_index;
  with_index.reserve(n);
  for (std::size_t i = 0; i < n; ++i) with_index.emplace_back(p2[i], i);
  cdt.insert(with_index.begin(), with_index.end());
  if (cdt.number_of_vertices() != n) return false;  // two corners project to one point
  std::vector<typename CDT::Vertex_handle> vh(n);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) vh[v->info()] = v;
  try {
    for (std::size_t i = 0; i < n; ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % n]);
  } catch (const typename CDT::Intersection_of_constraints_exception&) {
    return false;
  }
  if (cdt.number_of_vertices() != n) return false;
  // the inside: odd nesting across the sides, from the infinite face
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::vector<typename CDT::Face_handle> level{cdt.infinite_face()}, next_level;
  cdt.infinite_face()->info() = 0;
  for (int depth = 0; !level.empty(); ++depth) {
    std::vector<typename CDT::Face_handle> stack = level;
    next_level.clear();
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto g = f->neighbor(k);
        if (g->info() != -1) continue;
        if (cdt.is_constrained(typename CDT::Edge(f, k))) {
          g->info() = depth + 1;
          next_level.push_back(g);
        } else {
          g->info() = depth;
          stack.push_back(g);
        }
      }
    }
    level.swap(next_level);
  }
  std::vector<Soup_polygon> tris;
  tris.reserve(n - 2);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 == 0) continue;
    if (f->info() != 1) return false;  // nested sides: the projection folds over itself
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = f->vertex(cdt.cw(k))->info(), c = f->vertex(cdt.ccw(k))->info();
      const bool side = (a + 1) % n == c || (c + 1) % n == a;
      if (!side && edges.count(std::minmax(poly[a], poly[c]))) return false;
    }
    std::size_t i[3] = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    if (sign == CGAL::RIGHT_TURN) std::swap(i[1], i[2]);  // CDT faces turn left
    std::rotate(i, std::min_element(i, i + 3), i + 3);
    tris.push_back(Soup_polygon{i[0], i[1], i[2]});
  }
  if (tris.size() != n - 2) return false;
  std::sort(tris.begin(), tris.end());  // positions, then file vertices: deterministic
  for (Soup_polygon& t : tris) {
    for (std::size_t& c : t) c = poly[c];
    out.push_back(std::move(t));
  }
  return true;
}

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
    too_large_ = false;
    if (n > large_polygon_vertices) {
      const std::size_t before = out.size();
      if (triangulate_simple_projection(poly, p2_, sign_, edges_, out)) {
        for (std::size_t t = before; t < out.size(); ++t)
          for (std::size_t k = 0; k < 3; ++k) edges_.insert(key(out[t][k], out[t][(k + 1) % 3]));
        return true;
      }
      if (n > max_ear_clipped_vertices) {
        too_large_ = true;
        return false;
      }
    }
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
  // After a failure: the polygon is not simple in projection and too large for ear clipping.
  bool too_large() const { return too_large_; }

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
  bool too_large_ = false;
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
    const bool triangulated = triangulate(poly, tris, degenerate);
    if (!triangulated && triangulate.too_large())
      fail<Invalid_connectivity>(path, "face " + std::to_string(soup.polygon_origin[f]) + " (" +
                                           std::to_string(poly.size()) +
                                           " vertices) is not a simple polygon in its projection plane, or its "
                                           "triangulation would duplicate an existing edge, and the ear clipping "
                                           "of such polygons is limited to " +
                                           std::to_string(max_ear_clipped_vertices) + " vertices");
    if (!triangulated)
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
  if (!is_oriented_manifold_soup(soup.polygons))
    fail<Invalid_connectivity>(path, "triangulating the polygonal faces did not give a valid triangle mesh");
  return rep;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_POLYGON_TRIANGULATION_H
