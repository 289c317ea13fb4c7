// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The locations of `.itri` version 2 as a user with only the input file and
// doc/itri_format.md sees them: a reader written from the documentation alone
// (its own parsers of the .itri and of the OFF reference, no package code)
// places every vertex on the input (`v V i`, `v F f b0 b1 b2` in the file's
// vertex order, `v E i j t`) and measures each face side: on flat inputs the
// distance of the two positions is the stored length (within 1e-9, relative;
// simplify changes lengths, see below), on curved ones never more than it (a
// chord is not longer than the geodesic).
// The outputs of refine (locations tracked by default), delaunay and simplify,
// on flat grids (triangles, and quads that the reader triangulates:
// --write-input is the reference then) and CGAL's fandisk and knot1. Also
// --no-correspondence and the JSON keys of the locations.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;

using Position = std::array<double, 3>;

// ---------------------------------------------------------------------------
// An independent reader: OFF (the reference mesh) and .itri (doc/itri_format.md)

struct Off_mesh {
  std::vector<Position> points;
  std::vector<std::vector<std::size_t>> faces;
};

// Tokens of an OFF file without its comments.
std::vector<std::string> off_tokens(const fs::path& path) {
  std::ifstream is(path);
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(is, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::string t;
    while (ls >> t) tokens.push_back(t);
  }
  return tokens;
}

Off_mesh read_off(const fs::path& path) {
  const std::vector<std::string> t = off_tokens(path);
  Off_mesh m;
  if (t.size() < 4 || t[0] != "OFF") throw std::runtime_error("not an OFF file: " + path.string());
  std::size_t k = 1;
  const std::size_t n = std::stoul(t[k++]), f = std::stoul(t[k++]);
  ++k;  // edges
  for (std::size_t i = 0; i < n; ++i, k += 3) m.points.push_back({std::stod(t[k]), std::stod(t[k + 1]), std::stod(t[k + 2])});
  for (std::size_t i = 0; i < f; ++i) {
    const std::size_t c = std::stoul(t[k++]);
    std::vector<std::size_t> face;
    for (std::size_t j = 0; j < c; ++j) face.push_back(std::stoul(t[k++]));
    m.faces.push_back(face);
  }
  return m;
}

struct Itri_text {
  std::string header;
  std::vector<std::vector<std::string>> vertices;  // fields after "v"
  std::vector<double> lengths;
  std::vector<std::array<std::size_t, 6>> faces;
};

Itri_text read_itri_text(const fs::path& path) {
  std::ifstream is(path);
  Itri_text r;
  std::string line;
  std::getline(is, r.header);
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::vector<std::string> f;
    std::string w;
    while (ls >> w) f.push_back(w);
    if (f.empty() || f[0][0] == '#') continue;
    if (f[0] == "v") r.vertices.emplace_back(f.begin() + 1, f.end());
    if (f[0] == "e") r.lengths.push_back(std::stod(f.at(1)));
    if (f[0] == "f") {
      std::array<std::size_t, 6> x{};
      for (int i = 0; i < 6; ++i) x[i] = std::stoul(f.at(1 + i));
      r.faces.push_back(x);
    }
  }
  return r;
}

// What the independent reader found.
struct Location_check {
  std::size_t sides = 0;
  std::size_t unknown = 0, at_vertex = 0, in_face = 0, on_edge = 0;
  double max_relative_difference = 0;  // | |p - q| - length | / length over the face sides
  std::size_t chords_longer = 0;       // sides whose ends are farther apart than their length (1e-9 relative)
  std::string problem;                 // a malformed record, an index out of range
};

Location_check check_locations(const fs::path& itri, const fs::path& reference) {
  const Off_mesh m = read_off(reference);
  const Itri_text t = read_itri_text(itri);
  Location_check c;
  if (t.header != "itri 2") c.problem = "header '" + t.header + "'";
  std::vector<Position> pos;
  const auto point = [&](const std::string& s) -> const Position& { return m.points.at(std::stoul(s)); };
  for (const auto& v : t.vertices) {
    Position p{0, 0, 0};
    if (v.at(0) == "V") {
      p = point(v.at(1));
      ++c.at_vertex;
    } else if (v.at(0) == "F") {
      const auto& face = m.faces.at(std::stoul(v.at(1)));
      if (face.size() != 3) c.problem = "a v F record names a face that is not a triangle";
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) p[d] += std::stod(v.at(2 + k)) * m.points.at(face.at(k))[d];
      ++c.in_face;
    } else if (v.at(0) == "E") {
      const Position &a = point(v.at(1)), &b = point(v.at(2));
      const double s = std::stod(v.at(3));
      for (int d = 0; d < 3; ++d) p[d] = (1 - s) * a[d] + s * b[d];
      ++c.on_edge;
    } else {
      ++c.unknown;
    }
    pos.push_back(p);
  }
  for (const auto& f : t.faces)
    for (int k = 0; k < 3; ++k) {
      const Position &a = pos.at(f[k]), &b = pos.at(f[(k + 1) % 3]);
      const double l = t.lengths.at(f[3 + k]);
      const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                 (a[2] - b[2]) * (a[2] - b[2]));
      ++c.sides;
      c.max_relative_difference = std::max(c.max_relative_difference, std::abs(d - l) / l);
      if (d > l * (1 + 1e-9)) ++c.chords_longer;
    }
  return c;
}

