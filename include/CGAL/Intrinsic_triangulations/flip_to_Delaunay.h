// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_FLIP_TO_DELAUNAY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_FLIP_TO_DELAUNAY_H

/// \file flip_to_Delaunay.h
/// Free-function form of Lawson flipping, in CGAL's style.

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Flips `t` to its intrinsic Delaunay triangulation (Lawson's algorithm),
/// never flipping boundary or constrained edges. Named parameter:
/// `edge_is_constrained_map` (a readable map `Edge_index -> bool`, in addition
/// to the triangulation's own constrained flags). Returns the number of flips.
/// See `Intrinsic_triangulation::flip_to_Delaunay()`.
template <class T, class C, class NamedParameters = parameters::Default_named_parameters>
std::size_t flip_to_Delaunay(Intrinsic_triangulation<T, C>& t,
                             const NamedParameters& np = parameters::default_values()) {
  return t.flip_to_Delaunay(np);
}

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
///
/// Whether every unconstrained edge of `t` is locally Delaunay by the traits'
/// predicate.
template <class T, class C>
bool is_Delaunay(const Intrinsic_triangulation<T, C>& t) {
  return t.is_Delaunay();
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
