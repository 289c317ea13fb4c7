// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_DELTA_COMPLEX_H
#define CGAL_INTRINSIC_TRIANGULATIONS_DELTA_COMPLEX_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Core/Index_range.h>

#include <CGAL/Iterator_range.h>
#include <CGAL/assertions.h>

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

/// \file Delta_complex.h
/// The connectivity of an intrinsic triangulation.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// An array-based halfedge data structure for a triangulated surface seen as a
/// Delta-complex: triangles glued along edges, where loops (both ends of an
/// edge at one vertex), multiple edges between two vertices, self-glued
/// triangles and vertices of degree one or two are all legal, and the surface
/// may have boundary.
///
/// Halfedges `2e` and `2e+1` form edge `e`, so `opposite(h) == h ^ 1`. Each
/// halfedge stores its `next` halfedge, its `target` vertex and its `face`;
/// a border halfedge has a null face and its `next` runs along its border
/// loop, as in CGAL's HalfedgeGraph. `halfedge(v)` is a halfedge whose target
/// is `v`, a border one when `v` is on the boundary.
///
/// Removal tombstones elements: indices of the other elements stay valid; the
/// `number_of_*` functions count live elements and the `*_capacity` functions
/// the index range.
class Delta_complex {
public:
  /// Per-face vertex triple, counterclockwise.
  using Face_vertices = std::array<size_type, 3>;

  /// \name Creation
  /// @{

  /// An empty complex.
  Delta_complex() = default;

  /// Builds a complex from faces given by their vertices `faces[f] = {v0,v1,v2}`
  /// and their edges `face_edges[f] = {e0,e1,e2}`, edge `e_k` joining `v_k`
  /// and `v_(k+1 mod 3)`. Each edge index in `[0, number_of_edges)` must be used
  /// by one face side (a boundary edge) or two with opposite orientations (an
  /// interior edge), and every vertex in `[0, number_of_vertices)` by a face.
  /// Face `f` of the complex is `faces[f]`, with `halfedge(f)` the side `v0 -> v1`.
  /// \throws Invalid_connectivity naming the problem otherwise (bad index,
  ///         non-manifold edge or vertex, inconsistent orientation, isolated vertex).
  Delta_complex(size_type number_of_vertices, const std::vector<Face_vertices>& faces,
                const std::vector<std::array<size_type, 3>>& face_edges, size_type number_of_edges) {
    build(number_of_vertices, faces, face_edges, number_of_edges);
  }

  /// Builds a complex from a halfedge structure given as arrays over the
  /// the halfedges, numbered from 0 to 2E-1 (halfedges `2e` and `2e+1` forming edge `e`):
  /// the next halfedge, the target vertex and the face (`null_index` for a
  /// border halfedge) of each, for `number_of_vertices` vertices and
  /// `number_of_faces` faces, and optionally the halfedge of each face
  /// (otherwise one of its halfedges). This is how a FaceGraph is read: its
  /// own gluing, border loops included, is kept as it is.
  /// \throws Invalid_connectivity if an index is out of range, a face is not
  ///         a triangle, `next` does not chain halfedges, a vertex or an edge is
  ///         in no face, or a vertex is not manifold (several fans).
  static Delta_complex from_halfedges(size_type number_of_vertices, size_type number_of_faces,
                                      std::vector<size_type> next, std::vector<size_type> target,
                                      std::vector<size_type> face,
                                      const std::vector<size_type>& face_halfedge = {}) {
    return assemble(number_of_vertices, number_of_faces, std::move(next), std::move(target), std::move(face),
                    face_halfedge, Array_checks::all);
  }

  /// Same as `from_halfedges()` for arrays known to be consistent, as those
  /// read from a valid halfedge graph: the next halfedge of each halfedge
  /// starts where it ends and lies in the same face (or border loop), and
  /// each face is a cycle of three halfedges. This is a precondition, not
  /// checked (the FaceGraph constructor checks that faces are triangles by
  /// counting their sides while reading, which is much cheaper than following
  /// `next` at random). Indices out of range, vertices and edges in no face
  /// and non-manifold vertices are still reported.
  /// \throws Invalid_connectivity as `from_halfedges()`.
  static Delta_complex from_consistent_halfedges(size_type number_of_vertices, size_type number_of_faces,
                                                 std::vector<size_type> next, std::vector<size_type> target,
                                                 std::vector<size_type> face,
                                                 const std::vector<size_type>& face_halfedge = {}) {
    return assemble(number_of_vertices, number_of_faces, std::move(next), std::move(target), std::move(face),
                    face_halfedge, Array_checks::consistent);
  }

