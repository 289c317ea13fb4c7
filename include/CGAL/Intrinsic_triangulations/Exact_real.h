// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_EXACT_REAL_H
#define CGAL_INTRINSIC_TRIANGULATIONS_EXACT_REAL_H

/// \file Exact_real.h
/// `Exact_real`, the length type of the exact traits: a rational, the square
/// root of a rational, or an algebraic expression.

#include <CGAL/CORE_Expr.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/number_type_basic.h>

#include <gmp.h>
#include <mpfr.h>

#include <cmath>
#include <iosfwd>
#include <algorithm>
#include <concepts>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsTraits
///
/// An exact real number in one of three forms: a rational `q`, a rational
/// multiple `c sqrt(r)` of the square root of a positive rational `r`, or a
/// `CORE::Expr`. Every operation is exact; the simple forms are kept wherever
/// the result has one (rational operands; the square root of a rational; sums
/// of multiples of the same root; products and quotients of roots), and only
/// the rest becomes an expression over them.
///
/// Why: edge lengths are square roots of squared lengths, and the predicates
/// of the exact traits are polynomials in the squared lengths. With squared
/// lengths rational (every input edge: coordinates are rational), the
/// predicates are rational arithmetic, decided first in interval arithmetic,
/// and an exact tie costs no more than any other sign. On a flat input the
/// flipped diagonal of a diamond has a rational square too (its two areas are
/// rational), so flips never leave the simple forms, and a triangle laid out
/// on a base of length `sqrt(r)` has its coordinates in multiples of that
/// root. On a curved input the new length of a flip is the square root of
/// `x + y sqrt(z)` with rational `x`, `y`, `z`: an expression of depth two over
/// rationals, not a nest of the diamond's own expressions. An expression made
/// by a square root keeps its radicand, so that its square is exact without a
/// multiplication.
///
/// \cgalModels `FieldWithSqrt`, `RealEmbeddable`
class Exact_real {
public:
  /// The rational type.
  using Rational = CORE::BigRat;
  /// The expression type.
  using Expression = CORE::Expr;
  /// The form of the number.
  enum class Form : unsigned char { rational, root_of_rational, expression };

  /// Zero.
  Exact_real() = default;
  /// The integer `i`.
  template <std::integral I>
  Exact_real(I i) : q_(integer_rational(i)) {}
  /// The double `d`, exactly (precondition: finite).
  Exact_real(double d) : q_(Rational(d)) { CGAL_precondition(std::isfinite(d)); }
  /// The rational `q`.
  explicit Exact_real(const Rational& q) : q_(q) {}
  /// A rational of another type (`CGAL::Gmpq`, `mpq_class`, `CGAL::Exact_rational`, or any type with
  /// `CGAL::Fraction_traits`), exactly.
  template <class Q>
    requires(std::is_same_v<typename Fraction_traits<Q>::Is_fraction, Tag_true> && !std::is_arithmetic_v<Q>)
  explicit Exact_real(const Q& q) : q_(rational_of(q)) {}
  /// The expression `e`.
  explicit Exact_real(const Expression& e) : form_(Form::expression), e_(e) {}

  /// The form of the number.
  Form form() const { return form_; }
  /// Whether the number is in the rational form.
  bool is_rational() const { return form_ == Form::rational; }
  /// The rational value (precondition: `is_rational()`).
  const Rational& rational() const { return q_; }
  /// The nesting of square roots: 0 for rationals, 1 for roots of rationals,
  /// one more than its radicand's for a square root, the largest of its
  /// operands' for an operation.
  int root_depth() const { return form_ == Form::expression ? depth_ : int(form_ == Form::root_of_rational); }
  /// Whether the square is known as a rational: the rational and root forms.
  bool has_rational_square() const { return form_ != Form::expression; }
  /// The square as a rational (precondition: `has_rational_square()`).
  Rational rational_square() const {
    if (form_ == Form::rational) return q_ * q_;
    return is_one(q_) ? r_ : q_ * q_ * r_;
  }
  /// An interval of doubles containing the square (precondition:
  /// `has_rational_square()`), computed once: predicates on squared lengths
  /// try it before rational arithmetic.
  const std::pair<double, double>& square_interval() const {
    if (!square_interval_) {
      const std::pair<double, double> c = rational_interval(q_);
      Interval_nt<true> i = CGAL::square(Interval_nt<true>(c.first, c.second));
      if (form_ == Form::root_of_rational) {
        const std::pair<double, double> r = rational_interval(r_);
        i = i * Interval_nt<true>(r.first, r.second);
      }
      square_interval_ = std::make_pair(i.inf(), i.sup());
    }
    return *square_interval_;
  }

