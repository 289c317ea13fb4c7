// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tests of CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h:
// every surface of CGAL's data set loads into a valid triangle mesh with a
// correct file correspondence (ReadSurfaceMesh.AllSurfaces_Corpus), bad inputs
// throw the right typed exception with a useful message, repairs are
// reported, order is kept, polygons are triangulated with the right mapping.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#ifndef INTRINSIC_TEST_DATA_DIR
#define INTRINSIC_TEST_DATA_DIR "test/data"
#endif
#ifndef INTRINSIC_SOURCE_DIR
#define INTRINSIC_SOURCE_DIR "."
#endif
#ifndef INTRINSIC_BINARY_DIR
#define INTRINSIC_BINARY_DIR "."
#endif
#ifndef INTRINSIC_CGAL_MESHES_DIR
#define INTRINSIC_CGAL_MESHES_DIR "/tmp/cgaldata/data/meshes"
#endif

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace ITIO = CGAL::Intrinsic_triangulations::IO;
namespace fs = std::filesystem;
using Kernel = CGAL::Epick;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Soup_polygon = std::vector<std::size_t>;

std::string data(const std::string& rel) { return std::string(INTRINSIC_TEST_DATA_DIR) + "/" + rel; }
std::string bad(const std::string& name) { return data("bad/" + name); }

// The corpus directory may be given as the extraction root, its data/ folder or data/meshes itself.
fs::path corpus_dir() {
  const fs::path root(INTRINSIC_CGAL_MESHES_DIR);
  for (const fs::path& p : {root / "data" / "meshes", root / "meshes", root})
    if (fs::is_directory(p)) return p;
  return root;
}

bool is_mesh_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e == ".off" || e == ".obj" || e == ".ply" || e == ".stl";
}

std::vector<std::size_t> face_vertices(const Mesh& m, Mesh::Face_index f) {
  std::vector<std::size_t> v;
  for (Mesh::Vertex_index x : CGAL::vertices_around_face(m.halfedge(f), m)) v.push_back(std::size_t(x));
  return v;
}

bool same_cycle(std::vector<std::size_t> a, const std::vector<std::size_t>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a == b) return true;
    std::rotate(a.begin(), a.begin() + 1, a.end());
  }
  return false;
}