  /// Same as `from_consistent_halfedges()` for the arrays of a valid halfedge
  /// graph (`CGAL::is_valid_halfedge_graph()`) whose indices the caller has
  /// already checked, as the FaceGraph constructor of `Intrinsic_triangulation`
  /// does while reading one: every index is in range, every edge has a face on
  /// at least one side, `face_halfedge[f]`, given for every face, is a halfedge
  /// of face `f` (or `null_index`), and the halfedges ending at each vertex
  /// form one orbit of `h -> opposite(next(h))` (`is_valid_halfedge_graph()`
  /// counts them). These are preconditions, checked only when CGAL's
  /// preconditions are (the orbits: the walks around every vertex, most of the
  /// cost of this function otherwise). Still reported: faces without a
  /// halfedge, vertices in no face, and vertices at which several boundary
  /// halfedges end (a valid halfedge graph can join two fans of faces
  /// through their boundary at one vertex: a bowtie).
  /// \throws Invalid_connectivity as `from_halfedges()`.
  static Delta_complex from_checked_halfedges(size_type number_of_vertices, size_type number_of_faces,
                                              std::vector<size_type> next, std::vector<size_type> target,
                                              std::vector<size_type> face, std::vector<size_type> face_halfedge) {
    if (face_halfedge.size() != number_of_faces) throw Invalid_connectivity("one halfedge per face is needed");
    return assemble(number_of_vertices, number_of_faces, std::move(next), std::move(target), std::move(face),
                    std::move(face_halfedge), Array_checks::checked);
  }

  /// @}

  /// \name Navigation
  /// @{

  /// The other halfedge of `h`'s edge.
  static Halfedge_index opposite(Halfedge_index h) { return Halfedge_index(h.idx() ^ 1u); }
  /// The edge of `h`, oriented as `h`.
  static Edge_index edge(Halfedge_index h) { return Edge_index(h); }
  /// The halfedge `2e` of edge `e`.
  static Halfedge_index halfedge(Edge_index e) { return Halfedge_index(2 * e.idx()); }
  /// The next halfedge in `h`'s face (or border loop).
  Halfedge_index next(Halfedge_index h) const { return Halfedge_index(next_[h]); }
  /// The previous halfedge in `h`'s face (or border loop).
  Halfedge_index prev(Halfedge_index h) const {
    if (face_[h] != null_index) return next(next(h));
    Halfedge_index y = opposite(h);
    do { y = opposite(next(y)); } while (face_[y] != null_index);
    return y;
  }
  /// The vertex `h` points to.
  Vertex_index target(Halfedge_index h) const { return Vertex_index(target_[h]); }
  /// The vertex `h` starts from.
  Vertex_index source(Halfedge_index h) const { return Vertex_index(target_[h.idx() ^ 1u]); }
  /// The face of `h`, null for a border halfedge.
  Face_index face(Halfedge_index h) const { return Face_index(face_[h]); }
  /// A halfedge whose target is `v`, a border halfedge if `v` is on the boundary.
  Halfedge_index halfedge(Vertex_index v) const { return Halfedge_index(v_halfedge_[v]); }
  /// A halfedge of face `f`.
  Halfedge_index halfedge(Face_index f) const { return Halfedge_index(f_halfedge_[f]); }
  /// Whether `h` is a border halfedge.
  bool is_border(Halfedge_index h) const { return face_[h] == null_index; }
  /// Whether `e` is on the boundary.
  bool is_border(Edge_index e) const {
    return face_[2 * e.idx()] == null_index || face_[2 * e.idx() + 1] == null_index;
  }
  /// Whether `v` is on the boundary.
  bool is_border(Vertex_index v) const { return face_[v_halfedge_[v]] == null_index; }
  /// The next incoming halfedge around `target(h)`, clockwise seen from the
  /// outside (from a border halfedge it goes into the interior).
  Halfedge_index next_around_target(Halfedge_index h) const { return opposite(next(h)); }
  /// The number of edge ends at `v` (a loop counts twice).
  size_type degree(Vertex_index v) const {
    size_type d = 0;
    for ([[maybe_unused]] const Halfedge_index h : halfedges_around_target(v)) ++d;
    return d;
  }

  /// @}

  /// \name Sizes and ranges
  /// @{

  /// The number of live vertices.
  size_type number_of_vertices() const { return vertex_capacity() - removed_vertices_; }
  /// The number of live edges.
  size_type number_of_edges() const { return edge_capacity() - removed_edges_; }
  /// The number of live halfedges.
  size_type number_of_halfedges() const { return 2 * number_of_edges(); }
  /// The number of live faces.
  size_type number_of_faces() const { return face_capacity() - removed_faces_; }
  /// One past the largest vertex index.
  size_type vertex_capacity() const { return static_cast<size_type>(v_halfedge_.size()); }
  /// One past the largest edge index.
  size_type edge_capacity() const { return static_cast<size_type>(next_.size() / 2); }
  /// One past the largest halfedge index.
  size_type halfedge_capacity() const { return static_cast<size_type>(next_.size()); }
  /// One past the largest face index.
  size_type face_capacity() const { return static_cast<size_type>(f_halfedge_.size()); }
  /// Whether vertex `v` was removed.
  bool is_removed(Vertex_index v) const { return v_halfedge_[v] == null_index; }
  /// Whether edge `e` was removed.
  bool is_removed(Edge_index e) const { return next_[2 * e.idx()] == null_index; }
  /// Whether halfedge `h` was removed.
  bool is_removed(Halfedge_index h) const { return next_[h] == null_index; }
  /// Whether face `f` was removed.
  bool is_removed(Face_index f) const { return f_halfedge_[f] == null_index; }
  /// Whether any element was removed since creation.
  bool has_garbage() const { return removed_vertices_ + removed_edges_ + removed_faces_ > 0; }

private:
  struct Live_vertex { const Delta_complex* c; bool operator()(size_type i) const { return c->v_halfedge_[i] != null_index; } };
  struct Live_halfedge { const Delta_complex* c; bool operator()(size_type i) const { return c->next_[i] != null_index; } };
  struct Live_edge { const Delta_complex* c; bool operator()(size_type i) const { return c->next_[2 * i] != null_index; } };
  struct Live_face { const Delta_complex* c; bool operator()(size_type i) const { return c->f_halfedge_[i] != null_index; } };

public:
  /// Iterator over live vertices.
  using Vertex_iterator = internal::Live_index_iterator<Vertex_index, Live_vertex>;
  /// Iterator over live halfedges.
  using Halfedge_iterator = internal::Live_index_iterator<Halfedge_index, Live_halfedge>;
  /// Iterator over live edges.
  using Edge_iterator = internal::Live_index_iterator<Edge_index, Live_edge>;
  /// Iterator over live faces.
  using Face_iterator = internal::Live_index_iterator<Face_index, Live_face>;

