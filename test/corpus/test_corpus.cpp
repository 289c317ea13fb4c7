// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Corpus tests: every surface mesh of CGAL's data set (data/meshes: 143
// files, 142 surfaces and one point set) is read with read_surface_mesh(),
// mollified when some face is exactly degenerate (strict triangle inequality
// false on the double lengths, decided with exact rationals), flipped to
// Delaunay and checked. One test per kernel loops over the corpus and collects
// the failures by file name; the failed meshes' one-line summaries also go to
// <build>/test-logs/corpus_<kernel>.log.
//
// Checks with Filtered_intrinsic_traits and Double_intrinsic_traits:
//  * every interior edge passes the exact Delaunay test on the stored lengths
//    (Filtered_intrinsic_traits::delaunay_sign, not the flip code's own test);
//    the double kernel may miss nearly cocircular diamonds, so for it an edge
//    failing the exact test must have an angle excess of at most 1e-12 rad;
//  * the total area equals the input's 3D area (PMP::face_area) within 1e-12
//    relative (for mollified meshes: the mollified lengths' area);
//  * every vertex angle sum equals the 3D one (angles of the 3D vectors)
//    within 1e-12 relative plus the first-order effect of rounding each input
//    length once, which only matters at slivers (mollified meshes: compared
//    with the mollified triangulation before flipping); and the flips alone
//    change no angle sum by more than 1e-12 relative;
//  * every face satisfies the strict triangle inequality (exact rationals),
//    check_validity() is empty, the element counts are unchanged.
// With Exact_intrinsic_traits<> (CORE::Expr), on the meshes with at most 1500
// faces minus those listed in exact_not_run (CORE too slow or unreliable
// there): 100% of the edges Delaunay with the exact predicate, validity, no
// CORE warning, and the exact equality of the total areas where CORE can
// decide it quickly (exact_area_checked).
//
// The suite name contains "Slow": the build labels these tests `corpus_slow`,
// so sanitizer runs (`ctest -LE slow`) skip them. Only `Corpus.Listing` is
// cheap and keeps the label `corpus`.
//
// Environment: INTRINSIC_CORPUS_VERBOSE=1 prints one line per mesh;
// INTRINSIC_CORPUS_EXACT_ALL=1 runs the exact kernel on every mesh with at
// most 1500 faces, area equality included (slow: some never finish).

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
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

