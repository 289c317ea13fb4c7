// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic delaunay IN --common-subdivision OUT.{off,ply,obj}`: with this
// option the triangulation tracks integer coordinates and, after flipping,
// its common subdivision with the input is written to OUT as a polygon mesh
// (3D positions on the input). Included by intrinsic.cpp after its shared
// helpers (Usage_error, Json_object, Clock, ms_since), inside its anonymous
// namespace; the library headers below are included at its top.

#ifndef INTRINSIC_CLI_COMMON_SUBDIVISION_OPTION_H
#define INTRINSIC_CLI_COMMON_SUBDIVISION_OPTION_H

#include <CGAL/Intrinsic_triangulations/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Integer_coordinates.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

// The lower-case extension of a --common-subdivision path; a usage error unless off, ply or obj.
inline std::string common_subdivision_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".off" && ext != ".ply" && ext != ".obj")
    throw Usage_error("bad extension for '--common-subdivision' output '" + path + "' (expected .off, .ply or .obj)");
  return ext.substr(1);
}

struct Common_subdivision_summary {
  std::size_t vertices = 0, edges = 0, faces = 0;
};

// Builds the common subdivision of `tr` (built from `mesh`), writes it to
// `path` and adds its time to `time`.
template <class Tri, class Mesh>
Common_subdivision_summary write_common_subdivision(const Tri& tr, const Mesh& mesh, const std::string& path,
                                                    Json_object& time) {
  namespace IT = CGAL::Intrinsic_triangulations;
  const auto t0 = Clock::now();
  const IT::Common_subdivision<Tri> sub = IT::make_common_subdivision(tr);
  const auto points = IT::common_subdivision_points(sub, mesh);
  Mesh out;
  IT::copy_common_subdivision(sub, points, out);
  time.real("common_subdivision", ms_since(t0), 3);
  const auto t1 = Clock::now();
  bool ok = false;
  try {
    ok = CGAL::IO::write_polygon_mesh(path, out, CGAL::parameters::stream_precision(17));
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw IT::Intrinsic_error("cannot write the common subdivision to '" + path + "'");
  time.real("write_common_subdivision", ms_since(t1), 3);
  return {sub.number_of_vertices(), sub.number_of_edges(), sub.number_of_faces()};
}

#endif