  /// The live vertices.
  Iterator_range<Vertex_iterator> vertices() const {
    return {Vertex_iterator(0, vertex_capacity(), Live_vertex{this}),
            Vertex_iterator(vertex_capacity(), vertex_capacity(), Live_vertex{this})};
  }
  /// The live halfedges.
  Iterator_range<Halfedge_iterator> halfedges() const {
    return {Halfedge_iterator(0, halfedge_capacity(), Live_halfedge{this}),
            Halfedge_iterator(halfedge_capacity(), halfedge_capacity(), Live_halfedge{this})};
  }
  /// The live edges.
  Iterator_range<Edge_iterator> edges() const {
    return {Edge_iterator(0, edge_capacity(), Live_edge{this}),
            Edge_iterator(edge_capacity(), edge_capacity(), Live_edge{this})};
  }
  /// The live faces.
  Iterator_range<Face_iterator> faces() const {
    return {Face_iterator(0, face_capacity(), Live_face{this}),
            Face_iterator(face_capacity(), face_capacity(), Live_face{this})};
  }

  /// Iterator over the halfedges ending at a vertex (see `halfedges_around_target()`).
  using Halfedge_around_target_iterator = internal::Around_target_iterator<Delta_complex, internal::Halfedge_itself>;
  /// Iterator over the sources of the halfedges ending at a vertex.
  using Vertex_around_target_iterator = internal::Around_target_iterator<Delta_complex, internal::Source_of_halfedge>;
  /// Iterator over the faces of the halfedges ending at a vertex.
  using Face_around_target_iterator = internal::Around_target_iterator<Delta_complex, internal::Face_of_halfedge>;

  /// The halfedges ending at `target(h)`, once around from `h`, each followed
  /// by `next_around_target()` of it. A loop at the vertex appears twice (once
  /// per end), so the range has `degree()` elements.
  Iterator_range<Halfedge_around_target_iterator> halfedges_around_target(Halfedge_index h) const {
    return {Halfedge_around_target_iterator(this, h, false), Halfedge_around_target_iterator(this, h, true)};
  }
  /// The halfedges ending at `v`, from `halfedge(v)` (the border one on the boundary).
  Iterator_range<Halfedge_around_target_iterator> halfedges_around_target(Vertex_index v) const {
    return halfedges_around_target(halfedge(v));
  }
  /// The neighbours of `v`: the source of each halfedge of `halfedges_around_target(v)`
  /// (with repetitions for multiple edges and loops).
  Iterator_range<Vertex_around_target_iterator> vertices_around_target(Vertex_index v) const {
    return {Vertex_around_target_iterator(this, halfedge(v), false),
            Vertex_around_target_iterator(this, halfedge(v), true)};
  }
  /// The face of each halfedge of `halfedges_around_target(v)`: the corners at
  /// `v` (a null face for the border halfedge of a boundary vertex).
  Iterator_range<Face_around_target_iterator> faces_around_target(Vertex_index v) const {
    return {Face_around_target_iterator(this, halfedge(v), false), Face_around_target_iterator(this, halfedge(v), true)};
  }

  /// @}

  /// \name Local operations (connectivity only)
  /// Callers check geometric legality; see `Intrinsic_triangulation`.
  /// @{

  /// Whether the connectivity allows flipping `e`: interior, and its two
  /// halfedges in distinct faces (otherwise an endpoint has degree one).
  bool is_flippable(Edge_index e) const {
    const Halfedge_index h = halfedge(e), t = opposite(h);
    return !is_border(h) && !is_border(t) && face_[h] != face_[t];
  }

