// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COPY_COMMON_SUBDIVISION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COPY_COMMON_SUBDIVISION_H

/// \file Common_subdivision/copy_common_subdivision.h
/// The 3D points of a common subdivision on its input mesh, and writing it
/// into a MutableFaceGraph. Included by `Common_subdivision.h`; includes the
/// construction (`make_common_subdivision.h`), so that a user of the copy has
/// the subdivision to copy.

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision_complex.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/make_common_subdivision.h>

#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// The points of the vertices of `sub` on the input mesh `g` (the FaceGraph
/// the triangulation was built from, unchanged since), indexed by subdivision
/// vertex: each vertex's input location evaluated with the vertex point map
/// of `g`. Named parameters: `vertex_point_map`, `vertex_index_map` (the same
/// as for building the triangulation).
template <class Tri, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
auto common_subdivision_points(const Common_subdivision<Tri>& sub, const FaceGraph& g,
                               const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, g));
  const auto vim = get_initialized_vertex_index_map(g, np);
  using Point = typename boost::property_traits<std::remove_const_t<decltype(vpm)>>::value_type;
  using K = typename Kernel_traits<Point>::Kernel;
  using KFT = typename K::FT;
  using Traits = typename Tri::Traits_type;
  std::vector<Point> input_points(num_vertices(g));
  for (const auto v : vertices(g)) input_points[get(vim, v)] = get(vpm, v);
  const auto& in = sub.input();
  const auto lerp = [](const Point& p, const Point& q, double t) {
    return p + (q - p) * KFT(t);
  };
  std::vector<Point> out;
  out.reserve(sub.number_of_vertices());
  for (std::size_t i = 0; i < sub.number_of_vertices(); ++i) {
    const auto l = sub.input_location(i);
    if (l.is_vertex()) {
      out.push_back(input_points.at(l.vertex.idx()));
    } else if (l.is_edge()) {
      out.push_back(lerp(input_points.at(in.source(l.halfedge).idx()), input_points.at(in.target(l.halfedge).idx()),
                         Traits::to_double(l.t)));
    } else {
      const Halfedge_index h0 = in.halfedge(l.face), h1 = in.next(h0);
      const Point& p0 = input_points.at(in.source(h0).idx());
      const Point& p1 = input_points.at(in.target(h0).idx());
      const Point& p2 = input_points.at(in.target(h1).idx());
      out.push_back(p0 + (p1 - p0) * KFT(Traits::to_double(l.barycentric[1])) +
                    (p2 - p0) * KFT(Traits::to_double(l.barycentric[2])));
    }
  }
  return out;
}

/// \ingroup PkgIntrinsicTriangulationsRef
/// What `copy_common_subdivision()` made: the new vertex of each subdivision
/// vertex, and for each new face the subdivision face it is (or is a triangle of).
template <class PolygonMesh>
struct Common_subdivision_copy {
  /// The vertex of `out` of each subdivision vertex.
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> vertex;
  /// The faces of `out` made, in order.
  std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor> face;
  /// The subdivision face of each face of `face`.
  std::vector<std::size_t> subdivision_face;
};

/// \ingroup PkgIntrinsicTriangulationsRef
///
/// Adds the common subdivision `sub` to the MutableFaceGraph `out` (normally
/// empty), with the points `points` (from `common_subdivision_points()`):
/// one vertex per subdivision vertex and one polygon face per subdivision face,
/// or, with `triangulate`, a fan of triangles per face (faces are convex).
/// The parent faces of each new face are `sub.input_face(i)` and
/// `sub.intrinsic_face(i)` with `i` its entry of `subdivision_face`.
/// \throws Invalid_argument if `out` refuses a face (which happens only when the
///         subdivision is not a manifold polygon mesh, e.g. with a multiple edge).
template <class Tri, class Point, class PolygonMesh>
Common_subdivision_copy<PolygonMesh> copy_common_subdivision(const Common_subdivision<Tri>& sub,
                                                             const std::vector<Point>& points, PolygonMesh& out,
                                                             bool triangulate = false) {
  using GT = boost::graph_traits<PolygonMesh>;
  if (points.size() != sub.number_of_vertices())
    throw Invalid_argument("copy_common_subdivision: one point per subdivision vertex is needed");
  Common_subdivision_copy<PolygonMesh> r;
  auto vpm = get(vertex_point, out);
  r.vertex.reserve(points.size());
  for (const Point& p : points) {
    const auto v = add_vertex(out);
    put(vpm, v, p);
    r.vertex.push_back(v);
  }
  std::vector<typename GT::vertex_descriptor> poly;
  const auto add = [&](std::size_t f) {
    const auto nf = Euler::add_face(poly, out);
    if (nf == GT::null_face())
      throw Invalid_argument("copy_common_subdivision: the output mesh refused subdivision face " +
                             std::to_string(f) + " (not a manifold polygon mesh)");
    r.face.push_back(nf);
    r.subdivision_face.push_back(f);
  };
  for (std::size_t f = 0; f < sub.number_of_faces(); ++f) {
    const auto fv = sub.face_vertices(f);
    if (!triangulate) {
      poly.clear();
      for (const std::size_t i : fv) poly.push_back(r.vertex[i]);
      add(f);
    } else {
      for (std::size_t k = 1; k + 1 < fv.size(); ++k) {
        poly = {r.vertex[fv[0]], r.vertex[fv[k]], r.vertex[fv[k + 1]]};
        add(f);
      }
    }
  }
  return r;
}

} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
