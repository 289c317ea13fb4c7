// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `intrinsic` command-line tool, run as a subprocess (INTRINSIC_CLI_PATH)
// with stdout and stderr captured to files: the JSON line of `delaunay`, the
// .itri output, and the error contract (non-zero exit, nothing on stdout,
// exactly one line on stderr).

#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>

#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#ifndef INTRINSIC_CLI_PATH
// Built without the CLI target (INTRINSIC_BUILD_EXAMPLES=OFF): nothing to run.
TEST(Cli, Unavailable) { GTEST_SKIP() << "the intrinsic CLI target is not built"; }
#else

#include "cli_test_helpers.h"

namespace {

using namespace cli_test;
namespace IT = CGAL::Intrinsic_triangulations;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

const fs::path data_dir = fs::path(INTRINSIC_TEST_DATA_DIR);
const fs::path bad_data = data_dir / "bad";

const std::vector<std::string> required_keys{"input_vertices", "input_faces", "vertices", "edges", "faces",
                                             "flips", "non_delaunay_edges", "min_angle_deg", "max_angle_deg",
                                             "kernel", "time_ms"};

// Runs `delaunay` successfully and checks the keys and their consistency.
Json delaunay(const fs::path& input, const std::string& kernel, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"delaunay", input.string(), "--kernel", kernel};
  args.insert(args.end(), extra.begin(), extra.end());
  const Cli_run r = run_cli(args);
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.err.empty());
  Json j;
  try {
    j = r.json();
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
    return j;
  }
  for (const auto& k : required_keys) EXPECT_TRUE(j.has(k)) << "missing key " << k;
  if (!std::all_of(required_keys.begin(), required_keys.end(), [&](const std::string& k) { return j.has(k); }))
    return j;
  EXPECT_EQ(j["kernel"].str, kernel);
  EXPECT_EQ(j["command"].str, "delaunay");
  EXPECT_EQ(j["input"].str, input.string());
  // Flips change neither the vertices nor the counts.
  EXPECT_EQ(j["vertices"].count(), j["input_vertices"].count());
  EXPECT_EQ(j["faces"].count(), j["input_faces"].count());
  EXPECT_EQ(j["edges"].count(), j["input_edges"].count());
  EXPECT_LE(j["non_delaunay_edges"].count(), j["edges"].count());
  EXPECT_LE(j["input_non_delaunay_edges"].count(), j["edges"].count());
  EXPECT_GT(j["faces"].count(), 0u);
  // 3F = 2E - boundary edges.
  EXPECT_EQ(3 * j["faces"].count(), 2 * j["edges"].count() - j["boundary_edges"].count());
  const double amin = j["min_angle_deg"].number(), amax = j["max_angle_deg"].number();
  EXPECT_GE(amin, 0);
  EXPECT_LE(amin, 60 + 1e-9);
  EXPECT_GE(amax, 60 - 1e-9);
  EXPECT_LE(amax, 180);
  // The Delaunay triangulation maximizes the minimum angle.
  EXPECT_GE(amin, j["input_min_angle_deg"].number() - 1e-9);
  const Json& t = j["time_ms"];
  for (const char* k : {"load", "build", "flip"}) {
    EXPECT_TRUE(t.has(k)) << "time_ms." << k;
    if (t.has(k)) {
      EXPECT_GE(t[k].number(), 0);
    }
  }
  EXPECT_TRUE(j.has("repairs"));
  if (j.has("repairs")) {
    EXPECT_EQ(j["repairs"].type, Json::Type::object);
  }
  return j;
}

// The triangulation as the .itri format sees it (compact numbering, faces
// from halfedge(f), lengths as bit patterns).
struct Snapshot {
  std::size_t vertices = 0;
  std::vector<std::array<std::size_t, 6>> faces;
  std::vector<std::uint64_t> length_bits;
  bool operator==(const Snapshot&) const = default;
};

