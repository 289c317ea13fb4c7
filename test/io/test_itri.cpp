// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The .itri format (IO/itri.h, doc/itri_format.md): write/read round trips
// (connectivity, lengths bit for bit, constrained flags, vertex records),
// compact renumbering of triangulations with removed elements, forward
// compatibility (comments, unknown records, extra fields) and malformed input.

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace IO = CGAL::Intrinsic_triangulations::IO;
using Tri = IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits>;
using Kind = IO::Itri_vertex_record::Kind;

// The triangulation as the format sees it: live elements numbered compactly,
// each face from halfedge(f) as (v0, v1, v2, e0, e1, e2), lengths as bit patterns.
struct Snapshot {
  std::size_t vertices = 0;
  std::vector<std::array<std::size_t, 6>> faces;
  std::vector<std::uint64_t> length_bits;
  std::vector<std::size_t> constrained;
  bool operator==(const Snapshot&) const = default;
};

template <class T>
Snapshot snapshot(const T& tr) {
  Snapshot s;
  const auto& dc = tr.complex();
  std::vector<std::size_t> vnew(dc.vertex_capacity(), 0), enew(dc.edge_capacity(), 0);
  for (const auto v : tr.vertices()) vnew[v.idx()] = s.vertices++;
  std::size_t k = 0;
  for (const auto e : tr.edges()) {
    enew[e.idx()] = k++;
    s.length_bits.push_back(std::bit_cast<std::uint64_t>(T::Traits_type::to_double(tr.length(e))));
    if (tr.is_constrained(e)) s.constrained.push_back(enew[e.idx()]);
  }
  for (const auto f : tr.faces()) {
    const auto h0 = tr.halfedge(f), h1 = tr.next(h0), h2 = tr.next(h1);
    s.faces.push_back({vnew[tr.source(h0).idx()], vnew[tr.source(h1).idx()], vnew[tr.source(h2).idx()],
                       enew[tr.edge(h0).idx()], enew[tr.edge(h1).idx()], enew[tr.edge(h2).idx()]});
  }
  return s;
}

template <class T>
std::string to_itri(const T& tr, const IO::Itri_write_options& opts = {}) {
  std::ostringstream os;
  IO::write_itri(os, tr, opts);
  return os.str();
}

IO::Itri_file<> from_itri(const std::string& text, IT::Geometry_check check = IT::Geometry_check::strict) {
  std::istringstream is(text);
  return IO::read_itri(is, "test", check);
}