  /// Flips `e` inside the quadrilateral of its two faces. Halfedge `2e` ends
  /// up in the former face of `2e`, pointing from the apex of the other face
  /// to the apex of its own face (counterclockwise turn of the diagonal).
  /// \pre `is_flippable(e)`.
  void flip(Edge_index e) {
    const Halfedge_index h = halfedge(e), t = opposite(h);
    const Halfedge_index h1 = next(h), h2 = next(h1), t1 = next(t), t2 = next(t1);
    const size_type f1 = face_[h], f2 = face_[t];
    const size_type a = target_[t], b = target_[h], c = target_[h1], d = target_[t1];
    // New faces: (h: d->c, h2: c->a, t1: a->d) and (t: c->d, t2: d->b, h1: b->c).
    next_[h] = h2; next_[h2] = t1; next_[t1] = h;
    next_[t] = t2; next_[t2] = h1; next_[h1] = t;
    target_[h] = c; target_[t] = d;
    face_[t1] = f1; face_[h1] = f2;
    f_halfedge_[f1] = h; f_halfedge_[f2] = t;
    if (v_halfedge_[a] == t) v_halfedge_[a] = h2;
    if (v_halfedge_[b] == h) v_halfedge_[b] = t2;
  }

  /// Inserts a new vertex inside face `f`, joined to the three corners of `f`
  /// by three new edges. `f` keeps its side `halfedge(f)`; two new faces
  /// (the last two face indices) hold the sides `next(halfedge(f))` and
  /// `prev(halfedge(f))`. Returns the new vertex.
  Vertex_index insert_in_face(Face_index f) {
    const Halfedge_index h0 = halfedge(f), h1 = next(h0), h2 = next(h1);
    const size_type a = target_[h2], b = target_[h0], c = target_[h1];
    const size_type n = new_vertex();
    const size_type f1 = new_face(), f2 = new_face();
    // Edge to corner x: halfedge (n -> x) and its twin (x -> n).
    const size_type ea = new_edge(), eb = new_edge(), ec = new_edge();
    const size_type a_in = 2 * ea, a_out = 2 * ea + 1, b_in = 2 * eb, b_out = 2 * eb + 1,
                    c_in = 2 * ec, c_out = 2 * ec + 1;
    target_[a_in] = a; target_[a_out] = n;
    target_[b_in] = b; target_[b_out] = n;
    target_[c_in] = c; target_[c_out] = n;
    set_triangle(f, h0, b_out, a_in);
    set_triangle(f1, h1, c_out, b_in);
    set_triangle(f2, h2, a_out, c_in);
    v_halfedge_[n] = a_out;
    return Vertex_index(n);
  }

  /// Splits the edge of `side` by a new vertex, splitting its one or two
  /// faces. Let `h` be `side` if it is interior, `opposite(side)` otherwise:
  /// afterwards `h` runs from its old source to the new vertex, and halfedge
  /// `2e'` of the returned new edge `e'` runs from the new vertex to `h`'s old
  /// target. Returns the new vertex and `e'`.
  /// \pre the edge's two halfedges are not in the same face.
  std::pair<Vertex_index, Edge_index> split_edge(Halfedge_index side) {
    Halfedge_index h = side, t = opposite(side);
    if (is_border(h)) std::swap(h, t);
    const Halfedge_index h1 = next(h), h2 = next(h1);
    const size_type b = target_[h], c = target_[h1];
    const bool border = is_border(t);
    const Halfedge_index t_prev = border ? prev(t) : Halfedge_index();
    const size_type n = new_vertex();
    const size_type enb = new_edge(), enc = new_edge();
    const size_type nb = 2 * enb, bn = 2 * enb + 1, nc = 2 * enc, cn = 2 * enc + 1;
    // h: a->n, t: n->a, nb: n->b, bn: b->n, nc: n->c, cn: c->n.
    target_[h] = n;
    target_[t] = target_[h2];
    target_[nb] = b; target_[bn] = n;
    target_[nc] = c; target_[cn] = n;
    const size_type f1 = face_[h];
    const size_type f1b = new_face();
    set_triangle(f1, h, nc, h2);
    set_triangle(f1b, nb, h1, cn);
    if (v_halfedge_[b] == h) v_halfedge_[b] = nb;
    if (border) {
      next_[t_prev] = bn; next_[bn] = t; face_[bn] = null_index;
      v_halfedge_[n] = bn;
    } else {
      const Halfedge_index t1 = next(t), t2 = next(t1);
      const size_type d = target_[t1];
      const size_type end = new_edge();
      const size_type nd = 2 * end, dn = 2 * end + 1;
      target_[nd] = d; target_[dn] = n;
      const size_type f2 = face_[t];
      const size_type f2b = new_face();
      set_triangle(f2, t, t1, dn);
      set_triangle(f2b, bn, nd, t2);
      v_halfedge_[n] = h;
    }
    return {Vertex_index(n), Edge_index(Halfedge_index(nb))};
  }

  /// Whether `v` is an interior vertex of degree three whose three faces are
  /// distinct, so that `remove_degree_3_vertex(v)` applies.
  bool is_removable_degree_3(Vertex_index v) const {
    if (is_border(v) || degree(v) != 3) return false;
    const Halfedge_index in0 = halfedge(v), in1 = next_around_target(in0), in2 = next_around_target(in1);
    return face_[in0] != face_[in1] && face_[in1] != face_[in2] && face_[in0] != face_[in2] &&
           target_[next_[in0]] != v.idx() && target_[next_[in1]] != v.idx() && target_[next_[in2]] != v.idx();
  }

