// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// read_surface_mesh on hostile but fair inputs, each generated into a
// temporary folder: ASCII STL that CGAL's reader takes for binary, misspelt
// STL keywords, numbers with garbage glued to them, tab-separated OBJ, PLY
// triangle strips, files that are not regular files, a non-orientable
// surface, and inputs large enough that a quadratic step would show (a
// 20000-gon, a vertex of valence 20000: correctness here, timing in the
// commit messages).

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace ITIO = CGAL::Intrinsic_triangulations::IO;
namespace fs = std::filesystem;
using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

class Hostile : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("intrinsic_hostile_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  fs::path dir_;
};

template <class E>
std::string error_of(const std::string& path, const ITIO::Read_options& opts = {}) {
  Mesh m;
  try {
    ITIO::read_surface_mesh(path, m, opts);
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("WRONG TYPE ") + typeid(e).name() + ": " + e.what();
  }
  return "NO ERROR";
}

#define EXPECT_MESSAGE_HAS(msg, needle) \
  EXPECT_NE(std::string(msg).find(needle), std::string::npos) << "'" << (needle) << "' not in: " << (msg)

const char* const tetra_facets =
    " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n  endloop\n endfacet\n"
    " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
    " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n  endloop\n endfacet\n"
    " facet normal 1 1 1\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n";

double area_z(const Mesh& m, Mesh::Face_index f) {
  auto h = m.halfedge(f);
  const Point& a = m.point(m.source(h));
  const Point& b = m.point(m.target(h));
  const Point& c = m.point(m.target(m.next(h)));
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

}  // namespace

// ---------------------------------------------------------------------------
// STL

TEST_F(Hostile, AsciiStlWithTabOrByteOrderMarkIsAscii) {
  for (const std::string head : {"solid\ttetra\n", "\xEF\xBB\xBFsolid tetra\n", "\xEF\xBB\xBF  solid\n"}) {
    SCOPED_TRACE(head);
    const std::string path = write("t.stl", head + tetra_facets + "endsolid tetra\n");
    Mesh m;
    const auto r = ITIO::read_surface_mesh(path, m);
    EXPECT_EQ(m.number_of_vertices(), 4u);
    EXPECT_EQ(m.number_of_faces(), 4u);
    EXPECT_FALSE(r.changed());
  }
}