  /// The square root of a rational `q >= 0`: rational when `q` is the square of one.
  static Exact_real sqrt_of_rational(const Rational& q) { return root_multiple(Rational(1), q); }

  /// The number as an expression.
  const Expression& expression() const {
    if (!e_) {
      if (form_ == Form::rational) e_ = Expression(q_);
      else if (is_one(q_)) e_ = radical(r_);
      else e_ = Expression(q_) * radical(r_);
    }
    return *e_;
  }

  /// The square, exactly: without a multiplication for a square root.
  Exact_real square() const {
    if (form_ != Form::expression) return Exact_real(rational_square());
    if (radicand_) return expression_of(*radicand_, depth_ - 1);
    return expression_of(expression() * expression(), depth_);
  }

  /// The square root (precondition: non-negative).
  friend Exact_real sqrt(const Exact_real& x) {
    if (x.form_ == Form::rational) {
      CGAL_precondition(mpq_sgn(x.q_.get_mp()) >= 0);
      return sqrt_of_rational(x.q_);
    }
    Exact_real r(CORE::sqrt(x.expression()));
    r.radicand_ = x.expression();
    r.depth_ = static_cast<unsigned char>((std::min)(x.root_depth() + 1, 255));
    return r;
  }

  friend Exact_real operator-(const Exact_real& x) {
    if (x.form_ == Form::expression) return expression_of(-x.expression(), x.root_depth());
    Exact_real r;
    r.form_ = x.form_;
    r.q_ = -x.q_;
    r.r_ = x.r_;
    return r;
  }
  friend Exact_real operator+(const Exact_real& x) { return x; }

  friend Exact_real operator+(const Exact_real& a, const Exact_real& b) {
    if (a.form_ == Form::rational && b.form_ == Form::rational) return Exact_real(a.q_ + b.q_);
    if (a.is_zero_rational()) return b;
    if (b.is_zero_rational()) return a;
    if (a.same_root(b)) return root_multiple(a.q_ + b.q_, a.r_, true);
    if (const std::optional<Rational> s = a.root_ratio(b)) return root_multiple(a.q_ * *s + b.q_, b.r_, true);
    return expression_of(a.expression() + b.expression(), (std::max)(a.root_depth(), b.root_depth()));
  }
  friend Exact_real operator-(const Exact_real& a, const Exact_real& b) {
    if (a.form_ == Form::rational && b.form_ == Form::rational) return Exact_real(a.q_ - b.q_);
    if (b.is_zero_rational()) return a;
    if (a.same_root(b)) return root_multiple(a.q_ - b.q_, a.r_, true);
    if (const std::optional<Rational> s = a.root_ratio(b)) return root_multiple(a.q_ * *s - b.q_, b.r_, true);
    return expression_of(a.expression() - b.expression(), (std::max)(a.root_depth(), b.root_depth()));
  }
  friend Exact_real operator*(const Exact_real& a, const Exact_real& b) {
    if (&a == &b) return a.square();
    if (a.form_ == Form::rational && b.form_ == Form::rational) return Exact_real(a.q_ * b.q_);
    if (a.is_zero_rational() || b.is_zero_rational()) return Exact_real();
    if (a.has_rational_square() && b.has_rational_square()) {
      if (a.form_ == Form::rational) return root_multiple(a.q_ * b.q_, b.r_, true);
      if (b.form_ == Form::rational) return root_multiple(a.q_ * b.q_, a.r_, true);
      if (a.same_root(b)) return Exact_real(a.q_ * b.q_ * a.r_);
      return product_of_roots(a.q_ * b.q_, a.r_, b.r_);
    }
    return expression_of(a.expression() * b.expression(), (std::max)(a.root_depth(), b.root_depth()));
  }
  friend Exact_real operator/(const Exact_real& a, const Exact_real& b) {
    CGAL_precondition(b.sign() != ZERO);
    if (a.form_ == Form::rational && b.form_ == Form::rational) return Exact_real(a.q_ / b.q_);
    if (a.is_zero_rational()) return Exact_real();
    if (a.has_rational_square() && b.has_rational_square()) {
      // 1 / (c sqrt(r)) = sqrt(r) / (c r).
      if (b.form_ == Form::rational) return root_multiple(a.q_ / b.q_, a.r_, true);
      if (a.form_ == Form::rational) return root_multiple(a.q_ / (b.q_ * b.r_), b.r_, true);
      if (a.same_root(b)) return Exact_real(a.q_ / b.q_);
      return product_of_roots(a.q_ / (b.q_ * b.r_), a.r_, b.r_);
    }
    return expression_of(a.expression() / b.expression(), (std::max)(a.root_depth(), b.root_depth()));
  }
  /// Adds `b`.
  Exact_real& operator+=(const Exact_real& b) { return *this = *this + b; }
  /// Subtracts `b`.
  Exact_real& operator-=(const Exact_real& b) { return *this = *this - b; }
  /// Multiplies by `b`.
  Exact_real& operator*=(const Exact_real& b) { return *this = (&b == this ? square() : *this * b); }
  /// Divides by `b` (precondition: non-zero).
  Exact_real& operator/=(const Exact_real& b) { return *this = *this / b; }

