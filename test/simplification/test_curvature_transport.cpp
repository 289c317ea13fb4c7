// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Specification of the curvature-transport error metric
// (Simplification::Curvature_transport_cost; Liu et al. 2023, section 4).
//
// The oracle is a re-implementation, in this file, of the authors' formulas
// on a one ring given by its edge lengths and faces (angles by the law of
// cosines, angle coordinates by cumulative sums, the flattening by
// bisection), sharing nothing with the package but the frame convention the
// package documents: a vertex's reference halfedge has the direction
// `reference_direction(v)`, directions grow counterclockwise (from x -> y to
// x -> z in a face (x, y, z)), rescaled so the angle sum is 2 pi (on the
// boundary: the corners plus pi).
//
// For the flattened vertex v and each neighbour j (h the spoke v -> j):
//   share a_j = |dK_j| / sum_k |dK_k| (dK the change of the angle defect),
//   m = a_j M_v, theta = phi_j(j -> v) - phi_v(v -> j) + pi,
//   p = R(theta) t_v + l_vj (cos phi_j(j -> v), sin phi_j(j -> v)),
//   t_j' = (m p + M_j t_j) / (m + M_j), M_j' = m + M_j,
//   cost(v) = sum over j and channels of M_j' |t_j'|.
// The cost is evaluated before the flattening (j's directions as they are,
// the lengths at v flattened); the transport after it (j's directions
// recomputed from the flattened lengths). On the boundary the last spoke of
// v takes the flattened range: phi_v(last) = phi_v(first) + pi.

#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/internal/Simplification/Curvature_transport.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "support/generated_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace IT = CGAL::Intrinsic_triangulations;
namespace S = IT::Simplification;
using Kernel = CGAL::Epick;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits, IT::No_correspondence>;
using Transport = IT::internal::Curvature_transport<Tri>;
using IT::internal::Transport_channel;
using IT::internal::Transport_channels;

namespace {

constexpr double pi = std::numbers::pi;

// ---------------------------------------------------------------------------
// The oracle: a one ring as lengths and faces.

struct Ring_model {
  std::vector<std::array<int, 3>> faces;    // counterclockwise
  std::map<std::pair<int, int>, double> L;  // edge lengths, both orders

