// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic delaunay IN --common-subdivision OUT`: the written polygon mesh
// (read back with CGAL's readers) has the counts the JSON reports, the input's
// Euler characteristic and area; every output format gives the same mesh; a bad
// extension is a usage error (exit 2, nothing on stdout, one line on stderr).
// `--correspondence signposts` (delaunay, refine): the subdivision built from
// the signposts' traces has the integer coordinates' counts, reads back with
// the input's Euler characteristic and area, the JSON names the policy, --out
// records every inserted vertex's location; bad combinations are usage errors.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef INTRINSIC_CLI_PATH
TEST(CliCommonSubdivision, Unavailable) { GTEST_SKIP() << "the intrinsic CLI target is not built"; }
#else

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;
namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

TEST(CliCommonSubdivision, WrittenMeshHasTheReportedCountsEulerCharacteristicAndArea) {
  for (const char* input : {"wavy.off", "blob.off"}) {
    SCOPED_TRACE(input);
    const fs::path out = scratch_file(std::string(input) + ".subdivision", ".off");
    const Cli_run r = run_cli({"delaunay", (cli_data / input).string(), "--common-subdivision", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty());
    const std::size_t V = std::size_t(json_number(r.out, "common_subdivision_vertices"));
    const std::size_t E = std::size_t(json_number(r.out, "common_subdivision_edges"));
    const std::size_t F = std::size_t(json_number(r.out, "common_subdivision_faces"));
    EXPECT_GE(json_number(r.out, "common_subdivision"), 0.0);  // time_ms.common_subdivision
    EXPECT_GE(V, std::size_t(json_number(r.out, "input_vertices")));
    Mesh sub, in;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(out.string(), sub));
    EXPECT_EQ(sub.number_of_vertices(), V);
    EXPECT_EQ(sub.number_of_edges(), E);
    EXPECT_EQ(sub.number_of_faces(), F);
    IT::read_surface_mesh((cli_data / input).string(), in);
    EXPECT_EQ(long(V) - long(E) + long(F),
              long(in.number_of_vertices()) - long(in.number_of_edges()) + long(in.number_of_faces()));
    const double a0 = CGAL::Polygon_mesh_processing::area(in);
    EXPECT_NEAR(polygon_mesh_area(sub), a0, 1e-9 * a0);
  }
}

