// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_EXACT_REAL_ELIMINATION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_TRAITS_EXACT_REAL_ELIMINATION_H

// The exact sign of an expression DAG (exact_real_dag.h) that intervals did
// not decide, by elimination of its square roots, with no root bound.
//
// Every square root is a symbol t >= 0. The root of a rational n / d is
// sqrt(n d) / d, and sqrt(n d) a product of roots of a basis of pairwise
// coprime integers, none a square (Symbol_table); the root of an expression
// N / D is sqrt(N D) / |D|, a symbol whose square is the polynomial N D. A
// value is a fraction of polynomials, multilinear in the symbols (t^2 is
// replaced by its square). The sign of P = A + B t, t the last root of a
// polynomial in P, follows from the signs of A and B and, when they differ,
// of A^2 - B^2 t^2, which has one such root less: sign(A + B t) =
// sign(A) sign(A^2 - B^2 t^2) since A - B t then has the sign of A. Over the
// basis a polynomial is zero iff it has no term, and else intervals at growing
// precision find its sign. Why: the square roots of the inputs of a curved
// surface are many (one per face a length crosses) and unrelated, so that the
// root bounds of a tie are astronomically small (CORE's overflow past about 62
// roots) while their elimination is a few polynomial products. The work is
// bounded (`elimination_budget` terms per sign); past it the caller goes on
// with intervals and finally refuses the sign.