// An irregular octahedron (closed, 6 vertices, 12 edges, 8 faces).
Tri octahedron() {
  const std::vector<std::array<int, 3>> faces{{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                              {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const std::array<std::array<double, 3>, 6> p{{{1.1, 0.05, 0.02},
                                                {-0.9, 0.1, -0.03},
                                                {0.07, 1.3, 0.01},
                                                {0.02, -0.8, 0.04},
                                                {0.03, 0.06, 0.7},
                                                {-0.05, 0.02, -1.2}}};
  const auto dist = [&](int a, int b) {
    double s = 0;
    for (int c = 0; c < 3; ++c) s += (p[a][c] - p[b][c]) * (p[a][c] - p[b][c]);
    return std::sqrt(s);
  };
  std::vector<std::array<double, 3>> lengths;
  for (const auto& f : faces) lengths.push_back({dist(f[0], f[1]), dist(f[1], f[2]), dist(f[2], f[0])});
  return Tri(faces, lengths);
}

std::size_t count(const std::string& text, const std::string& prefix) {
  std::istringstream is(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(is, line))
    if (line.rfind(prefix, 0) == 0) ++n;
  return n;
}

// ---------------------------------------------------------------------------

TEST(Itri, WritesTheDocumentedRecords) {
  const Tri tr = octahedron();
  const std::string text = to_itri(tr);
  EXPECT_EQ(text.rfind("itri 2\n", 0), 0u);
  EXPECT_EQ(count(text, "v V "), 6u);
  EXPECT_EQ(count(text, "e "), 12u);
  EXPECT_EQ(count(text, "f "), 8u);
  EXPECT_EQ(count(text, "c "), 0u);
  // Input vertices in order, faces from halfedge(f): face 0 is (0, 2, 4).
  EXPECT_NE(text.find("\nv V 0\nv V 1\nv V 2\nv V 3\nv V 4\nv V 5\n"), std::string::npos);
  const Snapshot s = snapshot(tr);
  EXPECT_EQ((std::array<std::size_t, 3>{s.faces[0][0], s.faces[0][1], s.faces[0][2]}),
            (std::array<std::size_t, 3>{0, 2, 4}));
  // Edge e_k joins v_k and v_(k+1): every face side's edge has its endpoints there.
  for (const auto f : tr.faces()) {
    auto h = tr.halfedge(f);
    for (int k = 0; k < 3; ++k, h = tr.next(h)) {
      const auto e = tr.edge(h);
      const auto a = tr.source(tr.halfedge(e)), b = tr.target(tr.halfedge(e));
      EXPECT_TRUE((a == tr.source(h) && b == tr.target(h)) || (b == tr.source(h) && a == tr.target(h)));
    }
  }
  // Without comments the file is exactly header + records.
  IO::Itri_write_options o;
  o.comments = false;
  const std::string bare = to_itri(tr, o);
  EXPECT_EQ(bare.find('#'), std::string::npos);
  EXPECT_EQ(static_cast<std::size_t>(std::count(bare.begin(), bare.end(), '\n')), 1u + 6 + 12 + 8);
}

TEST(Itri, RoundTripAfterFlipsIsIdentical) {
  Tri tr = octahedron();
  // Flip a few edges whatever their Delaunay status.
  std::size_t flipped = 0;
  for (const auto e : tr.edges())
    if (flipped < 3 && tr.flip(e) == IT::Flip_status::flipped) ++flipped;
  ASSERT_GT(flipped, 0u);
  const std::string text = to_itri(tr);
  const auto back = from_itri(text);
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  EXPECT_EQ(back.triangulation.check_validity(), "");
  EXPECT_EQ(back.triangulation.number_of_input_vertices(), 6u);
  ASSERT_EQ(back.vertices.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(back.vertices[i], IO::Itri_vertex_record::input_vertex(i));
  EXPECT_EQ(to_itri(back.triangulation), text);  // writing again gives the same bytes
  // The read triangulation behaves the same.
  Tri a = tr;
  auto b = back.triangulation;
  EXPECT_EQ(a.flip_to_Delaunay(), b.flip_to_Delaunay());
  EXPECT_EQ(snapshot(a), snapshot(b));
}

TEST(Itri, LengthsRoundTripBitForBit) {
  // Disjoint triangles with lengths of full-precision mantissas over the
  // whole window of lengths a triangulation accepts (2^-200 .. 2^200).
  std::vector<std::array<int, 3>> faces;
  std::vector<std::array<double, 3>> lengths;
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  const auto next = [&]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return double(state >> 11) * 0x1p-53;  // [0, 1)
  };
  int v = 0;
  for (int ex = -200; ex <= 198; ex += 7) {
    const double a = std::ldexp(1.0 + next(), ex);
    faces.push_back({v, v + 1, v + 2});
    lengths.push_back({a, a * (1.0 + 0.5 * next()), a * (1.0 + 0.5 * next())});
    v += 3;
  }
  faces.push_back({v, v + 1, v + 2});
  lengths.push_back({0x1p-200, 0x1p-200, 0x1p-200});
  faces.push_back({v + 3, v + 4, v + 5});
  lengths.push_back({0x1p200, 0x1p200, 0x1p200});
  faces.push_back({v + 6, v + 7, v + 8});
  lengths.push_back({0.1, 0.2, 0.3});  // 0.3 < 0.1 + 0.2 exactly
  const Tri tr(faces, lengths);
  const auto back = from_itri(to_itri(tr));
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  for (const auto e : tr.edges())
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.triangulation.length(e)), std::bit_cast<std::uint64_t>(tr.length(e)));
}

TEST(Itri, NumbersAreWrittenToReadBackBitForBitOverTheWholeRangeOfDouble) {
  // The writer's number format, subnormals and the extremes included (lengths
  // are confined to a window, barycentric coordinates and parameters are not).
  std::uint64_t state = 0x2545F4914F6CDD1Dull;
  const auto next = [&]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  std::vector<double> values = {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(), 0.1, 1.0 / 3.0};
  for (int k = 0; k < 4000; ++k) {
    const double x = std::bit_cast<double>(next() & 0x7fffffffffffffffull);
    if (std::isfinite(x)) values.push_back(x);
  }
  for (const double x : values) {
    std::string text;
    IO::internal::itri::append_double(text, x);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)), std::bit_cast<std::uint64_t>(x))
        << text;
  }
}

