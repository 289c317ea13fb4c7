// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic simplify`, run as a subprocess: the JSON keys of the issue, the
// .itri and Matrix Market outputs read back independently (read_itri, a
// small Matrix Market parser), and the usage errors (status 2, one line).

#include <CGAL/Intrinsic_triangulations/IO/itri.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;
namespace IT = CGAL::Intrinsic_triangulations;

const std::string mesh = std::string(INTRINSIC_TEST_DATA_DIR) + "/cli/blob.off";

} // namespace

TEST(CliSimplify, ReportsTheResultAndWritesItriAndProlongation) {
  const fs::path itri = scratch_file("coarse", ".itri"), mtx = scratch_file("P", ".mtx");
  const Cli_run r = run_cli({"simplify", mesh, "--target-vertices", "50", "--out", itri.string(), "--prolongation",
                     mtx.string(), "--check"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(count_lines(r.out), 1u);
  const std::string& j = r.out;
  EXPECT_NE(j.find("\"command\":\"simplify\""), std::string::npos);
  EXPECT_EQ(json_number(j, "vertices"), 50);
  const double input = json_number(j, "input_vertices");
  EXPECT_EQ(json_number(j, "removed_vertices"), input - 50);
  EXPECT_EQ(json_number(j, "non_delaunay_edges"), 0);
  for (const char* k : {"loop", "flattening_failed", "not_removable", "last_face"}) EXPECT_GE(json_number(j, k), 0);
  EXPECT_GE(json_number(j, "simplify"), 0);  // time_ms.simplify
  EXPECT_NE(j.find("\"valid\":true"), std::string::npos);
  // The .itri file reads back with 50 vertices and as many faces as reported.
  const auto back = IT::IO::read_itri(itri.string());
  EXPECT_EQ(back.triangulation.number_of_vertices(), 50u);
  EXPECT_EQ(double(back.triangulation.number_of_faces()), json_number(j, "faces"));
  EXPECT_TRUE(back.triangulation.is_valid());
  // Matrix Market: input vertices x 50, nonnegative rows summing to 1.
  std::ifstream is(mtx);
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line, "%%MatrixMarket matrix coordinate real general");
  while (std::getline(is, line) && !line.empty() && line[0] == '%') {}
  std::istringstream head(line);
  std::size_t rows = 0, cols = 0, nnz = 0;
  head >> rows >> cols >> nnz;
  EXPECT_EQ(double(rows), input);
  EXPECT_EQ(cols, 50u);
  std::vector<double> sum(rows, 0.0);
  std::size_t read = 0, i = 0, k = 0;
  double x = 0;
  bool nonnegative = true, in_range = true;
  while (is >> i >> k >> x) {
    ++read;
    if (i < 1 || i > rows || k < 1 || k > cols) { in_range = false; continue; }
    nonnegative = nonnegative && x >= 0;
    sum[i - 1] += x;
  }
  EXPECT_EQ(read, nnz);
  EXPECT_TRUE(in_range);
  EXPECT_TRUE(nonnegative);
  for (std::size_t r0 = 0; r0 < rows; ++r0) EXPECT_NEAR(sum[r0], 1.0, 1e-12) << "row " << r0;
  fs::remove(itri);
  fs::remove(mtx);
}

TEST(CliSimplify, CostOptionsAreAccepted) {
  for (const char* cost : {"curvature", "area", "mixed:0.25"}) {
    const Cli_run r = run_cli({"simplify", mesh, "--target-vertices", "30", "--cost", cost});
    EXPECT_EQ(r.status, 0) << cost << ": " << r.err;
    if (r.status == 0) {
      EXPECT_EQ(json_number(r.out, "vertices"), 30) << cost;
    }
  }
}

TEST(CliSimplify, BadArgumentsAreUsageErrorsOnOneLine) {
  const std::vector<std::vector<std::string>> bad = {
      {"simplify", mesh},
      {"simplify", mesh, "--target-vertices", "0"},
      {"simplify", mesh, "--target-vertices", "ten"},
      {"simplify", mesh, "--target-vertices", "10", "--cost", "volume"},
      {"simplify", mesh, "--target-vertices", "10", "--cost", "mixed:1.5"},
      {"simplify", mesh, "--target-vertices", "10", "--bogus"},
      {"simplify", "--target-vertices", "10"}};
  for (const auto& args : bad) {
    const Cli_run r = run_cli(args);
    SCOPED_TRACE(args.back());
    expect_usage_error(r);
  }
  const Cli_run missing = run_cli({"simplify", "/nonexistent/mesh.off", "--target-vertices", "10"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(count_lines(missing.err), 1u);
}

TEST(CliSimplify, HelpPrintsTheUsage) {
  const Cli_run r = run_cli({"simplify", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--target-vertices"), std::string::npos);
}

#endif
