#include "pipeline/pipeline.h"

#include <chrono>
#include <string>

#include "cut/classify_edges.h"
#include "cut/classify_edges_locus.h"
#include "cut/cut_open.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut/shorten_cut.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/component.h"
#include "mesh/errors.h"
#include "mesh/topology.h"
#include "param/stretch_minimizing.h"

namespace hcut {
namespace {

class Stopwatch {
 public:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
};

// Cuts with one method, shortens, opens into a verified disk and parameterizes.
MethodResult run_method(const Result& r, CutMethod method, const std::vector<double>& edge_key,
                        const PipelineOptions& o, const Progress& progress) {
  MethodResult m;
  m.method = method;
  const char* name = method == CutMethod::Gu2002 ? "cut (gu2002)" : "cut (crossing)";
  progress.report(name, 0.0);
  progress.poll();

  Stopwatch cut_clock;
  m.cut_before_shortening = method == CutMethod::Gu2002 ? cut_gu2002(r.mesh, edge_key, r.source)
                                                        : cut_crossing(r.mesh, edge_key, r.classes, r.source);
  m.time.cut = cut_clock.seconds();
  progress.poll();

  Stopwatch shorten_clock;
  progress.report(method == CutMethod::Gu2002 ? "shorten (gu2002)" : "shorten (crossing)", 0.0);
  ShortenOptions so;
  so.enabled = o.shorten;
  ShortenResult shortened = shorten_cut(r.mesh, m.cut_before_shortening, r.field.vertex_distance, so);
  m.cut = std::move(shortened.cut);
  m.length_before = shortened.length_before;
  m.length = shortened.length_after;
  m.time.shorten = shorten_clock.seconds();
  progress.poll();

  progress.report(method == CutMethod::Gu2002 ? "open + disk check (gu2002)" : "open + disk check (crossing)", 0.0);
  // cut_open verifies the disk (χ = 1, one boundary loop, connected, manifold) and throws otherwise.
  m.disk = cut_open(r.mesh, m.cut);
  m.disk_check = check_disk(m.disk.mesh);
  if (!m.disk_check.is_disk())
    throw AlgorithmError(std::string(name) + ": the cut does not open the mesh into a disk (euler " +
                         std::to_string(m.disk_check.euler) + ", " + std::to_string(m.disk_check.boundary_loops) +
                         " boundary loops)");

  Stopwatch param_clock;
  auto parameterize = [&](BoundaryShape shape, const char* step) {
    progress.report(step, 0.0);
    ParamOptions po;
    po.shape = shape;
    return parameterize_stretch_minimizing(m.disk.mesh, m.disk.boundary_loop, m.disk.input_vertex, po, progress);
  };
  if (o.param_square) m.square = parameterize(BoundaryShape::Square, "parameterize (square)");
  if (o.param_circle) m.circle = parameterize(BoundaryShape::Circle, "parameterize (circle)");
  m.time.param = param_clock.seconds();
  m.time.geodesic = r.geodesic_time;
  m.time.classify = r.classify_time;
  m.time.total = m.time.geodesic + m.time.classify + m.time.cut + m.time.shorten + m.time.param;
  return m;
}

}  // namespace

Result run_pipeline(const Mesh& input, const PipelineOptions& o, const Progress& progress) {
  const int nv = static_cast<int>(input.n_vertices());
  if (o.source < 0 || o.source >= nv)
    throw InputError("source vertex " + std::to_string(o.source) + " out of range (the mesh has " +
                     std::to_string(nv) + " vertices)");
  Result r;
  {
    // Later steps work on the component that holds v_s (InputError for an unreferenced vertex).
    Submesh sub = extract_component(input, o.source);
    r.mesh = std::move(sub.mesh);
    r.input_vertex = std::move(sub.input_vertex);
    r.input_face = std::move(sub.input_face);
  }
  for (int v = 0; v < static_cast<int>(r.input_vertex.size()); ++v)
    if (r.input_vertex[v] == o.source) r.source = v;
  const Topology topo = compute_topology(r.mesh);
  r.genus = topo.genus;
  r.boundary_loops = topo.boundary_loops;

  Stopwatch geodesic_clock;
  progress.report("geodesic", 0.0);
  const bool reuse = o.field && o.field->source == o.source && o.field->complete &&
                     r.mesh.n_vertices() == input.n_vertices() && r.mesh.n_faces() == input.n_faces() &&
                     o.field->n_edges() == r.mesh.n_edges();
  if (reuse) {
    r.field = *o.field;
    r.field_reused = true;
  } else {
    ExactGeodesicOptions go;
    go.progress = progress;
    r.field = compute_exact_geodesic(r.mesh, r.source, go);
  }
  r.geodesic_time = geodesic_clock.seconds();
  if (!r.field.complete) throw AlgorithmError("the exact geodesic field is incomplete");
  progress.poll();

  // The peeling key of both methods: the exact distance at each edge's midpoint.
  std::vector<double> edge_key(r.mesh.n_edges());
  for (std::size_t e = 0; e < edge_key.size(); ++e) edge_key[e] = r.field.edge_midpoint_distance(static_cast<int>(e));

  Stopwatch classify_clock;
  progress.report("edge classes", 0.0);
  ClassifyOptions co;
  co.compute_homology = false;  // measured apart: it is a diagnostic, not part of the method
  if (o.classes == ClassRule::Locus) {
    LocusOptions lo;
    lo.classify = co;
    r.classes = classify_edges_locus(r.mesh, r.field, lo);
  } else {
    r.classes = classify_edges(r.mesh, r.field, co);
  }
  r.classify_time = classify_clock.seconds();
  progress.poll();
  if (o.compute_homology) {
    progress.report("homology of the edge classes", 0.0);
    std::vector<uint8_t> rho(r.classes.red.size());
    for (std::size_t e = 0; e < rho.size(); ++e) rho[e] = r.classes.red[e] || r.classes.yellow[e];
    r.classes.h1_red = homology_rank(r.mesh, r.classes.red);
    r.classes.h1_rho = homology_rank(r.mesh, rho);
  }

  if (o.run_gu2002) r.gu2002 = run_method(r, CutMethod::Gu2002, edge_key, o, progress);
  if (o.run_crossing) r.crossing = run_method(r, CutMethod::Crossing, edge_key, o, progress);
  progress.report("done", 1.0);
  return r;
}

}  // namespace hcut