template <class T>
Snapshot snapshot(const T& tr) {
  Snapshot s;
  std::vector<std::size_t> vnew(tr.complex().vertex_capacity(), 0), enew(tr.complex().edge_capacity(), 0);
  for (const auto v : tr.vertices()) vnew[v.idx()] = s.vertices++;
  std::size_t k = 0;
  for (const auto e : tr.edges()) {
    enew[e.idx()] = k++;
    s.length_bits.push_back(std::bit_cast<std::uint64_t>(T::Traits_type::to_double(tr.length(e))));
  }
  for (const auto f : tr.faces()) {
    const auto h0 = tr.halfedge(f), h1 = tr.next(h0), h2 = tr.next(h1);
    s.faces.push_back({vnew[tr.source(h0).idx()], vnew[tr.source(h1).idx()], vnew[tr.source(h2).idx()],
                       enew[tr.edge(h0).idx()], enew[tr.edge(h1).idx()], enew[tr.edge(h2).idx()]});
  }
  return s;
}

// CGAL's CORE (extLong arithmetic, used by CORE::Expr when deciding signs of
// deep expressions) relies on signed integer overflow, which UBSan reports as
// fatal in sanitizer builds. Exact-kernel runs that reach it are skipped there.
const bool sanitized_build = cli_test::cli_is_sanitized();

bool corpus_available(const std::string& name) {
  return fs::exists(fs::path(INTRINSIC_CGAL_MESHES_DIR) / name);
}

// The top-level keys of a one-line JSON object, in their order (the Json
// reader keeps objects in a std::map, which loses it).
std::vector<std::string> top_level_keys(const std::string& line) {
  std::vector<std::string> keys;
  int depth = 0;
  bool in_string = false, expect_key = false;
  std::string current;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      if (c == '\\') {
        current += line[++i];
      } else if (c == '"') {
        in_string = false;
        if (expect_key) keys.push_back(current);
        expect_key = false;
      } else {
        current += c;
      }
    } else if (c == '"') {
      in_string = true;
      current.clear();
    } else if (c == '{' || c == '[') {
      expect_key = ++depth == 1 && c == '{';
    } else if (c == '}' || c == ']') {
      --depth;
    } else if (c == ',') {
      expect_key = depth == 1;
    }
  }
  return keys;
}

// The order of the keys is part of the CLI's contract (doc/cli.md): every
// command, with every optional key present.
TEST(Cli, JsonTopLevelKeysComeInTheContractOrderForEveryCommand) {
  const std::string mesh = (cli_data / "blob.off").string();
  const std::string itri = scratch_file("keys", ".itri").string(), sub = scratch_file("keys", ".off").string(),
                    mtx = scratch_file("keys", ".mtx").string();
  const std::vector<std::string> input_keys{"command",        "input",       "format",      "kernel",
                                            "file_vertices",  "file_faces",  "input_vertices", "input_faces",
                                            "input_edges"};
  const std::vector<std::string> counts{"vertices", "edges", "faces", "boundary_edges", "degenerate_faces",
                                        "input_non_delaunay_edges"};
  const std::vector<std::string> delaunay_keys{"flips", "non_delaunay_edges", "non_delaunay_edges_native",
                                               "non_delaunay_edges_rounded"};
  const std::vector<std::string> angles{"input_min_angle_deg", "min_angle_deg", "max_angle_deg"};
  const std::vector<std::string> options{"mollify_epsilon", "mollify_delta", "valid", "out"};
  const std::vector<std::string> subdivision{"common_subdivision_vertices", "common_subdivision_edges",
                                             "common_subdivision_faces"};
  const std::vector<std::string> last{"repairs", "time_ms"};
  const auto concat = [](std::initializer_list<std::vector<std::string>> parts) {
    std::vector<std::string> v;
    for (const auto& p : parts) v.insert(v.end(), p.begin(), p.end());
    return v;
  };
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases{
      {{"delaunay", mesh, "--mollify", "--check", "--out", itri, "--common-subdivision", sub},
       concat({input_keys, counts, delaunay_keys, angles, options, subdivision, {"locations_refer_to"}, last})},
      {{"refine", mesh, "--mollify", "--check", "--out", itri, "--odt", "1", "--max-circumradius", "1",
        "--common-subdivision", sub},
       concat({input_keys, counts, delaunay_keys, angles,
               {"min_angle_bound_deg", "inserted_vertices", "circumcenter_insertions", "segment_splits",
                "removed_vertices", "rejected_circumcenters", "skipped_faces", "max_insertions_reached",
                "bad_faces_left", "min_angle_refinable_deg", "exempt_faces", "exempt_faces_by_reason",
                "max_circumradius", "odt"},
               options, subdivision, {"correspondence", "locations_refer_to"}, last})},
      {{"simplify", mesh, "--target-vertices", "30", "--mollify", "--check", "--out", itri, "--prolongation", mtx},
       concat({input_keys, {"target_vertices", "cost"}, counts,
               {"flips", "non_delaunay_edges", "removed_vertices", "skipped", "skipped_vertices"}, angles, options,
               {"prolongation", "correspondence", "locations_refer_to"}, last})},
      {{"delaunay", mesh}, concat({input_keys, counts, delaunay_keys, angles, last})}};
  for (const auto& [args, expected] : cases) {
    const Cli_run r = run_cli(args);
    SCOPED_TRACE(describe(r));
    ASSERT_EQ(r.status, 0);
    const auto lines = r.out_lines();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(top_level_keys(lines[0]), expected);
  }
  for (const auto& p : {itri, sub, mtx}) fs::remove(p);
}

