// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_LOBACHEVSKY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_LOBACHEVSKY_H

// Clausen's function Cl2(x) = -int_0^x log|2 sin(t/2)| dt and Lobachevsky's
// function L(x) = -int_0^x log|2 sin t| dt = Cl2(2x) / 2, in any floating type
// Real (double, long double, a multiprecision type): the per-face term of
// Springborn's conformal energy.

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/bernoulli.hpp>

#include <cmath>
#include <limits>

namespace CGAL::Intrinsic_triangulations::internal {

// Cl2(x) for x in [-pi, pi]: x - x log|x| + sum_n |B_2n| x^(2n+1) / (2n (2n+1)!)
// (the expansion converges for |x| < 2 pi; at |x| <= pi each term is at most
// a quarter of the previous one, so ~log4(1/eps) terms: 27 in double).
// |B_2n| / (2n)! is taken from Boost's Bernoulli numbers, accurate in Real.
template <class Real>
Real Clausen_reduced(const Real& x) {
  using std::abs;
  using std::log;
  if (x == Real(0)) return Real(0);
  const Real eps = std::numeric_limits<Real>::epsilon();
  Real sum = x - x * log(abs(x));
  const Real x2 = x * x;
  Real power = x;             // x^(2n+1)
  Real factorial = Real(1);   // (2n)!
  for (int n = 1; n < 100000; ++n) {
    power *= x2;
    factorial *= Real(2 * n - 1) * Real(2 * n);
    Real b = boost::math::bernoulli_b2n<Real>(n);
    b = abs(b);
    const Real term = b / factorial * power / Real(2 * n * (2 * n + 1));
    sum += term;
    if (abs(term) <= eps * abs(sum)) break;
  }
  return sum;
}

// Cl2(x) for any x: 2 pi periodic and odd, reduced to [-pi, pi].
template <class Real>
Real Clausen(const Real& x) {
  using std::floor;
  const Real two_pi = boost::math::constants::two_pi<Real>();
  const Real pi = boost::math::constants::pi<Real>();
  Real r = x - two_pi * floor(x / two_pi);  // [0, 2 pi)
  if (r > pi) r -= two_pi;
  return Clausen_reduced<Real>(r);
}

// Lobachevsky's function L(x) = Cl2(2x) / 2: pi periodic, odd, zero at 0 and pi/2.
template <class Real>
Real Lobachevsky(const Real& x) {
  return Clausen<Real>(Real(2) * x) / Real(2);
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
