// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Intrinsic Delaunay refinement on CGAL's corpus of surface meshes.
//
// RefinementCorpusSlow (label refinement_slow): every corpus surface that
// read_surface_mesh() accepts with the default options (mollified when a face
// is exactly degenerate), refined at 25 and 30 degrees with the default
// traits. Checked, by code independent of the refinement:
//  * it terminates within the default budget (max_insertions_reached false);
//  * every interior edge passes Filtered_intrinsic_traits::delaunay_sign on
//    the stored lengths (boundary edges are segments);
//  * every face satisfies the strict triangle inequality (exact rationals) and
//    check_validity() is empty;
//  * the smallest angle of every face below the bound, recomputed in long
//    double from the lengths, belongs to a face the statistics count as exempt,
//    and their number equals exempt_faces(); each such face has a corner at an
//    input vertex or its shortest side joins two boundary/constrained
//    vertices (the only two exemption cases);
//  * the total area is the input's within 1e-9 relative, the vertex count is
//    the input's plus inserted minus removed;
//  * closed meshes whose angle sums are all at least 60 degrees (found in the
//    corpus) have every angle at least 30 degrees at 30, nothing exempt.
// Refinement (fast label): small corpus meshes with boundary and a closed one.

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;
namespace fs = std::filesystem;
using IT::Edge_index;
using IT::Face_index;
using IT::Halfedge_index;
using IT::Vertex_index;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Tri = IT::Intrinsic_triangulation<>;

std::string meshes_dir() { return INTRINSIC_CGAL_MESHES_DIR; }

bool exact_triangle_inequality(double a, double b, double c) {
  if (!(a > 0 && b > 0 && c > 0)) return false;
  const CGAL::Exact_rational qa(a), qb(b), qc(c);
  return qa < qb + qc && qb < qc + qa && qc < qa + qb;
}

long double face_min_angle_deg(const Tri& t, Face_index f) {
  const auto s = t.side_lengths(f);
  long double m = 180;
  for (int k = 0; k < 3; ++k) {
    const long double a = s[k], b = s[(k + 1) % 3], c = s[(k + 2) % 3];
    const long double cosine = (b * b + c * c - a * a) / (2 * b * c);
    m = (std::min)(m, std::acos((std::min)((std::max)(cosine, -1.0L), 1.0L)) * 180 / std::numbers::pi_v<long double>);
  }
  return m;
}

bool is_segment_vertex(const Tri& t, Vertex_index v) {
  if (t.is_boundary(v)) return true;
  const Halfedge_index h0 = t.halfedge(v);
  Halfedge_index h = h0;
  do {
    if (t.is_constrained(t.edge(h))) return true;
    h = t.complex().next_around_target(h);
  } while (h != h0);
  return false;
}

// The checks of one refinement; returns the problems (empty if none).
std::string refine_and_check(Tri& t, double angle, const IT::Refinement_statistics& st, double area0, std::size_t n0,
                             std::size_t& faces_below) {
  std::ostringstream p;
  if (st.max_insertions_reached) p << " budget reached;";
  if (st.bad_faces_left) p << " " << st.bad_faces_left << " bad faces left;";
  const std::string v = t.check_validity();
  if (!v.empty()) p << " invalid: " << v << ";";
  std::size_t non_delaunay = 0, degenerate = 0, below = 0, unexplained = 0;
  for (const Edge_index e : t.edges()) {
    if (t.is_boundary(e) || t.is_constrained(e)) continue;
    const Halfedge_index h = t.halfedge(e), o = t.opposite(h);
    if (IT::Filtered_intrinsic_traits::delaunay_sign(t.length(t.next(h)), t.length(t.prev(h)), t.length(h),
                                                     t.length(t.next(o)), t.length(t.prev(o))) == CGAL::NEGATIVE)
      ++non_delaunay;
  }
  for (const Face_index f : t.faces()) {
    const auto s = t.side_lengths(f);
    if (!exact_triangle_inequality(s[0], s[1], s[2])) ++degenerate;
    if (face_min_angle_deg(t, f) >= angle - 1e-9) continue;
    ++below;
    // Either exemption case: a corner at an input vertex, or a shortest side between segment vertices.
    const Halfedge_index h0 = t.halfedge(f);
    bool input_corner = false;
    Halfedge_index shortest = h0;
    for (const Halfedge_index h : {h0, t.next(h0), t.prev(h0)}) {
      input_corner = input_corner || t.is_input_vertex(t.target(h));
      if (t.length(h) < t.length(shortest)) shortest = h;
    }
    if (!input_corner && !(is_segment_vertex(t, t.source(shortest)) && is_segment_vertex(t, t.target(shortest))))
      ++unexplained;
  }
  faces_below = below;
  if (non_delaunay) p << " " << non_delaunay << " non-Delaunay edges;";
  if (degenerate) p << " " << degenerate << " degenerate faces;";
  if (below != st.exempt_faces()) p << " " << below << " faces below the bound but " << st.exempt_faces() << " exempt;";
  if (unexplained) p << " " << unexplained << " faces below the bound outside both exemption cases;";
  if (!(st.min_angle_refinable_deg >= angle - 1e-9) && !std::isnan(st.min_angle_refinable_deg))
    p << " refinable min angle " << st.min_angle_refinable_deg << ";";
  if (std::abs(t.total_area() - area0) > 1e-9 * area0)
    p << " area " << std::setprecision(17) << t.total_area() << " vs " << area0 << ";";
  if (t.number_of_vertices() != n0 + st.inserted_vertices - st.removed_vertices) p << " vertex count mismatch;";
  return p.str();
}

