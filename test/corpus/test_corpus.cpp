// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Corpus tests: every surface mesh of CGAL's data set (data/meshes) is read,
// mollified when it has exactly degenerate faces, flipped to Delaunay with
// each kernel and checked against an independent reference computed from the
// input's 3D coordinates. One test per kernel loops over the corpus and
// collects the failures by file name.
//
// The suite name contains "Slow": the build labels these tests `corpus_slow`,
// so sanitizer runs (`ctest -LE slow`) skip them. Only `Corpus.Listing` is
// cheap and keeps the label `corpus`.
//
// Environment: INTRINSIC_CORPUS_VERBOSE=1 prints one line per mesh.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;

using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Vector_3 = CGAL::Epick::Vector_3;
using Clock = std::chrono::steady_clock;

// The data set's directory has 143 entries; one of them is a point set.
constexpr std::size_t expected_corpus_entries = 143;
const std::set<std::string> non_surface_files = {"b9.ply"};  // "element face 0": a point cloud

// Tolerance of the geometric comparisons (relative).
constexpr double relative_tolerance = 1e-12;

// The exact kernel runs on meshes with at most this many faces.
constexpr std::size_t exact_max_faces = 1500;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool verbose() {
  const char* v = std::getenv("INTRINSIC_CORPUS_VERBOSE");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

std::string meshes_dir() { return INTRINSIC_CGAL_MESHES_DIR; }

bool is_surface_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

// Every regular file of the corpus directory with a surface mesh extension, sorted by name.
std::vector<std::string> corpus_files() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(meshes_dir()))
    if (entry.is_regular_file() && is_surface_extension(entry.path())) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::size_t corpus_entries() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(meshes_dir())) ++n;
  return n;
}

// A corpus mesh and its reference geometry, computed from the 3D coordinates.
struct Corpus_mesh {
  std::string name;
  Mesh mesh;
  double area = 0;                 // sum of PMP::face_area
  std::vector<double> angle_sum;   // by vertex index: sum of the 3D corner angles
};

// The angle at `o` between `o->a` and `o->b`, from 3D vectors.
double angle_3(const Mesh::Point& o, const Mesh::Point& a, const Mesh::Point& b) {
  const Vector_3 u = a - o, w = b - o;
  const Vector_3 c = CGAL::cross_product(u, w);
  return std::atan2(std::sqrt(c.squared_length()), u * w);
}

void compute_reference(Corpus_mesh& m) {
  m.area = 0;
  for (const auto f : faces(m.mesh)) m.area += PMP::face_area(f, m.mesh);
  m.angle_sum.assign(num_vertices(m.mesh), 0.0);
  for (const auto f : faces(m.mesh)) {
    for (const auto h : halfedges_around_face(halfedge(f, m.mesh), m.mesh)) {
      const auto v = target(h, m.mesh);
      const auto& o = m.mesh.point(v);
      const auto& a = m.mesh.point(source(h, m.mesh));
      const auto& b = m.mesh.point(target(next(h, m.mesh), m.mesh));
      m.angle_sum[v.idx()] += angle_3(o, a, b);
    }
  }
}

struct Corpus {
  std::vector<Corpus_mesh> meshes;
  std::vector<std::string> load_failures;  // "name: problem"
  double load_seconds = 0;
};

// The corpus, read once per process.
const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus out;
    const auto t0 = Clock::now();
    for (const std::string& name : corpus_files()) {
      if (non_surface_files.count(name)) continue;
      Corpus_mesh m;
      m.name = name;
      try {
        IT::read_surface_mesh((fs::path(meshes_dir()) / name).string(), m.mesh, IT::Read_options{});
      } catch (const std::exception& e) {
        out.load_failures.push_back(name + ": read_surface_mesh threw: " + e.what());
        continue;
      }
      compute_reference(m);
      out.meshes.push_back(std::move(m));
    }
    out.load_seconds = seconds_since(t0);
    return out;
  }();
  return c;
}

// ---------------------------------------------------------------------------
// Checks independent of the flip code path
// ---------------------------------------------------------------------------

// The strict triangle inequality on double lengths, decided with exact rationals.
bool strict_triangle_inequality_exact(double a, double b, double c) {
  if (!(a > 0 && b > 0 && c > 0) || !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) return false;
  const CGAL::Exact_rational qa(a), qb(b), qc(c);
  return qa < qb + qc && qb < qc + qa && qc < qa + qb;
}

