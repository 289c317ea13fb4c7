/*!
\ingroup PkgIntrinsicTriangulationsConcepts
\cgalConcept

A correspondence policy of `CGAL::Intrinsic_triangulations::Intrinsic_triangulation`:
an object owned by the triangulation that is told of every local operation, so
that it can keep data relating the intrinsic triangulation to its input
(integer coordinates, signposts, an operation log) current. The calls are
resolved at compile time: a policy that does nothing costs nothing. The C++20
concept `CGAL::Intrinsic_triangulations::CorrespondencePolicy` checks the
syntax below. `Tri` is the triangulation type.

The required hooks are the six below; the optional hooks, listed once in
their own section, are called only when the policy defines them (detected at
compile time with `requires`, so that a policy pays only for what it uses).
Every hook is called after the operation's arguments were checked: the
operation does happen, except that `before_remove_vertex_flips()` may throw to
refuse a removal before anything changed.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Intrinsic_triangulations::No_correspondence}
\cgalHasModels{CGAL::Intrinsic_triangulations::Tracked_points}
\cgalHasModels{CGAL::Intrinsic_triangulations::Integer_coordinates}
\cgalHasModels{CGAL::Intrinsic_triangulations::Signposts}
\cgalHasModelsEnd
*/
class CorrespondencePolicy {
public:
  /// Called once, when the triangulation has been built from its input.
  void on_build(const Tri& t);
  /// Called before edge `e` is flipped (its lengths and connectivity are the old ones).
  void before_flip(const Tri& t, Edge_index e);
  /// Called after edge `e` was flipped (new connectivity and length).
  void after_flip(const Tri& t, Edge_index e);
  /// Called after vertex `v` was inserted in face `f` (which now is one of the
  /// three faces around `v`).
  void after_insert_in_face(const Tri& t, Vertex_index v, Face_index f);
  /// Called after vertex `v` split an edge; `e` is the new edge continuing the
  /// split one, from `v` to the old edge's far end.
  void after_split_edge(const Tri& t, Vertex_index v, Edge_index e);
  /// Called before vertex `v` is removed (it has degree three, or two or
  /// three on the boundary).
  void before_remove_vertex(const Tri& t, Vertex_index v);

  /// \name Optional hooks
  /// Called only when the policy has them (checked at compile time).
  /// @{

  /// Called by `insert_in_face(f, b)` before the connectivity changes; `b` are
  /// the normalized barycentric coordinates (with respect to
  /// `source(halfedge(f))`, `target(halfedge(f))` and the third corner).
  void before_insert_in_face(const Tri& t, Face_index f, const std::array<FT, 3>& b);
  /// Called by `split_edge(h, param)` before the connectivity changes; `h` is
  /// the halfedge given to it and `param` runs from `source(h)`.
  void before_split_edge(const Tri& t, Halfedge_index h, const FT& param);
  /// Called when `remove_vertex(v)` starts, before any flip. May throw (for
  /// instance `Invalid_argument` for a vertex the policy cannot remove); then
  /// nothing has changed.
  void before_remove_vertex_flips(const Tri& t, Vertex_index v);
  /// Called after vertex `v` was removed; `f` is the face now covering its
  /// place: the merged face, or for an ear the face across its inner side
  /// (null if there is none).
  void after_remove_vertex(const Tri& t, Vertex_index v, Face_index f);
  /// Called by `scale_vertex(v, factor)` once it has checked that every face
  /// at `v` stays valid, before the lengths change.
  void before_scale_vertex(const Tri& t, Vertex_index v, const FT& factor);
  /// Called by `scale_vertex(v, factor)` after the lengths at `v` changed.
  void after_scale_vertex(const Tri& t, Vertex_index v, const FT& factor);
  /// Called after `mollify()` changed the lengths.
  void after_mollify(const Tri& t);
  /// Called at the end of `make_flipped_edge_Delaunay(e)` (also when
  /// `flip_to_Delaunay()` settles a flipped edge), so that a policy recording
  /// the operations can replay the lengths it chose.
  void after_make_flipped_edge_Delaunay(const Tri& t, Edge_index e);
  /// Called (floating-point lengths only) at the end of a flip of a nearly
  /// degenerate diamond, whose new diagonal the rounded lengths determine
  /// poorly (`flipped_diagonal_condition` above 10^4): the length of the new
  /// edge `e` measured on the input, or empty. The triangulation takes it if
  /// both new faces stay strictly triangular.
  std::optional<FT> length_on_input(const Tri& t, Edge_index e) const;
  /// @}
};
