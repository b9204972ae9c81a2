#include "pipeline/geometry_image_search.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "cut/augment_cut.h"
#include "cut/cut_open.h"
#include "mesh/errors.h"
#include "param/stretch_minimizing.h"
#include "pipeline/cut_augmentation.h"
#include "pipeline/geometry_image_disk.h"

namespace hcut {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One candidate, mapped, mated, resampled and measured.
struct Evaluated {
  CutGraph cut;
  DiskMesh disk;
  DiskMesh sampled;              // the disk the image was resampled on (disk, or its chords split)
  std::vector<int> face_origin;  // per face of sampled: its face of disk
  ParamResult map;
  MatedBoundaryResult mated;
  GeometryImage image;
  Topology topology;
  HausdorffResult hausdorff;
  GeometryImageCandidate row;
};

class Search {
 public:
  Search(const PipelineResult& r, const GeometryImageSearchOptions& o, const Progress& progress,
         GeometryImageSearchResult& out)
      : r_(r), o_(o), progress_(progress), out_(out) {}

  // Evaluates one candidate and keeps it when it beats the best so far; true when it did.
  bool consider(const std::string& name, int paths, const CutGraph& cut, const DiskMesh& disk, const ParamResult& map) {
    progress_.poll();
    auto e = std::make_unique<Evaluated>();
    e->row.cut = name;
    e->row.paths = paths;
    const auto t0 = std::chrono::steady_clock::now();
    e->mated.param = map;
    e->sampled = disk;
    e->face_origin.resize(disk.mesh.n_faces());
    for (std::size_t f = 0; f < e->face_origin.size(); ++f) e->face_origin[f] = static_cast<int>(f);
    if (o_.mate && o_.split_chords) {
      SplitChordsResult split = split_chords(disk);
      ParamResult m = map;
      m.uv = split_chords_values(split, map.uv);
      MatedBoundaryOptions straight;
      straight.straight_sides = true;
      e->mated = mate_cut_edge_lengths(split.disk.mesh, split.disk.boundary_loop, split.disk.input_vertex, m, straight,
                                       progress_);
      if (e->mated.mated) {
        e->sampled = std::move(split.disk);
        e->face_origin = std::move(split.face_origin);
      }
    }
    if (o_.mate && !e->mated.mated)  // not split, or its straight-sided map flipped: the lifted arcs kept
      e->mated = mate_cut_edge_lengths(disk.mesh, disk.boundary_loop, disk.input_vertex, map, {}, progress_);
    out_.mate_time += seconds_since(t0);
    e->row.mated = e->mated.mated;
    e->row.l2 = e->mated.param.stretch.l2;
    const auto t1 = std::chrono::steady_clock::now();
    try {
      e->image = make_geometry_image(r_.mesh, e->sampled, e->mated.param, o_.image);
    } catch (const AlgorithmError& error) {
      out_.resample_time += seconds_since(t1);
      e->row.fraction = std::numeric_limits<double>::infinity();
      e->row.failure = error.what();
      if (first_error_.empty()) first_error_ = error.what();
      out_.candidates.push_back(e->row);
      return false;
    }
    out_.resample_time += seconds_since(t1);
    const auto t2 = std::chrono::steady_clock::now();
    e->topology = compute_topology(e->image.remesh);
    e->hausdorff = hausdorff_distance(e->image.remesh, r_.mesh);
    out_.hausdorff_time += seconds_since(t2);
    e->row.closed = e->topology.components == 1 && e->topology.genus == r_.genus &&
                    e->topology.boundary_loops == r_.boundary_loops;
    e->row.fraction = e->hausdorff.diagonal > 0 ? e->hausdorff.distance / e->hausdorff.diagonal : 0.0;
    out_.candidates.push_back(e->row);
    const bool better = !best_ || (e->row.closed && !best_->row.closed) ||
                        (e->row.closed == best_->row.closed && e->row.fraction < best_->row.fraction);
    if (!better) return false;
    e->cut = cut;
    e->disk = disk;
    e->map = map;
    best_ = std::move(e);
    out_.kept = static_cast<int>(out_.candidates.size()) - 1;
    return true;
  }

  const Evaluated* best() const { return best_.get(); }
  const std::string& first_error() const { return first_error_; }
  std::unique_ptr<Evaluated> take() { return std::move(best_); }

