// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LENGTH_CHECKS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_LENGTH_CHECKS_H

// Reads of a triangulation's lengths over its faces, kept out of the core
// class: the checks of construction and check_validity(), and the epsilon
// of mollify().

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The first live edge whose length fails `is_acceptable`, or a null index.
template <class FT, class Predicate>
Edge_index first_edge_whose_length_fails(const Delta_complex& dc, const std::vector<FT>& length,
                                         const Predicate& is_acceptable) {
  for (const Edge_index e : dc.edges())
    if (!is_acceptable(length[e.idx()])) return e;
  return Edge_index();
}

// The first live edge whose length is not positive and finite, or a null index.
template <class Traits, class FT>
Edge_index first_edge_not_positive_finite(const Delta_complex& dc, const std::vector<FT>& length) {
  return first_edge_whose_length_fails(
      dc, length, [](const FT& l) { return std::isfinite(Traits::to_double(l)) && l > FT(0); });
}

// 2^k, exactly, in a constant expression (std::ldexp is not constexpr).
constexpr double power_of_two(int k) {
  double x = 1;
  for (; k > 0; --k) x *= 2;
  for (; k < 0; ++k) x /= 2;
  return x;
}

// The lengths every model's predicates and constructions are exact or
// accurate for: in [2^-supported_length_exponent, 2^supported_length_exponent].
// The double models' predicates multiply four lengths (and their error terms
// carry 2^-106 of that), so beyond this window a product over- or underflows
// and a sign or an angle comes out wrong without a warning. Intrinsic geometry
// is scale-invariant and a power-of-two rescaling is exact: an input outside
// the window is refused with that advice.
inline constexpr int supported_length_exponent = 200;
inline constexpr double smallest_supported_length = power_of_two(-supported_length_exponent);
inline constexpr double largest_supported_length = power_of_two(supported_length_exponent);

inline bool is_supported_length(double l) { return l >= smallest_supported_length && l <= largest_supported_length; }

// The first live edge whose length plus `offset` is outside the supported window, or a null index.
template <class Traits, class FT>
Edge_index first_edge_of_unsupported_length(const Delta_complex& dc, const std::vector<FT>& length,
                                            const FT& offset = FT(0)) {
  return first_edge_whose_length_fails(
      dc, length, [&](const FT& l) { return is_supported_length(Traits::to_double(l + offset)); });
}

// The message for edge (a, b) of length `l` (as a double) that is not
// positive, finite and in the supported window.
inline std::string unsupported_length_message(const std::string& a, const std::string& b, double l) {
  const std::string edge = "edge (" + a + ", " + b + ")";
  if (!std::isfinite(l)) return edge + " has a NaN or infinite length";
  // A length of 0 may be a positive length whose square underflowed: not "zero-length".
  if (l == 0)
    return edge + " has length 0 in the number type (its end points coincide, or its squared length is below the "
                  "smallest positive value)";
  if (l < 0) return edge + " has a negative length";
  std::ostringstream s;
  s.precision(3);
  s << edge << " has length " << l << ", outside the supported range [2^-" << supported_length_exponent << ", 2^"
    << supported_length_exponent << "] (" << std::ldexp(1.0, -supported_length_exponent) << " to "
    << std::ldexp(1.0, supported_length_exponent)
    << "): rescale the input by a power of two (exact in floating point) to bring its lengths near 1";
  return s.str();
}

// The first live face whose lengths violate the strict triangle inequality, or a null index.
template <class Traits, class FT>
Face_index first_face_violating_triangle_inequality(const Delta_complex& dc, const std::vector<FT>& length) {
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h = dc.halfedge(f);
    if (!Traits::strict_triangle_inequality(length[h.idx() / 2], length[dc.next(h).idx() / 2],
                                            length[dc.prev(h).idx() / 2]))
      return f;
  }
  return Face_index();
}

// With the double models: whether every live face certainly passes the
// strict triangle inequality with sides of supported lengths, from the rounded sums (a side below the rounded
// sum of the other two is below their exact sum), without a branch per face.
// The double models' test agrees (it is the same for plain double); false
// only means "not certain" for the default model. Other models: false.
template <class Traits, class FT>
bool every_face_certainly_strict(const Delta_complex& dc, const std::vector<FT>& length) {
  if constexpr (std::is_base_of_v<Double_length_constructions, Traits>) {
    bool ok = true;
    const size_type nf = dc.face_capacity();
    for (size_type f = 0; f < nf; ++f) {
      const Face_index fi(f);
      if (dc.is_removed(fi)) continue;
      const Halfedge_index h0 = dc.halfedge(fi), h1 = dc.next(h0), h2 = dc.next(h1);
      const double a = length[h0.idx() / 2], b = length[h1.idx() / 2], c = length[h2.idx() / 2];
      // The window bounds the smallest side below (so every side is positive) and the
      // largest above (so the sums are finite); NaN fails every comparison.
      const double shortest = (std::min)({a, b, c}), longest = (std::max)({a, b, c});
      ok &= (a < b + c) & (b < c + a) & (c < a + b) & (shortest >= smallest_supported_length) &
            (longest <= largest_supported_length);
    }
    return ok;
  } else {
    (void)dc;
    (void)length;
    return false;
  }
}

// The smallest epsilon >= 0 whose addition to every length gives every corner
// l_ij + l_jk - l_ki >= delta, delta = relative_delta * (mean length).
template <class Traits, class FT>
FT mollification_epsilon(const Delta_complex& dc, const std::vector<FT>& length, double relative_delta) {
  FT mean(0);
  for (const Edge_index e : dc.edges()) mean = mean + length[e.idx()];
  mean = mean / FT(double(dc.number_of_edges()));
  const FT delta = mean * Traits::from_double(relative_delta);
  FT eps(0);
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h = dc.halfedge(f);
    const std::array<FT, 3> l{length[h.idx() / 2], length[dc.next(h).idx() / 2], length[dc.prev(h).idx() / 2]};
    for (int k = 0; k < 3; ++k) {
      const FT need = delta - (l[k] + l[(k + 1) % 3] - l[(k + 2) % 3]);
      if (need > eps) eps = need;
    }
  }
  return eps;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
