// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_DISK_DOUBLE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_INTERNAL_CONFORMAL_DISK_DOUBLE_H

// The double of a disk: two copies of a triangulated disk glued along their
// boundary, the second with its orientation reversed, a closed sphere. Built
// from faces and explicit edge indices, so that an interior edge between two
// boundary vertices and its copy stay two edges (a gluing by vertex pairs
// would merge them).

#include <CGAL/Intrinsic_triangulations/Delta_complex.h>
#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>
#include <CGAL/Intrinsic_triangulations/internal/Conformal/conformal_boundary.h>

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL::Intrinsic_triangulations::internal {

// Where an element of the double comes from.
enum class Double_side : unsigned char { original, seam, copy };

// The correspondence between a disk and its double. The double's first
// vertices, edges and faces are the disk's live ones in index order (the same
// indices when the disk has no removed elements); the copies of the interior
// vertices, of the interior edges and of all faces follow. The boundary
// vertices and edges (the seam) are shared by both copies.
struct Disk_double {
  std::vector<Vertex_index> disk_vertex;    // per double vertex: the disk vertex it is a copy of
  std::vector<Vertex_index> mirror_vertex;  // per double vertex: its image under the swap of the copies
  std::vector<Double_side> vertex_side;     // per double vertex: original interior, seam, copy interior
  std::vector<Edge_index> disk_edge;        // per double edge
  std::vector<Edge_index> mirror_edge;      // per double edge
  std::vector<Double_side> edge_side;       // per double edge
  std::vector<Face_index> disk_face;        // per double face
  std::vector<Face_index> mirror_face;      // per double face
  std::vector<unsigned char> face_is_copy;  // per double face
  std::vector<Vertex_index> double_vertex;  // per disk vertex index: its vertex in the original copy
  std::vector<Face_index> double_face;      // per disk face index: its face in the original copy
  // The disk's boundary loop in `next` order of its border halfedges:
  // seam_edges[i] joins seam_vertices[i] and seam_vertices[i + 1 mod n].
  std::vector<Vertex_index> seam_vertices;
  std::vector<Edge_index> seam_edges;
  std::vector<double> seam_input_lengths;  // the disk's lengths of the seam edges
};

// The double of `disk` (connected, one boundary loop, genus 0) as a `Tri`
// (an Intrinsic_triangulation of any traits and policy), with the
// correspondence. Lengths are copied as the disk's `FT` converted to `Tri`'s.
// \throws Invalid_argument if `disk` is not a topological disk.
template <class Tri, class Disk>
std::pair<Tri, Disk_double> make_disk_double(const Disk& disk) {
  using FT = typename Tri::FT;
  using DTraits = typename Disk::Traits_type;
  const Delta_complex& dc = disk.complex();
  const Surface_topology topo = surface_topology(dc);
  if (topo.components != 1 || topo.border_loops.size() != 1 || topo.euler_characteristic != 1)
    throw Invalid_argument("the double of a disk needs a topological disk (connected, one boundary loop, genus 0); "
                           "this surface has " + std::to_string(topo.components) + " components, " +
                           std::to_string(topo.border_loops.size()) + " boundary loops and Euler characteristic " +
                           std::to_string(topo.euler_characteristic));
  Disk_double D;
  const size_type none = null_index;
  std::vector<size_type> vid(dc.vertex_capacity(), none), cvid(dc.vertex_capacity(), none);
  std::vector<size_type> eid(dc.edge_capacity(), none), ceid(dc.edge_capacity(), none);
  size_type nv = 0, ne = 0, nf = 0;
  for (const Vertex_index v : dc.vertices()) vid[v.idx()] = nv++;
  for (const Edge_index e : dc.edges()) eid[e.idx()] = ne++;
  for (const Face_index f : dc.faces()) {
    (void)f;
    ++nf;
  }
  D.double_vertex.assign(dc.vertex_capacity(), Vertex_index());
  for (const Vertex_index v : dc.vertices()) {
    D.double_vertex[v.idx()] = Vertex_index(vid[v.idx()]);
    D.disk_vertex.push_back(v);
    D.vertex_side.push_back(dc.is_border(v) ? Double_side::seam : Double_side::original);
  }
  for (const Vertex_index v : dc.vertices()) cvid[v.idx()] = dc.is_border(v) ? vid[v.idx()] : nv++;
  for (const Vertex_index v : dc.vertices())
    if (!dc.is_border(v)) {
      D.disk_vertex.push_back(v);
      D.vertex_side.push_back(Double_side::copy);
    }
  D.mirror_vertex.assign(nv, Vertex_index());
  for (const Vertex_index v : dc.vertices()) {
    D.mirror_vertex[vid[v.idx()]] = Vertex_index(cvid[v.idx()]);
    D.mirror_vertex[cvid[v.idx()]] = Vertex_index(vid[v.idx()]);
  }

  std::vector<FT> length;
  for (const Edge_index e : dc.edges()) {
    D.disk_edge.push_back(e);
    D.edge_side.push_back(dc.is_border(e) ? Double_side::seam : Double_side::original);
    length.push_back(FT(DTraits::to_double(disk.length(e))));
  }
  for (const Edge_index e : dc.edges()) ceid[e.idx()] = dc.is_border(e) ? eid[e.idx()] : ne++;
  for (const Edge_index e : dc.edges())
    if (!dc.is_border(e)) {
      D.disk_edge.push_back(e);
      D.edge_side.push_back(Double_side::copy);
      length.push_back(length[eid[e.idx()]]);
    }
  D.mirror_edge.assign(ne, Edge_index());
  for (const Edge_index e : dc.edges()) {
    D.mirror_edge[eid[e.idx()]] = Edge_index(ceid[e.idx()]);
    D.mirror_edge[ceid[e.idx()]] = Edge_index(eid[e.idx()]);
  }

  // Face f = (v0, v1, v2) with sides e0 = v0v1, e1 = v1v2, e2 = v2v0; its copy
  // (v0', v2', v1') has the sides e2', e1', e0' in that order.
  std::vector<std::array<size_type, 3>> faces(2 * std::size_t(nf)), edges(2 * std::size_t(nf));
  D.double_face.assign(dc.face_capacity(), Face_index());
  D.disk_face.resize(2 * std::size_t(nf));
  D.mirror_face.resize(2 * std::size_t(nf));
  D.face_is_copy.assign(2 * std::size_t(nf), 0);
  size_type i = 0;
  for (const Face_index f : dc.faces()) {
    const Halfedge_index h0 = dc.halfedge(f), h1 = dc.next(h0), h2 = dc.next(h1);
    const size_type v[3] = {dc.source(h0).idx(), dc.source(h1).idx(), dc.source(h2).idx()};
    const size_type e[3] = {dc.edge(h0).idx(), dc.edge(h1).idx(), dc.edge(h2).idx()};
    faces[i] = {vid[v[0]], vid[v[1]], vid[v[2]]};
    edges[i] = {eid[e[0]], eid[e[1]], eid[e[2]]};
    faces[nf + i] = {cvid[v[0]], cvid[v[2]], cvid[v[1]]};
    edges[nf + i] = {ceid[e[2]], ceid[e[1]], ceid[e[0]]};
    D.double_face[f.idx()] = Face_index(i);
    D.disk_face[i] = D.disk_face[nf + i] = f;
    D.mirror_face[i] = Face_index(nf + i);
    D.mirror_face[nf + i] = Face_index(i);
    D.face_is_copy[nf + i] = 1;
    ++i;
  }
  for (const Halfedge_index h : topo.border_loops.front()) {
    D.seam_vertices.push_back(Vertex_index(vid[dc.source(h).idx()]));
    D.seam_edges.push_back(Edge_index(eid[dc.edge(h).idx()]));
    D.seam_input_lengths.push_back(DTraits::to_double(disk.length(dc.edge(h))));
  }
  return {Tri(nv, faces, edges, std::move(length), Geometry_check::allow_degenerate_faces), std::move(D)};
}

} // namespace CGAL::Intrinsic_triangulations::internal

#endif
