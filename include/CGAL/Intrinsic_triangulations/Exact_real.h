// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_EXACT_REAL_H
#define CGAL_INTRINSIC_TRIANGULATIONS_EXACT_REAL_H

/// \file Exact_real.h
/// `Exact_real`, the length type of the exact traits: a rational, the square
/// root of a rational, or an algebraic expression.

#include <CGAL/CORE_Expr.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/exact_real_dag.h>
#include <CGAL/Intrinsic_triangulations/internal/Traits/exact_real_elimination.h>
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
/// multiple `c sqrt(r)` of the square root of a positive rational `r`, or an
/// expression: a DAG of field operations and square roots over those. Every
/// operation is exact; the simple forms are kept wherever the result has one
/// (rational operands; the square root of a rational; sums of multiples of the
/// same root; products and quotients of roots), and only the rest becomes an
/// expression over them.
///
/// The sign of an expression is decided by intervals: of doubles, computed
/// when the expression is made, then of MPFR numbers at 128 bits; where
/// they do not decide (an exact tie, or nearly), by elimination of the
/// square roots (`internal/Traits/exact_real_elimination.h`), which needs no
/// root bound; where that passes its budget, by intervals up to 32768 bits;
/// and if those do not decide either, `sign()` throws
/// `Exact_computation_limit` rather than guess.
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
/// rationals, not a nest of the diamond's own expressions. The square of an
/// expression made by a square root is its radicand, without a multiplication.
///
/// \cgalModels `FieldWithSqrt`, `RealEmbeddable`
class Exact_real {
public:
  /// The rational type.
  using Rational = CORE::BigRat;
  /// The type of `expression()`, the value as a CORE expression.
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
  /// The CORE expression `e` (its signs, where intervals of doubles do not decide them, are CORE's).
  explicit Exact_real(const Expression& e) : form_(Form::expression), node_(internal::exact_dag::core_leaf(e, 1)) {}

  /// The form of the number.
  Form form() const { return form_; }
  /// Whether the number is in the rational form.
  bool is_rational() const { return form_ == Form::rational; }
  /// The rational value (precondition: `is_rational()`).
  const Rational& rational() const { return q_; }
  /// The nesting of square roots: 0 for rationals, 1 for roots of rationals,
  /// one more than its radicand's for a square root, the largest of its
  /// operands' for an operation.
  int root_depth() const { return form_ == Form::expression ? node_->depth : int(form_ == Form::root_of_rational); }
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

  /// The number as a CORE expression (built on each call for expressions).
  Expression expression() const {
    if (form_ == Form::rational) return Expression(q_);
    if (form_ == Form::root_of_rational) return Expression(q_) * CORE::sqrt(Expression(r_));
    return internal::exact_dag::to_core(*node_);
  }

  /// The square, exactly: without a multiplication for a square root.
  Exact_real square() const {
    if (form_ != Form::expression) return Exact_real(rational_square());
    if (node_->op == Node::Op::sqrt) return of_node(node_->a);
    return of_node(internal::exact_dag::operation(Node::Op::multiply, node_, node_));
  }

  /// The square root (precondition: non-negative).
  friend Exact_real sqrt(const Exact_real& x) {
    if (x.form_ == Form::rational) {
      CGAL_precondition(mpq_sgn(x.q_.get_mp()) >= 0);
      return sqrt_of_rational(x.q_);
    }
    return of_node(internal::exact_dag::operation(Node::Op::sqrt, x.node()));
  }