// ---------------------------------------------------------------------------
// Help and version

TEST(Cli, HelpAndVersion) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"-h"}, {"help"}, {"help", "delaunay"}, {"delaunay", "--help"},
        {"delaunay", "x.off", "-h"}}) {
    const Cli_run r = run_cli(args);
    SCOPED_TRACE(describe(r));
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(r.err.empty());
    EXPECT_NE(r.out.find("usage: intrinsic"), std::string::npos);
    EXPECT_NE(r.out.find("delaunay"), std::string::npos);
  }
  const Cli_run d = run_cli({"help", "delaunay"});
  for (const char* s : {"--kernel", "filtered", "double", "exact", "--out", "--mollify"})
    EXPECT_NE(d.out.find(s), std::string::npos) << s;
  const Cli_run v = run_cli({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_TRUE(v.err.empty());
  ASSERT_EQ(v.out_lines().size(), 1u);
  EXPECT_EQ(v.out.rfind("intrinsic ", 0), 0u);
}

// ---------------------------------------------------------------------------
// JSON output

TEST(Cli, JsonKeysAndConsistencyOnSmallMeshes) {
  for (const char* name : {"wavy.off", "blob.off", "quads.obj", "isolated_vertex.off"}) {
    for (const char* kernel : {"filtered", "double", "exact"}) {
      SCOPED_TRACE(std::string(name) + " --kernel " + kernel);
      const Json j = delaunay(cli_data / name, kernel);
      if (!j.has("non_delaunay_edges")) continue;
      EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
      EXPECT_EQ(j["non_delaunay_edges_native"].count(), 0u);
      EXPECT_EQ(j["degenerate_faces"].count(), 0u);
    }
  }
}

TEST(Cli, FlipsAndCountsOfTheWavyMesh) {
  const Json j = delaunay(cli_data / "wavy.off", "filtered");
  ASSERT_TRUE(j.has("flips"));
  EXPECT_EQ(j["input_vertices"].count(), 49u);
  EXPECT_EQ(j["input_faces"].count(), 72u);
  EXPECT_EQ(j["file_vertices"].count(), 49u);
  EXPECT_EQ(j["file_faces"].count(), 72u);
  EXPECT_EQ(j["edges"].count(), 120u);
  EXPECT_EQ(j["boundary_edges"].count(), 24u);
  EXPECT_GT(j["input_non_delaunay_edges"].count(), 0u);
  EXPECT_GE(j["flips"].count(), j["input_non_delaunay_edges"].count());
  EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
  EXPECT_GT(j["min_angle_deg"].number(), j["input_min_angle_deg"].number());
  EXPECT_EQ(j["format"].str, "off");
  EXPECT_FALSE(j["repairs"]["changed"].b);
  EXPECT_FALSE(j.has("mollify_epsilon"));
}

TEST(Cli, AllFormatsGiveTheSameResult) {
  const Json ref = delaunay(cli_data / "wavy.off", "filtered");
  ASSERT_TRUE(ref.has("flips"));
  for (const char* name : {"wavy.obj", "wavy.ply", "wavy.stl"}) {
    SCOPED_TRACE(name);
    const Json j = delaunay(cli_data / name, "filtered");
    if (!j.has("flips")) continue;
    for (const char* k : {"input_vertices", "input_faces", "edges", "flips", "input_non_delaunay_edges",
                          "non_delaunay_edges"})
      EXPECT_EQ(j[k].count(), ref[k].count()) << k;
    EXPECT_EQ(j["min_angle_deg"].number(), ref["min_angle_deg"].number());
    EXPECT_EQ(j["max_angle_deg"].number(), ref["max_angle_deg"].number());
  }
}

TEST(Cli, KernelsAgreeOnGenericInput) {
  const Json f = delaunay(cli_data / "wavy.off", "filtered");
  const Json d = delaunay(cli_data / "wavy.off", "double");
  const Json e = delaunay(cli_data / "wavy.off", "exact");
  ASSERT_TRUE(f.has("flips") && d.has("flips") && e.has("flips"));
  EXPECT_EQ(f["flips"].count(), e["flips"].count());
  EXPECT_EQ(f["flips"].count(), d["flips"].count());
  EXPECT_NEAR(f["min_angle_deg"].number(), e["min_angle_deg"].number(), 1e-9);
  EXPECT_NEAR(f["max_angle_deg"].number(), e["max_angle_deg"].number(), 1e-9);
}

TEST(Cli, PolygonsAreTriangulated) {
  const Json j = delaunay(cli_data / "quads.obj", "filtered");
  ASSERT_TRUE(j.has("repairs"));
  EXPECT_EQ(j["file_faces"].count(), 12u);
  EXPECT_EQ(j["input_faces"].count(), 24u);
  EXPECT_EQ(j["repairs"]["triangulated_polygons"].count(), 12u);
  EXPECT_EQ(j["format"].str, "obj");
}

TEST(Cli, DefaultKernelIsFiltered) {
  const Cli_run r = run_cli({"delaunay", (cli_data / "blob.off").string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["kernel"].str, "filtered");
  // --kernel=K and options before the input work too.
  const Cli_run s = run_cli({"delaunay", "--kernel=double", (cli_data / "blob.off").string()});
  ASSERT_EQ(s.status, 0) << describe(s);
  EXPECT_EQ(s.json()["kernel"].str, "double");
}

TEST(Cli, MollifyHandlesExactlyDegenerateFaces) {
  const fs::path input = cli_data / "collinear_face.off";
  for (const std::string kernel : {"filtered", "double", "exact"}) {
    SCOPED_TRACE(kernel);
    if (kernel == "exact" && sanitized_build) continue;  // CORE's extLong overflow, see sanitized_build
    expect_error({"delaunay", input.string(), "--kernel", kernel}, "--mollify");
    const Json j = delaunay(input, kernel, {"--mollify"});
    if (!j.has("mollify_epsilon")) continue;
    EXPECT_GT(j["mollify_epsilon"].number(), 0);
    EXPECT_LT(j["mollify_epsilon"].number(), 1e-3);
    EXPECT_EQ(j["degenerate_faces"].count(), 1u);
    EXPECT_EQ(j["repairs"]["degenerate_triangles"].count(), 1u);
    EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
    EXPECT_GE(j["flips"].count(), 1u);  // the edge under the flat angle is flipped
    EXPECT_GT(j["min_angle_deg"].number(), 1.0);
  }
  // A mesh without degenerate faces is mollified by 0.
  const Json j = delaunay(cli_data / "blob.off", "filtered", {"--mollify"});
  ASSERT_TRUE(j.has("mollify_epsilon"));
  EXPECT_EQ(j["mollify_epsilon"].number(), 0);
  // --mollify-delta implies --mollify.
  const Json k = delaunay(input, "filtered", {"--mollify-delta", "1e-3"});
  ASSERT_TRUE(k.has("mollify_epsilon"));
  EXPECT_GT(k["mollify_epsilon"].number(), j["mollify_epsilon"].number());
}

TEST(Cli, CheckOption) {
  const Json j = delaunay(cli_data / "wavy.off", "filtered", {"--check"});
  ASSERT_TRUE(j.has("valid"));
  EXPECT_TRUE(j["valid"].b);
}

// ---------------------------------------------------------------------------
// --out

TEST(Cli, OutWritesAnItriThatReadsBackIdentically) {
  for (const char* name : {"wavy.off", "blob.off", "quads.obj"}) {
    SCOPED_TRACE(name);
    const fs::path input = cli_data / name;
    const fs::path out = scratch_file("out", ".itri");
    const Json j = delaunay(input, "filtered", {"--out", out.string()});
    ASSERT_TRUE(j.has("out"));
    EXPECT_EQ(j["out"].str, out.string());
    ASSERT_TRUE(fs::exists(out));
    EXPECT_EQ(slurp(out).rfind("itri 2\n", 0), 0u);
    const auto back = IT::IO::read_itri(out.string());
    const auto& t = back.triangulation;
    EXPECT_EQ(t.number_of_vertices(), j["vertices"].count());
    EXPECT_EQ(t.number_of_edges(), j["edges"].count());
    EXPECT_EQ(t.number_of_faces(), j["faces"].count());
    EXPECT_EQ(t.number_of_non_Delaunay_edges(), j["non_delaunay_edges"].count());
    EXPECT_EQ(t.check_validity(), "");
    // The same computation in the library gives the same triangulation, bit for bit.
    Mesh mesh;
    IT::IO::Read_options ro;
    ro.allow_non_manifold_vertex_split = false;
    const IT::IO::Read_report rep = IT::IO::read_surface_mesh(input.string(), mesh, ro);
    IT::Intrinsic_triangulation<IT::Filtered_intrinsic_traits> ref(mesh);
    EXPECT_EQ(ref.flip_to_Delaunay(), j["flips"].count());
    EXPECT_TRUE(snapshot(t) == snapshot(ref));
    // v V records give the file vertex of each input vertex.
    ASSERT_EQ(back.vertices.size(), rep.vertex_to_file_vertex.size());
    for (std::size_t i = 0; i < back.vertices.size(); ++i)
      EXPECT_EQ(back.vertices[i], IT::IO::Itri_vertex_record::input_vertex(rep.vertex_to_file_vertex[i]));
    fs::remove(out);
  }
}

TEST(Cli, OutUsesFileVertexIndices) {
  const fs::path out = scratch_file("isolated", ".itri");
  const Json j = delaunay(cli_data / "isolated_vertex.off", "filtered", {"-o", out.string()});
  ASSERT_TRUE(j.has("repairs"));
  EXPECT_EQ(j["file_vertices"].count(), 5u);
  EXPECT_EQ(j["input_vertices"].count(), 4u);
  EXPECT_EQ(j["repairs"]["removed_isolated_vertices"].count(), 1u);
  const auto back = IT::IO::read_itri(out.string());
  ASSERT_EQ(back.vertices.size(), 4u);
  const std::array<std::size_t, 4> file_index{0, 1, 3, 4};  // file vertex 2 is isolated
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(back.vertices[i], IT::IO::Itri_vertex_record::input_vertex(file_index[i]));
  fs::remove(out);
}

TEST(Cli, OutWithEveryKernel) {
  for (const char* kernel : {"double", "exact"}) {
    SCOPED_TRACE(kernel);
    const fs::path out = scratch_file(kernel, ".itri");
    const Json j = delaunay(cli_data / "wavy.off", kernel, {"--out", out.string()});
    ASSERT_TRUE(j.has("edges"));
    const auto back = IT::IO::read_itri(out.string());
    EXPECT_EQ(back.triangulation.number_of_edges(), j["edges"].count());
    // non_delaunay_edges is the filtered predicate on the stored lengths as
    // doubles, i.e. exactly what a filtered triangulation read back reports.
    EXPECT_EQ(back.triangulation.number_of_non_Delaunay_edges(), j["non_delaunay_edges"].count());
    const std::string text = slurp(out);
    EXPECT_NE(text.find(std::string("kernel ") + kernel), std::string::npos);
    fs::remove(out);
  }
}

TEST(Cli, MollifiedOutput) {
  const fs::path out = scratch_file("mollified", ".itri");
  const Json j = delaunay(cli_data / "collinear_face.off", "filtered", {"--mollify", "--out", out.string()});
  ASSERT_TRUE(j.has("mollify_epsilon"));
  const auto back = IT::IO::read_itri(out.string());  // strict: no degenerate face left
  EXPECT_EQ(back.triangulation.number_of_faces(), 4u);
  EXPECT_EQ(back.triangulation.number_of_non_Delaunay_edges(), 0u);
  fs::remove(out);
}

// ---------------------------------------------------------------------------
// Errors: non-zero exit, nothing on stdout, exactly one line on stderr.

TEST(Cli, UsageErrors) {
  const std::string mesh = (cli_data / "blob.off").string();
  expect_error({}, "missing command");
  expect_error({"frobnicate"}, "unknown command 'frobnicate'");
  expect_error({"--frobnicate"}, "'--frobnicate'");
  expect_error({"help", "frobnicate"}, "unknown command 'frobnicate'");
  expect_error({"delaunay"}, "missing input");
  expect_error({"delaunay", mesh, "--frobnicate"}, "unknown option '--frobnicate'");
  expect_error({"delaunay", mesh, "-x"}, "unknown option '-x'");
  expect_error({"delaunay", mesh, "--kernel", "foo"},
               "unknown kernel 'foo' (expected filtered, double or exact)");
  expect_error({"delaunay", mesh, "--kernel=Exact"}, "unknown kernel 'Exact'");
  expect_error({"delaunay", mesh, "--kernel"}, "'--kernel' needs a value");
  expect_error({"delaunay", mesh, "--kernel="}, "'--kernel' needs a value");
  expect_error({"delaunay", mesh, "--kernel", "--mollify"}, "'--kernel' needs a value");
  expect_error({"delaunay", mesh, "--out"}, "'--out' needs a value");
  expect_error({"delaunay", mesh, "--mollify-delta", "-1"}, "--mollify-delta");
  expect_error({"delaunay", mesh, "--mollify-delta", "abc"}, "--mollify-delta");
  expect_error({"delaunay", mesh, mesh}, "unexpected argument");
  // Usage errors exit with status 2.
  EXPECT_EQ(run_cli({"delaunay", mesh, "--kernel", "foo"}).status, 2);
}

TEST(Cli, InputErrors) {
  expect_error({"delaunay", (cli_data / "does_not_exist.off").string()}, "does_not_exist.off");
  expect_error({"delaunay", cli_data.string()});  // a directory
  expect_error({"delaunay", (cli_data / "generate.py").string()});  // unknown extension
  if (fs::exists(bad_data)) {
    expect_error({"delaunay", (bad_data / "empty.off").string()}, "empty.off");
    expect_error({"delaunay", (bad_data / "garbage.off").string()}, "garbage.off");
    expect_error({"delaunay", (bad_data / "nan.off").string()}, "nan.off");
    expect_error({"delaunay", (bad_data / "non_manifold_edge.off").string()}, "non-manifold");
    expect_error({"delaunay", (bad_data / "zero_length_edge.off").string()}, "zero-length edge");
  }
  // Files written here so that the test does not depend on other suites' data.
  const auto write = [](const std::string& stem, const std::string& content) {
    const fs::path p = scratch_file(stem, ".off");
    std::ofstream(p, std::ios::binary) << content;
    return p;
  };
  const std::string tet_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const std::vector<std::pair<fs::path, std::string>> cases{
      {write("empty", ""), "empty"},
      {write("garbage", "\x01\x02 this is not a mesh\n\xff\xfe"), "garbage"},
      {write("nan", "OFF\n4 4 0\n0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + tet_faces), "non-finite"},
      {write("inf", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 inf\n0 0 1\n" + tet_faces), "non-finite"},
      {write("nonmanifold", "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
       "non-manifold"},
      {write("zerolength", "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1 0 0\n3 0 1 2\n3 0 2 3\n3 1 4 2\n"),
       "zero-length edge"},
      {write("noface", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), ""},
      {write("truncated", "OFF\n4 4 0\n0 0 0\n1 0 0\n"), ""},
      {write("badindex", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), ""},
  };
  for (const auto& [path, needle] : cases) {
    SCOPED_TRACE(path.string());
    expect_error({"delaunay", path.string()}, needle);
    for (const char* kernel : {"double", "exact"}) expect_error({"delaunay", path.string(), "--kernel", kernel});
    fs::remove(path);
  }
}

TEST(Cli, NonManifoldInputCanBeRepairedOnRequest) {
  const fs::path p = scratch_file("nonmanifold", ".off");
  std::ofstream(p) << "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const Json j = delaunay(p, "filtered", {"--allow-non-manifold"});
  ASSERT_TRUE(j.has("repairs"));
  EXPECT_TRUE(j["repairs"]["repaired"].b);
  EXPECT_GT(j["input_vertices"].count(), 5u);  // vertices duplicated along the non-manifold edge
  fs::remove(p);
}

// --tufted keeps the edge of three triangles: the cover is a sphere with the
// five input vertices, each triangle twice, and the mass is the soup's area.
Json delaunay_tufted(const fs::path& input, const std::string& kernel) {
  const Cli_run r = run_cli({"delaunay", input.string(), "--tufted", "--kernel", kernel});
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.err.empty());
  Json j = r.json();
  for (const char* k : {"command", "input", "format", "kernel", "tufted", "file_vertices", "file_faces",
                        "input_vertices", "input_faces", "input_edges", "input_boundary_edges", "non_manifold_edges",
                        "non_manifold_vertices", "degenerate_faces", "cover_vertices", "cover_edges", "cover_faces",
                        "flips", "non_delaunay_edges", "laplacian_nonnegative_weights", "laplacian_min_weight", "area",
                        "repairs", "time_ms"})
    EXPECT_TRUE(j.has(k)) << "missing key " << k;
  EXPECT_EQ(j["kernel"].str, kernel);
  // The cover is closed: 3 F = 2 E.
  EXPECT_EQ(3 * j["cover_faces"].count(), 2 * j["cover_edges"].count());
  EXPECT_EQ(j["cover_faces"].count(), 2 * j["input_faces"].count());
  return j;
}

TEST(Cli, TuftedKeepsNonManifoldInput) {
  const fs::path p = scratch_file("tufted", ".off");
  std::ofstream(p) << "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  for (const char* kernel : {"filtered", "double", "exact"}) {
    SCOPED_TRACE(kernel);
    const Json j = delaunay_tufted(p, kernel);
    EXPECT_TRUE(j["tufted"].b);
    EXPECT_EQ(j["input_vertices"].count(), 5u);
    EXPECT_EQ(j["input_edges"].count(), 7u);
    EXPECT_EQ(j["non_manifold_edges"].count(), 1u);
    EXPECT_EQ(j["non_manifold_vertices"].count(), 2u);
    EXPECT_EQ(j["cover_vertices"].count(), 5u);
    EXPECT_EQ(j["cover_edges"].count(), 9u);
    EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
    EXPECT_TRUE(j["laplacian_nonnegative_weights"].b);
    EXPECT_NEAR(j["area"].number(), 1.5, 1e-12);
  }
  expect_usage_error(run_cli({"delaunay", p.string(), "--tufted", "--out", scratch_file("t", ".itri").string()}));
  fs::remove(p);
  if (!corpus_available("pig.stl")) return;
  const Json pig = delaunay_tufted(fs::path(INTRINSIC_CGAL_MESHES_DIR) / "pig.stl", "filtered");
  EXPECT_GT(pig["non_manifold_vertices"].count(), 0u);
  EXPECT_GT(pig["flips"].count(), 0u);
  EXPECT_TRUE(pig["laplacian_nonnegative_weights"].b);
}

TEST(Cli, NoRepairRejectsFilesNeedingRepair) {
  if (!fs::exists(bad_data / "inconsistent_orientation.off")) GTEST_SKIP() << "no test/data/bad";
  expect_error({"delaunay", (bad_data / "inconsistent_orientation.off").string(), "--no-repair"});
  const Json j = delaunay(bad_data / "inconsistent_orientation.off", "filtered");
  ASSERT_TRUE(j.has("repairs"));
  EXPECT_TRUE(j["repairs"]["repaired"].b);
}

TEST(Cli, UnwritableOutputIsAnErrorWithNothingOnStdout) {
  expect_error({"delaunay", (cli_data / "blob.off").string(), "--out",
                (scratch_dir() / "no_such_dir" / "x.itri").string()},
               "x.itri");
}

// ---------------------------------------------------------------------------
// Corpus meshes (CGAL's data set), when available

TEST(Cli, CorpusMeshesFiltered) {
  const std::vector<std::string> names{"elephant.off", "mpi.off", "cube.off", "sphere.off", "knot1.off",
                                       "cheese.off", "3torus.off", "P.off", "hole.off"};
  std::size_t ran = 0;
  for (const auto& name : names) {
    if (!corpus_available(name)) continue;
    SCOPED_TRACE(name);
    const Json j = delaunay(fs::path(INTRINSIC_CGAL_MESHES_DIR) / name, "filtered");
    if (j.has("non_delaunay_edges")) {
      EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
    }
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "CGAL data meshes not found in " << INTRINSIC_CGAL_MESHES_DIR;
}

TEST(Cli, CorpusMeshesExact) {
  // Small meshes without exactly cocircular diamonds: with those (cube.off,
  // planar meshes) the exact triangulation is Delaunay but rounding its
  // lengths to double can make the filtered count non-zero.
  if (sanitized_build) GTEST_SKIP() << "CORE's extLong overflows (UBSan) on these inputs";
  const std::vector<std::string> names{"blob.off", "ellipsoid.off", "fold.off", "3torus.off", "pyramid.off"};
  std::size_t ran = 0;
  for (const auto& name : names) {
    if (!corpus_available(name)) continue;
    SCOPED_TRACE(name);
    const Json j = delaunay(fs::path(INTRINSIC_CGAL_MESHES_DIR) / name, "exact");
    if (j.has("non_delaunay_edges")) {
      EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
      EXPECT_EQ(j["non_delaunay_edges_native"].count(), 0u);
    }
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "CGAL data meshes not found in " << INTRINSIC_CGAL_MESHES_DIR;
}

TEST(Cli, CorpusDegenerateMeshNeedsMollify) {
  if (!corpus_available("degtri_sliding.off")) GTEST_SKIP() << "CGAL data meshes not found";
  const fs::path p = fs::path(INTRINSIC_CGAL_MESHES_DIR) / "degtri_sliding.off";
  expect_error({"delaunay", p.string()}, "--mollify");
  const Json j = delaunay(p, "filtered", {"--mollify"});
  ASSERT_TRUE(j.has("mollify_epsilon"));
  EXPECT_GT(j["mollify_epsilon"].number(), 0);
  EXPECT_EQ(j["non_delaunay_edges"].count(), 0u);
}

} // namespace

#endif // INTRINSIC_CLI_PATH
