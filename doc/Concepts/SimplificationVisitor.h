/*!
\ingroup PkgIntrinsicTriangulationsConcepts
\cgalConcept

What `CGAL::Intrinsic_triangulations::simplify()` reports as it goes: a
progress display, a recording of the removal order, statistics. The visitor
sees the triangulation but must not change it. The C++20 concept
`CGAL::Intrinsic_triangulations::Simplification::SimplificationVisitor`
checks the syntax; deriving from
`CGAL::Intrinsic_triangulations::Simplification::Default_visitor` provides
every member, to be hidden by the ones a visitor needs.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Default_visitor}
\cgalHasModelsEnd
*/
class SimplificationVisitor {
public:
  /// Called once, before the first removal.
  void on_started(const Tri& t);
  /// Called when `v` is taken from the queue, with its cost.
  void on_selected(const Tri& t, Vertex_index v, double cost);
  /// Called after `v` was removed.
  void on_removed(const Tri& t, Vertex_index v);
  /// Called when `v` is left in place, with the reason.
  void on_skipped(const Tri& t, Vertex_index v, Simplification::Skip_reason reason);
  /// Called once, at the end.
  void on_finished(const Tri& t);
  /// Optional (detected at compile time; not in `Default_visitor`, and
  /// without it no progress is computed): told the removals so far and the
  /// target, once after `on_started()`, every 64 vertices taken from the
  /// queue, and once before `on_finished()` with the totals of the result.
  void on_progress(const Tri& t, const Simplification::Simplification_progress& p);
};
