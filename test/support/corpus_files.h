// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The surface files of CGAL's data meshes (INTRINSIC_CGAL_MESHES_DIR), by name,
// shared by the corpus tests.
#ifndef INTRINSIC_TEST_SUPPORT_CORPUS_FILES_H
#define INTRINSIC_TEST_SUPPORT_CORPUS_FILES_H

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace intrinsic_test {

// Files of the corpus that are not surfaces (a point cloud).
inline const std::set<std::string> non_surface_files = {"b9.ply"};

// The OFF, OBJ, PLY and STL files of `dir` but the non-surfaces, sorted; none if `dir` does not exist.
inline std::vector<std::string> corpus_files(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::is_directory(dir)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl") &&
        !non_surface_files.count(entry.path().filename().string()))
      names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace intrinsic_test

#endif
