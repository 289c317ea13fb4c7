// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic simplify`, run as a subprocess: the JSON keys of the issue, the
// .itri and Matrix Market outputs read back independently (read_itri, a
// small Matrix Market parser), every kernel, and the usage errors (status 2,
// one line); and that every command takes the three kernels.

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

const std::vector<std::string> kernels{"filtered", "double", "exact"};

// CGAL's CORE (behind the exact kernel) relies on signed integer overflow in
// its extLong arithmetic, which UBSan reports as fatal: exact runs of deep
// expressions are skipped in sanitizer builds (as in test_cli.cpp).
const bool sanitized_build = cli_test::cli_is_sanitized();

// A Matrix Market prolongation read back independently: its size, and
// whether its entries are in range, nonnegative, as many as announced, and
// every row sums to 1 within 1e-12 (empty if so).
struct Read_matrix {
  std::size_t rows = 0, cols = 0;
  std::string problem;
};

Read_matrix read_prolongation(const fs::path& path) {
  Read_matrix m;
  std::ifstream is(path);
  std::string line;
  std::getline(is, line);
  if (line != "%%MatrixMarket matrix coordinate real general") m.problem = "bad header '" + line + "'";
  while (std::getline(is, line) && !line.empty() && line[0] == '%') {}
  std::istringstream head(line);
  std::size_t nnz = 0;
  head >> m.rows >> m.cols >> nnz;
  std::vector<double> sum(m.rows, 0.0);
  std::size_t read = 0, i = 0, k = 0;
  double x = 0;
  while (is >> i >> k >> x) {
    ++read;
    if (i < 1 || i > m.rows || k < 1 || k > m.cols) m.problem = "entry out of range";
    else if (!(x >= 0)) m.problem = "negative entry";
    else sum[i - 1] += x;
  }
  if (read != nnz) m.problem = std::to_string(read) + " entries, " + std::to_string(nnz) + " announced";
  for (std::size_t r = 0; r < m.rows && m.problem.empty(); ++r)
    if (std::abs(sum[r] - 1) > 1e-12) m.problem = "row " + std::to_string(r + 1) + " sums to " + std::to_string(sum[r]);
  return m;
}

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
  for (const char* cost : {"curvature", "area", "mixed:0.25", "transport", "transport:0.3"}) {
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
      {"simplify", mesh, "--target-vertices", "10", "--cost", "transport:-1"},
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

TEST(CliSimplify, EveryKernelReachesTheTargetAndWritesItriAndProlongation) {
  // 66 vertices to 50: the current exact kernel's cost grows quickly with the
  // removals (expressions nest deeper with every scaling and flip).
  for (const std::string& kernel : kernels) {
    SCOPED_TRACE(kernel);
    if (kernel == "exact" && sanitized_build) continue;
    const fs::path itri = scratch_file("coarse_" + kernel, ".itri"), mtx = scratch_file("P_" + kernel, ".mtx");
    const Cli_run r = run_cli({"simplify", mesh, "--target-vertices", "50", "--kernel", kernel, "--out",
                               itri.string(), "--prolongation", mtx.string(), "--check"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = r.json();
    EXPECT_EQ(j["kernel"].str, kernel);
    EXPECT_EQ(j["vertices"].count(), 50u);
    EXPECT_EQ(j["removed_vertices"].count(), j["input_vertices"].count() - 50);
    EXPECT_TRUE(j["valid"].b);
    // With exact predicates (filtered, exact) the result is Delaunay by the
    // exact predicate: for the exact kernel, its own on its exact lengths.
    if (kernel != "double") {
      EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
    }
    // The .itri reads back valid, with the reported counts and the kernel named.
    const auto back = IT::IO::read_itri(itri.string());
    EXPECT_TRUE(back.triangulation.is_valid());
    EXPECT_EQ(back.triangulation.number_of_vertices(), 50u);
    EXPECT_EQ(back.triangulation.number_of_faces(), j["faces"].count());
    EXPECT_NE(slurp(itri).find("kernel " + kernel), std::string::npos);
    // The prolongation: input vertices x 50, rows summing to 1.
    const Read_matrix P = read_prolongation(mtx);
    EXPECT_EQ(P.problem, "");
    EXPECT_EQ(P.rows, j["input_vertices"].count());
    EXPECT_EQ(P.cols, 50u);
    fs::remove(itri);
    fs::remove(mtx);
  }
}

TEST(CliSimplify, BadKernelIsAUsageErrorOnOneLine) {
  const std::vector<std::vector<std::string>> bad = {
      {"simplify", mesh, "--target-vertices", "10", "--kernel", "foo"},
      {"simplify", mesh, "--target-vertices", "10", "--kernel=Exact"},
      {"simplify", mesh, "--target-vertices", "10", "--kernel"},
      {"simplify", mesh, "--target-vertices", "10", "--kernel", "--check"}};
  for (const auto& args : bad) {
    SCOPED_TRACE(args.back());
    const Cli_run r = run_cli(args);
    expect_usage_error(r);
    EXPECT_NE(r.err.find("kernel"), std::string::npos) << r.err;
  }
  const Cli_run r = run_cli({"simplify", mesh, "--target-vertices", "10", "--kernel", "foo"});
  EXPECT_NE(r.err.find("unknown kernel 'foo' (expected filtered, double or exact)"), std::string::npos) << r.err;
  // --kernel does not bring --common-subdivision with it.
  expect_usage_error(run_cli({"simplify", mesh, "--target-vertices", "10", "--common-subdivision", "x.off"}));
}

TEST(CliSimplify, HelpDocumentsTheKernels) {
  const Cli_run r = run_cli({"simplify", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--kernel filtered|double|exact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Newton"), std::string::npos) << r.out;
}

TEST(CliKernels, EveryCommandAcceptsEveryKernel) {
  const std::string small = (cli_data / "wavy.off").string();
  const std::vector<std::vector<std::string>> commands = {
      {"delaunay", small}, {"refine", small, "--max-insertions", "20"}, {"simplify", small, "--target-vertices", "40"}};
  for (const auto& command : commands) {
    for (const std::string& kernel : kernels) {
      SCOPED_TRACE(command[0] + " --kernel " + kernel);
      if (kernel == "exact" && command[0] == "simplify" && sanitized_build) continue;
      for (const bool equals_form : {false, true}) {
        std::vector<std::string> args = command;
        if (equals_form) args.push_back("--kernel=" + kernel);
        else args.insert(args.end(), {"--kernel", kernel});
        const Cli_run r = run_cli(args);
        ASSERT_EQ(r.status, 0) << describe(r);
        EXPECT_EQ(r.json()["kernel"].str, kernel);
        EXPECT_EQ(r.json()["command"].str, command[0]);
      }
    }
  }
}

#endif
