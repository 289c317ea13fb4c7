// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_EXCEPTIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_EXCEPTIONS_H

#include <stdexcept>
#include <string>

/// \file exceptions.h
/// Typed exceptions thrown by the package. All derive from `Intrinsic_error`,
/// itself a `std::runtime_error`, so a caller may catch the whole family at once.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// The option of the package that would accept an input it refused, when one
/// would (`Intrinsic_error::remedy()`), so that a caller can name its own
/// option for it without reading the message.
enum class Remedy : unsigned char {
  none,                ///< no option accepts the input as it is
  repair,              ///< the reader's repair (`Read_options::repair`, on by default)
  split_non_manifold,  ///< `Read_options::allow_non_manifold_vertex_split` (non-manifold vertices, edges), with repair
  mollify              ///< `Intrinsic_triangulation::mollify()` (faces failing the strict triangle inequality)
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// Base class of every exception thrown by this package.
class Intrinsic_error : public std::runtime_error {
public:
  /// Builds the exception from a human-readable message and what would accept the input.
  explicit Intrinsic_error(const std::string& what, Remedy r = Remedy::none) : std::runtime_error(what), remedy_(r) {}
  /// The option that would accept the input, if one would.
  Remedy remedy() const noexcept { return remedy_; }

private:
  Remedy remedy_;
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// The connectivity of the input is not a valid triangulated surface: a
/// non-triangle face, a non-manifold edge or vertex, a bad vertex index, an
/// inconsistent gluing.
class Invalid_connectivity : public Intrinsic_error {
public:
  /// Builds the exception from a message naming the problem.
  explicit Invalid_connectivity(const std::string& what, Remedy r = Remedy::none) : Intrinsic_error(what, r) {}
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// The geometry of the input cannot be used: NaN or infinite coordinates or
/// lengths, zero-length edges, faces violating the strict triangle inequality.
class Invalid_geometry : public Intrinsic_error {
public:
  /// Builds the exception from a message naming the problem.
  explicit Invalid_geometry(const std::string& what, Remedy r = Remedy::none) : Intrinsic_error(what, r) {}
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// A file could not be opened, read or parsed.
class Input_error : public Intrinsic_error {
public:
  /// Builds the exception from a message naming the file and the problem.
  explicit Input_error(const std::string& what) : Intrinsic_error(what) {}
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// A parameter is out of its admissible range, or an operation is asked for
/// where it is impossible (for instance flipping a boundary edge through the
/// throwing interface).
class Invalid_argument : public Intrinsic_error {
public:
  /// Builds the exception from a message naming the parameter.
  explicit Invalid_argument(const std::string& what) : Intrinsic_error(what) {}
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// An iterative algorithm exceeded its safety bound. With inexact predicates
/// (plain `double`) Lawson flipping can cycle; this is reported instead of
/// hanging.
class Non_termination : public Intrinsic_error {
public:
  /// Builds the exception from a message naming the algorithm and the bound.
  explicit Non_termination(const std::string& what) : Intrinsic_error(what) {}
};

/// \ingroup PkgIntrinsicTriangulationsExceptions
/// An exact sign that `Exact_real` cannot certify: the expression has so many
/// distinct square roots that CORE's degree bound (2 to their number) is
/// beyond what its root bounds can carry. The computation stops rather than
/// trust an uncertified sign; the triangulation is left valid, as before the
/// operation that asked for the sign.
class Exact_computation_limit : public Intrinsic_error {
public:
  /// Builds the exception from a message naming the bound.
  explicit Exact_computation_limit(const std::string& what) : Intrinsic_error(what) {}
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_EXCEPTIONS_H
