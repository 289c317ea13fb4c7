// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Exact_real, the exact traits' length type: its arithmetic is exact (checked
// against CORE::Expr and against rationals), it keeps the simple forms where
// the result has one, and the exact traits built on it take exact input
// coordinates without rounding, keep every flip of a flat input rational, and
// agree with CORE::Expr lengths on every decision.

#include <CGAL/Intrinsic_triangulations/Exact_real.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
using R = IT::Exact_real;
using Form = R::Form;
using E = CORE::Expr;

namespace {

R rational(long n, long d = 1) { return R(R::Rational(n) / R::Rational(d)); }

// The same value as an expression, to compare against CORE's arithmetic.
E as_expr(const R& x) { return x.expression(); }

} // namespace

TEST(ExactReal, RationalArithmeticStaysRational) {
  const R a = rational(3, 4), b = rational(-5, 6);
  for (const R& x : {a + b, a - b, a * b, a / b, -a}) EXPECT_EQ(x.form(), Form::rational);
  EXPECT_EQ(a + b, rational(-1, 12));
  EXPECT_EQ(a * b, rational(-5, 8));
  EXPECT_EQ(a / b, rational(-9, 10));
}

TEST(ExactReal, SquareRootOfARationalSquareIsRational) {
  const R s = sqrt(rational(49, 36));
  EXPECT_EQ(s.form(), Form::rational);
  EXPECT_EQ(s, rational(7, 6));
  const R t = sqrt(rational(2));
  EXPECT_EQ(t.form(), Form::root_of_rational);
  EXPECT_EQ((t * t).form(), Form::rational);
  EXPECT_EQ(t * t, rational(2));
  EXPECT_EQ(sqrt(R(0)), R(0));
}

TEST(ExactReal, MultiplesOfOneRootAddAndCancel) {
  const R r2 = sqrt(rational(2));
  const R x = rational(3) * r2, y = r2 / rational(5);
  EXPECT_EQ((x + y).form(), Form::root_of_rational);
  EXPECT_EQ(x + y, rational(16, 5) * r2);
  EXPECT_EQ((x - rational(3) * r2).form(), Form::rational);
  EXPECT_EQ(x - rational(3) * r2, R(0));
  // sqrt(2) sqrt(8) = 4, sqrt(2) sqrt(3) = sqrt(6), 1 / sqrt(2) = sqrt(2) / 2.
  EXPECT_EQ(r2 * sqrt(rational(8)), rational(4));
  EXPECT_EQ((r2 * sqrt(rational(3))).form(), Form::root_of_rational);
  EXPECT_EQ(r2 * sqrt(rational(3)), sqrt(rational(6)));
  EXPECT_EQ(rational(1) / r2, r2 / rational(2));
  EXPECT_EQ((x + sqrt(rational(3))).form(), Form::expression);
}

TEST(ExactReal, AgreesWithCoreExpressionsOnMixedArithmetic) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> n(1, 60);
  for (int round = 0; round < 200; ++round) {
    const R a = sqrt(rational(n(rng), n(rng))), b = rational(n(rng) - 30, n(rng));
    const R c = sqrt(a + rational(n(rng)));  // an expression with a known radicand
    const std::vector<R> values{a + b, a * b - c, (a - c) / (b + rational(31)), c * c, sqrt(a * a + b * b)};
    const std::vector<E> exprs{as_expr(a) + as_expr(b), as_expr(a) * as_expr(b) - as_expr(c),
                               (as_expr(a) - as_expr(c)) / (as_expr(b) + E(31)), as_expr(c) * as_expr(c),
                               CORE::sqrt(as_expr(a) * as_expr(a) + as_expr(b) * as_expr(b))};
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(CORE::cmp(as_expr(values[i]), exprs[i]), 0) << "round " << round << " value " << i;
      const std::pair<double, double> iv = values[i].to_interval();
      EXPECT_LE(E(iv.first), exprs[i]);
      EXPECT_GE(E(iv.second), exprs[i]);
    }
    // Comparisons are exact, equalities included.
    EXPECT_EQ(CGAL::compare(a, b), CGAL::Comparison_result(CORE::cmp(as_expr(a), as_expr(b))));
    EXPECT_EQ(c * c, a + R(c * c - a));
  }
}

