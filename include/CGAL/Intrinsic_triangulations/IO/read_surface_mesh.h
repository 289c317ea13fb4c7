// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_SURFACE_MESH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_SURFACE_MESH_H

/// \file read_surface_mesh.h
/// Robust reading of OFF / OBJ / PLY / STL files into a triangle surface mesh.
///
/// The file is read as a polygon soup: OFF, OBJ and PLY with CGAL's readers
/// (`CGAL::IO::read_OFF()`, `read_OBJ()`, `read_PLY()`, plus the PLY triangle
/// strips they skip), STL by a reader of the package (strict ASCII grammar).
/// Before CGAL's reader runs, OFF and OBJ text is checked by a light-weight
/// scanner that mirrors CGAL's parsing rules, so that every malformed input is
/// reported by a typed exception naming the file, the line and the problem
/// (and so that CGAL's reader is never run on input it would handle by
/// undefined behaviour, e.g. a face declaring 10^12 vertices). Then:
///
/// 1. the soup is validated (indices in range, at least 3 vertices per face,
///    finite coordinates);
/// 2. if it is not directly a consistently oriented manifold polygon mesh
///    (`CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()`), it is
///    repaired with CGAL's polygon-soup repair steps (the steps of
///    `CGAL::Polygon_mesh_processing::repair_polygon_soup()`: merge duplicate
///    points, simplify and split polygons, remove degenerate and duplicate
///    polygons) and `CGAL::Polygon_mesh_processing::orient_polygon_soup()`
///    (consistent orientation, duplication of vertices at non-manifold edges
///    and vertices), or, with `Read_options::repair == false`, rejected;
/// 3. vertices used by no face are dropped;
/// 4. faces with more than 3 vertices are triangulated deterministically by ear
///    clipping in the plane of the polygon (exact 2D orientation predicates,
///    shortest admissible diagonal first, never duplicating an existing edge);
/// 5. the triangle mesh is built vertex by vertex and face by face in soup order
///    and validated (`CGAL::is_valid_polygon_mesh()`, triangles only, finite
///    coordinates, no zero-length edge).
///
/// The correspondence between output and file elements is reported in
/// `Read_report::vertex_to_file_vertex` and `Read_report::face_to_file_face`.

// The steps of the reading live in IO/internal/ (not part of the manual):
//   file_format_checks.h     OFF / OBJ / PLY pre-validation (text_scanning.h, read_errors.h)
//   stl_reading.h            STL, ASCII and binary (not CGAL's reader)
//   ply_triangle_strips.h    PLY triangle strips, which CGAL's reader skips
//   soup.h                   the soup passed between the steps, with file origins
//   soup_repair.h            order-keeping repair and orientation, diagnosis without repair
//   polygon_triangulation.h  triangulation of the faces with more than 3 vertices
//   soup_to_mesh.h           the halfedge structure, in time linear in the soup
// This header holds the public types, file reading, mesh building and the driver.

#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/file_format_checks.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/ply_triangle_strips.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/polygon_triangulation.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/read_errors.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup_repair.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/soup_to_mesh.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/stl_reading.h>
#include <CGAL/Intrinsic_triangulations/IO/internal/text_scanning.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <fstream>
#include <ios>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {

/// \ingroup PkgIntrinsicTriangulationsIO
/// Options of `read_surface_mesh()`.
struct Read_options {
  /// If `true` (default), a soup that is not directly a consistently oriented
  /// manifold polygon mesh is repaired (duplicate points merged, degenerate and
  /// duplicate faces removed, orientation made consistent, vertices duplicated
  /// at non-manifold edges and vertices). If `false`, such a file is rejected
  /// with `Invalid_connectivity` naming the first problem found.
  bool repair = true;
  /// If `false`, a repair that would have to split a non-manifold vertex
  /// (including the vertex splits needed to separate the faces around a
  /// non-manifold edge) throws `Invalid_connectivity` instead.
  bool allow_non_manifold_vertex_split = true;
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// What `read_surface_mesh()` read and what it had to change.
///
/// Vertex and face numbers of the output refer to the iteration order of
/// `vertices(mesh)` and `faces(mesh)`; for `CGAL::Surface_mesh` this is the
/// index order. File vertex and face numbers are 0-based, in file order
/// (for STL, whose facets carry no shared vertices, file vertex `i` is the
/// `i`-th distinct point in order of first appearance, as numbered by CGAL's
/// STL reader).
struct Read_report {
  std::string path;    ///< the file that was read
  std::string format;  ///< lower-case extension: "off", "obj", "ply" or "stl"

