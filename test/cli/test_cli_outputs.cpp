// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The outputs of the `intrinsic` tool, run as a subprocess: output paths are
// checked before any work (not the input, not a directory, in an existing
// writable directory, not twice the same file); outputs are written under
// temporary names and renamed at the end, so that a failure, the time limit
// or a signal leaves nothing behind and an existing target untouched; a full
// stdout is one error line; the JSON line is valid UTF-8 whatever bytes the
// file names hold; no file of CORE's in the working directory; and the bounds
// of --odt and --mollify-delta.

#include <gtest/gtest.h>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace {

using namespace cli_test;

const fs::path blob = cli_data / "blob.off";

// An empty directory of its own for one test case, removed with the test's scratch directories at exit.
fs::path fresh_dir(const std::string& name) {
  struct Scratch {
    std::vector<fs::path> dirs;
    ~Scratch() {
      std::error_code ec;
      for (const fs::path& d : dirs) fs::remove_all(d, ec);
    }
  };
  static Scratch scratch;
  const fs::path d = scratch_file(name, ".d");
  fs::remove_all(d);
  fs::create_directories(d);
  scratch.dirs.push_back(d);
  return d;
}

// The names in `dir`, hidden ones included.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream os(p, std::ios::binary);
  os << text;
}

// A wavy grid of n x n squares, each split by a diagonal (an open disk).
std::string grid_off(int n) {
  std::ostringstream os;
  os << "OFF\n" << (n + 1) * (n + 1) << ' ' << 2 * n * n << " 0\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) os << i << ' ' << j << ' ' << ((i * 7 + j * 3) % 5) * 0.13 << '\n';
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      os << "3 " << a << ' ' << b << ' ' << d << "\n3 " << a << ' ' << d << ' ' << c << '\n';
    }
  return os.str();
}

// Runs the CLI with `cwd` as working directory (and `env` prepended, e.g. "TMPDIR=..."); stdout to `stdout_to`
// unless empty.
Cli_run run_cli_in(const fs::path& cwd, const std::vector<std::string>& args, const std::string& env = "",
                   const std::string& stdout_to = "") {
  return run_cli_with("cd " + shell_quote(cwd.string()) + " && " + env + (env.empty() ? "" : " "), args, stdout_to);
}

// The error contract with status 1 and a line holding every needle.
void expect_output_error(const Cli_run& r, const std::vector<std::string>& needles) {
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty());
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("intrinsic: error: ", 0), 0u);
  for (const std::string& n : needles) EXPECT_NE(lines[0].find(n), std::string::npos) << "expected '" << n << "'";
}

// ---------------------------------------------------------------------------
// Checks before any work

// A FIFO nobody writes to as the input: a command that read it would block,
// so an immediate error shows that the outputs were checked first.
TEST(CliOutputs, BadOutputPathsAreRefusedBeforeTheInputIsRead) {
  const fs::path dir = fresh_dir("checks");
  const fs::path fifo = dir / "input.off";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(dir / "sub");
  fs::create_directory(dir / "d.ply");
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases{
      {{"delaunay", "input.off", "--out", "sub"}, {"'--out'", "'sub'", "directory"}},
      {{"refine", "input.off", "--common-subdivision", "sub/../d.ply"}, {"'--common-subdivision'", "directory"}},
      {{"delaunay", "input.off", "--out", "missing/x.itri"}, {"'--out'", "missing/x.itri", "does not exist"}},
      {{"simplify", "input.off", "--target-vertices", "3", "--prolongation", "missing/p.mtx"},
       {"'--prolongation'", "missing/p.mtx", "does not exist"}},
      {{"delaunay", "input.off", "--out", "/proc/x.itri"}, {"'--out'", "/proc/x.itri"}},
      {{"delaunay", "input.off", "--out", "a.off", "--common-subdivision", "./a.off"},
       {"'--common-subdivision'", "'--out'", "same file"}},
      {{"simplify", "input.off", "--target-vertices", "3", "--out", "m", "--prolongation", "sub/../m"},
       {"'--prolongation'", "'--out'", "same file"}},
      {{"delaunay", "input.off", "--out", "input.off"}, {"'--out'", "input file"}},
      {{"refine", "input.off", "--out", "./sub/../input.off"}, {"'--out'", "input file"}},
      {{"simplify", "input.off", "--target-vertices", "3", "--prolongation", "input.off"},
       {"'--prolongation'", "input file"}}};
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--time-limit", "20"});
    const auto t0 = std::chrono::steady_clock::now();
    const Cli_run r = run_cli_in(dir, args);
    expect_output_error(r, c.needles);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    EXPECT_EQ(listing(dir), (std::set<std::string>{"input.off", "sub", "d.ply"})) << describe(r);
  }
}

