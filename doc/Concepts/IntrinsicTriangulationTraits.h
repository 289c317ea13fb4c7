/*!
\ingroup PkgIntrinsicTriangulationsConcepts
\cgalConcept

The number traits of `CGAL::Intrinsic_triangulations::Intrinsic_triangulation`:
the type of the edge lengths and every predicate and construction computed from
edge lengths. The package never computes with lengths outside a traits class,
so the choice of model fixes the guarantees of every algorithm. The C++20
concept `CGAL::Intrinsic_triangulations::IntrinsicTriangulationTraits` checks
the syntax below.

All members are static. In the predicates, a *diamond* is the pair of faces
`(A,B,C)` and `(B,A,D)` glued along the edge `AB`; its lengths are
`ab, bc, ca, ad, db`.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Intrinsic_triangulations::Filtered_intrinsic_traits}
\cgalHasModels{CGAL::Intrinsic_triangulations::Double_intrinsic_traits}
\cgalHasModels{CGAL::Intrinsic_triangulations::Exact_intrinsic_traits}
\cgalHasModelsEnd
*/
class IntrinsicTriangulationTraits {
public:
  /// The length type: a field type with `sqrt`, comparisons and
  /// `CGAL::to_double`.
  typedef unspecified_type FT;

  /// The name of the model, as used by the CLI's `--kernel` option.
  static const char* name();
  /// Whether the predicates return the exact sign for the stored lengths.
  /// `flip_to_Delaunay()` relies on it: with exact predicates it does not test
  /// the convexity of a diamond whose edge fails the Delaunay test (such a
  /// diamond is strictly convex), so a model must not claim exactness it lacks.
  static constexpr bool has_exact_predicates;
  /// Whether constructions (the flipped diagonal) are exact.
  static constexpr bool has_exact_constructions;

  /// `x` as a `double`.
  static double to_double(const FT& x);
  /// `x` as an `FT` (exactly).
  static FT from_double(double x);
  /// The square root of `x >= 0`.
  static FT sqrt(const FT& x);
  /// The area of the triangle of sides `a, b, c` (0 if they violate the
  /// triangle inequality); accurate for needles.
  static FT area(const FT& a, const FT& b, const FT& c);
  /// The length of the diagonal `CD` of the diamond, i.e. the length of the
  /// edge after flipping `AB`.
  static FT flipped_length(const FT& ab, const FT& bc, const FT& ca, const FT& ad, const FT& db);
  /// The sign of `cot(alpha) + cot(beta)`, where `alpha` is the angle opposite
  /// the side `e` in the triangle `(a, b, e)` and `beta` the angle opposite `e`
  /// in `(c, d, e)`. The edge is locally Delaunay iff the sign is not negative.
  /// With squared lengths and `X = a^2+b^2-e^2`, `D1 = 4a^2b^2 - X^2`,
  /// `Y = c^2+d^2-e^2`, `D2 = 4c^2d^2 - Y^2`, it is the sign of
  /// `X sqrt(D2) + Y sqrt(D1)`, decidable exactly from the squares.
  static CGAL::Sign delaunay_sign(const FT& a, const FT& b, const FT& e, const FT& c, const FT& d);
  /// The sign of the sine of the diamond's angle at `A`, the sum of the face
  /// angles at `A` of `(A,B,C)` and `(A,D,B)`: positive iff that angle is
  /// below pi. Arguments: `ab, ac, bc, ad, bd`. The diamond is strictly
  /// convex iff this is positive at `A` and at `B`.
  static CGAL::Sign convex_corner_sign(const FT& ab, const FT& ac, const FT& bc, const FT& ad, const FT& bd);
  /// Whether `a, b, c` are positive and each is smaller than the sum of the
  /// other two.
  static bool strict_triangle_inequality(const FT& a, const FT& b, const FT& c);
};
