// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_FLIPOUT_SHORTENING_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_FLIPOUT_SHORTENING_H

// FlipOut (Sharp & Crane 2020): edge paths of an intrinsic triangulation
// shortened, wedge by wedge, by flipping the edges inside each wedge below pi
// until the path there runs along the wedge's outer side.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/wedge_angle.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// What one run of the shortening did.
struct Flipout_outcome {
  std::size_t flips = 0;        // edge flips
  std::size_t shortenings = 0;  // wedges replaced by their outer side
  bool limit_reached = false;   // stopped by the flip budget
  bool blocked = false;         // a wedge below pi could not be opened (an edge inside it is constrained)
};

// One path of a shortening: halfedges, each starting where the previous one
// ends; a closed path's last ends where the first starts, and all its
// vertices are path vertices (an open path's ends stay where they are).
struct Flipout_path {
  std::vector<Halfedge_index> halfedges;
  bool closed = false;
};

// Shortens the edge paths `paths` of `t` in place, together: a network, in
// which no flip crosses another path (every path's edges are constrained
// while it runs, and afterwards unless `release()`d; the flags of edges the
// caller constrained are kept), so a wedge holding another path's edge is
// blocked there.
template <class Tri>
class Flipout_shortening {
public:
  Flipout_shortening(Tri& t, std::vector<Flipout_path>& paths, std::size_t max_flips)
      : t_(t), paths_(paths), max_flips_(max_flips), flips_of_(paths.size(), 0), shortenings_of_(paths.size(), 0) {
    const std::size_t E = t.complex().edge_capacity();
    uses_.assign(E, 0);
    was_constrained_.assign(E, 0);
    for (std::size_t e = 0; e < E; ++e)
      was_constrained_[e] = !t.complex().is_removed(Edge_index(size_type(e))) &&
                            t.is_constrained(Edge_index(size_type(e)));
    for (const Flipout_path& p : paths_)
      for (const Halfedge_index h : p.halfedges) use(h, +1);
  }

  // Shortens the wedge of smallest angle below pi first (the order of the
  // paper, and of geometry-central), over every path and both sides of each
  // path vertex, until no wedge below pi is left or none can be opened.
  Flipout_outcome run() {
    std::vector<std::pair<Halfedge_index, Halfedge_index>> blocked;  // wedges found blocked since the last change
    while (!out_.limit_reached) {
      if (drop_detour()) {
        blocked.clear();
        continue;
      }
      double best = std::numbers::pi * 2;
      std::size_t best_p = 0, best_j = 0;
      int best_side = -1;
      for (std::size_t p = 0; p < paths_.size(); ++p)
        for (std::size_t j = first_vertex(p); j < end_vertex(p) && paths_[p].halfedges.size() >= 2; ++j)
          for (int side = 0; side < 2; ++side) {
            if (!wedge_at(p, j, side, corners_)) continue;
            const double angle = wedge_angle_in_double(t_, corners_);
            if (!(angle < best) || wedge_sign(t_, corners_) != POSITIVE) continue;
            const auto key = std::make_pair(corners_.front(), t_.next(corners_.back()));
            if (std::find(blocked.begin(), blocked.end(), key) != blocked.end()) continue;
            best = angle;
            best_p = p;
            best_j = j;
            best_side = side;
          }
      if (best_side < 0) break;
      if (shorten_at(best_p, best_j, best_side)) {
        blocked.clear();
      } else {
        wedge_at(best_p, best_j, best_side, corners_);
        blocked.emplace_back(corners_.front(), t_.next(corners_.back()));
      }
    }
    out_.blocked = !blocked.empty();
    return out_;
  }

  // The flips made to open the wedges of path p, and its wedges replaced.
  std::size_t flips_of(std::size_t p) const { return flips_of_[p]; }
  std::size_t shortenings_of(std::size_t p) const { return shortenings_of_[p]; }

  // Releases the constraints the paths put on their edges.
  void release() {
    for (const Flipout_path& p : paths_)
      for (const Halfedge_index h : p.halfedges)
        t_.set_constrained(Tri::edge(h), was_constrained_[Tri::edge(h).idx()] != 0);
  }

  // Whether every wedge at a vertex of path p is at least pi (border wedges excepted).
  bool is_straight(std::size_t p) const {
    std::vector<Halfedge_index> c;
    for (std::size_t j = first_vertex(p); j < end_vertex(p); ++j)
      for (int side = 0; side < 2; ++side)
        if (wedge_at(p, j, side, c) && wedge_sign(t_, c) == POSITIVE) return false;
    return true;
  }

  // The smallest wedge angle (radians, in double) at a vertex of path p, pi when none.
  double smallest_wedge_angle(std::size_t p) const {
    double m = 2 * std::numbers::pi;
    bool any = false;
    std::vector<Halfedge_index> c;
    for (std::size_t j = first_vertex(p); j < end_vertex(p); ++j)
      for (int side = 0; side < 2; ++side)
        if (wedge_at(p, j, side, c)) {
          m = std::min(m, wedge_angle_in_double(t_, c));
          any = true;
        }
    return any ? m : std::numbers::pi;
  }

private:
  // Vertex j of path p sits between halfedges j - 1 and j (closed: indices mod size).
  std::size_t first_vertex(std::size_t p) const { return paths_[p].closed ? 0 : 1; }
  std::size_t end_vertex(std::size_t p) const { return paths_[p].halfedges.size(); }
  std::size_t before(std::size_t p, std::size_t j) const {
    return j == 0 ? paths_[p].halfedges.size() - 1 : j - 1;
  }

