// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `--correspondence signposts|integer-coordinates` (of `delaunay` and
// `refine`): which correspondence policy the triangulation tracks. Without
// the option each command keeps its own default (integer coordinates when
// its outputs need them: `delaunay` with --common-subdivision, `refine`
// unless --no-correspondence); with it the named policy is tracked, and
// --common-subdivision and --out are built from it. The JSON key
// `correspondence` names the policy that ran: "integer_coordinates",
// "signposts" or "none".

#ifndef INTRINSIC_CLI_CORRESPONDENCE_OPTION_H
#define INTRINSIC_CLI_CORRESPONDENCE_OPTION_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Signposts.h>
#include <CGAL/Intrinsic_triangulations/IO/itri.h>

#include <string>
#include <string_view>
#include <type_traits>

namespace {

// Parses --correspondence into `o.correspondence`; returns false if `a` is another option.
inline bool parse_correspondence_option(std::string_view a, int& i, int argc, char** argv, Common_options& o) {
  if (!matches_option(a, "--correspondence")) return false;
  const std::string v = option_value(a, "--correspondence", i, argc, argv);
  if (v != "signposts" && v != "integer-coordinates")
    throw Usage_error("unknown correspondence '" + v + "' (expected integer-coordinates or signposts)");
  o.correspondence = v;
  return true;
}

// The combinations that cannot run, as usage errors (after every option is parsed).
inline void check_correspondence_option(const Common_options& o, bool no_correspondence) {
  if (o.correspondence.empty()) return;
  if (no_correspondence) throw Usage_error("'--correspondence' and '--no-correspondence' exclude each other");
  // The exact kernel bounds the nesting of its lengths by measuring flips on the input, which only the
  // integer coordinates can.
  if (o.correspondence == "signposts" && o.kernel == "exact")
    throw Usage_error("'--correspondence signposts' runs with '--kernel filtered' or '--kernel double'");
}

// The value of the JSON key `correspondence`.
template <class Correspondence>
constexpr const char* correspondence_name() {
  if constexpr (std::is_same_v<Correspondence, IT::No_correspondence>) return "none";
  else if constexpr (requires(const Correspondence& c) { c.angle(IT::Halfedge_index()); }) return "signposts";
  else return "integer_coordinates";
}

// `correspondence` (with --correspondence; `refine` always writes it).
template <class Correspondence>
void add_correspondence_key(Json_object& j, const Common_options& o) {
  if (!o.correspondence.empty()) j.str("correspondence", correspondence_name<Correspondence>());
}

// Calls `run.template operator()<Traits, Correspondence>()` with the policy of --correspondence, or, without
// it, through `otherwise(run)` (the command's own dispatch).
template <class Run, class Otherwise>
std::string dispatch_correspondence(const Common_options& o, Run&& run, Otherwise&& otherwise) {
  if (o.correspondence.empty()) return otherwise(run);
  const bool signposts = o.correspondence == "signposts";
  return dispatch_traits(o, [&]<class Traits>() -> std::string {
    if (!signposts) return run.template operator()<Traits, IT::Integer_coordinates<Traits>>();
    if constexpr (Traits::has_exact_constructions)
      throw Usage_error("'--correspondence signposts' runs with '--kernel filtered' or '--kernel double'");
    else
      return run.template operator()<Traits, IT::Signposts<Traits>>();
  });
}

// With signposts, the .itri records of the inserted vertices are their locations (the writer takes
// them from a policy with normal coordinates only).
template <class Tri>
void add_signpost_locations(const Tri& tr, IT::IO::Itri_write_options& wo) {
  if constexpr (requires { tr.correspondence().angle(IT::Halfedge_index()); }) {
    wo.inserted_vertex_location = [&tr, &wo](IT::Vertex_index v) {
      return IT::IO::internal::itri::record_of_location(
          tr.correspondence().input(), tr.correspondence().vertex_location(v), wo.input_vertex_to_file_vertex,
          wo.input_face_first_vertex, [](const auto& x) { return Tri::Traits_type::to_double(x); });
    };
  }
}

} // namespace

#endif // INTRINSIC_CLI_CORRESPONDENCE_OPTION_H
