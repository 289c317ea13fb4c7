// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_COORDINATE_STATE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_COORDINATE_STATE_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/normal_coordinates.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

// What `Integer_coordinates` stores (the input and its directions, the normal
// coordinates, roundabouts and shared edges of the intrinsic triangulation, the
// vertex locations), with the small arithmetic on it that all its parts use.
// The policy derives from it; the parts in this folder take it by reference.

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class FT>
struct Integer_coordinates_state {
  using Location = Input_location<FT>;
  using Counts = Face_counts;

  // What the state keeps of the input: its connectivity and lengths, and the
  // input directions of every input vertex (its outgoing input halfedges
  // counterclockwise from the opposite of the input's halfedge(v), in `dir` from
  // `dir_offset[v]`, and the index of each input halfedge among them,
  // `dir_index`). It never changes after the build, so that copies of a
  // triangulation share it (a copy is then mostly the intrinsic arrays).
  struct Input_record {
    Delta_complex complex;
    std::vector<FT> length;
    std::vector<size_type> dir_offset;
    std::vector<Halfedge_index> dir;
    std::vector<std::int32_t> dir_index;

    void record_directions() {
      const size_type nv = complex.vertex_capacity();
      dir_offset.assign(nv + 1, 0);
      dir.clear();
      dir.reserve(complex.halfedge_capacity());
      dir_index.assign(complex.halfedge_capacity(), -1);
      for (size_type v = 0; v < nv; ++v) {
        dir_offset[v] = static_cast<size_type>(dir.size());
        if (complex.is_removed(Vertex_index(v))) continue;
        const Halfedge_index first = Delta_complex::opposite(complex.halfedge(Vertex_index(v)));
        Halfedge_index g = first;
        do {
          dir_index[g] = static_cast<std::int32_t>(dir.size() - dir_offset[v]);
          dir.push_back(g);
          if (complex.is_border(g)) break;
          g = Delta_complex::opposite(complex.prev(g));
        } while (g != first);
      }
      dir_offset[nv] = static_cast<size_type>(dir.size());
    }
  };
  const Input_record& in() const { return *input_record_; }

  // See `Integer_coordinates::shared_input_halfedge()`.
  Halfedge_index shared_input_halfedge(Halfedge_index h) const {
    const size_type g = shared_[h.idx() / 2];
    if (g == null_index) return Halfedge_index();
    return Halfedge_index((h.idx() & 1u) ? (g ^ 1u) : g);
  }
  // See `Integer_coordinates::number_of_input_directions()`.
  std::int64_t number_of_input_directions(Vertex_index v) const {
    const Location& l = loc_[v.idx()];
    if (l.is_vertex()) return std::int64_t(in().dir_offset[l.vertex.idx() + 1] - in().dir_offset[l.vertex.idx()]);
    return l.is_edge() ? 2 : 0;
  }
  // See `Integer_coordinates::input_direction()`.
  Halfedge_index input_direction(Vertex_index v, std::int64_t m) const {
    const Location& l = loc_[v.idx()];
    if (l.is_vertex()) return in().dir[in().dir_offset[l.vertex.idx()] + static_cast<size_type>(m)];
    return m == 0 ? l.halfedge : Delta_complex::opposite(l.halfedge);
  }

  std::int64_t npos(Edge_index e) const { const std::int64_t x = n_[e.idx()]; return x < 0 ? 0 : x; }
  std::int64_t nd(Vertex_index v) const { return ndir_[v.idx()]; }
  std::int64_t wrap(std::int64_t r, Vertex_index v) const {
    const std::int64_t d = nd(v);
    if (d <= 0) return 0;
    r %= d;
    return r < 0 ? r + d : r;
  }
  // r + k for a roundabout r in range and 0 <= k <= the number of directions: no division.
  std::int64_t advance(std::int64_t r, std::int64_t k, Vertex_index v) const {
    if (k == 0) return r;
    const std::int64_t d = ndir_[v.idx()];
    if (d <= 0) return 0;
    r += k;
    while (r >= d) r -= d;
    return r;
  }
  Counts counts(const Delta_complex& dc, Halfedge_index h0) const {
    const Halfedge_index h1 = dc.next(h0), h2 = dc.next(h1);
    return Counts::from(n_[h0.idx() / 2], n_[h1.idx() / 2], n_[h2.idx() / 2]);
  }
  std::int64_t shared01(Halfedge_index h) const { return n_[h.idx() / 2] < 0 ? 1 : 0; }

  void refresh_direction_counts() {
    ndir_.resize(loc_.size());
    for (std::size_t v = 0; v < loc_.size(); ++v) ndir_[v] = number_of_input_directions(Vertex_index(size_type(v)));
  }

  void grow(const Delta_complex& dc) {
    crossing_total_ = -1;
    ndir_.resize(dc.vertex_capacity(), 0);
    n_.resize(dc.edge_capacity(), 0);
    shared_.resize(dc.edge_capacity(), null_index);
    r_.resize(dc.halfedge_capacity(), 0);
    loc_.resize(dc.vertex_capacity());
  }

  std::shared_ptr<const Input_record> input_record_ = std::make_shared<const Input_record>();
  // Stored in 32 bits (values are computed in 64): half the memory traffic of
  // building and flipping; update_flip() refuses a normal coordinate beyond 2^31 - 1.
  std::vector<std::int32_t> n_;
  std::vector<std::int32_t> r_;
  std::vector<size_type> shared_;
  std::vector<Location> loc_;
  std::vector<std::int64_t> ndir_;  // number_of_input_directions per intrinsic vertex
  // Sum of the crossings (a bound on the length of an arc walk); -1 when unknown.
  // A cache: const traces fill it, so concurrent traces need external synchronization.
  mutable std::int64_t crossing_total_ = -1;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INTEGER_COORDINATES_COORDINATE_STATE_H
