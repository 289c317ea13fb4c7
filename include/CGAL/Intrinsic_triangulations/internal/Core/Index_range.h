// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_INDEX_RANGE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_INDEX_RANGE_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <cstddef>
#include <iterator>
#include <utility>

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


// Iterates once around a vertex over the halfedges that end there, from a
// given one, each step `h -> opposite(next(h))` (clockwise seen from the
// outside; from a border halfedge into the interior). `Complex` needs
// `next_around_target()`. A loop at the vertex is met twice, once per end.
// `Value` maps each halfedge to what the range yields (the halfedge itself,
// its source, its face).
template <class Complex, class Value>
class Around_target_iterator {
public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = decltype(std::declval<Value>()(std::declval<const Complex&>(), Halfedge_index()));
  using difference_type = std::ptrdiff_t;
  using pointer = const value_type*;
  using reference = value_type;

  Around_target_iterator() = default;
  Around_target_iterator(const Complex* c, Halfedge_index h, bool done) : c_(c), h_(h), done_(done) {}

  value_type operator*() const { return Value{}(*c_, h_); }
  Halfedge_index halfedge() const { return h_; }
  Around_target_iterator& operator++() {
    h_ = c_->next_around_target(h_);
    done_ = true;
    return *this;
  }
  Around_target_iterator operator++(int) { Around_target_iterator t(*this); ++*this; return t; }
  bool operator==(const Around_target_iterator& o) const { return h_ == o.h_ && done_ == o.done_; }
  bool operator!=(const Around_target_iterator& o) const { return !(*this == o); }

private:
  const Complex* c_ = nullptr;
  Halfedge_index h_{};
  bool done_ = false;  // past the first halfedge: meeting it again ends the walk
};

struct Halfedge_itself {
  template <class Complex> Halfedge_index operator()(const Complex&, Halfedge_index h) const { return h; }
};
struct Source_of_halfedge {
  template <class Complex> Vertex_index operator()(const Complex& c, Halfedge_index h) const { return c.source(h); }
};
struct Face_of_halfedge {
  template <class Complex> Face_index operator()(const Complex& c, Halfedge_index h) const { return c.face(h); }
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
