// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_NORMAL_COORDINATES_GEOMETRY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_NORMAL_COORDINATES_GEOMETRY_H

#include <CGAL/Intrinsic_triangulations/internal/Geometry/face_unfolding.h>

#include <vector>

// What the integer coordinates keep of the plane geometry of a trace: the
// input faces it crosses, unfolded along the intrinsic edge.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The layout along one trace: the input faces between consecutive crossings
// (faces[p] holds the piece before crossing p, faces.back() the last piece),
// the ends S and T of the straight segment.
template <class FT>
struct Trace_geometry {
  std::vector<Laid_out_face<FT>> faces;
  Vector_2<FT> S, T;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_NORMAL_COORDINATES_GEOMETRY_H
