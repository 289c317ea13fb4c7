// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The entry points shared by the libFuzzer targets (test/fuzz/fuzz_<target>.cpp,
// built by scripts/fuzz.sh) and by the replay of the kept corpus under
// GoogleTest (test_fuzz_corpus.cpp). Each takes the fuzzer's bytes and returns
// an empty string, or a description of the finding: an exception that is not
// one of the package's typed errors, or a result that breaks an invariant.
// A crash, a sanitizer report or a hang is a finding by itself.

#ifndef INTRINSIC_TEST_FUZZ_ENTRY_POINTS_H
#define INTRINSIC_TEST_FUZZ_ENTRY_POINTS_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace intrinsic_fuzz {

// read_surface_mesh() on the bytes as a file of that format (written to a
// temporary file: the reader takes a path), then the triangulation of the mesh.
std::string read_off(const std::uint8_t* data, std::size_t size);
std::string read_obj(const std::uint8_t* data, std::size_t size);
std::string read_ply(const std::uint8_t* data, std::size_t size);
std::string read_stl(const std::uint8_t* data, std::size_t size);

// read_itri() on the bytes as a stream, then a write and read-back.
std::string read_itri(const std::uint8_t* data, std::size_t size);

// The bytes decoded into faces and lengths (see entry_points.cpp), then the
// constructor from faces plus side lengths or the Delta-complex constructor.
std::string construct_from_lengths(const std::uint8_t* data, std::size_t size);

// The entry point of a target name ("off", "obj", "ply", "stl", "itri",
// "lengths"), or null.
using Entry_point = std::string (*)(const std::uint8_t*, std::size_t);
Entry_point entry_point(const std::string& target);

}  // namespace intrinsic_fuzz

#endif  // INTRINSIC_TEST_FUZZ_ENTRY_POINTS_H
