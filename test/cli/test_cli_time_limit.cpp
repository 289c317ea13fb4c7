// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `--time-limit S`, run as a subprocess: a command that cannot finish in S
// seconds (the exact kernel on a CAD mesh whose exact ties are beyond CORE's
// root bounds; a FIFO, which is refused at once) ends soon after S with the error
// contract (status 1, nothing on stdout, one stderr line naming the phase) and
// no output file; a command that finishes in time is unchanged by the limit;
// a limit that is not a positive number is a usage error.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;

const bool sanitized_build = cli_test::cli_is_sanitized();

const std::string small_mesh = std::string(INTRINSIC_TEST_DATA_DIR) + "/cli/blob.off";

struct Timed_run {
  Cli_run run;
  double seconds = 0;
};

Timed_run timed_cli(const std::vector<std::string>& args) {
  const auto t0 = std::chrono::steady_clock::now();
  Timed_run t;
  t.run = run_cli(args);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

// Whether two JSON values are equal, but for the objects under "time_ms".
bool same_but_times(const Json& a, const Json& b) {
  if (a.type != b.type || a.b != b.b || a.num != b.num || a.str != b.str || a.arr.size() != b.arr.size() ||
      a.obj.size() != b.obj.size())
    return false;
  for (std::size_t i = 0; i < a.arr.size(); ++i)
    if (!same_but_times(a.arr[i], b.arr[i])) return false;
  for (const auto& [key, value] : a.obj)
    if (key != "time_ms" && (!b.has(key) || !same_but_times(value, b[key]))) return false;
  return true;
}

// The error contract of a command ended by its limit.
void expect_ended_by_the_limit(const Cli_run& r, const std::string& limit, const std::string& phase) {
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty());
  const std::vector<std::string> lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("intrinsic: error: time limit of " + limit + " s reached while " + phase, 0), 0u);
}

TEST(CliTimeLimit, AFifoAsInputIsRefusedAtOnceWithOrWithoutALimit) {
  // An input that may never arrive is not waited for: a FIFO is not a regular
  // file, refused before it is opened (which would block until a writer comes).
  const fs::path fifo = scratch_file("input", ".off");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path out = scratch_file("out", ".itri");
  for (const std::string command : {"delaunay", "refine", "simplify"})
    for (const bool limit : {false, true}) {
      std::vector<std::string> args{command, fifo.string(), "--out", out.string()};
      if (limit) args.insert(args.end(), {"--time-limit", "100"});
      if (command == "simplify") args.insert(args.end(), {"--target-vertices", "10"});
      const Timed_run t = timed_cli(args);
      SCOPED_TRACE(describe(t.run));
      EXPECT_EQ(t.run.status, 1);
      EXPECT_TRUE(t.run.out.empty());
      ASSERT_EQ(t.run.err_lines().size(), 1u);
      EXPECT_NE(t.run.err.find("is not a regular file (a FIFO)"), std::string::npos);
      EXPECT_LT(t.seconds, 20.0);
      EXPECT_FALSE(fs::exists(out));
    }
  fs::remove(fifo);
}

// Whether the exact kernel finishes cheese.off or not, the limit holds: either
// the JSON line and both outputs, or the error line and neither, within the
// limit and a margin for starting and reading.
TEST(CliTimeLimit, TheExactKernelOnACadMeshFinishesOrEndsAtTheLimitWithoutOutputs) {
  if (sanitized_build) GTEST_SKIP() << "exact kernel runs are skipped in sanitizer builds";
  const fs::path cheese = fs::path(INTRINSIC_CGAL_MESHES_DIR) / "cheese.off";
  if (!fs::exists(cheese)) GTEST_SKIP() << "CGAL data meshes not found in " << INTRINSIC_CGAL_MESHES_DIR;
  const fs::path out = scratch_file("out", ".itri"), sub = scratch_file("subdivision", ".off");
  const Timed_run t = timed_cli({"delaunay", cheese.string(), "--kernel", "exact", "--time-limit", "3", "--out",
                                 out.string(), "--common-subdivision", sub.string()});
  SCOPED_TRACE(describe(t.run));
  if (t.run.status == 0) {
    EXPECT_TRUE(fs::exists(out));
    EXPECT_TRUE(fs::exists(sub));
  } else {
    expect_ended_by_the_limit(t.run, "3", "");
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(sub));
    EXPECT_LT(t.seconds, 20.0);
  }
  fs::remove(out);
  fs::remove(sub);
}

TEST(CliTimeLimit, ACommandThatFinishesInTimeIsUnchanged) {
  for (const std::string command : {"delaunay", "refine", "simplify"}) {
    std::vector<std::string> args{command, small_mesh};
    if (command == "simplify") args.insert(args.end(), {"--target-vertices", "20"});
    const Cli_run plain = run_cli(args);
    args.insert(args.end(), {"--time-limit", "600"});
    const Cli_run limited = run_cli(args);
    SCOPED_TRACE(describe(limited));
    ASSERT_EQ(plain.status, 0);
    ASSERT_EQ(limited.status, 0);
    EXPECT_TRUE(limited.err.empty());
    EXPECT_TRUE(same_but_times(plain.json(), limited.json()));
  }
}

TEST(CliTimeLimit, ALimitThatIsNotAPositiveNumberIsAUsageError) {
  for (const std::string v : {"0", "-1", "abc", "inf", "nan", ""}) {
    const Cli_run r = run_cli({"delaunay", small_mesh, "--time-limit", v});
    SCOPED_TRACE(describe(r));
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err_lines().size(), 1u);
    EXPECT_NE(r.err.find("--time-limit"), std::string::npos);
  }
}

} // namespace

#else
TEST(CliTimeLimit, Unavailable) { GTEST_SKIP() << "the intrinsic CLI target is not built"; }
#endif
