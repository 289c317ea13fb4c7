// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_READ_ERRORS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_READ_ERRORS_H

// Error reporting shared by all steps of `read_surface_mesh()`. Every message
// starts with "read_surface_mesh: 'PATH': " so that a caller can always tell
// which file failed, and file content is quoted only through `excerpt()`, which
// keeps messages short and printable even for binary or hostile input.

#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

template <class E>
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw E("read_surface_mesh: " + quoted(path) + ": " + what);
}
// The same, naming the option that would accept the input.
template <class E>
[[noreturn]] void fail(const std::string& path, const std::string& what, Remedy remedy) {
  throw E("read_surface_mesh: " + quoted(path) + ": " + what, remedy);
}

inline std::string excerpt(const char* b, const char* e, std::size_t max_chars = 40) {
  std::string s;
  for (const char* p = b; p < e && s.size() < max_chars; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '\r' || c == '\n') break;
    if (c >= 32 && c < 127) s += static_cast<char>(c);
    else s += '?';
  }
  if (e - b > static_cast<std::ptrdiff_t>(max_chars)) s += "...";
  return "'" + s + "'";
}

// A number as a message shows it: shortest round-trip form, no trailing zeros.
inline std::string format_number(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

// The whitespace-delimited token starting at b.
inline std::string token_excerpt(const char* b, const char* e) {
  const char* t = b;
  while (t < e && !(*t == ' ' || *t == '\t' || *t == '\n' || *t == '\r' || *t == '\v' || *t == '\f')) ++t;
  return excerpt(b, t, 24);
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_READ_ERRORS_H