  double len(int a, int b) const { return L.at({a, b}); }
  void set(int a, int b, double l) { L[{a, b}] = l; L[{b, a}] = l; }
  // The corner of face (x, y, z) at x, by the law of cosines.
  double corner(int x, int y, int z) const {
    const double a = len(y, z), b = len(x, y), c = len(x, z);
    return std::acos(std::clamp((b * b + c * c - a * a) / (2 * b * c), -1.0, 1.0));
  }
  // The neighbours of x counterclockwise with the corner after each; on the
  // boundary from the neighbour that starts no corner's end.
  std::vector<std::pair<int, double>> around(int x) const {
    std::map<int, std::pair<int, double>> step;  // y -> (z, corner) for the faces (x, y, z)
    std::map<int, int> ends;
    for (const auto& f : faces)
      for (int k = 0; k < 3; ++k)
        if (f[k] == x) {
          const int y = f[(k + 1) % 3], z = f[(k + 2) % 3];
          step[y] = {z, corner(x, y, z)};
          ++ends[z];
        }
    int start = step.begin()->first;
    for (const auto& [y, s] : step)
      if (!ends.count(y)) start = y;
    std::vector<std::pair<int, double>> out;
    int y = start;
    for (std::size_t i = 0; i <= step.size(); ++i) {
      const auto it = step.find(y);
      out.push_back({y, it == step.end() ? 0.0 : it->second.second});
      if (it == step.end()) break;  // the last neighbour on the boundary
      y = it->second.first;
      if (y == start) break;
    }
    return out;
  }
  bool boundary(int x) const {
    const auto a = around(x);
    double n = 0;
    for (const auto& f : faces) n += (f[0] == x || f[1] == x || f[2] == x);
    return double(a.size()) > n;
  }
  double angle_sum(int x) const {
    double s = 0;
    for (const auto& [y, c] : around(x)) s += c;
    return s;
  }
  double defect(int x) const { return (boundary(x) ? pi : 2 * pi) - angle_sum(x); }
  // The direction of x -> y when x -> ref has direction `ref_dir`.
  double direction(int x, int y, int ref, double ref_dir) const {
    const auto a = around(x);
    double cum = 0, at_y = 0, at_ref = 0;
    for (const auto& [z, c] : a) {
      if (z == y) at_y = cum;
      if (z == ref) at_ref = cum;
      cum += c;
    }
    const double s = 2 * pi / (boundary(x) ? cum + pi : cum);
    return ref_dir + s * (at_y - at_ref);
  }
  Ring_model scaled(int v, double f) const {
    Ring_model r = *this;
    for (auto& [e, l] : r.L)
      if (e.first == v || e.second == v) l *= f;
    return r;
  }
};

// The scale factor of v's lengths that makes its angle sum 2 pi (pi on the boundary), by bisection.
double oracle_flattening(const Ring_model& m, int v) {
  const double target = m.boundary(v) ? pi : 2 * pi;
  double lo = 1e-3, hi = 1e3;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] == v) {
        const double a = m.len(v, f[(k + 1) % 3]), b = m.len(v, f[(k + 2) % 3]), c = m.len(f[(k + 1) % 3], f[(k + 2) % 3]);
        lo = (std::max)(lo, c / (a + b));
        if (a != b) hi = (std::min)(hi, c / std::abs(a - b));
      }
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (m.scaled(v, mid).angle_sum(v) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Frame {
  int ref;
  double dir;
};

struct Oracle_result {
  double cost = 0;
  std::map<int, Transport_channels> after;  // the neighbours' channels after the transport
};

// The authors' formulas, on the model.
Oracle_result oracle_transport(const Ring_model& m, int v, double f, const std::map<int, Frame>& frames,
                               const std::map<int, Transport_channels>& state) {
  const Ring_model flat = m.scaled(v, f);
  const auto spokes = m.around(v);
  const bool boundary = m.boundary(v);
  // Shares from the changes of the neighbours' defects.
  std::vector<double> share;
  double total = 0;
  for (const auto& [j, c] : spokes) {
    share.push_back(std::abs(flat.defect(j) - m.defect(j)));
    total += share.back();
  }
  for (double& s : share) s = total > 0 ? s / total : 1.0 / double(spokes.size());
  Oracle_result r;
  for (int pass = 0; pass < 2; ++pass) {  // 0: the cost (before), 1: the transport (after)
    const Ring_model& at_j = pass == 0 ? m : flat;
    for (std::size_t i = 0; i < spokes.size(); ++i) {
      const int j = spokes[i].first;
      double phi_v = m.direction(v, j, frames.at(v).ref, frames.at(v).dir);
      if (boundary && i + 1 == spokes.size())
        phi_v = m.direction(v, spokes[0].first, frames.at(v).ref, frames.at(v).dir) + pi;
      const double phi_j = at_j.direction(j, v, frames.at(j).ref, frames.at(j).dir);
      const double theta = phi_j - phi_v + pi, l = flat.len(v, j);
      Transport_channels out = state.at(j);
      for (std::size_t k = 0; k < 3; ++k) {
        const Transport_channel& tv = state.at(v)[k];
        const Transport_channel& tj = state.at(j)[k];
        const double mass = tv.mass * share[i];
        if (mass == 0) continue;
        const double px = std::cos(theta) * tv.x - std::sin(theta) * tv.y + l * std::cos(phi_j);
        const double py = std::sin(theta) * tv.x + std::cos(theta) * tv.y + l * std::sin(phi_j);
        const double nm = mass + tj.mass, nx = (mass * px + tj.mass * tj.x) / nm, ny = (mass * py + tj.mass * tj.y) / nm;
        if (pass == 0) r.cost += nm * std::hypot(nx, ny);
        else out[k] = {nm, nx, ny};
      }
      if (pass == 1) r.after[j] = out;
    }
  }
  return r;
}

// ---------------------------------------------------------------------------
// Fixtures: a one ring in space, as a mesh and as a model.

struct One_ring {
  Mesh mesh;
  Ring_model model;
};

// Vertex 0 with n neighbours; closed around 0 if `closed`, else a fan of
// n - 1 faces with 0 on the boundary.
One_ring make_one_ring(int n, bool closed, double height) {
  One_ring r;
  std::vector<Point> p{Point(0.05, -0.02, height)};
  const double span = closed ? 2 * pi : 1.2 * pi;
  for (int k = 0; k < n; ++k) {
    const double a = span * k / (closed ? n : n - 1) + 0.1 * std::sin(k);
    const double rad = 1 + 0.2 * std::sin(1.3 * k + 0.4);
    p.push_back(Point(rad * std::cos(a), rad * std::sin(a), 0.1 * std::cos(2.1 * k)));
  }
  std::vector<Mesh::Vertex_index> vi;
  for (const Point& q : p) vi.push_back(r.mesh.add_vertex(q));
  for (int k = 0; k < (closed ? n : n - 1); ++k) {
    const int a = 1 + k, b = 1 + (k + 1) % n;
    r.mesh.add_face(vi[0], vi[a], vi[b]);
    r.model.faces.push_back({0, a, b});
    for (const auto& [x, y] : {std::pair{0, a}, std::pair{0, b}, std::pair{a, b}})
      r.model.set(x, y, std::sqrt(CGAL::squared_distance(p[x], p[y])));
  }
  return r;
}

// States with nonzero vectors everywhere except one empty channel.
std::map<int, Transport_channels> some_states(int vertices) {
  std::map<int, Transport_channels> s;
  for (int x = 0; x < vertices; ++x)
    for (int k = 0; k < 3; ++k)
      s[x][k] = {(x == 2 && k == 1) ? 0.0 : 0.1 + 0.07 * x + 0.3 * k, 0.02 * std::sin(x + 2.0 * k),
                 -0.03 * std::cos(1.5 * x - k)};
  s[0][0].mass = 0.9;
  return s;
}

IT::Halfedge_index halfedge_between(const Tri& t, int a, int b) {
  for (const IT::Halfedge_index h : t.halfedges_around_target(IT::Vertex_index(b)))
    if (int(t.source(h).idx()) == a) return h;
  return IT::Halfedge_index();
}

void check_against_oracle(bool closed) {
  const int n = closed ? 6 : 5;
  const One_ring r = make_one_ring(n, closed, closed ? 0.6 : 0.3);
  Tri t(r.mesh);
  // The triangulation has the model's lengths.
  for (const auto& [e, l] : r.model.L) {
    const IT::Halfedge_index h = halfedge_between(t, e.first, e.second);
    ASSERT_TRUE(h.is_valid());
    ASSERT_NEAR(CGAL::to_double(t.length(h)), l, 1e-15);
  }
  Transport tr;
  tr.initialize(t, 0.3, 1.0, [](IT::Vertex_index) { return S::Vertex_measures{}; });
  const auto state = some_states(n + 1);
  std::map<int, Frame> frames;
  for (int x = 0; x <= n; ++x) {
    tr.set_channels(IT::Vertex_index(x), state.at(x));
    const IT::Halfedge_index ref = tr.reference(IT::Vertex_index(x));
    ASSERT_EQ(int(t.source(ref).idx()), x);
    frames[x] = {int(t.target(ref).idx()), tr.reference_direction(IT::Vertex_index(x))};
  }
  const double f = oracle_flattening(r.model, 0);
  const Oracle_result want = oracle_transport(r.model, 0, f, frames, state);
  ASSERT_GT(want.cost, 0);

  ASSERT_TRUE(tr.gather(t, IT::Vertex_index(0), f));
  EXPECT_NEAR(tr.cost(IT::Vertex_index(0)), want.cost, 1e-12 * want.cost);
  double shares = 0;
  for (const auto& sp : tr.spokes()) shares += sp.share;
  EXPECT_NEAR(shares, 1.0, 1e-14);

  ASSERT_TRUE(t.scale_vertex(IT::Vertex_index(0), Tri::FT(f)));
  EXPECT_NEAR(t.angle_defect(IT::Vertex_index(0)), 0.0, 1e-9);  // the factor flattens
  tr.refresh_after_scaling(t);
  tr.stage(IT::Vertex_index(0));
  tr.commit(IT::Vertex_index(0));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(tr.channels(IT::Vertex_index(0))[k].mass, 0.0);
  for (const auto& [j, ch] : want.after)
    for (int k = 0; k < 3; ++k) {
      const Transport_channel& got = tr.channels(IT::Vertex_index(j))[k];
      EXPECT_NEAR(got.mass, ch[k].mass, 1e-14) << "neighbour " << j << " channel " << k;
      EXPECT_NEAR(got.x, ch[k].x, 1e-12) << "neighbour " << j << " channel " << k;
      EXPECT_NEAR(got.y, ch[k].y, 1e-12) << "neighbour " << j << " channel " << k;
    }
  // The neighbours' vectors moved: the oracle's transport is not the identity.
  EXPECT_NE(want.after.at(1)[0].x, state.at(1)[0].x);
}

} // namespace

