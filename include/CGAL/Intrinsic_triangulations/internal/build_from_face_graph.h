// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_BUILD_FROM_FACE_GRAPH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_BUILD_FROM_FACE_GRAPH_H

// Reads a FaceGraph through boost::graph_traits and a vertex point map only,
// into the arrays a Delta_complex is built from, plus one length per edge.

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/CORE_Expr.h>
#include <CGAL/Dimension.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace internal {

template <class T> struct is_lazy_exact_nt : std::false_type {};
template <class ET> struct is_lazy_exact_nt<Lazy_exact_nt<ET>> : std::true_type {};

// An exact rational as a CORE::Expr, through its numerator and denominator.
template <class Q>
CORE::Expr rational_to_expr(const Q& q) {
  using FTr = Fraction_traits<Q>;
  if constexpr (std::is_same_v<typename FTr::Is_fraction, Tag_true>) {
    typename FTr::Numerator_type num;
    typename FTr::Denominator_type den;
    typename FTr::Decompose()(q, num, den);
    std::ostringstream sn, sd;
    sn << num;
    sd << den;
    return CORE::Expr(CORE::BigRat(CORE::BigInt(sn.str().c_str()), CORE::BigInt(sd.str().c_str())));
  } else {
    std::ostringstream s;
    s << q;
    return CORE::Expr(CORE::BigInt(s.str().c_str()));
  }
}

// A coordinate of any kernel, exactly, in the length type FT.
template <class FT, class NT>
FT coordinate_to(const NT& x) {
  if constexpr (std::is_arithmetic_v<NT>) {
    if (!std::isfinite(static_cast<double>(x))) throw Invalid_geometry("a vertex coordinate is NaN or infinite");
    return FT(static_cast<double>(x));
  } else if constexpr (std::is_same_v<FT, double>) {
    const double d = CGAL::to_double(x);
    if (!std::isfinite(d)) throw Invalid_geometry("a vertex coordinate is NaN or infinite");
    return d;
  } else if constexpr (std::is_same_v<NT, FT>) {
    return x;
  } else if constexpr (is_lazy_exact_nt<NT>::value) {
    if constexpr (std::is_same_v<FT, CORE::Expr>) return rational_to_expr(CGAL::exact(x));
    else return FT(CGAL::exact(x));
  } else if constexpr (std::is_same_v<FT, CORE::Expr>) {
    return rational_to_expr(x);
  } else {
    return FT(x);
  }
}

// The length between two points of any kernel (2D or 3D), computed in FT from
// the coordinates: exactly rounded once for double, exact for exact types.
template <class FT, class Point, class Sqrt>
FT point_distance(const Point& p, const Point& q, const Sqrt& sqrt_) {
  constexpr int dim = Ambient_dimension<Point>::value;
  FT s(0);
  for (int i = 0; i < dim; ++i) {
    const FT d = coordinate_to<FT>(p.cartesian(i)) - coordinate_to<FT>(q.cartesian(i));
    s = s + d * d;
  }
  return sqrt_(s);
}

template <class FT>
struct Face_graph_arrays {
  size_type number_of_vertices = 0;
  std::vector<std::array<size_type, 3>> faces, face_edges;
  std::vector<FT> lengths;
};

// Extracts the arrays; triangulation vertex i is the vertex of index i of the
// graph's (initialized) vertex index map, face f likewise.
template <class FT, class FaceGraph, class NamedParameters, class Sqrt>
Face_graph_arrays<FT> read_face_graph(const FaceGraph& g, const NamedParameters& np, const Sqrt& sqrt_) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, g));
  const auto vim = get_initialized_vertex_index_map(g, np);
  const auto fim = get_initialized_face_index_map(g, np);
  const auto him = get_initialized_halfedge_index_map(g, np);

  Face_graph_arrays<FT> out;
  const std::size_t nv = static_cast<std::size_t>(std::distance(vertices(g).begin(), vertices(g).end()));
  const std::size_t nf = static_cast<std::size_t>(std::distance(faces(g).begin(), faces(g).end()));
  const std::size_t nh = static_cast<std::size_t>(num_halfedges(g));
  if (nf == 0) throw Invalid_connectivity("the input mesh has no face");
  out.number_of_vertices = static_cast<size_type>(nv);
  for (const auto v : vertices(g))
    if (static_cast<std::size_t>(get(vim, v)) >= nv)
      throw Invalid_argument("the input's vertex indices are not in [0, number of vertices): collect its garbage first");

  std::vector<size_type> halfedge_edge(nh, null_index);
  size_type ne = 0;
  for (const auto e : edges(g)) {
    const auto h = halfedge(e, g);
    const std::size_t i = get(him, h), j = get(him, opposite(h, g));
    if (i >= nh || j >= nh) throw Invalid_argument("the input's halfedge indices are out of range");
    halfedge_edge[i] = halfedge_edge[j] = ne++;
  }
  out.lengths.assign(ne, FT(0));
  std::vector<unsigned char> has_length(ne, 0);
  out.faces.assign(nf, {});
  out.face_edges.assign(nf, {});
  for (const auto f : faces(g)) {
    const std::size_t fi = get(fim, f);
    if (fi >= nf) throw Invalid_argument("the input's face indices are out of range: collect its garbage first");
    int k = 0;
    for (const auto h : halfedges_around_face(halfedge(f, g), g)) {
      if (k == 3) throw Invalid_connectivity("face " + std::to_string(fi) + " is not a triangle");
      const auto s = source(h, g), t = target(h, g);
      const size_type e = halfedge_edge[get(him, h)];
      out.faces[fi][k] = static_cast<size_type>(get(vim, s));
      out.face_edges[fi][k] = e;
      if (!has_length[e]) {
        const FT l = point_distance<FT>(get(vpm, s), get(vpm, t), sqrt_);
        out.lengths[e] = l;
        has_length[e] = 1;
      }
      ++k;
    }
    if (k != 3) throw Invalid_connectivity("face " + std::to_string(fi) + " is not a triangle");
  }
  // Edges used by no face (isolated edges of a graph) are not part of a surface.
  for (size_type e = 0; e < ne; ++e)
    if (!has_length[e]) throw Invalid_connectivity("edge " + std::to_string(e) + " of the input is in no face");
  return out;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