// The input as an output, through a hard link or a symbolic link: refused, and the input unchanged.
TEST(CliOutputs, TheInputIsNeverAnOutputByAnyName) {
  const fs::path dir = fresh_dir("input");
  fs::copy_file(blob, dir / "in.off");
  fs::create_hard_link(dir / "in.off", dir / "hard.off");
  fs::create_symlink("in.off", dir / "soft.off");
  const std::string original = slurp(dir / "in.off");
  for (const std::string out : {"hard.off", "soft.off"})
    for (const std::string flag : {"--out", "--common-subdivision"}) {
      expect_output_error(run_cli_in(dir, {"delaunay", "in.off", flag, out}), {flag, out, "input file"});
      expect_output_error(run_cli_in(dir, {"refine", "soft.off", flag, "in.off"}), {flag, "in.off", "input file"});
    }
  expect_output_error(run_cli_in(dir, {"simplify", "in.off", "--target-vertices", "5", "--out", "hard.off"}),
                      {"--out", "input file"});
  EXPECT_EQ(slurp(dir / "in.off"), original);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off", "hard.off", "soft.off"}));
}

// ---------------------------------------------------------------------------
// Nothing left behind

// A success leaves exactly the targets, an existing one replaced.
TEST(CliOutputs, ASuccessLeavesTheTargetsOnlyAndReplacesAnExistingOne) {
  const fs::path dir = fresh_dir("success");
  fs::copy_file(blob, dir / "in.off");
  write_text(dir / "cs.ply", "old");
  const Cli_run r = run_cli_in(dir, {"delaunay", "in.off", "--out", "t.itri", "--common-subdivision", "cs.ply"});
  SCOPED_TRACE(describe(r));
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off", "t.itri", "cs.ply"}));
  EXPECT_EQ(slurp(dir / "t.itri").rfind("itri 2", 0), 0u);
  EXPECT_NE(slurp(dir / "cs.ply"), "old");
  EXPECT_EQ(slurp(dir / "cs.ply").rfind("ply", 0), 0u);
  const Cli_run s = run_cli_in(dir, {"simplify", "in.off", "--target-vertices", "20", "--out", "t.itri",
                                     "--prolongation", "p.mtx"});
  ASSERT_EQ(s.status, 0) << describe(s);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off", "t.itri", "cs.ply", "p.mtx"}));
  EXPECT_EQ(slurp(dir / "p.mtx").rfind("%%MatrixMarket", 0), 0u);
}

// The first output is written, the second cannot be (a full device): the
// first is not left behind, and an existing file of its name is untouched.
TEST(CliOutputs, AFailureAfterTheFirstOutputLeavesNothingAndExistingTargetsUntouched) {
  const fs::path dir = fresh_dir("failure");
  fs::copy_file(blob, dir / "in.off");
  for (const std::string command : {"delaunay", "refine"}) {
    const Cli_run fresh = run_cli_in(dir, {command, "in.off", "--common-subdivision", "cs.ply", "--out", "/dev/full"});
    expect_output_error(fresh, {"'--out'", "/dev/full"});
    EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off"}));
    write_text(dir / "cs.ply", "old");
    const Cli_run existing =
        run_cli_in(dir, {command, "in.off", "--common-subdivision", "cs.ply", "--out", "/dev/full"});
    expect_output_error(existing, {"'--out'", "/dev/full"});
    EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off", "cs.ply"}));
    EXPECT_EQ(slurp(dir / "cs.ply"), "old");
    fs::remove(dir / "cs.ply");
  }
  write_text(dir / "t.itri", "old");
  const Cli_run s = run_cli_in(dir, {"simplify", "in.off", "--target-vertices", "20", "--out", "t.itri",
                                     "--prolongation", "/dev/full"});
  expect_output_error(s, {"'--prolongation'", "/dev/full"});
  EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off", "t.itri"}));
  EXPECT_EQ(slurp(dir / "t.itri"), "old");
}

