// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Where the vertices of a result lie on the input, as the CLI writes it
// (doc/itri_format.md, version 2; doc/cli.md):
//   - `--out OUT.itri` records every vertex's location with file vertex
//     numbers and, for `v F`, the barycentric coordinates in the order the
//     file lists the face's vertices;
//   - `--write-input OUT.off` (delaunay, refine, simplify) writes the mesh
//     those locations refer to, which differs from the file when the reader
//     triangulated or repaired its faces (JSON `locations_refer_to`);
//   - `--no-correspondence` (refine, simplify) turns the tracking off.

#ifndef INTRINSIC_CLI_LOCATION_OPTIONS_H
#define INTRINSIC_CLI_LOCATION_OPTIONS_H

#include "cli_common.h"
#include "correspondence_option.h"
#include "input_scale.h"
#include "output_files.h"

#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>
#include <CGAL/Intrinsic_triangulations/IO/itri.h>

#include <charconv>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

// The options of this header a command was given.
struct Location_options {
  std::string write_input;         // --write-input: path of the reference mesh (.off)
  bool no_correspondence = false;  // --no-correspondence
};

// Parses --write-input (and, if `tracking_option`, --no-correspondence) into
// `o`; returns false if `a` is neither.
inline bool parse_location_option(std::string_view a, int& i, int argc, char** argv, Location_options& o,
                                  bool tracking_option) {
  if (matches_option(a, "--write-input")) {
    o.write_input = option_value(a, "--write-input", i, argc, argv);
    std::string ext = std::filesystem::path(o.write_input).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".off")
      throw Usage_error("bad extension for '--write-input' output '" + o.write_input + "' (expected .off)");
    return true;
  }
  if (tracking_option && a == "--no-correspondence") {
    o.no_correspondence = true;
    return true;
  }
  return false;
}

// A usage error if --no-correspondence is combined with `flag` given as `value`
// (an output or kernel that needs the locations).
inline void refuse_without_correspondence(const Location_options& o, std::string_view flag, bool given,
                                          std::string_view why) {
  if (o.no_correspondence && given)
    throw Usage_error("'--no-correspondence' cannot be combined with '" + std::string(flag) + "' (" +
                      std::string(why) + ")");
}

// Whether the faces the triangulation was built from are the file's, one for
// one and with their corners as listed (then `v F f` names file face `f`):
// only vertex renumbering (isolated vertices, merged duplicate points,
// non-manifold vertex copies) happened, which the file vertex numbers of the
// records undo.
inline bool locations_refer_to_file(const IT::Read_report& r) {
  return r.triangulated_polygons == 0 && r.simplified_polygons == 0 && r.split_pinched_polygons == 0 &&
         r.removed_degenerate_polygons == 0 && r.removed_duplicate_polygons == 0 && r.non_manifold_edges == 0 &&
         r.reoriented_polygons == 0 && r.face_to_file_face.size() == r.file_faces;
}

// Writes `tr` (built from `in.mesh`) to `path` in the .itri format with every
// location it knows, in file vertex numbers and the file's face corner order,
// and the file's lengths (timed as `write`).
template <class Tri>
void write_itri_with_locations(const Tri& tr, const std::string& path, const Loaded_input& in, Step_times& time) {
  const auto t0 = Clock::now();
  const std::vector<std::size_t> first = IT::IO::file_order_first_vertices(in.mesh);
  IT::IO::Itri_write_options wo;
  wo.input_vertex_to_file_vertex = in.report.vertex_to_file_vertex;
  wo.input_face_first_vertex = first;
  wo.length_exponent = in.scale.exponent;
  add_signpost_locations(tr, wo);
  IT::IO::write_itri(path, tr, wo);
  time.add("write", t0);
}

inline void append_coordinate(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest text that reads back as x
  out.append(buf, r.ptr);
}

// Writes the mesh the locations of `write_itri_with_locations` refer to as
// OFF: vertex k is file vertex k (at the file's coordinates; a file vertex the
// reader dropped, isolated or merged into an earlier duplicate, is written at
// the origin: no location names it), face f is the triangle f the
// triangulation was built from, its corners from the file's first one.
inline void write_reference_mesh(const std::string& path, const Loaded_input& in) {
  const IT::Read_report& rep = in.report;
  std::size_t n = rep.file_vertices;
  for (const std::size_t k : rep.vertex_to_file_vertex) n = std::max(n, k + 1);
  std::vector<Mesh::Point> points(n, Mesh::Point(0, 0, 0));
  for (const auto v : in.mesh.vertices())
    points[rep.vertex_to_file_vertex.empty() ? std::size_t(v.idx()) : rep.vertex_to_file_vertex[v.idx()]] =
        scaled_point(in.mesh.point(v), in.scale.exponent);
  std::string buf = "OFF\n# the input mesh the .itri locations refer to (intrinsic --write-input)\n";
  buf += std::to_string(n) + " " + std::to_string(in.mesh.number_of_faces()) + " 0\n";
  for (const auto& p : points) {
    append_coordinate(buf, p.x());
    buf += ' ';
    append_coordinate(buf, p.y());
    buf += ' ';
    append_coordinate(buf, p.z());
    buf += '\n';
  }
  const auto file_vertex = [&](Mesh::Vertex_index v) {
    return rep.vertex_to_file_vertex.empty() ? std::size_t(v.idx()) : rep.vertex_to_file_vertex[v.idx()];
  };
  for (const auto f : in.mesh.faces()) {
    const auto h = in.mesh.halfedge(f);  // ends at the file's first corner (file_order_first_vertices)
    buf += "3 " + std::to_string(file_vertex(in.mesh.target(h))) + " " +
           std::to_string(file_vertex(in.mesh.target(in.mesh.next(h)))) + " " +
           std::to_string(file_vertex(in.mesh.source(h))) + "\n";
  }
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if (!os) throw IT::Intrinsic_error("cannot open '" + path + "' for writing");
  os << buf;
  os.flush();
  if (!os) throw IT::Intrinsic_error("cannot write '" + path + "'");
}

// With --write-input: writes the reference mesh (timed as `write_input`).
inline void write_reference_mesh_if_asked(const Location_options& o, const Output_files& outputs,
                                          const Loaded_input& in, Step_times& time) {
  if (o.write_input.empty()) return;
  const auto t0 = Clock::now();
  outputs.write(o.write_input, [&](const std::string& path) { write_reference_mesh(path, in); });
  time.add("write_input", t0);
}

// locations_refer_to ("file" or "input": the mesh --write-input writes) with
// --out or --write-input; input_written with --write-input.
inline void add_location_keys(Json_object& j, const std::string& out, const Location_options& o,
                              const IT::Read_report& report) {
  if (!out.empty() || !o.write_input.empty())
    j.str("locations_refer_to", locations_refer_to_file(report) ? "file" : "input");
  if (!o.write_input.empty()) j.str("input_written", o.write_input);
}

// Like dispatch_kernel, but the correspondence is the integer coordinates
// unless `tracked` is false (the exact kernel always takes them).
template <class Run>
std::string dispatch_kernel_tracking(const Common_options& o, bool tracked, Run&& run) {
  return dispatch_traits(o, [&]<class Traits>() {
    if constexpr (Traits::has_exact_constructions) return run.template operator()<Traits, IT::Integer_coordinates<Traits>>();
    else
      return tracked ? run.template operator()<Traits, IT::Integer_coordinates<Traits>>()
                     : run.template operator()<Traits, IT::No_correspondence>();
  });
}

} // namespace

#endif // INTRINSIC_CLI_LOCATION_OPTIONS_H
