// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic view`, run as a subprocess: one self-contained HTML page (three.js
// inside, no network), a scene that agrees with the JSON line (counts, marked
// vertices, the smallest angles of the colouring), intrinsic edges traced on
// the input (on a flat input each is a straight segment), the simplified
// triangulation's coarse edges drawn through the tracked points (straight on a flat input), the signposts' page
// against the integer coordinates' (the same counts), the default page name, usage
// errors; and, in headless Chromium, the page's marker and a picture that is
// not blank (its PNG screenshot decoded with zlib).

#include <gtest/gtest.h>

#ifdef INTRINSIC_CLI_PATH

#include "cli_test_helpers.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace cli_test;

const fs::path blob = cli_data / "blob.off";

// The scene block of a page, parsed.
Json page_scene(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"scene\">";
  const auto a = html.find(open);
  if (a == std::string::npos) throw std::runtime_error("no scene block in the page");
  const auto b = html.find("</script>", a);
  std::string text = html.substr(a + open.size(), b - a - open.size());
  return Json_parser(text).parse_document();
}

std::vector<double> numbers(const Json& a) {
  std::vector<double> v;
  for (const Json& x : a.arr) v.push_back(x.type == Json::Type::null ? std::nan("") : x.number());
  return v;
}

// A flat sheared grid, every parallelogram split by its long diagonal: not
// Delaunay, so the flipped edges cross input edges.
fs::path sheared_grid() {
  const fs::path p = scratch_file("sheared_grid", ".off");
  std::ofstream os(p);
  const int n = 6;
  os << "OFF\n" << n * n << ' ' << 2 * (n - 1) * (n - 1) << " 0\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) os << i + 0.8 * j << ' ' << 0.35 * j << " 0\n";
  const auto id = [&](int i, int j) { return j * n + i; };
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      os << "3 " << id(i, j) << ' ' << id(i + 1, j) << ' ' << id(i + 1, j + 1) << '\n';
      os << "3 " << id(i, j) << ' ' << id(i + 1, j + 1) << ' ' << id(i, j + 1) << '\n';
    }
  return p;
}

struct View_run {
  Cli_run run;
  Json json;
  std::string html;
  Json scene;
};

// Runs `intrinsic view ARGS --out PAGE` and reads the page (removed after unless `keep_page`).
View_run run_view(std::vector<std::string> args, const fs::path& page, bool keep_page = false) {
  args.insert(args.begin(), "view");
  args.push_back("--out");
  args.push_back(page.string());
  View_run v;
  v.run = run_cli(args);
  if (v.run.status != 0) throw std::runtime_error("intrinsic view failed:\n" + describe(v.run));
  v.json = v.run.json();
  v.html = slurp(page);
  v.scene = page_scene(v.html);
  if (!keep_page) fs::remove(page);
  return v;
}

