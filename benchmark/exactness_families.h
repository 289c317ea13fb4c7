// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The generated near-degenerate inputs of bench_exactness (doc/exactness.md
// describes each family): flat triangulated domains (z = 0) whose
// coordinates are exact doubles, so that CGAL's exact predicates on the
// positions are an oracle independent of the kernel under test. Every random
// choice comes from a std::mt19937 with a fixed seed, read through its raw
// output (its sequence is fixed by the standard; the distributions are not).
//
// Not a .cpp file on purpose: benchmark/CMakeLists.txt turns every
// benchmark/*.cpp into an executable.
#ifndef INTRINSIC_BENCHMARK_EXACTNESS_FAMILIES_H
#define INTRINSIC_BENCHMARK_EXACTNESS_FAMILIES_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace exactness {

using K = CGAL::Epick;
using Point_2 = K::Point_2;
using Point_3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Faces = std::vector<std::array<std::size_t, 3>>;

/// One input of the experiment.
struct Case {
  std::string family;
  std::string name;
  Mesh mesh;
  bool flat = true;    // z = 0 and counterclockwise in the xy-plane: the positional oracle applies
  bool refine = true;  // delaunay_refine is run (not on strips thinner than any sensible refinement)
  bool small = false;  // in the --small selection
};

inline Mesh mesh_from(const std::vector<Point_2>& pts, const Faces& faces) {
  Mesh m;
  for (const Point_2& p : pts) m.add_vertex(Point_3(p.x(), p.y(), 0.0));
  for (const auto& f : faces) {
    const auto fd = m.add_face(Mesh::Vertex_index(Mesh::size_type(f[0])), Mesh::Vertex_index(Mesh::size_type(f[1])),
                               Mesh::Vertex_index(Mesh::size_type(f[2])));
    if (!fd.is_valid()) throw std::logic_error("exactness_families: a generated face cannot be added");
  }
  return m;
}

inline Point_2 xy(const Point_3& p) { return Point_2(p.x(), p.y()); }

// Random flips of strictly convex diamonds (decided by CGAL's exact
// orientation on the positions), so the result is still a planar
// triangulation of the same points, with long thin edges.
inline std::size_t scramble(Mesh& m, std::uint32_t seed, std::size_t flips) {
  std::mt19937 rng(seed);
  std::size_t done = 0;
  for (std::size_t attempt = 0; attempt < 20 * flips && done < flips; ++attempt) {
    const Mesh::Edge_index e(Mesh::size_type(rng() % m.number_of_edges()));
    if (m.is_border(e)) continue;
    const auto h = m.halfedge(e);
    const Point_2 a = xy(m.point(m.source(h))), b = xy(m.point(m.target(h)));
    const Point_2 c = xy(m.point(m.target(m.next(h)))), d = xy(m.point(m.target(m.next(m.opposite(h)))));
    const CGAL::Orientation oa = CGAL::orientation(c, d, a), ob = CGAL::orientation(c, d, b);
    if (oa == CGAL::COLLINEAR || ob == CGAL::COLLINEAR || oa == ob) continue;
    CGAL::Euler::flip_edge(h, m);
    ++done;
  }
  return done;
}

// The unit squares of an n x n grid, each split by a diagonal chosen by the seed.
inline Faces grid_faces(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Faces f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t a = std::size_t(j) * std::size_t(n + 1) + std::size_t(i), b = a + 1,
                        c = a + std::size_t(n) + 2, d = a + std::size_t(n) + 1;
      if (rng() & 1u) {
        f.push_back({a, b, c});
        f.push_back({a, c, d});
      } else {
        f.push_back({a, b, d});
        f.push_back({b, c, d});
      }
    }
  return f;
}

enum class Rotation { none, pythagorean, thirty_degrees };

inline const char* rotation_name(Rotation r) {
  return r == Rotation::none ? "rot0" : r == Rotation::pythagorean ? "rot345" : "rot30";
}

// Grid point (i, j) rotated, then scaled by 2^scale (exact). The rotation by
// the angle of the 3-4-5 triangle maps (i, j) to the integers (3i - 4j, 4i + 3j),
// squares of side 5, exactly cocircular; 30 degrees rounds, so the squares are
// only nearly cocircular.
inline Point_2 grid_point(int i, int j, Rotation r, int scale) {
  double x = i, y = j;
  if (r == Rotation::pythagorean) {
    x = 3.0 * i - 4.0 * j;
    y = 4.0 * i + 3.0 * j;
  } else if (r == Rotation::thirty_degrees) {
    const double c = std::sqrt(3.0) / 2, s = 0.5;
    x = c * i - s * j;
    y = s * i + c * j;
  }
  return Point_2(std::ldexp(x, scale), std::ldexp(y, scale));
}