template <class Tri>
std::size_t count_degenerate_faces(const Tri& tri) {
  std::size_t n = 0;
  for (const auto f : tri.faces()) {
    const auto l = tri.side_lengths(f);
    if (!strict_triangle_inequality_exact(l[0], l[1], l[2])) ++n;
  }
  return n;
}

// Interior edges failing the exact Delaunay test on the stored (double) lengths.
template <class Tri>
std::size_t count_non_Delaunay_exact(const Tri& tri) {
  std::size_t n = 0;
  const auto& dc = tri.complex();
  for (const auto e : tri.edges()) {
    const auto h = tri.halfedge(e), t = tri.opposite(h);
    if (dc.is_border(h) || dc.is_border(t)) continue;
    const CGAL::Sign s = IT::Filtered_intrinsic_traits::delaunay_sign(
        tri.length(tri.next(h)), tri.length(tri.prev(h)), tri.length(h), tri.length(tri.next(t)),
        tri.length(tri.prev(t)));
    if (s == CGAL::NEGATIVE) ++n;
  }
  return n;
}

double relative_error(double x, double ref) {
  const double d = std::abs(x - ref);
  return ref != 0 ? d / std::abs(ref) : d;
}

template <class Tri>
double max_angle_sum_error(const Tri& tri, const std::vector<double>& ref) {
  double worst = 0;
  for (const auto v : tri.vertices()) worst = (std::max)(worst, relative_error(tri.angle_sum(v), ref[v.idx()]));
  return worst;
}

// ---------------------------------------------------------------------------
// Double-length kernels (filtered, double)
// ---------------------------------------------------------------------------

struct Mesh_result {
  bool mollified = false;
  std::size_t flips = 0;
  std::string problem;  // empty if every check passed
  std::string summary;  // one line
};