#include <CGAL/Intrinsic_triangulations/internal/Traits/exact_real_dag.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {
namespace exact_dag {

// A monomial: distinct symbols, increasing. Below `deep_symbol` a symbol is the square root of an
// element of the basis of radicands; from it on, the root of a polynomial.
using Monomial = std::vector<std::uint32_t>;
using Polynomial = std::map<Monomial, Rational>;
constexpr std::uint32_t deep_symbol = std::uint32_t(1) << 31;

struct Fraction {
  Polynomial numerator, denominator;
};

// Terms made per sign, at most.
constexpr std::size_t elimination_budget = std::size_t(1) << 18;

struct Elimination_budget_exceeded {};
struct Basis_refined {};  // the numbering changed under a computation: start it again

struct Root_of_polynomial {
  Polynomial square;
  mutable std::unique_ptr<Bigfloat_interval> value;
};

struct Rational_less {
  bool operator()(const Rational& a, const Rational& b) const { return mpq_cmp(a.get_mp(), b.get_mp()) < 0; }
};

// The symbols. The radicands of roots of integers are written over a basis of pairwise coprime
// integers > 1, none a square: then the products of their roots over distinct subsets are linearly
// independent over the rationals (a product of pairwise coprime non-squares is not a square), so a
// polynomial in them is zero iff all its coefficients are.
struct Symbol_table {
  std::vector<Rational> basis;
  mutable std::vector<std::unique_ptr<Bigfloat_interval>> basis_roots;
  std::map<Rational, std::pair<Rational, Monomial>, Rational_less> decompositions;  // m = k^2 prod(monomial)
  std::vector<Root_of_polynomial> deep;
  unsigned epoch = 1;
  std::size_t budget_left = elimination_budget;
};

inline Symbol_table& symbol_table() {
  // Never destroyed: GMP numbers that may outlive other statics at exit.
  thread_local auto* table = new Symbol_table();
  return *table;
}

inline bool is_zero(const Rational& q) { return mpq_sgn(q.get_mp()) == 0; }
inline bool is_one(const Rational& q) { return mpq_cmp_ui(q.get_mp(), 1, 1) == 0; }

// Every term made counts against the budget.
inline void charge(std::size_t terms) {
  Symbol_table& table = symbol_table();
  if (table.budget_left < terms) throw Elimination_budget_exceeded();
  table.budget_left -= terms;
}

inline Polynomial constant(const Rational& q) {
  Polynomial p;
  if (!is_zero(q)) p.emplace(Monomial{}, q);
  return p;
}
inline const Rational* as_constant(const Polynomial& p) {
  static const Rational zero(0);
  if (p.empty()) return &zero;
  return (p.size() == 1 && p.begin()->first.empty()) ? &p.begin()->second : nullptr;
}

inline void add_term(Polynomial& p, const Monomial& m, const Rational& c) {
  if (is_zero(c)) return;
  auto [it, inserted] = p.emplace(m, c);
  if (!inserted) {
    it->second += c;
    if (is_zero(it->second)) p.erase(it);
  }
}
inline Polynomial linear_combination(const Polynomial& a, const Polynomial& b, const Rational& b_factor) {
  charge(a.size() + b.size());
  Polynomial r = a;
  for (const auto& [m, c] : b) add_term(r, m, c * b_factor);
  return r;
}
inline Polynomial scaled(const Polynomial& a, const Rational& f) {
  Polynomial r;
  if (is_zero(f)) return r;
  if (is_one(f)) return a;
  charge(a.size());
  for (const auto& [m, c] : a) r.emplace(m, c * f);
  return r;
}

Polynomial product(const Polynomial& a, const Polynomial& b);

// c m n, a symbol common to m and n replaced by its square, added to `out`.
inline void add_product_of_terms(Polynomial& out, const Monomial& m, const Monomial& n, Rational c) {
  charge(1);
  const Symbol_table& table = symbol_table();
  Monomial rest;
  Polynomial factor;  // the squares of common roots of polynomials
  std::size_t i = 0, j = 0;
  while (i < m.size() || j < n.size()) {
    if (j == n.size() || (i < m.size() && m[i] < n[j])) {
      rest.push_back(m[i++]);
    } else if (i == m.size() || n[j] < m[i]) {
      rest.push_back(n[j++]);
    } else {
      const std::uint32_t s = m[i];
      if (s < deep_symbol) {
        c *= table.basis[s];
      } else {
        const Polynomial& square = table.deep[s - deep_symbol].square;
        factor = factor.empty() ? square : product(factor, square);
      }
      ++i, ++j;
    }
  }
  if (factor.empty()) {
    add_term(out, rest, c);
    return;
  }
  Polynomial rest_term;
  rest_term.emplace(rest, c);
  for (const auto& [mm, cc] : product(rest_term, factor)) add_term(out, mm, cc);
}

inline Polynomial product(const Polynomial& a, const Polynomial& b) {
  Polynomial out;
  if (const Rational* k = as_constant(a)) return scaled(b, *k);
  if (const Rational* k = as_constant(b)) return scaled(a, *k);
  for (const auto& [m, c] : a)
    for (const auto& [n, d] : b) add_product_of_terms(out, m, n, c * d);
  return out;
}

inline Rational integer(mpz_srcptr z) {
  Rational r;
  mpz_set(mpq_numref(r.get_mp()), z);
  return r;
}

// Pairwise coprime integers > 1, none a square, of which every integer of the list is a product of
// powers (factor refinement, one integer at a time: one sharing a factor g with an element b
// replaces it by g, b / g and itself / g, each inserted again).
inline std::vector<Rational> coprime_basis(const std::vector<Rational>& list) {
  std::vector<Rational> basis;
  std::set<Rational, Rational_less> distinct(list.begin(), list.end());
  mpz_t g;
  mpz_init(g);
  for (const Rational& x : distinct) {
    std::vector<Rational> work{x};
    while (!work.empty()) {
      const Rational y = work.back();
      work.pop_back();
      mpz_srcptr yz = mpq_numref(y.get_mp());
      if (mpz_cmp_ui(yz, 1) <= 0) continue;
      bool shared = false;
      for (std::size_t j = 0; j < basis.size() && !shared; ++j) {
        mpz_srcptr bz = mpq_numref(basis[j].get_mp());
        mpz_gcd(g, yz, bz);
        if (mpz_cmp_ui(g, 1) == 0) continue;
        shared = true;
        Rational b_rest, y_rest;
        mpz_divexact(mpq_numref(b_rest.get_mp()), bz, g);
        mpz_divexact(mpq_numref(y_rest.get_mp()), yz, g);
        basis[j] = basis.back();
        basis.pop_back();
        work.push_back(integer(g));
        work.push_back(b_rest);
        work.push_back(y_rest);
      }
      if (!shared) basis.push_back(y);
    }
  }
  for (Rational& b : basis)  // a square's root is coprime to the others too
    while (mpz_perfect_square_p(mpq_numref(b.get_mp()))) mpz_sqrt(mpq_numref(b.get_mp()), mpq_numref(b.get_mp()));
  mpz_clear(g);
  return basis;
}

// The integer m > 0 as k^2 times the product of the basis elements of a monomial. A factor of m that
// the basis does not have joins it; a factor that splits a basis element refines the basis, which
// renumbers every symbol (throws Basis_refined after the refinement).
inline const std::pair<Rational, Monomial>& decomposition(const Rational& m) {
  Symbol_table& table = symbol_table();
  if (auto it = table.decompositions.find(m); it != table.decompositions.end()) return it->second;
  mpz_t rest, g;
  mpz_init_set(rest, mpq_numref(m.get_mp()));
  mpz_init(g);
  std::vector<unsigned> exponent(table.basis.size(), 0);
  bool split = false;
  for (std::size_t j = 0; j < table.basis.size() && !split && mpz_cmp_ui(rest, 1) > 0; ++j) {
    mpz_srcptr b = mpq_numref(table.basis[j].get_mp());
    while (mpz_divisible_p(rest, b)) {
      mpz_divexact(rest, rest, b);
      ++exponent[j];
    }
    mpz_gcd(g, rest, b);
    split = mpz_cmp_ui(g, 1) != 0;
  }
  if (split) {
    mpz_clears(rest, g, nullptr);
    std::vector<Rational> list = table.basis;
    list.push_back(m);
    table.basis = coprime_basis(list);
    table.basis_roots.clear();
    table.decompositions.clear();
    table.deep.clear();
    ++table.epoch;
    throw Basis_refined();
  }
  if (mpz_cmp_ui(rest, 1) > 0) {  // coprime to the basis: its square-free-ish part joins it
    Rational r = integer(rest);
    unsigned e = 1;
    while (mpz_perfect_square_p(mpq_numref(r.get_mp()))) {
      mpz_sqrt(mpq_numref(r.get_mp()), mpq_numref(r.get_mp()));
      e *= 2;
    }
    table.basis.push_back(r);
    exponent.push_back(e);
  }
  mpz_clears(rest, g, nullptr);
  Rational k(1);
  Monomial monomial;
  for (std::uint32_t j = 0; j < exponent.size(); ++j) {
    for (unsigned t = 0; t < exponent[j] / 2; ++t) k *= table.basis[j];
    if (exponent[j] % 2 == 1) monomial.push_back(j);
  }
  return table.decompositions.emplace(m, std::make_pair(k, std::move(monomial))).first->second;
}

// c sqrt(q) for rationals c and q >= 0: (c / d) sqrt(n d) for q = n / d.
inline Polynomial root_of_rational(const Rational& c, const Rational& q) {
  if (is_zero(q) || is_zero(c)) return {};
  Rational m, d;
  mpz_mul(mpq_numref(m.get_mp()), mpq_numref(q.get_mp()), mpq_denref(q.get_mp()));
  mpz_set(mpq_numref(d.get_mp()), mpq_denref(q.get_mp()));
  const auto& [k, monomial] = decomposition(m);
  Polynomial p;
  p.emplace(monomial, c * k / d);
  return p;
}

inline const Bigfloat_interval& symbol_value(std::uint32_t s, mpfr_prec_t precision);

// The polynomial evaluated in intervals at `precision` bits.
inline void evaluate(Bigfloat_interval& out, const Polynomial& p, mpfr_prec_t precision) {
  mpfr_set_zero(out.lo(), 1);
  mpfr_set_zero(out.hi(), 1);
  Bigfloat_interval term(precision), factor(precision);
  for (const auto& [m, c] : p) {
    term.set(c);
    for (const std::uint32_t s : m) {
      multiply(factor, term, symbol_value(s, precision));
      mpfr_set(term.lo(), factor.lo(), MPFR_RNDD);
      mpfr_set(term.hi(), factor.hi(), MPFR_RNDU);
    }
    add(out, out, term);
  }
}

inline const Bigfloat_interval& symbol_value(std::uint32_t s, mpfr_prec_t precision) {
  const Symbol_table& table = symbol_table();
  std::unique_ptr<Bigfloat_interval>* slot;
  if (s < deep_symbol) {
    if (table.basis_roots.size() < table.basis.size()) table.basis_roots.resize(table.basis.size());
    slot = &table.basis_roots[s];
  } else {
    slot = &table.deep[s - deep_symbol].value;
  }
  if (!*slot || (*slot)->precision() < precision) {
    auto v = std::make_unique<Bigfloat_interval>(precision);
    if (s < deep_symbol) v->set(table.basis[s]);
    else evaluate(*v, table.deep[s - deep_symbol].square, precision);
    square_root(*v, *v);
    *slot = std::move(v);
  }
  return **slot;
}

// The sign of a non-zero polynomial by intervals at growing precision (which ends: it is not zero).
inline Sign sign_of_nonzero_polynomial(const Polynomial& p) {
  for (mpfr_prec_t precision = 512; precision <= (mpfr_prec_t(1) << 20); precision *= 4) {
    charge(p.size() * std::size_t(precision / 512));
    Bigfloat_interval v(precision);
    evaluate(v, p, precision);
    if (const std::optional<Sign> s = v.sign()) return *s;
  }
  throw Elimination_budget_exceeded();
}

// The exact sign of p, intervals first. The roots of polynomials are eliminated one by one, the last
// first; a polynomial in roots of basis elements only is zero iff it has no term.
inline Sign sign_of_polynomial(const Polynomial& p) {
  if (const Rational* k = as_constant(p)) return Sign(mpq_sgn(k->get_mp()));
  {
    Bigfloat_interval v(160);
    evaluate(v, p, 160);
    if (const std::optional<Sign> s = v.sign()) return *s;
  }
  std::uint32_t t = 0;
  for (const auto& [m, c] : p)
    if (!m.empty()) t = (std::max)(t, m.back());
  if (t < deep_symbol) return sign_of_nonzero_polynomial(p);
  Polynomial a, b;  // p = a + b t
  for (const auto& [m, c] : p) {
    if (!m.empty() && m.back() == t) b.emplace(Monomial(m.begin(), m.end() - 1), c);
    else a.emplace(m, c);
  }
  const Sign sb = sign_of_polynomial(b);
  const Sign sa = sign_of_polynomial(a);
  if (sb == ZERO) return sa;
  const Polynomial& square = symbol_table().deep[t - deep_symbol].square;
  if (sign_of_polynomial(square) == ZERO) return sa;  // t = 0
  if (sa == ZERO) return sb;
  if (sa == sb) return sa;
  const Polynomial difference = linear_combination(product(a, a), product(product(b, b), square), Rational(-1));
  return Sign(int(sa) * int(sign_of_polynomial(difference)));
}

inline Fraction normalized(Polynomial numerator, Polynomial denominator) {
  if (const Rational* k = as_constant(denominator)) {
    if (is_one(*k)) return Fraction{std::move(numerator), std::move(denominator)};
    const Rational inverse = Rational(1) / *k;
    return Fraction{scaled(numerator, inverse), constant(Rational(1))};
  }
  return Fraction{std::move(numerator), std::move(denominator)};
}

inline bool same_polynomial(const Polynomial& a, const Polynomial& b) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
    if (i->first != j->first || mpq_equal(i->second.get_mp(), j->second.get_mp()) == 0) return false;
  return true;
}

