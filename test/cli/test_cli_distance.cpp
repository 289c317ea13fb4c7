// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic distance`: its JSON line, its CSV (one row per input vertex in
// file order, distances in the file's unit, checked against straight segments
// on a flat grid) and its errors for bad sources.

#include "cli_test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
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

} // namespace
