// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The fuzzed entry points (see entry_points.h). The contract checked on every
// input: the call returns, or throws one of the package's typed errors
// (exceptions.h) with a one-line message; what it returns is valid.

#include "entry_points.h"

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include <unistd.h>

namespace intrinsic_fuzz {
namespace {

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

// An empty string if the typed error's message is one non-empty line.
std::string check_message(const char* type, const std::exception& e) {
  const std::string what = e.what();
  if (what.empty()) return std::string(type) + " with an empty message";
  if (what.find('\n') != std::string::npos) return std::string(type) + " with a message of several lines: " + what;
  return {};
}

// Runs `f`; the package's typed errors are expected outcomes, anything else is a finding.
template <class F>
std::string expecting_typed_errors(const F& f) {
  try {
    return f();
  } catch (const IT::Invalid_connectivity& e) {
    return check_message("Invalid_connectivity", e);
  } catch (const IT::Invalid_geometry& e) {
    return check_message("Invalid_geometry", e);
  } catch (const IT::Input_error& e) {
    return check_message("Input_error", e);
  } catch (const IT::Invalid_argument& e) {
    return check_message("Invalid_argument", e);
  } catch (const IT::Non_termination& e) {
    return check_message("Non_termination", e);
  } catch (const IT::Exact_computation_limit& e) {
    return check_message("Exact_computation_limit", e);
  } catch (const IT::Intrinsic_error& e) {
    return std::string("untyped Intrinsic_error: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("unexpected exception ") + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return "unexpected exception of a non-standard type";
  }
}

// The checks after a successful construction: the triangulation is valid, and
// stays valid through Lawson's flips (bounded by flip_to_Delaunay's own
// Non_termination bound), which with exact predicates end Delaunay.
template <class Traits>
std::string exercise(IT::Intrinsic_triangulation<Traits>& t, bool mollify) {
  if (mollify) t.mollify(1e-5);
  if (std::string s = t.check_validity(); !s.empty()) return "built an invalid triangulation: " + s;
  t.flip_to_Delaunay();
  if (std::string s = t.check_validity(); !s.empty()) return "invalid after flip_to_Delaunay: " + s;
  if constexpr (std::is_same_v<Traits, IT::Filtered_intrinsic_traits>)
    if (!t.is_Delaunay()) return "not Delaunay after flip_to_Delaunay";
  return {};
}

// The directory of the temporary input files: INTRINSIC_FUZZ_TMPDIR, else
// /dev/shm (memory, so a run costs no disk write), else the system's.
const std::filesystem::path& scratch_directory() {
  static const std::filesystem::path dir = [] {
    if (const char* d = std::getenv("INTRINSIC_FUZZ_TMPDIR"); d && *d) return std::filesystem::path(d);
    std::error_code ec;
    if (std::filesystem::is_directory("/dev/shm", ec)) return std::filesystem::path("/dev/shm");
    return std::filesystem::temp_directory_path();
  }();
  return dir;
}

// The reader takes a path: the bytes go to one file per process and extension.
std::string write_scratch_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  const std::string path =
      (scratch_directory() / ("intrinsic_fuzz_" + std::to_string(::getpid()) + "." + extension)).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

std::string read_mesh(const std::uint8_t* data, std::size_t size, const char* extension) {
  const std::string path = write_scratch_file(data, size, extension);
  std::string finding;
  for (const bool repair : {true, false}) {
    finding = expecting_typed_errors([&]() -> std::string {
      Mesh mesh;
      IT::Read_options opts;
      opts.repair = repair;
      const IT::Read_report rep = IT::IO::read_surface_mesh(path, mesh, opts);
      if (!CGAL::is_valid_polygon_mesh(mesh)) return "read an invalid polygon mesh";
      if (!CGAL::is_triangle_mesh(mesh)) return "read a mesh with non-triangle faces";
      if (rep.vertex_to_file_vertex.size() != num_vertices(mesh) || rep.face_to_file_face.size() != num_faces(mesh))
        return "the report's maps do not match the mesh";
      for (const std::size_t v : rep.vertex_to_file_vertex)
        if (v >= rep.file_vertices) return "the report maps a vertex beyond the file's vertices";
      for (const std::size_t f : rep.face_to_file_face)
        if (f >= rep.file_faces) return "the report maps a face beyond the file's faces";
      IT::Intrinsic_triangulation<> t(mesh);
      return exercise(t, false);
    });
    if (!finding.empty()) {
      finding = (repair ? "repair on: " : "repair off: ") + finding;
      break;
    }
  }
  std::remove(path.c_str());
  return finding;
}

// Decodes the bytes of the `lengths` target. Past the end, every read gives
// the defaults (index 0, length 1), so that a short input is still a case.
class Byte_reader {
public:
  Byte_reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  // One tag byte, then: a special value (NaN, infinities, zeros, negative,
  // the extremes of double), a small multiple of 1/8 (valid triangles are
  // frequent), a power-of-two scaling of a short mantissa over the whole
  // exponent range, or eight raw bytes.
  double length() {
    if (empty()) return 1.0;
    static const double special[16] = {std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::infinity(),
                                       -std::numeric_limits<double>::infinity(),
                                       0.0,
                                       -0.0,
                                       -1.0,
                                       std::numeric_limits<double>::max(),
                                       -std::numeric_limits<double>::max(),
                                       std::numeric_limits<double>::min(),
                                       std::numeric_limits<double>::denorm_min(),
                                       1e-300,
                                       1e300,
                                       1e-160,
                                       1e160,
                                       0.5,
                                       3 * std::numeric_limits<double>::denorm_min()};
    const std::uint8_t tag = byte();
    if (tag < 16) return special[tag];
    if (tag < 128) return (tag - 15) / 8.0;
    if (tag < 192) {
      const double mantissa = 1.0 + byte() / 256.0;
      const int exponent = static_cast<std::int8_t>(byte()) * 9;
      return std::ldexp(mantissa, exponent);
    }
    std::uint8_t raw[8] = {};
    for (std::uint8_t& b : raw) b = byte();
    double x;
    std::memcpy(&x, raw, sizeof x);
    return x;
  }

private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

template <class Traits>
std::string construct_with(Byte_reader& in, int mode, bool raw_indices, bool degenerate_allowed, int nv, int nf) {
  const IT::Geometry_check check =
      degenerate_allowed ? IT::Geometry_check::allow_degenerate_faces : IT::Geometry_check::strict;
  const auto index = [&]() -> int {
    const std::uint8_t b = in.byte();
    return raw_indices ? static_cast<std::int8_t>(b) : b % nv;
  };
  if (mode == 2) {  // the Delta-complex constructor: explicit edges, one length each
    const int ne = in.byte() % 40;
    std::vector<std::array<IT::size_type, 3>> faces(nf), face_edges(nf);
    for (auto& f : faces)
      for (auto& v : f) v = static_cast<IT::size_type>(index());
    for (auto& f : face_edges)
      for (auto& e : f) e = static_cast<IT::size_type>(raw_indices ? in.byte() : in.byte() % (ne + 1));
    std::vector<typename Traits::FT> lengths(ne);
    for (auto& l : lengths) l = Traits::from_double(in.length());
    IT::Intrinsic_triangulation<Traits> t(static_cast<IT::size_type>(nv), faces, face_edges, std::move(lengths), check);
    return exercise(t, degenerate_allowed);
  }
  std::vector<std::array<int, 3>> faces(nf);
  for (auto& f : faces)
    for (auto& v : f) v = index();
  std::vector<std::array<double, 3>> sides(nf);
  std::map<std::pair<int, int>, double> length_of_pair;  // mode 1: the two sides of an edge agree
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      if (mode == 0) {
        sides[f][k] = in.length();
        continue;
      }
      const auto key = std::minmax(faces[f][k], faces[f][(k + 1) % 3]);
      auto it = length_of_pair.find(key);
      if (it == length_of_pair.end()) it = length_of_pair.emplace(key, in.length()).first;
      sides[f][k] = it->second;
    }
  IT::Intrinsic_triangulation<Traits> t(faces, sides, check);
  return exercise(t, degenerate_allowed);
}

}  // namespace

std::string read_off(const std::uint8_t* data, std::size_t size) { return read_mesh(data, size, "off"); }
std::string read_obj(const std::uint8_t* data, std::size_t size) { return read_mesh(data, size, "obj"); }
std::string read_ply(const std::uint8_t* data, std::size_t size) { return read_mesh(data, size, "ply"); }
std::string read_stl(const std::uint8_t* data, std::size_t size) { return read_mesh(data, size, "stl"); }

std::string read_itri(const std::uint8_t* data, std::size_t size) {
  return expecting_typed_errors([&]() -> std::string {
    std::istringstream is(std::string(reinterpret_cast<const char*>(data), size));
    IT::IO::Itri_file<> file = IT::IO::read_itri(is, "<fuzz>");
    auto& t = file.triangulation;
    if (std::string s = t.check_validity(); !s.empty()) return "read an invalid triangulation: " + s;
    // What is written reads back with the same counts and lengths, bit for bit.
    std::ostringstream os;
    IT::IO::write_itri(os, t);
    std::istringstream back(os.str());
    const IT::IO::Itri_file<> again = IT::IO::read_itri(back, "<written>");
    const auto& u = again.triangulation;
    if (u.number_of_vertices() != t.number_of_vertices() || u.number_of_edges() != t.number_of_edges() ||
        u.number_of_faces() != t.number_of_faces())
      return "write_itri then read_itri changed the counts";
    for (const auto e : t.edges())
      if (!(u.length(e) == t.length(e))) return "write_itri then read_itri changed a length";
    return exercise(t, false);
  });
}

// Layout of the bytes: a flags byte (mode = flags % 3: 0 side lengths per
// face, 1 one length per vertex pair so that glued sides agree, 2 the
// Delta-complex constructor; bit 2: Geometry_check::allow_degenerate_faces
// then mollify(); bit 3: Double_intrinsic_traits instead of the default;
// bit 4: raw signed vertex indices instead of indices modulo the vertex
// count), the vertex count (1 + byte % 16), the face count (byte % 33), then
// three vertex indices per face, and the lengths (Byte_reader::length).
std::string construct_from_lengths(const std::uint8_t* data, std::size_t size) {
  Byte_reader in(data, size);
  const std::uint8_t flags = in.byte();
  const int mode = flags % 3;
  const bool degenerate_allowed = (flags >> 2) & 1, inexact = (flags >> 3) & 1, raw_indices = (flags >> 4) & 1;
  const int nv = 1 + in.byte() % 16, nf = in.byte() % 33;
  return expecting_typed_errors([&]() -> std::string {
    if (inexact) return construct_with<IT::Double_intrinsic_traits>(in, mode, raw_indices, degenerate_allowed, nv, nf);
    return construct_with<IT::Filtered_intrinsic_traits>(in, mode, raw_indices, degenerate_allowed, nv, nf);
  });
}

Entry_point entry_point(const std::string& target) {
  if (target == "off") return &read_off;
  if (target == "obj") return &read_obj;
  if (target == "ply") return &read_ply;
  if (target == "stl") return &read_stl;
  if (target == "itri") return &read_itri;
  if (target == "lengths") return &construct_from_lengths;
  return nullptr;
}

}  // namespace intrinsic_fuzz
