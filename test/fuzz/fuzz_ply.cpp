// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// libFuzzer target: read_surface_mesh() on the bytes as a .ply file (built by scripts/fuzz.sh; see test/fuzz/README.md).

#include "entry_points.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string finding = intrinsic_fuzz::read_ply(data, size);
  if (!finding.empty()) {
    std::fprintf(stderr, "fuzz_ply finding: %s\n", finding.c_str());
    std::abort();
  }
  return 0;
}
