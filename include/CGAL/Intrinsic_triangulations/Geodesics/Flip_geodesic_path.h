// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_FLIP_GEODESIC_PATH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_FLIP_GEODESIC_PATH_H

/// \file Geodesics/Flip_geodesic_path.h
/// Geodesic paths and loops by edge flips (FlipOut, Sharp & Crane 2020) on an
/// intrinsic triangulation, and their trace on the input surface.

#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Named_parameters.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/flipout_shortening.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/shortest_edge_path.h>
#include <CGAL/Intrinsic_triangulations/internal/Geodesics/steiner_start_path.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel/global_functions.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsGeodesics
/// A geodesic path (or loop) made by `flip_geodesic_path()` or
/// `flip_geodesic_loop()`: intrinsic halfedges of the triangulation, which the
/// flips have changed so that the path runs along its edges.
template <class FT>
struct Geodesic_path {
  /// The path's halfedges, each starting where the previous one ends (for a
  /// loop the last ends where the first starts).
  std::vector<Halfedge_index> halfedges;
  /// Its length: the sum of its edges' lengths.
  FT length = FT(0);
  /// The length of the edge path it started from.
  FT initial_length = FT(0);
  /// The number of halfedges of that edge path.
  std::size_t initial_segments = 0;
  /// The edge flips made.
  std::size_t flips = 0;
  /// The wedges replaced by their outer side (each shortens the path).
  std::size_t shortenings = 0;
  /// Whether every wedge at a path vertex is at least pi on both sides (wedges
  /// holding the border excepted), decided by the traits' predicates: the
  /// path is then a geodesic (locally shortest).
  bool converged = false;
  /// Whether the flip budget (`max_flips`) stopped the shortening.
  bool limit_reached = false;
  /// The smallest wedge angle at a path vertex at the end, in radians (in
  /// double; pi when the path has no inner vertex).
  double smallest_wedge_angle = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Tri>
void require_live_vertex(const Tri& t, Vertex_index v, const char* what) {
  if (!v.is_valid() || v.idx() >= t.complex().vertex_capacity() || t.complex().is_removed(v))
    throw Invalid_argument(std::string("flip_geodesic_path: the ") + what + " vertex is not a vertex of the triangulation");
}

// The options of one shortening, read from the named parameters.
struct Flipout_settings {
  std::size_t max_flips = 0;
  bool keep_constrained = true;
  unsigned steiner_points = 2, start_paths = 3;

