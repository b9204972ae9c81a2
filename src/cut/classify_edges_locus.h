// A complete crossing detector ("locus" rule, issue 9; NOTES.md "What the paper's rules miss"):
// an edge is a jump edge where the cut locus of v_s passes it, i.e. where two adjacent windows on
// it -- sharing the point x where one ends and the next begins -- carry two different shortest
// paths to x. Two tests, either suffices:
//  1. Angle: their arrival directions at (x, 0) differ by more than `angle_threshold`. Directions
//     are compared in one frame for the whole edge: the pseudo-source of a window that came through
//     face 1 is mirrored (y -> -y), so head-on meetings (the paper's green case) give angles near π
//     and shallow meetings (fronts crossing e through the same face, which the paper's rules miss)
//     give the angle between the two fronts.
//  2. Class: their paths have different Z2 homology classes (the sum, over the edges a path crosses,
//     of a cocycle basis dual to a tree-cotree homology basis; windows inherit their parent's class,
//     paths through a pseudo-source vertex are pushed off it to one side). The loop made of the two
//     paths is then not null-homologous: x is on the part of the locus that carries the handle
//     loops, however small the angle. The angle alone misses such crossings where the two paths
//     nearly tie at a saddle vertex (a near-symmetric mesh: double-torus-example.off, symmetric to
//     ~1e-6, gives 0.05-0.3 degrees between paths round a handle either way; a smooth genus-3 mesh
//     0.9 degrees), because both then arrive almost along the same ray past that vertex.
// Shadow boundaries are not counted: behind a saddle vertex p, the window emitted by p and the one
// grazing p have the same direction (p is on the ray) and the same class (p's own shortest path is
// the grazing one; p's class is taken from its arrival).
// Vertex rule: a vertex is on the locus when two windows reach it at its distance (1e-9 relative)
// from directions more than the threshold apart or with different classes; an edge joining two
// locus vertices, and the two edges at a locus vertex of a face whose opposite edge jumps, are
// marked too. This covers the locus running through vertices and along edges (symmetric meshes),
// which no window boundary inside an edge shows.
// Red = (green ∪ jump) pruned of dangling edges, yellow its neighbours, as for the paper's rules.
//
// Why this is robust. The class test has no threshold: every loop avoiding the detected set is
// null-homologous (along such a loop all shortest paths have one class), so h1_red = h1_rho = 2g on
// a closed surface for any angle threshold (tests/cut/test_locus.cpp, 0.1 to 179 degrees). The
// angle threshold only decides how much of the locus's tree part is found besides: directions are
// unit vectors, so the test is scale invariant; the angle tends to zero only towards the tips of the
// locus's branches (e.g. the branch behind a slightly convex vertex, whose angle is about that
// vertex's angle defect), and tips are dangling and pruned anyway; vertex noise of relative size ε
// gives spurious angles O(ε). The default, 1 degree, is far above the noise and keeps the branches
// of near-flat vertices out of red.
// Cost: the classes need each window's parent (found on edge_p by its unfolded image) and 2g bits
// per window, on top of the paper rule's one pass (docs/performance.md has the figures).
#pragma once

#include <numbers>

#include "cut/classify_edges.h"

namespace hcut {

struct LocusOptions {
  double angle_threshold = 1.0 * std::numbers::pi / 180.0;  // radians, in (0, π)
  bool include_green = true;                                // add the paper's green edges (5.1)
  bool vertex_rule = true;                                  // also mark edges at locus vertices (see above)
  bool class_rule = true;                                   // also count meetings of paths of different homology class
  ClassifyOptions classify;                                 // homology on/off
};

// Preconditions as classify_edges, but with the windows (std::invalid_argument when the field is not
// this mesh's, was computed with keep_field = false, or a threshold outside (0, π)). Windows whose parent cannot be found (none on the shared models) have
// no class and are judged by the angle alone; on a surface with boundary the class of paths through
// boundary pseudo-sources is known as well, but only closed surfaces get the h1 = 2g guarantee.
EdgeClasses classify_edges_locus(const Mesh& mesh, const GeodesicField& field, const LocusOptions& options = {});
// The same with the mesh's connectivity, when the caller has built it already.
EdgeClasses classify_edges_locus(const Mesh& mesh, const MeshConnectivity& connectivity, const GeodesicField& field,
                                 const LocusOptions& options = {});

}  // namespace hcut
