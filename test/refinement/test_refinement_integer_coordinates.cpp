// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Intrinsic Delaunay refinement with the integer-coordinates correspondence.
//
// RefinementIntegerCoordinatesCorpusSlow (label refinement_slow): the corpus
// surfaces that read_surface_mesh() accepts with the default options (all of
// them unless `max_input_faces()` is lowered; the larger ones are then
// reported, not run: see the summary line), built as Integer_coordinates_triangulation<>
// (mollified when a face is exactly degenerate) and refined at 25 and 30
// degrees. Checked, by code independent of the refinement:
//  * it terminates within the default budget and leaves no bad face;
//  * the policy's check_validity() is empty after the refinement;
//  * the common subdivision of the refined mesh with the input passes
//    common_subdivision_checks.h: counts equal the closed form (from the
//    normal coordinates only) and the written Surface_mesh's, its Euler
//    characteristic is the input's, its area (3D polygons on the input) is
//    the input's within 1e-9 relative, every traced intrinsic edge's polyline
//    on the input has the stored length within 1e-9 relative (see the
//    tolerance below), corners lie in
//    both parent faces, the roundabouts agree with the traces.
//  Mollified meshes have lengths that differ from the input's: their
//  geometric comparisons are skipped, the combinatorial ones are kept.
// One line per failed mesh in <build>/test-logs/refinement_integer_coordinates.log;
// INTRINSIC_CORPUS_VERBOSE=1 prints every mesh.
//
// Tolerance of the length and per-face area comparisons: 1e-9 relative, or
// more on an input with nearly flat faces (`input_precision_tolerance`):
// double lengths determine a face of height h and longest side L only to
// about eps L / h (the apex's distance to the longest side is a difference of
// nearly equal squares), so points laid out in such a face, and any length
// measured through it, carry that error whatever the method. Only
// mpi_triang.off (h / L = 2.1e-7 on two faces) gets a larger tolerance
// (8.6e-9); its worst traced length error measures 1.0e-9.
//
// Known failures (`known_failures`, not counted as failures but run, printed
// and reported when they start to pass): none now. Flips of nearly degenerate
// diamonds used to leave a few traced lengths 1e-9 to 6.4e-9 away from the
// stored ones (boeing.off); such flips now take the new edge's length measured
// on the input (Integer_coordinates::length_on_input).
//
// RefinementIntegerCoordinates (fast label): two small corpus meshes, one with
// boundary (segment splits, Chew's removals), one closed, with the same checks.

#include "../integer_coordinates/common_subdivision_checks.h"

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_rational.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace intrinsic_test;
namespace fs = std::filesystem;
using Traits = IT::Filtered_intrinsic_traits;
using Tri = IT::Integer_coordinates_triangulation<Traits>;
using Clock = std::chrono::steady_clock;

// Corpus meshes above this many faces are not run: all by default (about a
// minute in Release on 2 cores); INTRINSIC_REFINE_IC_MAX_FACES lowers it.
std::size_t max_input_faces() {
  const char* v = std::getenv("INTRINSIC_REFINE_IC_MAX_FACES");
  return v != nullptr && *v != '\0' ? std::size_t(std::strtoull(v, nullptr, 10)) : std::numeric_limits<std::size_t>::max();
}

// Meshes expected to fail at that angle ("name@angle"), described above.
const std::set<std::string> known_failures = {};

// The relative precision to which the input's double lengths determine its
// geometry (see above): 8 eps times the largest ratio of longest side to height
// over the input faces, from the 3D points; at least 1e-9.
double input_precision_tolerance(const Mesh3& mesh) {
  double worst = 0;
  for (const auto f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    const auto& a = mesh.point(source(h, mesh));
    const auto& b = mesh.point(target(h, mesh));
    const auto& c = mesh.point(target(next(h, mesh), mesh));
    const double longest2 = (std::max)({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c),
                                        CGAL::squared_distance(c, a)});
    const double twice_area = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length());
    if (twice_area > 0) worst = (std::max)(worst, longest2 / twice_area);  // L / h = L^2 / (2 area)
  }
  return (std::max)(1e-9, 8 * std::numeric_limits<double>::epsilon() * worst);
}