// ---------------------------------------------------------------------------
// Inputs

// A flat grid of nx by ny cells over [0, 1] x [0, height], written as triangles
// (each cell split along a diagonal, alternating) or as quads; the cells are
// stretched, so refinement at 30 degrees inserts vertices inside and on the border.
fs::path flat_grid(const std::string& name, bool quads, std::size_t nx = 24, std::size_t ny = 3,
                   double height = 1.0 / 3) {
  const fs::path p = scratch_file(name, ".off");
  std::ofstream os(p);
  os.precision(17);
  os << "OFF\n" << (nx + 1) * (ny + 1) << " " << (quads ? nx * ny : 2 * nx * ny) << " 0\n";
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i) os << double(i) / double(nx) << " " << height * double(j) / double(ny) << " 0\n";
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      if (quads) os << "4 " << b << " " << c << " " << d << " " << a << "\n";  // not starting at a
      else if ((i + j) % 2 == 0) os << "3 " << b << " " << c << " " << a << "\n3 " << d << " " << a << " " << c << "\n";
      else os << "3 " << c << " " << d << " " << b << "\n3 " << a << " " << b << " " << d << "\n";
    }
  return p;
}

fs::path corpus(const std::string& name) { return fs::path(INTRINSIC_CGAL_MESHES_DIR) / name; }

const std::vector<std::vector<std::string>> commands{
    {"refine", "--min-angle", "30"}, {"delaunay"}, {"simplify", "--target-vertices", "60"}};

// Runs `command` on `input` with --out (and --write-input if `write_input`),
// checks its JSON keys of the locations and returns the reader's findings on
// the reference (the input file, or the mesh --write-input wrote).
Location_check run_and_check(const std::vector<std::string>& command, const fs::path& input, bool write_input,
                             bool refers_to_file) {
  const fs::path itri = scratch_file("out", ".itri"), ref = scratch_file("input", ".off");
  std::vector<std::string> args = command;
  args.insert(args.begin() + 1, input.string());
  args.insert(args.end(), {"--out", itri.string()});
  if (write_input) args.insert(args.end(), {"--write-input", ref.string()});
  const Cli_run r = run_cli(args);
  EXPECT_EQ(r.status, 0) << describe(r);
  if (r.status != 0) return {};
  const Json j = r.json();
  EXPECT_EQ(j["locations_refer_to"].str, refers_to_file ? "file" : "input");
  if (write_input) { EXPECT_EQ(j["input_written"].str, ref.string()); }
  const Location_check c = check_locations(itri, write_input ? ref : input);
  EXPECT_EQ(c.problem, "");
  EXPECT_EQ(c.at_vertex + c.in_face + c.on_edge + c.unknown, j["vertices"].count());
  fs::remove(itri);
  fs::remove(ref);
  return c;
}

// ---------------------------------------------------------------------------

TEST(CliItriLocations, FlatGridRefinedAt30DegreesReproducesEveryLength) {
  const fs::path grid = flat_grid("square", false, 24, 8, 1.0);  // the unit square, cells 1/24 by 1/8
  const Location_check c = run_and_check(commands[0], grid, false, true);
  EXPECT_EQ(c.unknown, 0u);           // refine tracks the locations by default
  EXPECT_GT(c.in_face, 0u);           // circumcenters
  EXPECT_GT(c.on_edge, 0u);           // boundary segment splits
  EXPECT_LE(c.max_relative_difference, 1e-9);
  EXPECT_EQ(c.chords_longer, 0u);
  fs::remove(grid);
}

TEST(CliItriLocations, EveryCommandOnFlatTrianglesAndTriangulatedQuadsReproducesEveryLength) {
  for (const bool quads : {false, true}) {
    const fs::path grid = flat_grid(quads ? "quads" : "triangles", quads);
    for (const auto& command : commands) {
      SCOPED_TRACE(command[0] + (quads ? " on quads" : " on triangles"));
      // Quads are triangulated by the reader: the written input is the reference then.
      const Location_check c = run_and_check(command, grid, true, !quads);
      EXPECT_GT(c.sides, 0u);
      EXPECT_EQ(c.unknown, 0u);
      // The simplification changes lengths: each removal flattens the vertex's
      // star by a conformal scaling found by Newton's method in double, which
      // on a flat input is the identity only up to that method's accuracy.
      EXPECT_LE(c.max_relative_difference, command[0] == "simplify" ? 1e-7 : 1e-9);
      if (command[0] == "refine") { EXPECT_GT(c.in_face, 0u); }
    }
    fs::remove(grid);
  }
}

