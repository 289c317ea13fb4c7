// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_LAZY_ARRAYS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_LAZY_ARRAYS_H

// Arrays whose untouched parts cost nothing. The signposts size their
// per-halfedge and per-vertex arrays to the whole mesh but fill them only
// where an operation or a query reaches: a large block of fresh memory is
// pages the system provides when first written, so writing nothing at
// construction (and copying nothing when growing) keeps the others unmade.

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// For trivial T whose zero bytes are its value zero. Value initialization
// leaves fresh storage as calloc gave it; storage a vector reuses after
// shrinking keeps its old values, so these vectors are only grown (or
// replaced), and the signposts write every entry they add before reading it.
template <class T>
struct Zeroing_allocator {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
  using value_type = T;
  Zeroing_allocator() = default;
  template <class U> Zeroing_allocator(const Zeroing_allocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (void* p = std::calloc(n == 0 ? 1 : n, sizeof(T))) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U> void construct(U*) noexcept {}  // already zero
  template <class U, class A, class... B> void construct(U* p, A&& a, B&&... b) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a), std::forward<B>(b)...);
  }

  template <class U> bool operator==(const Zeroing_allocator<U>&) const noexcept { return true; }
};

// A std::vector of zeros from calloc: value initialization writes nothing.
template <class T>
using Zeroed_vector = std::vector<T, Zeroing_allocator<T>>;

// A growing array of trivially copyable T whose new entries are left
// uninitialized (its user writes each before reading it), grown by realloc,
// which moves a large block by remapping its pages rather than copying them.
template <class T>
class Growing_array {
  static_assert(std::is_trivially_copyable_v<T>);

public:
  Growing_array() = default;
  explicit Growing_array(std::size_t n) { resize(n); }
  Growing_array(const Growing_array& o) {
    reserve(o.n_);
    if (o.n_ != 0) std::memcpy(static_cast<void*>(p_), static_cast<const void*>(o.p_), o.n_ * sizeof(T));
    n_ = o.n_;
  }
  Growing_array(Growing_array&& o) noexcept
      : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)), cap_(std::exchange(o.cap_, 0)) {}
  Growing_array& operator=(Growing_array o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    std::swap(cap_, o.cap_);
    return *this;
  }
  ~Growing_array() { std::free(p_); }

  std::size_t size() const { return n_; }
  T& operator[](std::size_t i) { return p_[i]; }
  const T& operator[](std::size_t i) const { return p_[i]; }

  // At least n entries; the new ones are uninitialized.
  void resize(std::size_t n) {
    if (n <= n_) return;
    if (n > cap_) reserve((std::max)(n, 2 * cap_));
    n_ = n;
  }

private:
  void reserve(std::size_t cap) {
    if (cap <= cap_) return;
    void* q = std::realloc(static_cast<void*>(p_), (cap == 0 ? 1 : cap) * sizeof(T));
    if (q == nullptr) throw std::bad_alloc();
    p_ = static_cast<T*>(q);
    cap_ = cap;
  }

  T* p_ = nullptr;
  std::size_t n_ = 0, cap_ = 0;
};

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOSTS_LAZY_ARRAYS_H
