// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic parameterize`: its JSON line, its OBJ (read by the reader written
// from the format doc/cli.md describes, test/support/uv_obj_reader.h: `v` on
// the input, `vt` in the unit square, polygonal faces `f v/vt ...`, every one
// counterclockwise in uv, the polygons tiling the input's area), its common
// subdivision file, and its errors.

#include "cli_test_helpers.h"
#include "support/uv_obj_reader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cli_test;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

intrinsic_test::Uv_obj read_obj(const fs::path& p) {
  std::ifstream in(p);
  return intrinsic_test::read_uv_obj(in);
}

double mesh_area(const fs::path& p) {
  Mesh m;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(p.string(), m)) << p;
  return CGAL::Polygon_mesh_processing::area(m);
}

const fs::path wavy = cli_data / "wavy.off";  // a 7 x 7 height field: one boundary loop, 49 vertices

TEST(CliParameterize, TheDiskOfAHeightFieldConvergesWithNoFlippedTriangle) {
  const Cli_run r = run_cli({"parameterize", wavy.string(), "--target", "disk"});
  SCOPED_TRACE(describe(r));
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(json_raw_value(r.out, "command"), "\"parameterize\"");
  EXPECT_EQ(json_raw_value(r.out, "target"), "\"disk\"");
  EXPECT_EQ(json_raw_value(r.out, "boundary"), "\"circle\"");
  EXPECT_EQ(json_raw_value(r.out, "converged"), "true");
  EXPECT_EQ(json_number(r.out, "vertices"), 49);
  EXPECT_EQ(json_number(r.out, "cone_vertices"), 0);
  EXPECT_EQ(json_raw_value(r.out, "method"), "\"double\"");
  EXPECT_GE(json_number(r.out, "boundary_updates"), 0);
  EXPECT_LE(json_number(r.out, "max_angle_error"), 1e-9);
  EXPECT_GE(json_number(r.out, "newton_iterations"), 1);
  EXPECT_GE(json_number(r.out, "ptolemy_flips"), 0);
  EXPECT_EQ(json_number(r.out, "flipped_triangles"), 0);
  EXPECT_EQ(json_raw_value(r.out, "simple_boundary"), "true");
  EXPECT_GE(json_number(r.out, "solve"), 0);

  const Cli_run fixed = run_cli({"parameterize", wavy.string(), "--target", "disk", "--boundary", "fixed"});
  SCOPED_TRACE(describe(fixed));
  ASSERT_EQ(fixed.status, 0);
  EXPECT_EQ(json_raw_value(fixed.out, "boundary"), "\"fixed\"");
  EXPECT_EQ(json_raw_value(fixed.out, "converged"), "true");
  EXPECT_EQ(json_number(fixed.out, "flipped_triangles"), 0);
}

TEST(CliParameterize, TheObjTilesTheInputWithCounterclockwisePolygonsInTheUnitSquare) {
  const fs::path obj = scratch_file("map", ".obj"), cs = scratch_file("map_cs", ".off");
  const Cli_run r = run_cli({"parameterize", wavy.string(), "--target", "disk", "--out", obj.string(),
                             "--common-subdivision", cs.string()});
  SCOPED_TRACE(describe(r));
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(json_number(r.out, "flipped_polygons"), 0);
  const intrinsic_test::Uv_obj m = read_obj(obj);
  ASSERT_FALSE(m.f.empty());
  EXPECT_EQ(double(m.f.size()), json_number(r.out, "common_subdivision_faces"));
  for (const auto& t : m.vt) {
    EXPECT_GE(t[0], -1e-12);
    EXPECT_LE(t[0], 1 + 1e-12);
    EXPECT_GE(t[1], -1e-12);
    EXPECT_LE(t[1], 1 + 1e-12);
  }
  double area_3d = 0, area_uv = 0;
  std::map<std::pair<std::size_t, std::size_t>, int> edge_uses;
  for (const auto& face : m.f) {
    ASSERT_GE(face.size(), 3u);
    std::array<double, 3> normal{0, 0, 0};
    double twice_uv = 0;
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::size_t a = face[k][0], ta = face[k][1];
      const std::size_t b = face[(k + 1) % face.size()][0], tb = face[(k + 1) % face.size()][1];
      ASSERT_LT(a, m.v.size());
      ASSERT_LT(ta, m.vt.size());
      ASSERT_LT(b, m.v.size());
      ASSERT_LT(tb, m.vt.size());
      const auto &p = m.v[a], &q = m.v[b];
      normal[0] += p[1] * q[2] - p[2] * q[1];
      normal[1] += p[2] * q[0] - p[0] * q[2];
      normal[2] += p[0] * q[1] - p[1] * q[0];
      twice_uv += m.vt[ta][0] * m.vt[tb][1] - m.vt[tb][0] * m.vt[ta][1];
      ++edge_uses[{(std::min)(a, b), (std::max)(a, b)}];
    }
    EXPECT_GT(twice_uv, 0) << "a polygon is not counterclockwise in uv";
    area_3d += 0.5 * std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    area_uv += 0.5 * twice_uv;
  }
  // The polygons tile the input (areas agree) and form a surface (every edge in one or two of them).
  const double input_area = mesh_area(wavy);
  EXPECT_NEAR(area_3d, input_area, 1e-9 * input_area);
  EXPECT_GT(area_uv, 0);
  for (const auto& [e, uses] : edge_uses) EXPECT_LE(uses, 2);
  // The common subdivision file is the same subdivision on the input.
  EXPECT_NEAR(mesh_area(cs), input_area, 1e-9 * input_area);
}

