// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The kept fuzzing corpus (test/fuzz/corpus/<target>/) as regression tests:
// every file goes through the entry point of its target, the same as the
// libFuzzer targets call, and must meet the same contract (a result that
// passes the checks, or one of the package's typed errors). The found inputs
// (crash-*) thereby stay fixed in the Release and the sanitizer builds.

#include "entry_points.h"

#include <CGAL/Intrinsic_triangulations/internal/Core/glue_faces.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#ifndef INTRINSIC_SOURCE_DIR
#define INTRINSIC_SOURCE_DIR "."
#endif

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> targets = {"off", "obj", "ply", "stl", "itri", "lengths"};

fs::path corpus_directory(const std::string& target) {
  return fs::path(INTRINSIC_SOURCE_DIR) / "test" / "fuzz" / "corpus" / target;
}

std::vector<std::uint8_t> file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzCorpus, EveryKeptInputMeetsTheContract) {
  const std::string target = GetParam();
  const intrinsic_fuzz::Entry_point run = intrinsic_fuzz::entry_point(target);
  ASSERT_NE(run, nullptr);
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(corpus_directory(target)))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  // Seeds of valid files and reproducers are both kept: a corpus this small is a mistake.
  EXPECT_GE(files.size(), 3u) << corpus_directory(target);
  for (const fs::path& p : files) {
    const std::vector<std::uint8_t> bytes = file_bytes(p);
    EXPECT_EQ(run(bytes.data(), bytes.size()), "") << p;
  }
}

// Found by fuzz_lengths: two faces sharing a side of NaN length were reported
// as "the two sides of edge (0, 1) have different lengths".
TEST(FuzzFindings, SharedSideOfNaNLengthIsNamedNaN) {
  namespace IT = CGAL::Intrinsic_triangulations;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {1, 0, 3}};
  for (const auto& sides : {std::vector<std::array<double, 3>>{{nan, 1, 1}, {nan, 1, 1}},
                            std::vector<std::array<double, 3>>{{1, 1, 1}, {nan, 1, 1}},
                            std::vector<std::array<double, 3>>{{nan, 1, 1}, {1, 1, 1}}}) {
    try {
      IT::internal::glue_faces_at_vertex_pairs<double>(faces, sides, [](double x) { return x; });
      ADD_FAILURE() << "a NaN side was glued";
    } catch (const IT::Invalid_geometry& e) {
      EXPECT_EQ(std::string(e.what()), "edge (1, 0) has a NaN length");  // named as the second face meets it
    }
  }
  // Different finite sides keep their message.
  EXPECT_THROW(IT::internal::glue_faces_at_vertex_pairs<double>(
                   faces, std::vector<std::array<double, 3>>{{1, 1, 1}, {2, 1, 1}}, [](double x) { return x; }),
               IT::Invalid_geometry);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, ::testing::ValuesIn(targets),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
