// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Heat-method distances (Geodesics/Heat_method.h) against independent oracles:
// straight segments on flat domains, the closed-form geodesics of a cylinder
// and a cone, and CGAL's exact polyhedral geodesics (Surface_mesh_shortest_path)
// on corpus meshes, where CGAL's own Heat_method_3 (intrinsic Delaunay mode) is
// the reference to measure against.

#include <CGAL/Intrinsic_triangulations/Geodesics/Heat_method.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <gtest/gtest.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>
#include "support/generated_meshes.h"
#include "support/geodesic_errors.h"

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace fs = std::filesystem;
using Kernel = CGAL::Epick;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = Mesh::Vertex_index;
using Heat = IT::Heat_method<Mesh>;

using intrinsic_test::mean_relative_error;

template <class HeatMethod>
std::vector<double> distances_of(const Mesh& m, HeatMethod& hm) {
  std::map<vertex_descriptor, double> values;
  hm.estimate_geodesic_distances(boost::associative_property_map<std::map<vertex_descriptor, double>>(values));
  std::vector<double> d;
  for (const vertex_descriptor v : m.vertices()) d.push_back(values.at(v));
  return d;
}

Mesh flat_grid(int n, double w, unsigned seed) { return intrinsic_test::jittered_flat_grid<Mesh>(n, w, seed, 0.25); }
Mesh cylinder(double r, double hgt, int around, int rings) {
  return intrinsic_test::open_cylinder<Mesh>(r, hgt, around, rings);
}

// A cone with its apex at the origin (vertex 0), opening along +z with half
// angle `alpha`, slant length `slant`: `around` vertices per ring, `rings` rings.
Mesh cone(double alpha, double slant, int around, int rings) {
  Mesh m;
  std::vector<vertex_descriptor> v{m.add_vertex(Point(0, 0, 0))};
  for (int j = 1; j <= rings; ++j)
    for (int i = 0; i < around; ++i) {
      const double s = slant * j / rings, a = 2 * std::numbers::pi * i / around;
      v.push_back(m.add_vertex(Point(s * std::sin(alpha) * std::cos(a), s * std::sin(alpha) * std::sin(a),
                                     s * std::cos(alpha))));
    }
  const auto at = [&](int i, int j) { return v[std::size_t(1 + (j - 1) * around + (i % around))]; };
  for (int i = 0; i < around; ++i) m.add_face(v[0], at(i + 1, 1), at(i, 1));
  for (int j = 1; j < rings; ++j)
    for (int i = 0; i < around; ++i) {
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
    }
  return m;
}

double planar_distance(const Point& p, const Point& q) { return std::sqrt(CGAL::squared_distance(p, q)); }

TEST(HeatMethodFlat, DistancesOnAFlatGridAreStraightSegments) {
  const Mesh m = flat_grid(24, 1.0, 7);
  const vertex_descriptor source(12 * 25 + 12);  // the middle vertex
  std::vector<double> exact;
  for (const vertex_descriptor v : m.vertices()) exact.push_back(planar_distance(m.point(v), m.point(source)));
  for (const bool refine : {false, true}) {
    std::vector<double> d;
    if (refine) {
      Heat hm(m, IT::parameters::min_angle(25));
      hm.add_source(source);
      d = distances_of(m, hm);
      EXPECT_GT(hm.statistics().vertices, hm.statistics().input_vertices);
    } else {
      Heat hm(m);
      hm.add_source(source);
      d = distances_of(m, hm);
    }
    EXPECT_EQ(d[source.idx()], 0.0);
    EXPECT_LT(mean_relative_error(d, exact), 0.03) << "refine " << refine;
    for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], exact[i], 0.05) << "vertex " << i;
  }
}