  std::size_t file_vertices = 0;      ///< number of vertices (points) in the file
  std::size_t file_faces = 0;         ///< number of faces (polygons) in the file
  std::size_t file_polygons = 0;      ///< file faces with more than 3 vertices

  /// `true` if the soup was not directly a valid oriented manifold polygon mesh
  /// and CGAL's repair (and, if needed, orientation) steps were run.
  bool repaired = false;
  std::size_t merged_duplicate_points = 0;      ///< points merged into an identical earlier point
  std::size_t simplified_polygons = 0;          ///< polygons from which consecutive repeated vertices were removed
  std::size_t split_pinched_polygons = 0;       ///< extra polygons created by splitting pinched polygons
  std::size_t removed_degenerate_polygons = 0;  ///< polygons removed because fewer than 3 distinct vertices were left
  std::size_t removed_duplicate_polygons = 0;   ///< polygons removed because another polygon has the same vertices
  std::size_t non_manifold_edges = 0;           ///< edges shared by more than two faces (found during orientation)
  std::size_t reoriented_polygons = 0;          ///< polygons whose orientation was reversed
  std::size_t non_manifold_vertices = 0;        ///< vertices whose incident faces form more than one fan
  std::size_t duplicated_vertices = 0;          ///< vertex copies created by the orientation step
  std::size_t removed_isolated_vertices = 0;    ///< file vertices used by no face (always dropped)

  std::size_t triangulated_polygons = 0;   ///< faces with more than 3 vertices that were triangulated
  /// Polygons for which, at some step of the ear clipping, no strictly convex
  /// empty ear existed (degenerate, non-planar or self-overlapping polygons);
  /// they still get a valid combinatorial triangulation.
  std::size_t degenerate_polygon_triangulations = 0;

  /// Output triangles whose three corners are exactly collinear (evaluated with
  /// the exact `collinear` predicate of the mesh kernel). Informational only:
  /// such triangles are legal input for an intrinsic triangulation (they violate
  /// the strict triangle inequality, see mollification).
  std::size_t degenerate_triangles = 0;

  /// `vertex_to_file_vertex[k]` is the file vertex of output vertex `k`. If the
  /// file needed no repair and has no isolated vertex, this is the identity.
  /// Merged duplicates map to the first file vertex at that position; vertex
  /// copies created for non-manifoldness map to the vertex they copy.
  std::vector<std::size_t> vertex_to_file_vertex;
  /// `face_to_file_face[k]` is the file face output triangle `k` comes from.
  /// It is non-decreasing: output triangles follow file face order, and the
  /// triangles of a triangulated polygon are consecutive.
  std::vector<std::size_t> face_to_file_face;

  /// Wall-clock milliseconds of the steps of the reading.
  struct Phase_times {
    double read = 0;    ///< the file's bytes into memory
    double parse = 0;   ///< the format's checks and the polygon soup (one pass for ASCII OFF)
    double checks = 0;  ///< indices, finite points, and whether the soup is an oriented manifold mesh
    double repair = 0;  ///< repair, isolated vertices and the triangulation of polygons (0 when not needed)
    double build = 0;   ///< the halfedge structure and its validation
  };
  /// How long each step of the reading took.
  Phase_times time_ms;

  /// Returns `true` if anything at all was changed with respect to the file
  /// (repair, isolated vertex removal or polygon triangulation).
  bool changed() const {
    return repaired || removed_isolated_vertices > 0 || triangulated_polygons > 0;
  }