  /// Removes an interior vertex of degree three, merging its three faces into
  /// one, which is returned.
  /// \pre `is_removable_degree_3(v)`.
  Face_index remove_degree_3_vertex(Vertex_index v) {
    std::array<Halfedge_index, 3> in, out, side;
    in[0] = halfedge(v);
    in[1] = next_around_target(in[0]);
    in[2] = next_around_target(in[1]);
    for (int k = 0; k < 3; ++k) { out[k] = next(in[k]); side[k] = next(out[k]); }
    // side[k] runs y_k -> x_k and side[(k+1)%3] ends at y_k = target(out[k]).
    const size_type keep = face_[in[0]];
    const size_type gone1 = face_[in[1]], gone2 = face_[in[2]];
    for (int k = 0; k < 3; ++k) {
      const size_type y = target_[out[k]];
      if (v_halfedge_[y] == out[k].idx()) v_halfedge_[y] = side[(k + 1) % 3];
    }
    set_triangle(keep, side[0], side[2], side[1]);
    for (int k = 0; k < 3; ++k) remove_edge(edge(in[k]));
    remove_face(gone1);
    remove_face(gone2);
    v_halfedge_[v] = null_index;
    ++removed_vertices_;
    return Face_index(keep);
  }

  /// Whether `v` is a boundary vertex of degree two (an ear), so that
  /// `remove_ear_vertex(v)` applies.
  bool is_removable_ear(Vertex_index v) const {
    if (!is_border(v) || degree(v) != 2) return false;
    const Halfedge_index b_in = halfedge(v), b_out = next(b_in);
    return is_border(b_out) && opposite(b_out) == next(next(opposite(b_in))) && number_of_faces() > 1;
  }

  /// Removes a boundary vertex of degree two (an ear: one face, two boundary
  /// edges). Its face disappears and the side opposite `v` becomes a boundary edge.
  /// \pre `is_removable_ear(v)`.
  void remove_ear_vertex(Vertex_index v) {
    const Halfedge_index b_in = halfedge(v);      // border, x -> v
    const Halfedge_index b_out = next(b_in);      // border, v -> y
    const Halfedge_index side = next(opposite(b_in));  // interior x -> y, opposite v
    const Halfedge_index before = prev(b_in);
    const Halfedge_index after = next(b_out);
    const size_type f = face_[side];
    const size_type x = target_[before], y = target_[side];
    face_[side] = null_index;
    if (before == b_out) {
      next_[side] = side;  // the whole border loop was the ear's two edges
    } else {
      next_[before] = side;
      next_[side] = after;
    }
    v_halfedge_[y] = side;
    if (before != b_out) v_halfedge_[x] = before;
    remove_edge(edge(b_in));
    remove_edge(edge(b_out));
    remove_face(f);
    v_halfedge_[v] = null_index;
    ++removed_vertices_;
  }

  /// Whether `v` is a boundary vertex of degree three with two distinct faces,
  /// no loop and a border loop longer than its two boundary edges, so that
  /// `remove_boundary_degree_3_vertex(v)` applies.
  bool is_removable_boundary_degree_3(Vertex_index v) const {
    if (!is_border(v) || degree(v) != 3) return false;
    const Halfedge_index b_in = halfedge(v), b_out = next(b_in);
    if (!is_border(b_out) || next(b_out) == b_in) return false;
    const Halfedge_index a1 = next(opposite(b_out));  // v -> w
    return face_[a1] != face_[opposite(a1)] && target_[a1] != v.idx() && target_[b_out] != v.idx() &&
           source(b_in) != v && next(opposite(a1)) == opposite(b_in);
  }

  /// Removes a boundary vertex `v` of degree three, the inverse of
  /// `split_edge()` on a boundary edge: its faces `(x,v,w)` and `(w,v,y)` merge
  /// into `(x,w,y)`, which is returned, and its boundary edges `x-v` and `v-y`
  /// into one: the edge of `halfedge(v)`, which then joins `x` and `y`. The
  /// edge `v-w` and the edge of `v-y` are removed.
  /// \pre `is_removable_boundary_degree_3(v)`.
  Face_index remove_boundary_degree_3_vertex(Vertex_index v) {
    const Halfedge_index b_in = halfedge(v);           // border, x -> v (kept, becomes x -> y)
    const Halfedge_index b_out = next(b_in);           // border, v -> y (removed)
    const Halfedge_index i_in = opposite(b_out);       // y -> v, in face F1 = (y, v, w)
    const Halfedge_index a1 = next(i_in);              // v -> w (removed)
    const Halfedge_index s1 = next(a1);                // w -> y
    const Halfedge_index a2 = opposite(a1);            // w -> v, in face F2 = (w, v, x)
    const Halfedge_index o_in = next(a2);              // v -> x (kept, becomes y -> x)
    const Halfedge_index s2 = next(o_in);              // x -> w
    const size_type y = target_[b_out], w = target_[a1];
    const size_type keep = face_[a2], gone = face_[i_in];
    next_[b_in] = next_[b_out];
    target_[b_in] = y;
    set_triangle(keep, o_in, s2, s1);
    if (v_halfedge_[y] == b_out.idx()) v_halfedge_[y] = b_in;
    if (v_halfedge_[w] == a1.idx()) v_halfedge_[w] = s2;
    remove_edge(edge(b_out));
    remove_edge(edge(a1));
    remove_face(gone);
    v_halfedge_[v] = null_index;
    ++removed_vertices_;
    return Face_index(keep);
  }

