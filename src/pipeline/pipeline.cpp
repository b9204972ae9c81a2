#include "pipeline/pipeline.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>
#include <string>

#include "cut/classify_edges.h"
#include "cut/classify_edges_locus.h"
#include "cut/cut_open.h"
#include "cut/greedy_basis_cut.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut/shorten_cut.h"
#include "cut/tree_cotree_cut.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/component.h"
#include "mesh/errors.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/topology.h"
#include "param/stretch_minimizing.h"
#include "pipeline/cut_augmentation.h"

namespace hcut {
namespace {

class Stopwatch {
 public:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
};

// The pruned cut of one method, before shortening (greedy-basis also gives its loop lengths).
CutGraph cut_with(const PipelineResult& r, const MeshConnectivity& connectivity, CutMethod method,
                  const std::vector<double>& edge_key, const std::vector<VertexArrival>& arrivals,
                  const PipelineOptions& o, std::vector<double>& loops) {
  const GeodesicField* exact = o.distances == CutDistances::Exact ? &r.field : nullptr;
  switch (method) {
    case CutMethod::Gu2002: return cut_gu2002(connectivity, edge_key, r.source);
    case CutMethod::Crossing: return cut_crossing(connectivity, edge_key, r.classes, r.source);
    case CutMethod::TreeCotree: {
      TreeCotreeOptions to;
      to.tree = o.tree_cotree_breadth_first ? SourceTreeKind::BreadthFirst
                : exact                     ? SourceTreeKind::ExactField
                                            : SourceTreeKind::GraphDistance;
      to.field = exact;
      to.arrivals = exact ? &arrivals : nullptr;
      return tree_cotree_cut(r.mesh, connectivity, r.source, to).cut;
    }
    case CutMethod::GreedyBasis: {
      GreedyBasisOptions go;
      go.field = exact;
      go.arrivals = exact ? &arrivals : nullptr;
      GreedyBasisResult g = greedy_basis_cut(r.mesh, connectivity, r.source, go);
      loops = std::move(g.loop_lengths);
      return std::move(g.cut);
    }
  }
  throw AlgorithmError("unknown cut method");
}

// Cuts with one method, shortens, opens into a verified disk and parameterizes.
MethodResult run_method(const PipelineResult& r, const MeshConnectivity& connectivity, CutMethod method,
                        const std::vector<double>& edge_key, const std::vector<VertexArrival>& arrivals,
                        const PipelineOptions& o, const Progress& progress) {
  MethodResult m;
  m.method = method;
  const std::string label = std::string(" (") + cut_method_name(method) + ")";
  const std::string name = "cut" + label;
  progress.report(name, 0.0);
  progress.poll();

  Stopwatch cut_clock;
  m.cut_before_shortening = cut_with(r, connectivity, method, edge_key, arrivals, o, m.loops);
  m.time.cut = cut_clock.seconds();
  progress.poll();

  Stopwatch shorten_clock;
  progress.report("shorten" + label, 0.0);
  ShortenOptions so;
  so.enabled = o.shorten;
  so.progress = progress;
  ShortenResult shortened = shorten_cut(connectivity, m.cut_before_shortening, r.field.vertex_distance, so);
  m.cut = std::move(shortened.cut);
  m.length_before = shortened.length_before;
  m.length = shortened.length_after;
  m.time.shorten = shorten_clock.seconds();
  progress.poll();

  progress.report("open + disk check" + label, 0.0);
  // cut_open runs the disk check (χ = 1, one boundary loop, connected, manifold) and throws an
  // AlgorithmError with its counts when the result is not a disk.
  m.disk = cut_open(r.mesh, m.cut);
  m.disk_check = m.disk.check;

  auto param_options = [&](BoundaryShape shape) {
    ParamOptions po;
    po.boundary_map.shape = shape;
    po.boundary = o.boundary;
    return po;
  };
  m.length_before_augment = m.length;
  if (o.augment) {
    if (!o.param_square && !o.param_circle)
      throw std::invalid_argument("cut augmentation needs a square or circle parameterization");
    Stopwatch augment_clock;
    progress.report("augment" + label, 0.0);
    CutAugmentationOptions ao;
    // Each step is scored on the requested map, so the kept cut is the one whose final map is best
    // (scored on the arc boundary's map instead, the optimized maps of the kept cuts were worse).
    ao.param = param_options(o.param_square ? BoundaryShape::Square : BoundaryShape::Circle);
    ao.max_steps = o.augment_max_steps;
    CutAugmentationResult a = augment_cut_until_stretch_stops_falling(r.mesh, m.cut, ao, progress);
    m.cut = std::move(a.cut);
    m.length = m.cut.length(r.mesh);
    m.disk = std::move(a.disk);
    m.disk_check = a.disk_check;
    m.augmented = true;
    m.augment_steps = a.steps;
    m.augment_l2 = std::move(a.l2_per_step);
    m.augment_tries = static_cast<int>(a.l2_tried.size());
    (o.param_square ? m.square : m.circle) = std::move(a.param);
    m.time.augment = augment_clock.seconds();
  }

  Stopwatch param_clock;
  auto parameterize = [&](BoundaryShape shape, const char* step) {
    progress.report(step, 0.0);
    return parameterize_stretch_minimizing(m.disk.mesh, m.disk.boundary_loop, m.disk.input_vertex, param_options(shape),
                                           progress);
  };
  if (o.param_square && !m.square) m.square = parameterize(BoundaryShape::Square, "parameterize (square)");
  if (o.param_circle && !m.circle) m.circle = parameterize(BoundaryShape::Circle, "parameterize (circle)");
  m.time.param = param_clock.seconds();
  m.time.geodesic = r.geodesic_time;
  m.time.classify = r.classify_time;
  m.time.total = m.time.geodesic + m.time.classify + m.time.cut + m.time.shorten + m.time.augment + m.time.param;
  return m;
}

void check_source(int n_vertices, int source) {
  if (source < 0 || source >= n_vertices)
    throw InputError("source vertex " + std::to_string(source) + " out of range (the mesh has " +
                     std::to_string(n_vertices) + " vertices)");
}

// Whether every vertex and face of `mesh` is in the face-connected component of `vertex` (then that
// component is the mesh, index for index). InputError for a vertex used by no face.
bool component_is_whole_mesh(const Mesh& mesh, int vertex) {
  const ComponentLabels labels = label_components(mesh);
  const int c = labels.vertex[vertex];
  if (c < 0) throw InputError("vertex " + std::to_string(vertex) + " is used by no face (it is part of no component)");
  return labels.count == 1 && std::all_of(labels.vertex.begin(), labels.vertex.end(), [c](int l) { return l == c; });
}

void set_identity_maps(PipelineResult& r) {
  r.input_vertex.resize(r.mesh.n_vertices());
  std::iota(r.input_vertex.begin(), r.input_vertex.end(), 0);
  r.input_face.resize(r.mesh.n_faces());
  std::iota(r.input_face.begin(), r.input_face.end(), 0);
}

// Replaces r.mesh by the component of `source` in `input` (which may be r.mesh itself).
void take_component(PipelineResult& r, const Mesh& input, int source) {
  Submesh sub = extract_component(input, source);
  r.mesh = sub.mesh;
  r.input_vertex = std::move(sub.input_vertex);
  r.input_face = std::move(sub.input_face);
}

// Every step after r.mesh (v_s's component) and its maps to the input are set. mesh_is_input: r.mesh
// is the input mesh itself (same numbering of every element), so a field computed on the input fits.
void run_on_component(PipelineResult& r, bool mesh_is_input, const PipelineOptions& o, const Progress& progress) {
  for (int v = 0; v < static_cast<int>(r.input_vertex.size()); ++v)
    if (r.input_vertex[v] == o.source) r.source = v;
  const MeshConnectivity connectivity = build_mesh_connectivity(r.mesh);
  const Topology topo = compute_topology(r.mesh);
  r.genus = topo.genus;
  r.boundary_loops = topo.boundary_loops;

  Stopwatch geodesic_clock;
  progress.report("geodesic", 0.0);
  const bool need_windows = pipeline_needs_windows(o);
  const bool reuse = mesh_is_input && o.field && o.field->source == o.source && o.field->complete &&
                     o.field->n_edges() == r.mesh.n_edges() && (o.field->merge_tolerance > 0) == (o.approximate > 0) &&
                     (o.field->windows_kept || !need_windows);
  if (reuse) {
    r.field = *o.field;
    r.field_reused = true;
  } else {
    ExactGeodesicOptions go;
    go.progress = progress;
    go.merge_tolerance = o.approximate;
    go.keep_field = need_windows;
    go.memory_budget = o.memory_budget;
    r.field = compute_exact_geodesic(r.mesh, connectivity, r.source, go);
  }
  r.geodesic_time = geodesic_clock.seconds();
  if (!r.field.complete) throw AlgorithmError("the exact geodesic field is incomplete");
  progress.poll();

  // The peeling key of both methods: the exact distance at each edge's midpoint.
  std::vector<double> edge_key(r.mesh.n_edges());
  for (std::size_t e = 0; e < edge_key.size(); ++e) edge_key[e] = r.field.edge_midpoint_distance(static_cast<int>(e));
  // Likewise the exact-field trees' reading of the field: where each vertex's geodesic path starts.
  const bool exact_tree =
      o.distances == CutDistances::Exact && ((o.run_tree_cotree && !o.tree_cotree_breadth_first) || o.run_greedy_basis);
  const std::vector<VertexArrival> arrivals =
      exact_tree ? geodesic_vertex_arrivals(r.mesh, r.field) : std::vector<VertexArrival>{};

  Stopwatch classify_clock;
  progress.report("edge classes", 0.0);
  ClassifyOptions co;
  co.compute_homology = false;  // timed apart: it is a diagnostic, not part of the method
  if (o.classes == ClassRule::Locus) {
    LocusOptions lo;
    lo.classify = co;
    r.classes = classify_edges_locus(r.mesh, connectivity, r.field, lo);
  } else {
    r.classes = classify_edges(connectivity, r.field, co);
  }
  r.classify_time = classify_clock.seconds();
  progress.poll();
  if (o.compute_homology) {
    progress.report("homology of the edge classes", 0.0);
    std::vector<uint8_t> rho(r.classes.red.size());
    for (std::size_t e = 0; e < rho.size(); ++e) rho[e] = r.classes.red[e] || r.classes.yellow[e];
    const HomologyRanker ranker(connectivity);
    r.classes.h1_red = ranker.rank(r.classes.red);
    r.classes.h1_rho = ranker.rank(rho);
  }

  if (o.run_gu2002) r.gu2002 = run_method(r, connectivity, CutMethod::Gu2002, edge_key, arrivals, o, progress);
  if (o.run_crossing) r.crossing = run_method(r, connectivity, CutMethod::Crossing, edge_key, arrivals, o, progress);
  if (o.run_tree_cotree)
    r.tree_cotree = run_method(r, connectivity, CutMethod::TreeCotree, edge_key, arrivals, o, progress);
  if (o.run_greedy_basis)
    r.greedy_basis = run_method(r, connectivity, CutMethod::GreedyBasis, edge_key, arrivals, o, progress);
  progress.report("done", 1.0);
}

}  // namespace

const char* cut_method_name(CutMethod method) {
  switch (method) {
    case CutMethod::Gu2002: return "gu2002";
    case CutMethod::Crossing: return "crossing";
    case CutMethod::TreeCotree: return "tree-cotree";
    case CutMethod::GreedyBasis: return "greedy-basis";
  }
  return "?";
}

bool parse_cut_method(const std::string& name, CutMethod& method) {
  for (CutMethod m : {CutMethod::Gu2002, CutMethod::Crossing, CutMethod::TreeCotree, CutMethod::GreedyBasis})
    if (name == cut_method_name(m)) {
      method = m;
      return true;
    }
  return false;
}

const MethodResult* PipelineResult::method(CutMethod m) const {
  const std::optional<MethodResult>* slot = m == CutMethod::Gu2002       ? &gu2002
                                            : m == CutMethod::Crossing   ? &crossing
                                            : m == CutMethod::TreeCotree ? &tree_cotree
                                                                         : &greedy_basis;
  return slot->has_value() ? &**slot : nullptr;
}

bool pipeline_needs_windows(const PipelineOptions& o) {
  const bool tree_reads_field =
      o.distances == CutDistances::Exact && (o.run_greedy_basis || (o.run_tree_cotree && !o.tree_cotree_breadth_first));
  return o.keep_field || o.classes == ClassRule::Locus || tree_reads_field;
}

PipelineResult run_pipeline(const Mesh& input, const PipelineOptions& o, const Progress& progress) {
  check_source(static_cast<int>(input.n_vertices()), o.source);
  PipelineResult r;
  // Later steps work on the component that holds v_s (InputError for an unreferenced vertex).
  if (component_is_whole_mesh(input, o.source)) {
    r.mesh = input;
    set_identity_maps(r);
    run_on_component(r, true, o, progress);
  } else {
    take_component(r, input, o.source);
    run_on_component(r, false, o, progress);
  }
  return r;
}

PipelineResult run_pipeline(const std::function<Mesh()>& make_input, const PipelineOptions& o,
                            const Progress& progress) {
  return run_pipeline([&make_input](InputNumbering&) { return make_input(); }, o, progress);
}

PipelineResult run_pipeline(const std::function<Mesh(InputNumbering& numbering)>& make_input, const PipelineOptions& o,
                            const Progress& progress) {
  InputNumbering numbering;
  PipelineResult r([&] { return make_input(numbering); });
  if (numbering.vertex.empty()) {
    check_source(static_cast<int>(r.mesh.n_vertices()), o.source);
    if (component_is_whole_mesh(r.mesh, o.source)) {
      set_identity_maps(r);
      run_on_component(r, true, o, progress);
    } else {
      take_component(r, r.mesh, o.source);
      run_on_component(r, false, o, progress);
    }
    return r;
  }
  // Only a part of the input was built: it must be v_s's whole component.
  if (numbering.vertex.size() != r.mesh.n_vertices() || numbering.face.size() != r.mesh.n_faces())
    throw AlgorithmError("run_pipeline: the input numbering does not match the mesh built");
  const auto at = std::lower_bound(numbering.vertex.begin(), numbering.vertex.end(), o.source);
  if (at == numbering.vertex.end() || *at != o.source)
    throw AlgorithmError("run_pipeline: the mesh built does not hold source vertex " + std::to_string(o.source));
  if (!component_is_whole_mesh(r.mesh, static_cast<int>(at - numbering.vertex.begin())))
    throw AlgorithmError("run_pipeline: the mesh built is not one component");
  r.input_vertex = std::move(numbering.vertex);
  r.input_face = std::move(numbering.face);
  run_on_component(r, false, o, progress);
  return r;
}

std::vector<std::array<int, 2>> input_edges(const PipelineResult& r, const std::vector<uint8_t>& flags) {
  std::vector<std::array<int, 2>> out;
  for (auto e : r.mesh.edges()) {
    if (!flags[e.idx()]) continue;
    const auto h = r.mesh.halfedge_handle(e, 0);
    int a = r.input_vertex[r.mesh.from_vertex_handle(h).idx()];
    int b = r.input_vertex[r.mesh.to_vertex_handle(h).idx()];
    if (a > b) std::swap(a, b);
    out.push_back({a, b});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hcut
