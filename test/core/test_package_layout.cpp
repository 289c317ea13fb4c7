// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Specification of the package's layout, read from the headers themselves:
// every header belongs to a layer by its folder, includes only headers of its
// own layer or of lower ones, the include graph has no circle, headers stay
// below the size at which they want splitting, and every header left at a
// former public path only forwards to an existing one.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path root = fs::path(INTRINSIC_SOURCE_DIR) / "include" / "CGAL" / "Intrinsic_triangulations";

struct Layer {
  int level;         // a header may include headers of a lower level ...
  std::string name;  // ... or of its own layer
};

// The layers, lowest first, by the path of a header below
// include/CGAL/Intrinsic_triangulations/ (see doc/architecture.md). Layers of
// one level are siblings: they may not include each other.
Layer layer_of(const std::string& rel) {
  const auto under = [&](const char* prefix) { return rel.rfind(prefix, 0) == 0; };
  static const std::set<std::string> foundations{"Index_types.h", "exceptions.h", "concepts.h", "Named_parameters.h",
                                                 "Intrinsic_triangulation_traits.h", "Surface_point.h", "Exact_real.h"};
  if (foundations.count(rel) || under("internal/Traits/")) return {0, "foundations"};
  static const std::set<std::string> core{"Delta_complex.h", "Intrinsic_triangulation.h", "flip_to_Delaunay.h",
                                          "Laplacian.h", "graph_traits_Intrinsic_triangulation.h",
                                          "trace_straight_line.h", "Correspondence/No_correspondence.h",
                                          "Tufted_cover.h"};
  // The plane geometry toolkit lays out faces of a Delta-complex: it is core.
  if (core.count(rel) || under("internal/Core/") || under("internal/Geometry/")) return {1, "core"};
  if (under("Correspondence/") || under("internal/Integer_coordinates/") || under("internal/Tracked_points/") ||
      under("internal/Signposts/"))
    return {2, "correspondence"};
  if (under("Common_subdivision/") || under("internal/Common_subdivision/")) return {3, "common subdivision"};
  if (under("Tangent_spaces/")) return {3, "tangent spaces"};
  if (under("Refinement/") || under("internal/Refinement/")) return {4, "refinement"};
  if (under("Simplification/") || under("internal/Simplification/")) return {4, "simplification"};
  if (under("Conformal/") || under("internal/Conformal/")) return {4, "conformal maps"};
  if (under("IO/")) return {5, "IO"};
  if (under("Geodesics/") || under("internal/Geodesics/")) return {5, "geodesics"};
  return {-1, "unknown"};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The package headers that `text` includes, as paths below the package folder.
std::vector<std::string> package_includes(const std::string& text) {
  static const std::regex inc(R"(#\s*include\s*<CGAL/Intrinsic_triangulations/([^>]+)>)");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), inc); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// A forwarding header: besides comments, its guard and one include, nothing.
bool is_forwarding_header(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int includes = 0, code = 0;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line.compare(b, 2, "//") == 0) continue;
    if (line.compare(b, 8, "#include") == 0) ++includes;
    else if (line.compare(b, 7, "#ifndef") != 0 && line.compare(b, 7, "#define") != 0 &&
             line.compare(b, 6, "#endif") != 0)
      ++code;
  }
  return includes == 1 && code == 0;
}

struct Header {
  std::string text;
  std::vector<std::string> includes;
  bool forwarding = false;
};

std::map<std::string, Header> all_headers() {
  std::map<std::string, Header> headers;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".h") continue;
    const std::string rel = fs::relative(entry.path(), root).generic_string();
    Header h;
    h.text = read(entry.path());
    h.includes = package_includes(h.text);
    h.forwarding = is_forwarding_header(h.text);
    headers.emplace(rel, std::move(h));
  }
  return headers;
}

TEST(PackageLayout, EveryHeaderBelongsToALayerByItsFolder) {
  const auto headers = all_headers();
  ASSERT_GT(headers.size(), 30u);
  for (const auto& [rel, h] : headers)
    if (!h.forwarding) {
      EXPECT_GE(layer_of(rel).level, 0) << rel << " is in no layer (doc/architecture.md)";
    }
}