// Roots whose radicands differ by a rational square are multiples of one root: their sums stay in
// the root form (sqrt(8) + sqrt(2) = 3 sqrt(2)), and a product of roots takes the radicands' common
// factors out (sqrt(6) sqrt(15) = 3 sqrt(10)), as the layouts of coplanar faces need.
TEST(ExactReal, CommensurableRootsAddAsOneRootAndProductsTakeCommonFactorsOut) {
  const R r2 = sqrt(rational(2)), r8 = sqrt(rational(8)), r18_25 = sqrt(rational(18, 25));
  EXPECT_EQ(r8.form(), Form::root_of_rational);
  EXPECT_EQ((r8 + r2).form(), Form::root_of_rational);
  EXPECT_EQ(r8 + r2, rational(3) * r2);
  EXPECT_EQ((r8 - r18_25).form(), Form::root_of_rational);
  EXPECT_EQ(r8 - r18_25, rational(7, 5) * r2);
  EXPECT_EQ((r2 - r8 / rational(2)).form(), Form::rational);
  EXPECT_EQ(r2 - r8 / rational(2), R(0));
  const R p = sqrt(rational(6)) * sqrt(rational(15));
  EXPECT_EQ(p.form(), Form::root_of_rational);
  EXPECT_EQ(p, rational(3) * sqrt(rational(10)));
  EXPECT_EQ((p + sqrt(rational(10))).form(), Form::root_of_rational);
  EXPECT_EQ(sqrt(rational(3, 4)) / sqrt(rational(3, 8)), r2);
  // Agreement with CORE on the values.
  EXPECT_EQ((r8 + r2).expression(), CORE::sqrt(E(8)) + CORE::sqrt(E(2)));
  EXPECT_EQ(p.expression(), CORE::sqrt(E(90)));
}

// Exact ties over many square roots, where CORE's root bounds overflow (past about 62 roots), are
// decided by elimination: a sum over 60 distinct square roots minus the same sum in the other order
// is exactly zero, a difference of 2^-3000 from it is seen (no interval of 512 bits sees it), and
// identities among dependent and nested roots hold (sqrt(2) + sqrt(3) = sqrt(5 + 2 sqrt(6)), the
// binomial formula over nested expressions, a square over radicands with common factors).
TEST(ExactReal, TiesOverManySquareRootsAreDecidedExactly) {
  R a(0), b(0);
  for (int k = 0; k < 60; ++k) a += sqrt(rational(2 * k + 3));
  for (int k = 59; k >= 0; --k) b += sqrt(rational(2 * k + 3));
  ASSERT_EQ(a.form(), Form::expression);
  EXPECT_EQ(compare(a, b), CGAL::EQUAL);
  EXPECT_EQ((a - b).sign(), CGAL::ZERO);
  EXPECT_EQ((a - b).to_double(), 0.0);
  R tiny(1);
  for (int k = 0; k < 3000; ++k) tiny = tiny / R(2);
  EXPECT_EQ(compare(a + tiny, b), CGAL::LARGER);
  EXPECT_EQ(compare(a, b + tiny), CGAL::SMALLER);
  EXPECT_GT(a, b - R(1));
  const R r2 = sqrt(rational(2)), r3 = sqrt(rational(3));
  EXPECT_EQ(r2 + r3, sqrt(rational(5) + R(2) * sqrt(rational(6))));
  EXPECT_EQ((r2 + r3 - sqrt(rational(5) + R(2) * sqrt(rational(6)))).sign(), CGAL::ZERO);
  // Radicands with common factors (6, 10, 15 over the basis 2, 3, 5): (sqrt 6 + sqrt 10 + sqrt 15)^2.
  const R x0 = sqrt(rational(6)) + sqrt(rational(10)) + sqrt(rational(15));
  const R square0 = rational(31) + R(4) * sqrt(rational(15)) + R(6) * sqrt(rational(10)) + R(10) * sqrt(rational(6));
  EXPECT_EQ(x0 * x0, square0);
  EXPECT_EQ(compare(x0 * x0, square0 + tiny), CGAL::SMALLER);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> n(1, 40);
  for (int round = 0; round < 40; ++round) {
    const R x = sqrt(sqrt(rational(n(rng))) + rational(n(rng), n(rng)));
    const R y = sqrt(rational(n(rng), n(rng))) - sqrt(x + sqrt(rational(n(rng))));
    EXPECT_EQ((x + y) * (x + y), x * x + R(2) * x * y + y * y) << "round " << round;
    EXPECT_EQ(((x - y) * (x + y)) / (x + R(1)), (x * x - y * y) / (R(1) + x)) << "round " << round;
    // And the signs of near ties agree with CORE's (few roots: within its root bounds).
    const R z = x * y - y * x + R(n(rng) - 20) * sqrt(rational(n(rng))) / R(1L << 30);
    EXPECT_EQ(z.sign(), CGAL::Sign(CORE::sign(as_expr(z)))) << "round " << round;
  }
}

