// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_DYADIC_STEINER_POINTS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_DYADIC_STEINER_POINTS_H

// Where an exact refinement puts its Steiner points (doc/refinement.md,
// "Steiner points with exact lengths"): the barycentric coordinates of the
// circumcenter (or of the smoothing target), rounded to dyadic rationals with
// as few bits as keep the point within a tolerance of where it was aimed.
// Why: with exact lengths a new squared length is a rational combination of
// the old ones with the coordinates as weights, so every bit of a coordinate
// is paid for in every later generation of insertions; 53-bit coordinates made
// the rationals grow by about 53 bits a generation, a few bits do not.
// The double models keep the double coordinates: rounding would only move
// their points.

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// Whether the Steiner points of a refinement with these traits are rounded to
// short dyadic coordinates: where lengths are computed exactly.
template <class Traits>
inline constexpr bool rounds_steiner_points_v = Traits::has_exact_constructions;

// The most fraction bits a rounded coordinate gets: a double's, so that a
// rounded coordinate is a double and converts exactly.
inline constexpr int max_fraction_bits = 52;

// How far from the circumcenter (radius R) of a face refined by Chew's rule the
// Steiner point may lie. Any point of the disk of radius R / 16 around it is
// strictly inside the circumcircle, so the face is destroyed, and at distance
// at least 15 R / 16 from every vertex (none is inside the circle). A face
// refined for its smallest angle (below `min_angle`, with shortest side
// `shortest`) must also keep the point in its selection disk (Chernikov and
// Chrisochoides), of radius R - B shortest with B = 1 / (2 sin(min_angle)):
// there the new vertex is at distance at least B shortest from every vertex,
// the one property of the circumcenter that the termination and grading
// arguments use. Half of that radius is left for the rounding of the double
// layout and walk. Zero (52 bits, as fine as the double coordinates near 1)
// when the face is bad by so little that the double evaluation cannot tell
// the disk's radius from zero.
inline double circumcenter_tolerance(double R, double shortest, bool angle_bad, double min_angle) {
  double tolerance = R / 16;
  if (angle_bad) {
    const double selection_radius = R - shortest / (2 * std::sin(min_angle));
    tolerance = (std::min)(tolerance, selection_radius / 2);
  }
  return std::isfinite(tolerance) && tolerance > 0 ? tolerance : 0.0;
}

// The fraction bits k that move a point by at most `tolerance` when its
// coordinates in a face (or on an edge) whose longest side is `longest` are
// rounded to multiples of 2^-k: rounding two coordinates by at most 2^-(k+1)
// each, the third taking up their error, moves the point by at most
// 2^-(k+1) (|e1| + |e2|) <= 2^-k longest.
inline int fraction_bits_for(double longest, double tolerance) {
  if (!(tolerance > 0) || !(longest > 0) || !std::isfinite(longest)) return max_fraction_bits;
  const double k = std::ceil(std::log2(longest / tolerance));
  return k < 1 ? 1 : k > max_fraction_bits ? max_fraction_bits : int(k);
}

inline double rounded_to_bits(double x, int k) { return std::ldexp(std::round(std::ldexp(x, k)), -k); }

// The normalized positive coordinates `b` rounded to multiples of 2^-k, k the
// fewest bits from `fraction_bits_for(longest, tolerance)` up that leave every
// coordinate at least `smallest` (the point stays in its face, away from its
// sides); the largest coordinate is 1 minus the others (exact: all are
// multiples of 2^-k, k <= 52), so they sum to 1. `b` itself when no k does.
inline std::array<double, 3> dyadic_barycentric(const std::array<double, 3>& b, double longest, double tolerance,
                                                double smallest) {
  const int largest = int(std::max_element(b.begin(), b.end()) - b.begin());
  for (int k = fraction_bits_for(longest, tolerance); k <= max_fraction_bits; ++k) {
    std::array<double, 3> r{};
    for (int i = 0; i < 3; ++i)
      if (i != largest) r[i] = rounded_to_bits(b[i], k);
    r[largest] = 1.0 - r[(largest + 1) % 3] - r[(largest + 2) % 3];
    if ((std::min)({r[0], r[1], r[2]}) >= smallest) return r;
  }
  return b;
}

// A parameter `t` along an edge of length `length` rounded to a multiple of
// 2^-k, k the fewest bits from `fraction_bits_for(length, tolerance)` up that
// keep it in [lo, hi]; `t` itself when no k does.
inline double dyadic_parameter(double t, double length, double tolerance, double lo, double hi) {
  for (int k = fraction_bits_for(length, tolerance); k <= max_fraction_bits; ++k) {
    const double r = rounded_to_bits(t, k);
    if (r >= lo && r <= hi) return r;
  }
  return t;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_REFINEMENT_DYADIC_STEINER_POINTS_H