// Checks the mesh and the report against the raw polygon soup read by CGAL.
// Returns an empty string if everything is consistent, else a description.
std::string check_against_soup(const std::string& path, const Mesh& m, const ITIO::Read_report& r) {
  std::ostringstream err;
  if (!CGAL::is_valid_polygon_mesh(m)) err << "invalid mesh; ";
  if (!CGAL::is_triangle_mesh(m)) err << "not a triangle mesh; ";
  if (m.has_garbage()) err << "mesh has garbage; ";
  if (r.vertex_to_file_vertex.size() != m.number_of_vertices()) err << "vertex map size; ";
  if (r.face_to_file_face.size() != m.number_of_faces()) err << "face map size; ";
  if (!std::is_sorted(r.face_to_file_face.begin(), r.face_to_file_face.end()))
    err << "face map not non-decreasing; ";
  if (!err.str().empty()) return err.str();

  std::vector<Point> points;
  std::vector<Soup_polygon> polygons;
  if (!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    return "CGAL cannot re-read the file";
  if (points.size() != r.file_vertices || polygons.size() != r.file_faces) return "file counts differ";

  for (Mesh::Vertex_index v : m.vertices()) {
    const std::size_t fv = r.vertex_to_file_vertex[std::size_t(v)];
    if (fv >= points.size() || points[fv] != m.point(v)) {
      err << "vertex " << std::size_t(v) << " does not match its file vertex; ";
      break;
    }
  }
  for (Mesh::Face_index f : m.faces()) {
    const std::size_t ff = r.face_to_file_face[std::size_t(f)];
    if (ff >= polygons.size()) { err << "face map out of range; "; break; }
    std::set<Point> corners;
    for (std::size_t id : polygons[ff]) corners.insert(points[id]);
    bool ok = true;
    for (std::size_t v : face_vertices(m, f)) ok = ok && corners.count(m.point(Mesh::Vertex_index(v))) == 1;
    if (!ok) { err << "face " << std::size_t(f) << " is not inside file face " << ff << "; "; break; }
  }
  if (!r.changed()) {
    // no change at all: exact identity of vertex and face order
    if (m.number_of_vertices() != points.size() || m.number_of_faces() != polygons.size())
      err << "element counts changed although nothing was repaired; ";
    else
      for (Mesh::Face_index f : m.faces())
        if (!same_cycle(face_vertices(m, f), polygons[std::size_t(f)])) {
          err << "face " << std::size_t(f) << " differs from the file face; ";
          break;
        }
  }
  return err.str();
}

// Expects read_surface_mesh(path) to throw exactly E (not a sibling type),
// with a message naming the file and containing every string of `needles`.
template <class E>
void expect_error(const std::string& path, const std::vector<std::string>& needles,
                  const ITIO::Read_options& opts = {}) {
  SCOPED_TRACE(path);
  Mesh m;
  try {
    ITIO::read_surface_mesh(path, m, opts);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const E& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << "message does not name the file: " << what;
    for (const std::string& n : needles)
      EXPECT_NE(what.find(n), std::string::npos) << "message lacks '" << n << "': " << what;
    if (::testing::Test::HasFailure()) std::cerr << "  message: " << what << "\n";
  } catch (const IT::Intrinsic_error& e) {
    ADD_FAILURE() << "wrong exception type " << typeid(e).name() << ": " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "foreign exception " << typeid(e).name() << ": " << e.what();
  }
}

ITIO::Read_options no_repair() {
  ITIO::Read_options o;
  o.repair = false;
  return o;
}

double signed_area_z(const Mesh& m, Mesh::Face_index f) {
  const auto v = face_vertices(m, f);
  const Point& a = m.point(Mesh::Vertex_index(v[0]));
  const Point& b = m.point(Mesh::Vertex_index(v[1]));
  const Point& c = m.point(Mesh::Vertex_index(v[2]));
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

}  // namespace

// ---------------------------------------------------------------------------
// Whole corpus

TEST(ReadSurfaceMeshSlow, AllCorpusSurfaces) {
  const fs::path dir = corpus_dir();
  if (!fs::is_directory(dir)) GTEST_SKIP() << "CGAL data corpus not found: " << dir;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && is_mesh_extension(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());

  std::vector<std::string> failures, point_clouds;
  std::size_t loaded = 0, with_degenerate = 0;
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    Mesh m;
    ITIO::Read_report r;
    try {
      r = ITIO::read_surface_mesh(file.string(), m);
    } catch (const IT::Input_error& e) {
      // a file without faces is a point cloud, not a surface
      if (std::string(e.what()).find("no face") != std::string::npos) {
        point_clouds.push_back(name);
        continue;
      }
      failures.push_back(name + ": " + typeid(e).name() + ": " + e.what());
      continue;
    } catch (const std::exception& e) {
      failures.push_back(name + ": " + typeid(e).name() + ": " + e.what());
      continue;
    }
    ++loaded;
    const std::string problem = check_against_soup(file.string(), m, r);
    if (!problem.empty()) failures.push_back(name + ": " + problem);
    if (r.changed() || r.degenerate_triangles > 0)
      std::cout << "  [corpus] " << name << ": V=" << m.number_of_vertices() << " F=" << m.number_of_faces()
                << " changes: " << r.summary() << "; exactly degenerate triangles: " << r.degenerate_triangles
                << "\n";
    if (r.degenerate_triangles > 0) ++with_degenerate;
    if (r.repaired) {
      // the same file must be rejected, with a typed error, when repair is off
      Mesh m2;
      try {
        ITIO::read_surface_mesh(file.string(), m2, no_repair());
        failures.push_back(name + ": needed repair but loads with repair=false");
      } catch (const IT::Invalid_connectivity&) {
      } catch (const std::exception& e) {
        failures.push_back(name + ": repair=false gave " + typeid(e).name() + ": " + e.what());
      }
    }
  }
  std::cout << "  [corpus] " << loaded << " surfaces loaded from " << files.size() << " files in " << dir
            << "; point clouds:";
  for (const auto& n : point_clouds) std::cout << ' ' << n;
  std::cout << "; meshes with exactly degenerate triangles: " << with_degenerate << "\n";

  std::string list;
  for (const auto& f : failures) list += "\n  " + f;
  EXPECT_TRUE(failures.empty()) << failures.size() << " corpus file(s) failed:" << list;
  if (files.size() == 143) {  // CGAL 5.5's data/meshes: 142 surfaces and the point cloud b9.ply
    EXPECT_EQ(loaded, 142u);
    EXPECT_EQ(point_clouds, std::vector<std::string>{"b9.ply"});
  }
}