TEST_F(Hostile, AsciiStlErrorsNameTheLineAndTheExpectedKeyword) {
  struct Case { std::string from, to, line, expected; };
  // line 1 is "solid t"; the first facet is lines 2..8
  const std::vector<Case> cases = {
      {"outer loop", "outer lopo", "line 3", "'loop'"},
      {"facet normal", "facet nromal", "line 2", "'normal'"},
      {"endloop", "endlop", "line 7", "'endloop'"},
      {"endfacet", "endfacte", "line 8", "'endfacet'"},
      {"vertex 0 1 0", "vertex 0 1", "line 6", "a vertex coordinate, found 'vertex'"},
      {"vertex 0 1 0", "vertex 0 1 0x", "line 5", "a vertex coordinate"},
      {"vertex 0 1 0", "vertex 0 1 0\n   vertex 0 0 3", "line 7", "more than 3 vertices"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    std::string body = tetra_facets;
    body.replace(body.find(c.from), c.from.size(), c.to);
    const std::string msg = error_of<IT::Input_error>(write("k.stl", "solid t\n" + body + "endsolid t\n"));
    EXPECT_MESSAGE_HAS(msg, c.line);
    EXPECT_MESSAGE_HAS(msg, c.expected);
  }
  const std::string no_end = error_of<IT::Input_error>(write("e.stl", std::string("solid t\n") + tetra_facets));
  EXPECT_MESSAGE_HAS(no_end, "endsolid");
  EXPECT_MESSAGE_HAS(no_end, "line 30");
  const std::string nan = error_of<IT::Invalid_geometry>(
      write("n.stl", "solid t\n facet normal 0 0 1\n outer loop\n vertex nan 0 0\n"));
  EXPECT_MESSAGE_HAS(nan, "line 4");
}

TEST_F(Hostile, BinaryStlStillReads) {
  // the tetrahedron in binary, with a header that starts with "solid" as many exporters write
  std::string bin(80, ' ');
  bin.replace(0, 11, "solid tetra");
  const std::uint32_t n = 4;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  const float v[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                            {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (const auto& facet : v) {
    const float normal[3] = {0, 0, 0};
    bin.append(reinterpret_cast<const char*>(normal), 12);
    bin.append(reinterpret_cast<const char*>(facet), 36);
    bin.append(2, '\0');
  }
  const std::string path = write("b.stl", bin);
  Mesh m;
  ITIO::read_surface_mesh(path, m);
  EXPECT_EQ(m.number_of_vertices(), 4u);
  EXPECT_EQ(m.number_of_faces(), 4u);
  // CGAL's reader numbers the points alike
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  ASSERT_TRUE(CGAL::IO::read_polygon_soup(path, points, polygons));
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(m.point(Mesh::Vertex_index(std::uint32_t(i))), points[i]);
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(write("short.stl", bin.substr(0, 150))), "4 facets");
}

// ---------------------------------------------------------------------------
// Numbers

TEST_F(Hostile, NumbersWithGarbageGluedAreRejectedWithTheirLine) {
  const std::string off_head = "OFF\n4 2 0\n0 0 0\n1 0 0\n";
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(write("a.off", off_head + "1 0.30-017\n0 1 0\n3 0 1 2\n3 0 2 3\n")),
                     "line 5");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(write("a.off", off_head + "1 0.30-017\n0 1 0\n3 0 1 2\n3 0 2 3\n")),
                     "0.30-017");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(write("b.off", off_head + "1 1 0abc\n0 1 0\n3 0 1 2\n3 0 2 3\n")),
                     "0abc");
  const std::string face_index = error_of<IT::Input_error>(write("c.off", off_head + "1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3.5\n"));
  EXPECT_MESSAGE_HAS(face_index, "line 8");
  EXPECT_MESSAGE_HAS(face_index, "3.5");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(write("d.off", "OFF\n4x 2 0\n")), "line 2");

  const std::string obj_v = error_of<IT::Input_error>(write("a.obj", "v 0 0 0\nv 1 0 5\nv 1 0+5 0\nf 1 2 3\n"));
  EXPECT_MESSAGE_HAS(obj_v, "line 3");
  EXPECT_MESSAGE_HAS(obj_v, "0+5");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(write("b.obj", "v 0 0 0\nv 1 0 0abc\nv 0 1 0\nf 1 2 3\n")), "0abc");
  const std::string obj_f = error_of<IT::Input_error>(write("c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3.5\n"));
  EXPECT_MESSAGE_HAS(obj_f, "line 4");
  EXPECT_MESSAGE_HAS(obj_f, "3.5");
  // the v/vt/vn forms and a trailing comment stay valid
  Mesh m;
  ITIO::read_surface_mesh(write("d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2//1 3/1 # c\n"), m);
  EXPECT_EQ(m.number_of_faces(), 1u);
}

TEST_F(Hostile, TabSeparatedObjFaceIsATriangle) {
  Mesh m;
  ITIO::read_surface_mesh(write("t.obj", "v\t0\t0\t0\nv\t1\t0\t0\nv\t0\t1\t0\nv\t1\t1\t0\nf\t1\t2\t4\nf\t1\t4\t3\n"), m);
  EXPECT_EQ(m.number_of_vertices(), 4u);
  ASSERT_EQ(m.number_of_faces(), 2u);
  for (Mesh::Face_index f : m.faces()) EXPECT_DOUBLE_EQ(area_z(m, f), 0.5);
}

// ---------------------------------------------------------------------------
// PLY

