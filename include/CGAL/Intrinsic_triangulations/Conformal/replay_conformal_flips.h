// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_REPLAY_CONFORMAL_FLIPS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_REPLAY_CONFORMAL_FLIPS_H

/// \file Conformal/replay_conformal_flips.h
/// The Ptolemy flips of a conformal map replayed on the integer coordinates
/// of its input, so that they describe the final triangulation over the input.

#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/Penner_coordinates.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsConformal
/// What `replay_conformal_flips()` measured.
struct Conformal_replay_report {
  std::size_t flips = 0;               ///< flips replayed
  double max_log_length_deviation = 0; ///< max |replayed - final| of the per-edge log lengths without scale factors
};

/// \ingroup PkgIntrinsicTriangulationsConformal
///
/// Replays the Ptolemy flips `flips` of a conformal map (in order, as the
/// solver made them on its input) on `t`, an intrinsic triangulation with
/// integer coordinates built from that input and not modified since, so that
/// its normal coordinates and roundabouts describe the final triangulation
/// `final_triangulation` over the input; then gives `t` the final lengths
/// `exp(final_triangulation.current_log_length(h))` (the conformal metric,
/// scale factors included).
///
/// The flips are combinatorial (the integer coordinates' update); the lengths
/// written during the replay are the Penner lengths without scale factors,
/// recomputed by Ptolemy's relation. Afterwards the metric of `t` is not the
/// input's: `Integer_coordinates::trace()` and `length_on_input()` measure
/// Euclidean straight lines over the input and do not give the conformal
/// correspondence; use `make_conformal_common_subdivision()`.
///
/// \throws Invalid_argument if `t` is not its own input, if a flip cannot be
///         replayed (a border edge, a vertex of degree one, an edge that does
///         not exist), or if the replayed connectivity differs from
///         `final_triangulation.complex()` (the flips are not the ones that
///         produced it from this input).
template <class Traits, class Real>
Conformal_replay_report replay_conformal_flips(Intrinsic_triangulation<Traits, Integer_coordinates<Traits>>& t,
                                               std::span<const Edge_index> flips,
                                               const internal::Penner_triangulation<Real>& final_triangulation) {
  using FT = typename Traits::FT;
  const auto& corr = t.correspondence();
  const Delta_complex& dc = t.complex();
  if (dc.edge_capacity() != corr.input().edge_capacity())
    throw Invalid_argument("replay_conformal_flips: the triangulation has been modified since it was built; build "
                           "it from the conformal map's input and pass it unchanged");
  for (const Edge_index e : dc.edges())
    if (corr.shared_input_edge(e) != e)
      throw Invalid_argument("replay_conformal_flips: edge " + std::to_string(e.idx()) +
                             " is not its input edge; build the triangulation from the input and pass it unchanged");
  std::vector<double> log_length;
  log_length.reserve(dc.edge_capacity());
  for (size_type e = 0; e < dc.edge_capacity(); ++e) log_length.push_back(std::log(Traits::to_double(t.lengths()[e])));
  internal::Penner_triangulation<double> penner(dc, std::move(log_length));
  Conformal_replay_report report;
  for (const Edge_index e : flips) {
    // The message is made for a bad flip only, not once per flip.
    const auto which = [&] {
      return "replay_conformal_flips: flip " + std::to_string(report.flips) + " (edge " + std::to_string(e.idx()) +
             ")";
    };
    if (!e.is_valid() || e.idx() >= dc.edge_capacity() || dc.is_removed(e))
      throw Invalid_argument(which() + " names no edge; pass the solver's flips of this input, in order");
    if (t.is_boundary(e) || !dc.is_flippable(e))
      throw Invalid_argument(which() + " cannot be flipped (border edge or degree-one vertex); pass the solver's "
                             "flips of this input, in order");
    penner.Ptolemy_flip(e);
    internal::Core_access::flip_with_length(t, e, FT(std::exp(penner.log_lengths()[e.idx()])));
    ++report.flips;
  }
  const Delta_complex& fin = final_triangulation.complex();
  bool same = fin.halfedge_capacity() == dc.halfedge_capacity();
  for (size_type h = 0; same && h < dc.halfedge_capacity(); ++h) {
    const Halfedge_index x(h);
    same = dc.is_removed(x) == fin.is_removed(x) &&
           (dc.is_removed(x) || (dc.next(x) == fin.next(x) && dc.target(x) == fin.target(x)));
  }
  if (!same)
    throw Invalid_argument("replay_conformal_flips: after the flips the connectivity differs from the final "
                           "triangulation's; pass the flips that produced it, from this input");
  std::vector<FT> final_length;
  final_length.reserve(dc.edge_capacity());
  for (size_type e = 0; e < dc.edge_capacity(); ++e) {
    const Halfedge_index h = Delta_complex::halfedge(Edge_index(e));
    if (dc.is_removed(Edge_index(e))) {
      final_length.push_back(t.lengths()[e]);
      continue;
    }
    using std::abs;
    const double d = abs(double(final_triangulation.log_lengths()[e]) - penner.log_lengths()[e]);
    report.max_log_length_deviation = std::max(report.max_log_length_deviation, d);
    using std::exp;
    final_length.push_back(FT(double(exp(final_triangulation.current_log_length(h)))));
  }
  internal::Core_access::assign_lengths(t, final_length);
  return report;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_INTRINSIC_TRIANGULATIONS_CONFORMAL_REPLAY_CONFORMAL_FLIPS_H