  /// The largest degree bound (2 to the number of distinct square roots) of
  /// an expression whose sign is decided by CORE's root bounds; beyond it a
  /// sign that CORE's floating-point filter does not decide throws
  /// `Exact_computation_limit`.
  static constexpr long max_certified_degree_bound = 1L << 48;

  /// The sign. \throws Exact_computation_limit as said at `max_certified_degree_bound`.
  Sign sign() const {
    if (form_ == Form::expression) return certified_sign(expression());
    return Sign(mpq_sgn(q_.get_mp()));
  }

private:
  // The operators call this, not compare(a, b): clang's overload resolution of that
  // call also deduces CGAL::compare's return type, which instantiates
  // Real_embeddable_traits<Exact_real> before its specialization below.
  static Comparison_result compare_exactly(const Exact_real& a, const Exact_real& b) {
    if (a.form_ == Form::rational && b.form_ == Form::rational) return Comparison_result(CGAL::sign(cmp(a.q_, b.q_)));
    if (a.has_rational_square() && b.has_rational_square()) {
      const Sign sa = a.sign(), sb = b.sign();
      if (sa != sb) return sa < sb ? SMALLER : LARGER;
      if (sa == ZERO) return EQUAL;
      // Same sign: compare the absolute values through their squares.
      const Comparison_result c = Comparison_result(CGAL::sign(cmp(a.rational_square(), b.rational_square())));
      return sa == POSITIVE ? c : Comparison_result(-int(c));
    }
    return Comparison_result(certified_sign(a.expression() - b.expression()));
  }

public:
  /// The exact comparison.
  friend Comparison_result compare(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b); }
  friend bool operator<(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b) == SMALLER; }
  friend bool operator>(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b) == LARGER; }
  friend bool operator<=(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b) != LARGER; }
  friend bool operator>=(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b) != SMALLER; }
  friend bool operator==(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b) == EQUAL; }
  friend bool operator!=(const Exact_real& a, const Exact_real& b) { return compare_exactly(a, b) != EQUAL; }

  /// An approximation by a `double`: the nearest for rationals, within two
  /// units in the last place for roots, CORE's for expressions.
  double to_double() const {
    switch (form_) {
      case Form::rational: return rounded(q_, MPFR_RNDN);
      case Form::root_of_rational: return rounded(q_, MPFR_RNDN) * std::sqrt(rounded(r_, MPFR_RNDN));
      default: return CGAL::to_double(expression());
    }
  }

  /// An interval of doubles containing the number.
  std::pair<double, double> to_interval() const {
    switch (form_) {
      case Form::rational: return rational_interval(q_);
      case Form::root_of_rational: {
        const std::pair<double, double> c = rational_interval(q_), r = rational_interval(r_);
        const Interval_nt<true> v =
            Interval_nt<true>(c.first, c.second) * CGAL::sqrt(Interval_nt<true>(r.first, r.second));
        return {v.inf(), v.sup()};
      }
      default: return CGAL::to_interval(expression());
    }
  }

  friend std::ostream& operator<<(std::ostream& os, const Exact_real& x) {
    switch (x.form_) {
      case Form::rational: return os << x.q_;
      case Form::root_of_rational: return os << x.q_ << "*sqrt(" << x.r_ << ")";
      default: return os << x.expression();
    }
  }

