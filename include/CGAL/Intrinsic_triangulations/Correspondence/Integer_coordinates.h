// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_INTEGER_COORDINATES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_INTEGER_COORDINATES_H

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Surface_point.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/Coordinate_state.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/arc_walk.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/flip_and_removal_updates.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/locate_on_input.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/trace_over_input.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/normal_coordinates.h>
#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/normal_coordinates_geometry.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

/// \file Correspondence/Integer_coordinates.h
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
class Integer_coordinates : private internal::Integer_coordinates_state<typename Traits::FT> {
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
    auto record = std::make_shared<typename State::Input_record>();
    record->complex = t.complex();
    record->length.assign(t.lengths().begin(), t.lengths().end());
    record->record_directions();
    this->input_record_ = std::move(record);
    const size_type nv = in().complex.vertex_capacity();
    const size_type ne = in().complex.edge_capacity();
    n_.assign(ne, -1);
    shared_.assign(ne, null_index);
    for (size_type e = 0; e < ne; ++e) shared_[e] = 2 * e;
    r_.assign(2 * std::size_t(ne), 0);
    for (size_type h = 0; h < 2 * ne; ++h) r_[h] = in().dir_index[h] < 0 ? 0 : in().dir_index[h];
    loc_.resize(nv);
    for (size_type v = 0; v < nv; ++v) loc_[v] = Location::at_vertex(Vertex_index(v));
    refresh_direction_counts();
    crossing_total_ = -1;
  }

  /// Computes the coordinates of the flipped diagonal (from the old diamond).
  template <class Tri, class E> void before_flip(const Tri& t, E e) {
    internal::update_flip(state(), t.complex(), Edge_index(e));
  }
  /// Nothing: `before_flip` did the work.
  template <class Tri, class E> void after_flip(const Tri&, E) {}

  /// After `mollify()`: if the triangulation is still its input (no operation
  /// since `on_build`), the mollified lengths become the input's lengths, so that
  /// the input is the mollified surface; otherwise nothing changes (the input
  /// keeps its lengths).
  template <class Tri> void after_mollify(const Tri& t) {
    if (t.complex().edge_capacity() != in().complex.edge_capacity()) return;
    for (const std::int64_t x : n_)
      if (x != -1) return;
    for (size_type e = 0; e < in().complex.edge_capacity(); ++e)
      if (shared_[e] != 2 * e) return;
    auto record = std::make_shared<typename State::Input_record>(in());
    record->length.assign(t.lengths().begin(), t.lengths().end());
    this->input_record_ = std::move(record);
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
    internal::update_before_remove_vertex(state(), t.complex(), Vertex_index(v));
  }

  /// @}

  /// \name The input
  /// @{

  /// The input's connectivity (the triangulation when it was built).
  const Delta_complex& input() const { return in().complex; }
  /// The length of input edge `e`.
  const FT& input_length(Edge_index e) const { return in().length[e.idx()]; }
  /// The length of the input edge of halfedge `h`.
  const FT& input_length(Halfedge_index h) const { return in().length[h.idx() / 2]; }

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
  Halfedge_index shared_input_halfedge(Halfedge_index h) const { return State::shared_input_halfedge(h); }
  /// Where intrinsic vertex `v` lies on the input.
  const Location& vertex_location(Vertex_index v) const { return loc_[v.idx()]; }
  /// The number of input directions at intrinsic vertex `v` (see the class documentation).
  std::int64_t number_of_input_directions(Vertex_index v) const { return State::number_of_input_directions(v); }
  /// Input direction `m` at intrinsic vertex `v`, as the input halfedge leaving
  /// `v` that way (for a vertex on an input edge, the halfedge of that edge
  /// pointing that way). \pre `0 <= m < number_of_input_directions(v)`.
  Halfedge_index input_direction(Vertex_index v, std::int64_t m) const { return State::input_direction(v, m); }
  /// The index of input halfedge `g` among the input directions at its source
  /// (an input vertex).
  std::int64_t input_direction_index(Halfedge_index g) const { return in().dir_index[g.idx()]; }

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
    return internal::trace_over_input<Intrinsic_edge_trace>(state(), t, h);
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
      return in().length[shared_[e.idx()] / 2];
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
      const bool ok = l.is_vertex()   ? l.vertex.idx() < fresh.in().complex.vertex_capacity()
                      : l.is_edge() ? l.halfedge.idx() < fresh.in().complex.halfedge_capacity()
                                    : l.face.idx() < fresh.in().complex.face_capacity();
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
  using State = internal::Integer_coordinates_state<FT>;
  using Vec = internal::Vector_2<FT>;
  using Face_layout = internal::Laid_out_face<FT>;
  using Counts = internal::Face_counts;
  using Region = internal::Face_region;
  using Face_point_data = internal::Face_point_data<FT>;
  using State::in, State::n_, State::r_, State::shared_, State::loc_,
      State::ndir_, State::crossing_total_;
  using State::nd, State::wrap, State::counts, State::shared01, State::refresh_direction_counts, State::grow;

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

  const State& state() const { return *this; }
  State& state() { return *this; }

  // The parts in internal/Integer_coordinates/, under the names the operations use.
  Halfedge_index follow_arc(const Delta_complex& dc, Halfedge_index x, std::int64_t p) const {
    return internal::follow_arc(state(), dc, x, p);
  }
  template <class Tri>
  void trace_with_layout(const Tri& t, Halfedge_index h, Intrinsic_edge_trace& tr,
                         internal::Trace_geometry<FT>& geo) const {
    internal::trace_with_layout(state(), t, h, tr, geo);
  }
  FT param_along(Vertex_index v, Halfedge_index g, bool at_source) const {
    return internal::param_along(state(), v, g, at_source);
  }
  template <class Tri>
  Face_point_data locate_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b) const {
    return internal::locate_in_face<Intrinsic_edge_trace>(state(), t, f, b);
  }

  template <class Tri> void prepare_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b);

  template <class Tri>
  void prepare_insert_on_arc(const Tri& t, const std::array<Halfedge_index, 3>& hs, const Face_point_data& d);

  template <class Tri> void finish_insert_in_face(const Tri& t, Vertex_index v, Face_index f);

  template <class Tri> void prepare_split(const Tri& t, Halfedge_index h, const FT& param);

  template <class Tri> void finish_split(const Tri& t, Vertex_index v, Edge_index cont);

  Pending pending_;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#include <CGAL/Intrinsic_triangulations/internal/Integer_coordinates/Integer_coordinates_operations.h>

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

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CORRESPONDENCE_INTEGER_COORDINATES_H
