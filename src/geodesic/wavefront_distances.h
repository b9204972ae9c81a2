// Exact single-source geodesic distances at the vertices only, by triangle-oriented wavefront
// propagation: a second exact engine beside compute_exact_geodesic (exact_geodesic.h) for callers
// that read vertex distances alone (no window field, no edge summaries).
//
// The ideas are those of Qin, Han, Yu, Yang, Zhang, "Fast and exact discrete geodesic computation
// based on triangle-oriented wavefront propagation", ACM TOG 35(4) (SIGGRAPH 2016), with the
// window filters of Xin & Wang, "Improving Chen and Han's algorithm on the discrete geodesic
// problem", ACM TOG 28(4), 2009:
//  - windows on an edge are never intersected with those the edge held before: they may overlap
//    (only the windows of one list are cut at their ends against each other), and each edge side
//    holds a list of the windows waiting to enter the face beyond it;
//  - a list is propagated as a whole (all the windows entering one face together), in the order of
//    its smallest key in a monotone bucket queue;
//  - windows are discarded by provably safe rules that use the vertices' current distances (each
//    the length of a real path) and the best path to the face's apex among the list's windows (the
//    "one angle, two sides" rule: no shortest path crosses it); detail/wavefront.h has the proofs.
// Unfolding uses 2D frames and vectors only (no trigonometry); windows live in one flat pool with a
// free list.
//
// The mesh preparation (packed halfedges, pseudo-sources at saddle, boundary and degenerate-corner
// vertices), the tolerances and the checks are those of the MMP engine (detail/mesh_geometry.h,
// detail/tolerances.h), so both engines agree on the same inputs to round-off.
//
// Preconditions: `mesh` is a triangle mesh and `source` a vertex index in [0, n_vertices), else
// hcut::InputError; `connectivity` was built from `mesh`, else std::invalid_argument.
// Several components are fine: vertices the source cannot reach get +inf.
// A vertex of the source's component left without a distance is an AlgorithmError. When the
// bounding box spans more than 1e7 median edge lengths (as with one vertex far from the rest), the
// tolerances relative to the distances cannot resolve the mesh and overlapping windows could circle
// it for very long: the MMP engine (exact_geodesic.h) computes the distances then, with its rules
// (an InputError naming the farthest vertex when one is left without a distance). So it does for a
// mesh with a degenerate or very thin face (an edge or a height below detail/tolerances.h's
// kThinFace times the face's longest edge), across which the wavefront's tolerances are as large as
// the face itself (or its unfolding has no frame at all), and for a mesh with a very sharp cone tip
// (an interior vertex with a total angle below kSharpCone, as at a far outlier), around which its
// windows would wind for very long.
// Cancellation (opts.progress.cancel) throws hcut::Cancelled; a cancelled result is never returned.
// A computation whose window pool would pass opts.memory_budget throws hcut::MemoryBudgetError.
#pragma once

#include <cstddef>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/progress.h"

namespace hcut {

struct WavefrontDistanceOptions {
  // Progress callback ("geodesic", fraction of vertices reached) and cancel token, polled every few
  // thousand lists.
  Progress progress;
  // Memory budget in bytes (memory_budget.h): 0 (the default) is three quarters of the machine's
  // physical memory. Checked whenever the window pool grows.
  std::size_t memory_budget = 0;
};

struct WavefrontDistanceStats {
  long long windows_created = 0;     // windows put into a list (after the filters)
  long long windows_propagated = 0;  // windows carried across a face
  long long windows_pruned = 0;      // windows or children discarded by the vertex filters
  long long windows_split_cut = 0;   // children cut by the apex rule (a part or the whole child)
  long long lists_propagated = 0;    // edge-side lists carried across their face
  long long pseudo_sources = 0;      // vertex emissions
  std::size_t peak_windows = 0;      // most windows alive at once
  std::size_t peak_bytes = 0;        // pool + queue + per-halfedge and per-vertex arrays + geometry
  double geometry_seconds = 0, propagation_seconds = 0;
  // The bounding box spans more than 1e7 median edge lengths (a far outlier), some face is
  // degenerate or thinner than kThinFace, or some vertex's total angle is below kSharpCone: the MMP
  // engine computed the distances (and the counts above are its own).
  bool delegated_to_mmp = false;
};

// Geodesic distance from `source` to every vertex (+inf where unreachable).
std::vector<double> compute_wavefront_distances(const Mesh& mesh, int source,
                                                const WavefrontDistanceOptions& opts = {},
                                                WavefrontDistanceStats* stats = nullptr);
// The same with the mesh's connectivity, when the caller has built it already (from `mesh`).
std::vector<double> compute_wavefront_distances(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                                const WavefrontDistanceOptions& opts = {},
                                                WavefrontDistanceStats* stats = nullptr);

}  // namespace hcut