namespace {

// A planar strip of 2k vertices (x = i / 2, y = i % 2) as triangle strips:
// one strip (mode 0), or two, 0..k+1 and k..2k-1, split by -1 (mode 1) or
// joined by repeated indices into one strip (mode 2: degenerate triangles
// between them, the parity of the second strip kept).
std::vector<int> strip_indices(int k, int mode) {
  std::vector<int> s;
  for (int i = 0; i < 2 * k; ++i) {
    if (mode != 0 && i == k + 2) {
      if (mode == 1) s.push_back(-1);
      else s.insert(s.end(), {k + 1, k});
      s.insert(s.end(), {k, k + 1});
    }
    s.push_back(i);
  }
  return s;
}

std::string ply_strip_file(int k, const std::vector<int>& s, bool binary) {
  std::ostringstream os;
  os << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex " << 2 * k
     << "\nproperty float x\nproperty float y\nproperty float z\nelement tristrips 1\n"
        "property list int int vertex_indices\nend_header\n";
  for (int i = 0; i < 2 * k; ++i) {
    const float p[3] = {float(i / 2), float(i % 2), 0.f};
    if (binary) os.write(reinterpret_cast<const char*>(p), 12);
    else os << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  const int n = int(s.size());
  if (binary) {
    os.write(reinterpret_cast<const char*>(&n), 4);
    for (int v : s) os.write(reinterpret_cast<const char*>(&v), 4);
  } else {
    os << n;
    for (int v : s) os << ' ' << v;
    os << '\n';
  }
  return os.str();
}

}  // namespace

TEST_F(Hostile, PlyTriangleStripsAreFaces) {
  constexpr int k = 10;  // 2k - 2 triangles of area 1/2, all with the strip's orientation
  static_assert(k % 2 == 0, "the second strip starts at an even position");
  for (const bool binary : {false, true})
    for (const int mode : {0, 1, 2}) {
      SCOPED_TRACE(std::string(binary ? "binary" : "ascii") + ", mode " + std::to_string(mode));
      Mesh m;
      const auto r = ITIO::read_surface_mesh(write("s.ply", ply_strip_file(k, strip_indices(k, mode), binary)), m);
      EXPECT_FALSE(r.repaired);
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
      EXPECT_EQ(m.number_of_vertices(), std::size_t(2 * k));
      EXPECT_EQ(m.number_of_faces(), std::size_t(2 * k - 2));
      double area = 0;
      for (Mesh::Face_index f : m.faces()) {
        EXPECT_LT(area_z(m, f), 0.0) << "face " << std::size_t(f);  // (0,0),(0,1),(0.5..): clockwise start
        area += area_z(m, f);
      }
      EXPECT_DOUBLE_EQ(area, -(k - 1));
    }
  const std::string bad = error_of<IT::Invalid_connectivity>(write("b.ply", ply_strip_file(3, {0, 1, 2, -2, 3}, false)));
  EXPECT_MESSAGE_HAS(bad, "-2");
}

TEST_F(Hostile, PlyNegativeFaceIndexIsPrintedAsWritten) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n";
  const std::string msg = error_of<IT::Invalid_connectivity>(write("n.ply", ply));
  EXPECT_MESSAGE_HAS(msg, "vertex -1");
  EXPECT_EQ(msg.find("18446744073709551615"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------
// What is not a regular file

TEST_F(Hostile, NotARegularFileIsRefusedBeforeOpening) {
  fs::create_directory(dir_ / "folder");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>((dir_ / "folder").string()), "is a directory");
  fs::create_directory(dir_ / "folder.off");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>((dir_ / "folder.off").string()), "is a directory");
  const std::string fifo = (dir_ / "pipe.off").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>(fifo), "is not a regular file (a FIFO)");  // must not block
  if (fs::exists("/dev/urandom")) {
    EXPECT_MESSAGE_HAS(error_of<IT::Input_error>("/dev/urandom"), "is not a regular file (a character device)");
  }
  fs::create_symlink(dir_ / "b.off", dir_ / "a.off");
  fs::create_symlink(dir_ / "a.off", dir_ / "b.off");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>((dir_ / "a.off").string()), "too many levels of symbolic links");
  fs::create_symlink(dir_ / "missing.off", dir_ / "dangling.off");
  EXPECT_MESSAGE_HAS(error_of<IT::Input_error>((dir_ / "dangling.off").string()), "no such file");
}

