// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTEGER_COORDINATES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTEGER_COORDINATES_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/normal_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/normal_coordinates_geometry.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

/// \file Integer_coordinates.h
/// The integer-coordinate correspondence policy (Gillespie, Sharp and Crane,
/// "Integer Coordinates for Intrinsic Geometry Processing", 2021): normal
/// coordinates and roundabouts, updated in closed form by every local operation.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The correspondence policy that keeps integer coordinates: it relates the
/// intrinsic triangulation to its input, the triangulation as it was when
/// built (`on_build`), by integers updated in closed form by every flip,
/// insertion, split and removal.
///
/// **Definitions.**
/// - *Input directions at a vertex.* At an input vertex `v`, its outgoing
///   input halfedges in counterclockwise order, starting (index 0) with the
///   opposite of the input's `halfedge(v)` (for a boundary vertex the
///   interior-side halfedge along the boundary, so that the order runs through
///   the interior and ends at the outgoing border halfedge). At an inserted
///   vertex on an input edge (location `Kind::edge` with input halfedge `g`):
///   two directions, 0 along `g` (towards `target(g)`) and 1 along
///   `opposite(g)`; `g` is the interior halfedge of a boundary input edge.
///   An inserted vertex inside an input face has none.
/// - *Normal coordinate* `normal_coordinate(e)`: the number of points where
///   input edges cross intrinsic edge `e` transversally (ends excluded), or
///   **`-1` when `e` runs along an input edge** (then `shared_input_edge(e)`
///   is that edge and `e` crosses nothing). Boundary edges are always `-1`.
/// - *Roundabout* `roundabout(h)` of an intrinsic halfedge `h` from vertex `v`:
///   the index of the first input direction at `v` met when turning
///   counterclockwise from `h`, `h` included (so the index of the input
///   direction `h` runs along when `h` is shared); 0 when `v` has no input
///   direction. Between `h` and the next outgoing intrinsic halfedge, the
///   input directions leaving `v` into the face of `h` have indices
///   `roundabout(h) + [h shared] + q`, `q = 0, 1, ...` (mod the number of directions).
/// - In an intrinsic triangle with side coordinates `n0, n1, n2` (positive
///   parts), the arcs of input edges are corner arcs around each corner
///   (`c_k = (n_k + n_{k+2} - n_{k+1}) / 2`) unless one side exceeds the sum of
///   the two others, `e = n_{k+1} - n_k - n_{k+2} > 0`, in which case `e` arcs
///   run from corner `k` to side `k+1` (`internal/normal_coordinates.h`).
///
/// Flips update the coordinates of the new diagonal by counting, in the
/// diamond, the arcs whose ends are separated by it (the corner-coordinate
/// formula with positive parts); this holds for Delta-complex diamonds
/// (repeated vertices, loops, self-glued sides) as it only uses the four sides.
/// Insertions compute the region of the triangle's arc arrangement containing
/// the new vertex, from the crossing points of the traced sides.
///
/// **Inserted vertices** record their input location (`vertex_location()`):
/// a face point (barycentric coordinates in the input face, clamped to be
/// non-negative), or, for a split of an edge running along an input edge, a
/// point of that input edge (`Kind::edge`, `t` from the source of the recorded
/// input halfedge). Input vertices cannot be removed (`Invalid_argument`).
///
/// **Notes.** `mollify()` right after construction makes the mollified lengths
/// the input's. Traces fill a cache (a bound on arc walks): concurrent const
/// calls after a modification need external synchronization.
///
/// \tparam Traits the traits of the triangulation.
/// \cgalModels `CorrespondencePolicy`
template <class Traits>
class Integer_coordinates {
public:
  /// The length type.
  using FT = typename Traits::FT;
  /// A point of the input.
  using Location = Input_location<FT>;
  /// A crossing in a trace.
  using Crossing = Input_edge_crossing<FT>;

  /// The trace of an intrinsic halfedge over the input.
  struct Intrinsic_edge_trace {
    /// The intrinsic halfedge traced.
    Halfedge_index halfedge{};
    /// Where it starts: `vertex_location(source(halfedge))`.
    Location source;
    /// Where it ends: `vertex_location(target(halfedge))`.
    Location target;
    /// The input edges crossed, in order from the source (empty for a shared edge).
    std::vector<Crossing> crossings;
    /// For an intrinsic edge running along an input edge: that input halfedge,
    /// oriented like `halfedge`; else null.
    Halfedge_index shared_input_halfedge{};
  };

  /// \name Hooks (see `CorrespondencePolicy`)
  /// @{