TEST(CliView, WritesOneSelfContainedPageThatAgreesWithTheJsonLine) {
  const fs::path page = scratch_file("blob", ".html");
  const View_run v = run_view({blob.string()}, page, true);
  const Json& j = v.json;
  EXPECT_EQ(j["command"].str, "view");
  EXPECT_EQ(j["mode"].str, "delaunay");
  EXPECT_TRUE(j["edges_traced"].b);
  EXPECT_EQ(j["out"].str, page.string());
  EXPECT_EQ(j["page_bytes"].count(), fs::file_size(page));
  fs::remove(page);
  EXPECT_FALSE(j["three_js_version"].str.empty());
  EXPECT_EQ(j["inserted_vertices"].count(), 0u);
  EXPECT_EQ(j["vertices"].count(), j["input_vertices"].count());

  // Self-contained: three.js in an import map of data: URLs, no external script, style or link.
  EXPECT_NE(v.html.find("<script type=\"importmap\">{\"imports\":{\"three\":\"data:text/javascript;base64,"),
            std::string::npos);
  EXPECT_EQ(v.html.find("<script src"), std::string::npos);
  EXPECT_EQ(v.html.find("<link"), std::string::npos);
  EXPECT_EQ(v.html.find("\"three\":\"http"), std::string::npos);

  const Json& legend = v.scene["legend"];
  EXPECT_EQ(legend["input_vertices"].count(), j["input_vertices"].count());
  EXPECT_EQ(legend["input_faces"].count(), j["input_faces"].count());
  EXPECT_EQ(legend["intrinsic_vertices"].count(), j["vertices"].count());
  EXPECT_EQ(legend["intrinsic_faces"].count(), j["faces"].count());
  EXPECT_EQ(legend["intrinsic_edges"].count(), j["edges"].count());
  EXPECT_EQ(legend["flips"].count(), j["flips"].count());
  EXPECT_NEAR(legend["smallest_angle_deg"].number(), j["min_angle_deg"].number(), 1e-9);
  EXPECT_TRUE(v.scene["markedPoints"].arr.empty());

  // One polyline per intrinsic edge, one colour per triangle of the common subdivision's faces.
  EXPECT_EQ(v.scene["edgeOffsets"].arr.size(), j["edges"].count() + 1);
  const std::vector<double> angles = numbers(v.scene["triangleAngles"]);
  EXPECT_EQ(v.scene["triangles"].arr.size(), 3 * angles.size());
  EXPECT_GE(angles.size(), j["common_subdivision_faces"].count());
  // Each colour is the smallest angle of a triangle: at least the smallest of all, at most 60 degrees.
  for (const double a : angles) {
    EXPECT_GE(a, j["min_angle_deg"].number() - 1e-3);
    EXPECT_LE(a, 60 + 1e-3);
  }
  EXPECT_NEAR(*std::min_element(angles.begin(), angles.end()), j["min_angle_deg"].number(), 1e-3);
}

// Checks that every polyline of the scene's edges runs straight and forward from
// its first point to its last, in the plane z = 0; returns the number of
// points between the ends (crossings).
std::size_t expect_straight_polylines(const View_run& v) {
  const std::vector<double> P = numbers(v.scene["positions"]);
  const std::vector<double> pts = numbers(v.scene["edgePoints"]), off = numbers(v.scene["edgeOffsets"]);
  EXPECT_GT(off.size(), 1u);
  std::size_t crossings = 0;
  for (std::size_t e = 0; e + 1 < off.size(); ++e) {
    const auto a = std::size_t(off[e]), b = std::size_t(off[e + 1]);
    EXPECT_GE(b - a, 2u);
    if (b - a < 2) continue;
    crossings += b - a - 2;
    const auto at = [&](std::size_t k, int c) { return P[3 * std::size_t(pts[k]) + c]; };
    const double dx = at(b - 1, 0) - at(a, 0), dy = at(b - 1, 1) - at(a, 1), len = std::hypot(dx, dy);
    double along = 0;
    for (std::size_t k = a; k < b; ++k) {
      EXPECT_NEAR(at(k, 2), 0, 1e-6);
      const double px = at(k, 0) - at(a, 0), py = at(k, 1) - at(a, 1);
      EXPECT_NEAR((px * dy - py * dx) / len, 0, 1e-5) << "polyline " << e << " leaves its line";
      const double t = (px * dx + py * dy) / len;
      EXPECT_GE(t, along - 1e-5) << "polyline " << e << " goes back";
      along = t;
    }
  }
  return crossings;
}

// On a flat input the intrinsic edges are straight segments of the plane: each
// traced polyline runs straight from its first point to its last, with either
// correspondence.
TEST(CliView, TracedEdgesOfAFlatInputAreStraight) {
  const fs::path page = scratch_file("grid", ".html");
  const fs::path grid = sheared_grid();
  for (const char* correspondence : {"integer-coordinates", "signposts"}) {
    SCOPED_TRACE(correspondence);
    const View_run v = run_view({grid.string(), "--correspondence", correspondence}, page);
    EXPECT_GT(v.json["flips"].count(), 0u);
    const std::size_t crossings = expect_straight_polylines(v);
    EXPECT_GT(crossings, 0u) << "no flipped edge crosses an input edge";
    EXPECT_EQ(v.json["common_subdivision_vertices"].count(), v.json["vertices"].count() + crossings);
  }
  fs::remove(grid);
}