TEST(Itri, LengthsOutsideTheSupportedWindowAreRefusedWithTheAdviceToRescale) {
  for (const char* length : {"1e-70", "1e70", "4.9e-324"}) {
    const std::string text = std::string("itri 1\nv V 0\nv V 1\nv V 2\ne ") + length + "\ne " + length + "\ne " +
                             length + "\nf 0 1 2 0 1 2\n";
    try {
      (void)from_itri(text);
      ADD_FAILURE() << "accepted lengths " << length;
    } catch (const IT::Intrinsic_error& e) {
      EXPECT_NE(std::string(e.what()).find("rescale"), std::string::npos) << e.what();
    }
  }
}

TEST(Itri, RemovedElementsAreRenumberedCompactly) {
  Tri tr = octahedron();
  const auto v1 = tr.insert_in_face(IT::Face_index(0), {1, 2, 3});
  const auto v2 = tr.insert_in_face(IT::Face_index(5), {2, 1, 1});
  ASSERT_TRUE(tr.remove_vertex(v1));
  ASSERT_TRUE(tr.complex().has_garbage());
  ASSERT_EQ(tr.number_of_vertices(), 7u);
  const std::string text = to_itri(tr);
  EXPECT_EQ(count(text, "v "), 7u);
  EXPECT_EQ(count(text, "e "), std::size_t(tr.number_of_edges()));
  EXPECT_EQ(count(text, "f "), std::size_t(tr.number_of_faces()));
  const auto back = from_itri(text);
  EXPECT_FALSE(back.triangulation.complex().has_garbage());
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  EXPECT_EQ(back.triangulation.check_validity(), "");
  // The surviving inserted vertex (index 7 in tr) is vertex 6 of the file, location unknown.
  ASSERT_EQ(back.vertices.size(), 7u);
  EXPECT_EQ(back.vertices[6].kind, Kind::unknown);
  EXPECT_EQ(back.vertices[6].kind_token, "U");
  (void)v2;
}

TEST(Itri, InsertedVertexLocations) {
  Tri tr = octahedron();
  const auto v = tr.insert_in_face(IT::Face_index(3), {1, 1, 2});
  // No location: v U.
  EXPECT_NE(to_itri(tr).find("\nv U\n"), std::string::npos);
  // With a callback: v F f b0 b1 b2, exactly.
  IO::Itri_write_options o;
  const std::array<double, 3> b{0.25, 0.25, 0.5};
  o.inserted_vertex_location = [&](IT::Vertex_index w) {
    EXPECT_EQ(w, v);
    return IO::Itri_vertex_record::face_point(3, b);
  };
  const std::string text = to_itri(tr, o);
  EXPECT_NE(text.find("\nv F 3 0.25 0.25 0.5\n"), std::string::npos);
  const auto back = from_itri(text);
  ASSERT_EQ(back.vertices.size(), 7u);
  EXPECT_EQ(back.vertices[6], IO::Itri_vertex_record::face_point(3, b));
  EXPECT_EQ(back.vertices[6].kind_token, "F");
  // A callback may also answer "unknown".
  o.inserted_vertex_location = [](IT::Vertex_index) { return IO::Itri_vertex_record::unknown(); };
  EXPECT_NE(to_itri(tr, o).find("\nv U\n"), std::string::npos);
  // Non-finite coordinates are refused.
  o.inserted_vertex_location = [](IT::Vertex_index) {
    return IO::Itri_vertex_record::face_point(0, {std::nan(""), 0.5, 0.5});
  };
  EXPECT_THROW(to_itri(tr, o), IT::Invalid_argument);
}

