// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `--common-subdivision OUT.{off,ply,obj}` (of `delaunay` and `refine`): with
// this option the triangulation tracks integer coordinates and, after its
// command's work, its common subdivision with the input is written to OUT as
// a polygon mesh (3D positions on the input). The option itself is parsed in
// cli_common.h (parse_common_option, common_subdivision_format).

#ifndef INTRINSIC_CLI_COMMON_SUBDIVISION_OPTION_H
#define INTRINSIC_CLI_COMMON_SUBDIVISION_OPTION_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <exception>
#include <string>
#include <type_traits>

namespace {

struct Common_subdivision_summary {
  std::size_t vertices = 0, edges = 0, faces = 0;
};

// Builds the common subdivision of `tr` (built from `mesh`, in the unit of
// `scale`), writes it to the output `path` (through `outputs`) in the file's
// unit and adds its time to `time`.
template <class Tri, class Input_mesh>
Common_subdivision_summary write_common_subdivision(const Tri& tr, const Input_mesh& mesh, const Input_scale& scale,
                                                    const std::string& path, const Output_files& outputs,
                                                    Step_times& time) {
  Time_limit::set_phase("building the common subdivision");
  const auto t0 = Clock::now();
  const IT::Common_subdivision<Tri> sub =
      IT::make_common_subdivision(tr, IT::parameters::progress(Progress_display::listener()));
  const auto points = IT::common_subdivision_points(sub, mesh);
  Input_mesh out;
  IT::copy_common_subdivision(sub, points, out);
  scale_to_file(out, scale);
  time.add("common_subdivision", t0);
  const auto t1 = Clock::now();
  outputs.write(path, [&](const std::string& write_path) {
    if (!CGAL::IO::write_polygon_mesh(write_path, out, CGAL::parameters::stream_precision(17)))
      throw IT::Intrinsic_error("cannot write the common subdivision");
  });
  time.add("write_common_subdivision", t1);
  return {sub.number_of_vertices(), sub.number_of_edges(), sub.number_of_faces()};
}

// With integer coordinates and --common-subdivision: writes the subdivision;
// without (the policy has nothing to build it from), reports nothing.
template <class Tri, class Input_mesh>
Common_subdivision_summary write_common_subdivision_if_tracked(const Tri& tr, const Input_mesh& mesh,
                                                               const Input_scale& scale, const std::string& path,
                                                               const Output_files& outputs, Step_times& time) {
  // The exact kernel runs with integer coordinates without --common-subdivision too.
  if constexpr (!std::is_same_v<typename Tri::Correspondence_type, IT::No_correspondence>)
    return path.empty() ? Common_subdivision_summary{}
                        : write_common_subdivision(tr, mesh, scale, path, outputs, time);
  else
    return {};
}

// common_subdivision_vertices, _edges, _faces (with --common-subdivision).
inline void add_common_subdivision_keys(Json_object& j, const std::string& path, const Common_subdivision_summary& s) {
  if (!path.empty())
    j.num("common_subdivision_vertices", s.vertices)
        .num("common_subdivision_edges", s.edges)
        .num("common_subdivision_faces", s.faces);
}

} // namespace

#endif // INTRINSIC_CLI_COMMON_SUBDIVISION_OPTION_H
