// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Corpus test of integer coordinates and the common subdivision: every
// surface of CGAL's data set (the 142 files read_surface_mesh() loads) is
// built as an Integer_coordinates_triangulation (mollified first when a face
// is exactly degenerate), flipped to Delaunay, and its common subdivision is
// checked (common_subdivision_checks.h): counts equal the closed form and
// the written Surface_mesh's, the Euler characteristic is the input's, the
// area is the input's within 1e-9 relative (every input face and every
// intrinsic face tiled by its subdivision faces), each traced intrinsic edge's
// polyline on the input has the stored length within 1e-9 relative, corners
// lie in both parent faces, input halfedge traces run from source to target.
// Then a few random vertex insertions (in faces, on interior and boundary
// edges) and the same checks again.
//
// The suite name contains "Slow" (label integer_coordinates_slow; skipped
// under sanitizers). One line per failed mesh in <build>/test-logs/
// integer_coordinates_corpus.log. INTRINSIC_CORPUS_VERBOSE=1 prints every mesh.

#include "common_subdivision_checks.h"
#include "support/corpus_files.h"

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>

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
#include <random>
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

constexpr std::size_t expected_surfaces = 142;

bool verbose() {
  const char* v = std::getenv("INTRINSIC_CORPUS_VERBOSE");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

std::vector<std::string> corpus_files() { return intrinsic_test::corpus_files(INTRINSIC_CGAL_MESHES_DIR); }

bool strict_triangle_inequality_exact(double a, double b, double c) {
  const CGAL::Exact_rational qa(a), qb(b), qc(c);
  return qa < qb + qc && qb < qc + qa && qc < qa + qb;
}

// Inserts `count` vertices at random: alternately in a random face, on a random
// interior edge and on a random boundary edge (when there is one); skips
// choices the triangulation refuses (too close to a side). Returns how many were inserted.
std::size_t random_insertions(Tri& tri, unsigned seed, std::size_t count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  std::size_t done = 0;
  for (std::size_t i = 0; i < 4 * count && done < count; ++i) {
    try {
      if (i % 3 == 0) {
        std::uniform_int_distribution<std::size_t> pick(0, tri.complex().face_capacity() - 1);
        const IT::Face_index f(IT::size_type(pick(rng)));
        if (tri.complex().is_removed(f)) continue;
        tri.insert_in_face(f, {u(rng), u(rng), u(rng)});
      } else {
        std::uniform_int_distribution<std::size_t> pick(0, tri.complex().edge_capacity() - 1);
        IT::Edge_index e(IT::size_type(pick(rng)));
        if (tri.complex().is_removed(e)) continue;
        if (i % 3 == 2) {  // prefer a boundary edge
          for (std::size_t k = 0; k < tri.complex().edge_capacity(); ++k) {
            const IT::Edge_index g(IT::size_type((e.idx() + k) % tri.complex().edge_capacity()));
            if (!tri.complex().is_removed(g) && tri.is_boundary(g)) { e = g; break; }
          }
        }
        tri.split_edge(tri.halfedge(e), u(rng));
      }
      ++done;
    } catch (const IT::Invalid_argument&) {
      // refused (degenerate new faces): try another
    }
  }
  return done;
}

TEST(IntegerCoordinatesCorpusSlow, CommonSubdivisionAfterFlipsAndInsertions) {
  if (!fs::is_directory(INTRINSIC_CGAL_MESHES_DIR)) GTEST_SKIP() << "CGAL data meshes not found";
  const auto t_start = Clock::now();
  std::vector<std::string> failures;
  std::size_t loaded = 0, passed = 0, mollified = 0;
  double worst_area = 0, worst_length = 0;
  for (const std::string& name : corpus_files()) {
    Mesh3 mesh;
    try {
      IT::read_surface_mesh((fs::path(INTRINSIC_CGAL_MESHES_DIR) / name).string(), mesh, IT::Read_options{});
    } catch (const std::exception& e) {
      failures.push_back(name + ": read failed: " + e.what());
      continue;
    }
    ++loaded;
    const auto t0 = Clock::now();
    std::string problems;
    std::ostringstream line;
    try {
      Tri tri(mesh, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
      bool degenerate = false;
      for (const auto f : tri.faces()) {
        const auto l = tri.side_lengths(f);
        if (!strict_triangle_inequality_exact(l[0], l[1], l[2])) degenerate = true;
      }
      // Mollified lengths differ from the input's: lengths and areas are then not comparable with 3D.
      if (degenerate) {
        ++mollified;
        tri.mollify();
      }
      const std::size_t flips = tri.flip_to_Delaunay();
      const std::string valid = IT::check_validity(tri);
      if (!valid.empty()) problems += " coordinates invalid after flips: " + valid + ";";
      const double tol = degenerate ? 1e300 : 1e-9;
      const Subdivision_report r = check_common_subdivision(tri, mesh, tol);
      if (!r.problems.empty()) problems += " after flips:" + r.problems;
      if (!degenerate) {
        worst_area = (std::max)(worst_area, r.area_error);
        worst_length = (std::max)(worst_length, r.worst_length_error);
      }
      line << "V=" << mesh.number_of_vertices() << " F=" << mesh.number_of_faces() << " flips=" << flips
           << " subdivision V/E/F=" << r.counts.vertices << "/" << r.counts.edges << "/" << r.counts.faces
           << std::setprecision(3) << " area_err=" << r.area_error << " length_err=" << r.worst_length_error
           << (degenerate ? " mollified" : "");
      if (problems.empty() && !degenerate) {
        const std::size_t inserted = random_insertions(tri, 7, 6);
        const std::string valid2 = IT::check_validity(tri);
        if (!valid2.empty()) problems += " coordinates invalid after insertions: " + valid2 + ";";
        const Subdivision_report r2 = check_common_subdivision(tri, mesh, tol);
        if (!r2.problems.empty()) problems += " after " + std::to_string(inserted) + " insertions:" + r2.problems;
        line << " inserted=" << inserted;
      }
    } catch (const std::exception& e) {
      problems += std::string(" threw: ") + e.what();
    }
    line << " time=" << std::setprecision(3) << std::chrono::duration<double>(Clock::now() - t0).count() << "s";
    if (problems.empty()) ++passed;
    else failures.push_back(name + ": " + line.str() + " FAILED:" + problems);
    if (verbose()) std::cout << "  " << name << ": " << line.str() << (problems.empty() ? "" : " FAILED:" + problems) << std::endl;
  }
  std::cout << "[integer coordinates corpus] " << passed << "/" << loaded << " meshes pass (" << mollified
            << " mollified), worst area error " << worst_area << ", worst traced length error " << worst_length
            << ", " << std::fixed << std::setprecision(1)
            << std::chrono::duration<double>(Clock::now() - t_start).count() << " s" << std::endl;
  std::cout.unsetf(std::ios::fixed);
  EXPECT_EQ(loaded, expected_surfaces);
  if (!failures.empty()) {
    const fs::path dir = fs::path(INTRINSIC_BINARY_DIR) / "test-logs";
    std::error_code ec;
    fs::create_directories(dir, ec);
    std::ofstream log(dir / "integer_coordinates_corpus.log");
    std::string all;
    for (const auto& f : failures) {
      log << f << '\n';
      all += "\n  " + f;
    }
    ADD_FAILURE() << failures.size() << " corpus meshes failed:" << all;
  }
}

} // namespace
