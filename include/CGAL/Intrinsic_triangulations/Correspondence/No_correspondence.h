// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_NO_CORRESPONDENCE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_NO_CORRESPONDENCE_H

/// \file Correspondence/No_correspondence.h
/// The correspondence policy that keeps nothing: lengths only.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The correspondence policy that tracks nothing: the triangulation knows
/// its intrinsic geometry (edge lengths) but not where its edges run on the
/// input. Every hook is empty and inlines away.
///
/// \cgalModels `CorrespondencePolicy`
struct No_correspondence {
  /// Called once the triangulation is built.
  template <class Tri> void on_build(const Tri&) {}
  /// Called before edge `e` is flipped.
  template <class Tri, class E> void before_flip(const Tri&, E) {}
  /// Called after edge `e` was flipped.
  template <class Tri, class E> void after_flip(const Tri&, E) {}
  /// Called after vertex `v` was inserted in face `f`.
  template <class Tri, class V, class F> void after_insert_in_face(const Tri&, V, F) {}
  /// Called after vertex `v` split an edge; `e` is the new edge along the old one.
  template <class Tri, class V, class E> void after_split_edge(const Tri&, V, E) {}
  /// Called before vertex `v` is removed.
  template <class Tri, class V> void before_remove_vertex(const Tri&, V) {}
  /// Optional hook: called before the lengths at vertex `v` are scaled by `factor` (`scale_vertex()`).
  template <class Tri, class V, class FT> void before_scale_vertex(const Tri&, V, const FT&) {}
  /// Optional hook: called after the lengths at vertex `v` were scaled by `factor` (`scale_vertex()`).
  template <class Tri, class V, class FT> void after_scale_vertex(const Tri&, V, const FT&) {}
  /// Optional hook: called after vertex `v` was removed; `f` is the face now
  /// covering its place (the merged face; for an ear, the face across its
  /// inner side, null if none).
  template <class Tri, class V, class F> void after_remove_vertex(const Tri&, V, F) {}
  /// Optional hook: called at the end of `make_flipped_edge_Delaunay(e)`.
  template <class Tri, class E> void after_make_flipped_edge_Delaunay(const Tri&, E) {}
  /// Called before a vertex is inserted in face `f` at the normalized
  /// barycentric coordinates `b` (optional hook).
  template <class Tri, class F, class B> void before_insert_in_face(const Tri&, F, const B&) {}
  /// Called before the edge of `h` is split at parameter `t` from `source(h)` (optional hook).
  template <class Tri, class H, class T> void before_split_edge(const Tri&, H, const T&) {}
  /// Called when `remove_vertex(v)` starts, before any flip; may throw to refuse (optional hook).
  template <class Tri, class V> void before_remove_vertex_flips(const Tri&, V) {}
  /// Called after `mollify()` changed the lengths (optional hook).
  template <class Tri> void after_mollify(const Tri&) {}
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