// Meshes of the corpus the solver on the open disk did not solve (a corner
// opposite a boundary edge reaching pi): through the double they converge, and
// the OBJ tiles the input with counterclockwise polygons.
TEST(CliParameterize, DisksTheOpenSolverStalledOnConvergeThroughTheDouble) {
  const fs::path dir = INTRINSIC_CGAL_MESHES_DIR;
  for (const char* name : {"hedra_open.off", "negative.off", "patch-23.off"}) {
    const fs::path mesh = dir / name;
    if (!fs::exists(mesh)) GTEST_SKIP() << "no corpus at " << dir;
    for (const char* boundary : {"circle", "fixed"}) {
      const fs::path obj = scratch_file("stalled", ".obj");
      const Cli_run r = run_cli({"parameterize", mesh.string(), "--target", "disk", "--boundary", boundary, "--out",
                                 obj.string()});
      SCOPED_TRACE(describe(r));
      ASSERT_EQ(r.status, 0);
      EXPECT_EQ(json_raw_value(r.out, "converged"), "true");
      EXPECT_EQ(json_number(r.out, "flipped_triangles"), 0);
      EXPECT_EQ(json_number(r.out, "flipped_polygons"), 0);
      EXPECT_EQ(json_raw_value(r.out, "simple_boundary"), "true");
      const intrinsic_test::Uv_obj m = read_obj(obj);
      double area_3d = 0;
      for (const auto& face : m.f) {
        std::array<double, 3> normal{0, 0, 0};
        double twice_uv = 0;
        for (std::size_t k = 0; k < face.size(); ++k) {
          const auto &p = m.v[face[k][0]], &q = m.v[face[(k + 1) % face.size()][0]];
          const auto &a = m.vt[face[k][1]], &b = m.vt[face[(k + 1) % face.size()][1]];
          normal[0] += p[1] * q[2] - p[2] * q[1];
          normal[1] += p[2] * q[0] - p[0] * q[2];
          normal[2] += p[0] * q[1] - p[1] * q[0];
          twice_uv += a[0] * b[1] - b[0] * a[1];
        }
        EXPECT_GT(twice_uv, 0);
        area_3d += 0.5 * std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      }
      const double input_area = mesh_area(mesh);
      EXPECT_NEAR(area_3d, input_area, 1e-9 * input_area);
    }
  }
}

TEST(CliParameterize, TargetsOtherThanTheDiskAndClosedMeshesAreErrors) {
  expect_usage_error(run_cli({"parameterize", wavy.string(), "--target", "sphere"}));
  expect_usage_error(run_cli({"parameterize", wavy.string(), "--target", "cones"}));
  expect_usage_error(run_cli({"parameterize", wavy.string()}));
  expect_usage_error(run_cli({"parameterize", wavy.string(), "--target", "disk", "--boundary", "square"}));
  expect_error({"parameterize", (cli_data / "blob.off").string(), "--target", "disk"}, "boundary");
}

} // namespace