// ---------------------------------------------------------------------------
// Bad inputs: typed exceptions with useful messages

TEST(ReadSurfaceMesh, MissingFileAndBadNames) {
  expect_error<IT::Input_error>(bad("does_not_exist.off"), {"no such file"});
  expect_error<IT::Input_error>(bad("mesh.xyz"), {"unknown file extension", ".xyz"});
  expect_error<IT::Input_error>(bad("no_extension"), {"no extension"});
  expect_error<IT::Input_error>(data("bad"), {});  // a directory
}

TEST(ReadSurfaceMesh, EmptyTruncatedGarbage) {
  expect_error<IT::Input_error>(bad("empty.off"), {"empty"});
  expect_error<IT::Input_error>(bad("whitespace_only.obj"), {"empty"});
  expect_error<IT::Input_error>(bad("truncated.off"), {"truncated", "vertex 5"});
  expect_error<IT::Input_error>(bad("truncated_faces.off"), {"truncated", "face 2"});
  expect_error<IT::Input_error>(bad("truncated_binary.off"), {"truncated"});
  expect_error<IT::Input_error>(bad("truncated.ply"), {"ply"});
  expect_error<IT::Input_error>(bad("huge_face_size.off"), {"face 0", "3000000000"});
  expect_error<IT::Input_error>(bad("garbage.off"), {"missing OFF header"});
  expect_error<IT::Input_error>(bad("garbage.obj"), {"unrecognized OBJ statement", "line 1"});
  expect_error<IT::Input_error>(bad("garbage.ply"), {"ply"});
  expect_error<IT::Input_error>(bad("garbage.stl"), {"stl"});
  expect_error<IT::Input_error>(bad("not_off_header.off"), {"FOO"});
  expect_error<IT::Input_error>(bad("text_in_vertex.off"), {"vertex 1", "line 4"});
  expect_error<IT::Input_error>(bad("negative_count.off"), {"negative"});
  expect_error<IT::Input_error>(bad("no_faces.off"), {"no face"});
  expect_error<IT::Input_error>(bad("skeleton.off"), {"SKEL"});
}

TEST(ReadSurfaceMesh, NonFiniteCoordinates) {
  expect_error<IT::Invalid_geometry>(bad("nan.off"), {"vertex 1", "non-finite", "line 4"});
  expect_error<IT::Invalid_geometry>(bad("inf.off"), {"vertex 3", "non-finite"});
  expect_error<IT::Invalid_geometry>(bad("overflow.off"), {"vertex 2", "non-finite"});
  expect_error<IT::Invalid_geometry>(bad("nan.obj"), {"vertex 2", "non-finite"});
  expect_error<IT::Invalid_geometry>(bad("nan_binary.stl"), {"non-finite"});
}

TEST(ReadSurfaceMesh, BadIndicesAndSmallFaces) {
  expect_error<IT::Invalid_connectivity>(bad("out_of_range_index.off"), {"face 1", "vertex 7", "4 vertices"});
  expect_error<IT::Invalid_connectivity>(bad("negative_index.off"), {"face 1", "-1"});
  expect_error<IT::Invalid_connectivity>(bad("out_of_range_index.obj"), {"face 1", "vertex 5"});
  expect_error<IT::Invalid_connectivity>(bad("zero_index.obj"), {"index 0"});
  expect_error<IT::Invalid_connectivity>(bad("out_of_range_index.ply"), {"vertex 9"});
  expect_error<IT::Invalid_connectivity>(bad("two_vertex_face.off"), {"face 1", "2 vertices"});
}

