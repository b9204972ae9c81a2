// One run of the whole flow for one (mesh, v_s): exact geodesic, edge classes, the cut of each
// requested method, loop shortening, opening into a verified disk, and the parameterizations.
// The CLI and the viewer's worker both call run_pipeline(); neither re-implements a step.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cut/cut_graph.h"
#include "cut/disk_mesh.h"
#include "cut/edge_classes.h"
#include "geodesic/geodesic_field.h"
#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/param_result.h"

namespace hcut {

// gu2002 and crossing peel by geodesic distance (peel_cut.h); tree-cotree and greedy-basis cut along
// loops closed through a spanning tree from v_s (tree_cotree_cut.h, greedy_basis_cut.h).
enum class CutMethod { Gu2002, Crossing, TreeCotree, GreedyBasis };
// The distances of the tree-based methods' trees: edge-graph (Dijkstra) or the exact geodesic's.
enum class CutDistances { Graph, Exact };

// "gu2002", "crossing", "tree-cotree", "greedy-basis" (the CLI's names).
const char* cut_method_name(CutMethod method);
// The method of that name; false when there is none.
bool parse_cut_method(const std::string& name, CutMethod& method);
enum class ClassRule { Paper, Locus };  // which crossing-edge detector the crossing method uses

struct PipelineOptions {
  int source = 0;  // v_s, an input vertex index
  bool run_gu2002 = false;
  bool run_crossing = true;
  bool run_tree_cotree = false;
  bool run_greedy_basis = false;
  CutDistances distances = CutDistances::Graph;  // greedy-basis's tree; tree-cotree's unless breadth-first
  bool tree_cotree_breadth_first = false;        // tree-cotree's primal tree by hop count (as BFF builds it)
  ClassRule classes = ClassRule::Paper;
  // 0: the exact geodesic (the paper's setting). T > 0: Surazhsky et al.'s approximate algorithm,
  // merging windows by at most T times the bounding-box diagonal per merge
  // (ExactGeodesicOptions::merge_tolerance); the classes and cuts are then read from its windows.
  double approximate = 0;
  // The geodesic's memory budget in bytes (ExactGeodesicOptions::memory_budget; 0: automatic).
  std::size_t memory_budget = 0;
  bool shorten = true;  // loop shortening after pruning
  bool param_square = false;
  bool param_circle = false;
  bool compute_homology = true;                         // h1_red / h1_rho of the edge classes
  BoundaryPlacement boundary = BoundaryPlacement::Arc;  // of every parameterization (sliding_boundary.h)
  // Gu et al. 2002's cut augmentation after shortening (cut_augmentation.h), measured with the
  // square map (the circle's when only param_circle is set) on `boundary` (with the optimized
  // boundary each try is scored on a shortened descent and the kept cut is mapped in full);
  // needs param_square or param_circle.
  bool augment = false;
  int augment_max_steps = 12;
  // A field the caller already computed from `source` on `input` (the viewer shows it before the
  // cuts are done). Used, instead of computing it again, when the input is one connected component
  // (then v_s's component is the input, index for index) and the field is exact or approximate as
  // `approximate` asks; ignored otherwise.
  const GeodesicField* field = nullptr;
  // Keep the whole window field in PipelineResult::field. Otherwise the field keeps only the vertex
  // distances and per-edge summaries (ExactGeodesicOptions::keep_field), whenever they are all the
  // steps read: the paper's rule and both peelings (the locus rule and the tree methods' exact
  // distances read the windows, and then keep them).
  bool keep_field = false;
};

// Whether run_pipeline(input, o) reads the windows of the field (o.keep_field, the locus rule, the
// tree methods' exact distances): a caller computing the field for it (PipelineOptions::field)
// keeps them then, and only then (ExactGeodesicOptions::keep_field).
bool pipeline_needs_windows(const PipelineOptions& o);

struct StepTimes {
  double geodesic = 0, classify = 0, cut = 0, shorten = 0, param = 0, total = 0;  // seconds
  double augment = 0;  // cut augmentation with its parameterizations (in total, not in param)
};

struct MethodResult {
  CutMethod method = CutMethod::Crossing;
  CutGraph cut_before_shortening;  // pruned cut, before loop shortening
  CutGraph cut;                    // final cut graph (includes input boundary edges)
  double length_before = 0;        // cut length before / after shortening
  double length = 0;
  DiskMesh disk;  // verified disk
  DiskCheck disk_check;
  std::optional<ParamResult> square, circle;
  std::vector<double> loops;         // greedy-basis: the loop lengths d(u) + |uv| + d(v), shortest first
  bool augmented = false;            // cut augmentation ran (cut, disk and maps are then its result)
  int augment_steps = 0;             // paths it kept
  std::vector<double> augment_l2;    // its l2_per_step (cut_augmentation.h): the scoring maps' L2
  int augment_tries = 0;             // augmented cuts it parameterized
  double length_before_augment = 0;  // cut length after shortening, before augmentation
  StepTimes time;                    // geodesic time is the shared field's
};

struct PipelineResult {
  PipelineResult() = default;
  // A PipelineResult whose mesh is the one `make_mesh` returns, constructed in place (no copy).
  explicit PipelineResult(const std::function<Mesh()>& make_mesh) : mesh(make_mesh()) {}

  // The component of the input that holds v_s (the whole input when it is connected).
  Mesh mesh;
  std::vector<int> input_vertex;  // mesh vertex -> input vertex index
  std::vector<int> input_face;    // mesh face -> input face index
  int source = -1;                // v_s in `mesh` numbering
  int genus = 0;
  int boundary_loops = 0;

  GeodesicField field;        // shared by both methods; windows only when needed (keep_field)
  bool field_reused = false;  // options.field was used (geodesic_time then ~0)
  double geodesic_time = 0;
  EdgeClasses classes;  // paper or locus rule, as requested
  double classify_time = 0;
  std::optional<MethodResult> gu2002, crossing, tree_cotree, greedy_basis;

  // The result of that method, or nullptr when it was not run.
  const MethodResult* method(CutMethod m) const;
};

// Throws InputError (bad source index, ...), AlgorithmError (a check failed), Cancelled.
PipelineResult run_pipeline(const Mesh& input, const PipelineOptions& options, const Progress& progress = {});

// The same run on the mesh `make_input` returns, built directly as the PipelineResult's mesh: when it is
// one connected component (the common case) the PipelineResult keeps it, with no copy (an OpenMesh mesh
// has no move, only copies); otherwise v_s's component replaces it. Throws what make_input and
// run_pipeline throw.
PipelineResult run_pipeline(const std::function<Mesh()>& make_input, const PipelineOptions& options,
                            const Progress& progress = {});

// Where the vertices and faces of a mesh built from part of an input are in that input.
struct InputNumbering {
  std::vector<int> vertex;  // per mesh vertex, increasing; empty: the whole input, index for index
  std::vector<int> face;    // per mesh face (read only when `vertex` is set)
};

// As above, for a builder that may build only the face-connected component holding options.source
// (given in the input's numbering), filling `numbering` (mesh_from_triangles' keep_component_of):
// then the input is never built whole. How the Python module runs on numpy arrays.
PipelineResult run_pipeline(const std::function<Mesh(InputNumbering& numbering)>& make_input,
                            const PipelineOptions& options, const Progress& progress = {});

// The edges flagged in `flags` (one flag per edge of r.mesh) in input vertex indices, each edge
// once as [min, max], sorted: how the CLI's JSON and the Python module report edge sets.
std::vector<std::array<int, 2>> input_edges(const PipelineResult& r, const std::vector<uint8_t>& flags);

}  // namespace hcut
