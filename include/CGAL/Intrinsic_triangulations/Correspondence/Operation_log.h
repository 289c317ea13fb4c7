// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_OPERATION_LOG_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_OPERATION_LOG_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <cstddef>
#include <string>
#include <vector>

/// \file Correspondence/Operation_log.h
/// The history of the local operations applied to an intrinsic triangulation,
/// and its replay on a copy of the original triangulation.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// The kind of one recorded operation.
enum class Operation_kind : unsigned char {
  flip,                     ///< `flip_unchecked(edge)`
  make_flipped_edge_Delaunay, ///< `make_flipped_edge_Delaunay(edge)` after a flip
  scale_vertex,             ///< `scale_vertex(vertex, factor)`
  remove_vertex             ///< `remove_vertex(vertex)` (its flips are recorded before it)
};

/// \ingroup PkgIntrinsicTriangulationsRef
/// One recorded operation: its kind, the index of its edge or vertex and,
/// for `scale_vertex`, the factor (a `double`: the simplification computes
/// its factors in `double`, so the record is exact).
struct Operation {
  Operation_kind kind;   ///< What was done.
  size_type index;       ///< The edge (flips) or vertex (scale, removal) index.
  double factor = 1.0;   ///< The scale factor of `scale_vertex`.
};

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The recorded history of flips, vertex scalings and vertex removals of a
/// triangulation. Since every local operation of `Intrinsic_triangulation`
/// is deterministic (indices and lengths), replaying the history on a copy of
/// the triangulation it started from rebuilds the same triangulation, index
/// for index and length for length.
class Operation_log {
public:
  /// The operations in the order they were applied.
  const std::vector<Operation>& operations() const { return ops_; }
  /// The number of operations.
  std::size_t size() const { return ops_.size(); }
  /// Appends an operation.
  void push_back(const Operation& op) { ops_.push_back(op); }
  /// Forgets everything.
  void clear() { ops_.clear(); }

  /// Applies the recorded operations to `t`, which must be the triangulation
  /// the history started from (same connectivity and lengths).
  /// \throws Invalid_argument if an operation does not apply (another
  ///         starting triangulation).
  template <class Tri>
  void replay(Tri& t) const {
    using FT = typename Tri::FT;
    using Traits = typename Tri::Traits_type;
    for (std::size_t i = 0; i < ops_.size(); ++i) {
      const Operation& op = ops_[i];
      const auto fail = [&](const char* what) {
        throw Invalid_argument("replay: operation " + std::to_string(i) + " (" + what + ") does not apply");
      };
      switch (op.kind) {
      case Operation_kind::flip: {
        const Edge_index e(op.index);
        if (e.idx() >= t.complex().edge_capacity() || t.complex().is_removed(e) || !t.can_flip(e)) fail("flip");
        t.flip_unchecked(e);
        break;
      }
      case Operation_kind::make_flipped_edge_Delaunay: {
        const Edge_index e(op.index);
        if (e.idx() >= t.complex().edge_capacity() || t.complex().is_removed(e)) fail("Delaunay adjustment");
        t.make_flipped_edge_Delaunay(e);
        break;
      }
      case Operation_kind::scale_vertex: {
        const Vertex_index v(op.index);
        if (v.idx() >= t.complex().vertex_capacity() || t.complex().is_removed(v)) fail("scale");
        if (!t.scale_vertex(v, FT(Traits::from_double(op.factor)))) fail("scale");
        break;
      }
      case Operation_kind::remove_vertex: {
        const Vertex_index v(op.index);
        if (v.idx() >= t.complex().vertex_capacity() || t.complex().is_removed(v)) fail("removal");
        if (!t.remove_vertex(v)) fail("removal");
        break;
      }
      }
    }
  }

private:
  std::vector<Operation> ops_;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_OPERATION_LOG_H