bool verbose() {
  const char* v = std::getenv("INTRINSIC_CORPUS_VERBOSE");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

std::vector<std::string> corpus_files() {
  std::vector<std::string> names;
  if (!fs::is_directory(INTRINSIC_CGAL_MESHES_DIR)) return names;
  for (const auto& entry : fs::directory_iterator(INTRINSIC_CGAL_MESHES_DIR)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl"))
      names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool strict_triangle_inequality_exact(double a, double b, double c) {
  if (!(a > 0 && b > 0 && c > 0)) return false;
  const CGAL::Exact_rational qa(a), qb(b), qc(c);
  return qa < qb + qc && qb < qc + qa && qc < qa + qb;
}

// Builds the triangulation of `mesh` (mollified if a face is degenerate), refines
// it at `angle` and runs the checks; returns the problems (empty if none).
std::string refine_and_check(const Mesh3& mesh, double angle, std::ostringstream& line, bool& mollified) {
  std::string problems;
  Tri tri(mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  mollified = false;
  for (const auto f : tri.faces()) {
    const auto l = tri.side_lengths(f);
    if (!strict_triangle_inequality_exact(l[0], l[1], l[2])) mollified = true;
  }
  if (mollified) tri.mollify();
  const auto st = IT::delaunay_refine(tri, IT::refinement_parameters::min_angle(angle));
  if (st.max_insertions_reached) problems += " budget reached;";
  if (st.bad_faces_left) problems += " " + std::to_string(st.bad_faces_left) + " bad faces left;";
  const std::string valid = tri.check_validity();
  if (!valid.empty()) problems += " triangulation invalid: " + valid + ";";
  const std::string coordinates = IT::check_validity(tri);
  if (!coordinates.empty()) problems += " coordinates invalid: " + coordinates + ";";
  if (valid.empty() && coordinates.empty()) {
    const Subdivision_report r =
        check_common_subdivision(tri, mesh, mollified ? 1e300 : input_precision_tolerance(mesh));
    problems += r.problems;
    if (!mollified && r.area_error > 1e-9) problems += " total area off by more than 1e-9 relative;";
    line << " V=" << tri.number_of_vertices() << " inserted=" << st.inserted_vertices
         << " splits=" << st.segment_splits << " removed=" << st.removed_vertices << " subdivision V/E/F="
         << r.counts.vertices << "/" << r.counts.edges << "/" << r.counts.faces << std::setprecision(3)
         << " area_err=" << r.area_error << " length_err=" << r.worst_length_error;
  }
  return problems;
}

TEST(RefinementIntegerCoordinatesCorpusSlow, RefinedCommonSubdivisionKeepsAreaLengthsCountsAndEuler) {
  const auto names = corpus_files();
  if (names.empty()) GTEST_SKIP() << "no corpus at " << INTRINSIC_CGAL_MESHES_DIR;
  const auto t_start = Clock::now();
  std::vector<std::string> failures, too_large, known, fixed;
  std::size_t loaded = 0, mollified_count = 0;
  std::size_t passed[2] = {0, 0}, run = 0;
  for (const std::string& name : names) {
    Mesh3 mesh;
    try {
      IT::read_surface_mesh((fs::path(INTRINSIC_CGAL_MESHES_DIR) / name).string(), mesh, IT::Read_options{});
    } catch (const std::exception&) {
      continue;  // not a surface the reader accepts by default (counted by RefinementCorpusSlow)
    }
    ++loaded;
    if (mesh.number_of_faces() > max_input_faces()) {
      too_large.push_back(name + " (" + std::to_string(mesh.number_of_faces()) + " faces)");
      continue;
    }
    ++run;
    for (int k = 0; k < 2; ++k) {
      const double angle = k == 0 ? 25.0 : 30.0;
      const auto t0 = Clock::now();
      std::ostringstream line;
      line << "F=" << mesh.number_of_faces();
      std::string problems;
      bool mollified = false;
      try {
        problems = refine_and_check(mesh, angle, line, mollified);
      } catch (const std::exception& e) {
        problems = std::string(" threw: ") + e.what();
      }
      if (k == 0 && mollified) ++mollified_count;
      line << (mollified ? " mollified" : "") << " time=" << std::setprecision(3)
           << std::chrono::duration<double>(Clock::now() - t0).count() << "s";
      const std::string text = name + " at " + std::to_string(int(angle)) + ": " + line.str();
      const bool expected_to_fail = known_failures.count(name + "@" + std::to_string(int(angle))) > 0;
      if (problems.empty()) {
        ++passed[k];
        if (expected_to_fail) fixed.push_back(name + " at " + std::to_string(int(angle)));
      } else if (expected_to_fail) {
        known.push_back(text + " FAILED (known):" + problems);
      } else {
        failures.push_back(text + " FAILED:" + problems);
      }
      if (verbose()) std::cout << "  " << text << (problems.empty() ? "" : " FAILED:" + problems) << std::endl;
    }
  }
  std::cout << "[refinement, integer coordinates] " << run << " of " << loaded << " corpus meshes run (";
  if (max_input_faces() != std::numeric_limits<std::size_t>::max()) std::cout << "up to " << max_input_faces() << " faces; ";
  std::cout << mollified_count << " mollified): " << passed[0] << " pass at 25, "
            << passed[1] << " pass at 30, " << std::fixed << std::setprecision(1)
            << std::chrono::duration<double>(Clock::now() - t_start).count() << " s" << std::endl;
  std::cout.unsetf(std::ios::fixed);
  for (const auto& n : too_large) std::cout << "[refinement, integer coordinates] not run (too large): " << n << "\n";
  std::cout << "[refinement, integer coordinates] " << known.size() << " known failures still fail" << std::endl;
  for (const auto& n : fixed)
    std::cout << "[refinement, integer coordinates] known failure now passes (remove it from the list): " << n << "\n";
  EXPECT_GE(run, max_input_faces() == std::numeric_limits<std::size_t>::max() ? 135u : 1u);
  if (!failures.empty() || !known.empty()) {
    const fs::path dir = fs::path(INTRINSIC_BINARY_DIR) / "test-logs";
    std::error_code ec;
    fs::create_directories(dir, ec);
    std::ofstream log(dir / "refinement_integer_coordinates.log");
    for (const auto& f : known) log << f << '\n';
    for (const auto& f : failures) {
      log << f << '\n';
      ADD_FAILURE() << f;
    }
  }
}

TEST(RefinementIntegerCoordinates, SmallMeshesRefineWithValidCoordinatesAndExactCommonSubdivision) {
  for (const std::string name : {"quads_to_stitch.off", "mushroom.off", "tetrahedron.off"}) {
    SCOPED_TRACE(name);
    Mesh3 mesh;
    const fs::path path = fs::path(INTRINSIC_CGAL_MESHES_DIR) / name;
    if (!fs::exists(path)) GTEST_SKIP() << "no corpus mesh " << name;
    IT::read_surface_mesh(path.string(), mesh, IT::Read_options{});
    for (const double angle : {25.0, 30.0}) {
      std::ostringstream line;
      bool mollified = false;
      EXPECT_EQ(refine_and_check(mesh, angle, line, mollified), "") << " at " << angle << ": " << line.str();
    }
  }
}

} // namespace