TEST(HeatMethodFlat, ManySourcesGiveTheDistanceToTheNearest) {
  const Mesh m = flat_grid(20, 2.0, 3);
  const std::vector<vertex_descriptor> sources{vertex_descriptor(0), vertex_descriptor(20 * 21 + 20)};
  Heat hm(m);
  hm.add_sources(sources);
  EXPECT_FALSE(hm.add_source(sources[0]));  // already a source
  std::vector<double> exact;
  for (const vertex_descriptor v : m.vertices())
    exact.push_back((std::min)(planar_distance(m.point(v), m.point(sources[0])),
                               planar_distance(m.point(v), m.point(sources[1]))));
  EXPECT_LT(mean_relative_error(distances_of(m, hm), exact), 0.03);
}

TEST(HeatMethodFlat, ASourceInsideAFaceIsThePointNotItsCorners) {
  const Mesh m = flat_grid(20, 1.0, 11);
  const Mesh::Face_index f(300);
  const auto h = m.halfedge(f);
  const std::array<double, 3> b{0.2, 0.3, 0.5};
  const Point p0 = m.point(m.source(h)), p1 = m.point(m.target(h)), p2 = m.point(m.target(m.next(h)));
  const Point p(b[0] * p0.x() + b[1] * p1.x() + b[2] * p2.x(), b[0] * p0.y() + b[1] * p1.y() + b[2] * p2.y(), 0);
  std::vector<double> exact;
  for (const vertex_descriptor v : m.vertices()) exact.push_back(planar_distance(m.point(v), p));
  for (const bool refine : {false, true}) {
    std::vector<double> d;
    if (refine) {
      Heat hm(m, IT::parameters::min_angle(28));
      hm.add_source(Heat::Face_location(f, b));
      d = distances_of(m, hm);
    } else {
      Heat hm(m);
      hm.add_source(Heat::Face_location(f, b));
      d = distances_of(m, hm);
    }
    EXPECT_LT(mean_relative_error(d, exact), 0.03) << "refine " << refine;
  }
  // At a corner, the face location is that vertex.
  Heat at_vertex(m), at_corner(m);
  at_vertex.add_source(m.target(h));
  at_corner.add_source(Heat::Face_location(f, {0.0, 1.0, 0.0}));
  const auto dv = distances_of(m, at_vertex), dc = distances_of(m, at_corner);
  for (std::size_t i = 0; i < dv.size(); ++i) EXPECT_NEAR(dv[i], dc[i], 1e-9) << "vertex " << i;
}

TEST(HeatMethodFlat, OneFactorizationServesManySourceSets) {
  const Mesh m = flat_grid(16, 1.0, 5);
  Heat reused(m);
  for (const std::size_t s : {std::size_t(0), std::size_t(100), std::size_t(200)}) {
    reused.clear_sources();
    reused.add_source(vertex_descriptor(s));
    Heat fresh(m);
    fresh.add_source(vertex_descriptor(s));
    EXPECT_EQ(distances_of(m, reused), distances_of(m, fresh)) << "source " << s;
  }
  EXPECT_TRUE(reused.remove_source(vertex_descriptor(200)));
  EXPECT_FALSE(reused.remove_source(vertex_descriptor(200)));
  EXPECT_TRUE(reused.sources().empty());
  EXPECT_THROW(distances_of(m, reused), IT::Invalid_argument);
  EXPECT_THROW(reused.add_source(vertex_descriptor(100000)), IT::Invalid_argument);
  EXPECT_THROW(Heat(m, IT::parameters::time_step_factor(0.0)), IT::Invalid_argument);
}

TEST(HeatMethodClosedForm, CylinderDistancesUnrollToThePlane) {
  const double r = 1, hgt = 3;
  const int around = 64, rings = 31;
  const Mesh m = cylinder(r, hgt, around, rings);
  const vertex_descriptor source(15 * around);  // angle 0, mid height
  std::vector<double> exact;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < around; ++i) {
      const double da = 2 * std::numbers::pi * (std::min)(i, around - i) / around;
      const double dz = hgt * (j - 15) / (rings - 1);
      exact.push_back(std::hypot(r * da, dz));
    }
  Heat hm(m, IT::parameters::min_angle(25));
  hm.add_source(source);
  EXPECT_LT(mean_relative_error(distances_of(m, hm), exact), 0.03);
}

