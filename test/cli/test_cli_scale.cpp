// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Scale invariance of every command, run as a subprocess. Intrinsic geometry
// does not depend on the unit, and multiplying every coordinate by 2^k is
// exact in floating point: for a mesh and the same mesh scaled by 2^k, k in
// -1000..1000 wherever the scaled coordinates are exact, every command gives
// the same JSON line (lengths scaled by 2^k) and the same output files
// (lengths and points scaled by 2^k, bit for bit). A decimal scaling (1e-300
// .. 1e300) rounds the coordinates, so it is checked against the unscaled run
// on a generic mesh: the same counts, and angles that agree to 1e-9 degrees.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;

struct Off_mesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

Off_mesh read_off(const fs::path& p) {
  std::ifstream is(p);
  std::string line;
  std::vector<std::string> body;
  while (std::getline(is, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) body.push_back(line);
  }
  Off_mesh m;
  std::istringstream header(body.at(1));
  std::size_t nv = 0, nf = 0;
  header >> nv >> nf;
  for (std::size_t i = 0; i < nv; ++i) {
    std::istringstream s(body.at(2 + i));
    std::array<double, 3> p{};
    s >> p[0] >> p[1] >> p[2];
    m.points.push_back(p);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    std::istringstream s(body.at(2 + nv + i));
    std::size_t n = 0;
    s >> n;
    std::vector<std::size_t> f(n);
    for (auto& v : f) s >> v;
    m.faces.push_back(f);
  }
  return m;
}

// Writes `m` with every coordinate mapped by `f` (17 significant digits).
template <class F>
void write_off(const Off_mesh& m, const fs::path& p, F&& f) {
  std::ofstream os(p);
  os << "OFF\n" << m.points.size() << ' ' << m.faces.size() << " 0\n";
  char buf[64];
  for (const auto& q : m.points) {
    for (int i = 0; i < 3; ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", f(q[i]));
      os << buf << (i < 2 ? ' ' : '\n');
    }
  }
  for (const auto& face : m.faces) {
    os << face.size();
    for (const auto v : face) os << ' ' << v;
    os << '\n';
  }
}

// Whether every coordinate of `m` times 2^k is a double that gives the coordinate back.
bool exactly_scalable(const Off_mesh& m, int k) {
  for (const auto& p : m.points)
    for (const double x : p)
      if (std::ldexp(std::ldexp(x, k), -k) != x) return false;
  return true;
}

// A height field over a jittered 14 x 14 grid: no four points cocircular, no ties.
Off_mesh generic_height_field() {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Off_mesh m;
  const int n = 14;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i + (i > 0 && i < n - 1 ? jitter(rng) : 0), y = j + (j > 0 && j < n - 1 ? jitter(rng) : 0);
      m.points.push_back({x, y, 0.8 * std::sin(0.5 * x) * std::cos(0.4 * y)});
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const std::size_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      m.faces.push_back({a, b, d});
      m.faces.push_back({a, d, c});
    }
  return m;
}

// The same JSON but for the keys that name files or times, and the lengths
// (mollify_epsilon, max_circumradius), which must be the reference's times 2^k exactly.
void expect_same_json_up_to_scale(const Json& ref, const Json& got, int k, const std::string& where) {
  ASSERT_EQ(ref.type, got.type) << where;
  if (ref.type == Json::Type::object) {
    ASSERT_EQ(ref.obj.size(), got.obj.size()) << where;
    for (const auto& [key, value] : ref.obj) {
      ASSERT_TRUE(got.has(key)) << where << key;
      if (key == "time_ms" || key == "input" || key == "out" || key == "prolongation") continue;
      if (key == "mollify_epsilon" || key == "max_circumradius") {
        EXPECT_EQ(std::ldexp(value.number(), k), got[key].number()) << where << key;
        continue;
      }
      expect_same_json_up_to_scale(value, got[key], k, where + key + ".");
    }
    return;
  }
  EXPECT_EQ(ref.b, got.b) << where;
  EXPECT_EQ(ref.str, got.str) << where;
  if (ref.type == Json::Type::number) {
    EXPECT_EQ(ref.num, got.num) << where;
  }
}

// The records of an .itri file, `e` lengths multiplied by 2^k.
std::vector<std::string> itri_records_scaled(const fs::path& p, int k) {
  std::vector<std::string> out;
  std::istringstream is(slurp(p));
  std::string line;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("e ", 0) == 0) {
      std::istringstream s(line.substr(2));
      double l = 0;
      std::string rest;
      s >> l;
      std::getline(s, rest);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%a", std::ldexp(l, k));
      line = std::string("e ") + buf + rest;
    }
    out.push_back(line);
  }
  return out;
}

struct Command_case {
  std::vector<std::string> args;  // after the input path
  bool itri = false, subdivision = false, prolongation = false;
};

struct Outputs {
  Json json;
  fs::path itri, subdivision, prolongation;
};

Outputs run_case(const fs::path& input, const Command_case& c, const std::string& tag) {
  Outputs o;
  std::vector<std::string> args = {c.args.front(), input.string()};
  args.insert(args.end(), c.args.begin() + 1, c.args.end());
  if (c.itri) {
    o.itri = scratch_file(tag, ".itri");
    args.insert(args.end(), {"--out", o.itri.string()});
  }
  if (c.subdivision) {
    o.subdivision = scratch_file(tag, ".off");
    args.insert(args.end(), {"--common-subdivision", o.subdivision.string()});
  }
  if (c.prolongation) {
    o.prolongation = scratch_file(tag, ".mtx");
    args.insert(args.end(), {"--prolongation", o.prolongation.string()});
  }
  const Cli_run r = run_cli(args);
  if (r.status != 0) throw std::runtime_error(describe(r));
  o.json = r.json();
  return o;
}

