/*!
\ingroup PkgIntrinsicTriangulationsConcepts
\cgalConcept

When `CGAL::Intrinsic_triangulations::simplify()` stops: asked before each
removal, with the cost of the cheapest candidate. The C++20 concept
`CGAL::Intrinsic_triangulations::Simplification::SimplificationStopPredicate`
checks the syntax.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Stop_at_vertex_count}
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Stop_at_vertex_ratio}
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Stop_at_cost}
\cgalHasModelsEnd
*/
class SimplificationStopPredicate {
public:
  /// Whether to stop before removing a vertex of cost `cost`, with `vertices`
  /// live vertices left of the `initial_vertices` the simplification started with.
  bool operator()(double cost, std::size_t vertices, std::size_t initial_vertices) const;
};
