// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_EXACT_REAL_DAG_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_EXACT_REAL_DAG_H

// The expression DAG behind Exact_real's expression form: leaves (rationals,
// rational multiples of roots of rationals, CORE expressions given by a user),
// the field operations and square roots; every node carries an interval of
// doubles computed when it is made, and on demand an MPFR interval at a
// precision that grows until a sign is decided. Exact ties are decided by
// exact_real_elimination.h, without root bounds.

#include <CGAL/CORE_Expr.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/enum.h>

#include <gmp.h>
#include <mpfr.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {
namespace exact_dag {

using Rational = CORE::BigRat;
using Double_interval = Interval_nt<true>;

// A closed interval [lo, hi] of MPFR numbers at one precision; infinite ends for "unknown".
class Bigfloat_interval {
public:
  explicit Bigfloat_interval(mpfr_prec_t precision) {
    mpfr_init2(lo_, precision);
    mpfr_init2(hi_, precision);
    set_whole();
  }
  ~Bigfloat_interval() {
    mpfr_clear(lo_);
    mpfr_clear(hi_);
  }
  Bigfloat_interval(const Bigfloat_interval&) = delete;
  Bigfloat_interval& operator=(const Bigfloat_interval&) = delete;

  mpfr_ptr lo() { return lo_; }
  mpfr_ptr hi() { return hi_; }
  mpfr_srcptr lo() const { return lo_; }
  mpfr_srcptr hi() const { return hi_; }
  mpfr_prec_t precision() const { return mpfr_get_prec(lo_); }