void expect_scaled_outputs(const Outputs& ref, const Outputs& got, int k, const std::string& where) {
  expect_same_json_up_to_scale(ref.json, got.json, k, where + ": ");
  if (!ref.itri.empty()) {
    EXPECT_EQ(itri_records_scaled(ref.itri, k), itri_records_scaled(got.itri, 0)) << where;
  }
  if (!ref.subdivision.empty()) {
    const Off_mesh a = read_off(ref.subdivision), b = read_off(got.subdivision);
    ASSERT_EQ(a.points.size(), b.points.size()) << where;
    EXPECT_EQ(a.faces, b.faces) << where;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.points.size(); ++i)
      for (int d = 0; d < 3; ++d) differing += std::ldexp(a.points[i][d], k) != b.points[i][d];
    EXPECT_EQ(differing, 0u) << where << ": common subdivision coordinates not scaled by 2^" << k;
  }
  if (!ref.prolongation.empty()) {
    EXPECT_EQ(slurp(ref.prolongation), slurp(got.prolongation)) << where;
  }
}

const fs::path demo_mesh = fs::path(INTRINSIC_TEST_DATA_DIR) / ".." / ".." / "examples" / "data" / "cad_needles.off";

// Slow under the sanitizers (77 runs of the CLI): the Release suite runs it.
TEST(CliScaleSlow, PowerOfTwoScalingsGiveTheSameResultsAndFiles) {
  const Off_mesh cad = read_off(demo_mesh), degenerate = read_off(cli_data / "collinear_face.off");
  const std::vector<std::pair<const Off_mesh*, Command_case>> cases = {
      {&cad, {{"delaunay"}, true, true, false}},
      {&cad, {{"delaunay", "--kernel", "double"}, true, false, false}},
      {&cad, {{"refine", "--min-angle", "28"}, true, true, false}},
      {&cad, {{"refine", "--max-circumradius", "3", "--max-insertions", "300"}, false, false, false}},
      {&cad, {{"simplify", "--target-vertices", "60"}, true, false, true}},
      {&degenerate, {{"delaunay", "--mollify-delta", "0.01"}, true, false, false}},
      {&degenerate, {{"refine", "--kernel", "exact", "--mollify"}, true, true, false}},
  };
  int compared = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& [mesh, command] = cases[c];
    const fs::path in0 = scratch_file("in0", ".off");
    write_off(*mesh, in0, [](double x) { return x; });
    const Outputs ref = run_case(in0, command, "ref");
    for (const int k : {-1000, -600, -260, -100, -1, 1, 100, 260, 600, 1000}) {
      if (!exactly_scalable(*mesh, k)) continue;
      const fs::path in = scratch_file("in", ".off");
      write_off(*mesh, in, [k](double x) { return std::ldexp(x, k); });
      const std::string where = "case " + std::to_string(c) + " (" + command.args.front() + ") at 2^" + std::to_string(k);
      // A length given on the command line scales with the mesh.
      Command_case scaled = command;
      for (std::size_t a = 0; a + 1 < scaled.args.size(); ++a)
        if (scaled.args[a] == "--max-circumradius") {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.17g", std::ldexp(std::stod(scaled.args[a + 1]), k));
          scaled.args[a + 1] = buf;
        }
      expect_scaled_outputs(ref, run_case(in, scaled, "scaled"), k, where);
      ++compared;
      fs::remove(in);
    }
    fs::remove(in0);
  }
  // Every case at every scale but those whose coordinates do not survive 2^-1000 exactly.
  EXPECT_GE(compared, 60);
}

double angle(const Json& j, const std::string& key) { return j[key].number(); }

TEST(CliScale, DecimalScalingsAgreeWithTheUnscaledRun) {
  const Off_mesh m = generic_height_field();
  const fs::path in0 = scratch_file("generic", ".off");
  write_off(m, in0, [](double x) { return x; });
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{"delaunay"}, {"delaunay", "--kernel", "exact"}, {"refine", "--min-angle", "30"},
        {"simplify", "--target-vertices", "40"}}) {
    const Json ref = run_case(in0, {command}, "ref").json;
    for (const double s : {1e-300, 1e-100, 1e-90, 1e-5, 3.7, 1e76, 1e100, 1e154, 1e200, 1e300}) {
      const fs::path in = scratch_file("decimal", ".off");
      write_off(m, in, [s](double x) { return x * s; });
      const Json got = run_case(in, {command}, "decimal").json;
      const std::string where = command.front() + " " + (command.size() > 1 ? command.back() : "") + " at scale " +
                                std::to_string(s);
      for (const char* key : {"vertices", "edges", "faces", "non_delaunay_edges", "input_non_delaunay_edges"})
        EXPECT_EQ(ref[key].count(), got[key].count()) << where << ' ' << key;
      if (command.front() != "refine") {
        EXPECT_EQ(ref["flips"].count(), got["flips"].count()) << where;
      }
      for (const char* key : {"input_min_angle_deg", "min_angle_deg", "max_angle_deg"})
        EXPECT_NEAR(angle(ref, key), angle(got, key), 1e-9) << where << ' ' << key;
      EXPECT_EQ(got["non_delaunay_edges"].count(), 0u) << where;
      if (command.front() == "refine") {
        EXPECT_GE(angle(got, "min_angle_deg"), 30.0) << where;
      }
      fs::remove(in);
    }
  }
  fs::remove(in0);
}

} // namespace

#endif // INTRINSIC_CLI_PATH