  /// Records the input: a copy of the connectivity and lengths of `t`, every
  /// edge shared with itself, every vertex at its input vertex.
  template <class Tri> void on_build(const Tri& t) {
    input_ = t.complex();
    input_length_.assign(t.lengths().begin(), t.lengths().end());
    const size_type nv = input_.vertex_capacity();
    dir_offset_.assign(nv + 1, 0);
    dir_.clear();
    dir_.reserve(input_.halfedge_capacity());
    dir_index_.assign(input_.halfedge_capacity(), -1);
    for (size_type v = 0; v < nv; ++v) {
      dir_offset_[v] = static_cast<size_type>(dir_.size());
      if (input_.is_removed(Vertex_index(v))) continue;
      const Halfedge_index first = Delta_complex::opposite(input_.halfedge(Vertex_index(v)));
      Halfedge_index g = first;
      do {
        dir_index_[g] = static_cast<std::int32_t>(dir_.size() - dir_offset_[v]);
        dir_.push_back(g);
        if (input_.is_border(g)) break;
        g = Delta_complex::opposite(input_.prev(g));
      } while (g != first);
    }
    dir_offset_[nv] = static_cast<size_type>(dir_.size());
    const size_type ne = input_.edge_capacity();
    n_.assign(ne, -1);
    shared_.assign(ne, null_index);
    for (size_type e = 0; e < ne; ++e) shared_[e] = 2 * e;
    r_.assign(2 * std::size_t(ne), 0);
    for (size_type h = 0; h < 2 * ne; ++h) r_[h] = dir_index_[h] < 0 ? 0 : dir_index_[h];
    loc_.resize(nv);
    for (size_type v = 0; v < nv; ++v) loc_[v] = Location::at_vertex(Vertex_index(v));
    refresh_direction_counts();
    crossing_total_ = -1;
  }

  /// Computes the coordinates of the flipped diagonal (from the old diamond).
  template <class Tri, class E> void before_flip(const Tri& t, E e) { update_flip(t.complex(), Edge_index(e)); }
  /// Nothing: `before_flip` did the work.
  template <class Tri, class E> void after_flip(const Tri&, E) {}

  /// After `mollify()`: if the triangulation is still its input (no operation
  /// since `on_build`), the mollified lengths become the input's lengths, so that
  /// the input is the mollified surface; otherwise nothing changes (the input
  /// keeps its lengths).
  template <class Tri> void after_mollify(const Tri& t) {
    if (t.complex().edge_capacity() != input_.edge_capacity()) return;
    for (const std::int64_t x : n_)
      if (x != -1) return;
    for (size_type e = 0; e < input_.edge_capacity(); ++e)
      if (shared_[e] != 2 * e) return;
    input_length_.assign(t.lengths().begin(), t.lengths().end());
  }