  /// @}

  /// \name Validation
  /// @{

  /// Checks every connectivity invariant; returns an empty string when valid,
  /// otherwise a description of the first violation.
  std::string check_validity() const {
    for (const Halfedge_index h : halfedges()) {
      const Halfedge_index n = next(h);
      if (n.idx() >= halfedge_capacity() || is_removed(n)) return "halfedge " + std::to_string(h) + ": bad next";
      if (source(n) != target(h)) return "halfedge " + std::to_string(h) + ": next does not start at its target";
      if (face_[n] != face_[h]) return "halfedge " + std::to_string(h) + ": next in another face";
      if (!is_border(h)) {
        if (next(next(next(h))) != h) return "face of halfedge " + std::to_string(h) + " is not a triangle";
        if (is_removed(face(h))) return "halfedge " + std::to_string(h) + " in a removed face";
      }
      if (target(h).idx() >= vertex_capacity() || is_removed(target(h)))
        return "halfedge " + std::to_string(h) + ": bad target";
    }
    for (const Face_index f : faces()) {
      const Halfedge_index h = halfedge(f);
      if (is_removed(h) || face(h) != f) return "face " + std::to_string(f) + ": bad halfedge";
    }
    std::vector<size_type> incoming(vertex_capacity(), 0);
    std::vector<unsigned char> has_incoming_border(vertex_capacity(), 0);
    for (const Halfedge_index h : halfedges()) {
      ++incoming[target_[h]];
      if (is_border(h)) {
        if (has_incoming_border[target_[h]])
          return "vertex " + std::to_string(target_[h]) + " is not manifold (several boundary halfedges end at it)";
        has_incoming_border[target_[h]] = 1;
      }
    }
    for (const Vertex_index v : vertices()) {
      const Halfedge_index h = halfedge(v);
      if (is_removed(h) || target(h) != v) return "vertex " + std::to_string(v) + ": bad halfedge";
      const bool has_border = has_incoming_border[v] != 0;
      if (has_border != is_border(h)) return "vertex " + std::to_string(v) + ": halfedge is not its border halfedge";
    }
    const size_type bad = first_vertex_with_several_fans(incoming);
    if (bad != null_index) return "vertex " + std::to_string(bad) + " is not manifold";
    return {};
  }

  /// @}

private:
  // What assemble() checks of the arrays: everything (from_halfedges), all
  // but the chaining of `next` in each face (from_consistent_halfedges), or,
  // for arrays whose indices the caller checked (from_checked_halfedges),
  // none of the per-halfedge checks and the fans only under CGAL's
  // preconditions.
  enum class Array_checks { all, consistent, checked };

  static Delta_complex assemble(size_type number_of_vertices, size_type number_of_faces,
                                std::vector<size_type> next, std::vector<size_type> target, std::vector<size_type> face,
                                std::vector<size_type> face_halfedge, Array_checks checks) {
    Delta_complex c;
    const std::size_t nh = next.size();
    if (nh % 2 != 0 || target.size() != nh || face.size() != nh)
      throw Invalid_connectivity("halfedge arrays of inconsistent sizes");
    if (!face_halfedge.empty() && face_halfedge.size() != number_of_faces)
      throw Invalid_connectivity("one halfedge per face is needed");
    if (number_of_faces == 0) throw Invalid_connectivity("the triangulation has no face");
    c.next_ = std::move(next);
    c.target_ = std::move(target);
    c.face_ = std::move(face);
    c.v_halfedge_.assign(number_of_vertices, null_index);
    if (checks == Array_checks::checked) {
      c.f_halfedge_ = std::move(face_halfedge);
    } else {
      c.f_halfedge_.assign(number_of_faces, null_index);
      c.check_halfedge_indices(number_of_vertices, number_of_faces, face_halfedge, checks == Array_checks::all);
    }
    c.set_vertex_halfedges();
    for (size_type f = 0; f < number_of_faces; ++f)
      if (c.f_halfedge_[f] == null_index) throw Invalid_connectivity("face " + std::to_string(f) + " has no halfedge");
    if (checks == Array_checks::checked) {
      for (size_type v = 0; v < number_of_vertices; ++v)
        if (c.v_halfedge_[v] == null_index) throw_vertex_in_no_face(v);
      CGAL_precondition_code(c.require_every_vertex_in_one_fan();)
    } else {
      c.require_every_vertex_in_one_fan();
    }
    return c;
  }