TEST(ReadSurfaceMesh, ConnectivityProblemsWithoutRepair) {
  expect_error<IT::Invalid_connectivity>(bad("non_manifold_edge.off"),
                                         {"non-manifold edge", "vertices 0 and 1", "3 faces"}, no_repair());
  expect_error<IT::Invalid_connectivity>(bad("inconsistent_orientation.off"),
                                         {"inconsistent orientation", "faces 0 and 1"}, no_repair());
  expect_error<IT::Invalid_connectivity>(bad("non_manifold_vertex.off"), {"non-manifold vertex 0"},
                                         no_repair());
  expect_error<IT::Invalid_connectivity>(bad("duplicate_face.off"), {"duplicate faces 0 and 2"}, no_repair());
  expect_error<IT::Invalid_connectivity>(bad("degenerate_face.off"), {"degenerate face 2"}, no_repair());

  ITIO::Read_options no_split;
  no_split.allow_non_manifold_vertex_split = false;
  expect_error<IT::Invalid_connectivity>(bad("non_manifold_vertex.off"),
                                         {"non-manifold vertex 0", "allow_non_manifold_vertex_split"}, no_split);
  expect_error<IT::Invalid_connectivity>(bad("non_manifold_edge.off"),
                                         {"non-manifold edge", "allow_non_manifold_vertex_split"}, no_split);
}

TEST(ReadSurfaceMesh, ZeroLengthEdge) {
  expect_error<IT::Invalid_geometry>(bad("zero_length_edge.off"), {"zero-length edge between vertices 1 and 4"});
  expect_error<IT::Invalid_geometry>(bad("zero_length_edge.off"), {"zero-length edge"}, no_repair());
}

// ---------------------------------------------------------------------------
// Repairs (default options)