  /// Locates the point to insert and computes the coordinates of the new edges.
  /// \throws Invalid_argument if `f` is not a live face.
  template <class Tri> void before_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b) {
    if (f.idx() >= t.complex().face_capacity() || t.complex().is_removed(f))
      throw Invalid_argument("insert_in_face: face " + std::to_string(f.idx()) + " does not exist");
    prepare_insert_in_face(t, f, b);
  }
  /// Installs the coordinates computed by `before_insert_in_face`.
  template <class Tri, class V, class F> void after_insert_in_face(const Tri& t, V v, F f) {
    finish_insert_in_face(t, Vertex_index(v), Face_index(f));
  }
  /// Locates the split point and computes the coordinates of the new edges.
  /// \throws Invalid_argument if `h` is not a live halfedge.
  template <class Tri> void before_split_edge(const Tri& t, Halfedge_index h, const FT& param) {
    if (h.idx() >= t.complex().halfedge_capacity() || t.complex().is_removed(h))
      throw Invalid_argument("split_edge: halfedge " + std::to_string(h.idx()) + " does not exist");
    prepare_split(t, h, param);
  }
  /// Installs the coordinates computed by `before_split_edge`.
  template <class Tri, class V, class E> void after_split_edge(const Tri& t, V v, E e) {
    finish_split(t, Vertex_index(v), Edge_index(e));
  }
  /// Refuses the removal of an input vertex.
  /// \throws Invalid_argument if `v` is an input vertex.
  template <class Tri, class V> void before_remove_vertex_flips(const Tri&, V v) {
    if (Vertex_index(v).idx() >= loc_.size() || loc_[Vertex_index(v)].is_vertex())
      throw Invalid_argument("remove_vertex: vertex " + std::to_string(Vertex_index(v).idx()) +
                             " is an input vertex; only inserted vertices can be removed");
  }
  /// Keeps the coordinates valid across the removal (degree three, or a boundary vertex).
  template <class Tri, class V> void before_remove_vertex(const Tri& t, V v) {
    const Delta_complex& dc = t.complex();
    crossing_total_ = -1;
    const Vertex_index x(v);
    if (dc.is_border(x)) {
      if (dc.degree(x) == 2) {
        // An ear (x, v, y): with v inserted on the boundary, x, v and y are aligned
        // (flat up to rounding) and the side x -> y, which becomes a boundary edge,
        // runs along the input boundary edge that x -> v and v -> y ran along.
        const Halfedge_index b_in = dc.halfedge(x), b_out = dc.next(b_in);
        const Halfedge_index side = dc.next(Delta_complex::opposite(b_in));
        const Halfedge_index along = shared_input_halfedge(b_in);
        n_[side.idx() / 2] = -1;
        shared_[side.idx() / 2] = (side.idx() & 1u) ? (along.idx() ^ 1u) : along.idx();
        r_[side] = r_[b_in];
        r_[Delta_complex::opposite(side)] = r_[Delta_complex::opposite(b_out)];
        return;
      }
      // The boundary edges x-v and v-y merge into the edge of halfedge(v): the
      // interior halfedge v->x becomes y->x and takes the roundabout of y->v.
      const Halfedge_index b_in = dc.halfedge(x), b_out = dc.next(b_in);
      const Halfedge_index i_in = Delta_complex::opposite(b_out);
      const Halfedge_index a2 = Delta_complex::opposite(dc.next(i_in));
      const Halfedge_index o_in = dc.next(a2);
      r_[o_in] = r_[i_in];
      return;
    }
    // An interior vertex on an input edge whose two directions run along two
    // edges of one of its faces (v -> a and v -> b): then a, v, b are aligned
    // (the face is flat, only possible through rounded lengths) and after the
    // removal the input edge runs along the side a -> b, which becomes shared.
    if (nd(x) != 2) return;
    const Halfedge_index in0 = dc.halfedge(x);
    Halfedge_index in = in0;
    do {
      const Halfedge_index o = dc.next(in);               // v -> a
      const Halfedge_index back = dc.next(dc.next(o));    // b -> v
      if (n_[o.idx() / 2] < 0 && n_[back.idx() / 2] < 0) {
        const Halfedge_index side = dc.next(o);           // a -> b
        const Halfedge_index along = Delta_complex::opposite(shared_input_halfedge(o));  // a -> v direction
        n_[side.idx() / 2] = -1;
        shared_[side.idx() / 2] = (side.idx() & 1u) ? (along.idx() ^ 1u) : along.idx();
        r_[side] = r_[Delta_complex::opposite(o)];
        r_[Delta_complex::opposite(side)] = r_[back];
        return;
      }
      in = dc.next_around_target(in);
    } while (in != in0);
  }

  /// @}

  /// \name The input
  /// @{

  /// The input's connectivity (the triangulation when it was built).
  const Delta_complex& input() const { return input_; }
  /// The length of input edge `e`.
  const FT& input_length(Edge_index e) const { return input_length_[e.idx()]; }
  /// The length of the input edge of halfedge `h`.
  const FT& input_length(Halfedge_index h) const { return input_length_[h.idx() / 2]; }

  /// @}

  /// \name Coordinates
  /// @{

  /// The normal coordinate of intrinsic edge `e` (see the class documentation).
  std::int64_t normal_coordinate(Edge_index e) const { return n_[e.idx()]; }
  /// The roundabout of intrinsic halfedge `h` (see the class documentation).
  std::int64_t roundabout(Halfedge_index h) const { return r_[h.idx()]; }
  /// Whether intrinsic edge `e` runs along an input edge.
  bool is_shared(Edge_index e) const { return n_[e.idx()] < 0; }
  /// The input edge that `e` runs along (oriented as `e`'s halfedge), or null.
  Edge_index shared_input_edge(Edge_index e) const {
    const Halfedge_index g = shared_input_halfedge(e.halfedge());
    return g.is_valid() ? Edge_index(g) : Edge_index();
  }
  /// The input halfedge that intrinsic halfedge `h` runs along (same direction), or null.
  Halfedge_index shared_input_halfedge(Halfedge_index h) const {
    const size_type g = shared_[h.idx() / 2];
    if (g == null_index) return Halfedge_index();
    return Halfedge_index((h.idx() & 1u) ? (g ^ 1u) : g);
  }
  /// Where intrinsic vertex `v` lies on the input.
  const Location& vertex_location(Vertex_index v) const { return loc_[v.idx()]; }
  /// The number of input directions at intrinsic vertex `v` (see the class documentation).
  std::int64_t number_of_input_directions(Vertex_index v) const {
    const Location& l = loc_[v.idx()];
    if (l.is_vertex()) return std::int64_t(dir_offset_[l.vertex.idx() + 1] - dir_offset_[l.vertex.idx()]);
    return l.is_edge() ? 2 : 0;
  }
  /// Input direction `m` at intrinsic vertex `v`, as the input halfedge leaving
  /// `v` that way (for a vertex on an input edge, the halfedge of that edge
  /// pointing that way). \pre `0 <= m < number_of_input_directions(v)`.
  Halfedge_index input_direction(Vertex_index v, std::int64_t m) const {
    const Location& l = loc_[v.idx()];
    if (l.is_vertex()) return dir_[dir_offset_[l.vertex.idx()] + static_cast<size_type>(m)];
    return m == 0 ? l.halfedge : Delta_complex::opposite(l.halfedge);
  }
  /// The index of input halfedge `g` among the input directions at its source
  /// (an input vertex).
  std::int64_t input_direction_index(Halfedge_index g) const { return dir_index_[g.idx()]; }

  /// @}

  /// \name Tracing and point correspondence
  /// @{

  /// The input halfedge through crossing `p` (0-based, from `source(h)`) of
  /// intrinsic halfedge `h`, oriented from the right of `h` to its left. Found
  /// by following the input edge through the intrinsic faces until it ends at
  /// a vertex. \pre `0 <= p < normal_coordinate(edge(h))`.
  /// \throws Intrinsic_error if the coordinates are inconsistent.
  template <class Tri> Halfedge_index crossing_input_halfedge(const Tri& t, Halfedge_index h, std::int64_t p) const {
    return follow_arc(t.complex(), h, p);
  }

  /// The trace of intrinsic halfedge `h` over the input: the input edges it
  /// crosses, in order, with the parameters of each crossing along both, and
  /// its end locations. Positions come from laying out the crossed input
  /// faces in the plane with the input lengths and intersecting the straight
  /// segment between the ends with the laid-out input edges.
  template <class Tri> Intrinsic_edge_trace trace(const Tri& t, Halfedge_index h) const {
    Intrinsic_edge_trace tr;
    internal::Trace_geometry<FT> g;
    trace_with_layout(t, h, tr, g);
    return tr;
  }

  /// The length of intrinsic edge `e` measured on the input: the distance
  /// between its ends in the layout of the input faces it crosses (for an edge
  /// along an input edge between two input vertices, that edge's length).
  /// Empty when it cannot be measured that way (an edge along part of an
  /// input edge). Hook used by `Intrinsic_triangulation` after flips of nearly
  /// degenerate diamonds, whose lengths rounding determines poorly.
  template <class Tri> std::optional<FT> length_on_input(const Tri& t, Edge_index e) const {
    const Halfedge_index h = Delta_complex::halfedge(e);
    if (n_[e.idx()] < 0) {
      const Location &a = loc_[t.complex().source(h).idx()], &b = loc_[t.complex().target(h).idx()];
      if (!a.is_vertex() || !b.is_vertex()) return std::nullopt;
      return input_length_[shared_[e.idx()] / 2];
    }
    Intrinsic_edge_trace tr;
    internal::Trace_geometry<FT> g;
    trace_with_layout(t, h, tr, g);
    const Vec d = g.T - g.S;
    return CGAL::sqrt(d.x * d.x + d.y * d.y);
  }

  /// The input location of the point of intrinsic face `f` with barycentric
  /// coordinates `b` (normalized here; with respect to `source(halfedge(f))`,
  /// `target(halfedge(f))` and the third corner). A point at a corner gives
  /// that vertex's location.
  template <class Tri> Location to_input(const Tri& t, Face_index f, const std::array<FT, 3>& b) const {
    return locate_in_face(t, f, b).location;
  }

  /// @}

  /// Checks the coordinates against every invariant: one value per live edge
  /// and halfedge, `-1` exactly for shared edges (always on the boundary), the
  /// parity / triangle condition in every face, no arc ending at a vertex
  /// without input directions, the roundabouts around every vertex (each the
  /// previous one plus the directions in between, consistent with the input
  /// directions counted by the fans and shared edges) and shared edges along
  /// the right input halfedges. Returns an empty string when valid, else the
  /// first violation.
  template <class Tri> std::string check_validity(const Tri& t) const;

  /// \name Serialization support (`IO/itri.h`)
  /// @{

  /// Replaces the state: the input (connectivity, lengths) and, for the
  /// triangulation `t` (already built), the normal coordinates per edge, the
  /// roundabouts per halfedge, the shared input halfedge along each halfedge
  /// `2e` (null when not shared; if `shared_along` is empty, it is derived
  /// from the roundabouts: the input direction of each shared halfedge) and the
  /// vertex locations. Check the result with `check_validity()`.
  /// \throws Invalid_argument if a size does not match `t` or an index is out of range.
  template <class Tri>
  void set_state(const Tri& t, Delta_complex input, std::vector<FT> input_lengths, std::vector<std::int64_t> n,
                 std::vector<std::int64_t> r, std::vector<size_type> shared_along, std::vector<Location> locations) {
    if (shared_along.empty()) shared_along.assign(n.size(), null_index);
    if (n.size() != t.complex().edge_capacity() || r.size() != t.complex().halfedge_capacity() ||
        shared_along.size() != n.size() || locations.size() != t.complex().vertex_capacity() ||
        input_lengths.size() != input.edge_capacity())
      throw Invalid_argument("Integer_coordinates::set_state: sizes do not match the triangulation");
    Integer_coordinates fresh;
    struct Input_view {
      const Delta_complex* dc;
      const std::vector<FT>* l;
      const Delta_complex& complex() const { return *dc; }
      const std::vector<FT>& lengths() const { return *l; }
    };
    fresh.on_build(Input_view{&input, &input_lengths});
    for (const std::int64_t x : n)
      if (x < -1 || x > std::numeric_limits<std::int32_t>::max())
        throw Invalid_argument("Integer_coordinates: a normal coordinate is out of range");
    for (const std::int64_t x : r)
      if (x < 0 || x > std::numeric_limits<std::int32_t>::max())
        throw Invalid_argument("Integer_coordinates: a roundabout is out of range");
    fresh.n_.assign(n.begin(), n.end());
    fresh.r_.assign(r.begin(), r.end());
    fresh.shared_ = std::move(shared_along);
    fresh.loc_ = std::move(locations);
    for (const Location& l : fresh.loc_) {
      const bool ok = l.is_vertex()   ? l.vertex.idx() < fresh.input_.vertex_capacity()
                      : l.is_edge() ? l.halfedge.idx() < fresh.input_.halfedge_capacity()
                                    : l.face.idx() < fresh.input_.face_capacity();
      if (!ok) throw Invalid_argument("Integer_coordinates::set_state: a vertex location is out of the input's range");
    }
    fresh.refresh_direction_counts();
    for (const Edge_index e : t.complex().edges()) {
      if (fresh.n_[e.idx()] >= 0 || fresh.shared_[e.idx()] != null_index) continue;
      const Halfedge_index h = Delta_complex::halfedge(e);
      const Vertex_index s = t.complex().source(h);
      if (fresh.r_[h] < 0 || fresh.r_[h] >= fresh.ndir_[s.idx()])
        throw Invalid_argument("Integer_coordinates::set_state: roundabout of shared halfedge " +
                               std::to_string(h.idx()) + " out of range");
      fresh.shared_[e.idx()] = fresh.input_direction(s, fresh.r_[h]).idx();
    }
    *this = std::move(fresh);
  }

  /// @}