inline Fraction fraction_of_operation(const Node& n, const Fraction* x, const Fraction* y) {
  switch (n.op) {
    case Node::Op::rational: return Fraction{constant(n.q), constant(Rational(1))};
    case Node::Op::root: return Fraction{root_of_rational(n.q, n.r), constant(Rational(1))};
    case Node::Op::add:
    case Node::Op::subtract: {
      const Rational f(n.op == Node::Op::add ? 1 : -1);
      if (same_polynomial(x->denominator, y->denominator))
        return Fraction{linear_combination(x->numerator, y->numerator, f), x->denominator};
      return normalized(linear_combination(product(x->numerator, y->denominator),
                                           product(y->numerator, x->denominator), f),
                        product(x->denominator, y->denominator));
    }
    case Node::Op::multiply:
      return normalized(product(x->numerator, y->numerator), product(x->denominator, y->denominator));
    case Node::Op::divide:
      return normalized(product(x->numerator, y->denominator), product(x->denominator, y->numerator));
    case Node::Op::negate: return Fraction{scaled(x->numerator, Rational(-1)), x->denominator};
    case Node::Op::sqrt: {
      // sqrt(N / D) = sqrt(N D) / |D|.
      const Polynomial square = product(x->numerator, x->denominator);
      const Sign sd = sign_of_polynomial(x->denominator);
      if (const Rational* k = as_constant(square))
        return normalized(root_of_rational(Rational(int(sd)), *k), x->denominator);
      Symbol_table& table = symbol_table();
      const auto id = deep_symbol + static_cast<std::uint32_t>(table.deep.size());
      table.deep.push_back(Root_of_polynomial{square, nullptr});
      Polynomial root;
      root.emplace(Monomial{id}, Rational(int(sd)));
      return normalized(std::move(root), x->denominator);
    }
    case Node::Op::core: break;
  }
  throw Elimination_budget_exceeded();  // a CORE leaf: not handled here
}

