/*!
\ingroup PkgIntrinsicTriangulationsConcepts
\cgalConcept

The cost of removing a vertex in `CGAL::Intrinsic_triangulations::simplify()`:
the vertex of least cost is removed first. A cost is called with the
simplifier's view of the triangulation, `Context` below, whose measures
change as vertices are removed (each vertex carries the curvature and area
of the vertices removed near it), so a cost is recomputed for the neighbours
of every removed vertex. The C++20 concept
`CGAL::Intrinsic_triangulations::Simplification::SimplificationCost` checks
the syntax.

`Context` provides:
- `const Simplification::Vertex_measures& measures(Vertex_index v) const`: the
  positive and negative curvature and the area that `v` carries;
- `double total_area() const`: the area of the surface;
- `const Tri& triangulation() const`: the triangulation being simplified;
- `void for_each_neighbor(Vertex_index v, Fn fn) const`: calls `fn(double l)`
  with the length of each edge end at `v` (a loop twice);
- `double curvature_transport_cost(Vertex_index v) const`: the paper's
  curvature-transport cost of `v`, available when the cost type has
  `static constexpr bool uses_curvature_transport = true` (as
  `Simplification::Curvature_transport_cost` and the costs derived from it),
  which makes the simplifier keep the transport states; else it throws
  `Invalid_argument`.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Curvature_cost}
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Area_cost}
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Mixed_cost}
\cgalHasModels{CGAL::Intrinsic_triangulations::Simplification::Curvature_transport_cost}
\cgalHasModelsEnd
*/
class SimplificationCost {
public:
  /// The cost of removing `v` (smaller is removed first).
  template <class Context>
  double operator()(const Context& ctx, Vertex_index v) const;
};
