// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic delaunay IN --common-subdivision OUT`: the written polygon mesh
// (read back with CGAL's readers) has the counts the JSON reports, the input's
// Euler characteristic and area; every output format gives the same mesh; a bad
// extension is a usage error (exit 2, nothing on stdout, one line on stderr).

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

} // namespace

#endif
