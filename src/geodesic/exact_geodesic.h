// Exact single-source geodesic distances on a triangle mesh by window propagation.
//
// Mitchell, Mount, Papadimitriou, "The discrete geodesic problem", SIAM J. Comput. 16(4), 1987, in the
// practical form of Surazhsky, Surazhsky, Kirsanov, Gortler, Hoppe, "Fast exact and approximate
// geodesics on meshes", SIGGRAPH 2005 (exact variant by default: windows are intersected and
// trimmed, never merged; their approximate variant with merge_tolerance > 0). Windows wait in a
// monotone bucket queue keyed by their smallest distance, buckets a tenth of the median edge length
// wide (bucket_queue.h: the order matters for the work, not for the field), with lazy deletion
// through per-window version stamps. Saddle vertices (total angle > 2π, or within 1e-9 of flat), boundary
// vertices and vertices of degenerate (zero-area / zero-length) corners become pseudo-sources.
// A new window is not inserted when a provably safe filter shows that every point of it is strictly
// closer along its edge from one of the edge's endpoints, whose distance is already known (one of
// the rules of Xin & Wang, "Improving Chen and Han's algorithm on the discrete geodesic problem",
// ACM TOG 28(4), 2009; see propagator.cpp for the proof). Paths along an edge from a
// pseudo-source ("radial" windows) are not propagated: they are merged into the field at the end.
//
// Numerics (detail/tolerances.h): windows narrower than 1e-13 L are dropped, gaps up to 1e-8 L left by
// them are closed in the output (so each reached edge's windows partition [0, L] exactly); a new
// window displaces an old one only where it is shorter by more than 1e-12 (relative), so equal
// windows keep the first one deterministically. Pseudo-sources emit onto every edge around them
// (trimming keeps only what is shortest). Same input and options give the same field bit for bit.
// Agreement with CGAL's Surface_mesh_shortest_path: <= 2.2e-15 relative on every shared model
// (tests/geodesic); speed and memory: tests/bench_geodesic.
//
// Preconditions: `mesh` is a triangle mesh (every face has 3 vertices; OpenMesh guarantees
// manifoldness), `source` is a vertex index in [0, n_vertices). Otherwise hcut::InputError.
// Several components are fine: vertices the source cannot reach get +inf, their edges no windows.
// A vertex of the source's component left without a distance is an InputError when the bounding
// box spans more than 1e7 median edge lengths (the relative tolerances of detail/tolerances.h cannot
// resolve such a spread, as with one vertex far from the rest; the message names the farthest
// vertex), an AlgorithmError otherwise.
// Cancellation (opts.progress.cancel) throws hcut::Cancelled; a cancelled field is never returned.
// A computation that would pass opts.memory_budget throws hcut::MemoryBudgetError (an InputError).
#pragma once

#include <functional>
#include <limits>
#include <span>

#include "geodesic/geodesic_field.h"
#include "geodesic/memory_budget.h"
#include "geodesic/queue_work_stats.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/progress.h"