// The node as a fraction of polynomials, cached in the nodes (for the table's epoch).
inline const Fraction& fraction_of(const Node& root) {
  const unsigned epoch = symbol_table().epoch;
  visit_operands_first(
      root, [&](const Node& n) { return n.fraction && n.fraction_epoch == epoch; },
      [&](const Node& n) {
        n.fraction = std::make_shared<const Fraction>(
            fraction_of_operation(n, n.a ? n.a->fraction.get() : nullptr, n.b ? n.b->fraction.get() : nullptr));
        n.fraction_epoch = epoch;
      });
  return *root.fraction;
}

// A numbering of its own for the sign of `root`: the basis of the radicands of its root leaves, made
// before any polynomial. Why not one basis for every sign: the refinement costs gcds with every
// element, and the roots of a curved input's lengths are many.
inline void prepare_basis(const Node& root) {
  Symbol_table& table = symbol_table();
  table.basis.clear();
  table.basis_roots.clear();
  table.decompositions.clear();
  table.deep.clear();
  ++table.epoch;
  std::vector<Rational> radicands;
  std::unordered_set<const Node*> seen;
  std::vector<const Node*> stack{&root};
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second) continue;
    if (n->op == Node::Op::root) {
      Rational m;
      mpz_mul(mpq_numref(m.get_mp()), mpq_numref(n->r.get_mp()), mpq_denref(n->r.get_mp()));
      radicands.push_back(m);
    }
    if (n->a) stack.push_back(n->a.get());
    if (n->b) stack.push_back(n->b.get());
  }
  table.basis = coprime_basis(radicands);
}

// The exact sign of the node, or nothing when the elimination passes its budget or meets a CORE leaf.
inline std::optional<Sign> eliminated_sign(const Node& n) {
  if (n.has_core_leaf) return std::nullopt;
  Symbol_table& table = symbol_table();
  table.budget_left = elimination_budget;
  prepare_basis(n);
  for (int attempt = 0; attempt < 8; ++attempt) {
    try {
      const Fraction& f = fraction_of(n);
      return Sign(int(sign_of_polynomial(f.numerator)) * int(sign_of_polynomial(f.denominator)));
    } catch (const Basis_refined&) {
      continue;  // a radicand made on the way (the root of a rational expression) refined the basis
    } catch (const Elimination_budget_exceeded&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

} // namespace exact_dag
} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
