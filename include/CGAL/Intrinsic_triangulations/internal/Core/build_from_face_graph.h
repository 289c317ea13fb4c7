// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_BUILD_FROM_FACE_GRAPH_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CORE_BUILD_FROM_FACE_GRAPH_H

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

// The squared length between two points of any kernel (2D or 3D), computed
// in FT from the coordinates: rounded for double, exact for exact types.
template <class FT, class Point>
FT squared_point_distance(const Point& p, const Point& q) {
  constexpr int dim = Ambient_dimension<Point>::value;
  using Coordinate = std::decay_t<decltype(p.cartesian(0))>;
  if constexpr (std::is_same_v<FT, double> && std::is_floating_point_v<Coordinate>) {
    // The common case, kept lean: non-finite coordinates give a non-finite
    // length, which the triangulation reports with the edge's vertices.
    double s = 0;
    for (int i = 0; i < dim; ++i) {
      const double d = double(p.cartesian(i)) - double(q.cartesian(i));
      s += d * d;
    }
    return s;
  }
  else {
    FT s(0);
    for (int i = 0; i < dim; ++i) {
      const FT d = coordinate_to<FT>(p.cartesian(i)) - coordinate_to<FT>(q.cartesian(i));
      s = s + d * d;
    }
    return s;
  }
}

template <class FT>
struct Face_graph_arrays {
  size_type number_of_vertices = 0, number_of_faces = 0;
  std::vector<size_type> next, target, face;  // per halfedge, halfedges 2e and 2e+1 forming edge e
  std::vector<size_type> face_halfedge;       // per face: the graph's halfedge(f)
  std::vector<FT> lengths;                    // per edge
};