  /// A one-line human-readable summary of the changes, e.g.
  /// `"merged 3 duplicate points, reoriented 12 polygons"`; `"none"` if nothing changed.
  std::string summary() const {
    std::ostringstream os;
    bool first = true;
    auto item = [&](std::size_t n, const char* what) {
      if (n == 0) return;
      os << (first ? "" : ", ") << what << ' ' << n;
      first = false;
    };
    item(merged_duplicate_points, "merged duplicate points:");
    item(simplified_polygons, "simplified polygons:");
    item(split_pinched_polygons, "split pinched polygons:");
    item(removed_degenerate_polygons, "removed degenerate polygons:");
    item(removed_duplicate_polygons, "removed duplicate polygons:");
    item(non_manifold_edges, "non-manifold edges:");
    item(reoriented_polygons, "reoriented polygons:");
    item(non_manifold_vertices, "non-manifold vertices:");
    item(duplicated_vertices, "duplicated vertices:");
    item(removed_isolated_vertices, "removed isolated vertices:");
    item(triangulated_polygons, "triangulated polygons:");
    item(degenerate_polygon_triangulations, "degenerate polygon triangulations:");
    if (first) os << "none";
    return os.str();
  }
};

/// \ingroup PkgIntrinsicTriangulationsIO
/// The default output mesh type of the convenience function `load_surface_mesh()`.
using Input_mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

namespace internal {

inline std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// ---------------------------------------------------------------------------
// Reading the soup

// Refuses what is not a regular file before opening it: a FIFO would block the
// read, a character device would never end, a directory has no content.
inline void check_input_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels)
    fail<Input_error>(path, "too many levels of symbolic links (a symbolic link loop?)");
  if (st.type() == fs::file_type::not_found) {
    std::error_code ec_link;
    if (fs::is_symlink(fs::symlink_status(path, ec_link)))
      fail<Input_error>(path, "no such file (a symbolic link to a missing file)");
    fail<Input_error>(path, "no such file");
  }
  if (ec) fail<Input_error>(path, "cannot access the file: " + ec.message());
  switch (st.type()) {
    case fs::file_type::regular: return;
    case fs::file_type::directory: fail<Input_error>(path, "is a directory, not a file");
    case fs::file_type::character: fail<Input_error>(path, "is not a regular file (a character device)");
    case fs::file_type::block: fail<Input_error>(path, "is not a regular file (a block device)");
    case fs::file_type::fifo: fail<Input_error>(path, "is not a regular file (a FIFO)");
    case fs::file_type::socket: fail<Input_error>(path, "is not a regular file (a socket)");
    default: fail<Input_error>(path, "is not a regular file");
  }
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail<Input_error>(path, "cannot open the file for reading");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) fail<Input_error>(path, "cannot determine the size of the file");
  data.resize(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(&data[0], size)) fail<Input_error>(path, "error while reading the file");
  return data;
}

// CGAL's reader of the format, on the bytes read once (so that it parses what
// was checked, and the file is opened once).
inline bool read_soup_with_CGAL(const std::string& ext, const std::string& data, Soup& soup) {
  std::istringstream is(data, std::ios::in | std::ios::binary);
  const auto np = CGAL::parameters::verbose(false);
  if (ext == "off") return ::CGAL::IO::read_OFF(is, soup.points, soup.polygons, np);
  if (ext == "ply") return ::CGAL::IO::read_PLY(is, soup.points, soup.polygons, np);
  // OBJ: CGAL skips the rest of a face's "v/vt/vn" token up to a space, so a tab
  // would hide the indices after it; tabs are whitespace in OBJ.
  std::string spaced = data;
  std::replace(spaced.begin(), spaced.end(), '\t', ' ');
  std::istringstream obj(spaced);
  return ::CGAL::IO::read_OBJ(obj, soup.points, soup.polygons, np);
}

