// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INDEX_RANGE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_INDEX_RANGE_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <cstddef>
#include <iterator>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// Iterates over the live indices [0, n) of one element kind, skipping the
// removed (tombstoned) ones. `Is_live` is a small functor asked for each index.
template <class Index, class Is_live>
class Live_index_iterator {
public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = Index;
  using difference_type = std::ptrdiff_t;
  using pointer = const Index*;
  using reference = Index;

  Live_index_iterator() = default;
  Live_index_iterator(size_type i, size_type n, Is_live live) : i_(i), n_(n), live_(live) { skip(); }

  Index operator*() const { return Index(i_); }
  Live_index_iterator& operator++() { ++i_; skip(); return *this; }
  Live_index_iterator operator++(int) { Live_index_iterator t(*this); ++*this; return t; }
  bool operator==(const Live_index_iterator& o) const { return i_ == o.i_; }
  bool operator!=(const Live_index_iterator& o) const { return i_ != o.i_; }

private:
  void skip() { while (i_ < n_ && !live_(i_)) ++i_; }
  size_type i_ = 0, n_ = 0;
  Is_live live_{};
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