// Reads the graph's own halfedge structure (precondition: a valid halfedge
// graph, as CGAL::is_valid_halfedge_graph checks; faces that are not
// triangles are reported); triangulation vertex i is the
// vertex of index i of the graph's (initialized) vertex index map, face f
// likewise, and edge e the e-th edge of edges(g). The lengths are the square
// roots of the squared distances, taken by `sqrt_all(std::vector<FT>&)` in
// place, all at once (the square roots of doubles go faster in packs).
template <class FT, class FaceGraph, class NamedParameters, class SqrtAll>
Face_graph_arrays<FT> read_face_graph(const FaceGraph& g, const NamedParameters& np, const SqrtAll& sqrt_all) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, g));
  const auto vim = get_initialized_vertex_index_map(g, np);
  const auto fim = get_initialized_face_index_map(g, np);

  Face_graph_arrays<FT> out;
  const std::size_t nv = static_cast<std::size_t>(std::distance(vertices(g).begin(), vertices(g).end()));
  const std::size_t nf = static_cast<std::size_t>(std::distance(faces(g).begin(), faces(g).end()));
  if (nf == 0) throw Invalid_connectivity("the input mesh has no face");
  if (nv >= null_index || 2 * std::size_t(num_edges(g)) >= null_index || std::size_t(num_halfedges(g)) >= null_index)
    throw Invalid_argument("the input mesh is too large for 32-bit indices");
  out.number_of_vertices = static_cast<size_type>(nv);
  out.number_of_faces = static_cast<size_type>(nf);

  // Edge e is the e-th edge of edges(g) (the edge index order of a
  // Surface_mesh without garbage), with our halfedge 2e the one of smaller
  // halfedge index and 2e+1 the other. (`halfedge(edge(h))` need not be
  // canonical: CGAL's edge descriptors may remember an orientation.) The
  // numbering goes through the halfedge index map only: CGAL 5.5 cannot make
  // an edge index map of a Polyhedron_3 without ids (its edge descriptor
  // always claims an id()) nor of a Triangulation_2 (its edge descriptor has
  // no hash).
  const auto him = get_initialized_halfedge_index_map(g, np);
  const std::size_t nh = static_cast<std::size_t>(num_halfedges(g));
  using GT = boost::graph_traits<FaceGraph>;
  // Sides per face: in a valid halfedge graph the halfedges of a face form
  // one cycle, so a face is a triangle exactly when it has three. (A count
  // cannot overflow: it is at most the number of halfedges.)
  std::vector<size_type> sides;
  // Reads the connectivity, with our halfedge of each graph halfedge given by
  // `ours`; returns false, having read nothing useful, if `same_numbering`
  // (the graph's own halfedge indices are ours: edge e has halfedges 2e and
  // 2e+1, as in a Surface_mesh without garbage, which spares a look-up table
  // whose random accesses are otherwise a good part of the reading time) is
  // found not to hold.
  const auto read_connectivity = [&](auto same_numbering_tag, std::size_t ne, const auto& ours) -> bool {
    constexpr bool same_numbering = decltype(same_numbering_tag)::value;
    if constexpr (same_numbering)
      if (nh != 2 * ne) return false;
    out.next.assign(2 * ne, null_index);
    out.target.assign(2 * ne, null_index);
    out.face.assign(2 * ne, null_index);
    sides.assign(nf, 0);
    const auto face_number = [&](const auto& f) -> size_type {
      const std::size_t i = get(fim, f);
      if (i >= nf) throw Invalid_argument("the input's face indices are out of range: collect its garbage first");
      ++sides[i];
      return static_cast<size_type>(i);
    };
    std::size_t k = 0;
    for (const auto& e : edges(g)) {
      const auto h0 = halfedge(e, g);
      const auto h1 = opposite(h0, g);
      const std::size_t i = get(him, h0), j = get(him, h1);
      if (i >= nh || j >= nh)
        throw Invalid_argument("the input's halfedge indices are out of range: collect its garbage first");
      size_type k0;
      if constexpr (same_numbering) {
        if (k >= ne || i != 2 * k || j != 2 * k + 1) return false;
        k0 = static_cast<size_type>(i);
      } else {
        k0 = ours(h0);
      }
      const size_type k1 = k0 ^ 1u;
      const std::size_t v0 = get(vim, target(h0, g)), v1 = get(vim, target(h1, g));
      if (v0 >= nv || v1 >= nv)
        throw Invalid_argument("the input's vertex indices are not in [0, number of vertices): collect its garbage first");
      out.next[k0] = ours(next(h0, g));
      out.next[k1] = ours(next(h1, g));
      out.target[k0] = static_cast<size_type>(v0);
      out.target[k1] = static_cast<size_type>(v1);
      const auto f0 = face(h0, g), f1 = face(h1, g);
      if (f0 != GT::null_face()) out.face[k0] = face_number(f0);
      if (f1 != GT::null_face()) out.face[k1] = face_number(f1);
      else if (f0 == GT::null_face())
        throw Invalid_connectivity("edge " + std::to_string(k) + " is in no face");
      ++k;
    }
    return !same_numbering || k == ne;
  };
  const auto identity = [&](const auto& h) -> size_type {
    const std::size_t i = get(him, h);
    if (i >= nh) throw Invalid_argument("the input's halfedge indices are out of range: collect its garbage first");
    return static_cast<size_type>(i);
  };
  std::vector<size_type> edge_of;  // per graph halfedge index, our edge, when the numberings differ
  const auto through_table = [&](const auto& h) -> size_type {
    const std::size_t i = get(him, h);
    if (i >= nh || edge_of[i] == null_index)
      throw Invalid_argument("the input's halfedge indices are out of range: collect its garbage first");
    return static_cast<size_type>(2 * std::size_t(edge_of[i]) + (i < get(him, opposite(h, g)) ? 0 : 1));
  };
  std::size_t ne = static_cast<std::size_t>(num_edges(g));
  const bool same_numbering = read_connectivity(std::true_type(), ne, identity);
  if (!same_numbering) {
    edge_of.assign(nh, null_index);
    ne = 0;
    for (const auto& e : edges(g)) {
      const std::size_t i = get(him, halfedge(e, g)), j = get(him, opposite(halfedge(e, g), g));
      if (i >= nh || j >= nh)
        throw Invalid_argument("the input's halfedge indices are out of range: collect its garbage first");
      edge_of[i] = edge_of[j] = static_cast<size_type>(ne);
      ++ne;
    }
    read_connectivity(std::false_type(), ne, through_table);
  }
  const auto ours = [&](const auto& h) -> size_type { return same_numbering ? identity(h) : through_table(h); };
  out.lengths.resize(ne);
  // The lengths in a loop of their own: reading the points is a random access
  // per edge end, and a short loop body lets many of them be in flight at once.
  {
    std::size_t k = 0;
    for (const auto& e : edges(g)) {
      const auto h0 = halfedge(e, g);
      const std::size_t ei = same_numbering ? k : edge_of[get(him, h0)];
      out.lengths[ei] = squared_point_distance<FT>(get(vpm, source(h0, g)), get(vpm, target(h0, g)));
      ++k;
    }
  }
  sqrt_all(out.lengths);
  out.face_halfedge.assign(nf, null_index);
  for (const auto& f : faces(g)) {
    const std::size_t fi = get(fim, f);
    if (fi >= nf) throw Invalid_argument("the input's face indices are out of range: collect its garbage first");
    out.face_halfedge[fi] = ours(halfedge(f, g));
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (sides[f] != 3)
      throw Invalid_connectivity("face " + std::to_string(f) + " is not a triangle (" + std::to_string(sides[f]) +
                                 " sides)");
  return out;
}

} // namespace internal
} // namespace Intrinsic_triangulations
} // namespace CGAL

#endif