// Past the time limit (the input never arrives) the checked outputs' temporary files are removed.
TEST(CliOutputs, TheTimeLimitLeavesNoTemporaryFile) {
  // An exact refinement of thousands of insertions: far longer than the limit.
  const fs::path dir = fresh_dir("limit");
  write_text(dir / "in.off", grid_off(20));
  write_text(dir / "old.itri", "old");
  const Cli_run r = run_cli_in(dir, {"refine", "in.off", "--kernel", "exact", "--max-circumradius", "0.1",
                                     "--time-limit", "0.5", "--out", "old.itri", "--common-subdivision", "cs.off"});
  expect_output_error(r, {"time limit"});
  EXPECT_EQ(listing(dir), (std::set<std::string>{"in.off", "old.itri"}));
  EXPECT_EQ(slurp(dir / "old.itri"), "old");
}

// Starts the CLI in `cwd` with TMPDIR=`tmp`, stdout discarded, stderr to `err`; returns its pid.
pid_t spawn_cli(const fs::path& cwd, const fs::path& tmp, const std::vector<std::string>& args,
                const fs::path& err = "/dev/null") {
  const char* cli = cli_test::cli_path().c_str();  // before the fork: the child only execs
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  if (::chdir(cwd.c_str()) != 0) ::_exit(127);
  ::setenv("TMPDIR", tmp.c_str(), 1);
  const int null = ::open("/dev/null", O_RDWR);
  ::dup2(null, 0);
  ::dup2(null, 1);
  const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(e >= 0 ? e : null, 2);
  std::vector<char*> argv{const_cast<char*>(cli)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(cli, argv.data());
  ::_exit(127);
}

// Whether some name in `dir` starts with `prefix`, waiting up to `seconds` for one.
bool wait_for_name(const fs::path& dir, const std::string& prefix, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    for (const std::string& n : listing(dir))
      if (n.rfind(prefix, 0) == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// SIGINT or SIGTERM while the exact kernel refines (a long run): the process
// says what it was doing in one line and ends by that signal, its temporary
// files and CORE's directory are removed, an existing target is untouched.
TEST(CliOutputs, ASignalDuringALongRunLeavesNoTemporaryFile) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE("signal " + std::to_string(sig));
    const fs::path dir = fresh_dir("signal"), tmp = fresh_dir("tmpdir");
    write_text(dir / "grid.off", grid_off(20));
    write_text(dir / "old.itri", "old");
    const fs::path err = fresh_dir("stderr") / "stderr.txt";
    const pid_t pid = spawn_cli(dir, tmp, {"refine", "grid.off", "--kernel", "exact", "--max-circumradius", "0.1",
                                           "--out", "old.itri", "--common-subdivision", "cs.off"}, err);
    ASSERT_GT(pid, 0);
    EXPECT_TRUE(wait_for_name(dir, ".old.tmp-", 10));
    EXPECT_TRUE(wait_for_name(tmp, "intrinsic-core-", 10));  // the exact kernel is at work
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(::kill(pid, sig), 0);
    int w = 0;
    ASSERT_EQ(::waitpid(pid, &w, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(w) && WTERMSIG(w) == sig) << "status " << w;
    EXPECT_EQ(listing(dir), (std::set<std::string>{"grid.off", "old.itri"}));
    EXPECT_EQ(slurp(dir / "old.itri"), "old");
    EXPECT_TRUE(listing(tmp).empty());
    // One line that says what the command was doing.
    const std::string said = slurp(err);
    EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
    EXPECT_EQ(said.rfind(std::string("intrinsic: error: interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                             " while refining;", 0), 0u) << said;
  }
}

// ---------------------------------------------------------------------------
// Standard output, file names, CORE

TEST(CliOutputs, AFullStandardOutputIsOneErrorLine) {
  const fs::path dir = fresh_dir("full");
  const Cli_run r = run_cli_in(dir, {"delaunay", blob.string()}, "", "/dev/full");
  expect_output_error(r, {"cannot write the JSON line to standard output"});
}

TEST(CliOutputs, HelpAndVersionIntoAFullStandardOutputAreOneErrorLine) {
  const fs::path dir = fresh_dir("full_help");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"--version"}, {"help", "refine"}, {"delaunay", "--help"}}) {
    const Cli_run r = run_cli_in(dir, args, "", "/dev/full");
    expect_output_error(r, {"cannot write to standard output"});
  }
}

// Whether `s` is well-formed UTF-8 (Unicode's table 3-7).
bool is_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = [&](std::size_t k) -> unsigned { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
    const unsigned c = b(i);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80) n = 1;
    else if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c == 0xE0) n = 3, lo = 0xA0;
    else if (c == 0xED) n = 3, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) n = 3;
    else if (c == 0xF0) n = 4, lo = 0x90;
    else if (c == 0xF4) n = 4, hi = 0x8F;
    else if (c >= 0xF1 && c <= 0xF3) n = 4;
    else return false;
    if (n > 1 && (b(i + 1) < lo || b(i + 1) > hi)) return false;
    for (std::size_t k = 2; k < n; ++k)
      if ((b(i + k) & 0xC0) != 0x80) return false;
    i += n;
  }
  return true;
}

