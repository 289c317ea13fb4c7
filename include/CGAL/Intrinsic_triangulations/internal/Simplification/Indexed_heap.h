// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_INDEXED_HEAP_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIMPLIFICATION_INDEXED_HEAP_H

// A mutable min-priority queue of items 0..n-1 with double keys: a 4-ary heap
// of (key, item) pairs plus the position of each item, so that a key can be
// changed in place (no stale entries, the heap never exceeds n entries).
// Four children share a 64-byte line, which halves the levels touched at
// a million items compared with a binary heap. Ties are broken by item.

#include <CGAL/Intrinsic_triangulations/Index_types.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

class Indexed_heap {
public:
  // An empty heap for items 0..n-1.
  void reset(std::size_t n) {
    heap_.clear();
    heap_.reserve(n);
    pos_.assign(n, null_index);
  }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(size_type item) const { return pos_[item] != null_index; }
  // Appends without ordering; call make_heap() after the last one.
  void push_unordered(size_type item, double key) {
    pos_[item] = size_type(heap_.size());
    heap_.push_back({key, item});
  }
  void make_heap() {
    for (std::size_t i = heap_.size(); i-- > 0;) sift_down(i);
  }
  // The item of least key and its key.
  size_type top() const { return heap_[0].item; }
  double top_key() const { return heap_[0].key; }
  void pop() {
    pos_[heap_[0].item] = null_index;
    const Node last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      place(0, last);
      sift_down(0);
    }
  }
  // Sets the key of an item in the heap, or inserts it.
  void update(size_type item, double key) {
    if (pos_[item] == null_index) {
      push_unordered(item, key);
      sift_up(heap_.size() - 1);
      return;
    }
    const std::size_t i = pos_[item];
    const Node old = heap_[i];
    heap_[i].key = key;
    if (less(heap_[i], old)) sift_up(i);
    else sift_down(i);
  }

private:
  struct Node {
    double key;
    size_type item;
  };
  static bool less(const Node& a, const Node& b) { return a.key < b.key || (a.key == b.key && a.item < b.item); }
  void place(std::size_t i, const Node& n) {
    heap_[i] = n;
    pos_[n.item] = size_type(i);
  }
  void sift_up(std::size_t i) {
    const Node n = heap_[i];
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!less(n, heap_[p])) break;
      place(i, heap_[p]);
      i = p;
    }
    place(i, n);
  }
  void sift_down(std::size_t i) {
    const Node n = heap_[i];
    const std::size_t size = heap_.size();
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= size) break;
      std::size_t best = first;
      const std::size_t end = first + 4 < size ? first + 4 : size;
      for (std::size_t c = first + 1; c < end; ++c)
        if (less(heap_[c], heap_[best])) best = c;
      if (!less(heap_[best], n)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, n);
  }
  std::vector<Node> heap_;
  std::vector<size_type> pos_;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