  template <class Tri, class NamedParameters>
  Flipout_settings(const Tri& t, const NamedParameters& np) {
    using parameters::get_parameter_or;
    max_flips = get_parameter_or(np, internal_np::max_flips, 100 * std::size_t(t.number_of_edges()) + 1000);
    keep_constrained = get_parameter_or(np, internal_np::constrain_path, true);
    steiner_points = unsigned(get_parameter_or(np, internal_np::steiner_points_per_edge, 2));
    start_paths = std::max(1u, unsigned(get_parameter_or(np, internal_np::start_paths, 3)));
  }
};

// Shortens the paths together (a network); one result per path, in order.
template <class Tri>
std::vector<Geodesic_path<typename Tri::FT>> shorten_edge_paths(Tri& t, std::vector<Flipout_path> paths,
                                                                const Flipout_settings& settings,
                                                                Flipout_outcome& o) {
  using FT = typename Tri::FT;
  std::vector<Geodesic_path<FT>> r(paths.size());
  for (std::size_t p = 0; p < paths.size(); ++p) {
    for (const Halfedge_index h : paths[p].halfedges) r[p].initial_length = r[p].initial_length + t.length(h);
    r[p].initial_segments = paths[p].halfedges.size();
  }
  Flipout_shortening<Tri> shortening(t, paths, settings.max_flips);
  o = shortening.run();
  for (std::size_t p = 0; p < paths.size(); ++p) {
    r[p].flips = shortening.flips_of(p);
    r[p].shortenings = shortening.shortenings_of(p);
    r[p].limit_reached = o.limit_reached;
    r[p].converged = !o.limit_reached && shortening.is_straight(p);
    r[p].smallest_wedge_angle = shortening.smallest_wedge_angle(p);
  }
  if (!settings.keep_constrained) shortening.release();
  for (std::size_t p = 0; p < paths.size(); ++p) {
    for (const Halfedge_index h : paths[p].halfedges) r[p].length = r[p].length + t.length(h);
    r[p].halfedges = std::move(paths[p].halfedges);
  }
  return r;
}

template <class Tri>
Geodesic_path<typename Tri::FT> shorten_edge_path(Tri& t, std::vector<Halfedge_index> path, bool closed,
                                                  const Flipout_settings& settings) {
  Flipout_outcome o;
  std::vector<Flipout_path> one(1);
  one[0].halfedges = std::move(path);
  one[0].closed = closed;
  return std::move(shorten_edge_paths(t, std::move(one), settings, o).front());
}

// FlipOut from the Steiner starts between two live vertices (see
// flip_geodesic_path()); the starts avoid the flagged vertices of `avoid`
// where they can (see steiner_start_path()).
template <class Tri>
Geodesic_path<typename Tri::FT> geodesic_between(Tri& t, Vertex_index from, Vertex_index to,
                                                 const Flipout_settings& settings,
                                                 const std::vector<char>* avoid = nullptr) {
  const unsigned k = settings.steiner_points, starts = settings.start_paths;
  std::vector<Halfedge_index> path = steiner_start_path(t, from, to, k, avoid);
  if (path.empty())
    throw Invalid_argument("flip_geodesic_path: vertex " + std::to_string(to.idx()) +
                           " cannot be reached from vertex " + std::to_string(from.idx()));
  if (starts == 1 || k == 0) return shorten_edge_path(t, std::move(path), false, settings);
  // Each start is shortened on a copy; the shortest geodesic's copy becomes t.
  // The later starts reuse one scratch copy by assignment, which keeps its
  // arrays (a fresh copy's first writes fault in new pages: most of its cost).
  Tri best_t = t;
  auto best = shorten_edge_path(best_t, std::move(path), false, settings);
  std::optional<Tri> scratch;
  for (unsigned i = 1; i < starts && i <= k; ++i) {
    if (scratch) *scratch = t;
    else scratch.emplace(t);
    auto r = shorten_edge_path(*scratch, steiner_start_path(t, from, to, k - i, avoid), false, settings);
    if (Tri::Traits_type::to_double(r.length) < Tri::Traits_type::to_double(best.length)) {
      best = std::move(r);
      std::swap(best_t, *scratch);
    }
  }
  t = std::move(best_t);
  return best;
}

template <class Tri>
void require_live_halfedge(const Tri& t, Halfedge_index h, const char* what) {
  if (!h.is_valid() || h.idx() >= 2 * std::size_t(t.complex().edge_capacity()) ||
      t.complex().is_removed(Tri::edge(h)))
    throw Invalid_argument(std::string(what) + ": a halfedge is not a halfedge of the triangulation");
}

// Throws unless each halfedge of `path` starts where the previous one ends (and
// for a closed path the first where the last ends); `of` names the path.
template <class Tri>
void require_connected_path(const Tri& t, const std::vector<Halfedge_index>& path, bool closed, const char* function,
                            const std::string& of) {
  for (std::size_t i = 0; i + (closed ? 0 : 1) < path.size(); ++i)
    if (t.target(path[i]) != t.source(path[(i + 1) % path.size()]))
      throw Invalid_argument(std::string(function) + ": halfedge " + std::to_string((i + 1) % path.size()) + " of " +
                             of + " does not start where the previous one ends");
}

} // namespace internal
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The halfedges of a shortest path along the edges of `t` from `from` to
/// `to` (Dijkstra over the edge lengths, in double), empty when `to` cannot
/// be reached. \throws Invalid_argument if a vertex is not a live vertex of `t`.
template <class Traits, class Correspondence>
std::vector<Halfedge_index> shortest_edge_path(const Intrinsic_triangulation<Traits, Correspondence>& t,
                                               Vertex_index from, Vertex_index to) {
  internal::require_live_vertex(t, from, "source");
  internal::require_live_vertex(t, to, "target");
  if (from == to) return {};
  return internal::shortest_edge_path(t, from, to);
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// A geodesic path from vertex `from` to vertex `to` of `t` by FlipOut (Sharp
/// & Crane, "You Can Find Geodesic Paths in Triangle Meshes by Just Flipping
/// Edges", 2020). FlipOut keeps its start path's side of every saddle vertex,
/// so the start decides which geodesic it finds. A start is the shortest
/// edge path inside the corridor of faces crossed by Dijkstra's shortest
/// path over Steiner points on the edges (`k = steiner_points_per_edge` on an
/// edge of the mean length, in proportion on the others, at least one;
/// straight segments inside faces), which is far closer to the geodesic
/// distance than the edge graph; with `k = 0` it is
/// `shortest_edge_path(t, from, to)`, as in the paper, and the fastest. The
/// graphs with `k, k-1, ..., k-m+1` points (`m = start_paths`) give `m`
/// starts, each shortened on a copy of `t`; the shortest geodesic is kept and
/// its copy becomes `t`. From a start, at each
/// inner path vertex whose wedge on one side is below pi, the edges inside
/// the wedge are flipped while one can be (its outer angle below pi) and the
/// path is replaced there by the wedge's outer side, which is shorter; until
/// every wedge is at least pi on both sides (a geodesic: straight through
/// every vertex it meets) or `max_flips` flips are spent. The flips change
/// `t` (its surface stays the same), so that the path runs along its edges.
/// The wedge-angle tests are exact on the stored lengths with exact-predicate
/// traits; they and the flips go through the traits only.
///
/// The path's edges are constrained while it is shortened (flips inside a
/// wedge never cross the path elsewhere; a wedge holding a constrained edge
/// is left as it is, and the result is then not `converged`) and, unless
/// `constrain_path(false)`, afterwards, so that later `flip_to_Delaunay()`
/// calls keep the path. Edges the caller constrained stay constrained.
///
/// \param t the triangulation, flipped by the call.
/// \param from the first vertex of the path.
/// \param to its last vertex.
/// \param np named parameters: `max_flips` (default `100 E + 1000`, `E` the
///        number of edges), `constrain_path` (default `true`),
///        `steiner_points_per_edge` (default 2), `start_paths` (default 3).
/// \throws Invalid_argument if a vertex is not a live vertex of `t`, if
///         `from == to`, or if `to` cannot be reached from `from`.
template <class Traits, class Correspondence, class NamedParameters = parameters::Default_named_parameters>
Geodesic_path<typename Traits::FT> flip_geodesic_path(Intrinsic_triangulation<Traits, Correspondence>& t,
                                                      Vertex_index from, Vertex_index to,
                                                      const NamedParameters& np = parameters::default_values()) {
  internal::require_live_vertex(t, from, "source");
  internal::require_live_vertex(t, to, "target");
  if (from == to) throw Invalid_argument("flip_geodesic_path: the source and the target are the same vertex");
  return internal::geodesic_between(t, from, to, internal::Flipout_settings(t, np));
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// Shortens the given edge path of `t` (halfedges, each starting where the
/// previous one ends) into a geodesic path with the same ends, as
/// `flip_geodesic_path()` does from its shortest edge path.
/// \throws Invalid_argument if `path` is empty or not connected.
template <class Traits, class Correspondence, class NamedParameters = parameters::Default_named_parameters>
Geodesic_path<typename Traits::FT> flip_geodesic_path(Intrinsic_triangulation<Traits, Correspondence>& t,
                                                      std::vector<Halfedge_index> path,
                                                      const NamedParameters& np = parameters::default_values()) {
  if (path.empty()) throw Invalid_argument("flip_geodesic_path: the edge path is empty");
  internal::require_connected_path(t, path, false, "flip_geodesic_path", "the edge path");
  return internal::shorten_edge_path(t, std::move(path), false, internal::Flipout_settings(t, np));
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// A geodesic loop from the closed edge path `loop` of `t` (halfedges, each
/// starting where the previous one ends, the last ending where the first
/// starts): FlipOut as in `flip_geodesic_path()`, every vertex of the loop a
/// path vertex, so the loop straightens through all of them. A loop that
/// bounds a disk may shrink away: the result then has no halfedge.
/// \throws Invalid_argument if `loop` is empty or not closed and connected.
template <class Traits, class Correspondence, class NamedParameters = parameters::Default_named_parameters>
Geodesic_path<typename Traits::FT> flip_geodesic_loop(Intrinsic_triangulation<Traits, Correspondence>& t,
                                                      std::vector<Halfedge_index> loop,
                                                      const NamedParameters& np = parameters::default_values()) {
  if (loop.empty()) throw Invalid_argument("flip_geodesic_loop: the loop is empty");
  internal::require_connected_path(t, loop, true, "flip_geodesic_loop", "the loop");
  return internal::shorten_edge_path(t, std::move(loop), true, internal::Flipout_settings(t, np));
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
/// A network of geodesic paths made by `flip_geodesic_network()`.
template <class FT>
struct Geodesic_network {
  /// One geodesic per given path, in their order; the `flips` and
  /// `shortenings` of each are those made at its own wedges.
  std::vector<Geodesic_path<FT>> paths;
  /// The flips made in all.
  std::size_t flips = 0;
  /// Whether every path converged (see `Geodesic_path::converged`).
  bool converged = false;
  /// Whether the flip budget (`max_flips`, for the whole network) stopped the shortening.
  bool limit_reached = false;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
template <class Tri>
Geodesic_network<typename Tri::FT> shorten_network(Tri& t, std::vector<Flipout_path> paths,
                                                   const Flipout_settings& settings) {
  Geodesic_network<typename Tri::FT> n;
  Flipout_outcome o;
  n.paths = shorten_edge_paths(t, std::move(paths), settings, o);
  n.flips = o.flips;
  n.limit_reached = o.limit_reached;
  n.converged = std::all_of(n.paths.begin(), n.paths.end(), [](const auto& p) { return p.converged; });
  return n;
}
} // namespace internal
/// \endcond

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// Shortens the edge paths `paths` of `t` (each a sequence of halfedges,
/// each starting where the previous one ends) together into a network of
/// geodesics: FlipOut as in `flip_geodesic_path()`, the smallest wedge below
/// pi of any path first, until no path has one. Each path keeps its two ends
/// (a path from a vertex back to itself keeps it as a corner; for a closed
/// geodesic see `flip_geodesic_loop()`). No flip crosses a path: every path's
/// edges are constrained while the network is shortened (and afterwards, as
/// with `constrain_path`), so where paths meet or cross at a vertex, a wedge
/// holding another path's edge is not opened, and a path is straight there
/// only if the others leave it room; its `converged` says whether it is.
///
/// \param t the triangulation, flipped by the call.
/// \param paths the edge paths, none empty.
/// \param np named parameters: `max_flips` (for the whole network, default
///        `100 E + 1000`), `constrain_path` (default `true`).
/// \throws Invalid_argument if a path is empty, is not connected or has a
///         halfedge that is not one of `t`.
template <class Traits, class Correspondence, class NamedParameters = parameters::Default_named_parameters>
Geodesic_network<typename Traits::FT> flip_geodesic_network(Intrinsic_triangulation<Traits, Correspondence>& t,
                                                            std::vector<std::vector<Halfedge_index>> paths,
                                                            const NamedParameters& np = parameters::default_values()) {
  std::vector<internal::Flipout_path> network(paths.size());
  for (std::size_t p = 0; p < paths.size(); ++p) {
    const std::string what = "flip_geodesic_network: path " + std::to_string(p);
    if (paths[p].empty()) throw Invalid_argument(what + " is empty");
    for (const Halfedge_index h : paths[p]) internal::require_live_halfedge(t, h, what.c_str());
    internal::require_connected_path(t, paths[p], false, "flip_geodesic_network", "path " + std::to_string(p));
    network[p].halfedges = std::move(paths[p]);
  }
  return internal::shorten_network(t, std::move(network), internal::Flipout_settings(t, np));
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The network of geodesics between the given pairs of vertices of `t`: each
/// pair's start is the edge path of `flip_geodesic_path()`'s first start
/// (`steiner_points_per_edge`; one start per pair, all made before any flip),
/// then the starts are shortened together as by the other overload.
/// \throws Invalid_argument if a vertex is not a live vertex of `t`, if the
///         two vertices of a pair are the same, or if one cannot be reached
///         from the other.
template <class Traits, class Correspondence, class NamedParameters = parameters::Default_named_parameters>
Geodesic_network<typename Traits::FT>
flip_geodesic_network(Intrinsic_triangulation<Traits, Correspondence>& t,
                      const std::vector<std::pair<Vertex_index, Vertex_index>>& ends,
                      const NamedParameters& np = parameters::default_values()) {
  const internal::Flipout_settings settings(t, np);
  std::vector<internal::Flipout_path> network(ends.size());
  for (std::size_t p = 0; p < ends.size(); ++p) {
    const auto [from, to] = ends[p];
    internal::require_live_vertex(t, from, "source");
    internal::require_live_vertex(t, to, "target");
    if (from == to)
      throw Invalid_argument("flip_geodesic_network: pair " + std::to_string(p) + " has the same vertex twice");
    network[p].halfedges = internal::steiner_start_path(t, from, to, settings.steiner_points);
    if (network[p].halfedges.empty())
      throw Invalid_argument("flip_geodesic_network: vertex " + std::to_string(to.idx()) +
                             " cannot be reached from vertex " + std::to_string(from.idx()));
  }
  return internal::shorten_network(t, std::move(network), settings);
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The path of intrinsic halfedges `path` of `t` on its input surface, as a
/// polyline of input locations: the source of the first halfedge, every
/// crossing of an input edge (`Kind::edge`), each vertex of the path, and the
/// end. Consecutive points lie in one input face (or on one input edge), so
/// the polyline's segments are straight on the input. From
/// `Integer_coordinates::trace()`.
template <class Traits>
std::vector<Input_location<typename Traits::FT>>
trace_path_on_input(const Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>& t,
                    const std::vector<Halfedge_index>& path) {
  std::vector<Input_location<typename Traits::FT>> points;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto tr = t.correspondence().trace(t, path[i]);
    if (i == 0) points.push_back(tr.source);
    for (const auto& c : tr.crossings)
      points.push_back(Input_location<typename Traits::FT>::on_edge(c.input_halfedge, c.t_input));
    points.push_back(tr.target);
  }
  return points;
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The point of the input at location `p`, whose connectivity is `input` (the
/// integer coordinates' `input()`), from the points of its vertices:
/// `point_of(i)` is the point of input vertex `i` (any CGAL point type).
template <class FT, class PointOfVertex>
auto point_on_input(const Delta_complex& input, const Input_location<FT>& p, const PointOfVertex& point_of) {
  using Point = std::decay_t<decltype(point_of(std::size_t(0)))>;
  if (p.is_vertex()) return Point(point_of(std::size_t(p.vertex.idx())));
  if (p.is_edge()) {
    const double s = CGAL::to_double(p.t);
    return Point(CGAL::barycenter(point_of(std::size_t(input.source(p.halfedge).idx())), 1 - s,
                                  point_of(std::size_t(input.target(p.halfedge).idx())), s));
  }
  const Halfedge_index h = input.halfedge(p.face);
  return Point(CGAL::barycenter(point_of(std::size_t(input.source(h).idx())), CGAL::to_double(p.barycentric[0]),
                                point_of(std::size_t(input.target(h).idx())), CGAL::to_double(p.barycentric[1]),
                                point_of(std::size_t(input.target(input.next(h)).idx())),
                                CGAL::to_double(p.barycentric[2])));
}

/// \ingroup PkgIntrinsicTriangulationsGeodesics
///
/// The geodesic path on the triangle mesh `tm` from vertex `source` to vertex
/// `target`, written as a polyline of points of the surface into `points`
/// (the vertex point map's point type, from `source` to `target`): builds the
/// intrinsic triangulation of `tm` with integer coordinates and runs
/// `flip_geodesic_path()` on it. Returns its result (the halfedges are those
/// of that triangulation, which is gone).
///
/// \param tm the input mesh (triangles, a valid halfedge graph).
/// \param source the first vertex of the path.
/// \param target its last vertex.
/// \param points an output iterator of the vertex point map's point type.
/// \param np named parameters: `vertex_point_map`, `vertex_index_map`,
///        `face_index_map`, `halfedge_index_map` (as for the constructor of
///        `Intrinsic_triangulation`), `max_flips`.
/// \throws as `flip_geodesic_path()` and the construction of the triangulation.
template <class TriangleMesh, class OutputIterator, class NamedParameters = parameters::Default_named_parameters>
Geodesic_path<double> geodesic_path(const TriangleMesh& tm,
                                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor source,
                                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor target,
                                    OutputIterator points, const NamedParameters& np = parameters::default_values()) {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Tri = Intrinsic_triangulation<Filtered_intrinsic_traits, Integer_coordinates<Filtered_intrinsic_traits>>;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  std::vector<vertex_descriptor> by_number(std::size_t(num_vertices(tm)));
  for (const vertex_descriptor v : vertices(tm)) {
    const std::size_t i = std::size_t(get(vim, v));
    if (i >= by_number.size()) throw Invalid_argument("geodesic_path: the vertex index map is not 0 .. n-1");
    by_number[i] = v;
  }
  Tri t(tm, np);
  auto r = flip_geodesic_path(t, Vertex_index(size_type(get(vim, source))), Vertex_index(size_type(get(vim, target))),
                              np);
  for (const auto& p : trace_path_on_input(t, r.halfedges))
    *points++ = point_on_input(t.correspondence().input(), p, [&](std::size_t i) { return get(vpm, by_number[i]); });
  return r;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_GEODESICS_FLIP_GEODESIC_PATH_H