inline std::vector<Point_2> grid_points(int n, Rotation r, int scale) {
  std::vector<Point_2> p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) p.push_back(grid_point(i, j, r, scale));
  return p;
}

/// cocircular-N-rotR-sS: the grid's squares, random diagonals, no other change.
inline Case cocircular_grid(int n, Rotation r, int scale) {
  Case c;
  c.family = "cocircular";
  c.name = "cocircular-" + std::to_string(n) + "-" + rotation_name(r) + "-s" + std::to_string(scale);
  c.mesh = mesh_from(grid_points(n, r, scale), grid_faces(n, 1000u + std::uint32_t(n)));
  return c;
}

/// scrambled-N: the grid's squares, then as many random convex flips as faces.
inline Case scrambled_grid(int n) {
  Case c;
  c.family = "scrambled";
  c.name = "scrambled-" + std::to_string(n);
  c.mesh = mesh_from(grid_points(n, Rotation::none, 0), grid_faces(n, 2000u + std::uint32_t(n)));
  scramble(c.mesh, 3000u + std::uint32_t(n), c.mesh.number_of_faces());
  return c;
}

// The integer points of the circle x^2 + y^2 = R^2, R = 5 * 13 * 17 * 29 * 37
// (a product of primes 1 mod 4: 4 * 3^5 = 972 points), counterclockwise from (R, 0).
inline std::vector<Point_2> lattice_circle() {
  const std::int64_t R = 5LL * 13 * 17 * 29 * 37, R2 = R * R;
  std::vector<std::pair<std::int64_t, std::int64_t>> q;  // first quadrant, x > 0, y >= 0
  for (std::int64_t x = 1; x <= R; ++x) {
    const std::int64_t y2 = R2 - x * x;
    std::int64_t y = std::int64_t(std::sqrt(double(y2)));
    while (y * y > y2) --y;
    while ((y + 1) * (y + 1) <= y2) ++y;
    if (y * y == y2) q.emplace_back(x, y);
  }
  std::sort(q.begin(), q.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  std::vector<Point_2> p;
  for (int quadrant = 0; quadrant < 4; ++quadrant)
    for (const auto& [x, y] : q) {
      // Rotations by quarter turns: (x, y) -> (-y, x).
      std::int64_t u = x, v = y;
      for (int k = 0; k < quadrant; ++k) std::tie(u, v) = std::make_pair(-v, u);
      p.emplace_back(double(u), double(v));
    }
  return p;
}

/// fan-KIND-N: N points of the lattice circle (evenly spaced in its order), the
/// fan of N - 2 triangles from the first one (needles near it). KIND
/// "cocircular": the points as they are (every diamond an exact tie);
/// "ellipse": y scaled by 1 + 2^-20 (exact: the points are only nearly cocircular).
inline Case fan(int n, bool ellipse) {
  const std::vector<Point_2> circle = lattice_circle();
  std::vector<Point_2> p;
  for (int k = 0; k < n; ++k) {
    const Point_2& q = circle[std::size_t(k) * circle.size() / std::size_t(n)];
    p.emplace_back(q.x(), ellipse ? q.y() * (1.0 + std::ldexp(1.0, -20)) : q.y());
  }
  Faces f;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) f.push_back({0, k, k + 1});
  Case c;
  c.family = "fan";
  c.name = std::string("fan-") + (ellipse ? "ellipse-" : "cocircular-") + std::to_string(n);
  c.mesh = mesh_from(p, f);
  return c;
}

/// diamonds-K-hH: K diamonds in a row along the x-axis, diamond i with the
/// diagonal (i, 0)-(i + 1, 0) and the apexes (i + 1/2, +-2^-H), with the
/// triangles between consecutive apexes: a strip of nearly flat diamonds.
inline Case flat_diamonds(int k, int h) {
  const double delta = std::ldexp(1.0, -h);
  std::vector<Point_2> p;
  for (int i = 0; i <= k; ++i) p.emplace_back(i, 0.0);        // P_i = i
  for (int i = 0; i < k; ++i) p.emplace_back(i + 0.5, delta);   // T_i = k + 1 + i
  for (int i = 0; i < k; ++i) p.emplace_back(i + 0.5, -delta);  // U_i = 2k + 1 + i
  const auto P = [](int i) { return std::size_t(i); };
  const auto T = [k](int i) { return std::size_t(k + 1 + i); };
  const auto U = [k](int i) { return std::size_t(2 * k + 1 + i); };
  Faces f;
  for (int i = 0; i < k; ++i) {
    f.push_back({P(i), P(i + 1), T(i)});
    f.push_back({P(i + 1), P(i), U(i)});
    if (i + 1 < k) {
      f.push_back({T(i), P(i + 1), T(i + 1)});
      f.push_back({U(i), U(i + 1), P(i + 1)});
    }
  }
  Case c;
  c.family = "diamonds";
  c.name = "diamonds-" + std::to_string(k) + "-h" + std::to_string(h);
  c.mesh = mesh_from(p, f);
  c.refine = false;
  return c;
}

