// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `--progress` (doc/cli.md, "Progress"), run as a subprocess: on every command
// stderr holds updates of the documented form, the last one carrying the
// counts that the JSON line reports, and stdout the same JSON as without it;
// without it stderr is empty; a failing command ends the progress line before
// its one error line. And the errors that say how to go on (doc/cli.md,
// "Errors"): on generated inputs (a bowtie vertex, three faces on an edge, a
// Moebius strip, a zero-area face, two faces of opposite orientation) the
// error line names the flag that accepts the input, and the command with that
// flag succeeds.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;

const std::string blob = (cli_data / "blob.off").string();

// Whether two JSON values are equal, `time_ms` aside; `diff` names the first difference.
bool same_json(const Json& a, const Json& b, std::string& diff, const std::string& at = "") {
  if (a.type != b.type) return (diff = at + ": different types"), false;
  switch (a.type) {
  case Json::Type::null: return true;
  case Json::Type::boolean: return a.b == b.b || ((diff = at), false);
  case Json::Type::number: return a.num == b.num || ((diff = at), false);
  case Json::Type::string: return a.str == b.str || ((diff = at), false);
  case Json::Type::array:
    if (a.arr.size() != b.arr.size()) return (diff = at + ": array sizes"), false;
    for (std::size_t i = 0; i < a.arr.size(); ++i)
      if (!same_json(a.arr[i], b.arr[i], diff, at + "[" + std::to_string(i) + "]")) return false;
    return true;
  case Json::Type::object:
    for (const auto& [k, v] : a.obj) {
      if (k == "time_ms") continue;
      if (!b.has(k)) return (diff = at + "." + k + " missing"), false;
      if (!same_json(v, b[k], diff, at + "." + k)) return false;
    }
    for (const auto& [k, v] : b.obj)
      if (!a.has(k)) return (diff = at + "." + k + " added"), false;
    return true;
  }
  return false;
}

// "D.D s": seconds with one decimal.
bool is_seconds(std::string_view s) {
  const std::size_t dot = s.find('.');
  if (dot == std::string_view::npos || dot == 0 || s.size() != dot + 4 || s.substr(dot + 2) != " s") return false;
  for (std::size_t i = 0; i < dot; ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return std::isdigit(static_cast<unsigned char>(s[dot + 1])) != 0;
}

bool is_phase_name(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::islower(static_cast<unsigned char>(c)) || c == ' ')) return false;
  return true;
}

// The updates of a progress line: stderr is `\r` + update, repeated, each
// padded with spaces over the previous one, and one newline at the end.
std::vector<std::string> progress_updates(const std::string& err) {
  std::vector<std::string> out;
  std::string cur;
  bool started = false;
  for (const char c : err) {
    if (c == '\r' || c == '\n') {
      if (started) out.push_back(cur);
      cur.clear();
      started = c == '\r';
      continue;
    }
    cur += c;
  }
  for (std::string& u : out)
    while (!u.empty() && u.back() == ' ') u.pop_back();
  return out;
}

// Empty if `u` has the documented form of an update before the last:
// `intrinsic: PHASE[: COUNTS], T s[, eta E s]`, else what is wrong.
std::string check_running_update(const std::string& u) {
  const std::string prefix = "intrinsic: ";
  if (u.rfind(prefix, 0) != 0) return "no prefix";
  std::string rest = u.substr(prefix.size());
  std::size_t comma = rest.rfind(", ");
  if (comma == std::string::npos) return "no time";
  if (rest.compare(comma + 2, 4, "eta ") == 0) {
    if (!is_seconds(std::string_view(rest).substr(comma + 6))) return "bad eta";
    rest.resize(comma);
    comma = rest.rfind(", ");
    if (comma == std::string::npos) return "no time before the eta";
  }
  if (!is_seconds(std::string_view(rest).substr(comma + 2))) return "bad time";
  rest.resize(comma);
  const std::size_t colon = rest.find(": ");
  if (!is_phase_name(std::string_view(rest).substr(0, colon))) return "bad phase";
  if (colon != std::string::npos && rest.size() == colon + 2) return "empty counts";
  return "";
}

