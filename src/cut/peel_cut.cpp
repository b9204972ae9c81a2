#include "cut/peel_cut.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cut/classify_edges.h"
#include "mesh/mesh_connectivity.h"
#include "cut/prune_dangling.h"
#include "mesh/errors.h"

namespace hcut {

namespace {

struct PeelEntry {
  double key;
  int edge;
};

// Heap order for std::push_heap / pop_heap (a max-heap under this "comes later" relation, so the
// top is the next edge to peel): smaller key first, ties by smaller edge index. Each edge enters
// its queue at most once (when its face count drops to 1), so this is a strict total order and
// the peeling order does not depend on how the queues are implemented.
struct Later {
  bool operator()(const PeelEntry& a, const PeelEntry& b) const {
    return a.key > b.key || (a.key == b.key && a.edge > b.edge);
  }
};

void check_inputs(const MeshConnectivity& mesh, const std::vector<double>& edge_key,
                  const std::vector<uint8_t>& queue_class, int source) {
  const int ne = mesh.n_edges;
  if (edge_key.size() != static_cast<std::size_t>(ne))
    throw std::invalid_argument("peel_cut: edge_key has " + std::to_string(edge_key.size()) + " entries for " +
                                std::to_string(ne) + " edges");
  if (!queue_class.empty() && queue_class.size() != static_cast<std::size_t>(ne))
    throw std::invalid_argument("peel_cut: queue_class size differs from the edge count");
  if (source < 0 || source >= mesh.n_vertices)
    throw InputError("cut: source vertex " + std::to_string(source) + " out of range [0, " +
                     std::to_string(mesh.n_vertices) + ")");
  for (int e = 0; e < ne; ++e)
    if (std::isnan(edge_key[e])) throw std::invalid_argument("peel_cut: edge_key is NaN at edge " + std::to_string(e));
}

// The peeling proper. class_of(e) is e's queue, 0 <= class_of(e) < queue_sizes.size();
// queue_sizes[c] is a capacity hint for queue c. Inputs already checked.
template <class ClassOf>
PeelResult peel(const MeshConnectivity& a, const std::vector<double>& edge_key, ClassOf class_of,
                const std::vector<int>& queue_sizes, int source, const PeelOptions& options) {
  const int ne = a.n_edges;
  std::vector<uint8_t> face_alive(a.n_faces, 1), edge_removed(ne, 0), face_count(ne, 0);
  for (int e = 0; e < ne; ++e)
    face_count[e] = static_cast<uint8_t>((a.edge_face[2 * e] >= 0) + (a.edge_face[2 * e + 1] >= 0));
  int faces_left = a.n_faces;
  // One heap per queue class (one in all for the original method): the next edge comes from the
  // lowest non-empty class, which is what one heap ordered by (class, key, edge) would give, but
  // each heap is smaller and compares only (key, edge).
  const int n_queues = static_cast<int>(queue_sizes.size());
  std::vector<std::vector<PeelEntry>> heaps(n_queues);
  for (int c = 0; c < n_queues; ++c) heaps[c].reserve(queue_sizes[c]);
  auto kill_face = [&](int f) {
    face_alive[f] = 0;
    --faces_left;
    for (int k = 0; k < 3; ++k) {
      const int ek = a.face_edge[3 * f + k];
      if (--face_count[ek] == 1 && !edge_removed[ek] && !a.is_boundary_edge(ek)) {
        auto& h = heaps[class_of(ek)];
        h.push_back({edge_key[ek], ek});
        std::push_heap(h.begin(), h.end(), Later());
      }
    }
  };

  // 1. The seed: every face around v_s; its interior spokes are inside the seed disk (glued).
  bool has_face = false;
  for (int k = a.vertex_begin[source]; k < a.vertex_begin[source + 1]; ++k) {
    const int e = a.vertex_edges[k];
    if (!a.is_boundary_edge(e)) edge_removed[e] = 1;
    for (int s = 0; s < 2; ++s) {
      const int f = a.edge_face[2 * e + s];
      if (f >= 0 && face_alive[f]) kill_face(f), has_face = true;
    }
  }
  if (!has_face) throw InputError("cut: source vertex " + std::to_string(source) + " has no face");

  // 2. Peeling.
  PeelResult result;
  int last_peeled = -1;
  // Once no face is left every entry still queued is stale (no edge has a face), so stop there.
  while (faces_left > 0) {
    int q = 0;
    while (q < n_queues && heaps[q].empty()) ++q;
    if (q == n_queues) break;
    auto& h = heaps[q];
    std::pop_heap(h.begin(), h.end(), Later());
    const int e = h.back().edge;
    h.pop_back();
    if (edge_removed[e] || face_count[e] != 1) continue;
    const int f0 = a.edge_face[2 * e], f1 = a.edge_face[2 * e + 1];
    const int f = (f0 >= 0 && face_alive[f0]) ? f0 : f1;
    edge_removed[e] = 1;
    ++result.peeled_edges;
    last_peeled = e;
    kill_face(f);
  }
  if (faces_left != 0)
    throw InputError("cut: the mesh is not connected (" + std::to_string(faces_left) +
                     " faces not reachable from source vertex " + std::to_string(source) + ")");

  std::vector<uint8_t> cut(ne);
  for (int e = 0; e < ne; ++e) cut[e] = !edge_removed[e];
  result.unpruned.in_cut = cut;

  // 3. Pruning; 4. the genus-0 path.
  if (options.prune) {
    const PruneResult pr = detail::prune_dangling_edges(a, cut, /*keep_boundary_edges=*/true);
    result.pruned_edges = pr.removed_edges;
    const bool empty = std::find(cut.begin(), cut.end(), uint8_t{1}) == cut.end();
    if (empty && options.genus0_path) {
      int v = pr.last_vertex;
      if (v < 0 && last_peeled >= 0) v = a.edge_vertex[2 * last_peeled + 1];
      if (v < 0) v = source;
      std::vector<int> incident(a.vertex_edges.begin() + a.vertex_begin[v],
                                a.vertex_edges.begin() + a.vertex_begin[v + 1]);
      std::vector<double> len(ne, 0);
      for (int e : incident) len[e] = a.edge_length[e];
      std::sort(incident.begin(), incident.end(),
                [&](int x, int y) { return len[x] != len[y] ? len[x] < len[y] : x < y; });
      for (std::size_t i = 0; i < incident.size() && i < 2; ++i) cut[incident[i]] = 1;
      result.genus0_path_added = true;
      result.genus0_vertex = v;
    }
  }
  result.cut.in_cut = std::move(cut);
  return result;
}

}  // namespace

PeelResult peel_cut(const Mesh& mesh, const std::vector<double>& edge_key, const std::vector<uint8_t>& queue_class,
                    int source, const PeelOptions& options) {
  return peel_cut(build_mesh_connectivity(mesh), edge_key, queue_class, source, options);
}

PeelResult peel_cut(const MeshConnectivity& mesh, const std::vector<double>& edge_key,
                    const std::vector<uint8_t>& queue_class, int source, const PeelOptions& options) {
  check_inputs(mesh, edge_key, queue_class, source);
  if (queue_class.empty())
    return peel(
        mesh, edge_key, [](int) { return 0; }, {mesh.n_edges}, source, options);
  std::vector<int> sizes(1, 0);
  for (uint8_t c : queue_class) {
    if (c >= sizes.size()) sizes.resize(c + 1, 0);
    ++sizes[c];
  }
  const uint8_t* cls = queue_class.data();
  return peel(
      mesh, edge_key, [cls](int e) { return cls[e]; }, sizes, source, options);
}

CutGraph cut_gu2002(const Mesh& mesh, const std::vector<double>& edge_key, int source, const PeelOptions& options) {
  return peel_cut(build_mesh_connectivity(mesh), edge_key, {}, source, options).cut;
}

CutGraph cut_gu2002(const MeshConnectivity& mesh, const std::vector<double>& edge_key, int source,
                    const PeelOptions& options) {
  return peel_cut(mesh, edge_key, {}, source, options).cut;
}

CutGraph cut_crossing(const Mesh& mesh, const std::vector<double>& edge_key, const EdgeClasses& classes, int source,
                      const PeelOptions& options) {
  return cut_crossing(build_mesh_connectivity(mesh), edge_key, classes, source, options);
}

CutGraph cut_crossing(const MeshConnectivity& mesh, const std::vector<double>& edge_key, const EdgeClasses& classes,
                      int source, const PeelOptions& options) {
  const int ne = mesh.n_edges;
  if (classes.red.size() != static_cast<std::size_t>(ne) || classes.yellow.size() != static_cast<std::size_t>(ne))
    throw std::invalid_argument("cut_crossing: edge classes were not computed on this mesh");
  check_inputs(mesh, edge_key, {}, source);
  // The queue classes of crossing_queue_class(), read straight from the flags.
  const uint8_t *red = classes.red.data(), *yellow = classes.yellow.data();
  return peel(
             mesh, edge_key, [red, yellow](int e) { return 2 * (red[e] != 0) + ((red[e] == 0) & (yellow[e] != 0)); },
             {ne, std::clamp(classes.n_yellow, 0, ne), std::clamp(classes.n_red, 0, ne)}, source, options)
      .cut;
}

}  // namespace hcut