using Read_clock = std::chrono::steady_clock;
inline double ms_between(Read_clock::time_point a, Read_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

inline void read_soup(const std::string& path, Soup& soup, Read_report& rep) {
  const Read_clock::time_point t0 = Read_clock::now();
  check_input_file(path);
  const std::string ext = lower_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    fail<Input_error>(path, ext.empty() ? "the file name has no extension (expected .off, .obj, .ply or .stl)"
                                        : "unknown file extension '." + ext + "' (expected .off, .obj, .ply or .stl)");
  rep.format = ext;
  const std::string data = read_file(path);
  if (data.empty()) fail<Input_error>(path, "the file is empty");
  if (only_whitespace(data.data(), data.data() + data.size()))
    fail<Input_error>(path, "the file is empty (whitespace only)");

  const Read_clock::time_point t1 = Read_clock::now();
  rep.time_ms.read = ms_between(t0, t1);

  Ply_layout ply;
  bool parsed = false;
  if (ext == "off") parsed = validate_off(path, data, &soup);
  else if (ext == "obj") validate_obj(path, data);
  else if (ext == "ply") ply = validate_ply(path, data);

  if (ext == "stl") {
    read_stl(path, data, soup);
  } else if (!parsed) {
    bool ok = false;
    std::string failure;
    try {
      ok = read_soup_with_CGAL(ext, data, soup);
    } catch (const std::bad_alloc&) {
      failure = " (out of memory: the sizes declared in the file are not plausible)";
    } catch (const std::length_error&) {
      failure = " (the sizes declared in the file are not plausible)";
    } catch (const std::exception& ex) {
      failure = std::string(" (") + ex.what() + ")";
    }
    if (!ok) {
      if (ext == "ply") {
        const std::size_t h = data.find("end_header");
        if (has_non_finite_token(data, h == std::string::npos ? data.size() : h))
          fail<Invalid_geometry>(path, "the file contains a non-finite coordinate (nan or inf)");
      }
      fail<Input_error>(path, "CGAL's " + ext + " reader could not parse the file: it is malformed, "
                                   "truncated or not a " + ext + " file" + failure);
    }
    if (ext == "ply") append_ply_triangle_strips(path, data, ply, soup);
  }
  rep.file_vertices = soup.points.size();
  rep.file_faces = soup.polygons.size();
  soup.point_origin.resize(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) soup.point_origin[i] = i;
  soup.polygon_origin.resize(soup.polygons.size());
  for (std::size_t i = 0; i < soup.polygons.size(); ++i) soup.polygon_origin[i] = i;
  for (const Soup_polygon& poly : soup.polygons)
    if (poly.size() > 3) ++rep.file_polygons;
  rep.time_ms.parse = ms_between(t1, Read_clock::now());
}

template <class Point, bool same = std::is_same<Point, Soup_point>::value>
struct Point_converter {
  const Point& operator()(const Soup_point& p) const { return p; }
};
template <class Point>
struct Point_converter<Point, false> {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  CGAL::Cartesian_converter<Soup_kernel, K> conv;
  Point operator()(const Soup_point& p) const { return conv(p); }
};

// `checked`: the corners of `soup` if it passed is_oriented_manifold_soup() unchanged.
template <class Mesh>
void build_mesh(const std::string& path, const Soup& soup, Mesh& out, Read_report& rep,
                const Soup_corners* checked = nullptr) {
  using GT = boost::graph_traits<Mesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using VPM = typename boost::property_map<Mesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;

  CGAL::clear(out);
  reserve(out, static_cast<typename GT::vertices_size_type>(soup.points.size()),
          static_cast<typename GT::edges_size_type>(soup.points.size() + soup.polygons.size()),
          static_cast<typename GT::faces_size_type>(soup.polygons.size()));
  VPM vpm = get(CGAL::vertex_point, out);
  Point_converter<Point> convert;

  auto vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), out);
  auto findex = get(CGAL::dynamic_face_property_t<std::size_t>(), out);

  std::vector<vertex_descriptor> vds;
  vds.reserve(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const vertex_descriptor v = add_vertex(out);
    put(vpm, v, convert(soup.points[i]));
    put(vindex, v, i);
    vds.push_back(v);
  }
  const std::vector<face_descriptor> fds = add_soup_faces(path, soup, vds, out, checked);
  for (std::size_t f = 0; f < fds.size(); ++f) put(findex, fds[f], f);

  // -- validation
  if (num_faces(out) == 0) fail<Invalid_connectivity>(path, "the mesh has no face");
  if (!CGAL::is_valid_polygon_mesh(out))
    fail<Invalid_connectivity>(path, "the resulting mesh is not a valid polygon mesh");
  if (!CGAL::is_triangle_mesh(out))
    fail<Invalid_connectivity>(path, "the resulting mesh has non-triangular faces");

  // vertex and face correspondence in iteration order
  rep.vertex_to_file_vertex.clear();
  rep.vertex_to_file_vertex.reserve(num_vertices(out));
  for (vertex_descriptor v : vertices(out)) {
    const Point& p = get(vpm, v);
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
        !std::isfinite(CGAL::to_double(p.z())))
      fail<Invalid_geometry>(path, "vertex " + std::to_string(soup.point_origin[get(vindex, v)]) +
                                       " has a non-finite coordinate");
    rep.vertex_to_file_vertex.push_back(soup.point_origin[get(vindex, v)]);
  }
  // iteration position of every vertex, for messages
  std::vector<std::size_t> position(soup.points.size());
  {
    std::size_t k = 0;
    for (vertex_descriptor v : vertices(out)) position[get(vindex, v)] = k++;
  }
  for (auto e : edges(out)) {
    const halfedge_descriptor h = halfedge(e, out);
    const vertex_descriptor a = source(h, out), c = target(h, out);
    if (get(vpm, a) == get(vpm, c)) {
      std::size_t ia = position[get(vindex, a)], ic = position[get(vindex, c)];
      std::size_t fa = soup.point_origin[get(vindex, a)], fc = soup.point_origin[get(vindex, c)];
      if (ia > ic) { std::swap(ia, ic); std::swap(fa, fc); }
      std::ostringstream os;
      os.precision(17);
      os << "zero-length edge between vertices " << ia << " and " << ic << " (file vertices " << fa
         << " and " << fc << ", both at " << get(vpm, a) << ")";
      fail<Invalid_geometry>(path, os.str());
    }
  }
  rep.face_to_file_face.clear();
  rep.face_to_file_face.reserve(num_faces(out));
  rep.degenerate_triangles = 0;
  const typename K::Collinear_3 collinear = K().collinear_3_object();
  for (face_descriptor fd : faces(out)) {
    rep.face_to_file_face.push_back(soup.polygon_origin[get(findex, fd)]);
    const halfedge_descriptor h = halfedge(fd, out);
    if (collinear(get(vpm, source(h, out)), get(vpm, target(h, out)), get(vpm, target(next(h, out), out))))
      ++rep.degenerate_triangles;
  }
}