TEST(Itri, InputVertexMappingGivesFileIndices) {
  const Tri tr = octahedron();
  const std::vector<std::size_t> map{10, 11, 13, 14, 15, 17};
  IO::Itri_write_options o;
  o.input_vertex_to_file_vertex = map;
  const auto back = from_itri(to_itri(tr, o));
  ASSERT_EQ(back.vertices.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(back.vertices[i], IO::Itri_vertex_record::input_vertex(map[i]));
  const std::vector<std::size_t> short_map{1, 2, 3};
  o.input_vertex_to_file_vertex = short_map;
  EXPECT_THROW(to_itri(tr, o), IT::Invalid_argument);
}

TEST(Itri, ConstrainedEdgesRoundTrip) {
  Tri tr = octahedron();
  tr.set_constrained(IT::Edge_index(1), true);
  tr.set_constrained(IT::Edge_index(7), true);
  const std::string text = to_itri(tr);
  EXPECT_EQ(count(text, "c "), 2u);
  const auto back = from_itri(text);
  EXPECT_TRUE(back.triangulation.is_constrained(IT::Edge_index(1)));
  EXPECT_TRUE(back.triangulation.is_constrained(IT::Edge_index(7)));
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  IO::Itri_write_options o;
  o.constrained_edges = false;
  EXPECT_EQ(count(to_itri(tr, o), "c "), 0u);
}

TEST(Itri, DeltaComplexWithLoopsRoundTrips) {
  // A flat torus with one vertex, three loops and two faces.
  const std::vector<std::array<IT::size_type, 3>> faces{{0, 0, 0}, {0, 0, 0}};
  const std::vector<std::array<IT::size_type, 3>> face_edges{{0, 1, 2}, {2, 0, 1}};
  Tri tr(1, faces, face_edges, {1.0, 1.1, 1.3});
  ASSERT_EQ(tr.check_validity(), "");
  tr.flip_to_Delaunay();
  const std::string text = to_itri(tr);
  EXPECT_NE(text.find("\nf 0 0 0 "), std::string::npos);
  const auto back = from_itri(text);
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  EXPECT_EQ(back.triangulation.check_validity(), "");
}

TEST(Itri, ReaderIsForwardCompatible) {
  // Comments, blank lines, CRLF, tabs, unknown records, extra fields, unknown
  // vertex kinds, records out of the usual order.
  const std::string text =
      "itri 1 extra-header-field\r\n"
      "# a comment\r\n"
      "\r\n"
      "   # an indented comment\n"
      "f 0 1 2 0 1 2 999 trailing\n"
      "r 0 1 2 3 roundabouts of a later version\n"
      "v V 7 extra\n"
      "v\tF\t0\t0.25\t0.25\t0.5\tmore\n"
      "v S 3 0.5 some-later-location-kind\n"
      "e 3 17\n"
      "e 4 # trailing comment-like field\n"
      "e +5\n"
      "xyz\n"
      "n 1 2 3\n";
  const auto back = from_itri(text);
  EXPECT_EQ(back.ignored_records, 2u);  // "xyz" and "n"; "r" records are roundabouts (integer coordinates)
  ASSERT_EQ(back.vertices.size(), 3u);
  EXPECT_EQ(back.vertices[0], IO::Itri_vertex_record::input_vertex(7));
  EXPECT_EQ(back.vertices[1], IO::Itri_vertex_record::face_point(0, {0.25, 0.25, 0.5}));
  EXPECT_EQ(back.vertices[2].kind, Kind::unknown);
  EXPECT_EQ(back.vertices[2].kind_token, "S");
  const Tri& t = back.triangulation;
  ASSERT_EQ(t.number_of_faces(), 1u);
  EXPECT_EQ(t.length(IT::Edge_index(0)), 3.0);
  EXPECT_EQ(t.length(IT::Edge_index(1)), 4.0);
  EXPECT_EQ(t.length(IT::Edge_index(2)), 5.0);
  const auto h = t.halfedge(IT::Face_index(0));
  EXPECT_EQ(t.source(h).idx(), 0u);
  EXPECT_EQ(t.target(h).idx(), 1u);
  EXPECT_EQ(t.edge(h).idx(), 0u);
}

TEST(Itri, ParseItriGivesRawRecords) {
  std::istringstream is("itri 1\nv V 0\nv V 1\nv U\ne 1\ne 1\ne 1.5\nf 0 1 2 0 1 2\nc 2\n");
  const IO::Itri_contents c = IO::parse_itri(is);
  EXPECT_EQ(c.vertices.size(), 3u);
  EXPECT_EQ(c.lengths, (std::vector<double>{1, 1, 1.5}));
  EXPECT_EQ(c.faces.size(), 1u);
  EXPECT_EQ(c.face_edges[0], (std::array<IT::size_type, 3>{0, 1, 2}));
  EXPECT_EQ(c.constrained_edges, (std::vector<IT::size_type>{2}));
}

TEST(Itri, ExactTraitsRead) {
  const Tri tr = octahedron();
  std::istringstream is(to_itri(tr));
  const auto back = IO::read_itri<IT::Exact_intrinsic_traits<>>(is);
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  // And an exact triangulation writes its lengths rounded to double.
  const auto text = to_itri(back.triangulation);
  EXPECT_EQ(snapshot(from_itri(text).triangulation), snapshot(tr));
  EXPECT_NE(text.find("kernel exact"), std::string::npos);
}

TEST(Itri, DegenerateFacesNeedTheGeometryCheckOption) {
  const std::string text = "itri 1\nv V 0\nv V 1\nv V 2\ne 1\ne 1\ne 2\nf 0 1 2 0 1 2\n";
  EXPECT_THROW(from_itri(text), IT::Invalid_geometry);
  const auto back = from_itri(text, IT::Geometry_check::allow_degenerate_faces);
  EXPECT_EQ(back.triangulation.number_of_faces(), 1u);
}

TEST(Itri, InvalidDeltaComplexThrowsInvalidConnectivity) {
  // Edge 0 in three face sides.
  EXPECT_THROW(from_itri("itri 1\nv V 0\nv V 1\nv V 2\nv V 3\ne 1\ne 1\ne 1\ne 1\ne 1\n"
                         "f 0 1 2 0 1 2\nf 1 0 3 0 3 4\nf 0 1 3 0 3 4\n"),
               IT::Invalid_connectivity);
  // Edge 0 glued twice in the same direction.
  EXPECT_THROW(from_itri("itri 1\nv V 0\nv V 1\nv V 2\nv V 3\ne 1\ne 1\ne 1\ne 1\ne 1\n"
                         "f 0 1 2 0 1 2\nf 0 1 3 0 3 4\n"),
               IT::Invalid_connectivity);
  // Vertex 3 in no face.
  try {
    from_itri("itri 1\nv V 0\nv V 1\nv V 2\nv V 3\ne 1\ne 1\ne 1\nf 0 1 2 0 1 2\n");
    FAIL() << "no exception";
  } catch (const IT::Invalid_connectivity& e) {
    EXPECT_NE(std::string(e.what()).find("read_itri: test: "), std::string::npos) << e.what();
  }
}

struct Bad_case {
  const char* text;
  const char* expected;  // substring of the message, typically "test:LINE:"
};

TEST(Itri, MalformedInputThrowsInputErrorWithLine) {
  const std::string ok_tail = "v V 0\nv V 1\nv V 2\ne 1\ne 1\ne 1\nf 0 1 2 0 1 2\n";
  const std::vector<Bad_case> cases{
      {"", "empty"},
      {"\n", "test:1:"},
      {"# comment first\nitri 1\n", "test:1:"},
      {"itri\n", "test:1: the header has no version"},
      {"itri x\n", "test:1: bad version"},
      {"itri 3\nv V 0\n", "test:1: unsupported .itri version 3"},
      {"OFF\n3 1 0\n", "test:1: the first line must be the header"},
      {"itri 1\nv\n", "test:2:"},
      {"itri 1\nv V\n", "test:2:"},
      {"itri 1\nv V -1\n", "test:2: bad input vertex index '-1'"},
      {"itri 1\nv V 1.5\n", "test:2: bad input vertex index"},
      {"itri 1\nv F 0 0.5 0.5\n", "test:2:"},
      {"itri 1\nv F 0 0.5 nan 0.5\n", "test:2:"},
      {"itri 1\nv F 0 0.5 abc 0.5\n", "test:2: bad barycentric coordinate 'abc'"},
      {"itri 1\ne\n", "test:2:"},
      {"itri 1\n\ne abc\n", "test:3: bad edge length 'abc'"},
      {"itri 1\ne 1.5x\n", "test:2: bad edge length"},
      {"itri 1\ne -1\n", "test:2: edge 0 has a non-positive"},
      {"itri 1\ne 0\n", "test:2: edge 0 has a non-positive"},
      {"itri 1\ne 1\ne nan\n", "test:3: edge 1 has a non-positive or non-finite length 'nan'"},
      {"itri 1\ne inf\n", "test:2:"},
      {"itri 1\ne 1e999\n", "test:2:"},
      {"itri 1\nf 0 1 2 0 1\n", "test:2:"},
      {"itri 1\nf 0 1 2 0 1 x\n", "test:2: bad edge index 'x'"},
      {"itri 1\nf 0 1 99999999999 0 1 2\n", "test:2:"},
      {"itri 1\nc\n", "test:2:"},
      {"itri 1\nv V 0\nv V 1\ne 1\ne 1\ne 1\n# c\nf 0 1 2 0 1 2\n", "test:8: face 0 uses vertex 2"},
      {"itri 1\nv V 0\nv V 1\nv V 2\ne 1\ne 1\nf 0 1 2 0 1 2\n", "test:7: face 0 uses edge 2"},
      {"itri 1\nv V 0\nv V 1\nv V 2\ne 1\ne 1\ne 1\n", "no face record"},
      {"itri 1\ne 1\ne 1\ne 1\nf 0 1 2 0 1 2\n", "no vertex record"},
  };
  for (const auto& c : cases) {
    try {
      from_itri(c.text);
      ADD_FAILURE() << "no exception for:\n" << c.text;
    } catch (const IT::Input_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.expected), std::string::npos) << "message: " << what << "\nexpected: " << c.expected;
      EXPECT_EQ(what.rfind("read_itri: test", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "wrong exception type for:\n" << c.text << "\n" << e.what();
    }
  }
  // A valid file with a constrained edge out of range.
  try {
    from_itri("itri 1\n" + ok_tail + "c 3\n");
    ADD_FAILURE() << "no exception";
  } catch (const IT::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("test:9:"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(from_itri("itri 1\n" + ok_tail));
}

TEST(Itri, FileOverloads) {
  const std::filesystem::path dir = std::filesystem::path(INTRINSIC_BINARY_DIR) / "test_scratch" / "itri";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / ("octahedron_" + std::to_string(::getpid()) + ".itri")).string();
  Tri tr = octahedron();
  tr.flip_to_Delaunay();
  IO::write_itri(path, tr);
  const auto back = IO::read_itri(path);
  EXPECT_EQ(snapshot(back.triangulation), snapshot(tr));
  const auto exact = IO::read_itri<IT::Exact_intrinsic_traits<>>(path, IT::Geometry_check::strict);
  EXPECT_EQ(snapshot(exact.triangulation), snapshot(tr));
  std::filesystem::remove(path);

  try {
    IO::read_itri(path);
    ADD_FAILURE() << "no exception";
  } catch (const IT::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  // Messages of the path overload name the file and the line.
  {
    std::ofstream os(path);
    os << "itri 1\nv V 0\ne oops\n";
  }
  try {
    IO::read_itri(path);
    ADD_FAILURE() << "no exception";
  } catch (const IT::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path + "':3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(IO::write_itri((dir / "no-such-dir" / "x.itri").string(), tr), IT::Intrinsic_error);
}

// ---------------------------------------------------------------------------
// Version 2: locations in the input's own numbering and order; version 1 still read

TEST(Itri, VersionOneRecordsKeepTheirMeaningAndVersionTwoNamesEdgesByTheirEnds) {
  const std::string tail = "e 1\ne 1\ne 1\nf 0 1 2 0 1 2\n";
  const auto v1 = from_itri("itri 1\nv V 0\nv V 1\nv E 5 0.25\n" + tail);
  EXPECT_EQ(v1.version, 1u);
  EXPECT_EQ(v1.vertices[2], IO::Itri_vertex_record::halfedge_point(5, 0.25));
  const auto v2 = from_itri("itri 2\nv V 0\nv V 1\nv E 3 4 0.25\n" + tail);
  EXPECT_EQ(v2.version, 2u);
  EXPECT_EQ(v2.vertices[2], IO::Itri_vertex_record::edge_point(3, 4, 0.25));
  EXPECT_FALSE(v2.vertices[2] == IO::Itri_vertex_record::edge_point(4, 3, 0.25));
  for (const char* bad : {"v E 3 0.25", "v E 3 3 0.5", "v E 3 4 nan"})
    EXPECT_THROW(from_itri(std::string("itri 2\nv V 0\nv V 1\n") + bad + "\n" + tail), IT::Input_error) << bad;
  EXPECT_THROW(from_itri("itri 3\nv V 0\nv V 1\nv V 2\n" + tail), IT::Input_error);
  // The writer writes version 2 only: a version-1 halfedge location is refused.
  Tri tr = octahedron();
  tr.insert_in_face(IT::Face_index(0), {1, 1, 1});
  IO::Itri_write_options o;
  o.inserted_vertex_location = [](IT::Vertex_index) { return IO::Itri_vertex_record::halfedge_point(1, 0.5); };
  EXPECT_THROW(to_itri(tr, o), IT::Invalid_argument);
  o.inserted_vertex_location = [](IT::Vertex_index) { return IO::Itri_vertex_record::edge_point(0, 2, 0.5); };
  EXPECT_NE(to_itri(tr, o).find("\nv E 0 2 0.5\n"), std::string::npos);
}

using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Coordinates_tri = IT::Integer_coordinates_triangulation<IT::Filtered_intrinsic_traits>;

// A flat mesh (z = 0) written as OFF with each face listed from a corner that
// is not the one CGAL's halfedge(f) starts at, read back with read_surface_mesh.
struct Flat_file {
  std::vector<std::array<double, 2>> points{{0, 0}, {3, 0}, {6, 0.5}, {0.5, 2}, {3.5, 2.5}, {6, 3}};
  std::vector<std::array<std::size_t, 3>> faces{{1, 4, 0}, {4, 3, 0}, {2, 4, 1}, {5, 4, 2}};
  Mesh mesh;
  Flat_file() {
    const std::filesystem::path dir = std::filesystem::path(INTRINSIC_BINARY_DIR) / "test_scratch" / "itri";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / ("flat_" + std::to_string(::getpid()) + ".off")).string();
    {
      std::ofstream os(path);
      os << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
      for (const auto& q : points) os << q[0] << " " << q[1] << " 0\n";
      for (const auto& f : faces) os << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
    }
    IO::read_surface_mesh(path, mesh);
    std::filesystem::remove(path);
  }
  // The point of a record, from this file's own lists.
  std::array<double, 2> position(const IO::Itri_vertex_record& r) const {
    if (r.kind == Kind::input_vertex) return points.at(r.index);
    if (r.kind == Kind::edge_point) {
      const auto &a = points.at(r.index), &b = points.at(r.second_index);
      return {(1 - r.t) * a[0] + r.t * b[0], (1 - r.t) * a[1] + r.t * b[1]};
    }
    EXPECT_EQ(r.kind, Kind::face_point);
    std::array<double, 2> p{0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 2; ++c) p[c] += r.barycentric[k] * points.at(faces.at(r.index)[k])[c];
    return p;
  }
};

TEST(Itri, ReadSurfaceMeshStartsEachFaceHalfedgeAtTheFilesFirstCorner) {
  const Flat_file file;
  const std::vector<std::size_t> first = IO::file_order_first_vertices(file.mesh);
  ASSERT_EQ(first.size(), file.faces.size());
  for (std::size_t f = 0; f < first.size(); ++f) {
    EXPECT_EQ(first[f], file.faces[f][0]);
    // and the face's orientation follows the file's list
    const auto h = file.mesh.halfedge(Mesh::Face_index(Mesh::size_type(f)));
    EXPECT_EQ(std::size_t(file.mesh.target(file.mesh.next(h)).idx()), file.faces[f][1]);
  }
}

TEST(Itri, InsertedVerticesAreLocatedInTheFilesOrderAndReadBackWithTheirCoordinates) {
  const Flat_file file;
  Coordinates_tri tri(file.mesh);
  tri.insert_in_face(IT::Face_index(0), {0.2, 0.3, 0.5});
  tri.insert_in_face(IT::Face_index(3), {0.6, 0.1, 0.3});
  tri.split_edge(tri.halfedge(IT::Face_index(1)), 0.3);
  tri.split_edge(tri.halfedge(IT::Face_index(2)), 0.7);
  tri.flip_to_Delaunay();
  ASSERT_EQ(IT::check_validity(tri), "");
  const std::vector<std::size_t> first = IO::file_order_first_vertices(file.mesh);
  IO::Itri_write_options o;
  o.input_face_first_vertex = first;
  const std::string text = to_itri(tri, o);
  EXPECT_NE(text.find("\nv F "), std::string::npos);
  EXPECT_NE(text.find("\nv E "), std::string::npos);
  // Every length is the distance of its ends' positions computed from the file (flat input).
  const auto back = from_itri(text);
  std::vector<std::array<double, 2>> pos;
  for (const auto& r : back.vertices) pos.push_back(file.position(r));
  const Tri& t = back.triangulation;
  for (const auto e : t.edges()) {
    const auto h = t.halfedge(e);
    const auto &a = pos[t.source(h).idx()], &b = pos[t.target(h).idx()];
    EXPECT_NEAR(std::hypot(a[0] - b[0], a[1] - b[1]), t.length(e), 1e-12 * t.length(e)) << "edge " << e.idx();
  }
  // Without the face order the barycentric coordinates are in halfedge(f)'s
  // rotation, which is not the file's here: some position is wrong.
  const auto rotated = from_itri(to_itri(tri));
  bool some_length_differs = false;
  for (const auto e : t.edges()) {
    const auto h = t.halfedge(e);
    const auto a = file.position(rotated.vertices[t.source(h).idx()]), b = file.position(rotated.vertices[t.target(h).idx()]);
    some_length_differs |= std::abs(std::hypot(a[0] - b[0], a[1] - b[1]) - t.length(e)) > 1e-6 * t.length(e);
  }
  EXPECT_TRUE(some_length_differs);
  // Read back with the same face order, the coordinates are the written ones.
  const Coordinates_tri input(file.mesh);
  std::istringstream is(text);
  const auto with = IO::read_itri_with_coordinates(is, input.correspondence(), "test", IT::Geometry_check::strict, first);
  ASSERT_EQ(IT::check_validity(with.triangulation), "");
  for (const auto v : tri.vertices()) {
    const auto &l1 = tri.correspondence().vertex_location(v), &l2 = with.triangulation.correspondence().vertex_location(v);
    ASSERT_EQ(int(l1.kind), int(l2.kind));
    if (l1.is_face()) {
      EXPECT_EQ(l1.face, l2.face);
      EXPECT_EQ(l1.barycentric, l2.barycentric);
    } else if (l1.is_edge()) {
      EXPECT_EQ(l1.halfedge, l2.halfedge);
      EXPECT_EQ(l1.t, l2.t);
    }
  }
  // A face order that names no corner of a face a location uses is refused on both sides.
  std::vector<std::size_t> wrong = first;
  wrong[0] = 5;  // face 0 is (1, 4, 0) and holds the first inserted vertex
  o.input_face_first_vertex = wrong;
  EXPECT_THROW(to_itri(tri, o), IT::Invalid_argument);
  std::istringstream is2(text);
  EXPECT_THROW(IO::read_itri_with_coordinates(is2, input.correspondence(), "test", IT::Geometry_check::strict, wrong),
               IT::Input_error);
}

} // namespace