// Runs `args` with --progress; checks status 0, the JSON line of the run
// without it, the form of every update; returns the last update.
std::string progress_of_success(const std::vector<std::string>& args, Json& json) {
  const Cli_run quiet = run_cli(args);
  SCOPED_TRACE(describe(quiet));
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "") << "stderr must be empty without --progress";
  std::vector<std::string> with = args;
  with.push_back("--progress");
  const Cli_run r = run_cli(with);
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 0);
  json = r.json();
  std::string diff;
  EXPECT_TRUE(same_json(quiet.json(), json, diff)) << "the JSON line differs at " << diff;
  EXPECT_EQ(count_lines(r.err), 1u) << "one line, ended by one newline";
  EXPECT_FALSE(r.err.empty() || r.err.back() != '\n');
  EXPECT_EQ(r.err.rfind('\r', 0), 0u) << "every update starts with a carriage return";
  const std::vector<std::string> updates = progress_updates(r.err);
  if (updates.empty()) {
    ADD_FAILURE() << "no update";
    return "";
  }
  for (std::size_t i = 0; i + 1 < updates.size(); ++i)
    EXPECT_EQ(check_running_update(updates[i]), "") << "update '" << updates[i] << "'";
  const std::string& last = updates.back();
  const std::string done = "intrinsic: done in ";
  EXPECT_EQ(last.rfind(done, 0), 0u) << last;
  EXPECT_TRUE(is_seconds(std::string_view(last).substr(done.size(), last.find(';') - done.size()))) << last;
  return last;
}

std::string number(const Json& j, const std::string& key) { return std::to_string(j[key].count()); }

} // namespace

TEST(CliProgress, DelaunayDrawsThePhasesAndKeepsTheJsonLine) {
  Json j;
  const std::string last = progress_of_success({"delaunay", blob}, j);
  EXPECT_EQ(last.find(';'), std::string::npos) << "no counted phase: " << last;
}

TEST(CliProgress, RefineEndsWithTheCountsOfItsJsonLine) {
  Json j;
  const std::string last = progress_of_success({"refine", blob, "--min-angle", "30"}, j);
  ASSERT_FALSE(j["max_insertions_reached"].b);
  EXPECT_GT(j["inserted_vertices"].count(), 0u);
  const std::string counts = "; refining: " + number(j, "inserted_vertices") + " inserted (" +
                             number(j, "segment_splits") + " segment splits, " + number(j, "removed_vertices") +
                             " removed), 0 bad faces queued";
  EXPECT_NE(last.find(counts), std::string::npos) << last << "\nexpected " << counts;
}

TEST(CliProgress, SimplifyEndsWithTheRemovalsOfItsTarget) {
  Json j;
  const std::string last = progress_of_success({"simplify", blob, "--target-vertices", "20"}, j);
  const std::size_t to_remove = j["input_vertices"].count() - 20;
  const std::string counts = "; simplifying: " + number(j, "removed_vertices") + " of " + std::to_string(to_remove) +
                             " removed, " + number(j, "skipped_vertices") + " skipped, 20 vertices";
  EXPECT_NE(last.find(counts), std::string::npos) << last << "\nexpected " << counts;
}

TEST(CliProgress, CommonSubdivisionEndsWithEveryEdgeAndFace) {
  for (const std::string command : {"delaunay", "refine"}) {
    SCOPED_TRACE(command);
    const fs::path sub = scratch_file("sub", ".off");
    Json j;
    const std::string last = progress_of_success({command, blob, "--common-subdivision", sub.string()}, j);
    const std::string counts = "; building the common subdivision: " + number(j, "edges") + " of " +
                               number(j, "edges") + " edges traced, " + number(j, "faces") + " of " +
                               number(j, "faces") + " faces";
    EXPECT_NE(last.find(counts), std::string::npos) << last << "\nexpected " << counts;
    fs::remove(sub);
  }
}

TEST(CliProgress, AFailureEndsTheProgressLineBeforeItsErrorLine) {
  const Cli_run r = run_cli({"delaunay", (cli_data / "collinear_face.off").string(), "--progress"});
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty());
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 2u);
  const std::vector<std::string> updates = progress_updates(lines[0] + "\n");
  ASSERT_FALSE(updates.empty());
  EXPECT_EQ(updates.back().rfind("intrinsic: stopped after ", 0), 0u) << updates.back();
  EXPECT_NE(updates.back().find(" while building the triangulation"), std::string::npos) << updates.back();
  EXPECT_EQ(lines[1].rfind("intrinsic: error: ", 0), 0u);
  EXPECT_EQ(lines[1].find('\r'), std::string::npos);
  // A usage error comes before any work: no progress, the one error line.
  expect_usage_error(run_cli({"delaunay", blob, "--progress", "--no-such-option"}));
}

TEST(CliProgress, EveryHelpNamesIt) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"delaunay", "--help"}, {"refine", "--help"}, {"simplify", "--help"}}) {
    const Cli_run r = run_cli(args);
    SCOPED_TRACE(describe(r));
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--progress"), std::string::npos);
  }
}

// ---------------------------------------------------------------------------
// Errors that name the flag which accepts the input