// A sign is refused, not guessed, where intervals of 32768 bits do not decide it and its elimination
// passes the budget: the product of 20 binomials 1 + sqrt(p) over distinct primes (2^20 terms when
// expanded) against the same product in the other order, an exact tie.
TEST(ExactReal, TiesPastTheEliminationBudgetThrowInsteadOfGuessing) {
  const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71};
  R a(1), b(1);
  for (int k = 0; k < 20; ++k) a *= R(1) + sqrt(rational(primes[k]));
  for (int k = 19; k >= 0; --k) b *= R(1) + sqrt(rational(primes[k]));
  EXPECT_THROW((void)compare(a, b), IT::Exact_computation_limit);
  EXPECT_GT(a, b - R(1));  // far from a tie: intervals decide
}

TEST(ExactReal, RootDepthCountsNestedSquareRoots) {
  EXPECT_EQ(rational(5).root_depth(), 0);
  const R a = sqrt(rational(5));
  EXPECT_EQ(a.root_depth(), 1);
  const R b = sqrt(a + rational(1));
  EXPECT_EQ(b.root_depth(), 2);
  EXPECT_EQ((b * rational(3) + a).root_depth(), 2);
  EXPECT_EQ(sqrt(b + a).root_depth(), 3);
}

TEST(ExactReal, ToDoubleRoundsRationalsToNearest) {
  // 1/3 rounds to nearest (mpq_get_d would truncate); 2^-1074 / 3 rounds to zero.
  EXPECT_EQ(rational(1, 3).to_double(), 1.0 / 3.0);
  EXPECT_EQ(rational(-2, 3).to_double(), -2.0 / 3.0);
  EXPECT_EQ(R(0.1).to_double(), 0.1);
  EXPECT_NEAR(sqrt(rational(2)).to_double(), std::sqrt(2.0), 4e-16);
}

TEST(ExactReal, TakesRationalsOfOtherTypesExactly) {
  const CGAL::Gmpq q(1, 3);
  EXPECT_EQ(R(q), rational(1, 3));
  const CGAL::Exact_predicates_exact_constructions_kernel::FT f = CGAL::Exact_predicates_exact_constructions_kernel::FT(2) / 7;
  EXPECT_EQ(R(CGAL::exact(f)), rational(2, 7));
}

namespace {

template <class K>
CGAL::Surface_mesh<typename K::Point_3> scrambled_flat_grid(int n, unsigned seed) {
  CGAL::Surface_mesh<typename K::Point_3> m;
  using VI = typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> jitter(-3, 3);
  std::bernoulli_distribution coin(0.5);
  std::vector<VI> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      // Thirds: not dyadic, so a double input would round them.
      const typename K::FT x = typename K::FT(10 * i + (inner ? jitter(rng) : 0)) / 3;
      const typename K::FT y = typename K::FT(10 * j + (inner ? jitter(rng) : 0)) / 3;
      v.push_back(m.add_vertex(typename K::Point_3(x, y, 0)));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const VI a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i + 1],
               d = v[(j + 1) * (n + 1) + i];
      if (coin(rng)) {
        m.add_face(a, b, c);
        m.add_face(a, c, d);
      } else {
        m.add_face(a, b, d);
        m.add_face(b, c, d);
      }
    }
  return m;
}

} // namespace

