// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_MAKE_COMMON_SUBDIVISION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_MAKE_COMMON_SUBDIVISION_H

/// \file Common_subdivision/make_common_subdivision.h
/// The construction of the common subdivision of the input surface and an
/// intrinsic triangulation tracked with integer coordinates, and its
/// closed-form element counts (the class is in `Common_subdivision_complex.h`).

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/common_subdivision_access.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/common_subdivision_face_arcs.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/input_edge_order.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

namespace internal {

// The crossing counts of the sides of intrinsic face f, a shared side counting 0.
template <class Tri>
std::array<std::int64_t, 3> face_crossing_counts(const Tri& tri, Face_index f) {
  const auto& corr = tri.correspondence();
  const Halfedge_index h0 = tri.halfedge(f), h1 = tri.next(h0), h2 = tri.next(h1);
  std::array<std::int64_t, 3> n{};
  int k = 0;
  for (const Halfedge_index h : {h0, h1, h2}) {
    const std::int64_t c = corr.normal_coordinate(tri.edge(h));
    n[k++] = c > 0 ? c : 0;
  }
  return n;
}

template <class FT>
std::array<FT, 3> unit_barycentric(int k) {
  std::array<FT, 3> b{FT(0), FT(0), FT(0)};
  b[k] = FT(1);
  return b;
}

// Barycentric coordinates of the point at parameter t along side k (corner k -> corner k+1).
template <class FT>
std::array<FT, 3> side_barycentric(int k, const FT& t) {
  std::array<FT, 3> b{FT(0), FT(0), FT(0)};
  b[k] = FT(1) - t;
  b[(k + 1) % 3] = t;
  return b;
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The closed-form element counts of the common subdivision of `tri`, from
/// its normal coordinates and vertex locations alone:
/// - V = (input vertices) + (inserted vertices) + (sum of the positive normal coordinates);
/// - E = (intrinsic edges) + (input edges) + (inserted vertices on input edges)
///   + 2 (sum of the positive normal coordinates) - (shared intrinsic edges):
///   every intrinsic edge is cut by its crossings, every input edge by its
///   crossings and the inserted vertices on it, and a shared piece counts once;
/// - F = sum over the intrinsic faces of (1 + arcs), where the arcs of a face
///   with normal coordinates n_i, n_j, n_k number (n_i + n_j + n_k + e) / 2,
///   e being the arcs emanating from a corner (max(0, n_i - n_j - n_k) for the
///   corner opposite side i).
/// `make_common_subdivision(tri).counts()` must equal it.
template <class Tri>
Common_subdivision_counts common_subdivision_counts(const Tri& tri) {
  using Access = internal::Correspondence_access<Tri>;
  const auto& corr = tri.correspondence();
  Common_subdivision_counts c;
  std::size_t positive = 0, shared = 0, on_edges = 0;
  for (const Edge_index e : tri.edges()) {
    const std::int64_t n = corr.normal_coordinate(e);
    if (n > 0) positive += std::size_t(n);
    if (n < 0) ++shared;
  }
  for (const Vertex_index v : tri.vertices())
    if (!tri.is_input_vertex(v) && Access::is_on_edge(corr.vertex_location(v))) ++on_edges;
  c.vertices = std::size_t(tri.number_of_vertices()) + positive;
  c.edges = std::size_t(tri.number_of_edges()) + std::size_t(Access::input(tri).number_of_edges()) + on_edges +
            2 * positive - shared;
  for (const Face_index f : tri.faces()) {
    const internal::Face_arcs arcs(internal::face_crossing_counts(tri, f));
    c.faces += 1 + std::size_t(arcs.number_of_arcs());
  }
  return c;
}

/// \ingroup PkgIntrinsicTriangulationsRef
/// What `make_common_subdivision()` tells its `progress` callback: once at
/// the start, every 256 edges traced and every 256 faces cut (edges first,
/// then faces), and once at the end, where `edges_traced == edges` and
/// `faces_done == faces`. The counts never decrease.
struct Common_subdivision_progress {
  std::size_t edges_traced = 0;  ///< intrinsic edges traced over the input so far
  std::size_t edges = 0;         ///< intrinsic edges
  std::size_t faces_done = 0;    ///< intrinsic faces cut into their subdivision faces so far
  std::size_t faces = 0;         ///< intrinsic faces
};

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// Builds the common subdivision of `tri` (see `Common_subdivision`). Linear
/// in the size of the subdivision plus the cost of tracing every intrinsic
/// edge once.
/// Named parameter: `progress`, a callback
/// `void(const Common_subdivision_progress&)` told of the edges traced and
/// the faces cut so far (default none; see `Named_parameters::progress()`).
/// With `Signposts`, the crossings come from the traces of the intrinsic
/// edges over the input (from the other end when a trace misses its target
/// or runs through an input vertex), their counts are the faces' normal
/// coordinates, and crossings a rounding out of the order of the arcs along
/// an input edge are put in that order (see `doc/signposts.md`).
/// \throws Invalid_argument if the normal coordinates of a face are not
///         consistent, or the traces of the intrinsic edges disagree with them
///         (a corrupted correspondence); with `Signposts`, also if an edge
///         cannot be traced from either end, or the traces disagree with each
///         other (counts of a face not admissible, an arc between two input
///         edges, crossings out of order along an input edge).
template <class Tri, class NamedParameters>
Common_subdivision<Tri> make_common_subdivision(const Tri& tri, const NamedParameters& np) {
  using Access = internal::Correspondence_access<Tri>;
  return internal::build_common_subdivision(tri, np, [&tri](Edge_index e) { return Access::edge_crossings(tri, e); });
}

namespace internal {

// make_common_subdivision() with the crossings of each intrinsic edge from
// `edge_crossings(e)` (an Edge_crossings<FT> along halfedge 2e): the policy's
// traces, or another geometry on the same combinatorics (the conformal
// correspondence measures its crossings in the hyperbolic metric).
template <class Tri, class NamedParameters, class EdgeCrossings>
Common_subdivision<Tri> build_common_subdivision(const Tri& tri, const NamedParameters& np,
                                                 const EdgeCrossings& edge_crossings) {
  using FT = typename Tri::FT;
  using Sub = Common_subdivision<Tri>;
  using Access = internal::Correspondence_access<Tri>;
  using Count = internal::Face_arcs::Count;
  const auto& corr = tri.correspondence();
  const auto& input = Access::input(tri);
  const auto& dc = tri.complex();
  Sub s;
  s.input_ = &input;
  auto progress = parameters::get_parameter_or(np, internal_np::progress, internal::No_progress());
  Common_subdivision_progress done;
  done.edges = std::size_t(tri.number_of_edges());
  done.faces = std::size_t(tri.number_of_faces());
  const auto report = [&](std::size_t& count) {  // every 256 elements
    if constexpr (internal::reports_progress_v<decltype(progress)>) {
      if ((++count & 255) == 0) progress(std::as_const(done));
    } else {
      (void)count;
    }
  };
  if constexpr (internal::reports_progress_v<decltype(progress)>) progress(std::as_const(done));

  // Intrinsic vertices.
  s.vertex_id_.assign(dc.vertex_capacity(), null_index);
  for (const Vertex_index v : tri.vertices()) {
    s.vertex_id_[v.idx()] = s.intrinsic_vertex_of_.size();
    s.intrinsic_vertex_of_.push_back(v);
    s.kind_.push_back(tri.is_input_vertex(v) ? Sub::Vertex_kind::input_vertex : Sub::Vertex_kind::inserted_vertex);
    s.vertex_input_location_.push_back(corr.vertex_location(v));
  }
  const std::size_t nvi = s.intrinsic_vertex_of_.size();

  // Crossings, from one trace per intrinsic edge (along halfedge 2e).
  s.crossing_offset_.assign(std::size_t(dc.edge_capacity()) + 1, 0);
  s.shared_.assign(dc.edge_capacity(), Halfedge_index());
  for (size_type ei = 0; ei < dc.edge_capacity(); ++ei) {
    s.crossing_offset_[ei + 1] = s.crossing_offset_[ei];
    const Edge_index e(ei);
    if (dc.is_removed(e)) continue;
    report(done.edges_traced);
    const auto traced = edge_crossings(e);
    s.shared_[ei] = traced.shared;
    const auto& crossings = traced.crossings;
    for (const auto& x : crossings) {
      s.crossing_edge_.push_back(e);
      s.crossing_input_.push_back(x.input_halfedge);
      s.t_input_.push_back(x.t_input);
      s.t_intrinsic_.push_back(x.t_intrinsic);
      s.kind_.push_back(Sub::Vertex_kind::crossing);
    }
    s.crossing_offset_[ei + 1] += crossings.size();
  }
  const std::size_t ncross = s.crossing_edge_.size();
  s.next_on_input_.assign(ncross, std::size_t(null_index));
  s.prev_on_input_.assign(ncross, std::size_t(null_index));

  // The j-th crossing along halfedge h, and the input halfedge crossing h from right to left.
  const auto crossing_along = [&](Halfedge_index h, Count j) -> std::size_t {
    const std::size_t e = h.idx() / 2, n = s.crossing_offset_[e + 1] - s.crossing_offset_[e];
    return s.crossing_offset_[e] + ((h.idx() & 1u) == 0 ? std::size_t(j) : n - 1 - std::size_t(j));
  };
  const auto input_across = [&](Halfedge_index h, std::size_t c) -> Halfedge_index {
    return (h.idx() & 1u) == 0 ? s.crossing_input_[c] : Delta_complex::opposite(s.crossing_input_[c]);
  };
  const auto crossings_of = [&](Halfedge_index h) -> Count {
    return Count(s.crossing_offset_[h.idx() / 2 + 1] - s.crossing_offset_[h.idx() / 2]);
  };
  const auto t_along = [&](Halfedge_index h, std::size_t c) -> FT {
    return (h.idx() & 1u) == 0 ? s.t_intrinsic_[c] : FT(1) - s.t_intrinsic_[c];
  };

  // Regions of every intrinsic face.
  std::vector<Count> region_points, region_offsets, gap_region;
  std::vector<std::size_t> point_vertex;
  std::vector<std::array<FT, 3>> point_bary;
  std::vector<Halfedge_index> point_input;  // crossings: the input halfedge entering the face there
  s.intrinsic_face_first_.assign(std::size_t(dc.face_capacity()) + 1, 0);
  {
    // Every crossing adds about one face and four corners.
    const std::size_t faces = std::size_t(tri.number_of_faces()) + ncross, corners = 3 * faces + 4 * ncross;
    s.face_intrinsic_.reserve(faces);
    s.face_input_.reserve(faces);
    s.face_offset_.reserve(faces + 1);
    s.corner_vertex_.reserve(corners);
    s.corner_intrinsic_bary_.reserve(corners);
  }
  std::size_t border_sides = 0;
  for (size_type fi = 0; fi < dc.face_capacity(); ++fi) {
    s.intrinsic_face_first_[fi] = s.face_intrinsic_.size();
    const Face_index f(fi);
    if (dc.is_removed(f)) continue;
    report(done.faces_done);
    const Halfedge_index h[3] = {tri.halfedge(f), tri.next(tri.halfedge(f)), tri.prev(tri.halfedge(f))};
    const internal::Face_arcs arcs(std::array<Count, 3>{crossings_of(h[0]), crossings_of(h[1]), crossings_of(h[2])});
    const Count N = arcs.boundary_size();
    point_vertex.assign(std::size_t(N), 0);
    point_bary.assign(std::size_t(N), {});
    point_input.assign(std::size_t(N), Halfedge_index());
    for (int k = 0; k < 3; ++k) {
      const Count p = arcs.corner_point(k);
      point_vertex[p] = s.vertex_id_[tri.source(h[k]).idx()];
      point_bary[p] = internal::unit_barycentric<FT>(k);
      for (Count j = 0; j < arcs.crossings(k); ++j) {
        const std::size_t c = crossing_along(h[k], j);
        const Count q = arcs.crossing_point(k, j);
        point_vertex[q] = nvi + c;
        point_bary[q] = internal::side_barycentric<FT>(k, t_along(h[k], c));
        point_input[q] = input_across(h[k], c);
      }
    }
    // Input edges through the arcs: both ends of an arc must name one input edge; the arc runs along
    // the input halfedge entering the face at its crossing end, which gives the order along it.
    for (int k = 0; k < 3; ++k) {
      for (Count j = 0; j < arcs.crossings(k); ++j) {
        const Count q = arcs.crossing_point(k, j), p = arcs.partner(q);
        const std::size_t c = point_vertex[q] - nvi;
        if ((h[k].idx() & 1u) == 0) s.next_on_input_[c] = point_vertex[p];
        else s.prev_on_input_[c] = point_vertex[p];
        if (!arcs.is_corner(p) && point_input[p] != Delta_complex::opposite(point_input[q]))
          throw Invalid_argument("make_common_subdivision: in intrinsic face " + std::to_string(fi) +
                                 ", an arc joins crossings of different input edges (the traces disagree with "
                                 "the normal coordinates)");
      }
    }
    arcs.regions(region_points, region_offsets, gap_region);
    for (std::size_t ri = 0; ri + 1 < region_offsets.size(); ++ri) {
      const std::span<const Count> region(region_points.data() + region_offsets[ri],
                                          std::size_t(region_offsets[ri + 1] - region_offsets[ri]));
      Face_index input_face;
      bool known = false;
      const auto propose = [&](Face_index F) {
        if (!known) {
          input_face = F;
          known = true;
        } else if (F != input_face) {
          throw Invalid_argument("make_common_subdivision: a region of intrinsic face " + std::to_string(fi) +
                                 " would lie in two input faces");
        }
      };
      const std::size_t m = region.size();
      for (std::size_t i = 0; i < m; ++i) {
        const Count x = region[i], y = region[(i + 1) % m];
        // Arcs never join neighbouring boundary points, so a step to the next point is a side piece.
        if (y == (x + 1) % N) {
          const int k = arcs.is_corner(x) ? arcs.corner_of(x) : arcs.side_of(x);
          const Edge_index e = tri.edge(h[k]);
          if (dc.is_border(Delta_complex::opposite(h[k]))) ++border_sides;
          if (s.shared_[e.idx()].is_valid()) {
            const Halfedge_index a = (h[k].idx() & 1u) == 0 ? s.shared_[e.idx()]
                                                            : Delta_complex::opposite(s.shared_[e.idx()]);
            propose(input.face(a));
          } else if (!arcs.is_corner(x)) {
            // After the crossing at x the side lies right of its input halfedge.
            propose(input.face(Delta_complex::opposite(point_input[x])));
          } else if (!arcs.is_corner(y)) {
            propose(input.face(point_input[y]));
          }
        } else {
          // An arc, a piece of an input edge: the region is on its left.
          if (!arcs.is_corner(x)) propose(input.face(point_input[x]));
          else propose(input.face(Delta_complex::opposite(point_input[y])));
        }
      }
      if (!known) input_face = Access::face_of_face_without_arcs(tri, f);
      if (!input_face.is_valid())
        throw Invalid_argument("make_common_subdivision: no input face found for a region of intrinsic face " +
                               std::to_string(fi));
      for (const Count p : region) {
        s.corner_vertex_.push_back(point_vertex[p]);
        s.corner_intrinsic_bary_.push_back(point_bary[p]);
      }
      s.face_offset_.push_back(s.corner_vertex_.size());
      s.face_intrinsic_.push_back(f);
      s.face_input_.push_back(input_face);
    }
  }
  s.intrinsic_face_first_[dc.face_capacity()] = s.face_intrinsic_.size();

  for (std::size_t c = 0; c < ncross; ++c)
    if (s.next_on_input_[c] == std::size_t(null_index) || s.prev_on_input_[c] == std::size_t(null_index))
      throw Invalid_argument("make_common_subdivision: a crossing is not on two arcs");
  if constexpr (Access::has_signposts) {
    const auto param = [&](std::size_t w, Halfedge_index a, bool at_end) -> std::optional<FT> {
      const typename Sub::Input_location& l = s.vertex_input_location_[w];
      if (l.is_vertex() && input.source(a) == l.vertex && input.target(a) == l.vertex) return FT(at_end ? 1 : 0);
      return Access::parameter_on(input, a, l);
    };
    internal::order_crossings_along_input_edges(nvi, s.crossing_input_, s.t_input_, s.next_on_input_,
                                                s.prev_on_input_, param,
                                                [](const FT& x) { return Tri::Traits_type::to_double(x); },
                                                internal::crossing_order_tolerance);
  }

  // Input barycentric coordinates of every corner.
  s.corner_input_bary_.resize(s.corner_vertex_.size());
  for (std::size_t f = 0; f < s.face_intrinsic_.size(); ++f) {
    for (std::size_t k = s.face_offset_[f]; k < s.face_offset_[f + 1]; ++k) {
      const auto b = Access::barycentric_in_face(input, s.face_input_[f], s.input_location(s.corner_vertex_[k]));
      if (!b) throw Invalid_argument("make_common_subdivision: a corner of subdivision face " + std::to_string(f) +
                                     " is not on its input face " + std::to_string(s.face_input_[f].idx()));
      s.corner_input_bary_[k] = *b;
    }
  }

  // Faces by input face.
  s.input_face_offset_.assign(std::size_t(input.face_capacity()) + 1, 0);
  for (const Face_index F : s.face_input_) ++s.input_face_offset_[F.idx() + 1];
  for (std::size_t i = 0; i + 1 < s.input_face_offset_.size(); ++i) s.input_face_offset_[i + 1] += s.input_face_offset_[i];
  s.faces_by_input_.resize(s.face_input_.size());
  {
    std::vector<std::size_t> fill(s.input_face_offset_.begin(), s.input_face_offset_.end() - 1);
    for (std::size_t f = 0; f < s.face_input_.size(); ++f) s.faces_by_input_[fill[s.face_input_[f].idx()]++] = f;
  }

  // Edges: interior sides are shared by two faces, border sides belong to one.
  const std::size_t total_sides = s.corner_vertex_.size();
  s.edges_ = (total_sides + border_sides) / 2;
  if constexpr (internal::reports_progress_v<decltype(progress)>) progress(std::as_const(done));
  return s;
}

} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsRef
/// Builds the common subdivision of `tri` with every default (no progress).
template <class Tri>
Common_subdivision<Tri> make_common_subdivision(const Tri& tri) {
  return make_common_subdivision(tri, parameters::default_values());
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_MAKE_COMMON_SUBDIVISION_H