// Double_intrinsic_traits may leave an edge that fails the exact Delaunay test
// on its stored lengths, but only when the angle sum opposite the edge exceeds
// pi by at most this (radians): a nearly cocircular diamond.
constexpr double double_kernel_angle_excess = 1e-12;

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
  // By vertex index: a first-order bound on how much the angle sum computed
  // from the lengths can move when each length is perturbed by one rounding,
  // sum over the corners at v of eps (a^2 + b^2 + c^2) / area. Negligible for
  // well-shaped faces, large at slivers (see angle_sum_tolerance()).
  std::vector<double> angle_condition;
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
  m.angle_condition.assign(num_vertices(m.mesh), 0.0);
  for (const auto f : faces(m.mesh)) {
    double l2 = 0;
    for (const auto h : halfedges_around_face(halfedge(f, m.mesh), m.mesh))
      l2 += CGAL::squared_distance(m.mesh.point(source(h, m.mesh)), m.mesh.point(target(h, m.mesh)));
    const double area = PMP::face_area(f, m.mesh);
    const double condition = area > 0 ? std::numeric_limits<double>::epsilon() * l2 / area
                                      : std::numeric_limits<double>::infinity();
    for (const auto h : halfedges_around_face(halfedge(f, m.mesh), m.mesh)) {
      m.angle_condition[target(h, m.mesh).idx()] += condition;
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

// Interior edges failing the exact Delaunay test on the stored (double)
// lengths, and among them the worst excess of the opposite angles over pi
// (radians, evaluated in double from the lengths).
struct Delaunay_check {
  std::size_t non_delaunay = 0;
  double worst_excess = -std::numeric_limits<double>::infinity();
};

template <class Tri>
Delaunay_check check_Delaunay_exact(const Tri& tri) {
  Delaunay_check c;
  const auto& dc = tri.complex();
  for (const auto e : tri.edges()) {
    const auto h = tri.halfedge(e), t = tri.opposite(h);
    if (dc.is_border(h) || dc.is_border(t)) continue;
    const CGAL::Sign s = IT::Filtered_intrinsic_traits::delaunay_sign(
        tri.length(tri.next(h)), tri.length(tri.prev(h)), tri.length(h), tri.length(tri.next(t)),
        tri.length(tri.prev(t)));
    if (s != CGAL::NEGATIVE) continue;
    ++c.non_delaunay;
    c.worst_excess = (std::max)(c.worst_excess, tri.opposite_angle(h) + tri.opposite_angle(t) - std::numbers::pi);
  }
  return c;
}

double relative_error(double x, double ref) {
  const double d = std::abs(x - ref);
  return ref != 0 ? d / std::abs(ref) : d;
}


// ---------------------------------------------------------------------------
// Double-length kernels (filtered, double)
// ---------------------------------------------------------------------------

struct Mesh_result {
  bool mollified = false;
  bool ill_conditioned = false;  // some 3D angle sum needed the rounding allowance
  std::size_t rounding_level_non_delaunay = 0;  // double kernel: edges failing the exact test by rounding
  std::size_t flips = 0;
  bool limit = false;  // exact kernel: a sign was refused (Exact_computation_limit)
  std::string problem;  // empty if every check passed
  std::string summary;  // one line
};

template <class Traits>
Mesh_result check_double_kernel(const Corpus_mesh& m) {
  using Tri = IT::Intrinsic_triangulation<Traits>;
  Mesh_result r;
  std::ostringstream problems;
  std::optional<Tri> tri;
  try {
    // Exactly degenerate faces (on the double lengths) need mollification.
    tri.emplace(m.mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
    const std::size_t degenerate = count_degenerate_faces(*tri);
    if (degenerate > 0) {
      r.mollified = true;
      const double eps = Traits::to_double(tri->mollify());
      if (!(eps > 0)) problems << " mollify() returned " << eps << " with " << degenerate << " degenerate faces;";
    } else {
      tri.emplace(m.mesh);  // the default, strict build must accept it
    }
  } catch (const std::exception& e) {
    r.problem = std::string(" build threw: ") + e.what();
    r.summary = r.problem;
    return r;
  }
  // The intrinsic geometry before flipping (mollified lengths if mollified).
  const double area_before = tri->total_area();
  std::vector<double> angles_before(m.angle_sum.size(), 0.0);
  for (const auto v : tri->vertices()) angles_before[v.idx()] = tri->angle_sum(v);
  const auto nv = tri->number_of_vertices(), ne = tri->number_of_edges(), nf = tri->number_of_faces();

  try {
    r.flips = tri->flip_to_Delaunay();
  } catch (const IT::Exact_computation_limit& e) {
    // A sign CORE cannot certify, refused: a documented limit, not a wrong result.
    r.limit = true;
    r.summary = std::string("V=") + std::to_string(nv) + " F=" + std::to_string(nf) + " exact limit: " + e.what();
    return r;
  } catch (const std::exception& e) {
    problems << " flip_to_Delaunay threw: " << e.what() << ";";
  }

  const Delaunay_check delaunay = check_Delaunay_exact(*tri);
  const std::size_t non_delaunay = delaunay.non_delaunay;
  const std::size_t degenerate_after = count_degenerate_faces(*tri);
  const std::string validity = tri->check_validity();
  // Total area: against the 3D input, or the mollified lengths.
  const double area = tri->total_area();
  const double area_error = relative_error(area, r.mollified ? area_before : m.area);
  // Angle sums, (1) against the intrinsic ones before flipping: what the flips changed.
  double flip_angle_error = 0;
  for (const auto v : tri->vertices())
    flip_angle_error = (std::max)(flip_angle_error, relative_error(tri->angle_sum(v), angles_before[v.idx()]));
  // (2) Against the 3D angles (not for mollified meshes, whose lengths changed on
  // purpose): within 1e-12 relative, plus the first-order effect of rounding the
  // input lengths, which only matters at slivers.
  double angle_error_3d = 0;
  std::size_t ill_conditioned = 0, angle_failures = 0;
  if (!r.mollified) {
    for (const auto v : tri->vertices()) {
      const double s = tri->angle_sum(v), ref = m.angle_sum[v.idx()];
      const double e = relative_error(s, ref);
      angle_error_3d = (std::max)(angle_error_3d, e);
      if (e <= relative_tolerance) continue;
      if (std::abs(s - ref) <= relative_tolerance * ref + m.angle_condition[v.idx()]) ++ill_conditioned;
      else ++angle_failures;
    }
  }
  r.ill_conditioned = ill_conditioned > 0;

  if constexpr (Traits::has_exact_predicates) {
    if (non_delaunay > 0) problems << " " << non_delaunay << " non-Delaunay edges (exact test);";
  } else {
    // Predicates in double decide nearly cocircular diamonds arbitrarily: an
    // edge may fail the exact test, but only by a rounding-level angle excess.
    r.rounding_level_non_delaunay = non_delaunay;
    if (non_delaunay > 0 && delaunay.worst_excess > double_kernel_angle_excess)
      problems << " " << non_delaunay << " non-Delaunay edges (exact test), worst angle excess "
               << delaunay.worst_excess << " rad;";
  }
  if (area_error > relative_tolerance) problems << " total area relative error " << area_error << ";";
  if (flip_angle_error > relative_tolerance)
    problems << " flips changed an angle sum by " << flip_angle_error << " (relative);";
  if (angle_failures > 0)
    problems << " " << angle_failures << " vertex angle sums differ from 3D (worst relative " << angle_error_3d
             << ");";
  if (degenerate_after > 0) problems << " " << degenerate_after << " faces violate the strict triangle inequality;";
  if (!validity.empty()) problems << " check_validity: " << validity << ";";
  if (tri->number_of_vertices() != nv || tri->number_of_edges() != ne || tri->number_of_faces() != nf)
    problems << " element counts changed;";

  r.problem = problems.str();
  std::ostringstream s;
  s << std::setprecision(3) << "V=" << nv << " F=" << nf << (r.mollified ? " mollified" : "") << " flips=" << r.flips
    << " non_delaunay=" << non_delaunay << " area_err=" << area_error << " flip_angle_err=" << flip_angle_error
    << " angle_err_3d=" << angle_error_3d << " ill_conditioned_vertices=" << ill_conditioned
    << " degenerate_after=" << degenerate_after;
  if (r.mollified) s << " mollified_area_change=" << relative_error(area_before, m.area);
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

std::string join_words(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s.empty() ? "none" : s;
}

// The results of one kernel over the corpus.
struct Corpus_run {
  std::string kernel;
  Clock::time_point start = Clock::now();
  std::vector<std::string> failures;       // "name: problems"
  std::vector<std::string> failure_lines;  // the one-line summaries of the failed meshes
  std::vector<std::string> mollified, ill_conditioned;
  std::size_t meshes = 0, flips = 0;
  std::size_t rounding_level_non_delaunay = 0, rounding_level_meshes = 0;  // double kernel
  std::vector<std::string> notes;  // extra words for the summary line

  explicit Corpus_run(std::string k, const Corpus& c) : kernel(std::move(k)) {
    failures = failure_lines = c.load_failures;
  }

  void add(const std::string& name, const Mesh_result& r, double seconds) {
    ++meshes;
    flips += r.flips;
    if (r.mollified) mollified.push_back(name);
    if (r.ill_conditioned) ill_conditioned.push_back(name);
    if (r.rounding_level_non_delaunay > 0) {
      rounding_level_non_delaunay += r.rounding_level_non_delaunay;
      ++rounding_level_meshes;
    }
    std::ostringstream line;
    line << name << ": " << r.summary << " time=" << std::setprecision(3) << seconds << "s";
    if (!r.problem.empty()) {
      failures.push_back(name + ":" + r.problem);
      failure_lines.push_back(line.str() + " FAILED:" + r.problem);
    }
    if (verbose()) std::cout << "  " << line.str() << std::endl;
  }

  // One summary line on stdout; on failure, the failed meshes' lines in a log and the test fails.
  void finish() const {
    std::cout << "[corpus " << kernel << "] " << meshes << " meshes, " << flips << " flips, " << failures.size()
              << " failures, " << std::fixed << std::setprecision(1) << seconds_since(start)
              << " s; mollified: " << join_words(mollified) << "; ill-conditioned angle sums: "
              << join_words(ill_conditioned);
    if (rounding_level_non_delaunay > 0)
      std::cout << "; " << rounding_level_non_delaunay << " edges in " << rounding_level_meshes
                << " meshes fail the exact Delaunay test by a rounding-level angle excess";
    for (const auto& n : notes) std::cout << "; " << n;
    std::cout << std::endl;
    std::cout.unsetf(std::ios::fixed);
    if (!failures.empty()) {
      const std::string log = write_failure_log(kernel, failure_lines);
      ADD_FAILURE() << failures.size() << " corpus meshes failed with kernel '" << kernel << "' (details in " << log
                    << "):" << join_lines(failures);
    }
  }
};

template <class Traits>
void run_double_kernel() {
  if (!fs::is_directory(meshes_dir())) GTEST_SKIP() << "CGAL data meshes not found at " << meshes_dir();
  const Corpus& c = corpus();
  EXPECT_EQ(c.meshes.size() + c.load_failures.size(), expected_corpus_entries - non_surface_files.size());
  Corpus_run run(Traits::name(), c);
  for (const Corpus_mesh& m : c.meshes) {
    const auto t = Clock::now();
    const Mesh_result r = check_double_kernel<Traits>(m);
    run.add(m.name, r, seconds_since(t));
  }
  run.finish();
}

// ---------------------------------------------------------------------------
// Exact kernel
// ---------------------------------------------------------------------------

using Exact_traits = IT::Exact_intrinsic_traits<>;
using ET = Exact_traits::FT;

// Corpus meshes (with at most exact_max_faces faces) on which the exact kernel
// is not run, and why. CORE::Expr decides a sign by evaluating to a precision
// given by a separation bound that grows exponentially with the number of
// square roots an expression depends on; every flip nests new square roots
// into the new diagonal, so zero tests on flipped lengths (equal lengths
// compared in Kahan's area formula, exactly cocircular diamonds) take minutes,
// and on some inputs CORE's bounds overflow ("extLong NaN" warnings in the
// file Core_Diagnostics), after which its signs are not reliable. Measured with
// a 10-15 s limit per mesh, Release, on 2 cores. INTRINSIC_CORPUS_EXACT_ALL=1
// runs them anyway (expect to wait, possibly forever).
const std::map<std::string, const char*> exact_not_run = {
    {"P.off", "flip_to_Delaunay does not finish in 15 s"},
    {"anchor.off", "flip_to_Delaunay does not finish in 15 s"},
    {"degtri_sliding.off", "mollify() takes 5 s, then flip_to_Delaunay does not finish in 15 s"},
    {"dragknob.off", "flip_to_Delaunay does not finish in 15 s"},
    {"eight.off", "CORE warnings (extLong NaN) during flip_to_Delaunay"},
    {"helmet.off", "flip_to_Delaunay does not finish in 15 s"},
    {"joint.off", "flip_to_Delaunay does not finish in 15 s"},
    {"mpi.off", "CORE warnings (extLong NaN) during flip_to_Delaunay, 1-5 s"},
    {"mpi_triang.off", "the exact Delaunay test of the result does not finish in 10 s"},
    {"oblong-shuffled.off", "flip_to_Delaunay does not finish in 15 s"},
    {"oblong.off", "flip_to_Delaunay does not finish in 15 s"},
    {"part.off", "flip_to_Delaunay does not finish in 15 s"},
    {"pig.off", "flip_to_Delaunay takes about 13 s"},
    {"rotor.off", "flip_to_Delaunay does not finish in 15 s"},
    {"spool.off", "flip_to_Delaunay does not finish in 15 s"},
    {"u.off", "flip_to_Delaunay takes about 12 s"},
};

// The meshes on which the CORE equality of the total areas before and after
// flipping completes quickly and without CORE warnings. On every other corpus
// mesh it takes more than 10 s (already on a tetrahedron: 6 lengths and 4
// areas, 10 square roots) or makes CORE's bounds overflow. All of these need
// no flip, so on the corpus this check cannot show that flips keep the area.
const std::set<std::string> exact_area_checked = {"corner_poly.off", "icosahedron.off", "in.off",
                                                  "quad.off",        "quads_to_stitch.off", "quint_tris.off",
                                                  "star.off",        "triangle.off"};

bool run_all_exact() {
  const char* v = std::getenv("INTRINSIC_CORPUS_EXACT_ALL");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

// The size of the file CORE appends its warnings to (in the working directory).
std::uintmax_t core_diagnostics_size() {
  std::error_code ec;
  const auto n = fs::file_size(CORE::CORE_DIAGFILE, ec);
  return ec ? 0 : n;
}

template <class Tri>
ET exact_total_area(const Tri& tri) {
  ET a(0);
  for (const auto f : tri.faces()) a = a + tri.face_area(f);
  return a;
}

Mesh_result check_exact_kernel(const Corpus_mesh& m, bool check_area) {
  using Tri = IT::Intrinsic_triangulation<Exact_traits>;
  Mesh_result r;
  std::ostringstream problems;
  const std::uintmax_t diagnostics_before = core_diagnostics_size();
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
    } else {
      tri.emplace(m.mesh);  // the default, strict build must accept it
    }
  } catch (const std::exception& e) {
    r.problem = std::string(" build threw: ") + e.what();
    r.summary = r.problem;
    return r;
  }
  std::optional<ET> area_before;
  if (check_area) area_before = exact_total_area(*tri);
  const auto nv = tri->number_of_vertices(), ne = tri->number_of_edges(), nf = tri->number_of_faces();
  try {
    r.flips = tri->flip_to_Delaunay();
  } catch (const IT::Exact_computation_limit& e) {
    // A sign CORE cannot certify, refused: a documented limit, not a wrong result.
    r.limit = true;
    r.summary = std::string("V=") + std::to_string(nv) + " F=" + std::to_string(nf) + " exact limit: " + e.what();
    return r;
  } catch (const std::exception& e) {
    problems << " flip_to_Delaunay threw: " << e.what() << ";";
  }
  // 100% of the interior edges, with the exact predicate.
  std::size_t non_delaunay = 0;
  const auto& dc = tri->complex();
  for (const auto e : tri->edges()) {
    const auto h = tri->halfedge(e), t = tri->opposite(h);
    if (dc.is_border(h) || dc.is_border(t)) continue;
    if (Exact_traits::delaunay_sign(tri->length(tri->next(h)), tri->length(tri->prev(h)), tri->length(h),
                                    tri->length(tri->next(t)), tri->length(tri->prev(t))) == CGAL::NEGATIVE)
      ++non_delaunay;
  }
  const std::string validity = tri->check_validity();  // includes the exact strict triangle inequality
  std::string area = "not checked";
  if (check_area) {
    const bool equal = (*area_before == exact_total_area(*tri));
    area = equal ? "equal" : "DIFFERENT";
    if (!equal) problems << " total area changed (CORE equality);";
  }
  const std::uintmax_t diagnostics = core_diagnostics_size() - diagnostics_before;
  if (non_delaunay > 0) problems << " " << non_delaunay << " non-Delaunay edges (exact test);";
  if (!validity.empty()) problems << " check_validity: " << validity << ";";
  if (tri->number_of_vertices() != nv || tri->number_of_edges() != ne || tri->number_of_faces() != nf)
    problems << " element counts changed;";
  if (diagnostics > 0)
    problems << " CORE wrote " << diagnostics << " bytes of warnings to " << CORE::CORE_DIAGFILE
             << " (overflowing bounds: its signs are not reliable);";
  r.problem = problems.str();
  std::ostringstream s;
  s << "V=" << nv << " F=" << nf << (r.mollified ? " mollified" : "") << " flips=" << r.flips
    << " non_delaunay=" << non_delaunay << " area=" << area;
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
  // CORE appends its warnings to Core_Diagnostics in the working directory,
  // which ctest shares between the tests it runs in parallel: work in a
  // directory of this process's own, so that only this test's warnings count.
  const fs::path own = fs::path(INTRINSIC_BINARY_DIR) / "test-scratch" / "corpus_exact";
  fs::create_directories(own);
  fs::remove(own / CORE::CORE_DIAGFILE);
  fs::current_path(own);
  const Corpus& c = corpus();
  Corpus_run run(Exact_traits::name(), c);
  std::vector<std::string> not_run, at_limit;
  std::size_t area_checks = 0;
  for (const Corpus_mesh& m : c.meshes) {
    if (num_faces(m.mesh) > exact_max_faces) continue;
    if (exact_not_run.count(m.name) && !run_all_exact()) {
      not_run.push_back(m.name);
      continue;
    }
    const bool check_area = exact_area_checked.count(m.name) > 0 || run_all_exact();
    area_checks += check_area ? 1 : 0;
    const auto t = Clock::now();
    const Mesh_result r = check_exact_kernel(m, check_area);
    if (r.limit) at_limit.push_back(m.name);
    run.add(m.name, r, seconds_since(t));
  }
  run.notes.push_back("ended at Exact_computation_limit (refused an uncertified sign): " + join_words(at_limit));
  run.notes.push_back("exact total area compared on " + std::to_string(area_checks) + " meshes");
  run.notes.push_back("not run (CORE too slow or unreliable, see exact_not_run): " + join_words(not_run));
  run.finish();
}
