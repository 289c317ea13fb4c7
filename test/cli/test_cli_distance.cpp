// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic distance`: its JSON line, its CSV (one row per input vertex in
// file order, distances in the file's unit, checked against straight segments
// on a flat grid) and its errors for bad sources. `intrinsic path`: its JSON
// line, its OBJ polyline (the straight segment on a flat grid, in the file's
// unit; with --bezier the plane's subdivided control polygon) and its errors
// for bad endpoints and control vertices.

#include "cli_test_helpers.h"
#include "support/plane_Bezier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cli_test;

// A flat n x n grid of rectangles `step` by `step / 3` (z = 0; its triangles
// have angles of 18 degrees, so refinement at 25 inserts vertices) as an OFF
// file; vertex (i, j) is number j (n + 1) + i.
fs::path write_flat_grid(int n, double step) {
  const fs::path p = scratch_file("grid", ".off");
  std::ofstream f(p);
  f << "OFF\n" << (n + 1) * (n + 1) << ' ' << 2 * n * n << " 0\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) f << i * step << ' ' << j * step / 3 << " 0\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      f << "3 " << a << ' ' << b << ' ' << c << "\n3 " << a << ' ' << c << ' ' << d << '\n';
    }
  return p;
}

std::vector<std::pair<std::size_t, double>> read_csv(const fs::path& p, std::string& header) {
  std::ifstream f(p);
  std::getline(f, header);
  std::vector<std::pair<std::size_t, double>> rows;
  std::string line;
  while (std::getline(f, line)) {
    const std::size_t comma = line.find(',');
    rows.emplace_back(std::stoul(line.substr(0, comma)), std::stod(line.substr(comma + 1)));
  }
  return rows;
}

TEST(CliDistance, WritesOneRowPerInputVertexInFileOrderWithStraightDistances) {
  const int n = 16;
  const double step = 250;  // distances come back in the file's unit
  const fs::path in = write_flat_grid(n, step), out = scratch_file("dist", ".csv");
  const std::size_t source = (n / 2) * (n + 1) + n / 2;
  for (const std::string refine : {"0", "25"}) {
    const Cli_run r = run_cli({"distance", in.string(), "--source", std::to_string(source), "--refine", refine,
                               "--out", out.string()});
    ASSERT_EQ(r.status, 0) << describe(r);
    const Json j = r.json();
    EXPECT_EQ(j["command"].str, "distance");
    ASSERT_EQ(j["sources"].arr.size(), 1u);
    EXPECT_EQ(j["sources"].arr[0].count(), source);
    EXPECT_EQ(j["vertices"].count(), std::size_t((n + 1) * (n + 1)));
    for (const char* key : {"build", "flip", "refine", "factor", "solve"})
      EXPECT_GE(j["time_ms"][key].number(), 0) << key;
    if (refine == "25") {
      EXPECT_GT(j["triangulation_vertices"].count(), j["vertices"].count());
    }

    std::string header;
    const auto rows = read_csv(out, header);
    EXPECT_EQ(header, "vertex,distance");
    ASSERT_EQ(rows.size(), std::size_t((n + 1) * (n + 1)));
    double largest = 0, error = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_EQ(rows[k].first, k);
      const double dx = double(int(k) % (n + 1) - n / 2), dy = double(int(k) / (n + 1) - n / 2);
      const double exact = step * std::hypot(dx, dy / 3);
      if (k != source) error += std::abs(rows[k].second - exact) / exact;
      largest = (std::max)(largest, rows[k].second);
    }
    EXPECT_EQ(rows[source].second, 0.0);
    EXPECT_LT(error / double(rows.size() - 1), 0.06) << "refine " << refine;
    EXPECT_NEAR(j["max_distance"].number(), largest, 1e-9 * largest);
  }
}

TEST(CliDistance, SeveralSourcesAreListedOnce) {
  const fs::path in = write_flat_grid(6, 1);
  const Cli_run r = run_cli({"distance", in.string(), "--source", "0,48,0"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const Json j = r.json();
  ASSERT_EQ(j["sources"].arr.size(), 2u);
  EXPECT_EQ(j["sources"].arr[1].count(), 48u);
  EXPECT_GT(j["max_distance"].number(), 0);
  EXPECT_LT(j["max_distance"].number(), std::hypot(6.0, 2.0));
}

TEST(CliDistance, BadSourcesAreOneLineErrors) {
  const fs::path in = write_flat_grid(4, 1);
  expect_error({"distance", in.string(), "--source", "25"}, "source vertex 25");
  expect_error({"distance", in.string(), "--source", "1,-2"}, "bad source '-2'");
  expect_error({"distance", in.string(), "--source", "x"}, "bad source 'x'");
  expect_error({"distance", in.string(), "--source", "1,"}, "bad source ''");
  expect_error({"distance", in.string()}, "--source");
  expect_error({"distance", in.string(), "--source", "0", "--refine", "40"}, "--refine");
  expect_usage_error(run_cli({"distance", in.string(), "--source", "99"}));
}

// ---------------------------------------------------------------------------
// intrinsic path

struct Obj_polyline {
  std::vector<std::array<double, 3>> points;
  std::vector<std::size_t> line;  // the indices of the 'l' line, from 1
};

Obj_polyline read_obj_polyline(const fs::path& p) {
  std::ifstream f(p);
  Obj_polyline o;
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      std::array<double, 3> x{};
      s >> x[0] >> x[1] >> x[2];
      o.points.push_back(x);
    } else if (tag == "l") {
      std::size_t i = 0;
      while (s >> i) o.line.push_back(i);
    }
  }
  return o;
}