 private:
  const PipelineResult& r_;
  const GeometryImageSearchOptions& o_;
  const Progress& progress_;
  GeometryImageSearchResult& out_;
  std::unique_ptr<Evaluated> best_;
  std::string first_error_;
};

// The mesh vertex the next worst-sample path goes to (see the header), -1 when there is none.
int worst_sample_vertex(const PipelineResult& r, const Evaluated& e, bool farther_side) {
  const DiskMesh& disk = e.sampled;
  const std::vector<double> sigma = vertex_stretch(disk.mesh, e.mated.param.uv);
  std::vector<int> mesh_to_disk(r.mesh.n_vertices(), -1);
  for (auto v : disk.mesh.vertices())
    if (!disk.mesh.is_boundary(v) && !disk.mesh.is_isolated(v) && disk.input_vertex[v.idx()] >= 0)
      mesh_to_disk[disk.input_vertex[v.idx()]] = v.idx();
  std::vector<int> faces;  // disk faces (= mesh faces) around the farthest sample
  const HausdorffResult& h = e.hausdorff;
  if ((h.a_to_b >= h.b_to_a) == farther_side && h.a_to_b_face >= 0) {
    const int N = e.image.size;
    const int g = e.image.face_sample[h.a_to_b_face];
    const int gi = g % N, gj = g / N;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int i = gi + di, j = gj + dj;
        if (i < 0 || j < 0 || i >= N || j >= N) continue;
        const int f = e.image.sample_face[static_cast<std::size_t>(j) * N + i];
        if (f >= 0) faces.push_back(e.face_origin[f]);
      }
  } else if (h.b_to_a_face >= 0) {
    faces.push_back(h.b_to_a_face);
  }
  // The faces' vertices; when all of them are on the cut, their neighbours off it as well.
  std::vector<int> vertices;
  for (int f : faces)
    for (auto v : r.mesh.fv_range(r.mesh.face_handle(f))) vertices.push_back(v.idx());
  for (int ring = 0; ring < 2; ++ring) {
    int best = -1;
    for (int v : vertices) {
      const int d = mesh_to_disk[v];
      if (d >= 0 && (best < 0 || sigma[d] > sigma[mesh_to_disk[best]])) best = v;
    }
    if (best >= 0) return best;
    std::vector<int> next;
    for (int v : vertices)
      for (auto w : r.mesh.vv_range(r.mesh.vertex_handle(v))) next.push_back(w.idx());
    vertices = std::move(next);
  }
  return -1;
}

}  // namespace

GeometryImageSearchResult search_geometry_image(const PipelineResult& r, CutMethod method,
                                                const GeometryImageSearchOptions& options, const Progress& progress) {
  const MethodResult* m = r.method(method);
  if (!m) throw std::invalid_argument(std::string("geometry image search: the pipeline did not run ") + cut_method_name(method));
  if (!m->square) throw std::invalid_argument("geometry image search: the pipeline has no square map");
  if (m->augmented) throw std::invalid_argument("geometry image search: needs the pipeline's cut before augmentation");
  if (!valid_geometry_image_size(options.image.size))
    throw std::invalid_argument("geometry image search: size " + std::to_string(options.image.size) +
                                " is not 2^k + 1 in 65..1025");
  if (options.augment_max_steps < 0 || options.worst_sample_steps < 0)
    throw std::invalid_argument("geometry image search: the step counts must be >= 0");
  GeometryImageSearchResult out;
  Search search(r, options, progress, out);
  ParamOptions po;
  po.boundary_map.shape = BoundaryShape::Square;
  po.boundary = options.boundary;

  if (options.cuts != GeometryImageCuts::Augmented) search.consider("shortened", 0, m->cut, m->disk, *m->square);
  if (options.cuts != GeometryImageCuts::Shortened) {
    const auto t0 = std::chrono::steady_clock::now();
    CutAugmentationOptions ao;
    ao.param = po;
    ao.max_steps = options.augment_max_steps;
    // The kept cuts as they come: the input cut's map is the pipeline's own (candidate 1).
    int kept_cuts = 0;
    std::vector<std::pair<CutGraph, std::pair<DiskMesh, ParamResult>>> steps;
    ao.on_kept_cut = [&](const CutGraph& cut, const DiskMesh& disk, const ParamResult& map) {
      if (kept_cuts++ > 0) steps.push_back({cut, {disk, map}});
    };
    const CutAugmentationResult a = augment_cut_until_stretch_stops_falling(r.mesh, m->cut, ao, progress);
    out.augment_time += seconds_since(t0);
    out.stretch_steps = a.steps;
    if (options.cuts == GeometryImageCuts::Augmented) {
      search.consider("stretch", a.steps, a.cut, a.disk, a.param);
    } else {
      for (std::size_t k = 0; k < steps.size(); ++k)
        search.consider("stretch", static_cast<int>(k) + 1, steps[k].first, steps[k].second.first,
                        steps[k].second.second);
    }
  }
  if (options.cuts == GeometryImageCuts::All) {
    for (int step = 0; step < options.worst_sample_steps && search.best(); ++step) {
      // The farthest sample's side first (remesh to input or input to remesh), then the other's.
      bool lowered = false;
      int tried = -1;
      for (const bool farther_side : {true, false}) {
        const Evaluated& best = *search.best();
        const int vertex = worst_sample_vertex(r, best, farther_side);
        if (vertex < 0 || vertex == tried) continue;
        tried = vertex;
        const auto t0 = std::chrono::steady_clock::now();
        AugmentCutOptions ac;
        ac.vertex = vertex;
        const CutGraph cut = augment_cut(r.mesh, best.cut, ac).cut;
        const DiskMesh disk = cut_open(r.mesh, cut);
        const ParamResult map =
            parameterize_stretch_minimizing(disk.mesh, disk.boundary_loop, disk.input_vertex, po, progress);
        out.augment_time += seconds_since(t0);
        if (map.stretch.flipped > 0) continue;
        if (search.consider("worst-sample", best.row.paths + 1, cut, disk, map)) {
          lowered = true;
          break;
        }
      }
      if (!lowered) break;
    }
  }
  std::unique_ptr<Evaluated> best = search.take();
  if (!best) throw AlgorithmError(search.first_error());
  out.cut = std::move(best->cut);
  out.disk = std::move(best->disk);
  out.sampled = std::move(best->sampled);
  out.map = std::move(best->map);
  out.mated = std::move(best->mated);
  out.image = std::move(best->image);
  out.topology = best->topology;
  out.hausdorff = best->hausdorff;
  return out;
}

}  // namespace hcut