TEST(HeatMethodClosedForm, ConeDistancesUnrollToASector) {
  const double alpha = 0.35, slant = 2;  // total angle 2 pi sin(alpha), about 0.34 of a turn
  const int around = 96, rings = 24;
  const Mesh m = cone(alpha, slant, around, rings);
  // From the apex, the distance is the slant distance.
  std::vector<double> from_apex{0};
  for (int j = 1; j <= rings; ++j)
    for (int i = 0; i < around; ++i) from_apex.push_back(slant * j / rings);
  Heat hm(m, IT::parameters::min_angle(25));
  hm.add_source(vertex_descriptor(0));
  EXPECT_LT(mean_relative_error(distances_of(m, hm), from_apex), 0.02);
  // From a point of a ring: the straight line in the unrolled sector (its angle is below pi).
  const int js = 16;
  const double ss = slant * js / rings;
  std::vector<double> from_ring{ss};
  for (int j = 1; j <= rings; ++j)
    for (int i = 0; i < around; ++i) {
      const double s = slant * j / rings;
      const double phi = std::sin(alpha) * 2 * std::numbers::pi * (std::min)(i, around - i) / around;
      from_ring.push_back(std::sqrt((std::max)(s * s + ss * ss - 2 * s * ss * std::cos(phi), 0.0)));
    }
  hm.clear_sources();
  hm.add_source(vertex_descriptor(std::size_t(1 + (js - 1) * around)));
  EXPECT_LT(mean_relative_error(distances_of(m, hm), from_ring), 0.03);
}

// ---------------------------------------------------------------------------
// Corpus meshes against CGAL's exact polyhedral geodesics.

std::vector<double> exact_geodesic_distances(const Mesh& m, vertex_descriptor source) {
  using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
  CGAL::Surface_mesh_shortest_path<Traits> sp(m);
  sp.add_source_point(source);
  sp.build_sequence_tree();
  std::vector<double> d;
  for (const vertex_descriptor v : m.vertices()) d.push_back(sp.shortest_distance_to_source_points(v).first);
  return d;
}

TEST(HeatMethodCorpus, ErrorsAgainstExactGeodesicsMatchOrBeatCGALsHeatMethod) {
#ifdef INTRINSIC_SANITIZE
  // The oracle does not pass UBSan: CGAL's Heat_method_3 swaps an uninitialized bool
  // (Eigen_sparse_matrix::swap, from Surface_mesh_geodesic_distances_3::build()).
  GTEST_SKIP() << "CGAL's Heat_method_3 reads an uninitialized bool under UBSan";
#endif
  const fs::path dir = INTRINSIC_CGAL_MESHES_DIR;
  std::size_t ran = 0;
  double ours_sum = 0, cgal_sum = 0;
  for (const char* name : {"elephant", "cow", "knot1"}) {
    const fs::path path = dir / (std::string(name) + ".off");
    if (!fs::exists(path)) continue;
    Mesh m;
    IT::IO::read_surface_mesh(path.string(), m);
    const vertex_descriptor source(0);
    const std::vector<double> exact = exact_geodesic_distances(m, source);

    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> cgal(m);
    cgal.add_source(source);
    const double cgal_error = mean_relative_error(distances_of(m, cgal), exact);

    Heat ours(m, IT::parameters::min_angle(25));
    ours.add_source(source);
    const double our_error = mean_relative_error(distances_of(m, ours), exact);
    // Ours without refinement is the same method on the same triangulation as CGAL's.
    Heat plain(m);
    plain.add_source(source);
    const double plain_error = mean_relative_error(distances_of(m, plain), exact);
    std::cout << name << ": CGAL " << cgal_error << ", ours " << plain_error << " (no refinement), " << our_error
              << " (25 degrees)\n";
    EXPECT_LT(our_error, 1.1 * cgal_error) << name;
    EXPECT_LT(plain_error, 1.1 * cgal_error) << name;
    ours_sum += our_error;
    cgal_sum += cgal_error;
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "CGAL data meshes not found in " << INTRINSIC_CGAL_MESHES_DIR;
  EXPECT_LT(ours_sum, cgal_sum);
}

} // namespace