TEST(CliPath, APathOnAFlatGridIsTheStraightSegmentInTheFileUnit) {
  const int n = 12;  // rows at multiples of 3 are exact in the file: the endpoints below are
  const double step = 250;
  const fs::path in = write_flat_grid(n, step), out = scratch_file("path", ".obj");
  // From vertex (0, 0) to vertex (n, n/2): not along the grid's diagonals.
  const std::size_t to = (n / 2) * (n + 1) + n;
  for (const std::string kernel : {"filtered", "exact"}) {
    const Cli_run r = run_cli({"path", in.string(), "--from", "0", "--to", std::to_string(to), "--out", out.string(),
                               "--kernel", kernel});
    ASSERT_EQ(r.status, 0) << describe(r);
    const Json j = r.json();
    EXPECT_EQ(j["command"].str, "path");
    EXPECT_EQ(j["kernel"].str, kernel);
    const double straight = std::hypot(n * step, (n / 2) * step / 3);
    EXPECT_NEAR(j["length"].number(), straight, 1e-9 * straight) << kernel;
    EXPECT_GT(j["initial_length"].number(), straight * 1.01);
    EXPECT_GT(j["flips"].count(), 0u);
    EXPECT_GE(j["segments"].count(), 1u);
    EXPECT_TRUE(j["converged"].b);
    EXPECT_GE(j["time_ms"]["total"].number(), 0);
    const Obj_polyline o = read_obj_polyline(out);
    ASSERT_GE(o.points.size(), 2u);
    EXPECT_EQ(j["points"].count(), o.points.size());
    ASSERT_EQ(o.line.size(), o.points.size());
    for (std::size_t i = 0; i < o.line.size(); ++i) EXPECT_EQ(o.line[i], i + 1);
    const std::array<double, 3> a{0, 0, 0}, b{n * step, (n / 2) * step / 3, 0};
    EXPECT_EQ(o.points.front(), a);
    EXPECT_EQ(o.points.back(), b);
    double along = 0;
    for (std::size_t i = 0; i < o.points.size(); ++i) {
      const auto& p = o.points[i];
      // On the segment: the cross product with its direction vanishes, z stays 0.
      EXPECT_NEAR(p[0] * b[1] - p[1] * b[0], 0, 1e-9 * straight * straight);
      EXPECT_EQ(p[2], 0);
      if (i > 0) along += std::hypot(p[0] - o.points[i - 1][0], p[1] - o.points[i - 1][1]);
    }
    EXPECT_NEAR(along, j["length"].number(), 1e-9 * straight);
    EXPECT_EQ(j["steiner_points"].count(), 2u);
    EXPECT_EQ(j["start_paths"].count(), 3u);
  }
  // The paper's start (the shortest edge path, one start) finds the same segment on a flat grid.
  const Cli_run r = run_cli({"path", in.string(), "--from", "0", "--to", std::to_string(to), "--steiner-points", "0",
                             "--start-paths", "1"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["steiner_points"].count(), 0u);
  EXPECT_EQ(r.json()["start_paths"].count(), 1u);
  const double straight = std::hypot(n * step, (n / 2) * step / 3);
  EXPECT_NEAR(r.json()["length"].number(), straight, 1e-9 * straight);
}

// The distance from p to the polyline q (2D).
double distance_to_polyline(const std::array<double, 3>& p, const std::vector<std::array<double, 2>>& q) {
  double d = 1e300;
  for (std::size_t i = 1; i < q.size(); ++i) {
    const double ux = q[i][0] - q[i - 1][0], uy = q[i][1] - q[i - 1][1], wx = p[0] - q[i - 1][0],
                 wy = p[1] - q[i - 1][1];
    const double s = std::clamp((ux * wx + uy * wy) / (ux * ux + uy * uy), 0.0, 1.0);
    d = std::min(d, std::hypot(wx - s * ux, wy - s * uy));
  }
  return d;
}

TEST(CliPath, ABezierCurveOnAFlatGridIsThePlaneControlPolygonSubdivided) {
  const int n = 12;
  const double step = 250;
  const fs::path in = write_flat_grid(n, step), out = scratch_file("bezier", ".obj");
  const auto at = [&](int i, int j) { return std::size_t(j * (n + 1) + i); };
  // Rows at multiples of 3 are exact in the file (its y coordinates are j * step / 3 at 6 digits).
  const std::vector<std::array<int, 2>> control{{1, 3}, {2, 12}, {10, 0}, {11, 9}};
  std::string list;
  for (const auto& c : control) {
    if (!list.empty()) list += ',';
    list += std::to_string(at(c[0], c[1]));
  }
  const unsigned rounds = 3;
  // The exact kernel: with double lengths a flip beside a midpoint split into an edge of this grid (whose rows
  // are collinear) can need a face of zero area, and the curve is then reported not converged (doc/geodesics.md).
  const Cli_run r = run_cli({"path", in.string(), "--bezier", list, "--rounds", std::to_string(rounds), "--out",
                             out.string(), "--kernel", "exact"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const Json j = r.json();
  EXPECT_EQ(j["bezier"].str, list);
  EXPECT_EQ(j["rounds"].count(), rounds);
  EXPECT_EQ(j["from"].count(), at(1, 3));
  EXPECT_EQ(j["to"].count(), at(11, 9));
  EXPECT_EQ(j["polygon_vertices"].count(), 3u * (1u << rounds) + 1);
  EXPECT_GT(j["inserted_vertices"].count(), 0u);
  EXPECT_TRUE(j["converged"].b);
  // The plane's de Casteljau subdivision, in the file's unit (the grid's cells are step by step / 3).
  std::vector<std::array<double, 2>> plane_control;
  for (const auto& c : control) plane_control.push_back({c[0] * step, c[1] * step / 3});
  const auto polygon = intrinsic_test::plane_Bezier_polygon(plane_control, rounds);
  double expected_length = 0;
  for (std::size_t i = 1; i < polygon.size(); ++i)
    expected_length += std::hypot(polygon[i][0] - polygon[i - 1][0], polygon[i][1] - polygon[i - 1][1]);
  EXPECT_NEAR(j["length"].number(), expected_length, 1e-6 * expected_length);
  const Obj_polyline o = read_obj_polyline(out);
  ASSERT_GE(o.points.size(), polygon.size());
  EXPECT_EQ(j["points"].count(), o.points.size());
  for (const auto& p : o.points) EXPECT_LT(distance_to_polyline(p, polygon), 1e-6 * step);
  EXPECT_NEAR(o.points.front()[0], polygon.front()[0], 1e-9);
  EXPECT_NEAR(o.points.back()[1], polygon.back()[1], 1e-9);
}

TEST(CliPath, BadEndpointsAreOneLineErrors) {
  const fs::path in = write_flat_grid(4, 1);
  expect_error({"path", in.string(), "--from", "0", "--to", "25"}, "vertex 25");
  expect_usage_error(run_cli({"path", in.string(), "--from", "30", "--to", "1"}));
  expect_error({"path", in.string(), "--from", "3", "--to", "3"}, "same vertex");
  expect_error({"path", in.string(), "--from", "x", "--to", "3"}, "bad vertex 'x'");
  expect_error({"path", in.string(), "--from", "-1", "--to", "3"}, "bad vertex '-1'");
  expect_error({"path", in.string(), "--to", "3"}, "--from");
  expect_error({"path", in.string(), "--from", "3"}, "--to");
  expect_error({"path", in.string(), "--from", "0", "--to", "3", "--steiner-points", "x"}, "bad value 'x'");
  expect_error({"path", in.string(), "--from", "0", "--to", "3", "--steiner-points", "65"}, "bad value '65'");
  expect_error({"path", in.string(), "--from", "0", "--to", "3", "--start-paths", "0"}, "bad value '0'");
  expect_error({"path", in.string(), "--bezier", "3"}, "at least two");
  expect_error({"path", in.string(), "--bezier", "0,x,4"}, "bad vertex 'x'");
  expect_error({"path", in.string(), "--bezier", "0,3,40"}, "vertex 40");
  expect_error({"path", in.string(), "--bezier", "0,3", "--from", "0"}, "drop '--from'");
  expect_error({"path", in.string(), "--bezier", "0,3", "--rounds", "13"}, "bad value '13'");
  expect_error({"path", in.string(), "--from", "0", "--to", "3", "--rounds", "2"}, "needs '--bezier");
  // Two triangles apart: no path between them.
  const fs::path apart = scratch_file("apart", ".off");
  {
    std::ofstream f(apart);
    f << "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n";
  }
  const Cli_run r = run_cli({"path", apart.string(), "--from", "0", "--to", "4"});
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("cannot be reached"), std::string::npos) << r.err;
  const Cli_run c = run_cli({"path", apart.string(), "--bezier", "0,1,5"});
  EXPECT_EQ(c.status, 1) << describe(c);
  EXPECT_NE(c.err.find("vertex 5 cannot be reached"), std::string::npos) << c.err;
}

} // namespace