  friend Exact_real operator-(const Exact_real& x) {
    if (x.form_ == Form::expression) return of_node(internal::exact_dag::operation(Node::Op::negate, x.node_));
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
    return operation(Node::Op::add, a, b);
  }
  friend Exact_real operator-(const Exact_real& a, const Exact_real& b) {
    if (a.form_ == Form::rational && b.form_ == Form::rational) return Exact_real(a.q_ - b.q_);
    if (b.is_zero_rational()) return a;
    if (a.same_root(b)) return root_multiple(a.q_ - b.q_, a.r_, true);
    if (const std::optional<Rational> s = a.root_ratio(b)) return root_multiple(a.q_ * *s - b.q_, b.r_, true);
    return operation(Node::Op::subtract, a, b);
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
    return operation(Node::Op::multiply, a, b);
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
    return operation(Node::Op::divide, a, b);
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
  /// a CORE expression given by a user (the `Expression` constructor) whose
  /// sign is decided by CORE's root bounds; beyond it a sign that intervals do
  /// not decide throws `Exact_computation_limit`.
  static constexpr long max_certified_degree_bound = 1L << 48;

  /// The sign. \throws Exact_computation_limit when neither intervals up to
  /// 32768 bits nor the elimination within its budget decide it (see the class).
  Sign sign() const {
    if (form_ == Form::expression) return decided_sign(*node_);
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
    if (a.node() == b.node()) return EQUAL;
    return Comparison_result(decided_sign(*internal::exact_dag::operation(Node::Op::subtract, a.node(), b.node())));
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
  /// units in the last place for roots, within one for expressions (0 for an
  /// expression equal to zero).
  double to_double() const {
    switch (form_) {
      case Form::rational: return rounded(q_, MPFR_RNDN);
      case Form::root_of_rational: return rounded(q_, MPFR_RNDN) * std::sqrt(rounded(r_, MPFR_RNDN));
      default: return approximation(*node_);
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
      default: {
        const internal::exact_dag::Double_interval& i = node_->approx;
        if (i.sup() - i.inf() <= 1e-12 * (std::max)(std::abs(i.inf()), std::abs(i.sup()))) return {i.inf(), i.sup()};
        const internal::exact_dag::Bigfloat_interval& f = internal::exact_dag::refine(*node_, 128);
        return {(std::max)(i.inf(), mpfr_get_d(f.lo(), MPFR_RNDD)), (std::min)(i.sup(), mpfr_get_d(f.hi(), MPFR_RNDU))};
      }
    }
  }

  friend std::ostream& operator<<(std::ostream& os, const Exact_real& x) {
    switch (x.form_) {
      case Form::rational: return os << x.q_;
      case Form::root_of_rational: return os << x.q_ << "*sqrt(" << x.r_ << ")";
      default: return os << x.to_double();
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

  // CORE's sign of e (an expression with a user's CORE leaf), unless it would rest on a root bound
  // computed from a degree bound past max_certified_degree_bound. Why: the bounds are products over
  // the expression's square roots in CORE's extLong; past 2^62 they overflow to not-a-number and
  // CORE's answer is no longer certain.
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

  using Node = internal::exact_dag::Node;

  // The node of the value: the expression's, or a leaf made once for the simple forms.
  const internal::exact_dag::Node_ptr& node() const {
    if (!node_)
      node_ = form_ == Form::rational ? internal::exact_dag::rational_leaf(q_) : internal::exact_dag::root_leaf(q_, r_);
    return node_;
  }

  // The value of a node, in its simple form where it is a leaf.
  static Exact_real of_node(const internal::exact_dag::Node_ptr& n) {
    Exact_real x;
    if (n->op == Node::Op::rational) {
      x.q_ = n->q;
    } else if (n->op == Node::Op::root) {
      x.form_ = Form::root_of_rational;
      x.q_ = n->q;
      x.r_ = n->r;
    } else {
      x.form_ = Form::expression;
    }
    x.node_ = n;
    return x;
  }

  static Exact_real operation(Node::Op op, const Exact_real& a, const Exact_real& b) {
    return of_node(internal::exact_dag::operation(op, a.node(), b.node()));
  }

  // The sign, staged from cheap to costly (see the class), and kept in the node.
  static Sign decided_sign(const Node& n) {
    if (n.known_sign == 2) n.known_sign = static_cast<signed char>(uncached_sign(n));
    return Sign(n.known_sign);
  }
  static Sign uncached_sign(const Node& n) {
    using namespace internal::exact_dag;
    if (const std::optional<Sign> s = sign_of(n.approx)) return *s;
    if (const std::optional<Sign> s = refine(n, 128).sign()) return *s;
    if (n.has_core_leaf) return certified_sign(to_core(n));
    // Past 128 bits, nearly always an exact tie (a point on an edge, cocircular vertices).
    if (const std::optional<Sign> s = eliminated_sign(n)) return *s;
    for (const mpfr_prec_t precision : {512, 2048, 8192, 32768})
      if (const std::optional<Sign> s = refine(n, precision).sign()) return *s;
    throw Exact_computation_limit(
        "Exact_real: an exact sign that intervals of 32768 bits do not decide and whose elimination of square roots "
        "passes its budget; a tie or near-tie of lengths measured across many faces of a curved input");
  }

  // A double within one unit in the last place: the interval of doubles where it is that tight, else
  // MPFR intervals at growing precision (an exact zero, which no interval isolates, through its sign).
  static double approximation(const Node& n) {
    using namespace internal::exact_dag;
    if (n.approx.inf() == n.approx.sup()) return n.approx.inf();
    if (std::nextafter(n.approx.inf(), n.approx.sup()) == n.approx.sup() && n.approx.inf() > 0) return n.approx.sup();
    for (const mpfr_prec_t precision : {128, 512, 2048})
      if (refine(n, precision).is_tight() && mpfr_regular_p(n.fine->lo())) return mpfr_get_d(n.fine->lo(), MPFR_RNDN);
    if (decided_sign(n) == ZERO) return 0;
    for (const mpfr_prec_t precision : {8192, 32768})
      if (refine(n, precision).is_tight()) break;
    return mpfr_get_d(n.fine->lo(), MPFR_RNDN);
  }

  template <std::integral I>
  static Rational integer_rational(I i) {
    if constexpr (std::is_signed_v<I>) return Rational(static_cast<long>(i));
    else return Rational(static_cast<unsigned long>(i));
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
  Rational q_;  // rational: the value; root_of_rational: the coefficient c (non-zero)
  Rational r_;  // root_of_rational: the radicand r (positive, not a rational square)
  mutable internal::exact_dag::Node_ptr node_;  // the value, for expressions; a cache for the other forms
  mutable std::optional<std::pair<double, double>> square_interval_;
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