template <class Traits>
Mesh_result check_double_kernel(const Corpus_mesh& m) {
  using Tri = IT::Intrinsic_triangulation<Traits>;
  Mesh_result r;
  std::ostringstream problems;
  std::optional<Tri> tri;
  double ref_area = m.area;
  std::vector<double> ref_angles = m.angle_sum;
  double input_area_error = 0, input_angle_error = 0;
  try {
    tri.emplace(m.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    const std::size_t degenerate = count_degenerate_faces(*tri);
    // The intrinsic geometry of the input must be the 3D one (this validates the reference).
    input_area_error = relative_error(tri->total_area(), m.area);
    input_angle_error = max_angle_sum_error(*tri, m.angle_sum);
    if (degenerate > 0) {
      r.mollified = true;
      const double eps = Traits::to_double(tri->mollify());
      if (!(eps > 0)) problems << " mollify() returned " << eps << " with " << degenerate << " degenerate faces;";
      // Mollification changes the lengths: compare against the mollified triangulation.
      ref_area = tri->total_area();
      for (const auto v : tri->vertices()) ref_angles[v.idx()] = tri->angle_sum(v);
    } else {
      if (input_area_error > relative_tolerance) problems << " input area differs from 3D: " << input_area_error << ";";
      if (input_angle_error > relative_tolerance)
        problems << " input angle sums differ from 3D: " << input_angle_error << ";";
      try {
        tri.emplace(m.mesh);  // the default, strict build must accept it
      } catch (const std::exception& e) {
        problems << " strict build threw on a mesh without exactly degenerate faces: " << e.what() << ";";
      }
    }
  } catch (const std::exception& e) {
    r.problem = std::string("build threw: ") + e.what();
    r.summary = r.problem;
    return r;
  }
  const auto nv = tri->number_of_vertices(), ne = tri->number_of_edges(), nf = tri->number_of_faces();
  try {
    r.flips = tri->flip_to_Delaunay();
  } catch (const std::exception& e) {
    problems << " flip_to_Delaunay threw: " << e.what() << ";";
  }
  const std::size_t non_delaunay = count_non_Delaunay_exact(*tri);
  const double area_error = relative_error(tri->total_area(), ref_area);
  const double angle_error = max_angle_sum_error(*tri, ref_angles);
  const std::size_t degenerate_after = count_degenerate_faces(*tri);
  const std::string validity = tri->check_validity();

  if (non_delaunay > 0) problems << " " << non_delaunay << " non-Delaunay edges;";
  if (area_error > relative_tolerance) problems << " area error " << area_error << ";";
  if (angle_error > relative_tolerance) problems << " angle sum error " << angle_error << ";";
  if (degenerate_after > 0) problems << " " << degenerate_after << " faces violate the strict triangle inequality;";
  if (!validity.empty()) problems << " check_validity: " << validity << ";";
  if (tri->number_of_vertices() != nv || tri->number_of_edges() != ne || tri->number_of_faces() != nf)
    problems << " element counts changed;";

  r.problem = problems.str();
  std::ostringstream s;
  s << std::setprecision(3) << "V=" << nv << " F=" << nf << (r.mollified ? " mollified" : "") << " flips=" << r.flips
    << " non_delaunay=" << non_delaunay << " area_err=" << area_error << " angle_err=" << angle_error
    << " input_area_err=" << input_area_error << " input_angle_err=" << input_angle_error
    << " degenerate_after=" << degenerate_after;
  r.summary = s.str();
  return r;
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

// Writes the failure lines to a log file under the build tree; returns its path.
std::string write_failure_log(const std::string& kernel, const std::vector<std::string>& lines) {
  const fs::path dir = fs::path(INTRINSIC_BINARY_DIR) / "test-logs";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path path = dir / ("corpus_" + kernel + ".log");
  std::ofstream out(path);
  for (const auto& l : lines) out << l << '\n';
  return path.string();
}

void report(const std::string& kernel, const std::vector<std::string>& failures,
            const std::vector<std::string>& failure_lines, const std::vector<std::string>& mollified,
            std::size_t meshes, std::size_t flips, double seconds) {
  std::string moll;
  for (const auto& n : mollified) moll += (moll.empty() ? "" : " ") + n;
  std::cout << "[corpus " << kernel << "] " << meshes << " meshes, " << flips << " flips, " << failures.size()
            << " failures, " << std::fixed << std::setprecision(1) << seconds << " s; mollified: "
            << (moll.empty() ? "none" : moll) << std::endl;
  std::cout.unsetf(std::ios::fixed);
  if (!failures.empty()) {
    const std::string log = write_failure_log(kernel, failure_lines);
    ADD_FAILURE() << failures.size() << " corpus meshes failed with kernel '" << kernel << "' (details in " << log
                  << "):" << join_lines(failures);
  }
}

template <class Traits>
void run_double_kernel() {
  if (!fs::is_directory(meshes_dir())) GTEST_SKIP() << "CGAL data meshes not found at " << meshes_dir();
  const Corpus& c = corpus();
  const auto t0 = Clock::now();
  std::vector<std::string> failures = c.load_failures, lines = c.load_failures, mollified;
  std::size_t flips = 0;
  for (const Corpus_mesh& m : c.meshes) {
    const auto t1 = Clock::now();
    const Mesh_result r = check_double_kernel<Traits>(m);
    const double dt = seconds_since(t1);
    flips += r.flips;
    if (r.mollified) mollified.push_back(m.name);
    std::ostringstream line;
    line << m.name << ": " << r.summary << " time=" << std::setprecision(3) << dt << "s";
    if (!r.problem.empty()) {
      failures.push_back(m.name + ":" + r.problem);
      lines.push_back(line.str() + " FAILED:" + r.problem);
    }
    if (verbose()) std::cout << "  " << line.str() << std::endl;
  }
  EXPECT_EQ(c.meshes.size() + c.load_failures.size(), expected_corpus_entries - non_surface_files.size());
  report(Traits::name(), failures, lines, mollified, c.meshes.size(), flips, seconds_since(t0));
}

// ---------------------------------------------------------------------------
// Exact kernel
// ---------------------------------------------------------------------------

using Exact_traits = IT::Exact_intrinsic_traits<>;
using ET = Exact_traits::FT;

template <class Tri>
ET exact_total_area(const Tri& tri) {
  ET a(0);
  for (const auto f : tri.faces()) a = a + tri.face_area(f);
  return a;
}

Mesh_result check_exact_kernel(const Corpus_mesh& m) {
  using Tri = IT::Intrinsic_triangulation<Exact_traits>;
  Mesh_result r;
  std::ostringstream problems;
  std::optional<Tri> tri;
  try {
    tri.emplace(m.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    std::size_t degenerate = 0;
    for (const auto f : tri->faces()) {
      const auto l = tri->side_lengths(f);
      if (!Exact_traits::strict_triangle_inequality(l[0], l[1], l[2])) ++degenerate;
    }
    if (degenerate > 0) {
      r.mollified = true;
      tri->mollify();
    }
  } catch (const std::exception& e) {
    r.problem = std::string("build threw: ") + e.what();
    r.summary = r.problem;
    return r;
  }
  const ET area_before = exact_total_area(*tri);
  try {
    r.flips = tri->flip_to_Delaunay();
  } catch (const std::exception& e) {
    problems << " flip_to_Delaunay threw: " << e.what() << ";";
  }
  const ET area_after = exact_total_area(*tri);
  const bool area_equal = (area_before == area_after);
  std::size_t non_delaunay = 0;
  const auto& dc = tri->complex();
  for (const auto e : tri->edges()) {
    const auto h = tri->halfedge(e), t = tri->opposite(h);
    if (dc.is_border(h) || dc.is_border(t)) continue;
    if (Exact_traits::delaunay_sign(tri->length(tri->next(h)), tri->length(tri->prev(h)), tri->length(h),
                                    tri->length(tri->next(t)), tri->length(tri->prev(t))) == CGAL::NEGATIVE)
      ++non_delaunay;
  }
  const std::string validity = tri->check_validity();
  if (!area_equal) problems << " total area changed;";
  if (non_delaunay > 0) problems << " " << non_delaunay << " non-Delaunay edges;";
  if (!validity.empty()) problems << " check_validity: " << validity << ";";
  r.problem = problems.str();
  std::ostringstream s;
  s << "V=" << tri->number_of_vertices() << " F=" << tri->number_of_faces() << (r.mollified ? " mollified" : "")
    << " flips=" << r.flips << " non_delaunay=" << non_delaunay << " area_equal=" << area_equal;
  r.summary = s.str();
  return r;
}

} // namespace

// Which files of the data set are surfaces: all but the point sets, and
// every surface is read.
TEST(Corpus, Listing) {
  if (!fs::is_directory(meshes_dir())) GTEST_SKIP() << "CGAL data meshes not found at " << meshes_dir();
  EXPECT_EQ(corpus_entries(), expected_corpus_entries);
  const auto files = corpus_files();
  std::size_t surfaces = 0;
  for (const auto& name : files) {
    if (!non_surface_files.count(name)) {
      ++surfaces;
      continue;
    }
    Mesh mesh;
    EXPECT_THROW(IT::read_surface_mesh((fs::path(meshes_dir()) / name).string(), mesh), IT::Input_error) << name;
  }
  EXPECT_EQ(surfaces, expected_corpus_entries - non_surface_files.size());
}

TEST(CorpusSlow, FilteredKernel) { run_double_kernel<IT::Filtered_intrinsic_traits>(); }

TEST(CorpusSlow, DoubleKernel) { run_double_kernel<IT::Double_intrinsic_traits>(); }

TEST(CorpusSlow, ExactKernel) {
  if (!fs::is_directory(meshes_dir())) GTEST_SKIP() << "CGAL data meshes not found at " << meshes_dir();
  const Corpus& c = corpus();
  const auto t0 = Clock::now();
  std::vector<std::string> failures = c.load_failures, lines = c.load_failures, mollified;
  std::size_t flips = 0, meshes = 0;
  for (const Corpus_mesh& m : c.meshes) {
    if (num_faces(m.mesh) > exact_max_faces) continue;
    ++meshes;
    const auto t1 = Clock::now();
    const Mesh_result r = check_exact_kernel(m);
    const double dt = seconds_since(t1);
    flips += r.flips;
    if (r.mollified) mollified.push_back(m.name);
    std::ostringstream line;
    line << m.name << ": " << r.summary << " time=" << std::setprecision(3) << dt << "s";
    if (!r.problem.empty()) {
      failures.push_back(m.name + ":" + r.problem);
      lines.push_back(line.str() + " FAILED:" + r.problem);
    }
    if (verbose()) std::cout << "  " << line.str() << std::endl;
  }
  report(Exact_traits::name(), failures, lines, mollified, meshes, flips, seconds_since(t0));
}