std::optional<Tri> load(const std::string& name) {
  Mesh m;
  try {
    IT::read_surface_mesh((fs::path(meshes_dir()) / name).string(), m, IT::Read_options{});
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::optional<Tri> t;
  t.emplace(m, CGAL::parameters::default_values(), IT::Geometry_check::allow_degenerate_faces);
  bool degenerate = false;
  for (const Face_index f : t->faces()) {
    const auto s = t->side_lengths(f);
    degenerate = degenerate || !exact_triangle_inequality(s[0], s[1], s[2]);
  }
  if (degenerate) t->mollify();
  return t;
}

bool closed_with_cone_angles_at_least_60(const Tri& t) {
  for (const Vertex_index v : t.vertices())
    if (t.is_boundary(v) || t.angle_sum(v) < std::numbers::pi / 3) return false;
  return true;
}

std::vector<std::string> corpus_files() {
  std::vector<std::string> names;
  if (!fs::is_directory(meshes_dir())) return names;
  for (const auto& entry : fs::directory_iterator(meshes_dir())) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl"))
      names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(RefinementCorpusSlow, EveryCorpusMeshTerminatesDelaunayWithRefinableFacesAtTheBound) {
  const auto names = corpus_files();
  if (names.empty()) GTEST_SKIP() << "no corpus at " << meshes_dir();
  std::size_t loaded = 0, closed_60 = 0;
  std::vector<std::string> failures;
  std::set<std::string> load_failures;
  for (const double angle : {25.0, 30.0}) {
    std::size_t passed = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const std::string& name : names) {
      std::optional<Tri> t = load(name);
      if (!t) { load_failures.insert(name); continue; }
      if (angle == 25.0) ++loaded;
      const double area0 = t->total_area();
      const std::size_t n0 = t->number_of_vertices();
      const bool closed60 = closed_with_cone_angles_at_least_60(*t);
      std::string problems;
      std::size_t below = 0;
      try {
        const auto st = IT::delaunay_refine(*t, IT::refinement_parameters::min_angle(angle));
        problems = refine_and_check(*t, angle, st, area0, n0, below);
        if (closed60 && angle == 30.0) {
          ++closed_60;
          if (st.exempt_faces() != 0 || below != 0 || !(st.min_angle_deg >= 30 - 1e-9))
            problems += " closed with cone angles >= 60 but min angle " + std::to_string(st.min_angle_deg) + ";";
        }
      } catch (const std::exception& e) {
        problems = std::string(" threw: ") + e.what();
      }
      if (problems.empty()) ++passed;
      else failures.push_back(name + " at " + std::to_string(int(angle)) + ":" + problems);
    }
    std::cout << "[refinement] corpus at " << angle << " degrees: " << passed << " of " << loaded << " pass ("
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";
  }
  std::cout << "[refinement] closed meshes with all cone angles >= 60 degrees: " << closed_60 << "\n";
  for (const auto& n : load_failures) std::cout << "[refinement] not loaded with default options: " << n << "\n";
  EXPECT_GE(loaded, 135u);
  EXPECT_GE(closed_60, 3u);
  for (const auto& f : failures) ADD_FAILURE() << f;
}

TEST(RefinementCorpus, MeshesWithBoundaryRefineWithSplitsAndRemovals) {
  // Small corpus meshes with boundary, where segment splits and Chew's removals happen.
  for (const std::string name : {"quads_to_stitch.off", "nefertiti.off", "mushroom.off"}) {
    SCOPED_TRACE(name);
    std::optional<Tri> t = load(name);
    if (!t) GTEST_SKIP() << "no corpus mesh " << name;
    for (const double angle : {25.0, 30.0}) {
      Tri copy = *t;
      const double area0 = copy.total_area();
      const std::size_t n0 = copy.number_of_vertices();
      const auto st = IT::delaunay_refine(copy, IT::refinement_parameters::min_angle(angle));
      std::size_t below = 0;
      EXPECT_EQ(refine_and_check(copy, angle, st, area0, n0, below), "") << " at " << angle;
      EXPECT_GT(st.segment_splits, 0u);
    }
  }
}

TEST(RefinementCorpus, OdtSmoothingKeepsAreaAndDelaunayOnACorpusMesh) {
  std::optional<Tri> t = load("pipe.off");
  if (!t) GTEST_SKIP() << "no corpus mesh pipe.off";
  const double area0 = t->total_area();
  const auto st = IT::delaunay_refine(*t, IT::refinement_parameters::min_angle(30).odt_iterations(5));
  EXPECT_EQ(t->check_validity(), "");
  EXPECT_EQ(t->number_of_non_Delaunay_edges(), 0u);
  EXPECT_NEAR(t->total_area(), area0, 1e-9 * area0);
  EXPECT_GT(st.odt_moves, 0u);
  std::cout << "[refinement] pipe.off at 30 deg, ODT 5: min angle " << st.before_odt.min_angle_deg << " -> "
            << st.after_odt.min_angle_deg << ", mean min angle " << st.before_odt.mean_min_angle_deg << " -> "
            << st.after_odt.mean_min_angle_deg << ", area cv " << st.before_odt.area_cv << " -> "
            << st.after_odt.area_cv << ", faces below 30 deg " << st.before_odt.faces_below_30_deg << " -> "
            << st.after_odt.faces_below_30_deg << "\n";
}

} // namespace