// ---------------------------------------------------------------------------
// Topology and geometry messages

namespace {

// A Moebius strip of n quads split into 2n triangles: vertex i (top) and
// n + i (bottom) around a circle, the last quad glued to the first with a
// half twist (top to bottom). Manifold, with one boundary loop, not orientable.
std::string moebius_off(int n) {
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << 2 * n << ' ' << 2 * n << " 0\n";
  const double pi = std::acos(-1.0);
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < n; ++i) {
      const double t = pi * i / n, w = (s == 0 ? 0.3 : -0.3);
      const double r = 1 + w * std::cos(t);  // the strip's width turns by pi around the loop
      os << r * std::cos(2 * t) << ' ' << r * std::sin(2 * t) << ' ' << w * std::sin(t) << '\n';
    }
  for (int i = 0; i < n; ++i) {
    const int a = i, b = n + i;
    const int c = (i + 1 < n) ? i + 1 : n, d = (i + 1 < n) ? n + i + 1 : 0;  // the twist swaps the sides
    os << "3 " << a << ' ' << b << ' ' << c << "\n3 " << c << ' ' << b << ' ' << d << '\n';
  }
  return os.str();
}

}  // namespace

TEST_F(Hostile, MoebiusStripIsReportedAsNonOrientable) {
  const std::string path = write("moebius.off", moebius_off(8));
  ITIO::Read_options no_split;
  no_split.allow_non_manifold_vertex_split = false;
  const std::string msg = error_of<IT::Invalid_connectivity>(path, no_split);
  EXPECT_MESSAGE_HAS(msg, "not orientable");
  EXPECT_MESSAGE_HAS(msg, "Read_options::allow_non_manifold_vertex_split");
  // A library message names the library's option; the CLI adds its flag (test_cli_progress.cpp).
  EXPECT_EQ(msg.find("--allow-non-manifold"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("non-manifold vertex"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  ITIO::Read_options no_repair;
  no_repair.repair = false;
  EXPECT_MESSAGE_HAS(error_of<IT::Invalid_connectivity>(path, no_repair), "not orientable");
  // allowed to split: cut open along a seam into a valid oriented strip
  Mesh m;
  const auto r = ITIO::read_surface_mesh(path, m);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_EQ(m.number_of_faces(), 16u);
  EXPECT_GT(r.duplicated_vertices, 0u);
}

TEST_F(Hostile, TinyButPositiveLengthsAreNotZeroLength) {
  // a tetrahedron at scale 1e-200: valid, read as it is
  const std::string path = write("tiny.off", "OFF\n4 4 0\n0 0 0\n1e-200 0 0\n0 1e-200 0\n0 0 1e-200\n"
                                             "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  Mesh m;
  ITIO::read_surface_mesh(path, m);
  EXPECT_EQ(m.number_of_faces(), 4u);
  EXPECT_EQ(m.point(Mesh::Vertex_index(1)).x(), 1e-200);
  // from these points, the triangulation either measures the lengths or says what it measured
  try {
    const IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits> t(m);
    EXPECT_EQ(t.number_of_faces(), 4u);
  } catch (const IT::Invalid_geometry& e) {
    EXPECT_EQ(std::string(e.what()).find("zero-length"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------
// Large polygons and high valence

namespace {

std::string polygon_off(const std::vector<std::pair<double, double>>& xy) {
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << xy.size() << " 1 0\n";
  for (const auto& p : xy) os << p.first << ' ' << p.second << " 0\n";
  os << xy.size();
  for (std::size_t i = 0; i < xy.size(); ++i) os << ' ' << i;
  os << '\n';
  return os.str();
}

double shoelace(const std::vector<std::pair<double, double>>& xy) {
  long double a = 0;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const auto& p = xy[i];
    const auto& q = xy[(i + 1) % xy.size()];
    a += (long double)p.first * q.second - (long double)q.first * p.second;
  }
  return double(a / 2);
}

// The triangles cover the polygon once: all with its orientation and their areas sum to its area
// (a triangle outside or overlapping would break one of the two), and the mesh is a valid disk.
void expect_triangulates(const Mesh& m, const std::vector<std::pair<double, double>>& xy) {
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_EQ(m.number_of_faces(), xy.size() - 2);
  long double area = 0;
  std::size_t wrong = 0;
  for (Mesh::Face_index f : m.faces()) {
    const double a = area_z(m, f);
    if (!(a > 0)) ++wrong;
    area += a;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_NEAR(double(area), shoelace(xy), 1e-9 * std::abs(shoelace(xy)));
  std::size_t border = 0;
  for (auto h : m.halfedges())
    if (m.is_border(h)) ++border;
  EXPECT_EQ(border, xy.size());
}

}  // namespace

TEST_F(Hostile, LargeConvexAndStarPolygonsAreTriangulated) {
  const double pi = std::acos(-1.0);
  std::vector<std::pair<double, double>> convex, star;
  for (int i = 0; i < 20000; ++i) convex.emplace_back(std::cos(2 * pi * i / 20000), std::sin(2 * pi * i / 20000));
  for (int i = 0; i < 6000; ++i) {
    const double r = (i % 2) ? 0.5 : 1.0;
    star.emplace_back(r * std::cos(2 * pi * i / 6000), r * std::sin(2 * pi * i / 6000));
  }
  for (const auto* poly : {&convex, &star}) {
    SCOPED_TRACE(poly->size());
    Mesh m;
    const auto r = ITIO::read_surface_mesh(write("p.off", polygon_off(*poly)), m);
    EXPECT_EQ(r.triangulated_polygons, 1u);
    expect_triangulates(m, *poly);
    // clockwise: the same triangles, reversed
    std::vector<std::pair<double, double>> cw(poly->rbegin(), poly->rend());
    Mesh m2;
    ITIO::read_surface_mesh(write("q.off", polygon_off(cw)), m2);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m2));
    double area = 0;
    for (Mesh::Face_index f : m2.faces()) area += area_z(m2, f);
    EXPECT_NEAR(area, shoelace(cw), 1e-9 * std::abs(area));
  }
}

TEST_F(Hostile, LargeSelfOverlappingPolygonIsRefusedNamingTheCap) {
  // winds twice around the circle (odd count: no repeated point)
  const double pi = std::acos(-1.0);
  std::vector<std::pair<double, double>> twice;
  const int n = int(ITIO::internal::max_ear_clipped_vertices) + 1;
  for (int i = 0; i < n; ++i) twice.emplace_back(std::cos(4 * pi * i / n), std::sin(4 * pi * i / n));
  const std::string msg = error_of<IT::Invalid_connectivity>(write("w.off", polygon_off(twice)));
  EXPECT_MESSAGE_HAS(msg, std::to_string(ITIO::internal::max_ear_clipped_vertices) + " vertices");
}

namespace {

// A fan of n triangles around vertex 0 (a wavy disk).
std::string fan_off(int n) {
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << n + 1 << ' ' << n << " 0\n0 0 0\n";
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    os << std::cos(a) << ' ' << std::sin(a) << ' ' << 0.1 * std::sin(3 * a) << '\n';
  }
  for (int i = 0; i < n; ++i) os << "3 0 " << 1 + i << ' ' << 1 + (i + 1) % n << '\n';
  return os.str();
}

// The halfedge structure, index by index, as a loop of CGAL::Euler::add_face builds it.
std::string compare_with_Euler(const std::string& path, const Mesh& m) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path, points, polygons)) return "CGAL cannot read it";
  Mesh e;
  std::vector<Mesh::Vertex_index> vs;
  for (const Point& p : points) vs.push_back(e.add_vertex(p));
  for (const auto& poly : polygons) {
    std::vector<Mesh::Vertex_index> c;
    for (std::size_t i : poly) c.push_back(vs[i]);
    if (CGAL::Euler::add_face(c, e) == Mesh::null_face()) return "Euler::add_face refused a face";
  }
  if (e.number_of_halfedges() != m.number_of_halfedges()) return "halfedge counts differ";
  for (auto h : e.halfedges()) {
    if (e.target(h) != m.target(h)) return "target of " + std::to_string(std::size_t(h));
    if (e.next(h) != m.next(h)) return "next of " + std::to_string(std::size_t(h));
    if (e.face(h) != m.face(h)) return "face of " + std::to_string(std::size_t(h));
  }
  for (auto f : e.faces())
    if (e.halfedge(f) != m.halfedge(f)) return "halfedge of face " + std::to_string(std::size_t(f));
  for (auto v : e.vertices())
    if (e.is_border(v) != m.is_border(v) || (e.is_border(v) && e.halfedge(v) != m.halfedge(v)))
      return "halfedge of border vertex " + std::to_string(std::size_t(v));
  return "";
}

}  // namespace

TEST_F(Hostile, HighValenceVertexIsBuiltLikeEulerAddFace) {
  for (const int n : {7, 20000}) {
    SCOPED_TRACE(n);
    const std::string path = write("fan.off", fan_off(n));
    Mesh m;
    ITIO::read_surface_mesh(path, m);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
    EXPECT_EQ(m.degree(Mesh::Vertex_index(0)), std::size_t(n));
    if (n < 100) {
      EXPECT_EQ(compare_with_Euler(path, m), "");
    }
  }
  // closed, with interior vertices only, and a mesh with holes
  for (const std::string& file : {std::string(INTRINSIC_TEST_DATA_DIR) + "/io/octahedron_scrambled.off"}) {
    Mesh m;
    ITIO::read_surface_mesh(file, m);
    EXPECT_EQ(compare_with_Euler(file, m), "");
  }
  const std::string holes = write("holes.off",
                                  "OFF\n6 4 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n"
                                  "3 0 1 4\n3 0 4 3\n3 1 2 5\n3 1 5 4\n");
  Mesh m;
  ITIO::read_surface_mesh(holes, m);
  EXPECT_EQ(compare_with_Euler(holes, m), "");
}

TEST(HostileSoups, OrientedManifoldTestAgreesWithCGAL) {
  // every subset of the faces of an octahedron, some reversed, plus bowties and
  // non-manifold edges: the linear test answers as CGAL's
  using Soup = std::vector<std::vector<std::size_t>>;
  const Soup octa = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::size_t tried = 0, manifold = 0;
  for (unsigned mask = 1; mask < 256; ++mask)
    for (unsigned flip = 0; flip < 4; ++flip) {
      Soup s;
      for (std::size_t f = 0; f < 8; ++f)
        if (mask & (1u << f)) s.push_back(octa[f]);
      if (flip & 1) std::reverse(s.front().begin(), s.front().end());
      if (flip & 2) s.push_back({0, 1, 6});  // a face through the middle: non-manifold edges or vertices
      const bool ours = ITIO::internal::is_oriented_manifold_soup(s);
      EXPECT_EQ(ours, CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(s)) << "mask " << mask << " flip " << flip;
      ++tried;
      if (ours) ++manifold;
    }
  const Soup bowtie = {{0, 1, 2}, {0, 3, 4}}, repeated = {{0, 1, 1, 2}}, twice = {{0, 1, 2}, {0, 1, 2}},
             three = {{0, 1, 2}, {1, 0, 3}, {1, 0, 4}}, quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  for (const Soup& s : {bowtie, repeated, twice, three, quads})
    EXPECT_EQ(ITIO::internal::is_oriented_manifold_soup(s), CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(s));
  EXPECT_GT(manifold, 0u);
  EXPECT_LT(manifold, tried);
}
