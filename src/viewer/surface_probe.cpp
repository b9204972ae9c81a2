#include "viewer/surface_probe.h"

#include <algorithm>
#include <cmath>

namespace hcut::view {

SurfaceProbe probe_surface(const SceneData& scene, const RayHit& hit, const std::array<CutMethod, 2>& slots) {
  SurfaceProbe p;
  if (!scene.model || hit.face < 0 || hit.face >= static_cast<int>(scene.model->triangles.size())) return p;
  const ModelData& m = *scene.model;
  p.vertex = m.bvh.nearest_vertex(hit);
  if (scene.field && p.vertex >= 0 && p.vertex < static_cast<int>(scene.field->vertex_distance.size()))
    p.distance = scene.field->vertex_distance[p.vertex];
  // The edge opposite the corner with the smallest barycentric coordinate is the nearest one.
  const auto& t = m.triangles[hit.face];
  const double w[3] = {1.0 - hit.u - hit.v, hit.u, hit.v};
  const int k = static_cast<int>(std::min_element(w, w + 3) - w);
  p.edge = {t[(k + 1) % 3], t[(k + 2) % 3]};
  if (!scene.result) return p;
  const PipelineResult& r = *scene.result;
  // Input vertices -> the PipelineResult mesh's (v_s's component; the identity when it is the whole input).
  auto to_mesh = [&](int a) -> int {
    if (r.input_vertex.empty()) return a;
    const auto it = std::find(r.input_vertex.begin(), r.input_vertex.end(), a);
    return it == r.input_vertex.end() ? -1 : static_cast<int>(it - r.input_vertex.begin());
  };
  const int a = to_mesh(p.edge[0]), b = to_mesh(p.edge[1]);
  if (a < 0 || b < 0) return p;
  const auto h = r.mesh.find_halfedge(r.mesh.vertex_handle(a), r.mesh.vertex_handle(b));
  if (!h.is_valid()) return p;
  const int e = r.mesh.edge_handle(h).idx();
  if (r.field.n_edges() == r.mesh.n_edges())
    p.windows = static_cast<int>(r.field.windows_kept ? r.field.edge_window_count(e) : r.field.edge_summary[e].windows);
  auto flag = [&](const std::vector<uint8_t>& f) { return e < static_cast<int>(f.size()) && f[e]; };
  if (r.classes.red.size() == r.mesh.n_edges()) {  // the flags are not exclusive: name each
    const std::pair<const std::vector<uint8_t>*, const char*> names[4] = {{&r.classes.green, "green"},
                                                                          {&r.classes.blue, "blue"},
                                                                          {&r.classes.red, "red (E~)"},
                                                                          {&r.classes.yellow, "yellow (E^)"}};
    for (const auto& [f, name] : names)
      if (flag(*f)) p.edge_class += (p.edge_class.empty() ? "" : ", ") + std::string(name);
    if (p.edge_class.empty()) p.edge_class = "none";
  }
  for (int s = 0; s < 2; ++s)
    if (const MethodResult* mr = r.method(slots[s])) p.in_cut[s] = flag(mr->cut.in_cut);
  return p;
}

}  // namespace hcut::view