TEST(CurvatureTransport, InteriorOneRingCostAndTransportMatchTheAuthorsFormulas) { check_against_oracle(true); }

TEST(CurvatureTransport, BoundaryOneRingCostAndTransportMatchTheAuthorsFormulas) { check_against_oracle(false); }

TEST(CurvatureTransport, ZeroDefectChangesShareUniformly) {
  // A planar ring: flattening a flat vertex changes nothing (factor 1).
  One_ring r = make_one_ring(5, true, 0.0);
  Tri t(r.mesh);
  Transport tr;
  tr.initialize(t, 0.0, 1.0, [](IT::Vertex_index) { return S::Vertex_measures{}; });
  ASSERT_TRUE(tr.gather(t, IT::Vertex_index(0), 1.0));
  for (const auto& sp : tr.spokes()) EXPECT_DOUBLE_EQ(sp.share, 1.0 / 5);
}

TEST(CurvatureTransport, AngleCoordinatesOfUnflippedHalfedgesSurviveFlips) {
  // A bumpy closed surface; flips of reference halfedges move the references,
  // and every halfedge that was not flipped keeps its direction.
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  const int nu = 12, nv = 8;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * pi * i / nu, b = 2 * pi * j / nv, rr = 1 + 0.35 * std::cos(b) + 0.05 * std::sin(3 * a);
      v.push_back(m.add_vertex(Point(rr * std::cos(a) * 2, rr * std::sin(a) * 2, 0.4 * std::sin(b) + 0.03 * std::cos(5 * a))));
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const auto a = v[i * nv + j], b = v[((i + 1) % nu) * nv + j], c = v[((i + 1) % nu) * nv + (j + 1) % nv],
                 d = v[i * nv + (j + 1) % nv];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  Tri t(m);
  Transport tr;
  tr.initialize(t, 0.0, 1.0, [](IT::Vertex_index) { return S::Vertex_measures{}; });
  std::size_t flipped = 0, checked = 0;
  for (const IT::Vertex_index x : t.vertices()) {
    const IT::Edge_index e = t.edge(tr.reference(x));
    if (!t.can_flip(e)) continue;
    std::vector<std::pair<IT::Halfedge_index, double>> before;
    for (const IT::Halfedge_index h : t.halfedges())
      if (t.edge(h) != e) before.push_back({h, tr.direction(t, h)});
    t.flip_unchecked(e);
    tr.after_flip(t, e);
    ++flipped;
    for (const IT::Vertex_index y : t.vertices()) ASSERT_EQ(t.source(tr.reference(y)), y);
    for (const auto& [h, d] : before) {
      double diff = std::remainder(tr.direction(t, h) - d, 2 * pi);
      EXPECT_NEAR(diff, 0.0, 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(flipped, 20u);
  EXPECT_GT(checked, 1000u);
}

namespace {

// Checks, at every cost evaluation, what a removal must keep: the total mass
// of each channel over the live vertices, and every reference halfedge
// leaving its vertex; records the first cost of each vertex.
struct Checks {
  std::array<double, 3> initial{-1, -1, -1};
  double worst_mass_error = 0;
  std::size_t broken_references = 0, evaluations = 0;
  std::map<std::size_t, double> first_cost;
};

struct Checking_cost : S::Curvature_transport_cost {
  Checks* checks;
  Checking_cost(double w, Checks* c) : S::Curvature_transport_cost(w), checks(c) {}
  template <class Context>
  double operator()(const Context& ctx, IT::Vertex_index v) const {
    const auto& t = ctx.triangulation();
    const auto& tr = ctx.curvature_transport();
    std::array<double, 3> sum{};
    for (const IT::Vertex_index u : t.vertices()) {
      for (std::size_t k = 0; k < 3; ++k) sum[k] += tr.channels(u)[k].mass;
      if (t.source(tr.reference(u)) != u) ++checks->broken_references;
    }
    if (checks->initial[0] < 0) checks->initial = sum;
    for (std::size_t k = 0; k < 3; ++k)
      checks->worst_mass_error = (std::max)(checks->worst_mass_error, std::abs(sum[k] - checks->initial[k]));
    ++checks->evaluations;
    const double c = S::Curvature_transport_cost::operator()(ctx, v);
    checks->first_cost.emplace(v.idx(), c);
    return c;
  }
};

Mesh jittered_grid(int n, double bump) { return intrinsic_test::sine_jittered_grid<Mesh>(n, bump); }

} // namespace

TEST(CurvatureTransport, EveryRemovalConservesTheMassOfEachChannel) {
  for (const double w : {0.0, 0.4, 1.0}) {
    const Mesh m = jittered_grid(14, 1.5);
    Tri t(m);
    Checks checks;
    const auto res = IT::simplify(t, S::Stop_at_vertex_count(30),
                                  IT::parameters::get_cost(Checking_cost(w, &checks)));
    EXPECT_GT(res.removed_vertices, 120u) << w;
    EXPECT_GT(checks.evaluations, res.removed_vertices) << w;
    EXPECT_EQ(checks.broken_references, 0u) << w;
    EXPECT_LT(checks.worst_mass_error, 1e-12) << w;
    // The channels start with the weighted curvature and area: the area channel holds w.
    EXPECT_NEAR(checks.initial[2], w, 1e-12) << w;
    EXPECT_EQ(t.check_validity(), "") << w;
  }
}

TEST(CurvatureTransport, FlatInteriorVerticesCostNothingInTheCurvatureChannels) {
  const Mesh m = jittered_grid(10, 0.0);  // planar: interior defects are rounding
  for (const double w : {0.0, 0.5}) {
    Tri t(m);
    Checks checks;
    IT::simplify(t, S::Stop_at_vertex_count(99), IT::parameters::get_cost(Checking_cost(w, &checks)));
    std::size_t interior = 0;
    for (const auto& [u, c] : checks.first_cost) {
      const int i = int(u) % 10, j = int(u) / 10;
      if (i == 0 || j == 0 || i == 9 || j == 9) continue;
      ++interior;
      if (w == 0) EXPECT_LT(c, 1e-12) << u;  // only rounding curvature to move
      else EXPECT_GT(c, 1e-4) << u;          // the area channel moves
    }
    EXPECT_EQ(interior, 64u);
  }
}

TEST(CurvatureTransport, BadWeightThrows) {
  EXPECT_THROW(S::Curvature_transport_cost(-0.1), IT::Invalid_argument);
  EXPECT_THROW(S::Curvature_transport_cost(1.5), IT::Invalid_argument);
  // Nested in a mixture, the states are not kept: a typed error, not garbage.
  Tri t(jittered_grid(5, 1.0));
  EXPECT_THROW(IT::simplify(t, S::Stop_at_vertex_count(10),
                            IT::parameters::get_cost(S::Mixed_cost<S::Curvature_cost, S::Curvature_transport_cost>(0.5))),
               IT::Invalid_argument);
}

TEST(CurvatureTransport, CorpusMeshesSimplifyToValidTriangulations) {
  bool any = false;
  for (const char* name : {"eight.off", "head.off", "fandisk.off"}) {
    const std::filesystem::path path = std::filesystem::path(INTRINSIC_CGAL_MESHES_DIR) / name;
    if (!std::filesystem::exists(path)) continue;
    any = true;
    Mesh m;
    IT::read_surface_mesh(path.string(), m);
    Tri t(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    if (!t.is_valid()) t.mollify();
    const double defect_before = [&] {
      double s = 0;
      for (const IT::Vertex_index u : t.vertices()) s += t.angle_defect(u);
      return s;
    }();
    const std::size_t target = (std::max)(std::size_t(100), std::size_t(t.number_of_vertices() / 10));
    const auto res = IT::simplify(t, S::Stop_at_vertex_count(target),
                                  IT::parameters::get_cost(S::Curvature_transport_cost(0.1)));
    EXPECT_EQ(res.vertices, target) << name;
    EXPECT_EQ(t.check_validity(), "") << name;
    double defect_after = 0;
    for (const IT::Vertex_index u : t.vertices()) defect_after += t.angle_defect(u);
    EXPECT_NEAR(defect_after, defect_before, 1e-6) << name;  // Gauss-Bonnet: the topology is kept
  }
  if (!any) GTEST_SKIP() << "no corpus";
}