// Python's strict decoder and JSON parser, when python3 is there.
bool python_accepts_json(const std::string& line) {
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) return true;
  const fs::path p = scratch_file("line", ".json");
  write_text(p, line);
  const std::string cmd =
      "python3 -c 'import json,sys; json.loads(open(sys.argv[1], \"rb\").read().decode(\"utf-8\"))' " +
      shell_quote(p.string()) + " 2>/dev/null";
  const int w = std::system(cmd.c_str());
  fs::remove(p);
  return w != -1 && WIFEXITED(w) && WEXITSTATUS(w) == 0;
}

TEST(CliOutputs, FileNamesWithInvalidUtf8GiveValidJsonWithReplacementCharacters) {
  const fs::path dir = fresh_dir("utf8");
  const std::string bad = "in_\xff_\xc3(.off";        // 0xFF never occurs; 0xC3 lacks its second byte
  const std::string good = "in_\xc3\xa9_\xe2\x82\xac.off";  // é and €: kept as they are
  const std::string replaced = "in_\xef\xbf\xbd_\xef\xbf\xbd(.off";
  fs::copy_file(blob, dir / bad);
  fs::copy_file(blob, dir / good);
  const std::string out = "out_\xed\xa0\x80.itri";  // an encoded surrogate: three invalid bytes
  for (const auto& [input, expected] : {std::pair{bad, replaced}, std::pair{good, good}}) {
    const Cli_run r = run_cli_in(dir, {"delaunay", input, "--out", out});
    SCOPED_TRACE(describe(r));
    ASSERT_EQ(r.status, 0);
    const auto lines = r.out_lines();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(is_utf8(lines[0]));
    EXPECT_TRUE(python_accepts_json(lines[0]));
    const Json j = r.json();
    EXPECT_EQ(j["input"].str, expected);
    EXPECT_EQ(j["out"].str, "out_\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd.itri");
    EXPECT_TRUE(fs::exists(dir / out));
  }
}

// The exact kernel in a working directory of its own, with relative paths:
// the outputs land there, and CORE's diagnostics file does not.
TEST(CliOutputs, TheExactKernelLeavesNoCoreDiagnosticsFileAndRelativePathsStillWork) {
  const fs::path dir = fresh_dir("core"), tmp = fresh_dir("coretmp");
  fs::copy_file(blob, dir / "blob.off");
  const std::string env = "TMPDIR=" + shell_quote(tmp.string());
  const Cli_run r = run_cli_in(dir, {"refine", "blob.off", "--kernel", "exact", "--min-angle", "30", "--out", "r.itri",
                                     "--common-subdivision", "cs.off", "--time-limit", "120"}, env);
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_GT(r.json()["inserted_vertices"].count(), 0u);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"blob.off", "r.itri", "cs.off"}));
  EXPECT_TRUE(listing(tmp).empty());
  const Cli_run s = run_cli_in(dir, {"simplify", "blob.off", "--kernel", "exact", "--target-vertices", "50",
                                     "--prolongation", "p.mtx", "--time-limit", "120"}, env);
  ASSERT_EQ(s.status, 0) << describe(s);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"blob.off", "r.itri", "cs.off", "p.mtx"}));
  EXPECT_TRUE(listing(tmp).empty());
}