TEST(CliView, RefinementMarksTheInsertedVertices) {
  const fs::path page = scratch_file("blob_refined", ".html");
  const View_run v = run_view({blob.string(), "--refine", "30"}, page);
  const Json& j = v.json;
  EXPECT_EQ(j["mode"].str, "refine");
  EXPECT_GT(j["inserted_vertices"].count(), 0u);
  EXPECT_EQ(v.scene["markedPoints"].arr.size(), j["vertices"].count() - j["input_vertices"].count());
  EXPECT_EQ(v.scene["legend"]["inserted_vertices"].count(), j["inserted_vertices"].count());
  const std::vector<double> angles = numbers(v.scene["triangleAngles"]);
  EXPECT_NEAR(*std::min_element(angles.begin(), angles.end()), j["min_angle_deg"].number(), 1e-3);
}

// The two backends are independent: with signposts the page draws the common
// subdivision built from the edges' traces over the input, which has the same
// counts as the integer coordinates' and marks the same inserted vertices.
TEST(CliView, SignpostsDrawTheSameCommonSubdivisionAsIntegerCoordinates) {
  const fs::path page = scratch_file("blob_signposts", ".html");
  const View_run sp = run_view({blob.string(), "--refine", "30", "--correspondence", "signposts"}, page);
  const View_run ic = run_view({blob.string(), "--refine", "30", "--correspondence", "integer-coordinates"}, page);
  EXPECT_EQ(sp.json["correspondence"].str, "signposts");
  EXPECT_EQ(ic.json["correspondence"].str, "integer_coordinates");
  EXPECT_TRUE(sp.json["edges_traced"].b);
  EXPECT_GT(sp.json["inserted_vertices"].count(), 0u);
  for (const char* key : {"vertices", "edges", "faces", "inserted_vertices", "common_subdivision_vertices",
                          "common_subdivision_edges", "common_subdivision_faces"})
    EXPECT_EQ(sp.json[key].count(), ic.json[key].count()) << key;
  EXPECT_EQ(sp.scene["markedPoints"].arr.size(), sp.json["inserted_vertices"].count());
  EXPECT_EQ(sp.scene["triangles"].arr.size(), ic.scene["triangles"].arr.size());
  // Without the option the key is absent (the JSON of the default run is unchanged).
  EXPECT_FALSE(run_view({blob.string()}, page).json.has("correspondence"));
}

TEST(CliView, SimplificationDrawsItsCoarseEdgesThroughTheTrackedPoints) {
  const fs::path page = scratch_file("blob_simplified", ".html");
  const View_run v = run_view({blob.string(), "--simplify", "20"}, page);
  const Json& j = v.json;
  EXPECT_EQ(j["mode"].str, "simplify");
  EXPECT_EQ(j["vertices"].count(), 20u);
  EXPECT_FALSE(j["edges_traced"].b);
  EXPECT_FALSE(j.has("common_subdivision_faces"));
  EXPECT_NE(v.scene["edgesLabel"].str.find("not traced"), std::string::npos);
  EXPECT_EQ(v.scene["markedPoints"].arr.size(), 20u);
  // Most coarse edges end to end (a gap where an input edge's ends lie in coarse faces sharing no edge).
  EXPECT_LE(j["coarse_edges_drawn_whole"].count(), j["edges"].count());
  EXPECT_GE(2 * j["coarse_edges_drawn_whole"].count(), j["edges"].count());
  EXPECT_EQ(v.scene["legend"]["coarse_edges_drawn_whole"].count(), j["coarse_edges_drawn_whole"].count());
  // The input surface, coloured at each input vertex.
  EXPECT_EQ(v.scene["pointAngles"].arr.size(), j["input_vertices"].count());
  EXPECT_EQ(v.scene["triangles"].arr.size(), 3 * j["input_faces"].count());
}

// Simplifying a flat grid removes flat vertices only (the corners are curved), so
// the metric stays the plane's and the coarse edges are straight segments: each
// polyline drawn through the tracked points' map runs straight and forward.
TEST(CliView, CoarseEdgesOfAFlatSimplificationAreStraight) {
  const fs::path page = scratch_file("grid_simplified", ".html");
  const fs::path grid = sheared_grid();
  const View_run v = run_view({grid.string(), "--simplify", "12"}, page);
  fs::remove(grid);
  const std::size_t crossings = expect_straight_polylines(v);
  EXPECT_GT(crossings, 0u) << "no coarse edge crosses an input edge";
  EXPECT_GE(2 * v.json["coarse_edges_drawn_whole"].count(), v.json["edges"].count());
}

