// The mesh as the exact engine reads it: packed halfedges with each face's apex laid out in its
// edges' frames, edge lengths, outgoing halfedges per vertex, and which vertices may become
// pseudo-sources (saddles, boundary vertices, vertices of degenerate corners).
#pragma once

#include <cstdint>
#include <limits>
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
  bool thin_faces = false;  // some face has an edge or a height below kThinFace of its longest edge
  // The smallest total angle around an interior vertex (radians; infinity when there is none).
  double sharpest_cone = std::numeric_limits<double>::infinity();

  int from(int h) const { return he[h ^ 1].to; }
  std::size_t bytes() const {
    return he.capacity() * sizeof(Halfedge) + len.capacity() * 8 + v_begin.capacity() * 4 + v_out.capacity() * 4 +
           pseudo.capacity() * 2;
  }
};

// The packed arrays of `mesh`, whose connectivity and cached lengths and angles are `connectivity`
// (built from the same mesh).
Geometry build_geometry(const Mesh& mesh, const MeshConnectivity& connectivity);

// The apex of face(h) in h's own frame (from(h) at the origin, to(h) on the positive x axis), as
// the wavefront engine reads it: it turns windows into the frames of face(h)'s other two edges by
// rotations built from these coordinates over those edges' lengths. Each coordinate is computed
// from the end of h nearer the apex, so that it keeps its relative precision when the apex is very
// close to that end; Halfedge's canonical apex_x, flipped (L - x), and a height computed from the
// far end would not, and the rotation into a very short edge's frame would then be off by their
// error over that edge's length.
struct ApexFrame {
  double x_from;  // along h, measured from from(h)
  double x_to;    // along h reversed, measured from to(h) (L - x_from)
  double y;       // distance from h's line, >= 0
};
// One per halfedge of g (zero for halfedges outside the mesh); g was built from `mesh`.
BulkVector<ApexFrame> build_apex_frames(const Mesh& mesh, const Geometry& g);

// Median of the positive finite edge lengths (1 when there is none).
double median_edge_length(const Geometry& g);

}  // namespace hcut::geodesic_detail