TEST(ReadSurfaceMesh, RepairsAreReported) {
  {
    Mesh m;
    const auto r = ITIO::read_surface_mesh(bad("inconsistent_orientation.off"), m);
    EXPECT_TRUE(r.repaired);
    EXPECT_EQ(r.reoriented_polygons, 1u);
    EXPECT_EQ(r.vertex_to_file_vertex, (std::vector<std::size_t>{0, 1, 2, 3}));
    EXPECT_EQ(r.face_to_file_face, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(check_against_soup(bad("inconsistent_orientation.off"), m, r), "");
  }
  {
    Mesh m;
    const auto r = ITIO::read_surface_mesh(bad("non_manifold_vertex.off"), m);
    EXPECT_EQ(r.non_manifold_vertices, 1u);
    EXPECT_EQ(r.duplicated_vertices, 1u);
    EXPECT_EQ(m.number_of_vertices(), 6u);
    EXPECT_EQ(r.vertex_to_file_vertex, (std::vector<std::size_t>{0, 1, 2, 3, 4, 0}));
    EXPECT_EQ(check_against_soup(bad("non_manifold_vertex.off"), m, r), "");
  }
  {
    Mesh m;
    const auto r = ITIO::read_surface_mesh(bad("non_manifold_edge.off"), m);
    EXPECT_EQ(r.non_manifold_edges, 1u);
    EXPECT_GE(r.duplicated_vertices, 2u);
    EXPECT_EQ(m.number_of_faces(), 3u);
    EXPECT_EQ(check_against_soup(bad("non_manifold_edge.off"), m, r), "");
  }
  {
    Mesh m;
    const auto r = ITIO::read_surface_mesh(bad("duplicate_face.off"), m);
    EXPECT_EQ(r.removed_duplicate_polygons, 1u);
    EXPECT_EQ(r.face_to_file_face, (std::vector<std::size_t>{0, 1}));
  }
  {
    Mesh m;
    const auto r = ITIO::read_surface_mesh(bad("degenerate_face.off"), m);
    EXPECT_EQ(r.removed_degenerate_polygons, 1u);
    EXPECT_EQ(r.face_to_file_face, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(r.vertex_to_file_vertex, (std::vector<std::size_t>{0, 1, 2, 3}));
  }
}

TEST(ReadSurfaceMesh, IsolatedVerticesAreDropped) {
  Mesh m;
  const auto r = ITIO::read_surface_mesh(data("io/isolated_vertices.off"), m);
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(r.removed_isolated_vertices, 2u);
  EXPECT_EQ(r.vertex_to_file_vertex, (std::vector<std::size_t>{0, 2, 3, 5}));
  EXPECT_EQ(m.point(Mesh::Vertex_index(3)), Point(0, 1, 0));
  EXPECT_EQ(check_against_soup(data("io/isolated_vertices.off"), m, r), "");
}

// ---------------------------------------------------------------------------
// Order and triangulation

TEST(ReadSurfaceMesh, CleanTriangleMeshKeepsOrder) {
  for (const std::string file : {"io/octahedron_scrambled.off", "io/tetrahedron_binary.off"}) {
    SCOPED_TRACE(file);
    Mesh m;
    const auto r = ITIO::read_surface_mesh(data(file), m);
    EXPECT_FALSE(r.changed());
    EXPECT_EQ(r.summary(), "none");
    std::vector<Point> points;
    std::vector<Soup_polygon> polygons;
    ASSERT_TRUE(CGAL::IO::read_polygon_soup(data(file), points, polygons));
    ASSERT_EQ(m.number_of_vertices(), points.size());
    ASSERT_EQ(m.number_of_faces(), polygons.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(m.point(Mesh::Vertex_index(i)), points[i]);
      EXPECT_EQ(r.vertex_to_file_vertex[i], i);
    }
    for (std::size_t f = 0; f < polygons.size(); ++f) {
      EXPECT_TRUE(same_cycle(face_vertices(m, Mesh::Face_index(f)), polygons[f])) << "face " << f;
      EXPECT_EQ(r.face_to_file_face[f], f);
    }
  }
}

TEST(ReadSurfaceMesh, QuadMeshIsTriangulatedWithFaceMapping) {
  Mesh m;
  const auto r = ITIO::read_surface_mesh(data("io/quad_grid.off"), m);
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(r.file_faces, 5u);
  EXPECT_EQ(r.file_polygons, 4u);
  EXPECT_EQ(r.triangulated_polygons, 4u);
  EXPECT_EQ(r.degenerate_polygon_triangulations, 0u);
  ASSERT_EQ(m.number_of_faces(), 9u);
  EXPECT_EQ(r.face_to_file_face, (std::vector<std::size_t>{0, 0, 1, 2, 2, 3, 3, 4, 4}));
  ASSERT_EQ(m.number_of_vertices(), 10u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(r.vertex_to_file_vertex[i], i);
  // the file triangle keeps its vertices
  EXPECT_TRUE(same_cycle(face_vertices(m, Mesh::Face_index(2)), {5, 2, 9}));
  // planar, counterclockwise input: every triangle is counterclockwise, areas add up
  double area = 0;
  for (Mesh::Face_index f : m.faces()) {
    EXPECT_GT(signed_area_z(m, f), 0.0) << "face " << std::size_t(f);
    area += signed_area_z(m, f);
  }
  EXPECT_DOUBLE_EQ(area, 4.5);
  EXPECT_EQ(check_against_soup(data("io/quad_grid.off"), m, r), "");
}

TEST(ReadSurfaceMesh, NonConvexPolygonObj) {
  Mesh m;
  const auto r = ITIO::read_surface_mesh(data("io/l_shape.obj"), m);
  EXPECT_EQ(r.format, "obj");
  EXPECT_EQ(r.triangulated_polygons, 2u);
  ASSERT_EQ(m.number_of_faces(), 6u);
  EXPECT_EQ(r.face_to_file_face, (std::vector<std::size_t>{0, 0, 0, 0, 1, 1}));
  double area = 0;
  for (Mesh::Face_index f : m.faces()) {
    EXPECT_GT(signed_area_z(m, f), 0.0) << "face " << std::size_t(f);
    area += signed_area_z(m, f);
  }
  EXPECT_DOUBLE_EQ(area, 4.0);
  EXPECT_EQ(check_against_soup(data("io/l_shape.obj"), m, r), "");
}

TEST(ReadSurfaceMesh, DeterministicAndConvenience) {
  const std::string file = data("io/l_shape.obj");
  IT::Read_report r1, r2;
  const Mesh a = IT::load_surface_mesh(file, &r1);
  const Mesh b = IT::load_surface_mesh<Mesh>(file, &r2);
  ASSERT_EQ(a.number_of_faces(), b.number_of_faces());
  for (Mesh::Face_index f : a.faces()) EXPECT_EQ(face_vertices(a, f), face_vertices(b, f));
  EXPECT_EQ(r1.face_to_file_face, r2.face_to_file_face);
  EXPECT_EQ(r1.vertex_to_file_vertex, r2.vertex_to_file_vertex);
  // the mesh is cleared before reading
  Mesh c = a;
  IT::read_surface_mesh(data("io/quad_grid.off"), c);
  EXPECT_EQ(c.number_of_faces(), 9u);
}

TEST(ReadSurfaceMesh, DegeneratePolygonIsStillTriangulated) {
  Mesh m;
  const auto r = ITIO::read_surface_mesh(data("io/collinear_quad.off"), m);
  EXPECT_EQ(r.triangulated_polygons, 1u);
  EXPECT_EQ(r.degenerate_polygon_triangulations, 1u);
  EXPECT_EQ(m.number_of_faces(), 2u);
  EXPECT_EQ(r.degenerate_triangles, 2u);
  EXPECT_EQ(check_against_soup(data("io/collinear_quad.off"), m, r), "");
}

TEST(ReadSurfaceMesh, RepairMergesDuplicatePointsWithMapping) {
  Mesh m;
  const auto r = ITIO::read_surface_mesh(data("io/duplicate_points.off"), m);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.merged_duplicate_points, 2u);
  EXPECT_EQ(r.removed_duplicate_polygons, 1u);
  EXPECT_EQ(r.vertex_to_file_vertex, (std::vector<std::size_t>{0, 1, 2, 5}));
  EXPECT_EQ(r.face_to_file_face, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(check_against_soup(data("io/duplicate_points.off"), m, r), "");
}


// ---------------------------------------------------------------------------
// The single pass over ASCII OFF files

namespace {

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// An ASCII OFF file is parsed once, by the pre-validation, which must give the
// soup CGAL's `read_OFF()` gives, point for point (the same doubles) and
// polygon for polygon; what it accepts CGAL's reader must accept.
std::string compare_single_pass_with_CGAL(const fs::path& file, bool& compared) {
  compared = false;
  const std::string bytes = file_bytes(file);
  ITIO::internal::Soup ours;
  bool filled = false;
  try {
    filled = ITIO::internal::validate_off(file.string(), bytes, &ours);
  } catch (const IT::Intrinsic_error&) {
    return "";  // rejected before any reader runs
  }
  if (!filled) return "";
  // CGAL's reader reads out of bounds on texture coordinates (ST...OFF): see the next test
  std::size_t k = bytes.find_first_not_of(" \t\r\n");
  while (k != std::string::npos && bytes[k] == '#') k = bytes.find_first_not_of(" \t\r\n", bytes.find('\n', k));
  if (k != std::string::npos && bytes.compare(k, 2, "ST") == 0) return "";
  ITIO::internal::Soup cgal;
  bool cgal_ok = false;
  try {
    cgal_ok = ITIO::internal::read_soup_with_CGAL("off", bytes, cgal);
  } catch (const std::exception& e) {
    return "CGAL's reader throws (" + std::string(e.what()) + ") on a file the single pass accepts";
  }
  if (!cgal_ok) return "CGAL's reader fails on a file the single pass accepts";
  compared = true;
  if (ours.points != cgal.points) return "the points differ from CGAL's";
  if (ours.polygons != cgal.polygons) return "the polygons differ from CGAL's";
  return "";
}

}  // namespace

TEST(ReadSurfaceMesh, AsciiOffIsParsedOnceIntoTheSoupOfCGALsReader) {
  std::vector<fs::path> files;
  for (const fs::path& dir : {fs::path(INTRINSIC_TEST_DATA_DIR), fs::path(INTRINSIC_SOURCE_DIR) / "test/fuzz/corpus/off"})
    if (fs::is_directory(dir))
      for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
  // the header variants and layouts CGAL's reader knows, written here
  const std::string tetra_v = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"plain", "OFF\n4 4 6\n" + tetra_v + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"comments", "# c\nOFF # after\n# between\n4 4 0\n0.5 0 0 # v\n1e0 0 0\n0 1.000000000000000111 0\n0 0 .5\n"
                   "3 0 2 1\n# x\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"coff", "COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n0 0 1 9 9 9 255\n"
               "3 0 2 1 1 0 0\n3 0 1 3 0 1 0\n3 0 3 2 0 0 1\n3 1 2 3 0.5 0.5 0.5\n"},
      {"noff", "NOFF\n4 4 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n0 0 1 0 0 1\n"
               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"counts_on_the_header_line", "OFF 4 4 0 " + std::string("0 0 0\n1 0 0\n0 1 0\n0 0 1\n") +
                                   "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3"},
      {"quads_crlf", "OFF\r\n4 1 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n"},
      {"signs_and_exponents", "OFF\n3 1 0\n-1.5e-3 +2 3E2\n-0 0.1 1e-310\n7 -8 9\n3 0 1 2\n"}};
  const fs::path dir = fs::path(INTRINSIC_BINARY_DIR) / "test_single_pass_off";
  fs::create_directories(dir);
  for (const auto& [name, text] : variants) {
    const fs::path p = dir / (name + ".off");
    std::ofstream(p, std::ios::binary) << text;
    files.push_back(p);
  }
  std::size_t compared = 0;
  for (const fs::path& file : files) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".off" && file.parent_path().filename() != "off") continue;  // the fuzz corpus has no extensions
    bool was_compared = false;
    EXPECT_EQ(compare_single_pass_with_CGAL(file, was_compared), "") << file;
    if (was_compared) ++compared;
  }
  // every written variant is compared, and some files of the repository
  EXPECT_GE(compared, variants.size() + 10);
}

