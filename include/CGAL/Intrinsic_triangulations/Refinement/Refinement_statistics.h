// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_REFINEMENT_REFINEMENT_STATISTICS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_REFINEMENT_REFINEMENT_STATISTICS_H

#include <cstddef>
#include <limits>

/// \file Refinement/Refinement_statistics.h
/// What `delaunay_refine()` reports.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// Why a face below the angle bound is left alone by `delaunay_refine()`
/// (see the exemption rule there and in the user manual).
enum class Refinement_exemption {
  none,                       ///< not exempt: the guarantee covers the face
  small_input_angle_corner,   ///< a corner at an input vertex whose sector (between consecutive boundary or
                              ///< constrained edges, or its whole cone angle) is below 60 degrees
  small_input_angle_segments  ///< its shortest side joins two vertices on distinct segments that share an
                              ///< input vertex with a sector below 60 degrees
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// Distributions of face quality, measured by `delaunay_refine()` before
/// and after the optional optimal Delaunay smoothing.
struct Face_quality_summary {
  std::size_t faces = 0;             ///< number of faces
  double min_angle_deg = 0;          ///< smallest corner angle
  double mean_min_angle_deg = 0;     ///< mean over faces of the smallest corner angle
  double max_angle_deg = 0;          ///< largest corner angle
  double faces_below_30_deg = 0;     ///< fraction of faces with a corner below 30 degrees
  double area_ratio = 0;             ///< largest face area over smallest
  double area_cv = 0;                ///< coefficient of variation of the face areas (standard deviation / mean)
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// The statistics returned by `delaunay_refine()`.
///
/// Every vertex insertion is counted once: `inserted_vertices =
/// circumcenter_insertions + segment_splits`; Chew's deletions are
/// `removed_vertices`; circumcenters hidden from their face by a segment, or
/// lying on one, are not inserted: that segment is split instead
/// (`rejected_circumcenters`, each also counted in `segment_splits`).
/// So the final number of vertices is the initial one plus
/// `inserted_vertices` minus `removed_vertices` (smoothing keeps it, except
/// for `odt_lost_vertices`).
struct Refinement_statistics {
  std::size_t inserted_vertices = 0;        ///< vertices inserted and kept (circumcenters and segment midpoints)
  std::size_t circumcenter_insertions = 0;  ///< circumcenters (or points on edges) inserted and kept
  std::size_t segment_splits = 0;           ///< boundary or constrained edges split at their midpoint
  std::size_t removed_vertices = 0;         ///< inserted vertices removed within a split segment's diametral circle
  std::size_t rejected_circumcenters = 0;   ///< circumcenters replaced by a segment split (hidden by it or on it)
  std::size_t skipped_faces = 0;            ///< bad faces whose circumcenter could not be inserted (at a vertex,
                                            ///< numerically degenerate, or a walk beyond its step bound)
  std::size_t flips = 0;                    ///< edge flips, by refinement and smoothing
  bool max_insertions_reached = false;      ///< the insertion budget stopped the refinement
  std::size_t bad_faces_left = 0;           ///< faces not exempt that still fail a criterion at the end
  double min_angle_deg = std::numeric_limits<double>::quiet_NaN();  ///< smallest corner angle of the result
  /// Smallest corner angle over the faces the guarantee covers (the faces
  /// that are not exempt); NaN if there are none.
  double min_angle_refinable_deg = std::numeric_limits<double>::quiet_NaN();
  std::size_t exempt_small_input_angle_corner = 0;    ///< exempt faces, `Refinement_exemption::small_input_angle_corner`
  std::size_t exempt_small_input_angle_segments = 0;  ///< exempt faces, `Refinement_exemption::small_input_angle_segments`
  /// The number of exempt faces: faces below the angle bound left alone by the exemption rule.
  std::size_t exempt_faces() const { return exempt_small_input_angle_corner + exempt_small_input_angle_segments; }

  std::size_t odt_iterations = 0;     ///< smoothing iterations run (fewer than asked once converged)
  std::size_t odt_moves = 0;          ///< vertex moves made by smoothing
  std::size_t odt_lost_vertices = 0;  ///< vertices removed by smoothing and not reinserted (numerical failures)
  Face_quality_summary before_odt;    ///< quality before smoothing (only when smoothing ran)
  Face_quality_summary after_odt;     ///< quality after smoothing (only when smoothing ran)
};

/// \ingroup PkgIntrinsicTriangulationsAlgorithms
/// What `delaunay_refine()` tells its `progress` callback (see
/// `Named_parameters::progress()`): once before the first insertion, every
/// 64 steps, and once when the refinement ends (before any smoothing), where
/// `inserted_vertices` and `segment_splits` equal those of the returned
/// `Refinement_statistics`. The counts never decrease.
struct Refinement_progress {
  std::size_t inserted_vertices = 0;  ///< vertices inserted so far (circumcenters and segment midpoints)
  std::size_t segment_splits = 0;     ///< of which segment midpoints
  std::size_t removed_vertices = 0;   ///< inserted vertices removed again (Chew's deletions)
  /// Bad faces waiting in the queue: an upper bound on the bad faces left (a
  /// queued face may have become good or been queued twice); 0 at the end
  /// unless the insertion budget stopped the refinement.
  std::size_t bad_faces_queued = 0;
  std::size_t max_insertions = 0;     ///< the insertion budget
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