TEST(PackageLayout, NoHeaderIncludesAHeaderOfAHigherOrSiblingLayer) {
  for (const auto& [rel, h] : all_headers()) {
    if (h.forwarding) continue;
    const Layer mine = layer_of(rel);
    for (const std::string& inc : h.includes) {
      const Layer theirs = layer_of(inc);
      EXPECT_TRUE(theirs.level < mine.level || theirs.name == mine.name)
          << rel << " (" << mine.name << ") includes " << inc << " (" << theirs.name << ")";
    }
  }
}

TEST(PackageLayout, TheIncludeGraphHasNoCircle) {
  const auto headers = all_headers();
  std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
  std::vector<std::string> path;
  std::function<void(const std::string&)> visit = [&](const std::string& rel) {
    state[rel] = 1;
    path.push_back(rel);
    const auto it = headers.find(rel);
    if (it != headers.end())
      for (const std::string& inc : it->second.includes) {
        if (state[inc] == 1) {
          std::string circle;
          for (auto p = std::find(path.begin(), path.end(), inc); p != path.end(); ++p) circle += *p + " -> ";
          ADD_FAILURE() << "include circle: " << circle << inc;
        } else if (state[inc] == 0) {
          visit(inc);
        }
      }
    path.pop_back();
    state[rel] = 2;
  };
  for (const auto& [rel, h] : headers)
    if (state[rel] == 0) visit(rel);
}

TEST(PackageLayout, EveryIncludedPackageHeaderExists) {
  const auto headers = all_headers();
  for (const auto& [rel, h] : headers)
    for (const std::string& inc : h.includes) {
      EXPECT_TRUE(headers.count(inc)) << rel << " includes missing " << inc;
    }
}

TEST(PackageLayout, HeadersStayBelowTheSizeAtWhichTheyWantSplitting) {
  for (const auto& [rel, h] : all_headers()) {
    const auto lines = std::count(h.text.begin(), h.text.end(), '\n');
    EXPECT_LE(lines, 800) << rel << " has " << lines << " lines";
  }
}

TEST(PackageLayout, EveryFormerPublicPathForwardsToTheHeaderThatReplacedIt) {
  // The public headers that moved when the package was split into folders by
  // layer (CHANGELOG.md); user code including the old paths keeps compiling.
  const std::map<std::string, std::string> moved{
      {"No_correspondence.h", "Correspondence/No_correspondence.h"},
      {"Integer_coordinates.h", "Correspondence/Integer_coordinates.h"},
      {"Tracked_points.h", "Correspondence/Tracked_points.h"},
      {"Operation_log.h", "Correspondence/Operation_log.h"},
      {"Common_subdivision.h", "Common_subdivision/Common_subdivision.h"},
      {"copy_common_subdivision.h", "Common_subdivision/copy_common_subdivision.h"},
      {"trace_input_edges.h", "Common_subdivision/trace_input_edges.h"},
      {"to_intrinsic.h", "Common_subdivision/to_intrinsic.h"},
      {"transfer_functions.h", "Common_subdivision/transfer_functions.h"},
      {"delaunay_refine.h", "Refinement/delaunay_refine.h"},
      {"Refinement_statistics.h", "Refinement/Refinement_statistics.h"},
      {"Intrinsic_simplification.h", "Simplification/Intrinsic_simplification.h"},
      {"Simplification_policies.h", "Simplification/Simplification_policies.h"},
      {"Prolongation.h", "Simplification/Prolongation.h"},
      {"Tangent_prolongation.h", "Simplification/Tangent_prolongation.h"}};
  const auto headers = all_headers();
  for (const auto& [old_path, new_path] : moved) {
    const auto it = headers.find(old_path);
    ASSERT_NE(it, headers.end()) << "the former public path " << old_path << " is gone";
    EXPECT_TRUE(it->second.forwarding) << old_path;
    EXPECT_EQ(it->second.includes, std::vector<std::string>{new_path}) << old_path;
    EXPECT_TRUE(headers.count(new_path)) << new_path;
  }
  // Forwarders are only left at former paths: nothing inside the package includes one.
  for (const auto& [rel, h] : headers)
    for (const std::string& inc : h.includes) {
      EXPECT_FALSE(moved.count(inc)) << rel << " includes the forwarding header " << inc;
    }
}

} // namespace