/// cad-M: an M x M tensor-product grid of rectangles with widths and heights
/// 2^-e, e drawn in 0..20, each split by the same diagonal (as CAD exporters
/// write them): mirror diamonds with exact ties and aspect ratios up to 2^20.
inline Case cad_rectangles(int m) {
  std::mt19937 rng(4000u + std::uint32_t(m));
  std::vector<double> xs{0.0}, ys{0.0};
  for (int i = 0; i < m; ++i) xs.push_back(xs.back() + std::ldexp(1.0, -int(rng() % 21)));
  for (int j = 0; j < m; ++j) ys.push_back(ys.back() + std::ldexp(1.0, -int(rng() % 21)));
  std::vector<Point_2> p;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) p.emplace_back(xs[std::size_t(i)], ys[std::size_t(j)]);
  Faces f;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const std::size_t a = std::size_t(j) * std::size_t(m + 1) + std::size_t(i), b = a + 1,
                        c = a + std::size_t(m) + 2, d = a + std::size_t(m) + 1;
      f.push_back({a, b, c});
      f.push_back({a, c, d});
    }
  Case c;
  c.family = "cad";
  c.name = "cad-" + std::to_string(m);
  c.mesh = mesh_from(p, f);
  return c;
}

// A double in [0, 1) with 53 random bits, from two raw outputs of the generator.
inline double random_53_bits(std::mt19937& rng) {
  const std::uint32_t hi = rng() >> 5, lo = rng() >> 6;
  return (double(hi) * 67108864.0 + double(lo)) / 9007199254740992.0;
}

/// random-N: the Delaunay triangulation (CGAL's, exact predicates) of N points
/// drawn uniformly in the unit square with 53-bit coordinates
/// (`mt19937(5000 + N)`): about 2N faces, many of them skinny, and a convex
/// boundary with nearly straight corners; the flat domain whose exact
/// refinement issue 18 times (about 1000 faces at N = 500).
inline Case random_points(int n) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using DT = CGAL::Delaunay_triangulation_2<K, Tds>;
  std::mt19937 rng(5000u + std::uint32_t(n));
  std::vector<Point_2> p;
  while (int(p.size()) < n) {
    const double x = random_53_bits(rng), y = random_53_bits(rng);
    p.emplace_back(x, y);
  }
  DT dt;
  for (std::size_t i = 0; i < p.size(); ++i) dt.insert(p[i])->info() = i;
  if (dt.number_of_vertices() != p.size()) throw std::logic_error("exactness_families: a repeated random point");
  Faces f;
  for (auto fit = dt.finite_faces_begin(); fit != dt.finite_faces_end(); ++fit)
    f.push_back({fit->vertex(0)->info(), fit->vertex(1)->info(), fit->vertex(2)->info()});  // counterclockwise
  Case c;
  c.family = "random";
  c.name = "random-" + std::to_string(n);
  c.mesh = mesh_from(p, f);
  return c;
}

/// Every generated case, in table order. Sizes of the targets:
/// scrambled-60 (7200 faces), cocircular-16 (512), fan-cocircular-301 (299).
inline std::vector<Case> generated_cases() {
  std::vector<Case> v;
  const auto add = [&v](Case c, bool small) {
    c.small = small;
    v.push_back(std::move(c));
  };
  add(cocircular_grid(4, Rotation::none, 0), true);
  add(cocircular_grid(4, Rotation::thirty_degrees, 0), true);
  for (const Rotation r : {Rotation::none, Rotation::pythagorean, Rotation::thirty_degrees})
    for (const int s : {-60, 0, 60}) add(cocircular_grid(16, r, s), false);
  add(scrambled_grid(8), true);
  add(scrambled_grid(24), false);
  add(scrambled_grid(60), false);
  add(fan(21, false), true);
  add(fan(21, true), true);
  add(fan(301, false), false);
  add(fan(301, true), false);
  for (const int h : {10, 20, 30}) add(flat_diamonds(16, h), true);
  add(cad_rectangles(6), true);
  add(cad_rectangles(20), false);
  add(random_points(60), true);
  add(random_points(500), false);
  return v;
}

} // namespace exactness

#endif
