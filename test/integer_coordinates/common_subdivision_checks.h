// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Invariant checks of the common subdivision, shared by the unit tests and
// the corpus test. Every check compares with something the builder did not
// compute: the closed-form counts (normal coordinates only), the mesh that
// CGAL's Surface_mesh makes of the written polygons (its own edge count and
// Euler characteristic), areas from the 3D input (PMP::face_area), intrinsic
// lengths and areas (from the triangulation's stored lengths), and the policy's
// own intrinsic -> input point map (Integer_coordinates::to_input). Also for
// signpost triangulations, without what needs normal coordinates.
#ifndef INTRINSIC_TEST_COMMON_SUBDIVISION_CHECKS_H
#define INTRINSIC_TEST_COMMON_SUBDIVISION_CHECKS_H

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Signposts.h>
#include <CGAL/Intrinsic_triangulations/internal/Common_subdivision/common_subdivision_face_arcs.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/trace_input_edges.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <span>
#include <string>
#include <vector>

namespace intrinsic_test {

namespace IT = CGAL::Intrinsic_triangulations;
using Mesh3 = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

struct Subdivision_report {
  std::string problems;  // empty when every check passed
  IT::Common_subdivision_counts counts, closed_form;
  double area_error = 0;          // relative, whole surface
  double worst_length_error = 0;  // relative, traced intrinsic edge polylines
  double worst_position_error = 0;  // relative to the bounding box diagonal
  long long euler = 0, input_euler = 0;
};

inline double polygon_area(const std::vector<CGAL::Epick::Point_3>& pts, std::span<const std::size_t> poly) {
  CGAL::Epick::Vector_3 n(0, 0, 0);
  for (std::size_t k = 1; k + 1 < poly.size(); ++k)
    n = n + CGAL::cross_product(pts[poly[k]] - pts[poly[0]], pts[poly[k + 1]] - pts[poly[0]]);
  return 0.5 * std::sqrt(n.squared_length());
}

inline double rel(double x, double ref) { return std::abs(x - ref) / (std::abs(ref) > 0 ? std::abs(ref) : 1.0); }

// Runs every check on the subdivision of `tri` (built from `mesh`, unchanged since). With
// signposts (no normal coordinates, no to_input) the closed-form counts, the corners' to_input
// positions and the roundabouts are not checked (`closed_form` is then the counts).
template <class Tri>
Subdivision_report check_common_subdivision(const Tri& tri, const Mesh3& mesh, double tolerance = 1e-9) {
  using Traits = typename Tri::Traits_type;
  constexpr bool integer = requires { tri.correspondence().normal_coordinate(IT::Edge_index()); };
  Subdivision_report r;
  std::ostringstream p;
  const auto& corr = tri.correspondence();
  const IT::Common_subdivision<Tri> sub = IT::make_common_subdivision(tri);
  r.counts = sub.counts();
  if constexpr (integer) r.closed_form = IT::common_subdivision_counts(tri);
  else r.closed_form = r.counts;
  if (!(r.counts == r.closed_form))
    p << " counts V/E/F " << r.counts.vertices << "/" << r.counts.edges << "/" << r.counts.faces
      << " differ from the closed form " << r.closed_form.vertices << "/" << r.closed_form.edges << "/"
      << r.closed_form.faces << ";";

  const auto pts = IT::common_subdivision_points(sub, mesh);
  // The written mesh: CGAL counts its edges; Euler characteristic as the input's.
  Mesh3 out;
  try {
    IT::copy_common_subdivision(sub, pts, out);
    if (out.number_of_vertices() != r.counts.vertices || out.number_of_edges() != r.counts.edges ||
        out.number_of_faces() != r.counts.faces)
      p << " the written Surface_mesh has V/E/F " << out.number_of_vertices() << "/" << out.number_of_edges() << "/"
        << out.number_of_faces() << ";";
    r.euler = (long long)out.number_of_vertices() - (long long)out.number_of_edges() + (long long)out.number_of_faces();
  } catch (const std::exception& e) {
    p << " copy_common_subdivision threw: " << e.what() << ";";
  }
  r.input_euler =
      (long long)mesh.number_of_vertices() - (long long)mesh.number_of_edges() + (long long)mesh.number_of_faces();
  if (r.euler != r.input_euler) p << " Euler characteristic " << r.euler << " vs input " << r.input_euler << ";";

  // Areas: whole surface, per input face (3D), per intrinsic face (lengths).
  double total = 0, input_total = 0;
  std::vector<double> by_input(mesh.number_of_faces(), 0.0), by_intrinsic(tri.complex().face_capacity(), 0.0);
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    const double a = polygon_area(pts, sub.face_vertices(f));
    total += a;
    by_input[sub.input_face(f).idx()] += a;
    by_intrinsic[sub.intrinsic_face(f).idx()] += a;
  }
  std::vector<double> input_face_area(mesh.number_of_faces());
  for (const auto f : faces(mesh)) input_total += (input_face_area[f.idx()] = CGAL::Polygon_mesh_processing::face_area(f, mesh));
  r.area_error = rel(total, input_total);
  if (r.area_error > tolerance) p << " area relative error " << r.area_error << ";";
  std::size_t bad_input = 0, bad_intrinsic = 0;
  const double slack = 1e-13 * input_total;
  for (std::size_t f = 0; f < by_input.size(); ++f)
    if (std::abs(by_input[f] - input_face_area[f]) > tolerance * input_face_area[f] + slack) ++bad_input;
  for (const auto f : tri.faces()) {
    const double a = Traits::to_double(tri.face_area(f));
    if (std::abs(by_intrinsic[f.idx()] - a) > tolerance * a + slack) ++bad_intrinsic;
  }
  if (bad_input) p << " " << bad_input << " input faces not tiled by their subdivision faces (area);";
  if (bad_intrinsic) p << " " << bad_intrinsic << " intrinsic faces not tiled by their subdivision faces (area);";

