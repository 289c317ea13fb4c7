// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic refine`, run as a subprocess: the JSON keys of the issue, the
// .itri output read back and checked independently (angles, Delaunay test,
// circumradii from the lengths), --common-subdivision (the written polygon
// mesh read back with CGAL's reader: counts, Euler characteristic and area of
// the input; the .itri with integer coordinates read back and validated), and
// the error contract for bad options.

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#ifndef INTRINSIC_CLI_PATH
TEST(CliRefine, Unavailable) { GTEST_SKIP() << "the intrinsic CLI target is not built"; }
#else

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;
namespace IT = CGAL::Intrinsic_triangulations;

TEST(CliRefine, JsonHasTheIssueKeysAndDescribesTheResult) {
  const Cli_run r = run_cli({"refine", (cli_data / "blob.off").string(), "--min-angle", "30"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  for (const char* k : {"inserted_vertices", "min_angle_refinable_deg", "exempt_faces", "vertices", "min_angle_deg",
                        "non_delaunay_edges", "refine", "input_vertices", "segment_splits", "removed_vertices", "flips"})
    EXPECT_FALSE(json_raw_value(r.out, k).empty()) << "missing key " << k << " in " << r.out;
  EXPECT_EQ(json_raw_value(r.out, "command"), "\"refine\"");
  EXPECT_GT(json_number(r.out, "inserted_vertices"), 0);
  EXPECT_EQ(json_number(r.out, "vertices"),
            json_number(r.out, "input_vertices") + json_number(r.out, "inserted_vertices") - json_number(r.out, "removed_vertices"));
  EXPECT_GE(json_number(r.out, "min_angle_refinable_deg"), 30 - 1e-9);
  EXPECT_EQ(json_number(r.out, "non_delaunay_edges"), 0);
  EXPECT_GE(json_number(r.out, "refine"), 0);
  EXPECT_EQ(json_raw_value(r.out, "max_insertions_reached"), "false");
}

TEST(CliRefine, OutputFileIsTheRefinedDelaunayTriangulation) {
  const fs::path itri = scratch_file("out", ".itri");
  const double radius = 0.15;
  const Cli_run r = run_cli({"refine", (cli_data / "blob.off").string(), "--min-angle=30", "--max-circumradius",
                     std::to_string(radius), "--out", itri.string(), "--check"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_raw_value(r.out, "valid"), "true");
  const auto file = IT::IO::read_itri(itri.string());
  const auto& t = file.triangulation;
  fs::remove(itri);
  EXPECT_EQ(double(t.number_of_vertices()), json_number(r.out, "vertices"));
  double min_angle = 180;
  for (const auto f : t.faces()) {
    const auto s = t.side_lengths(f);
    for (int k = 0; k < 3; ++k) {
      const double a = s[k], b = s[(k + 1) % 3], c = s[(k + 2) % 3];
      min_angle = std::min(min_angle, std::acos((b * b + c * c - a * a) / (2 * b * c)) * 180 / std::numbers::pi);
    }
    // Circumradius abc / (4 area), Heron.
    const double p = (s[0] + s[1] + s[2]) / 2;
    const double area = std::sqrt(p * (p - s[0]) * (p - s[1]) * (p - s[2]));
    EXPECT_LE(s[0] * s[1] * s[2] / (4 * area), radius * (1 + 1e-9));
  }
  if (json_number(r.out, "exempt_faces") == 0) {
    EXPECT_GE(min_angle, 30 - 1e-9);
  }
  EXPECT_NEAR(min_angle, json_number(r.out, "min_angle_deg"), 1e-6);
  EXPECT_TRUE(t.is_Delaunay());
}

TEST(CliRefine, OdtAndKernelsAndBudgetAreAccepted) {
  const std::string mesh = (cli_data / "blob.off").string();
  const Cli_run o = run_cli({"refine", mesh, "--odt", "3", "--min-angle", "30"});
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_FALSE(json_raw_value(o.out, "odt").empty());
  EXPECT_FALSE(json_raw_value(o.out, "mean_min_angle_deg").empty());
  const Cli_run d = run_cli({"refine", mesh, "--kernel", "double"});
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(json_raw_value(d.out, "kernel"), "\"double\"");
  const Cli_run z = run_cli({"refine", mesh, "--min-angle", "30", "--max-insertions", "0"});
  ASSERT_EQ(z.status, 0) << z.err;
  EXPECT_EQ(json_number(z.out, "inserted_vertices"), 0);
  EXPECT_EQ(json_raw_value(z.out, "max_insertions_reached"), "true");
}

TEST(CliRefine, BadOptionsAreUsageErrors) {
  const std::string mesh = (cli_data / "blob.off").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"refine", mesh, "--min-angle", "0"}, {"refine", mesh, "--min-angle", "40"},
        {"refine", mesh, "--min-angle", "abc"}, {"refine", mesh, "--min-angle", "nan"},
        {"refine", mesh, "--min-angle=-3"}, {"refine", mesh, "--max-circumradius", "-1"},
        {"refine", mesh, "--max-circumradius", "0"}, {"refine", mesh, "--max-insertions", "-3"},
        {"refine", mesh, "--odt", "x"}, {"refine", mesh, "--kernel", "foo"}, {"refine", mesh, "--frobnicate"},
        {"refine", mesh, "--common-subdivision", "out.txt"}, {"refine", mesh, "--common-subdivision=out"},
        {"refine", mesh, "--common-subdivision"}, {"refine"}, {"refine", mesh, mesh}})
    expect_usage_error(run_cli(args));
  const Cli_run missing = run_cli({"refine", (cli_data / "no_such_file.off").string()});
  EXPECT_EQ(missing.status, 1);
  EXPECT_TRUE(missing.out.empty());
  const Cli_run help = run_cli({"refine", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--min-angle"), std::string::npos);
  EXPECT_NE(help.out.find("--common-subdivision"), std::string::npos);
}

using Mesh3 = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

TEST(CliRefine, CommonSubdivisionFileHasTheReportedCountsInputEulerAndAreaAndOutHasCoordinates) {
  // Closed; with boundary (a circumradius bound makes it refine, with segment splits).
  for (const std::string input : {"blob.off", "wavy.off"}) {
    SCOPED_TRACE(input);
    const std::string mesh = (cli_data / input).string();
    const std::string radius = input == "wavy.off" ? "0.1" : "1e9";
    const fs::path sub_path = scratch_file("subdivision", ".off"), itri = scratch_file("coordinates", ".itri");
    const Cli_run r = run_cli({"refine", mesh, "--min-angle", "30", "--max-circumradius", radius, "--common-subdivision",
                              sub_path.string(), "--out", itri.string(), "--check"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty());
    EXPECT_EQ(json_raw_value(r.out, "valid"), "true");
    EXPECT_EQ(json_raw_value(r.out, "max_insertions_reached"), "false");
    EXPECT_GT(json_number(r.out, "inserted_vertices"), 0);
    EXPECT_GE(json_number(r.out, "common_subdivision"), 0);  // time_ms.common_subdivision
    const std::size_t V = std::size_t(json_number(r.out, "common_subdivision_vertices"));
    const std::size_t E = std::size_t(json_number(r.out, "common_subdivision_edges"));
    const std::size_t F = std::size_t(json_number(r.out, "common_subdivision_faces"));
    // Every refined vertex and every input vertex is a subdivision vertex.
    EXPECT_GE(double(V), json_number(r.out, "vertices"));
    EXPECT_GE(double(F), json_number(r.out, "faces"));
    Mesh3 sub, in;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(sub_path.string(), sub));
    EXPECT_EQ(sub.number_of_vertices(), V);
    EXPECT_EQ(sub.number_of_edges(), E);
    EXPECT_EQ(sub.number_of_faces(), F);
    IT::read_surface_mesh(mesh, in);
    EXPECT_EQ(long(V) - long(E) + long(F),
              long(in.number_of_vertices()) - long(in.number_of_edges()) + long(in.number_of_faces()));
    const double a0 = CGAL::Polygon_mesh_processing::area(in);
    EXPECT_NEAR(polygon_mesh_area(sub), a0, 1e-9 * a0);

    // The .itri has the refined mesh with its integer coordinates (validated by the reader).
    const IT::Integer_coordinates_triangulation<IT::Filtered_intrinsic_traits> input_tri(in);
    std::ifstream is(itri);
    const auto file = IT::IO::read_itri_with_coordinates(is, input_tri.correspondence(), itri.string());
    EXPECT_EQ(double(file.triangulation.number_of_vertices()), json_number(r.out, "vertices"));
    EXPECT_EQ(IT::check_validity(file.triangulation), "");

    // The policy does not change the refinement: the same counts without it.
    const Cli_run plain = run_cli({"refine", mesh, "--min-angle", "30", "--max-circumradius", radius});
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(json_raw_value(plain.out, "common_subdivision_vertices"), "");
    for (const char* k : {"vertices", "faces", "inserted_vertices", "segment_splits", "removed_vertices"})
      EXPECT_EQ(json_number(plain.out, k), json_number(r.out, k)) << k;
    fs::remove(sub_path);
    fs::remove(itri);
  }
}

TEST(CliRefine, CommonSubdivisionInEveryFormatAndKernel) {
  const std::string mesh = (cli_data / "wavy.off").string();
  std::vector<std::size_t> faces_read;
  for (const char* ext : {".off", ".ply", ".obj"}) {
    const fs::path out = scratch_file("format", ext);
    const Cli_run r = run_cli({"refine", mesh, "--common-subdivision=" + out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    Mesh3 sub;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(out.string(), sub)) << ext;
    EXPECT_EQ(double(sub.number_of_faces()), json_number(r.out, "common_subdivision_faces")) << ext;
    faces_read.push_back(sub.number_of_faces());
    fs::remove(out);
  }
  EXPECT_EQ(faces_read[0], faces_read[1]);
  EXPECT_EQ(faces_read[0], faces_read[2]);
  for (const char* kernel : {"double", "exact"}) {
    const fs::path out = scratch_file(std::string("kernel_") + kernel, ".off");
    const Cli_run r = run_cli({"refine", (cli_data / "blob.off").string(), "--kernel", kernel, "--max-insertions", "20",
                              "--common-subdivision", out.string()});
    ASSERT_EQ(r.status, 0) << kernel << ": " << r.err;
    Mesh3 sub;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(out.string(), sub)) << kernel;
    EXPECT_EQ(double(sub.number_of_vertices()), json_number(r.out, "common_subdivision_vertices")) << kernel;
    fs::remove(out);
  }
}

} // namespace

#endif
