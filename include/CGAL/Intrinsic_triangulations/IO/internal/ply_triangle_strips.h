// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_PLY_TRIANGLE_STRIPS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_PLY_TRIANGLE_STRIPS_H

// PLY triangle strips (`element tristrips` with a list property
// `vertex_indices`, strips separated by -1), as classic scanned models store
// their faces; CGAL's PLY reader skips the element. Strip k..k+2 is a triangle,
// every second one reversed so that the strip keeps one orientation; triangles
// with a repeated index (the joints of a strip) are skipped.

#include <CGAL/Intrinsic_triangulations/IO/internal/file_format_checks.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/text_scanning.h>

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

inline bool ply_type_is_signed(const std::string& t) {
  return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
}

// Reads the strips' indices (in file order, -1 kept as separator; the largest
// value of an unsigned index type also separates). Returns false if the file
// has no strips.
inline bool read_ply_strip_indices(const std::string& path, const std::string& data, const Ply_layout& layout,
                                   std::vector<long long>& out) {
  std::size_t strips = layout.elements.size(), strip_prop = 0;
  for (std::size_t k = 0; k < layout.elements.size() && strips == layout.elements.size(); ++k) {
    const Ply_element& el = layout.elements[k];
    if (el.name != "tristrips") continue;
    for (std::size_t q = 0; q < el.props.size(); ++q)
      if (el.props[q].list && (el.props[q].name == "vertex_indices" || el.props[q].name == "vertex_index")) {
        strips = k;
        strip_prop = q;
      }
  }
  if (strips == layout.elements.size()) return false;
  for (std::size_t k = 0; k <= strips; ++k)
    for (const Ply_property& pr : layout.elements[k].props)
      if (pr.size == 0 || (pr.list && pr.list_size == 0))
        fail<Input_error>(path, "PLY element '" + layout.elements[k].name + "' has a property of unknown type; "
                                "the triangle strips after it cannot be read");
  const Ply_property& sp = layout.elements[strips].props[strip_prop];
  const bool entry_signed = ply_type_is_signed(sp.entry_type);
  const long long unsigned_max = static_cast<long long>((std::uint64_t(1) << (8 * std::min<std::size_t>(sp.list_size, 7))) - 1);
  const char* const b = data.data();
  const char* const e = b + data.size();
  const Line_numbers lines{b};
  const char* p = b + layout.body;
  auto bad = [&](const char* at, const std::string& what) {
    fail<Input_error>(path, "PLY triangle strips (" + lines.at(at) + "): " + what);
  };
  // one value: a list count (size type) or an entry
  auto next_value = [&](std::size_t size, bool is_signed, bool wanted) -> long long {
    if (layout.format == Ply_layout::ascii) {
      while (p < e && is_space(*p)) ++p;
      const char* t = p;
      while (p < e && !is_space(*p)) ++p;
      if (t == p) bad(t, "the file ends inside the element data");
      if (!wanted) return 0;
      long long v = 0;
      const auto res = std::from_chars(t, p, v);
      if (res.ec != std::errc() || res.ptr != p) bad(t, "expected an integer, found " + excerpt(t, p, 24));
      return v;
    }
    if (static_cast<std::size_t>(e - p) < size) bad(e, "the file ends inside the element data");
    std::uint64_t v = 0;
    const unsigned char* u = reinterpret_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < size; ++k)
      v = (v << 8) | u[layout.format == Ply_layout::little ? size - 1 - k : k];
    p += size;
    if (is_signed && size < 8 && (v >> (8 * size - 1)) != 0) return static_cast<long long>(v) - (1ll << (8 * size));
    return static_cast<long long>(v);
  };
  for (std::size_t k = 0; k <= strips; ++k) {
    const Ply_element& el = layout.elements[k];
    for (std::size_t item = 0; item < el.count; ++item)
      for (std::size_t q = 0; q < el.props.size(); ++q) {
        const Ply_property& pr = el.props[q];
        const bool wanted = (k == strips && q == strip_prop);
        if (!pr.list) {
          next_value(pr.size, false, false);
          continue;
        }
        const long long n = next_value(pr.size, ply_type_is_signed(pr.size_type), true);
        if (n < 0) bad(p, "negative list length " + std::to_string(n));
        for (long long j = 0; j < n; ++j) {
          long long v = next_value(pr.list_size, entry_signed, wanted);
          if (!wanted) continue;
          if (!entry_signed && layout.format != Ply_layout::ascii && v == unsigned_max) v = -1;
          out.push_back(v);
        }
        if (wanted) out.push_back(-1);  // a new list starts a new strip
      }
  }
  return true;
}

// Appends the triangles of the file's strips to the soup; returns their number.
inline std::size_t append_ply_triangle_strips(const std::string& path, const std::string& data,
                                              const Ply_layout& layout, Soup& soup) {
  std::vector<long long> ids;
  if (!read_ply_strip_indices(path, data, layout, ids)) return 0;
  const std::size_t n = soup.points.size(), before = soup.polygons.size();
  std::size_t start = 0;  // first index of the current strip
  for (std::size_t j = 0; j < ids.size(); ++j) {
    const long long v = ids[j];
    if (v == -1) { start = j + 1; continue; }
    if (v < 0 || static_cast<unsigned long long>(v) >= n)
      fail<Invalid_connectivity>(path, "PLY triangle strips: entry " + std::to_string(j) + " references vertex " +
                                           std::to_string(v) + ", but the file has " + std::to_string(n) +
                                           " vertices (valid indices 0.." + std::to_string(n - 1) +
                                           ", and -1 separates strips)");
    if (j < start + 2) continue;
    const std::size_t a = static_cast<std::size_t>(ids[j - 2]), c = static_cast<std::size_t>(ids[j - 1]),
                      d = static_cast<std::size_t>(v);
    if (a == c || c == d || a == d) continue;
    if ((j - start) % 2 == 0) soup.polygons.push_back(Soup_polygon{a, c, d});
    else soup.polygons.push_back(Soup_polygon{c, a, d});
  }
  return soup.polygons.size() - before;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_PLY_TRIANGLE_STRIPS_H