// With texture coordinates (STOFF) CGAL 5.5's reader reads out of bounds
// (AddressSanitizer: SEGV in File_scanner_OFF::scan_texture), so the single
// pass, which never runs it on ASCII OFF, is checked against the file's values.
TEST(ReadSurfaceMesh, AsciiOffWithTextureCoordinatesIsParsedOnceWithoutCGALsReader) {
  const std::string text = "STOFF\n4 4 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n0 0 1 1 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  ITIO::internal::Soup soup;
  ASSERT_TRUE(ITIO::internal::validate_off("stoff.off", text, &soup));
  EXPECT_EQ(soup.points, (std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)}));
  EXPECT_EQ(soup.polygons, (std::vector<Soup_polygon>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}));
  const fs::path p = fs::path(INTRINSIC_BINARY_DIR) / "test_single_pass_off" / "stoff.off";
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  Mesh m;
  const auto r = ITIO::read_surface_mesh(p.string(), m);
  EXPECT_EQ(m.number_of_faces(), 4u);
  EXPECT_FALSE(r.changed());
}

TEST(ReadSurfaceMesh, ReportsHowLongEachStepOfTheReadingTook) {
  Mesh m;
  const auto r = ITIO::read_surface_mesh(data("io/quad_grid.off"), m);
  const auto& t = r.time_ms;
  for (const double ms : {t.read, t.parse, t.checks, t.repair, t.build}) {
    EXPECT_GE(ms, 0.0);
    EXPECT_LT(ms, 60e3);
  }
  EXPECT_GT(t.parse + t.checks + t.build, 0.0);
}