// Copies the counts of the internal steps into the report.
inline void record(const Repair_counts& c, Read_report& rep) {
  rep.repaired = true;
  rep.merged_duplicate_points = c.merged_duplicate_points;
  rep.simplified_polygons = c.simplified_polygons;
  rep.split_pinched_polygons = c.split_pinched_polygons;
  rep.removed_degenerate_polygons = c.removed_degenerate_polygons;
  rep.removed_duplicate_polygons = c.removed_duplicate_polygons;
  rep.non_manifold_edges = c.non_manifold_edges;
  rep.reoriented_polygons = c.reoriented_polygons;
  rep.non_manifold_vertices = c.non_manifold_vertices;
  rep.duplicated_vertices = c.duplicated_vertices;
}

inline void record(const Triangulation_counts& c, Read_report& rep) {
  rep.triangulated_polygons = c.triangulated_polygons;
  rep.degenerate_polygon_triangulations = c.degenerate_polygon_triangulations;
}

}  // namespace internal

/// \ingroup PkgIntrinsicTriangulationsIO
/// Reads an OFF, OBJ, PLY or STL file (format chosen by the case-insensitive
/// extension) into the triangle mesh `out`, which is cleared first.
///
/// \tparam Mesh a model of `MutableFaceGraph` with an internal vertex point
///         property map (`CGAL::vertex_point_t`) whose point type is a CGAL
///         kernel `Point_3`; default use is `CGAL::Surface_mesh<CGAL::Epick::Point_3>`.
///
/// Input order is kept: if the file needed no repair and has no isolated
/// vertex, output vertex `i` is file vertex `i`; output triangles follow the
/// file face order, a polygonal file face being replaced by its consecutive
/// triangles. `Read_report::vertex_to_file_vertex` and
/// `Read_report::face_to_file_face` give the correspondence in all cases.
///
/// Geometry is never repaired: a zero-length edge of a file whose connectivity
/// is valid is an error. (When the connectivity has to be repaired, duplicate
/// points are merged first, so zero-length edges disappear with the degenerate
/// faces containing them.)
///
/// \throws Input_error missing or unreadable file, unknown extension, empty,
///         truncated or malformed content, no face.
/// \throws Invalid_geometry non-finite coordinate, zero-length edge.
/// \throws Invalid_connectivity face with fewer than 3 vertices, vertex index
///         out of range, and, if `opts.repair` is `false`, any problem needing a
///         repair (degenerate or duplicate face, non-manifold edge, inconsistent
///         orientation, non-manifold vertex); also a repair forbidden by
///         `opts.allow_non_manifold_vertex_split`, or one that failed.
///
/// All messages name the file and the problem. On exception, `out` is left in
/// an unspecified (but valid) state.
template <class Mesh>
Read_report read_surface_mesh(const std::string& path, Mesh& out, const Read_options& opts = {}) {
  Read_report rep;
  rep.path = path;
  internal::Soup soup;
  internal::read_soup(path, soup, rep);
  using internal::ms_between;
  const internal::Read_clock::time_point t0 = internal::Read_clock::now();
  internal::validate_soup(path, soup);
  std::optional<internal::Soup_corners> corners(std::in_place, soup.polygons);
  const bool mesh_as_is = internal::is_oriented_manifold_soup(soup.polygons, *corners);
  const internal::Read_clock::time_point t1 = internal::Read_clock::now();
  rep.time_ms.checks = ms_between(t0, t1);
  if (!mesh_as_is) {
    corners.reset();
    if (!opts.repair) internal::diagnose_connectivity(path, soup);
    internal::record(internal::repair_soup(path, soup, opts.allow_non_manifold_vertex_split), rep);
  }
  rep.removed_isolated_vertices = internal::remove_isolated_points(soup);
  internal::record(internal::triangulate_soup(path, soup), rep);
  if (rep.removed_isolated_vertices > 0 || rep.triangulated_polygons > 0) corners.reset();  // other polygons now
  const internal::Read_clock::time_point t2 = internal::Read_clock::now();
  rep.time_ms.repair = ms_between(t1, t2);
  internal::build_mesh(path, soup, out, rep, corners ? &*corners : nullptr);
  rep.time_ms.build = ms_between(t2, internal::Read_clock::now());
  return rep;
}

}  // namespace IO

using IO::Read_options;
using IO::Read_report;
using IO::read_surface_mesh;

/// \ingroup PkgIntrinsicTriangulationsIO
/// Convenience: reads `path` with `IO::read_surface_mesh()` and returns the mesh
/// (by default a `CGAL::Surface_mesh<CGAL::Epick::Point_3>`). If `report` is
/// not null, the read report is stored there.
template <class Mesh = IO::Input_mesh>
Mesh load_surface_mesh(const std::string& path, Read_report* report = nullptr,
                       const Read_options& opts = {}) {
  Mesh mesh;
  Read_report rep = IO::read_surface_mesh(path, mesh, opts);
  if (report) *report = std::move(rep);
  return mesh;
}

}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_READ_SURFACE_MESH_H
