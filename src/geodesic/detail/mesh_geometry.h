// The mesh as the exact engine reads it: packed halfedges with each face's apex laid out in its
// edges' frames, edge lengths, outgoing halfedges per vertex, and which vertices may become
// pseudo-sources (saddles, boundary vertices, vertices of degenerate corners).
#pragma once

#include <cstdint>
#include <vector>

#include "geodesic/bulk_memory.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut::geodesic_detail {

struct Geometry {
  int nv = 0, ne = 0, nf = 0;
  // Per halfedge, packed (propagating a window reads all of these for one halfedge: one cache line
  // instead of five arrays): to vertex, face (-1 outside), next halfedge, the one after it
  // (next(next(h)), -1 when next is -1: the face's third halfedge without a second dependent load;
  // it fills what was padding), and the apex of face(h) (the vertex opposite h) in the canonical
  // frame of edge(h): x along from(2e)->to(2e), y >= 0 its distance from the edge's line.
  struct Halfedge {
    int to, face, next, next2;
    double apex_x, apex_y;
  };
  static_assert(sizeof(Halfedge) == 32, "both halfedges of an edge in one cache line");
  // The per-mesh and per-run arrays are BulkVectors (bulk_memory.h): on small meshes, fresh heap
  // memory for them each run costs page faults and heap trimming.
  BulkVector<Halfedge> he;
  BulkVector<double> len;         // per edge
  std::vector<uint32_t> v_begin;  // CSR of outgoing halfedges per vertex
  BulkVector<int> v_out;
  std::vector<uint8_t> pseudo;  // vertex may become a pseudo-source
  std::vector<uint8_t> boundary;
  double diagonal = 0;  // of the bounding box
  bool degenerate_faces = false;  // some face has a zero-length edge or zero height (kDegenerate)

  int from(int h) const { return he[h ^ 1].to; }
  std::size_t bytes() const {
    return he.capacity() * sizeof(Halfedge) + len.capacity() * 8 + v_begin.capacity() * 4 + v_out.capacity() * 4 +
           pseudo.capacity() * 2;
  }
};

// The packed arrays of `mesh`, whose connectivity and cached lengths and angles are `connectivity`
// (built from the same mesh).
Geometry build_geometry(const Mesh& mesh, const MeshConnectivity& connectivity);

// Median of the positive finite edge lengths (1 when there is none).
double median_edge_length(const Geometry& g);

}  // namespace hcut::geodesic_detail
