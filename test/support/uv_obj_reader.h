// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef INTRINSIC_TEST_SUPPORT_UV_OBJ_READER_H
#define INTRINSIC_TEST_SUPPORT_UV_OBJ_READER_H

// A reader of the conformal map's OBJ written from its description (doc/cli.md,
// doc/conformal_correspondence.md), not from the writer: `v x y z`, `vt u v`,
// `f v/vt ...` with indices from 1. Other lines are skipped.

#include <array>
#include <cstddef>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace intrinsic_test {

struct Uv_obj {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::vector<std::array<std::size_t, 2>>> f;  // per corner (v, vt), from 0
};

inline Uv_obj read_uv_obj(std::istream& in) {
  Uv_obj o;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      o.v.push_back(p);
    } else if (tag == "vt") {
      std::array<double, 2> p{};
      ls >> p[0] >> p[1];
      o.vt.push_back(p);
    } else if (tag == "f") {
      std::vector<std::array<std::size_t, 2>> face;
      std::string c;
      while (ls >> c) {
        const std::size_t slash = c.find('/');
        face.push_back({std::stoul(c.substr(0, slash)) - 1, std::stoul(c.substr(slash + 1)) - 1});
      }
      o.f.push_back(face);
    }
  }
  return o;
}

} // namespace intrinsic_test

#endif // INTRINSIC_TEST_SUPPORT_UV_OBJ_READER_H