// With an exact input kernel the lengths come from the coordinates without a
// detour through double: the squared length of every input edge is the exact
// squared distance of its ends (thirds are not doubles).
TEST(ExactTraits, TakeExactInputCoordinatesWithoutRounding) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto mesh = scrambled_flat_grid<K>(4, 3);
  IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>> t(mesh);
  std::size_t checked = 0;
  for (const auto e : edges(mesh)) {
    const auto h = halfedge(e, mesh);
    const K::FT d2 = CGAL::squared_distance(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)));
    const R l = t.length(IT::Edge_index(static_cast<IT::size_type>(e.idx())));
    ASSERT_TRUE(l.has_rational_square());
    EXPECT_EQ(R(l.rational_square()), R(CGAL::exact(d2)));
    ++checked;
  }
  EXPECT_EQ(checked, mesh.number_of_edges());
  // Points of CGAL::Simple_cartesian<CGAL::Gmpq> and of CORE::Expr are taken exactly too.
  const auto rational_mesh = scrambled_flat_grid<CGAL::Simple_cartesian<CGAL::Gmpq>>(3, 5);
  IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>> tq(rational_mesh);
  const auto expr_mesh = scrambled_flat_grid<CGAL::Simple_cartesian<CORE::Expr>>(3, 5);
  IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>> te(expr_mesh);
  for (const auto e : tq.edges()) EXPECT_EQ(tq.length(e) * tq.length(e), te.length(e) * te.length(e));
}

// On a flat input with rational coordinates every flip's new length has a
// rational square, the flips end Delaunay by the exact predicate, the total
// area is rational and unchanged, and the new squared lengths are the squared
// distances between the ends' positions.
TEST(ExactTraits, FlipsOfAFlatInputStayRational) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto mesh = scrambled_flat_grid<K>(12, 11);
  IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>> t(mesh);
  R area_before(0);
  for (const auto f : t.faces()) area_before += t.face_area(f);
  const std::size_t flips = t.flip_to_Delaunay();
  EXPECT_GT(flips, 0u);
  EXPECT_TRUE(t.is_Delaunay());
  R area_after(0);
  for (const auto f : t.faces()) area_after += t.face_area(f);
  EXPECT_TRUE(area_after.is_rational());
  EXPECT_EQ(area_after, area_before);
  std::vector<K::Point_3> position;
  for (const auto v : vertices(mesh)) position.push_back(mesh.point(v));
  for (const auto e : t.edges()) {
    const R l = t.length(e);
    ASSERT_TRUE(l.has_rational_square());
    const auto h = t.halfedge(e);
    const K::FT d2 = CGAL::squared_distance(position[t.source(h).idx()], position[t.target(h).idx()]);
    EXPECT_EQ(R(l.rational_square()), R(CGAL::exact(d2)));
  }
}

// The new length type and CORE::Expr lengths make the same decisions and end
// with the same lengths on a curved input (a bumpy height field).
TEST(ExactTraits, AgreeWithCoreExpressionLengthsOnACurvedInput) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Surface_mesh<K::Point_3> mesh;
  using VI = CGAL::Surface_mesh<K::Point_3>::Vertex_index;
  const int n = 6;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> h(0, 0.4);
  std::bernoulli_distribution coin(0.5);
  std::vector<VI> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(mesh.add_vertex(K::Point_3(i, j, h(rng))));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const VI a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i + 1],
               d = v[(j + 1) * (n + 1) + i];
      if (coin(rng)) {
        mesh.add_face(a, b, c);
        mesh.add_face(a, c, d);
      } else {
        mesh.add_face(a, b, d);
        mesh.add_face(b, c, d);
      }
    }
  IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<>> fast(mesh);
  IT::Intrinsic_triangulation<IT::Exact_intrinsic_traits<CORE::Expr>> reference(mesh);
  EXPECT_EQ(fast.flip_to_Delaunay(), reference.flip_to_Delaunay());
  for (const auto e : fast.edges()) {
    EXPECT_EQ(fast.source(fast.halfedge(e)), reference.source(reference.halfedge(e)));
    EXPECT_EQ(fast.target(fast.halfedge(e)), reference.target(reference.halfedge(e)));
    EXPECT_EQ(CORE::cmp(fast.length(e).expression(), reference.length(e)), 0);
  }
}