namespace hcut {

struct ExactGeodesicOptions {
  // Stop once every window closer than this has been propagated. Vertex distances below the radius
  // are exact; the field is then marked complete = false (stop_radius set).
  double stop_radius = std::numeric_limits<double>::infinity();
  // Progress callback ("geodesic", fraction of faces reached) and cancel token, polled every few
  // thousand windows.
  Progress progress;
  // The provably safe vertex-distance filter (exactness is unchanged; off only for measurements).
  bool prune = true;
  // Surazhsky et al. 2005's approximate algorithm (window merging) when > 0: two adjacent
  // windows on an edge that arrived through the same face and wait in the queue are replaced by one
  // window with a new pseudo-source, when that window reproduces the distances at both outer ends
  // exactly and changes them at the junction, midpoints and quarter points by no more than
  // merge_tolerance times the mesh's bounding-box diagonal. Fewer windows, faster, no longer exact:
  // the field says so (GeodesicField::merge_tolerance). 0 (the default) is the exact algorithm,
  // bit for bit. Measured errors: tests/geodesic/test_approximate_geodesic.cpp.
  double merge_tolerance = 0;
  // Pool groups (memory only, the field is the same bit for bit): the edges are split into this many
  // groups whose windows live in blocks of their own, freed group by group while the field is
  // built, so the pool and the field never exist whole at once (one group with keep_field = false,
  // where no field is built). 0: automatic (8 from 65,536 edges on, else 1).
  int pool_groups = 0;
  // true: the whole window field (GeodesicField::windows). false: no windows are kept; instead each
  // edge's summary (GeodesicField::edge_summary, geodesic/edge_summary.h: what the paper's edge
  // classes and both peelings read) is written as soon as the edge is final -- every distance on it
  // lies below the queue's smallest key, so no later window can change it -- and its windows go
  // back to the pool, so memory follows the wavefront instead of the field. Vertex distances and
  // summaries are those of the whole field's, bit for bit (tests/geodesic). In the approximate
  // algorithm (merge_tolerance > 0) edges are summarized only at the end.
  bool keep_field = true;
  // keep_field = false: called for every edge with its windows as the whole field holds them,
  // as soon as they are final (and, at the end, once more for an edge that took windows after that
  // in parts its windows left uncovered: with those only), on the propagation's thread; `windows`
  // is valid during the call only. What the caller reads of the field without keeping it
  // (isolines.h). Not called with keep_field = true.
  std::function<void(int edge, std::span<const Window> windows)> on_final_edge;
  // keep_field = false: false writes no edge summaries, only the whole field's window count
  // (GeodesicField::counted_windows), for callers that read the vertex distances alone. Edges are
  // still finalized and freed as with summaries; the propagation and the distances are the same bit
  // for bit. Ignored (summaries written) when on_final_edge is set.
  bool edge_summaries = true;
  // Memory budget in bytes for the propagation and the field (memory_budget.h): 0 (the default) is
  // three quarters of the machine's physical memory. Checked where the window pool takes a new
  // block and before each part of the field is assembled, so a computation that would pass it
  // stops with MemoryBudgetError before taking the memory. keep_field = false or merge_tolerance > 0
  // need far less than the whole field.
  std::size_t memory_budget = 0;
  // Memory a caller holds for this computation while it propagates (an on_final_edge callback that
  // keeps windows): when set, its `caller` bytes count against memory_budget with the pool's, and
  // the engine writes its own into `engine` and its resolved budget into `budget`
  // (memory_budget.h). Null: the engine's bytes alone.
  MemoryBudgetShare* budget_share = nullptr;
};

// Statistics of one run (also useful for the benchmark).
struct ExactGeodesicStats {
  long long windows_created = 0;        // windows made (including those trimmed away later)
  long long windows_propagated = 0;     // windows popped and propagated across a face
  long long windows_pruned = 0;         // windows or children discarded by the vertex filter
  long long windows_inserted = 0;       // windows offered to their edge after the filter
  long long insertions_kept_nothing = 0;  // of those: nothing of the new window stayed on the edge
  long long pseudo_sources = 0;         // vertex emissions
  long long windows_merged = 0;         // merges of the approximate algorithm (merge_tolerance > 0)
  std::size_t peak_windows = 0;         // most windows alive at once (in the pool)
  long long edges_finalized_early = 0;  // keep_field = false: edges summarized before the queue ran empty
  std::size_t peak_bytes = 0;           // peak bytes of the propagation: window pool + queue + arrays
  // Peak bytes of the whole computation: the propagation's, or, while the field is built and the
  // pool freed group by group, what is left of the pool plus the field so far (the field alone
  // stays afterwards), whichever is more.
  std::size_t total_peak_bytes = 0;
  QueueWorkStats queue;  // the propagation queue's work
  // Wall seconds of the three phases: the mesh's packed geometry, the propagation, the field's
  // assembly from the surviving windows.
  double geometry_seconds = 0, propagation_seconds = 0, field_seconds = 0;
};

GeodesicField compute_exact_geodesic(const Mesh& mesh, int source, const ExactGeodesicOptions& opts = {},
                                     ExactGeodesicStats* stats = nullptr);
// The same with the mesh's connectivity, when the caller has built it already (from `mesh`).
GeodesicField compute_exact_geodesic(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                     const ExactGeodesicOptions& opts = {}, ExactGeodesicStats* stats = nullptr);

}  // namespace hcut