private:
  // Through GMP where the type exposes it, else through the decimal digits of
  // its numerator and denominator.
  template <class Q>
  static Rational rational_of(const Q& q) {
    if constexpr (requires { q.get_mpq_t(); }) {
      return Rational(q.get_mpq_t());
    } else if constexpr (requires { q.mpq(); }) {
      return Rational(q.mpq());
    } else {
      using FTr = Fraction_traits<Q>;
      typename FTr::Numerator_type num;
      typename FTr::Denominator_type den;
      typename FTr::Decompose()(q, num, den);
      std::ostringstream sn, sd;
      sn << num;
      sd << den;
      Rational r;
      mpz_set_str(mpq_numref(r.get_mp()), sn.str().c_str(), 10);
      mpz_set_str(mpq_denref(r.get_mp()), sd.str().c_str(), 10);
      mpq_canonicalize(r.get_mp());
      return r;
    }
  }

  // CORE's sign of e, unless it would rest on a root bound computed from a degree bound past
  // max_certified_degree_bound. Why: the bounds are products over the expression's square roots in
  // CORE's extLong; on curved inputs an edge measured through many faces reaches 2^62, where they
  // overflow to not-a-number and CORE's answer is no longer certain.
  static Sign certified_sign(const Expression& e) {
    CORE::ExprRep* rep = e.Rep();
    if (rep->ffVal.isOK()) return Sign(rep->ffVal.sign());
    if (!rep->nodeInfo) rep->initNodeInfo();
    const CORE::extLong degree = rep->degreeBound();
    if (degree.isNaN() || degree.isInfty() || degree > CORE::extLong(max_certified_degree_bound))
      throw Exact_computation_limit(
          "Exact_real: an exact sign over more square roots than CORE's root bounds carry (degree bound " +
          (degree.isNaN() || degree.isInfty() ? std::string("overflowing") : "2^" + std::to_string(bit_length(degree))) +
          "); a tie or near-tie of lengths measured across many faces of a curved input");
    return Sign(e.sign());
  }
  static int bit_length(const CORE::extLong& d) {
    int k = 0;
    for (long v = d.asLong(); v > 1; v >>= 1) ++k;
    return k;
  }

  static Exact_real expression_of(const Expression& e, int depth) {
    Exact_real r(e);
    r.depth_ = static_cast<unsigned char>(depth < 0 ? 0 : depth);
    return r;
  }

  template <std::integral I>
  static Rational integer_rational(I i) {
    if constexpr (std::is_signed_v<I>) return Rational(static_cast<long>(i));
    else return Rational(static_cast<unsigned long>(i));
  }

  // The expression sqrt(r), one node per radicand (per thread): CORE's
  // separation bounds grow with the number of distinct square roots in an
  // expression, so that the same root reached twice (the area of a face
  // computed again) must be the same node.
  static const Expression& radical(const Rational& r) {
    struct Hash {
      std::size_t operator()(const Rational& q) const {
        std::size_t h = std::size_t(mpz_sgn(mpq_numref(q.get_mp()))) + 0x9e3779b9u;
        for (mpz_srcptr z : {mpq_numref(q.get_mp()), mpq_denref(q.get_mp())})
          for (std::size_t i = 0, n = mpz_size(z); i < n; ++i)
            h ^= std::size_t(mpz_getlimbn(z, mp_size_t(i))) + 0x9e3779b9u + (h << 6) + (h >> 2);
        return h;
      }
    };
    struct Equal {
      bool operator()(const Rational& a, const Rational& b) const { return mpq_equal(a.get_mp(), b.get_mp()) != 0; }
    };
    // Never destroyed: CORE's memory pools are thread_local statics made on
    // first use, which may come after this table and die before it.
    thread_local auto* nodes = new std::unordered_map<Rational, Expression, Hash, Equal>();
    if (nodes->size() > (std::size_t(1) << 20)) nodes->clear();  // bounded memory; sharing is an optimization
    auto it = nodes->find(r);
    if (it == nodes->end()) it = nodes->emplace(r, CORE::sqrt(Expression(r))).first;
    return it->second;
  }

  static bool is_one(const Rational& q) {
    return mpz_cmp_ui(mpq_numref(q.get_mp()), 1) == 0 && mpz_cmp_ui(mpq_denref(q.get_mp()), 1) == 0;
  }
  static bool is_perfect_square(const Rational& q) {
    return mpz_perfect_square_p(mpq_numref(q.get_mp())) && mpz_perfect_square_p(mpq_denref(q.get_mp()));
  }

  // c sqrt(r), for r >= 0 (`r_is_not_square`: known not to be a rational square).
  static Exact_real root_multiple(const Rational& c, const Rational& r, bool r_is_not_square = false) {
    Exact_real x;
    if (mpq_sgn(c.get_mp()) == 0 || mpq_sgn(r.get_mp()) == 0) return x;
    if (!r_is_not_square && is_perfect_square(r)) {
      Rational s;
      mpz_sqrt(mpq_numref(s.get_mp()), mpq_numref(r.get_mp()));
      mpz_sqrt(mpq_denref(s.get_mp()), mpq_denref(r.get_mp()));  // still coprime
      x.q_ = c * s;
      return x;
    }
    x.form_ = Form::root_of_rational;
    x.q_ = c;
    x.r_ = r;
    return x;
  }

  // c sqrt(r1) sqrt(r2), the radicands' common factors g = gcd(numerators) / gcd(denominators) taken
  // out: sqrt(r1 r2) = g sqrt((r1 / g) (r2 / g)). Why: products of roots in a layout reuse a radicand
  // where they can (sqrt(b) sqrt(b r) = b sqrt(r)), so that sums stay multiples of one root.
  static Exact_real product_of_roots(const Rational& c, const Rational& r1, const Rational& r2) {
    Rational g;
    mpz_gcd(mpq_numref(g.get_mp()), mpq_numref(r1.get_mp()), mpq_numref(r2.get_mp()));
    mpz_gcd(mpq_denref(g.get_mp()), mpq_denref(r1.get_mp()), mpq_denref(r2.get_mp()));
    mpq_canonicalize(g.get_mp());
    if (is_one(g)) return root_multiple(c, r1 * r2);
    return root_multiple(c * g, (r1 / g) * (r2 / g));
  }

  // sqrt(r_ / b.r_) when both are roots and it is rational, so that the two are multiples of one root.
  // Why: faces laid out in the plane of a flat strip of the input have coordinates in multiples of
  // roots whose radicands differ by rational squares; kept apart, their sums become expressions whose
  // ties are costly to decide. The residue tests of mpz_perfect_square_p reject most other pairs
  // without a division.
  std::optional<Rational> root_ratio(const Exact_real& b) const {
    if (form_ != Form::root_of_rational || b.form_ != Form::root_of_rational) return std::nullopt;
    mpz_t p, q;  // r_ / b.r_ = p / q, a square iff p q is
    mpz_inits(p, q, nullptr);
    mpz_mul(p, mpq_numref(r_.get_mp()), mpq_denref(b.r_.get_mp()));
    mpz_mul(q, mpq_denref(r_.get_mp()), mpq_numref(b.r_.get_mp()));
    mpz_mul(p, p, q);
    const bool square = mpz_perfect_square_p(p) != 0;
    mpz_clears(p, q, nullptr);
    if (!square) return std::nullopt;
    const Rational ratio = r_ / b.r_;
    Rational s;
    mpz_sqrt(mpq_numref(s.get_mp()), mpq_numref(ratio.get_mp()));
    mpz_sqrt(mpq_denref(s.get_mp()), mpq_denref(ratio.get_mp()));
    return s;
  }

  bool same_root(const Exact_real& b) const {
    return form_ == Form::root_of_rational && b.form_ == Form::root_of_rational &&
           (r_.get_mp() == b.r_.get_mp() || mpq_equal(r_.get_mp(), b.r_.get_mp()));
  }

  bool is_zero_rational() const { return form_ == Form::rational && mpq_sgn(q_.get_mp()) == 0; }

  // q rounded to a double in the direction `rounding` (mpq_get_d only truncates).
  static double rounded(const Rational& q, mpfr_rnd_t rounding) {
    mpfr_t x;
    mpfr_init2(x, 53);
    mpfr_set_q(x, q.get_mp(), rounding);
    const double d = mpfr_get_d(x, rounding);
    mpfr_clear(x);
    return d;
  }
  static std::pair<double, double> rational_interval(const Rational& q) {
    return {rounded(q, MPFR_RNDD), rounded(q, MPFR_RNDU)};
  }

  Form form_ = Form::rational;
  unsigned char depth_ = 1;  // expression: root_depth() (1 when unknown: an expression given by the user)
  Rational q_;  // rational: the value; root_of_rational: the coefficient c (non-zero)
  Rational r_;  // root_of_rational: the radicand r (positive, not a rational square)
  mutable std::optional<Expression> e_;  // the value, for expressions; a cache for the other forms
  mutable std::optional<std::pair<double, double>> square_interval_;
  std::optional<Expression> radicand_;  // for an expression made by sqrt(): its square
};

} // namespace Intrinsic_triangulations