// ---------------------------------------------------------------------------
// Bounds of --odt and --mollify-delta

TEST(CliOutputs, OdtIsCappedAndStopsOnceConverged) {
  const std::string mesh = blob.string();
  for (const std::string v : {"1000000000", "1001", "18446744073709551616"})
    expect_usage_error(run_cli({"refine", mesh, "--odt", v}));
  const Cli_run capped = run_cli({"refine", mesh, "--odt", "1000", "--min-angle", "30"});
  ASSERT_EQ(capped.status, 0) << describe(capped);
  const std::size_t ran = capped.json()["odt"]["iterations"].count();
  EXPECT_GE(ran, 1u);
  EXPECT_LT(ran, 1000u);  // converged
  // Asking for exactly the rounds that ran gives the same result: the stop only skips rounds that change nothing
  // noticeable, and is reported as the rounds run.
  const Cli_run exact_count = run_cli({"refine", mesh, "--odt", std::to_string(ran), "--min-angle", "30"});
  ASSERT_EQ(exact_count.status, 0);
  const Json a = capped.json(), b = exact_count.json();
  for (const std::string key : {"vertices", "edges", "flips", "inserted_vertices"}) EXPECT_EQ(a[key].num, b[key].num);
  EXPECT_EQ(a["min_angle_deg"].num, b["min_angle_deg"].num);
  EXPECT_EQ(b["odt"]["iterations"].count(), ran);
  EXPECT_EQ(a["odt"]["moves"].count(), b["odt"]["moves"].count());
}

TEST(CliOutputs, MollifyDeltaMustBeInZeroOne) {
  const std::string mesh = (cli_data / "collinear_face.off").string();
  for (const std::string command : {"delaunay", "refine"}) {
    for (const std::string v : {"1e300", "1.5", "0", "-1", "nan", "inf", "x"}) {
      const Cli_run r = run_cli({command, mesh, "--mollify-delta", v});
      expect_usage_error(r);
      EXPECT_NE(r.err.find("(0, 1]"), std::string::npos) << r.err;
    }
    const Cli_run r = run_cli({command, mesh, "--mollify-delta", "1"});
    ASSERT_EQ(r.status, 0) << describe(r);
    const Json j = r.json();
    EXPECT_EQ(j["min_angle_deg"].type, Json::Type::number);
    EXPECT_GT(j["min_angle_deg"].number(), 0.0);
    EXPECT_EQ(j["mollify_delta"].number(), 1.0);
  }
}


// ---------------------------------------------------------------------------
// intrinsic batch: a subcommand over a manifest, one record per mesh

std::vector<Json> read_records(const fs::path& p) {
  std::vector<Json> v;
  for (const std::string& line : Cli_run::lines(slurp(p))) v.push_back(Json_parser(line).parse_document());
  return v;
}

// Equal JSON values, but for the objects under "time_ms" (wall-clock times).
bool same_but_times(const Json& a, const Json& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case Json::Type::object:
      if (a.obj.size() != b.obj.size()) return false;
      for (const auto& [k, v] : a.obj)
        if (k != "time_ms" && (!b.has(k) || !same_but_times(v, b[k]))) return false;
      return true;
    case Json::Type::array:
      if (a.arr.size() != b.arr.size()) return false;
      for (std::size_t i = 0; i < a.arr.size(); ++i)
        if (!same_but_times(a.arr[i], b.arr[i])) return false;
      return true;
    case Json::Type::number: return a.num == b.num;
    case Json::Type::string: return a.str == b.str;
    case Json::Type::boolean: return a.b == b.b;
    default: return true;
  }
}

