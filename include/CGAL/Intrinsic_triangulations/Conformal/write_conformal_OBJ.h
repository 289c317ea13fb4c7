// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_WRITE_CONFORMAL_OBJ_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_WRITE_CONFORMAL_OBJ_H

/// \file Conformal/write_conformal_OBJ.h
/// A conformal map on its common subdivision written as a textured OBJ.

#include <CGAL/Intrinsic_triangulations/Conformal/Conformal_common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <map>
#include <ostream>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
///
/// Writes `m` as OBJ text: one `v x y z` per subdivision vertex (its point
/// on the input, in vertex order), one `vt u v` per distinct pair (vertex,
/// uv) in the order first met (so a vertex has one texture coordinate where
/// the layouts of its faces agree, one per side of a cut where they do not;
/// pairs are compared bit for bit), then one polygonal face `f v/vt ...` per
/// subdivision face, counterclockwise (not triangulated; 1-based indices).
/// Numbers are written with 17 significant digits, so that they read back
/// exactly. Returns the number of `vt` lines.
/// \throws Intrinsic_error if the stream fails.
inline std::size_t write_conformal_OBJ(std::ostream& out, const Conformal_map_polygons& m) {
  const auto old_precision = out.precision(17);
  out << "# conformal map on the common subdivision: v on the input, vt in the plane\n";
  for (const auto& p : m.points) out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  // Keyed by the vertex and the bits of its uv.
  using Key = std::pair<std::size_t, std::array<unsigned long long, 2>>;
  std::map<Key, std::size_t> vt_of;
  std::vector<std::size_t> corner_vt(m.corner_vertex.size());
  for (std::size_t c = 0; c < m.corner_vertex.size(); ++c) {
    Key k{m.corner_vertex[c], {}};
    std::memcpy(&k.second[0], &m.corner_uv[c][0], sizeof(double));
    std::memcpy(&k.second[1], &m.corner_uv[c][1], sizeof(double));
    const auto [it, inserted] = vt_of.emplace(k, vt_of.size());
    if (inserted) out << "vt " << m.corner_uv[c][0] << ' ' << m.corner_uv[c][1] << '\n';
    corner_vt[c] = it->second;
  }
  for (std::size_t f = 0; f + 1 < m.face_offsets.size(); ++f) {
    out << 'f';
    for (std::size_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c)
      out << ' ' << m.corner_vertex[c] + 1 << '/' << corner_vt[c] + 1;
    out << '\n';
  }
  out.precision(old_precision);
  if (!out) throw Intrinsic_error("write_conformal_OBJ: the stream failed; check the path and free space");
  return vt_of.size();
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_WRITE_CONFORMAL_OBJ_H