  // Corners: barycentric coordinates in both parent faces within [0, 1], and the
  // intrinsic ones mapped to the input by the policy give the same 3D point.
  CGAL::Bbox_3 box;
  for (const auto v : vertices(mesh)) box += mesh.point(v).bbox();
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  std::size_t bad_bary = 0, bad_position = 0;
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    const auto fv = sub.face_vertices(f);
    for (std::size_t k = 0; k < fv.size(); ++k) {
      for (const auto& b : {sub.input_barycentric(f, k), sub.intrinsic_barycentric(f, k)})
        for (int j = 0; j < 3; ++j) {
          const double x = Traits::to_double(b[j]);
          if (!(x >= -1e-12 && x <= 1 + 1e-12)) ++bad_bary;
        }
      if constexpr (!integer) continue;
      else {
      const auto l = corr.to_input(tri, sub.intrinsic_face(f), sub.intrinsic_barycentric(f, k));
      CGAL::Epick::Point_3 q;
      const auto& in = corr.input();
      const auto P = [&](IT::Vertex_index v) { return mesh.point(Mesh3::Vertex_index(v.idx())); };
      if (l.is_vertex()) q = P(l.vertex);
      else if (l.is_edge()) q = P(in.source(l.halfedge)) + (P(in.target(l.halfedge)) - P(in.source(l.halfedge))) * Traits::to_double(l.t);
      else {
        const auto h0 = in.halfedge(l.face), h1 = in.next(h0);
        q = P(in.source(h0)) + (P(in.target(h0)) - P(in.source(h0))) * Traits::to_double(l.barycentric[1]) +
            (P(in.target(h1)) - P(in.source(h0))) * Traits::to_double(l.barycentric[2]);
      }
      const double d = std::sqrt(CGAL::squared_distance(q, pts[fv[k]])) / diag;
      r.worst_position_error = (std::max)(r.worst_position_error, d);
      if (d > (tolerance > 1e-3 ? 1e300 : 1e-7)) ++bad_position;
      }
    }
  }
  if (bad_bary) p << " " << bad_bary << " corner barycentric coordinates outside [0,1];";
  if (bad_position) p << " " << bad_position << " corners placed differently by to_input (worst " << r.worst_position_error << ");";

  // Traced intrinsic edges: polyline length on the input equals the stored length.
  std::size_t bad_length = 0;
  for (const auto e : tri.edges()) {
    const auto h = tri.halfedge(e);
    double len = 0;
    std::size_t prev = sub.vertex_of(tri.source(h));
    for (std::size_t j = 0; j <= sub.number_of_crossings(e); ++j) {
      const std::size_t next = j < sub.number_of_crossings(e) ? sub.crossing_vertex(e, j) : sub.vertex_of(tri.target(h));
      len += std::sqrt(CGAL::squared_distance(pts[prev], pts[next]));
      prev = next;
    }
    const double err = rel(len, Traits::to_double(tri.length(e)));
    r.worst_length_error = (std::max)(r.worst_length_error, err);
    if (err > tolerance) ++bad_length;
  }
  if (bad_length) p << " " << bad_length << " traced intrinsic edges' lengths differ (worst " << r.worst_length_error << ");";

  // Roundabouts against the traces: the q-th input edge leaving corner v of an
  // intrinsic face counterclockwise (an emanating arc, counted from the side
  // of halfedge h out of v) is input direction roundabout(h) + [h shared] + q
  // at v; the crossing where that arc ends names its input edge.
  std::size_t bad_roundabout = 0;
  if constexpr (integer)
  for (const auto f : tri.faces()) {
    const auto h0 = tri.halfedge(f);
    const std::array<IT::Halfedge_index, 3> h{h0, tri.next(h0), tri.prev(h0)};
    const IT::internal::Face_arcs arcs(IT::internal::face_crossing_counts(tri, f));
    for (int k = 0; k < 3; ++k) {
      const std::int64_t em = arcs.emanating(k);
      if (em == 0) continue;
      const auto v = tri.source(h[k]);
      const std::int64_t deg = corr.number_of_input_directions(v);
      const std::int64_t base = corr.roundabout(h[k]) + (corr.is_shared(tri.edge(h[k])) ? 1 : 0);
      const auto side = h[(k + 1) % 3];
      const auto e = tri.edge(side);
      const std::size_t n = sub.number_of_crossings(e);
      for (std::int64_t q = 0; q < em; ++q) {
        const std::size_t j = std::size_t(arcs.corner_arcs((k + 1) % 3) + q);  // position along `side`
        const std::size_t along_2e = (side.idx() & 1u) == 0 ? j : n - 1 - j;
        const std::size_t c = sub.crossing_vertex(e, along_2e);
        // The input halfedge entering the face at the crossing runs toward v: leaving v is its opposite.
        const auto entering = (side.idx() & 1u) == 0 ? sub.crossing_input_halfedge(c)
                                                     : IT::Delta_complex::opposite(sub.crossing_input_halfedge(c));
        if (deg <= 0 || corr.input_direction(v, (base + q) % deg) != IT::Delta_complex::opposite(entering))
          ++bad_roundabout;
      }
    }
  }
  if (bad_roundabout) p << " " << bad_roundabout << " emanating arcs disagree with the roundabouts;";

  // Traced input halfedges: from source to target, parameters increasing, every crossing once per direction.
  try {
    const auto traces = IT::trace_input_halfedges(tri, sub);
    std::size_t crossings = 0, bad = 0;
    const auto& in = corr.input();
    for (const auto a : in.halfedges()) {
      const auto& t = traces[a.idx()];
      if (t.points.size() < 2 || t.points.front().vertex != in.source(a) || t.points.back().vertex != in.target(a)) {
        ++bad;
        continue;
      }
      for (std::size_t i = 1; i < t.points.size(); ++i)
        if (!(t.points[i].t_input > t.points[i - 1].t_input)) ++bad;
      for (const auto& q : t.points) crossings += q.kind == IT::Input_trace_point<typename Tri::FT>::Kind::crossing;
    }
    if (bad) p << " " << bad << " input halfedge traces malformed;";
    if (crossings != 2 * (r.counts.vertices - sub.number_of_intrinsic_vertices()))
      p << " the input traces hold " << crossings << " crossings, not twice the subdivision's;";
  } catch (const std::exception& e) {
    p << " trace_input_halfedges threw: " << e.what() << ";";
  }
  r.problems = p.str();
  return r;
}

} // namespace intrinsic_test

#endif