  void set_whole() {
    mpfr_set_inf(lo_, -1);
    mpfr_set_inf(hi_, 1);
  }
  // A NaN end (inf - inf, 0 * inf) means nothing is known.
  void repair() {
    if (mpfr_nan_p(lo_) || mpfr_nan_p(hi_)) set_whole();
  }
  void set(const Rational& q) {
    mpfr_set_q(lo_, q.get_mp(), MPFR_RNDD);
    mpfr_set_q(hi_, q.get_mp(), MPFR_RNDU);
  }
  // The sign, when the interval decides it.
  std::optional<Sign> sign() const {
    if (mpfr_sgn(lo_) > 0) return POSITIVE;
    if (mpfr_sgn(hi_) < 0) return NEGATIVE;
    if (mpfr_zero_p(lo_) && mpfr_zero_p(hi_)) return ZERO;
    return std::nullopt;
  }
  // Whether both ends round to the same double.
  bool is_tight() const {
    return mpfr_number_p(lo_) && mpfr_number_p(hi_) && mpfr_get_d(lo_, MPFR_RNDN) == mpfr_get_d(hi_, MPFR_RNDN);
  }

private:
  mpfr_t lo_, hi_;
};

inline void add(Bigfloat_interval& r, const Bigfloat_interval& a, const Bigfloat_interval& b) {
  mpfr_add(r.lo(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_add(r.hi(), a.hi(), b.hi(), MPFR_RNDU);
  r.repair();
}
inline void subtract(Bigfloat_interval& r, const Bigfloat_interval& a, const Bigfloat_interval& b) {
  mpfr_sub(r.lo(), a.lo(), b.hi(), MPFR_RNDD);
  mpfr_sub(r.hi(), a.hi(), b.lo(), MPFR_RNDU);
  r.repair();
}
inline void negate(Bigfloat_interval& r, const Bigfloat_interval& a) {
  mpfr_neg(r.lo(), a.hi(), MPFR_RNDD);
  mpfr_neg(r.hi(), a.lo(), MPFR_RNDU);
}
// The extremes of the four combinations of ends, rounded outwards: products, and quotients by an
// interval without zero.
template <class Operation>
void combine_ends(Bigfloat_interval& r, const Bigfloat_interval& a, const Bigfloat_interval& b, Operation op) {
  mpfr_t t;
  mpfr_init2(t, r.precision());
  mpfr_srcptr as[2] = {a.lo(), a.hi()}, bs[2] = {b.lo(), b.hi()};
  bool first = true, nan = false;
  Bigfloat_interval out(r.precision());
  for (mpfr_srcptr x : as)
    for (mpfr_srcptr y : bs) {
      op(t, x, y, MPFR_RNDD);
      nan = nan || mpfr_nan_p(t);
      if (first || mpfr_less_p(t, out.lo())) mpfr_set(out.lo(), t, MPFR_RNDD);
      op(t, x, y, MPFR_RNDU);
      nan = nan || mpfr_nan_p(t);
      if (first || mpfr_greater_p(t, out.hi())) mpfr_set(out.hi(), t, MPFR_RNDU);
      first = false;
    }
  mpfr_clear(t);
  if (nan) {
    r.set_whole();
    return;
  }
  mpfr_set(r.lo(), out.lo(), MPFR_RNDD);
  mpfr_set(r.hi(), out.hi(), MPFR_RNDU);
}
inline void multiply(Bigfloat_interval& r, const Bigfloat_interval& a, const Bigfloat_interval& b) {
  combine_ends(r, a, b, [](mpfr_ptr t, mpfr_srcptr x, mpfr_srcptr y, mpfr_rnd_t m) { mpfr_mul(t, x, y, m); });
}
inline void divide(Bigfloat_interval& r, const Bigfloat_interval& a, const Bigfloat_interval& b) {
  if (!(mpfr_sgn(b.lo()) > 0 || mpfr_sgn(b.hi()) < 0)) {
    r.set_whole();
    return;
  }
  combine_ends(r, a, b, [](mpfr_ptr t, mpfr_srcptr x, mpfr_srcptr y, mpfr_rnd_t m) { mpfr_div(t, x, y, m); });
}
// The square root of the non-negative part (a radicand is non-negative by precondition).
inline void square_root(Bigfloat_interval& r, const Bigfloat_interval& a) {
  if (mpfr_sgn(a.lo()) > 0) mpfr_sqrt(r.lo(), a.lo(), MPFR_RNDD);
  else mpfr_set_zero(r.lo(), 1);
  if (mpfr_sgn(a.hi()) > 0) mpfr_sqrt(r.hi(), a.hi(), MPFR_RNDU);
  else mpfr_set_zero(r.hi(), 1);
  r.repair();
}
// c sqrt(s) for rationals c and s > 0.
inline void root_multiple(Bigfloat_interval& r, const Rational& c, const Rational& s) {
  Bigfloat_interval root(r.precision()), coefficient(r.precision());
  root.set(s);
  square_root(root, root);
  coefficient.set(c);
  multiply(r, coefficient, root);
}

struct Fraction;  // exact_real_elimination.h

// One node. Leaves own their rationals; inner nodes share their operands.
struct Node {
  enum class Op : unsigned char { rational, root, core, add, subtract, multiply, divide, negate, sqrt };

  Op op = Op::rational;
  unsigned char depth = 0;  // nesting of square roots
  std::shared_ptr<const Node> a, b;
  Rational q, r;  // rational: q; root: q sqrt(r)
  std::optional<CORE::Expr> core;
  Double_interval approx;

  mutable signed char known_sign = 2;  // 2: not yet decided
  mutable std::unique_ptr<Bigfloat_interval> fine;  // the tightest interval computed so far
  mutable std::shared_ptr<const Fraction> fraction;  // exact form, exact_real_elimination.h
  mutable unsigned fraction_epoch = 0;
  bool has_core_leaf = false;
};

using Node_ptr = std::shared_ptr<const Node>;

inline Double_interval interval_of(const Rational& q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mp(), MPFR_RNDD);
  const double lo = mpfr_get_d(x, MPFR_RNDD);
  mpfr_set_q(x, q.get_mp(), MPFR_RNDU);
  const double hi = mpfr_get_d(x, MPFR_RNDU);
  mpfr_clear(x);
  return Double_interval(lo, hi);
}

inline Double_interval sqrt_of_interval(const Double_interval& x) {
  return CGAL::sqrt(Double_interval((std::max)(0.0, x.inf()), (std::max)(0.0, x.sup())));
}

inline Node_ptr rational_leaf(const Rational& q) {
  auto n = std::make_shared<Node>();
  n->op = Node::Op::rational;
  n->q = q;
  n->approx = interval_of(q);
  return n;
}
inline Node_ptr root_leaf(const Rational& c, const Rational& r) {
  auto n = std::make_shared<Node>();
  n->op = Node::Op::root;
  n->depth = 1;
  n->q = c;
  n->r = r;
  n->approx = interval_of(c) * sqrt_of_interval(interval_of(r));
  return n;
}
inline Node_ptr core_leaf(const CORE::Expr& e, int depth) {
  auto n = std::make_shared<Node>();
  n->op = Node::Op::core;
  n->depth = static_cast<unsigned char>(std::clamp(depth, 0, 255));
  n->core = e;
  const std::pair<double, double> i = CGAL::to_interval(e);
  n->approx = Double_interval(i.first, i.second);
  n->has_core_leaf = true;
  return n;
}

inline Node_ptr operation(Node::Op op, Node_ptr a, Node_ptr b = nullptr) {
  auto n = std::make_shared<Node>();
  n->op = op;
  n->depth = (std::max)(a->depth, b ? b->depth : static_cast<unsigned char>(0));
  n->has_core_leaf = a->has_core_leaf || (b && b->has_core_leaf);
  switch (op) {
    case Node::Op::add: n->approx = a->approx + b->approx; break;
    case Node::Op::subtract: n->approx = a->approx - b->approx; break;
    case Node::Op::multiply: n->approx = a->approx * b->approx; break;
    case Node::Op::divide:
      n->approx = (b->approx.inf() > 0 || b->approx.sup() < 0) ? a->approx / b->approx : Double_interval::largest();
      break;
    case Node::Op::negate: n->approx = -a->approx; break;
    case Node::Op::sqrt:
      n->approx = sqrt_of_interval(a->approx);
      n->depth = static_cast<unsigned char>((std::min)(a->depth + 1, 255));
      break;
    default: break;
  }
  if (!(n->approx.inf() <= n->approx.sup())) n->approx = Double_interval::largest();  // NaN ends
  n->a = std::move(a);
  n->b = std::move(b);
  return n;
}

inline std::optional<Sign> sign_of(const Double_interval& i) {
  if (i.inf() > 0) return POSITIVE;
  if (i.sup() < 0) return NEGATIVE;
  if (i.inf() == 0 && i.sup() == 0) return ZERO;
  return std::nullopt;
}

// Visits the nodes below `root` that `is_done` does not accept, operands first, each once per walk
// that `visit` makes done. Iterative: expressions measured across many faces are long chains.
template <class Is_done, class Visit>
void visit_operands_first(const Node& root, Is_done is_done, Visit visit) {
  std::vector<std::pair<const Node*, bool>> stack{{&root, false}};
  while (!stack.empty()) {
    auto [n, operands_done] = stack.back();
    if (is_done(*n)) {
      stack.pop_back();
      continue;
    }
    if (!operands_done && (n->a || n->b)) {
      stack.back().second = true;
      if (n->a) stack.push_back({n->a.get(), false});
      if (n->b) stack.push_back({n->b.get(), false});
      continue;
    }
    stack.pop_back();
    visit(*n);
  }
}

// The node's MPFR interval at `precision` bits at least (cached: a tighter one is kept).
inline const Bigfloat_interval& refine(const Node& root, mpfr_prec_t precision) {
  visit_operands_first(
      root, [&](const Node& n) { return n.fine && n.fine->precision() >= precision; },
      [&](const Node& n) {
        auto out = std::make_unique<Bigfloat_interval>(precision);
        switch (n.op) {
          case Node::Op::rational: out->set(n.q); break;
          case Node::Op::root: root_multiple(*out, n.q, n.r); break;
          case Node::Op::core:  // a user's CORE expression: its interval of doubles, not refined
            mpfr_set_d(out->lo(), n.approx.inf(), MPFR_RNDD);
            mpfr_set_d(out->hi(), n.approx.sup(), MPFR_RNDU);
            break;
          case Node::Op::add: add(*out, *n.a->fine, *n.b->fine); break;
          case Node::Op::subtract: subtract(*out, *n.a->fine, *n.b->fine); break;
          case Node::Op::multiply: multiply(*out, *n.a->fine, *n.b->fine); break;
          case Node::Op::divide: divide(*out, *n.a->fine, *n.b->fine); break;
          case Node::Op::negate: negate(*out, *n.a->fine); break;
          case Node::Op::sqrt: square_root(*out, *n.a->fine); break;
        }
        n.fine = std::move(out);
      });
  return *root.fine;
}

// The value as a CORE expression (one CORE node per DAG node, shared as in the DAG).
inline CORE::Expr to_core(const Node& root) {
  std::unordered_map<const Node*, CORE::Expr> done;
  visit_operands_first(
      root, [&](const Node& n) { return done.count(&n) != 0; },
      [&](const Node& n) {
        const auto operand = [&](const Node_ptr& x) -> const CORE::Expr& { return done.at(x.get()); };
        CORE::Expr e;
        switch (n.op) {
          case Node::Op::rational: e = CORE::Expr(n.q); break;
          case Node::Op::root: e = CORE::Expr(n.q) * CORE::sqrt(CORE::Expr(n.r)); break;
          case Node::Op::core: e = *n.core; break;
          case Node::Op::add: e = operand(n.a) + operand(n.b); break;
          case Node::Op::subtract: e = operand(n.a) - operand(n.b); break;
          case Node::Op::multiply: e = operand(n.a) * operand(n.b); break;
          case Node::Op::divide: e = operand(n.a) / operand(n.b); break;
          case Node::Op::negate: e = -operand(n.a); break;
          case Node::Op::sqrt: e = CORE::sqrt(operand(n.a)); break;
        }
        done.emplace(&n, e);
      });
  return done.at(&root);
}

} // namespace exact_dag
} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