  // Where a path turns back along an edge, the detour is dropped; true if one was.
  bool drop_detour() {
    for (std::size_t p = 0; p < paths_.size(); ++p) {
      const auto& path = paths_[p].halfedges;
      if (path.size() < 2) continue;
      for (std::size_t j = first_vertex(p); j < end_vertex(p); ++j)
        if (path[j] == Tri::opposite(path[before(p, j)])) {
          splice(p, j, {});
          ++out_.shortenings;
          ++shortenings_of_[p];
          return true;
        }
    }
    return false;
  }

  // The wedge of side 0 (left of the path) or 1 (right) at vertex j of path p.
  bool wedge_at(std::size_t p, std::size_t j, int side, std::vector<Halfedge_index>& corners) const {
    const auto& path = paths_[p].halfedges;
    if (path.size() < 2 && !(paths_[p].closed && path.size() == 1)) return false;
    const Halfedge_index in = path[before(p, j)], out = path[j];
    if (out == Tri::opposite(in)) return false;
    return side == 0 ? collect_wedge(t_, in, out, corners)
                     : collect_wedge(t_, Tri::opposite(out), Tri::opposite(in), corners);
  }

  void use(Halfedge_index h, int d) {
    const Edge_index e = Tri::edge(h);
    uses_[e.idx()] = std::uint32_t(int(uses_[e.idx()]) + d);
    t_.set_constrained(e, uses_[e.idx()] > 0 || was_constrained_[e.idx()] != 0);
  }

  // Replaces halfedges j - 1 and j of path p by `with` (which may be empty).
  void splice(std::size_t p, std::size_t j, const std::vector<Halfedge_index>& with) {
    auto& path = paths_[p].halfedges;
    const std::size_t i = before(p, j);
    use(path[i], -1);
    use(path[j], -1);
    for (const Halfedge_index h : with) use(h, +1);
    if (i < j) {
      path.erase(path.begin() + std::ptrdiff_t(i), path.begin() + std::ptrdiff_t(j) + 1);
      path.insert(path.begin() + std::ptrdiff_t(i), with.begin(), with.end());
    } else {  // closed path, j == 0: the last and the first halfedge
      path.pop_back();
      path.erase(path.begin());
      path.insert(path.end(), with.begin(), with.end());
    }
  }

  // One FlipOut step at vertex j of path p on `side` (its wedge below pi): true if the path changed.
  bool shorten_at(std::size_t p, std::size_t j, int side) {
    const auto& path = paths_[p].halfedges;
    if (path.size() < 2) return false;  // a closed path of one loop edge has no outer side to take
    const Halfedge_index in = path[before(p, j)], out = path[j];
    const Halfedge_index a = side == 0 ? in : Tri::opposite(out), c = side == 0 ? out : Tri::opposite(in);
    const std::size_t flips_before = out_.flips;
    const bool opened = open_wedge(a, c);
    flips_of_[p] += out_.flips - flips_before;
    if (!opened) return false;
    std::vector<Halfedge_index> outer;
    for (const Halfedge_index g : corners_) outer.push_back(Tri::opposite(t_.prev(g)));
    if (side == 1) {  // the outer side of the right wedge runs from c's end back to a's: reverse it
      std::reverse(outer.begin(), outer.end());
      for (Halfedge_index& h : outer) h = Tri::opposite(h);
    }
    splice(p, j, outer);
    ++shortenings_of_[p];
    if (++out_.shortenings >= max_flips_) out_.limit_reached = true;  // a bound for the double-length steps too
    return true;
  }

  // Flips the edges inside the wedge from `in` to `out` (its angle below pi)
  // while one can be flipped; true when none is left but the ones no flip can
  // remove (their outer angle at least pi), so that the outer side is shorter.
  // A flip whose new face double lengths cannot represent (a corner within
  // rounding of pi, on flat CAD regions) is not made; the outer side is then
  // taken only if it is shorter in double, as with inexact predicates.
  bool open_wedge(Halfedge_index in, Halfedge_index out) {
    using Traits = typename Tri::Traits_type;
    std::vector<Edge_index> unrepresentable;
    while (true) {
      if (!collect_wedge(t_, in, out, corners_)) return false;
      bool flipped = false, stuck = false;
      for (std::size_t i = 1; i < corners_.size() && !flipped; ++i) {
        const Edge_index spoke = Tri::edge(corners_[i]);
        if (std::find(unrepresentable.begin(), unrepresentable.end(), spoke) != unrepresentable.end()) continue;
        const auto s = t_.flip_status(spoke);
        if (s == decltype(s)::flipped) {
          if (out_.flips >= max_flips_) {
            out_.limit_reached = true;
            return false;
          }
          try {
            t_.flip_unchecked(spoke);  // throws before any change when the new length is unrepresentable
          } catch (const Invalid_geometry&) {
            unrepresentable.push_back(spoke);
            continue;
          }
          ++out_.flips;
          flipped = true;
        } else if (s != decltype(s)::not_strictly_convex) {
          stuck = true;
        }
      }
      if (flipped) continue;
      if (stuck) return false;
      if (Traits::has_exact_predicates && unrepresentable.empty()) return true;
      double outer = 0;
      for (const Halfedge_index g : corners_) outer += Traits::to_double(t_.length(t_.prev(g)));
      return outer < Traits::to_double(t_.length(in)) + Traits::to_double(t_.length(out));
    }
  }

  Tri& t_;
  std::vector<Flipout_path>& paths_;
  std::size_t max_flips_;
  std::vector<std::size_t> flips_of_, shortenings_of_;
  std::vector<std::uint32_t> uses_;
  std::vector<unsigned char> was_constrained_;
  std::vector<Halfedge_index> corners_;
  Flipout_outcome out_;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_GEODESICS_FLIPOUT_SHORTENING_H
