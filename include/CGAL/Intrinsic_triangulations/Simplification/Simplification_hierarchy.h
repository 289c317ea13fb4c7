// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_SIMPLIFICATION_HIERARCHY_H
#define CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_SIMPLIFICATION_HIERARCHY_H

#include <CGAL/Intrinsic_triangulations/Correspondence/Tracked_points.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Intrinsic_simplification.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Prolongation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <Eigen/SparseCore>

#include <cstddef>
#include <string>
#include <vector>

/// \file Simplification/Simplification_hierarchy.h
/// A hierarchy of coarser and coarser intrinsic triangulations of one input,
/// recorded during one simplification, with the prolongations between
/// consecutive levels and to the input (the operators of multigrid).

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// One level of a `Simplification_hierarchy`.
struct Simplification_level {
  /// The level's vertices, in the order of the matrices' columns (live
  /// vertices in index order). The simplification only removes vertices, so
  /// each is an input vertex, of the same index.
  std::vector<Vertex_index> vertices;
  /// Input vertices x this level's vertices: the barycentric coordinates of
  /// each input vertex in the face of this level that holds it
  /// (`prolongation_matrix()` at the time the level was reached).
  Eigen::SparseMatrix<double> to_input;
  /// The finer level's vertices (the input's for level 0) x this level's
  /// vertices: the rows of `to_input` of the finer level's vertices. It
  /// interpolates linearly from this level to the one before, which is what a
  /// multigrid cycle prolongs through (its transpose restricts).
  Eigen::SparseMatrix<double> to_finer;
  /// The number of vertices removed to reach this level from the one before.
  std::size_t removed_vertices = 0;
};

/// \ingroup PkgIntrinsicTriangulationsSimplification
/// The levels recorded by `simplify_hierarchy()`, finest first.
struct Simplification_hierarchy {
  /// The number of input vertices (the rows of every `to_input`).
  std::size_t input_vertices = 0;
  /// The levels, of decreasing vertex counts.
  std::vector<Simplification_level> levels;
  /// The simplification's own result (over all levels).
  Simplification_result result;
};

namespace internal {

// Restricts the rows of `to_input` to the input vertices `rows` (the finer
// level's vertices, in its column order).
inline Eigen::SparseMatrix<double> rows_of(const Eigen::SparseMatrix<double>& to_input,
                                           const std::vector<Vertex_index>& rows) {
  Eigen::SparseMatrix<double, Eigen::RowMajor> by_rows = to_input;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(3 * rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(by_rows, Eigen::Index(rows[r].idx())); it;
         ++it)
      trip.emplace_back(Eigen::Index(r), it.col(), it.value());
  Eigen::SparseMatrix<double> out(Eigen::Index(rows.size()), to_input.cols());
  out.setFromTriplets(trip.begin(), trip.end());
  return out;
}

// Records a level whenever the vertex count reaches the next target (after a
// removal and the Delaunay flips that follow it, when the tracked points are
// current).
template <class Tri>
struct Hierarchy_recorder {
  const std::vector<std::size_t>* targets;
  Simplification_hierarchy* out;
  std::size_t next = 0, removed = 0;

  void record(const Tri& t) {
    Simplification_level level;
    for (const Vertex_index v : t.vertices()) level.vertices.push_back(v);
    level.to_input = prolongation_matrix(t);
    if (out->levels.empty()) {
      level.to_finer = level.to_input;
    } else {
      level.to_finer = rows_of(level.to_input, out->levels.back().vertices);
    }
    level.removed_vertices = removed;
    removed = 0;
    out->levels.push_back(std::move(level));
    ++next;
  }
  void on_started(const Tri&) {}
  void on_selected(const Tri&, Vertex_index, double) {}
  void on_skipped(const Tri&, Vertex_index, Simplification::Skip_reason) {}
  void on_removed(const Tri& t, Vertex_index) {
    ++removed;
    while (next < targets->size() && std::size_t(t.number_of_vertices()) <= (*targets)[next]) record(t);
  }
  // Levels the simplification could not reach are the final state.
  void on_finished(const Tri& t) {
    while (next < targets->size()) record(t);
  }
};

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsSimplification
///
/// Simplifies `t` (as `simplify()`) down to the last of `vertex_counts`,
/// recording a level each time the number of vertices reaches the next
/// count: its vertices, its prolongation to the input and its prolongation to
/// the level before (for level 0, to the input). One simplification makes all
/// levels, so each level's measures and costs carry what the finer ones
/// absorbed. A level the simplification cannot reach (every remaining vertex
/// skipped) is its final state, with more vertices than asked.
///
/// Named parameters: those of `simplify()` except `visitor`.
///
/// \throws Invalid_argument if `vertex_counts` is empty, not strictly
///         decreasing, has a count of 0, or a first count not below the
///         number of vertices of `t`.
template <class Traits, class NamedParameters = CGAL::parameters::Default_named_parameters>
Simplification_hierarchy simplify_hierarchy(Intrinsic_triangulation<Traits, Tracked_points>& t,
                                            const std::vector<std::size_t>& vertex_counts,
                                            const NamedParameters& np = CGAL::parameters::default_values()) {
  using Tri = Intrinsic_triangulation<Traits, Tracked_points>;
  if (vertex_counts.empty()) throw Invalid_argument("simplify_hierarchy: give at least one vertex count");
  for (std::size_t i = 0; i < vertex_counts.size(); ++i) {
    if (vertex_counts[i] == 0) throw Invalid_argument("simplify_hierarchy: a level needs at least one vertex");
    if (i > 0 && !(vertex_counts[i] < vertex_counts[i - 1]))
      throw Invalid_argument("simplify_hierarchy: the vertex counts must decrease strictly (count " +
                             std::to_string(i) + " is " + std::to_string(vertex_counts[i]) + ")");
  }
  if (!(vertex_counts.front() < std::size_t(t.number_of_vertices())))
    throw Invalid_argument("simplify_hierarchy: the first count (" + std::to_string(vertex_counts.front()) +
                           ") must be below the triangulation's " + std::to_string(t.number_of_vertices()) +
                           " vertices");
  Simplification_hierarchy h;
  h.input_vertices = t.correspondence().number_of_input_vertices();
  internal::Hierarchy_recorder<Tri> recorder{&vertex_counts, &h};
  h.result = simplify(t, Simplification::Stop_at_vertex_count(vertex_counts.back()),
                      Named_parameters<NamedParameters>(np).visitor(std::ref(recorder)));
  return h;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_SIMPLIFICATION_SIMPLIFICATION_HIERARCHY_H