TEST(CliBatch, EveryMeshOfTheManifestGetsTheSubcommandsOwnLineOrAnErrorRecord) {
  const fs::path dir = scratch_file("batch", "");
  fs::create_directories(dir);
  const fs::path garbage = dir / "garbage.off";
  std::ofstream(garbage) << "OFF\n3 1 0\n0 0 0\n1 0 0\n";  // truncated
  const std::vector<std::string> good{(cli_data / "wavy.off").string(), (cli_data / "blob.off").string(),
                                      (cli_data / "wavy.obj").string(), (cli_data / "quads.obj").string()};
  const fs::path manifest = dir / "meshes.txt";
  {
    std::ofstream m(manifest);
    m << "# a comment, then an empty line\n\n";
    for (const std::string& g : good) m << g << "\n";
    m << "garbage.off\n";           // relative to the manifest's directory
    m << (dir / "missing.off").string() << "\n";
  }
  const fs::path results = dir / "results.jsonl";
  const Cli_run r = run_cli({"batch", manifest.string(), "--command", "refine --min-angle 25", "--jobs", "2",
                             "--out", results.string()});
  SCOPED_TRACE(describe(r));
  ASSERT_EQ(r.status, 0);
  const Json summary = r.json();
  EXPECT_EQ(summary["meshes"].count(), 6u);
  EXPECT_EQ(summary["ran"].count(), 6u);
  EXPECT_EQ(summary["failed"].count(), 2u);
  EXPECT_EQ(summary["succeeded"].count(), 4u);
  const std::vector<Json> records = read_records(results);
  ASSERT_EQ(records.size(), 6u);
  std::set<std::string> inputs;
  for (const Json& rec : records) inputs.insert(rec["input"].str);
  EXPECT_EQ(inputs.size(), 6u) << "one record per mesh";
  for (const Json& rec : records) {
    const std::string& in = rec["input"].str;
    if (in == garbage.string() || in == (dir / "missing.off").string()) {
      EXPECT_TRUE(rec.has("error")) << in;
      EXPECT_EQ(rec["exit_status"].count(), 1u) << in;
      EXPECT_EQ(rec["error"].str.find("intrinsic: error:"), std::string::npos) << "the message, not the prefix";
      continue;
    }
    // the oracle: the same subcommand run directly on that mesh
    const Cli_run direct = run_cli({"refine", in, "--min-angle", "25"});
    ASSERT_EQ(direct.status, 0) << describe(direct);
    EXPECT_TRUE(same_but_times(rec, direct.json())) << in;
  }
}

TEST(CliBatch, ResumesWhereItStoppedAndShardsPartitionTheManifest) {
  const fs::path dir = scratch_file("batch_resume", "");
  fs::create_directories(dir);
  const fs::path manifest = dir / "meshes.txt";
  std::vector<std::string> meshes;
  {
    std::ofstream m(manifest);
    for (const char* f : {"wavy.off", "blob.off", "wavy.obj", "wavy.ply", "wavy.stl", "quads.obj"}) {
      meshes.push_back((cli_data / f).string());
      m << meshes.back() << "\n";
    }
  }
  const fs::path results = dir / "all.jsonl";
  const std::vector<std::string> args{"batch", manifest.string(), "--command", "delaunay", "--out", results.string()};
  ASSERT_EQ(run_cli(args).status, 0);
  ASSERT_EQ(read_records(results).size(), meshes.size());
  // nothing left to do
  {
    const Cli_run again = run_cli(args);
    ASSERT_EQ(again.status, 0) << describe(again);
    EXPECT_EQ(again.json()["skipped"].count(), meshes.size());
    EXPECT_EQ(again.json()["ran"].count(), 0u);
    EXPECT_EQ(read_records(results).size(), meshes.size());
  }
  // a kill while writing: the last record cut in the middle is dropped and its mesh run again
  {
    std::string text = slurp(results);
    const std::size_t last_start = text.rfind('\n', text.size() - 2) + 1;
    const std::string last_input = Json_parser(text.substr(last_start, text.size() - 1 - last_start)).parse_document()["input"].str;
    text.resize(last_start + 20);
    std::ofstream(results, std::ios::binary | std::ios::trunc) << text;
    const Cli_run resumed = run_cli(args);
    ASSERT_EQ(resumed.status, 0) << describe(resumed);
    EXPECT_EQ(resumed.json()["ran"].count(), 1u);
    const std::vector<Json> recs = read_records(results);
    ASSERT_EQ(recs.size(), meshes.size());
    EXPECT_EQ(recs.back()["input"].str, last_input);
  }
  // three shards: disjoint, together the manifest, shard k has the meshes of index k mod 3
  std::multiset<std::string> seen;
  for (int k = 0; k < 3; ++k) {
    const fs::path part = dir / ("part" + std::to_string(k) + ".jsonl");
    const Cli_run s = run_cli({"batch", manifest.string(), "--command", "delaunay", "--shard",
                               std::to_string(k) + "/3", "--out", part.string()});
    ASSERT_EQ(s.status, 0) << describe(s);
    for (const Json& rec : read_records(part)) {
      seen.insert(rec["input"].str);
      const auto at = std::find(meshes.begin(), meshes.end(), rec["input"].str);
      ASSERT_NE(at, meshes.end());
      EXPECT_EQ(std::size_t(at - meshes.begin()) % 3, std::size_t(k));
    }
  }
  EXPECT_EQ(seen, std::multiset<std::string>(meshes.begin(), meshes.end()));
}

