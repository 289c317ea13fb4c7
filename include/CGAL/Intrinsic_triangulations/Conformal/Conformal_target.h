// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_TARGET_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_CONFORMAL_TARGET_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <optional>
#include <utility>
#include <vector>

/// \file Conformal_target.h
/// What `conformal_equivalence()` is asked: target angle sums, fixed scale
/// factors, or a disk with one of two boundary conditions.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The boundary condition of a flat disk (`Conformal_target::disk()`).
enum class Disk_boundary {
  /// The boundary edges keep their lengths: `u = 0` at every boundary vertex,
  /// angle sum `2 pi` at every interior vertex.
  fixed_lengths,
  /// The boundary vertices lie on a circle: angle sum `2 pi` inside, and at a
  /// boundary vertex `pi` minus the turning angle of the polygon inscribed in a
  /// circle with the current boundary lengths (recomputed after every Newton
  /// step, so that lengths and angles agree at convergence).
  circle
};

/// \ingroup PkgIntrinsicTriangulationsConformal
/// The target of `conformal_equivalence()`: per vertex either a target angle
/// sum or a fixed log scale factor, or one of the disk targets.
///
/// With `angle_sums()`, every vertex not in `fixed_scale_factors` has the
/// target `angle_sum[v.idx()]` (radians, positive). Without fixed vertices the
/// targets must satisfy Gauss-Bonnet: the sum over interior vertices of
/// `2 pi - angle_sum[v]` plus the sum over boundary vertices of
/// `pi - angle_sum[v]` is `2 pi chi`, and the solution is unique up to a
/// constant (one vertex keeps `u = 0`). With `disk()`, the surface
/// must be a topological disk (connected, one boundary loop, genus 0).
struct Conformal_target {
  /// The disk target, if this is one; `angle_sum` and `fixed_scale_factors` are then ignored.
  std::optional<Disk_boundary> disk_boundary;
  /// Target angle sums per vertex index (size: the triangulation's vertex capacity).
  std::vector<double> angle_sum;
  /// Vertices whose log scale factor is fixed (Dirichlet), with its value.
  std::vector<std::pair<Vertex_index, double>> fixed_scale_factors;

  /// A flat disk with the boundary condition `b`.
  static Conformal_target disk(Disk_boundary b = Disk_boundary::circle) {
    Conformal_target t;
    t.disk_boundary = b;
    return t;
  }
  /// The target angle sums `per_vertex`, indexed by vertex index.
  static Conformal_target angle_sums(std::vector<double> per_vertex) {
    Conformal_target t;
    t.angle_sum = std::move(per_vertex);
    return t;
  }
  /// Fixes the log scale factor of `v` to `u` (its angle sum then has no target).
  Conformal_target& fix_scale_factor(Vertex_index v, double u) {
    fixed_scale_factors.emplace_back(v, u);
    return *this;
  }
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