  // The per-halfedge checks of assemble() (ranges, edges in no face and, with
  // `chaining`, that `next` chains each face as a triangle), installing each
  // face's halfedge: `face_halfedge[f]` if given (checked to be in f), else
  // one of its halfedges.
  void check_halfedge_indices(size_type number_of_vertices, size_type number_of_faces,
                              const std::vector<size_type>& face_halfedge, bool chaining) {
    const size_type nh = halfedge_capacity();
    for (size_type h = 0; h < nh; ++h) {
      const size_type n = next_[h], v = target_[h], f = face_[h];
      if (n >= nh || v >= number_of_vertices || (f != null_index && f >= number_of_faces))
        throw Invalid_connectivity("halfedge " + std::to_string(h) + " has an index out of range");
      if (chaining && (face_[n] != f || target_[n ^ 1u] != v))
        throw Invalid_connectivity("halfedge " + std::to_string(h) + ": next is not its successor in its face");
      if (f == null_index && face_[h ^ 1u] == null_index)
        throw Invalid_connectivity("edge " + std::to_string(h / 2) + " is in no face");
      if (f != null_index) {
        if (chaining && next_[next_[n]] != h)
          throw Invalid_connectivity("face " + std::to_string(f) + " is not a triangle");
        if (face_halfedge.empty()) f_halfedge_[f] = h;
      }
    }
    if (face_halfedge.empty()) return;
    for (size_type f = 0; f < number_of_faces; ++f) {
      if (face_halfedge[f] >= nh || face_[face_halfedge[f]] != f)
        throw Invalid_connectivity("face " + std::to_string(f) + ": its halfedge is not in it");
      f_halfedge_[f] = face_halfedge[f];
    }
  }

  void set_triangle(size_type f, size_type a, size_type b, size_type c) {
    next_[a] = b; next_[b] = c; next_[c] = a;
    face_[a] = face_[b] = face_[c] = f;
    f_halfedge_[f] = a;
  }
  size_type new_vertex() { v_halfedge_.push_back(null_index); return vertex_capacity() - 1; }
  size_type new_face() { f_halfedge_.push_back(null_index); return face_capacity() - 1; }
  size_type new_edge() {
    next_.push_back(null_index); next_.push_back(null_index);
    target_.push_back(null_index); target_.push_back(null_index);
    face_.push_back(null_index); face_.push_back(null_index);
    return edge_capacity() - 1;
  }
  void remove_edge(Edge_index e) {
    for (size_type h : {2 * e.idx(), 2 * e.idx() + 1}) { next_[h] = null_index; face_[h] = null_index; target_[h] = null_index; }
    ++removed_edges_;
  }
  void remove_face(size_type f) { f_halfedge_[f] = null_index; ++removed_faces_; }

