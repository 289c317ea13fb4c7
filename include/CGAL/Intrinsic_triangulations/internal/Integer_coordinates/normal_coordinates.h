// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_NORMAL_COORDINATES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_NORMAL_COORDINATES_H

#include <algorithm>
#include <array>
#include <cstdint>

// The combinatorics of normal coordinates inside one intrinsic triangle, used
// by Integer_coordinates: how the arcs of input edges that cross a triangle
// are arranged, from the three normal coordinates of its sides alone.
//
// A triangle has corners 0, 1, 2 (counterclockwise) and sides 0, 1, 2, side k
// running from corner k to corner k+1 (mod 3). Its arcs (maximal pieces of input
// edges inside it) are of two kinds:
//   - corner arcs at corner k: from side k to side k+2 around corner k; c[k] of them;
//   - fan arcs from corner k: from the vertex at corner k to the opposite side k+1;
//     e[k] of them, and at most one corner has fan arcs (two fans would cross).
// Along side k from corner k come first the c[k] corner arcs at k (innermost
// first), then the e[k+2] fan arcs from the opposite corner, then the c[k+1]
// corner arcs at corner k+1 (outermost first).
//
// A point of the triangle off the arcs lies in one region of their arrangement,
// described by `Face_region`.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

struct Face_counts {
  std::array<std::int64_t, 3> n{};  // crossings of each side (shared sides count 0)
  std::array<std::int64_t, 3> c{};  // corner arcs at each corner
  std::array<std::int64_t, 3> e{};  // fan arcs from each corner to the opposite side
  int fan = -1;                     // the corner with fan arcs, or -1

  // From the normal coordinates of sides 0, 1, 2 (negative: shared, no crossing).
  static Face_counts from(std::int64_t n0, std::int64_t n1, std::int64_t n2) {
    Face_counts f;
    f.n = {(std::max)(n0, std::int64_t(0)), (std::max)(n1, std::int64_t(0)), (std::max)(n2, std::int64_t(0))};
    for (int k = 0; k < 3; ++k) {
      const std::int64_t excess = f.n[(k + 1) % 3] - f.n[k] - f.n[(k + 2) % 3];
      if (excess > 0) {
        f.fan = k;
        f.e[k] = excess;
        f.c[k] = 0;
        f.c[(k + 1) % 3] = f.n[k];
        f.c[(k + 2) % 3] = f.n[(k + 2) % 3];
        return f;
      }
    }
    for (int k = 0; k < 3; ++k) f.c[k] = (f.n[k] + f.n[(k + 2) % 3] - f.n[(k + 1) % 3]) / 2;
    return f;
  }
  // Whether the sides admit an arrangement (the parity condition when no corner has fan arcs).
  static bool admissible(std::int64_t n0, std::int64_t n1, std::int64_t n2) {
    const Face_counts f = from(n0, n1, n2);
    if (f.fan >= 0) return true;
    return (f.n[0] + f.n[1] + f.n[2]) % 2 == 0;
  }
};

// A region of a triangle's arc arrangement, in canonical form:
//   - corner >= 0: between corner arcs level-1 and level around corner `corner`
//     (level 0: the region of the corner itself), with level < c[corner];
//   - corner < 0: beyond all corner arcs; if the triangle has fan arcs, between
//     fan arcs sub-1 and sub (sub in [0, e[fan]]), fan arcs numbered from the side
//     of corner fan+1.
struct Face_region {
  int corner = -1;
  std::int64_t level = 0;
  std::int64_t sub = 0;
};

// The region of a point on side 0 between its crossings m-1 and m (m counted from corner 0).
inline Face_region region_on_side0(const Face_counts& f, std::int64_t m) {
  Face_region r;
  if (m < f.c[0]) { r.corner = 0; r.level = m; return r; }
  if (f.n[0] - m < f.c[1]) { r.corner = 1; r.level = f.n[0] - m; return r; }
  if (f.fan == 2) r.sub = m - f.c[0];
  else if (f.fan == 0) r.sub = 0;
  else if (f.fan == 1) r.sub = f.e[1];
  return r;
}

// How many corner-`k` arcs separate the region from corner k, and from the other corners.
inline std::int64_t corner_level(const Face_counts& f, const Face_region& r, int k) {
  return r.corner == k ? r.level : f.c[k];
}
// The fan sub-region index of the region (meaningful when f.fan >= 0).
inline std::int64_t fan_index(const Face_counts& f, const Face_region& r) {
  if (f.fan < 0) return 0;
  if (r.corner < 0) return r.sub;
  if (r.corner == (f.fan + 1) % 3) return 0;
  return f.e[f.fan];  // corner fan+2 (corner fan has no corner arcs)
}

// The number of arcs crossed by the segment from a point of region r to corner q.
inline std::int64_t crossings_to_corner(const Face_counts& f, const Face_region& r, int q) {
  std::int64_t s = 0;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t lvl = corner_level(f, r, k);
    s += (k == q) ? lvl : f.c[k] - lvl;
  }
  if (f.fan >= 0) {
    const std::int64_t sx = fan_index(f, r);
    if (q == (f.fan + 1) % 3) s += sx;
    else if (q == (f.fan + 2) % 3) s += f.e[f.fan] - sx;
  }
  return s;
}

// The number of fan arcs of corner q met when turning counterclockwise at corner q
// from side q to the direction of a point of region r.
inline std::int64_t fans_before(const Face_counts& f, const Face_region& r, int q) {
  return f.fan == q ? fan_index(f, r) : 0;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_NORMAL_COORDINATES_H