/// \cond SKIP_IN_MANUAL
// Exact_real as a CGAL number type (CGAL::sqrt, sign, compare, to_double, to_interval).
template <>
class Algebraic_structure_traits<Intrinsic_triangulations::Exact_real>
    : public Algebraic_structure_traits_base<Intrinsic_triangulations::Exact_real, Field_with_sqrt_tag> {
public:
  typedef Tag_true Is_exact;
  typedef Tag_true Is_numerical_sensitive;
  class Sqrt : public CGAL::cpp98::unary_function<Type, Type> {
  public:
    Type operator()(const Type& x) const { return sqrt(x); }
  };
};

template <>
class Real_embeddable_traits<Intrinsic_triangulations::Exact_real>
    : public INTERN_RET::Real_embeddable_traits_base<Intrinsic_triangulations::Exact_real, CGAL::Tag_true> {
public:
  class Sgn : public CGAL::cpp98::unary_function<Type, ::CGAL::Sign> {
  public:
    ::CGAL::Sign operator()(const Type& x) const { return x.sign(); }
  };
  class Compare : public CGAL::cpp98::binary_function<Type, Type, Comparison_result> {
  public:
    Comparison_result operator()(const Type& x, const Type& y) const { return compare(x, y); }
  };
  class Abs : public CGAL::cpp98::unary_function<Type, Type> {
  public:
    Type operator()(const Type& x) const { return x.sign() == NEGATIVE ? -x : x; }
  };
  class To_double : public CGAL::cpp98::unary_function<Type, double> {
  public:
    double operator()(const Type& x) const { return x.to_double(); }
  };
  class To_interval : public CGAL::cpp98::unary_function<Type, std::pair<double, double>> {
  public:
    std::pair<double, double> operator()(const Type& x) const { return x.to_interval(); }
  };
};

/// \endcond

} // namespace CGAL

#endif
