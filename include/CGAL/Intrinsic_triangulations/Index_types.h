// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INDEX_TYPES_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INDEX_TYPES_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>

/// \file Index_types.h
/// Strong index types of the Delta-complex: distinct types for vertices,
/// halfedges, edges and faces so that they cannot be mixed up.

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
/// The integer type behind every index.
using size_type = std::uint32_t;

/// \ingroup PkgIntrinsicTriangulationsRef
/// The value of a null index.
inline constexpr size_type null_index = (std::numeric_limits<size_type>::max)();

namespace internal {
template <class Tag>
class Typed_index {
public:
  constexpr Typed_index() = default;
  constexpr explicit Typed_index(size_type i) : idx_(i) {}
  constexpr explicit Typed_index(std::size_t i, int) : idx_(static_cast<size_type>(i)) {}
  constexpr size_type idx() const { return idx_; }
  constexpr operator size_type() const { return idx_; }
  constexpr bool is_valid() const { return idx_ != null_index; }
  constexpr bool operator==(const Typed_index& o) const { return idx_ == o.idx_; }
  constexpr bool operator!=(const Typed_index& o) const { return idx_ != o.idx_; }
  constexpr bool operator<(const Typed_index& o) const { return idx_ < o.idx_; }
  Typed_index& operator++() { ++idx_; return *this; }
  Typed_index operator++(int) { Typed_index t(*this); ++idx_; return t; }
  friend std::ostream& operator<<(std::ostream& os, const Typed_index& i) {
    return os << (i.is_valid() ? static_cast<long long>(i.idx_) : -1LL);
  }
  friend std::size_t hash_value(const Typed_index& i) { return i.idx_; }

private:
  size_type idx_ = null_index;
};
struct Vertex_tag {};
struct Halfedge_tag {};
struct Face_tag {};
} // namespace internal

/// \ingroup PkgIntrinsicTriangulationsRef
/// Index of a vertex of an intrinsic triangulation.
using Vertex_index = internal::Typed_index<internal::Vertex_tag>;
/// \ingroup PkgIntrinsicTriangulationsRef
/// Index of a halfedge. Halfedges `2e` and `2e+1` form edge `e`.
using Halfedge_index = internal::Typed_index<internal::Halfedge_tag>;
/// \ingroup PkgIntrinsicTriangulationsRef
/// Index of a face.
using Face_index = internal::Typed_index<internal::Face_tag>;

/// \ingroup PkgIntrinsicTriangulationsRef
/// Index of an edge. Like CGAL's `SM_Edge_index` it remembers one of its
/// halfedges, so that `source` and `target` of an edge returned by `out_edges`
/// are oriented; equality and `idx()` ignore the orientation.
class Edge_index {
public:
  /// A null edge.
  constexpr Edge_index() = default;
  /// The edge of index `i` (oriented as its halfedge `2i`).
  constexpr explicit Edge_index(size_type i) : h_(i == null_index ? null_index : 2 * i) {}
  /// The edge of halfedge `h`, oriented as `h`.
  constexpr explicit Edge_index(Halfedge_index h) : h_(h.idx()) {}
  /// The edge's index.
  constexpr size_type idx() const { return h_ == null_index ? null_index : h_ / 2; }
  /// Converts to the edge's index.
  constexpr operator size_type() const { return idx(); }
  /// The halfedge this descriptor was made from.
  constexpr Halfedge_index halfedge() const { return Halfedge_index(h_); }
  /// Whether the edge is not null.
  constexpr bool is_valid() const { return h_ != null_index; }
  /// Equality ignoring orientation.
  constexpr bool operator==(const Edge_index& o) const { return idx() == o.idx(); }
  /// Inequality ignoring orientation.
  constexpr bool operator!=(const Edge_index& o) const { return idx() != o.idx(); }
  /// Order by index.
  constexpr bool operator<(const Edge_index& o) const { return idx() < o.idx(); }
  /// Prints the index (-1 for null).
  friend std::ostream& operator<<(std::ostream& os, const Edge_index& e) {
    return os << (e.is_valid() ? static_cast<long long>(e.idx()) : -1LL);
  }
  /// Hash for Boost containers.
  friend std::size_t hash_value(const Edge_index& e) { return e.idx(); }

private:
  size_type h_ = null_index;
};

} // namespace Intrinsic_triangulations
} // namespace CGAL

namespace std {
template <class Tag>
struct hash<CGAL::Intrinsic_triangulations::internal::Typed_index<Tag>> {
  std::size_t operator()(const CGAL::Intrinsic_triangulations::internal::Typed_index<Tag>& i) const {
    return i.idx();
  }
};
template <>
struct hash<CGAL::Intrinsic_triangulations::Edge_index> {
  std::size_t operator()(const CGAL::Intrinsic_triangulations::Edge_index& e) const { return e.idx(); }
};
} // namespace std

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INDEX_TYPES_H