TEST(CliItriLocations, WrittenInputHasTheFilesVerticesAndTrianglesInsideItsPolygons) {
  const fs::path grid = flat_grid("quads", true, 4, 2), ref = scratch_file("input", ".off");
  const Cli_run r = run_cli({"delaunay", grid.string(), "--write-input", ref.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["locations_refer_to"].str, "input");
  const Off_mesh file = read_off(grid), written = read_off(ref);
  EXPECT_EQ(written.points, file.points);
  ASSERT_EQ(written.faces.size(), 2 * file.faces.size());
  for (std::size_t f = 0; f < written.faces.size(); ++f) {
    ASSERT_EQ(written.faces[f].size(), 3u);
    const auto& quad = file.faces[f / 2];  // the triangles of a polygon are consecutive, in file order
    for (const std::size_t v : written.faces[f]) EXPECT_NE(std::find(quad.begin(), quad.end(), v), quad.end());
  }
  fs::remove(grid);
  fs::remove(ref);
}

TEST(CliItriLocations, CorpusMeshesPlaceEveryVertexOnTheSurface) {
  if (!fs::exists(corpus("fandisk.off"))) GTEST_SKIP() << "CGAL's corpus meshes are not available";
  for (const char* name : {"fandisk.off", "knot1.off"}) {
    for (const auto& command : commands) {
      SCOPED_TRACE(std::string(name) + " " + command[0]);
      const Location_check c = run_and_check(command, corpus(name), false, true);
      EXPECT_GT(c.sides, 0u);
      EXPECT_EQ(c.unknown, 0u);
      if (command[0] == "simplify") {
        // Every coarse vertex is an input vertex; the simplification rescales
        // lengths conformally, so they are not the input's distances.
        EXPECT_EQ(c.at_vertex, 60u);
      } else {
        EXPECT_EQ(c.chords_longer, 0u);  // a chord is never longer than the geodesic
      }
      if (command[0] == "refine") { EXPECT_GT(c.in_face, 0u); }
    }
  }
}

TEST(CliItriLocations, CurvedQuadsTriangulatedByTheReaderAreLocatedOnTheWrittenInput) {
  for (const auto& command : commands) {
    SCOPED_TRACE(command[0]);
    const Location_check c = run_and_check(command, cli_data / "quads.obj", true, false);
    EXPECT_EQ(c.unknown, 0u);
    if (command[0] != "simplify") { EXPECT_EQ(c.chords_longer, 0u); }
  }
}

TEST(CliItriLocations, NoCorrespondenceTurnsTheTrackingOffAndRefusesWhatNeedsIt) {
  const fs::path itri = scratch_file("out", ".itri");
  const std::string blob = (cli_data / "blob.off").string();
  Cli_run r = run_cli({"refine", blob, "--no-correspondence"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["correspondence"].str, "none");
  r = run_cli({"refine", blob});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["correspondence"].str, "integer_coordinates");
  expect_error({"refine", blob, "--no-correspondence", "--out", itri.string()}, "'--no-correspondence'");
  expect_error({"refine", blob, "--out", itri.string(), "--no-correspondence"}, "'--out'");
  expect_error({"refine", blob, "--no-correspondence", "--common-subdivision", "x.off"}, "'--common-subdivision'");
  expect_error({"simplify", blob, "--target-vertices", "20", "--no-correspondence", "--prolongation", "p.mtx"},
               "'--prolongation'");
  // simplify --out still locates every coarse vertex: each is an input vertex.
  r = run_cli({"simplify", blob, "--target-vertices", "20", "--no-correspondence", "--out", itri.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["correspondence"].str, "none");
  const Location_check c = check_locations(itri, blob);
  EXPECT_EQ(c.at_vertex, 20u);
  EXPECT_EQ(c.unknown, 0u);
  EXPECT_FALSE(fs::exists(itri.string() + ".tmp"));
  fs::remove(itri);
  expect_error({"delaunay", blob, "--no-correspondence"});  // not an option of delaunay
  expect_error({"delaunay", blob, "--write-input", "x.obj"}, "'--write-input'");
}

} // namespace

#else

TEST(CliItriLocations, Unavailable) { GTEST_SKIP() << "the intrinsic CLI target is not built"; }

#endif