  void build(size_type nv, const std::vector<Face_vertices>& faces,
             const std::vector<std::array<size_type, 3>>& face_edges, size_type ne) {
    if (faces.size() != face_edges.size())
      throw Invalid_connectivity("face list and face-edge list differ in size");
    if (faces.empty()) throw Invalid_connectivity("the triangulation has no face");
    v_halfedge_.assign(nv, null_index);
    f_halfedge_.assign(faces.size(), null_index);
    next_.assign(2 * std::size_t(ne), null_index);
    target_.assign(2 * std::size_t(ne), null_index);
    face_.assign(2 * std::size_t(ne), null_index);
    std::vector<unsigned char> used(ne, 0);
    std::vector<size_type> src(2 * std::size_t(ne), null_index);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      std::array<size_type, 3> hs{};
      for (int k = 0; k < 3; ++k) {
        const size_type u = faces[f][k], w = faces[f][(k + 1) % 3], e = face_edges[f][k];
        if (u >= nv || w >= nv)
          throw Invalid_connectivity("face " + std::to_string(f) + " has a vertex index out of range");
        if (e >= ne) throw Invalid_connectivity("face " + std::to_string(f) + " has an edge index out of range");
        if (used[e] >= 2)
          throw Invalid_connectivity("non-manifold edge " + std::to_string(e) + " (more than two faces)");
        const size_type h = 2 * e + used[e];
        if (used[e] == 1) {
          // The first side ran src[2e] -> target_[2e]; this one must run back.
          if (target_[2 * e] != u || src[2 * e] != w)
            throw Invalid_connectivity("edge " + std::to_string(e) +
                                       " is glued with inconsistent orientations (faces are not coherently oriented)");
        }
        ++used[e];
        src[h] = u;
        target_[h] = w;
        face_[h] = static_cast<size_type>(f);
        hs[k] = h;
      }
      next_[hs[0]] = hs[1]; next_[hs[1]] = hs[2]; next_[hs[2]] = hs[0];
      f_halfedge_[f] = hs[0];
    }
    for (size_type e = 0; e < ne; ++e) {
      if (used[e] == 0) throw Invalid_connectivity("edge " + std::to_string(e) + " is used by no face");
      if (used[e] == 1) {
        // The border twin runs opposite to the interior side.
        const size_type h = 2 * e, b = 2 * e + 1;
        target_[b] = src[h];
        face_[b] = null_index;
      }
    }
    // Border loops: next of a border halfedge is the border halfedge leaving its target.
    for (size_type e = 0; e < ne; ++e) {
      if (used[e] != 1) continue;
      const size_type b = 2 * e + 1;
      size_type x = b ^ 1u;  // interior, leaves target(b)
      for (size_type guard = 0;; ++guard) {
        if (guard > next_.size()) throw Invalid_connectivity("corrupt border around vertex " + std::to_string(target_[b]));
        const size_type p = next_[next_[x]];   // interior, ends at target(b)
        const size_type y = p ^ 1u;            // leaves target(b)
        if (face_[y] == null_index) { next_[b] = y; break; }
        x = y;
      }
    }
    set_vertex_halfedges();
    require_every_vertex_in_one_fan();
  }

  // halfedge(v): the halfedge of smallest index among the border ones ending
  // at v if there are any, else among all those ending at v (null if none).
  // Written by unconditional stores, in decreasing order so that the smallest
  // index is the last one written: no read of v_halfedge_ per halfedge.
  //
  // Throws if two border halfedges end at one vertex: its faces form several
  // fans that meet only there (each fan of a boundary vertex has one border
  // halfedge ending at the vertex). A valid halfedge graph can join them into
  // one orbit of h -> opposite(next(h)) through the border (a Surface_mesh
  // built with add_face() does), so the fan walk would not see it.
  void set_vertex_halfedges() {
    std::vector<size_type> border;
    for (size_type h = halfedge_capacity(); h-- > 0;) {
      v_halfedge_[target_[h]] = h;
      if (face_[h] == null_index) border.push_back(h);
    }
    for (const size_type h : border) v_halfedge_[target_[h]] = h;
    // Each vertex now has its smallest border halfedge: any other one differs.
    for (const size_type h : border)
      if (v_halfedge_[target_[h]] != h)
        throw Invalid_connectivity("non-manifold vertex " + std::to_string(target_[h]) +
                                   " (several boundary halfedges end at it: fans of faces that meet only there)");
  }

  [[noreturn]] static void throw_vertex_in_no_face(size_type v) {
    throw Invalid_connectivity("vertex " + std::to_string(v) + " is in no face");
  }

  // Throws unless every vertex has a halfedge and exactly one fan. The
  // halfedges are partitioned into fans (the orbits of h -> opposite(next(h)),
  // each ending at one vertex), so the walks from every vertex's halfedge
  // cover them all exactly when no vertex has a second fan: one budget of
  // steps for all walks replaces per-vertex counts of incoming halfedges, and
  // only a failure counts them, to name the vertex.
  void require_every_vertex_in_one_fan() const {
    const size_type nv = vertex_capacity(), nh = halfedge_capacity();
    size_type budget = nh;
    bool ok = true;
    for (size_type v = 0; v < nv && ok; ++v) {
      const size_type h0 = v_halfedge_[v];
      if (h0 == null_index) throw_vertex_in_no_face(v);
      size_type h = h0;
      do {
        if (budget == 0) { ok = false; break; }
        --budget;
        const size_type n = next_[h];
        if (n >= nh) { ok = false; break; }
        h = n ^ 1u;
      } while (h != h0);
    }
    if (ok && budget == 0) return;
    std::vector<size_type> incoming(nv, 0);
    for (size_type h = 0; h < nh; ++h) ++incoming[target_[h]];
    for (size_type v = 0; v < nv; ++v)
      if (v_halfedge_[v] == null_index) throw_vertex_in_no_face(v);
    const size_type bad = first_vertex_with_several_fans(incoming);
    if (bad == null_index)  // only if `next` breaks the preconditions of from_consistent_halfedges()
      throw Invalid_connectivity("the next halfedges do not form one fan around each vertex");
    throw Invalid_connectivity("non-manifold vertex " + std::to_string(bad) + " (several fans of faces)");
  }

  // The first live vertex whose fan, walked from its halfedge, does not meet
  // exactly its `incoming[v]` incoming halfedges (several fans, or a corrupt
  // `next`), or null_index. Each walk stops after `incoming[v]` steps, so a
  // corrupt `next` cannot make it loop forever.
  size_type first_vertex_with_several_fans(const std::vector<size_type>& incoming) const {
    const size_type nv = vertex_capacity(), nh = halfedge_capacity();
    for (size_type v = 0; v < nv; ++v) {
      const size_type h0 = v_halfedge_[v];
      if (h0 == null_index) continue;
      const size_type limit = incoming[v];
      size_type h = h0, steps = 0;
      do {
        const size_type n = next_[h];
        if (n >= nh) return v;
        h = n ^ 1u;
        ++steps;
      } while (h != h0 && steps < limit);
      if (h != h0 || steps != limit) return v;
    }
    return null_index;
  }
  std::vector<size_type> next_, target_, face_;
  std::vector<size_type> v_halfedge_, f_halfedge_;
  size_type removed_vertices_ = 0, removed_edges_ = 0, removed_faces_ = 0;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_DELTA_COMPLEX_H