TEST(CliCommonSubdivision, EveryFormatWritesTheSameMesh) {
  std::vector<std::size_t> counts;
  for (const char* ext : {"off", "ply", "obj"}) {
    const fs::path out = scratch_file("wavy.subdivision", std::string(".") + ext);
    const Cli_run r = run_cli({"delaunay", (cli_data / "wavy.off").string(), "--common-subdivision=" + out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    Mesh sub;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(out.string(), sub)) << ext;
    counts.push_back(sub.number_of_vertices());
    counts.push_back(sub.number_of_faces());
  }
  EXPECT_EQ(counts[0], counts[2]);
  EXPECT_EQ(counts[0], counts[4]);
  EXPECT_EQ(counts[1], counts[3]);
  EXPECT_EQ(counts[1], counts[5]);
}

TEST(CliCommonSubdivision, WithOutAndEveryKernel) {
  for (const char* kernel : {"filtered", "double", "exact"}) {
    SCOPED_TRACE(kernel);
    const fs::path out = scratch_file(std::string("blob.") + kernel, ".off"),
               itri = scratch_file(std::string("blob.") + kernel, ".itri");
    const Cli_run r = run_cli({"delaunay", (cli_data / "blob.off").string(), "--kernel", kernel, "--common-subdivision",
                       out.string(), "--out", itri.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(itri));
    EXPECT_GT(json_number(r.out, "common_subdivision_faces"), 0);
  }
}

TEST(CliCommonSubdivision, WithoutTheOptionNoSubdivisionKeys) {
  const Cli_run r = run_cli({"delaunay", (cli_data / "wavy.off").string()});
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.out.find("common_subdivision"), std::string::npos);
}

TEST(CliCommonSubdivision, BadExtensionIsAUsageError) {
  for (const std::string& path : {std::string("x.stl"), std::string("x"), std::string("x.itri")}) {
    const Cli_run r = run_cli({"delaunay", (cli_data / "wavy.off").string(), "--common-subdivision", path});
    SCOPED_TRACE(path);
    expect_usage_error(r);
    EXPECT_NE(r.err.find("common-subdivision"), std::string::npos) << r.err;
  }
  const Cli_run missing = run_cli({"delaunay", (cli_data / "wavy.off").string(), "--common-subdivision"});
  EXPECT_EQ(missing.status, 2);
  const Cli_run unwritable = run_cli({"delaunay", (cli_data / "wavy.off").string(), "--common-subdivision",
                              "/nonexistent-dir/x.off"});
  EXPECT_EQ(unwritable.status, 1);
  EXPECT_TRUE(unwritable.out.empty());
  EXPECT_EQ(std::count(unwritable.err.begin(), unwritable.err.end(), '\n'), 1) << unwritable.err;
}

// The signposts' subdivision against the integer coordinates', from the same command.
TEST(CliCommonSubdivision, SignpostsGiveTheIntegerCoordinatesCountsAndAValidMesh) {
  const std::string input = (cli_data / "blob.off").string();
  Mesh in;
  IT::read_surface_mesh(input, in);
  const long input_euler =
      long(in.number_of_vertices()) - long(in.number_of_edges()) + long(in.number_of_faces());
  const double a0 = CGAL::Polygon_mesh_processing::area(in);
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{"delaunay", input}, {"refine", input, "--min-angle", "30"}}) {
    SCOPED_TRACE(command[0]);
    std::vector<double> counts[2];
    for (const char* c : {"signposts", "integer-coordinates"}) {
      SCOPED_TRACE(c);
      const fs::path out = scratch_file(command[0] + "." + c + ".subdivision", ".obj"),
                     itri = scratch_file(command[0] + "." + c, ".itri");
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--correspondence", c, "--common-subdivision", out.string(), "--out", itri.string()});
      const Cli_run r = run_cli(args);
      ASSERT_EQ(r.status, 0) << describe(r);
      const bool signposts = std::string(c) == "signposts";
      EXPECT_EQ(json_raw_value(r.out, "correspondence"), signposts ? "\"signposts\"" : "\"integer_coordinates\"");
      auto& n = counts[signposts ? 0 : 1];
      for (const char* key : {"vertices", "common_subdivision_vertices", "common_subdivision_edges",
                              "common_subdivision_faces"})
        n.push_back(json_number(r.out, key));
      Mesh sub;
      ASSERT_TRUE(CGAL::IO::read_polygon_mesh(out.string(), sub));
      EXPECT_EQ(double(sub.number_of_faces()), n[3]);
      EXPECT_EQ(long(sub.number_of_vertices()) - long(sub.number_of_edges()) + long(sub.number_of_faces()),
                input_euler);
      EXPECT_NEAR(polygon_mesh_area(sub), a0, 1e-9 * a0);
      // Every vertex of the .itri has a location (none unknown).
      const std::string text = slurp(itri);
      std::istringstream lines(text);
      std::size_t records = 0;
      for (std::string line; std::getline(lines, line);) {
        if (line.rfind("v ", 0) != 0) continue;
        ++records;
        EXPECT_NE(line.rfind("v U", 0), 0u) << line;
      }
      EXPECT_EQ(double(records), n[0]);
      fs::remove(out);
      fs::remove(itri);
    }
    EXPECT_EQ(counts[0], counts[1]);
    if (command[0] == "refine") {
      EXPECT_GT(counts[0][0], double(in.number_of_vertices()));
    }
  }
}

TEST(CliCommonSubdivision, BadCorrespondencesAreUsageErrors) {
  const std::string input = (cli_data / "wavy.off").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"delaunay", input, "--correspondence", "normal-coordinates"},
        {"refine", input, "--correspondence", ""},
        {"refine", input, "--correspondence", "signposts", "--kernel", "exact"},
        {"delaunay", input, "--correspondence=signposts", "--kernel=exact"},
        {"refine", input, "--correspondence", "signposts", "--no-correspondence"}}) {
    const Cli_run r = run_cli(args);
    expect_usage_error(r);
    EXPECT_NE(r.err.find("correspondence"), std::string::npos) << r.err;
  }
  const Cli_run missing = run_cli({"refine", input, "--correspondence"});
  EXPECT_EQ(missing.status, 2);
}

} // namespace

#endif