namespace {

fs::path write_off(const std::string& stem, const std::string& content) {
  const fs::path p = scratch_file(stem, ".off");
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

// A strip of 2n triangles glued with a half twist (non-orientable).
std::string moebius_off(int n) {
  std::ostringstream os;
  os << "OFF\n" << 2 * n << ' ' << 2 * n << " 0\n";
  for (int i = 0; i < n; ++i) os << i << " 0 0\n";
  for (int i = 0; i < n; ++i) os << i << " 1 0.5\n";
  for (int i = 0; i < n; ++i) {
    const int a = i, b = n + i;
    const int c = (i + 1 < n) ? i + 1 : n, d = (i + 1 < n) ? n + i + 1 : 0;  // the twist swaps the sides
    os << "3 " << a << ' ' << b << ' ' << c << "\n3 " << c << ' ' << b << ' ' << d << '\n';
  }
  return os.str();
}

const std::vector<std::vector<std::string>> commands{{"delaunay"}, {"refine"}, {"simplify", "--target-vertices", "4"}};

std::vector<std::string> with(std::vector<std::string> command, const fs::path& input,
                              const std::vector<std::string>& flags) {
  command.insert(command.begin() + 1, input.string());
  command.insert(command.end(), flags.begin(), flags.end());
  return command;
}

// Each command refuses `input` with `refused_with`, its one error line naming
// every one of `named`, and succeeds with `accepted_with` instead.
void expect_hint(const fs::path& input, const std::vector<std::string>& refused_with,
                 const std::vector<std::string>& named, const std::vector<std::string>& accepted_with) {
  for (const auto& command : commands) {
    SCOPED_TRACE(command[0]);
    for (const std::string& flag : named) expect_error(with(command, input, refused_with), flag);
    const Cli_run r = run_cli(with(command, input, accepted_with));
    SCOPED_TRACE(describe(r));
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out_lines().size(), 1u);
  }
}

} // namespace

TEST(CliErrorHints, NonManifoldVertexNamesAllowNonManifold) {
  // Two triangles touching at vertex 0 only (a bowtie).
  const fs::path p = write_off("bowtie", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n");
  expect_hint(p, {}, {"--allow-non-manifold"}, {"--allow-non-manifold"});
  expect_hint(p, {"--no-repair"}, {"without --no-repair", "--allow-non-manifold"}, {"--allow-non-manifold"});
  fs::remove(p);
}

TEST(CliErrorHints, NonManifoldEdgeNamesAllowNonManifold) {
  // Three triangles on the edge 0-1.
  const fs::path p =
      write_off("three_faces", "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  expect_hint(p, {}, {"--allow-non-manifold"}, {"--allow-non-manifold"});
  expect_hint(p, {"--no-repair"}, {"without --no-repair", "--allow-non-manifold"}, {"--allow-non-manifold"});
  fs::remove(p);
}

TEST(CliErrorHints, DelaunayAlsoNamesTuftedWhichKeepsNonManifoldInput) {
  const fs::path bowtie = write_off("bowtie_tufted", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n");
  const fs::path fins = write_off("three_faces_tufted", "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n"
                                                        "3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  for (const fs::path& p : {bowtie, fins}) {
    SCOPED_TRACE(p.string());
    expect_error({"delaunay", p.string()}, "--tufted");
    const Cli_run r = run_cli({"delaunay", p.string(), "--tufted"});
    SCOPED_TRACE(describe(r));
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out_lines().size(), 1u);
    fs::remove(p);
  }
}

TEST(CliErrorHints, NonOrientableSurfaceNamesAllowNonManifold) {
  const fs::path p = write_off("moebius", moebius_off(8));
  expect_hint(p, {}, {"--allow-non-manifold"}, {"--allow-non-manifold"});
  fs::remove(p);
}

TEST(CliErrorHints, ZeroAreaFaceNamesMollify) {
  // A square with a vertex in the middle of its bottom side and the face of
  // the three collinear bottom vertices: sides 1, 1 and 2.
  const fs::path p = write_off("zero_area", "OFF\n5 4 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 0 0\n"
                                            "3 0 4 3\n3 4 1 2\n3 4 2 3\n3 0 1 4\n");
  expect_hint(p, {}, {"--mollify"}, {"--mollify"});
  fs::remove(p);
}

TEST(CliErrorHints, RepairWithNoRepairNamesIt) {
  // Two triangles both running along the edge from 0 to 1 (inconsistent orientation).
  const fs::path p = write_off("orientation", "OFF\n4 2 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n3 0 1 2\n3 0 1 3\n");
  expect_hint(p, {"--no-repair"}, {"without --no-repair"}, {});
  fs::remove(p);
}

#endif // INTRINSIC_CLI_PATH