TEST(CliView, DefaultPageIsTheInputsBaseNameInTheCurrentDirectory) {
  const fs::path dir = scratch_file("cwd", ".d");
  fs::create_directories(dir);
  const Cli_run r = run_cli_with("cd " + shell_quote(dir.string()) + " && ", {"view", blob.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.json()["out"].str, "blob.html");
  EXPECT_TRUE(fs::is_regular_file(dir / "blob.html"));
  fs::remove_all(dir);
}

TEST(CliView, UsageErrors) {
  expect_usage_error(run_cli({"view", blob.string(), "--refine", "30", "--simplify", "10"}));
  expect_usage_error(run_cli({"view", blob.string(), "--refine", "40"}));
  expect_usage_error(run_cli({"view", blob.string(), "--simplify", "0"}));
  expect_usage_error(run_cli({"view", blob.string(), "--common-subdivision", "x.off"}));
  expect_usage_error(run_cli({"view"}));
  expect_usage_error(run_cli({"view", blob.string(), "--correspondence", "normal"}));
  expect_usage_error(run_cli({"view", blob.string(), "--simplify", "10", "--correspondence", "signposts"}));
  expect_usage_error(run_cli({"view", blob.string(), "--kernel", "exact", "--correspondence", "signposts"}));
}

// ---------------------------------------------------------------------------
// Headless Chromium

// The browser: $INTRINSIC_CHROMIUM, else chromium (Debian's) or chromium-browser on the PATH.
std::string find_chromium() {
  if (const char* c = std::getenv("INTRINSIC_CHROMIUM"); c && *c) return c;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin";
  for (const char* name : {"chromium", "chromium-browser"}) {
    std::size_t a = 0;
    while (a <= dirs.size()) {
      const std::size_t b = std::min(dirs.find(':', a), dirs.size());
      const fs::path p = fs::path(dirs.substr(a, b - a)) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
      a = b + 1;
    }
  }
  return "";
}

// Runs headless Chromium with WebGL on SwiftShader (as root it needs --no-sandbox);
// returns its exit status.
int run_chromium(const std::string& chromium, const std::string& options, const fs::path& page,
                 const fs::path& stdout_to) {
  const fs::path profile = scratch_file("chromium_profile", ".d");
  const std::string cmd = "timeout 120 " + shell_quote(chromium) +
                          " --headless --no-sandbox --no-first-run --disable-extensions --disable-dev-shm-usage"
                          " --hide-scrollbars"
                          " --use-gl=angle --use-angle=swiftshader --enable-unsafe-swiftshader"
                          " --user-data-dir=" + shell_quote(profile.string()) + " " + options + " " +
                          shell_quote("file://" + fs::absolute(page).string()) + " >" +
                          shell_quote(stdout_to.string()) + " 2>/dev/null";
  const int w = std::system(cmd.c_str());
  std::error_code ec;
  fs::remove_all(profile, ec);
  return (w != -1 && WIFEXITED(w)) ? WEXITSTATUS(w) : -1;
}

struct Image {
  std::size_t width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> rgb;
};

std::uint32_t be32(const std::string& s, std::size_t i) {
  return std::uint32_t(std::uint8_t(s[i])) << 24 | std::uint32_t(std::uint8_t(s[i + 1])) << 16 |
         std::uint32_t(std::uint8_t(s[i + 2])) << 8 | std::uint32_t(std::uint8_t(s[i + 3]));
}

// An 8-bit, non-interlaced RGB or RGBA PNG (what Chromium writes), decoded with zlib.
Image decode_png(const std::string& png) {
  if (png.size() < 8 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw std::runtime_error("not a PNG");
  Image im;
  int colour_type = -1;
  std::string idat;
  for (std::size_t i = 8; i + 12 <= png.size();) {
    const std::uint32_t n = be32(png, i);
    const std::string type = png.substr(i + 4, 4);
    if (i + 12 + n > png.size()) throw std::runtime_error("truncated PNG chunk");
    if (type == "IHDR") {
      im.width = be32(png, i + 8);
      im.height = be32(png, i + 12);
      if (png[i + 16] != 8 || png[i + 18] != 0 || png[i + 19] != 0 || png[i + 20] != 0)
        throw std::runtime_error("PNG: only 8-bit non-interlaced images");
      colour_type = std::uint8_t(png[i + 17]);
    } else if (type == "IDAT") {
      idat += png.substr(i + 8, n);
    } else if (type == "IEND") {
      break;
    }
    i += 12 + n;
  }
  if (colour_type != 2 && colour_type != 6) throw std::runtime_error("PNG: only RGB or RGBA images");
  const std::size_t bpp = colour_type == 6 ? 4 : 3, stride = im.width * bpp;
  std::vector<std::uint8_t> raw(im.height * (stride + 1));
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
      raw_size != raw.size())
    throw std::runtime_error("PNG: bad image data");
  std::vector<std::uint8_t> prev(stride, 0), cur(stride);
  im.rgb.reserve(im.width * im.height);
  for (std::size_t y = 0; y < im.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= bpp ? cur[x - bpp] : 0, b = prev[x], c = x >= bpp ? prev[x - bpp] : 0;
      int pred = 0;
      switch (filter) {
      case 0: pred = 0; break;
      case 1: pred = a; break;
      case 2: pred = b; break;
      case 3: pred = (a + b) / 2; break;
      case 4: {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
        break;
      }
      default: throw std::runtime_error("PNG: bad filter type");
      }
      cur[x] = std::uint8_t(in[x] + pred);
    }
    for (std::size_t x = 0; x < im.width; ++x) im.rgb.push_back({cur[x * bpp], cur[x * bpp + 1], cur[x * bpp + 2]});
    std::swap(prev, cur);
  }
  return im;
}