TEST(CliBatch, OutputOptionsOfTheSubcommandNeedAPlaceholderAndBadOptionsAreUsageErrors) {
  const fs::path dir = scratch_file("batch_usage", "");
  fs::create_directories(dir);
  const fs::path manifest = dir / "meshes.txt";
  std::ofstream(manifest) << (cli_data / "wavy.off").string() << "\n" << (cli_data / "blob.off").string() << "\n";
  const std::string out = (dir / "r.jsonl").string();
  const std::string m = manifest.string();
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"batch", m, "--out", out},                                          // no --command
           {"batch", m, "--command", "delaunay"},                              // no --out
           {"batch", "--command", "delaunay", "--out", out},                   // no manifest
           {"batch", (dir / "none.txt").string(), "--command", "delaunay", "--out", out},
           {"batch", m, "--command", "batch", "--out", out},                   // no recursion
           {"batch", m, "--command", "delaunay --out same.itri", "--out", out},
           {"batch", m, "--command", "delaunay", "--jobs", "0", "--out", out},
           {"batch", m, "--command", "delaunay", "--shard", "3/3", "--out", out},
           {"batch", m, "--command", "delaunay", "--shard", "1", "--out", out},
           {"batch", m, "--command", "delaunay 'unterminated", "--out", out},
           {"batch", m, "--command", "delaunay", "--frobnicate", "--out", out}})
    expect_usage_error(run_cli(bad));
  EXPECT_FALSE(fs::exists(out)) << "a usage error writes nothing";
  // with a placeholder, each mesh writes its own file
  const Cli_run r = run_cli({"batch", m, "--command", "delaunay --out " + (dir / "{stem}-{index}.itri").string(),
                             "--out", out});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["failed"].count(), 0u);
  EXPECT_TRUE(fs::exists(dir / "wavy-0.itri"));
  EXPECT_TRUE(fs::exists(dir / "blob-1.itri"));
}

TEST(CliBatchSlow, CorpusMeshesEachGetARecord) {
  const fs::path corpus(INTRINSIC_CGAL_MESHES_DIR);
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "CGAL's data meshes not found";
  // the corpus's OFF files up to 200 kB (109 of its 138 OFF files): seconds of refinement
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(corpus))
    if (e.is_regular_file() && e.path().extension() == ".off" && e.file_size() < 200000) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 20u);
  const fs::path dir = scratch_file("batch_corpus", "");
  fs::create_directories(dir);
  const fs::path manifest = dir / "corpus.txt", results = dir / "corpus.jsonl";
  {
    std::ofstream m(manifest);
    for (const fs::path& f : files) m << f.string() << "\n";
  }
  const Cli_run r = run_cli({"batch", manifest.string(), "--command", "refine --min-angle 30 --time-limit 20",
                             "--jobs", "2", "--out", results.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  std::set<std::string> recorded;
  std::size_t failed = 0;
  for (const Json& rec : read_records(results)) {
    recorded.insert(rec["input"].str);
    if (rec.has("error")) {
      ++failed;
      std::cout << "  [batch] " << rec["input"].str << ": " << rec["error"].str << "\n";
    } else {
      EXPECT_EQ(rec["command"].str, "refine");
    }
  }
  for (const fs::path& f : files) EXPECT_EQ(recorded.count(f.string()), 1u) << f;
  EXPECT_EQ(r.json()["failed"].count(), failed);
  std::cout << "  [batch] " << files.size() << " corpus meshes, " << failed << " error records, "
            << r.json()["time_ms"]["total"].number() / 1000 << " s\n";
}

} // namespace

#else
TEST(CliOutputs, Unavailable) { GTEST_SKIP() << "the intrinsic CLI target is not built"; }
#endif
