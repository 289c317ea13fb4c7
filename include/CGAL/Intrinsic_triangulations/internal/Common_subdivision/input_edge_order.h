// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_INPUT_EDGE_ORDER_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_COMMON_SUBDIVISION_INPUT_EDGE_ORDER_H

// The parameters of the crossings along each input edge, against the order
// the arcs give them. The order is combinatorial (the crossing counts of the
// faces, exact integers); the parameters come from independent traces of the
// intrinsic edges, each rounded on its own, so two crossings a rounding apart
// may come out swapped. Such a swap is repaired by giving the crossings of
// the piece their sorted parameters in the arcs' order; a disorder larger
// than `tolerance` means traces that disagree, and throws.

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

// The largest repair of a parameter along an input edge (a rounding of independent traces).
inline constexpr double crossing_order_tolerance = 1e-7;

// nvi: the number of intrinsic vertices (the first vertex ids); crossing c is vertex nvi + c.
// param(w, a, at_end): the parameter of intrinsic vertex w along input halfedge a, or nothing.
template <class FT, class Param, class To_double>
void order_crossings_along_input_edges(std::size_t nvi, const std::vector<Halfedge_index>& crossing_input,
                                       std::vector<FT>& t_input, const std::vector<std::size_t>& next,
                                       const std::vector<std::size_t>& prev, Param param, To_double to_double,
                                       double tolerance) {
  const std::size_t n = crossing_input.size();
  std::vector<char> visited(n, 0);
  std::vector<std::size_t> piece;
  std::vector<bool> along;  // the crossing's input halfedge is the piece's
  std::vector<FT> values, sorted;
  for (std::size_t c = 0; c < n; ++c) {
    // A piece starts at an intrinsic vertex, before c along c's input halfedge or after it.
    if (visited[c] || (prev[c] >= nvi && next[c] >= nvi)) continue;
    bool forward = prev[c] < nvi;
    const Halfedge_index a = forward ? crossing_input[c] : Delta_complex::opposite(crossing_input[c]);
    const std::size_t from = forward ? prev[c] : next[c];
    piece.clear();
    along.clear();
    std::size_t x = c, to = 0;
    for (std::size_t steps = 0;; ++steps) {
      if (steps > n) throw Invalid_argument("make_common_subdivision: an input edge's crossings form a cycle");
      visited[x] = 1;
      piece.push_back(x);
      along.push_back(forward);
      const std::size_t y = forward ? next[x] : prev[x];
      if (y < nvi) {
        to = y;
        break;
      }
      x = y - nvi;
      if (crossing_input[x] == a) forward = true;
      else if (crossing_input[x] == Delta_complex::opposite(a)) forward = false;
      else throw Invalid_argument("make_common_subdivision: the arcs along input edge " +
                                  std::to_string(Delta_complex::edge(a).idx()) + " reach another input edge");
    }
    const std::optional<FT> t0 = param(from, a, false), t1 = param(to, a, true);
    if (!t0 || !t1)
      throw Invalid_argument("make_common_subdivision: a piece of input edge " +
                             std::to_string(Delta_complex::edge(a).idx()) + " does not end on it");
    values.clear();
    for (std::size_t k = 0; k < piece.size(); ++k)
      values.push_back(along[k] ? t_input[piece[k]] : FT(1) - t_input[piece[k]]);
    bool ordered = *t0 < values.front() && values.back() < *t1;
    for (std::size_t k = 1; ordered && k < values.size(); ++k) ordered = values[k - 1] < values[k];
    if (ordered) continue;
    sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < values.size(); ++k) {
      const FT t = (std::min)((std::max)(sorted[k], *t0), *t1);
      if (!(std::abs(to_double(t) - to_double(values[k])) <= tolerance))
        throw Invalid_argument("make_common_subdivision: the crossings along input edge " +
                               std::to_string(Delta_complex::edge(a).idx()) +
                               " are out of the order the arcs give them (the traces of the intrinsic edges "
                               "disagree)");
      t_input[piece[k]] = along[k] ? t : FT(1) - t;
    }
  }
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