TEST(CliView, ChromiumDrawsThePageSlow) {
  const std::string chromium = find_chromium();
  ASSERT_FALSE(chromium.empty()) << "headless Chromium is needed (scripts/install-deps.sh installs Debian's chromium)";
  const fs::path page = scratch_file("blob_browser", ".html");
  run_view({blob.string(), "--refine", "30"}, page, true);

  const fs::path dom = scratch_file("dom", ".html");
  ASSERT_EQ(run_chromium(chromium, "--virtual-time-budget=5000 --dump-dom", page, dom), 0);
  const std::string text = slurp(dom);
  // The marker is on the root element: its start tag, as the browser serializes it.
  const auto root = text.find("<html"), root_end = text.find('>', root);
  ASSERT_NE(root_end, std::string::npos) << text.substr(0, 400);
  const std::string root_tag = text.substr(root, root_end - root);
  EXPECT_NE(root_tag.find("data-rendered=\"1\""), std::string::npos) << root_tag;
  EXPECT_EQ(root_tag.find("data-error"), std::string::npos) << root_tag;

  const fs::path png = scratch_file("screenshot", ".png"), log = scratch_file("screenshot", ".txt");
  ASSERT_EQ(run_chromium(chromium, "--virtual-time-budget=5000 --window-size=640,480 --screenshot=" +
                                       shell_quote(png.string()), page, log), 0);
  const Image im = decode_png(slurp(png));
  ASSERT_EQ(im.width, 640u);
  ASSERT_EQ(im.height, 480u);
  // Right of the legend: the surface, in many colours (faces by angle, shaded, with edges).
  std::set<std::array<std::uint8_t, 3>> colours;
  std::size_t drawn = 0, pixels = 0;
  for (std::size_t y = 0; y < im.height; ++y)
    for (std::size_t x = im.width / 2; x < im.width; ++x) {
      const auto& p = im.rgb[y * im.width + x];
      ++pixels;
      if (p[0] < 240 || p[1] < 240 || p[2] < 240) ++drawn;
      colours.insert(p);
    }
  EXPECT_GT(drawn, pixels / 20) << "the picture is nearly blank";
  EXPECT_GT(colours.size(), 32u);
  for (const fs::path& f : {page, dom, png, log}) fs::remove(f);
}

} // namespace

#endif // INTRINSIC_CLI_PATH