private:
  using Vec = internal::Vector_2<FT>;
  using Face_layout = internal::Laid_out_face<FT>;
  using Counts = internal::Face_counts;
  using Region = internal::Face_region;

  // A new vertex this close to an input edge (relative: barycentric coordinate in
  // its input face, or parameter along the split edge) is put on that edge, by
  // insertions and splits alike.
  static constexpr double on_input_edge_tolerance = 1e-10;

  // What an insertion or split computed before the connectivity changed.
  struct Pending {
    Location location;
    std::array<std::int64_t, 3> n_to_corner{};  // insertion: new edges to corners 0,1,2 of the face
    std::array<std::int64_t, 3> r_at_corner{};  // insertion: roundabouts corner -> new vertex
    // split: the face of h (index 0) and of its twin (index 1)
    std::array<std::int64_t, 2> n_apex{}, r_apex{};
    std::int64_t n_first = 0, n_second = 0;     // split: source -> v, v -> target
    std::int64_t old_r_twin = 0;                // split: roundabout of the old twin (target -> source)
    bool shared_split = false;
    Halfedge_index shared_along{};              // split of a shared edge: input halfedge along h
    std::int64_t dir_to_target = 0;             // split of a shared edge: direction of v towards target(h)
    bool h_interior = true, twin_interior = true;
    // split of an edge that is not shared at one of its crossings: that crossing
    // (v then lies on its input edge, `location.halfedge` entering the face of h),
    // and the roundabouts of v -> apex of each face.
    std::int64_t on_crossing = -1;
    std::array<std::int64_t, 2> r_v_apex{};
    // insertion in a face at a point of an input edge (v then lies on it): the
    // roundabouts of v -> corners 0, 1, 2.
    bool on_arc = false;
    std::array<std::int64_t, 3> r_v_corner{};
  };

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

  // The closed-form flip: T1 = (i,j,k) = face(h), T2 = (j,i,l) = face(twin).
  void update_flip(const Delta_complex& dc, Edge_index e) {
    const Halfedge_index h = Delta_complex::halfedge(e), t = Delta_complex::opposite(h);
    const Halfedge_index h2 = dc.next(dc.next(h)), t2 = dc.next(dc.next(t));
    const Counts A = counts(dc, h), B = counts(dc, t);
    // Along ij from i: T1 has c_i = A.c[0], then A.e[2] fans from k; T2 has B.c[1], then B.e[2] fans from l.
    const std::int64_t a1 = A.c[0], ek = A.e[2], a2 = B.c[1], el = B.e[2];
    const std::int64_t overlap = (std::min)(a1 + ek, a2 + el) - (std::max)(a1, a2);
    std::int64_t nkl;
    if (overlap > 0) {
      nkl = -1;
    } else {
      nkl = A.c[2] + A.e[0] + A.e[1] + B.c[2] + B.e[0] + B.e[1] + (std::max)(std::int64_t(0), a1 - a2 - el) +
            (std::max)(std::int64_t(0), a2 - a1 - ek) + (n_[e.idx()] < 0 ? 1 : 0);
    }
    const Vertex_index k = dc.source(h2), l = dc.source(t2);
    // k -> l: after k -> i (h2), the k-fans reaching ij before the l-part (positions < a2).
    const std::int64_t r_kl =
        advance(r_[h2], shared01(h2) + (std::max)(std::int64_t(0), (std::min)(a1 + ek, a2) - a1), k);
    // l -> k: after l -> j (t2), the l-fans reaching ij beyond the k-part (positions >= a1 + ek).
    const std::int64_t r_lk =
        advance(r_[t2], shared01(t2) + (std::max)(std::int64_t(0), a2 + el - (std::max)(a2, a1 + ek)), l);
    if (nkl > std::numeric_limits<std::int32_t>::max())
      throw Intrinsic_error("Integer_coordinates: a normal coordinate exceeds 2^31 - 1");
    n_[e.idx()] = static_cast<std::int32_t>(nkl);
    crossing_total_ = -1;
    // After the flip, halfedge h runs l -> k and t runs k -> l.
    r_[h] = static_cast<std::int32_t>(r_lk);
    r_[t] = static_cast<std::int32_t>(r_kl);
    shared_[e.idx()] = nkl < 0 ? (input_direction(k, r_kl) ^ 1u) : null_index;
  }

  // Whether an arc walk of `steps` steps can only be an endless one (inconsistent
  // coordinates): an input edge passes each crossing once, so a walk is bounded by
  // the number of crossings. That number costs a pass over all edges and changes
  // with every operation, so it is computed only once a walk gets long: computing
  // it for every walk made each insertion with integer coordinates O(E).
  bool walk_too_long(const Delta_complex& dc, std::int64_t steps) const {
    if (steps < 1024) return false;
    if (crossing_total_ < 0) {
      std::int64_t total = 0;
      for (const Edge_index e : dc.edges()) total += npos(e);
      crossing_total_ = total;
    }
    return steps >= crossing_total_ + 8;
  }

  // Follows the input edge through crossing p of x into face(x) up to the vertex where it ends.
  Halfedge_index follow_arc(const Delta_complex& dc, Halfedge_index x, std::int64_t p) const {
    if (dc.is_border(x)) {
      const std::int64_t n = npos(Delta_complex::edge(x));
      return Delta_complex::opposite(follow_arc(dc, Delta_complex::opposite(x), n - 1 - p));
    }
    for (std::int64_t step = 0; !walk_too_long(dc, step); ++step) {
      const Counts F = counts(dc, x);
      if (p < 0 || p >= F.n[0]) throw Intrinsic_error("Integer_coordinates: crossing index out of range");
      const Halfedge_index nx = dc.next(x), px = dc.next(nx);
      if (p < F.c[0]) {
        x = Delta_complex::opposite(px);
      } else if (p < F.c[0] + F.e[2]) {
        const Vertex_index k = dc.source(px);
        const std::int64_t m = wrap(r_[px] + shared01(px) + (p - F.c[0]), k);
        if (nd(k) <= 0) throw Intrinsic_error("Integer_coordinates: an arc ends at a vertex without input directions");
        return Delta_complex::opposite(input_direction(k, m));
      } else {
        const std::int64_t from_j = F.n[0] - 1 - p;
        x = Delta_complex::opposite(nx);
        p = F.n[1] - 1 - from_j;
      }
      if (dc.is_border(x)) throw Intrinsic_error("Integer_coordinates: an arc reaches the boundary");
    }
    throw Intrinsic_error("Integer_coordinates: an arc does not end (inconsistent coordinates)");
  }

  // The input face of the wedge right after intrinsic halfedge h at its source (h not shared),
  // as the input halfedge leaving the source vertex into that face (null for a face location).
  Halfedge_index wedge_halfedge(const Delta_complex& dc, Halfedge_index h) const {
    const Vertex_index v = dc.source(h);
    const std::int64_t d = nd(v);
    if (d == 0) return Halfedge_index();
    return input_direction(v, wrap(r_[h] - 1, v));
  }

  // Position of intrinsic vertex v (source of h if at_source, else target) in the laid-out input face L.
  Vec vertex_position(const Delta_complex& dc, Halfedge_index h, bool at_source, const Face_layout& L) const {
    const Halfedge_index hv = at_source ? h : Delta_complex::opposite(h);
    const Vertex_index v = dc.source(hv);
    const Location& l = loc_[v.idx()];
    if (l.is_face()) {
      if (l.face != L.face) throw Intrinsic_error("Integer_coordinates: a vertex location is not in the traced face");
      return l.barycentric[0] * L.corner[0] + l.barycentric[1] * L.corner[1] + l.barycentric[2] * L.corner[2];
    }
    // The input direction that opens the wedge of hv: a side of L leaving v.
    const Halfedge_index w = wedge_halfedge(dc, hv);
    const int k = L.index_of(w);
    if (k < 0) throw Intrinsic_error("Integer_coordinates: a vertex is not on the traced face");
    if (l.is_vertex()) return L.corner[k];
    // On an input edge: w is g or opposite(g); the point at its parameter along w.
    const FT tw = (w == l.halfedge) ? l.t : FT(1) - l.t;
    return (FT(1) - tw) * L.corner[k] + tw * L.corner[(k + 1) % 3];
  }

  // The input face where the intrinsic halfedge h starts (h not shared, no crossing needed).
  Face_index start_face(const Delta_complex& dc, Halfedge_index h) const {
    const Vertex_index v = dc.source(h);
    const Location& l = loc_[v.idx()];
    if (l.is_face()) return l.face;
    return input_.face(wedge_halfedge(dc, h));
  }

  template <class Tri>
  void trace_with_layout(const Tri& t, Halfedge_index h, Intrinsic_edge_trace& tr,
                         internal::Trace_geometry<FT>& geo) const {
    const Delta_complex& dc = t.complex();
    tr.halfedge = h;
    tr.source = loc_[dc.source(h).idx()];
    tr.target = loc_[dc.target(h).idx()];
    tr.crossings.clear();
    geo.faces.clear();
    const std::int64_t n = n_[h.idx() / 2];
    if (n < 0) {
      tr.shared_input_halfedge = shared_input_halfedge(h);
      return;
    }
    tr.crossings.resize(std::size_t(n));
    for (std::int64_t p = 0; p < n; ++p) tr.crossings[p].input_halfedge = follow_arc(dc, h, p);
    Face_layout L = internal::lay_out_face<FT>(input_, input_length_, start_face(dc, h));
    if (n > 0 && input_.face(tr.crossings[0].input_halfedge) != L.face)
      throw Intrinsic_error("Integer_coordinates: the first crossing is not on the start face");
    geo.S = vertex_position(dc, h, true, L);
    geo.faces.push_back(L);
    for (std::int64_t p = 0; p < n; ++p) {
      const Halfedge_index g = tr.crossings[p].input_halfedge;
      const int k = geo.faces.back().index_of(g);
      if (k < 0) throw Intrinsic_error("Integer_coordinates: consecutive crossings do not share an input face");
      geo.faces.push_back(internal::unfold_across<FT>(input_, input_length_, geo.faces.back(), g, k));
    }
    geo.T = vertex_position(dc, h, false, geo.faces.back());
    const Vec d = geo.T - geo.S;
    for (std::int64_t p = 0; p < n; ++p) {
      const Face_layout& F = geo.faces[std::size_t(p)];
      const int k = F.index_of(tr.crossings[p].input_halfedge);
      const Vec A = F.corner[k], B = F.corner[(k + 1) % 3];
      const Vec ab = B - A;
      const FT den = cross(d, ab);
      FT u = den == FT(0) ? FT(0) : cross(A - geo.S, ab) / den;
      FT w = den == FT(0) ? FT(0) : cross(A - geo.S, d) / den;
      tr.crossings[p].t_intrinsic = clamp01(u);
      tr.crossings[p].t_input = clamp01(w);
    }
  }
  static FT clamp01(const FT& x) { return x < FT(0) ? FT(0) : (x > FT(1) ? FT(1) : x); }

  // The input face and position of a point given in the frame of the intrinsic halfedge
  // `side` (X = S + alpha (T - S) + beta perp(T - S)), in the piece of its trace after m crossings.
  template <class Tri>
  Location locate_near_side(const Tri& t, Halfedge_index side, std::int64_t m, const FT& alpha, const FT& beta) const {
    Intrinsic_edge_trace tr;
    internal::Trace_geometry<FT> geo;
    trace_with_layout(t, side, tr, geo);
    Face_layout L;
    if (tr.shared_input_halfedge.is_valid()) {
      const Halfedge_index g = tr.shared_input_halfedge;
      L = internal::lay_out_face<FT>(input_, input_length_, input_.face(g));
      const int k = L.index_of(g);
      const FT t0 = param_along(t.complex().source(side), g, true);
      const FT t1 = param_along(t.complex().target(side), g, false);
      geo.S = (FT(1) - t0) * L.corner[k] + t0 * L.corner[(k + 1) % 3];
      geo.T = (FT(1) - t1) * L.corner[k] + t1 * L.corner[(k + 1) % 3];
    } else {
      L = geo.faces[std::size_t(m)];
    }
    const Vec d = geo.T - geo.S;
    const Vec X = geo.S + alpha * d + beta * perp(d);
    std::array<FT, 3> b = L.barycentric(X);
    FT s(0);
    for (FT& x : b) { if (x < FT(0)) x = FT(0); s = s + x; }
    for (FT& x : b) x = x / s;
    return Location::in_face(L.face, b);
  }

  // The parameter along input halfedge g of intrinsic vertex v lying on g's edge (or at an
  // end: the source end when at_source, which decides for a loop).
  FT param_along(Vertex_index v, Halfedge_index g, bool at_source) const {
    const Location& l = loc_[v.idx()];
    if (l.is_edge()) return l.halfedge == g ? l.t : FT(1) - l.t;
    if (input_.source(g) == input_.target(g)) return at_source ? FT(0) : FT(1);
    return l.vertex == input_.source(g) ? FT(0) : FT(1);
  }

  struct Face_point_data {
    Location location;
    Region region;
    Counts counts;
  };

  // Region of the point of normalized barycentric coordinates b in intrinsic face f, and its input location.
  template <class Tri>
  Face_point_data locate_in_face(const Tri& t, Face_index f, std::array<FT, 3> b) const {
    const Delta_complex& dc = t.complex();
    const FT s = b[0] + b[1] + b[2];
    for (FT& x : b) x = x / s;
    const std::array<Halfedge_index, 3> hs{dc.halfedge(f), dc.next(dc.halfedge(f)), dc.next(dc.next(dc.halfedge(f)))};
    Face_point_data out;
    out.counts = counts(dc, hs[0]);
    const Counts& F = out.counts;
    // The intrinsic layout of f and the point.
    const FT l0 = t.length(hs[0]);
    std::array<Vec, 3> P{Vec{FT(0), FT(0)}, Vec{l0, FT(0)}, Vec{}};
    P[2] = internal::apex_left_of<internal::Base_frame::stored_length>(P[0], P[1], l0, t.length(hs[2]), t.length(hs[1]));
    const Vec X = b[0] * P[0] + b[1] * P[1] + b[2] * P[2];
    for (int k = 0; k < 3; ++k)
      if (b[k] == FT(1)) { out.location = loc_[dc.source(hs[k]).idx()]; out.region.corner = -2; return out; }
    // Crossing points of the sides, from their traces.
    std::array<std::vector<Vec>, 3> Q;
    for (int k = 0; k < 3; ++k) {
      if (F.n[k] == 0) continue;
      const Intrinsic_edge_trace tr = trace(t, hs[k]);
      for (const Crossing& c : tr.crossings)
        Q[k].push_back((FT(1) - c.t_intrinsic) * P[k] + c.t_intrinsic * P[(k + 1) % 3]);
    }
    const auto sgn = [](const FT& x) { return x > FT(0) ? 1 : (x < FT(0) ? -1 : 0); };
    Region r;
    for (int k = 0; k < 3 && r.corner < 0; ++k) {
      std::int64_t beyond = 0;
      for (std::int64_t a = 0; a < F.c[k]; ++a) {
        const Vec A = Q[k][std::size_t(a)], B = Q[(k + 2) % 3][std::size_t(F.n[(k + 2) % 3] - 1 - a)];
        const int sx = sgn(cross(B - A, X - A)), sc = sgn(cross(B - A, P[k] - A));
        if (sx != sc) ++beyond;
      }
      if (beyond < F.c[k]) { r.corner = k; r.level = beyond; }
    }
    if (r.corner < 0 && F.fan >= 0) {
      const int k = F.fan, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      std::int64_t sub = 0;
      for (std::int64_t q = 0; q < F.e[k]; ++q) {
        const Vec A = Q[k1][std::size_t(F.c[k1] + q)];
        const int sx = sgn(cross(A - P[k], X - P[k])), s2 = sgn(cross(A - P[k], P[k2] - P[k]));
        if (sx == s2) ++sub;
      }
      r.sub = sub;
    }
    out.region = r;
    // The side and interval of that region; X in the frame of the side.
    int side = 0;
    std::int64_t m = F.c[0];
    if (r.corner >= 0) { side = r.corner; m = r.level; }
    else if (F.fan >= 0) { side = (F.fan + 1) % 3; m = F.c[side] + r.sub; }
    const Vec A = P[side], B = P[(side + 1) % 3], ab = B - A;
    const FT ab2 = dot(ab, ab);
    const FT alpha = dot(X - A, ab) / ab2, beta = cross(ab, X - A) / ab2;
    out.location = locate_near_side(t, hs[side], m, alpha, beta);
    return out;
  }

  template <class Tri> void prepare_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b);

  template <class Tri>
  void prepare_insert_on_arc(const Tri& t, const std::array<Halfedge_index, 3>& hs, const Face_point_data& d);

  template <class Tri> void finish_insert_in_face(const Tri& t, Vertex_index v, Face_index f);

  template <class Tri> void prepare_split(const Tri& t, Halfedge_index h, const FT& param);

  template <class Tri> void finish_split(const Tri& t, Vertex_index v, Edge_index cont);

  Delta_complex input_;
  std::vector<FT> input_length_;
  std::vector<size_type> dir_offset_;
  std::vector<Halfedge_index> dir_;
  // Stored in 32 bits (values are computed in 64): half the memory traffic of
  // building and flipping; update_flip() refuses a normal coordinate beyond 2^31 - 1.
  std::vector<std::int32_t> dir_index_;
  std::vector<std::int32_t> n_;
  std::vector<std::int32_t> r_;
  std::vector<size_type> shared_;
  std::vector<Location> loc_;
  std::vector<std::int64_t> ndir_;  // number_of_input_directions per intrinsic vertex
  Pending pending_;
  // Sum of the crossings (a bound on the length of an arc walk); -1 when unknown.
  // A cache: const traces fill it, so concurrent traces need external synchronization.
  mutable std::int64_t crossing_total_ = -1;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates_operations.h>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// An intrinsic triangulation with integer coordinates.
template <class Traits = Filtered_intrinsic_traits>
using Integer_coordinates_triangulation = Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>;

/// \ingroup PkgIntrinsicTriangulationsRef
/// `tri.correspondence().check_validity(tri)`: an empty string when the
/// integer coordinates of `tri` satisfy every invariant.
template <class Traits>
std::string check_validity(const Integer_coordinates_triangulation<Traits>& tri) {
  const std::string s = tri.check_validity();
  if (!s.empty()) return s;
  return tri.correspondence().check_validity(tri);
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTEGER_COORDINATES_H
