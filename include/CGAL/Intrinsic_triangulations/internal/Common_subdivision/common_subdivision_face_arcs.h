// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_COMMON_SUBDIVISION_FACE_ARCS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_COMMON_SUBDIVISION_FACE_ARCS_H

// The combinatorics of the input edges inside ONE intrinsic face, from the
// three normal coordinates of its sides alone (no geometry).
//
// The input edges cut an intrinsic face into arcs that never cross: a
// *corner arc* at corner k joins a crossing of side k to a crossing of side
// k-1 around corner k; an *emanating arc* joins corner k to a crossing of the
// opposite side k+1 (an input edge leaving the vertex at corner k). Corner k
// is source(h_k), side k is h_k (corner k -> corner k+1). With n_k the number
// of crossings of side k (a side running along an input edge counts 0):
//   em_k = max(0, n_{k+1} - n_k - n_{k+2})                 (at most one is > 0)
//   c_k  = (max(0, n_k + n_{k+2} - n_{k+1}) - em_{k+1} - em_{k+2}) / 2
// and along side k, from corner k: c_k crossings on corner arcs of corner k,
// em_{k+2} on arcs emanating from the opposite corner, c_{k+1} on corner arcs
// of corner k+1.
//
// The boundary of the face is numbered counterclockwise: corner 0, the n_0
// crossings of side 0 in order along h_0, corner 1, the crossings of side 1,
// corner 2, the crossings of side 2. Arcs are chords between these boundary
// points; the regions of the face cut by the chords are the faces of the
// common subdivision inside it.

#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

class Face_arcs {
public:
  using Count = std::int64_t;

  // n: crossings of sides 0, 1, 2 (non-negative).
  explicit Face_arcs(const std::array<Count, 3>& n) : n_(n) {
    for (int k = 0; k < 3; ++k)
      if (n_[k] < 0) throw Invalid_argument("Face_arcs: negative crossing count");
    for (int k = 0; k < 3; ++k) {
      const Count d = n_[(k + 1) % 3] - n_[k] - n_[(k + 2) % 3];
      em_[k] = d > 0 ? d : 0;
    }
    for (int k = 0; k < 3; ++k) {
      const Count s = n_[k] + n_[(k + 2) % 3] - n_[(k + 1) % 3];
      const Count twice = (s > 0 ? s : 0) - em_[(k + 1) % 3] - em_[(k + 2) % 3];
      if (twice < 0 || twice % 2 != 0)
        throw Invalid_argument("normal coordinates (" + std::to_string(n_[0]) + ", " + std::to_string(n_[1]) + ", " +
                               std::to_string(n_[2]) + ") of a face are not consistent");
      c_[k] = twice / 2;
    }
    for (int k = 0; k < 3; ++k)
      if (c_[k] + em_[(k + 2) % 3] + c_[(k + 1) % 3] != n_[k])
        throw Invalid_argument("normal coordinates of a face are not consistent");
    offset_[0] = 0;
    offset_[1] = 1 + n_[0];
    offset_[2] = 2 + n_[0] + n_[1];
    size_ = 3 + n_[0] + n_[1] + n_[2];
  }

  Count crossings(int side) const { return n_[side]; }
  Count emanating(int corner) const { return em_[corner]; }
  Count corner_arcs(int corner) const { return c_[corner]; }
  Count number_of_arcs() const { return em_[0] + em_[1] + em_[2] + c_[0] + c_[1] + c_[2]; }
  Count boundary_size() const { return size_; }

  // Boundary numbering.
  Count corner_point(int k) const { return offset_[k]; }
  Count crossing_point(int side, Count j) const { return offset_[side] + 1 + j; }
  bool is_corner(Count p) const { return p == offset_[0] || p == offset_[1] || p == offset_[2]; }
  int corner_of(Count p) const { return p == offset_[0] ? 0 : (p == offset_[1] ? 1 : 2); }
  int side_of(Count p) const { return p < offset_[1] ? 0 : (p < offset_[2] ? 1 : 2); }  // for crossings
  Count position_of(Count p) const { return p - offset_[side_of(p)] - 1; }              // for crossings

  // The other end of the arc at crossing point p.
  Count partner(Count p) const {
    const int k = side_of(p);
    const Count j = position_of(p);
    const int prev = (k + 2) % 3, next = (k + 1) % 3;
    if (j < c_[k]) return crossing_point(prev, n_[prev] - 1 - j);
    if (j < c_[k] + em_[prev]) return corner_point(prev);
    return crossing_point(next, n_[k] - 1 - j);
  }
  // The boundary points of the arcs emanating from corner k: consecutive
  // crossings of side k+1, first() .. first()+emanating(k)-1.
  Count first_emanating_target(int k) const {
    const int s = (k + 1) % 3;
    return crossing_point(s, c_[s]);
  }

  // The regions: region r is the counterclockwise cycle of boundary points
  // points[offsets[r] .. offsets[r+1]); gap_region[p] is the region containing
  // the boundary piece from point p to point p+1.
  void regions(std::vector<Count>& points, std::vector<Count>& offsets, std::vector<Count>& gap_region) const {
    points.clear();
    offsets.assign(1, 0);
    gap_region.assign(static_cast<std::size_t>(size_), -1);
    for (Count s = 0; s < size_; ++s) {
      if (gap_region[s] >= 0) continue;
      const Count id = static_cast<Count>(offsets.size()) - 1;
      Count x = s;
      bool along_boundary = true;  // the step taken from x
      Count chord_to = -1;
      for (Count guard = 0;; ++guard) {
        if (guard > 4 * size_ + 8) throw Invalid_argument("Face_arcs: region walk does not close");
        points.push_back(x);
        Count y, from;
        if (along_boundary) {
          gap_region[x] = id;
          y = (x + 1) % size_;
          from = -1;
        } else {
          y = chord_to;
          from = x;
        }
        // Decide the step from y: the region keeps to the left, so take the
        // first edge clockwise from the one we arrived by.
        x = y;
        if (is_corner(y)) {
          const int k = corner_of(y);
          const Count e = em_[k], first = first_emanating_target(k);
          if (from < 0) {
            along_boundary = e == 0;
            chord_to = first + e - 1;
          } else {
            const Count i = from - first;  // we came by the i-th emanating arc
            along_boundary = i == 0;
            chord_to = first + i - 1;
          }
        } else {
          along_boundary = from >= 0;  // crossings have one arc
          chord_to = partner(y);
        }
        if (along_boundary && x == s) break;
      }
      offsets.push_back(static_cast<Count>(points.size()));
    }
  }

private:
  std::array<Count, 3> n_{}, em_{}, c_{}, offset_{};
  Count size_ = 0;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
