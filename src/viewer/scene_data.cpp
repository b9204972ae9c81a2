#include "viewer/scene_data.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "mesh/errors.h"
#include "mesh/topology.h"
#include "viewer/cut_segments.h"

namespace hcut::view {
namespace {

glm::vec3 to_vec3(const Vec3& p) { return glm::vec3(float(p[0]), float(p[1]), float(p[2])); }

void require(bool ok, const char* what) {
  if (!ok) throw AlgorithmError(std::string("viewer: result does not fit the model: ") + what);
}

// PipelineResult::mesh vertex -> input vertex (identity when the pipeline kept the whole input).
int to_input_vertex(const PipelineResult& r, int v) { return r.input_vertex.empty() ? v : r.input_vertex[v]; }
int to_input_face(const PipelineResult& r, int f) { return r.input_face.empty() ? f : r.input_face[f]; }

void push_edge(const Mesh& mesh, int e, std::vector<glm::vec3>& out) {
  const auto h = mesh.halfedge_handle(mesh.edge_handle(e), 0);
  out.push_back(to_vec3(mesh.point(mesh.from_vertex_handle(h))));
  out.push_back(to_vec3(mesh.point(mesh.to_vertex_handle(h))));
}

std::vector<int> face_vertices(const Mesh& mesh, int f) {
  std::vector<int> vs;
  for (auto v : mesh.fv_range(mesh.face_handle(f))) vs.push_back(v.idx());
  return vs;
}

ParamDisplay make_param_display(const ModelData& model, const PipelineResult& r, const DiskMesh& disk,
                                const ParamResult& param, const std::vector<int>& edge_segment) {
  ParamDisplay d;
  d.shape = param.shape;
  d.l2 = param.stretch.l2;
  d.linf = param.stretch.linf;
  d.flipped = param.stretch.flipped;
  d.iterations = param.iterations;
  const int n_disk_v = static_cast<int>(disk.mesh.n_vertices());
  const int n_faces = static_cast<int>(r.mesh.n_faces());
  require(static_cast<int>(param.uv.size()) == n_disk_v, "uv count != disk vertices");
  require(static_cast<int>(disk.mesh.n_faces()) == n_faces, "disk faces != mesh faces");
  require(static_cast<int>(disk.input_vertex.size()) == n_disk_v, "disk input_vertex size");

  d.corner_uv.assign(3 * model.triangles.size(), glm::vec2(0.0f));
  d.corner_stretch.assign(3 * model.triangles.size(), -1.0f);
  std::vector<std::array<int, 3>> face_uv(n_faces);  // disk vertex of each corner of each face
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const Vec2& uv : param.uv) {
    lo = glm::min(lo, glm::vec2(float(uv[0]), float(uv[1])));
    hi = glm::max(hi, glm::vec2(float(uv[0]), float(uv[1])));
  }
  d.uv_lo = lo;
  d.uv_hi = hi;
  const bool have_stretch = static_cast<int>(param.stretch.face_l2.size()) == n_faces;
  float stretch_max = 1.0f;
  for (int f = 0; f < n_faces; ++f) {
    const std::vector<int> dv = face_vertices(disk.mesh, f);
    const std::vector<int> mv = face_vertices(r.mesh, f);
    require(dv.size() == 3 && mv.size() == 3, "non-triangle face");
    // Disk face f is mesh face f; match corners through the vertex each disk vertex was split from.
    for (int k = 0; k < 3; ++k) {
      int found = -1;
      for (int j = 0; j < 3; ++j)
        if (disk.input_vertex[dv[j]] == mv[k]) found = dv[j];
      require(found >= 0, "disk face corners do not match the mesh face");
      face_uv[f][k] = found;
    }
    const int F = to_input_face(r, f);
    require(F >= 0 && F < static_cast<int>(model.triangles.size()), "input face out of range");
    const float s = have_stretch ? static_cast<float>(param.stretch.face_l2[f]) : -1.0f;
    if (std::isfinite(s)) stretch_max = std::max(stretch_max, s);
    for (int k = 0; k < 3; ++k) {
      const int a = model.triangles[F][k];
      int corner = -1;
      for (int j = 0; j < 3; ++j)
        if (to_input_vertex(r, mv[j]) == a) corner = face_uv[f][j];
      require(corner >= 0, "mesh face corners do not match the input face");
      d.corner_uv[3 * F + k] = glm::vec2(float(param.uv[corner][0]), float(param.uv[corner][1]));
      d.corner_stretch[3 * F + k] = std::isfinite(s) ? s : 1e30f;
    }
  }
  // Colour scale: from the ideal 1 to a robust top (the 98th percentile), so one sliver does not
  // wash out the map.
  if (have_stretch && n_faces > 0) {
    std::vector<double> sorted = param.stretch.face_l2;
    const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(0.98 * sorted.size()));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    d.stretch_max_shown = std::isfinite(sorted[k]) ? std::max(1.05f, float(sorted[k])) : stretch_max;
  }
  const auto& loop = disk.boundary_loop;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const int a = loop[i], b = loop[(i + 1) % loop.size()];
    require(a >= 0 && a < n_disk_v && b >= 0 && b < n_disk_v, "boundary loop vertex out of range");
    d.boundary_segments.emplace_back(float(param.uv[a][0]), float(param.uv[a][1]));
    d.boundary_segments.emplace_back(float(param.uv[b][0]), float(param.uv[b][1]));
    d.boundary_segments_3d.push_back(to_vec3(disk.mesh.point(disk.mesh.vertex_handle(a))));
    d.boundary_segments_3d.push_back(to_vec3(disk.mesh.point(disk.mesh.vertex_handle(b))));
    // The mesh edge this boundary edge is a copy of, through the vertices it was split from.
    const auto h =
        r.mesh.find_halfedge(r.mesh.vertex_handle(disk.input_vertex[a]), r.mesh.vertex_handle(disk.input_vertex[b]));
    d.boundary_segment.push_back(h.is_valid() ? edge_segment[r.mesh.edge_handle(h).idx()] : -1);
    d.boundary_input_edge.push_back(
        {to_input_vertex(r, disk.input_vertex[a]), to_input_vertex(r, disk.input_vertex[b])});
  }
  return d;
}

std::shared_ptr<const MethodDisplay> make_method_display(const ModelData& model, const PipelineResult& r,
                                                         const MethodResult& m) {
  auto d = std::make_shared<MethodDisplay>();
  d->method = m.method;
  require(m.cut.in_cut.size() == r.mesh.n_edges(), "cut flags != edges");
  const std::vector<int> segment = cut_segments(r.mesh, m.cut.in_cut);
  for (int e = 0; e < static_cast<int>(r.mesh.n_edges()); ++e)
    if (m.cut.in_cut[e]) {
      push_edge(r.mesh, e, d->cut_segments);
      d->cut_segment.push_back(segment[e]);
      d->segment_count = std::max(d->segment_count, segment[e] + 1);
    }
  d->cut_edges = static_cast<int>(d->cut_segments.size() / 2);
  d->length = m.length;
  d->length_before = m.length_before;
  d->times = m.time;
  d->time_s = m.time.total;
  d->disk = m.disk_check;
  if (m.square) d->square = make_param_display(model, r, m.disk, *m.square, segment);
  if (m.circle) d->circle = make_param_display(model, r, m.disk, *m.circle, segment);
  return d;
}

}  // namespace

std::shared_ptr<const ModelData> make_model_data(std::string path, Mesh mesh, std::vector<std::string> warnings) {
  auto d = std::make_shared<ModelData>();
  d->path = std::move(path);
  d->warnings = std::move(warnings);
  d->n_vertices = static_cast<int>(mesh.n_vertices());
  d->n_edges = static_cast<int>(mesh.n_edges());
  d->n_faces = static_cast<int>(mesh.n_faces());
  const Topology topo = compute_topology(mesh);
  d->genus = topo.genus;
  d->components = topo.components;
  d->boundary_loops = topo.boundary_loops;
  std::vector<glm::dvec3> positions(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    positions[v.idx()] = glm::dvec3(p[0], p[1], p[2]);
  }
  d->lo = glm::dvec3(std::numeric_limits<double>::infinity());
  d->hi = -d->lo;
  for (const auto& p : positions) {
    d->lo = glm::min(d->lo, p);
    d->hi = glm::max(d->hi, p);
  }
  if (positions.empty()) d->lo = d->hi = glm::dvec3(0.0);
  // Shading normals: area-weighted (unnormalized cross products) face normals summed at vertices.
  std::vector<glm::dvec3> normal(mesh.n_vertices(), glm::dvec3(0.0));
  d->triangles.reserve(mesh.n_faces());
  double volume6 = 0;
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      if (k < 3) t[k] = v.idx();
      ++k;
    }
    require(k == 3, "non-triangle face in the loaded mesh");
    const glm::dvec3 n = glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    for (int c : t) normal[c] += n;
    volume6 += glm::dot(positions[t[0]], n);  // six times the signed volume (closed surfaces)
    d->triangles.push_back(t);
  }
  d->outward = volume6 >= 0;
  d->corner_position.reserve(3 * d->triangles.size());
  d->corner_normal.reserve(3 * d->triangles.size());
  for (const auto& t : d->triangles) {
    for (int c : t) {
      d->corner_position.emplace_back(positions[c]);
      const double len = glm::length(normal[c]);
      d->corner_normal.emplace_back(len > 0 ? normal[c] / len : glm::dvec3(0, 0, 1));
    }
  }
  d->vertex_position.reserve(positions.size());
  d->vertex_normal.reserve(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    d->vertex_position.emplace_back(positions[v]);
    const double len = glm::length(normal[v]);
    d->vertex_normal.emplace_back(len > 0 ? normal[v] / len : glm::dvec3(0, 0, 1));
  }
  d->triangle_indices.reserve(3 * d->triangles.size());
  for (const auto& t : d->triangles)
    for (int c : t) d->triangle_indices.push_back(static_cast<uint32_t>(c));
  d->bvh = TriangleBVH(std::move(positions), d->triangles);
  d->connectivity = build_mesh_connectivity(mesh);
  d->mesh = std::move(mesh);
  return d;
}

std::shared_ptr<const FieldDisplay> make_field_display(const ModelData& model, const GeodesicField& field,
                                                       double time_s) {
  require(field.vertex_distance.size() == static_cast<std::size_t>(model.n_vertices), "field size != vertices");
  auto d = std::make_shared<FieldDisplay>();
  d->source = field.source;
  d->windows = field.window_count();
  d->time_s = time_s;
  d->complete = field.complete;
  d->approximate = field.merge_tolerance > 0;
  d->vertex_distance.resize(field.vertex_distance.size());
  for (std::size_t v = 0; v < field.vertex_distance.size(); ++v) {
    const double x = field.vertex_distance[v];
    d->vertex_distance[v] = std::isfinite(x) ? static_cast<float>(x) : -1.0f;
  }
  d->corner_distance.resize(3 * model.triangles.size());
  for (std::size_t f = 0; f < model.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const double x = field.vertex_distance[model.triangles[f][k]];
      d->corner_distance[3 * f + k] = std::isfinite(x) ? static_cast<float>(x) : -1.0f;
      if (std::isfinite(x)) d->max_distance = std::max(d->max_distance, x);
    }
  return d;
}

void fill_from_result(const ModelData& model, std::shared_ptr<const PipelineResult> result, SceneData& scene) {
  const PipelineResult& r = *result;
  const int nv = static_cast<int>(r.mesh.n_vertices());
  require(r.input_vertex.empty() || static_cast<int>(r.input_vertex.size()) == nv, "input_vertex size");
  require(r.input_face.empty() || r.input_face.size() == r.mesh.n_faces(), "input_face size");
  require(r.field.vertex_distance.size() == static_cast<std::size_t>(nv), "field size != mesh vertices");

  // The field, moved to input numbering (other components stay unreached).
  std::vector<double> dist(model.n_vertices, std::numeric_limits<double>::infinity());
  for (int v = 0; v < nv; ++v) {
    const int a = to_input_vertex(r, v);
    require(a >= 0 && a < model.n_vertices, "input vertex out of range");
    dist[a] = r.field.vertex_distance[v];
  }
  GeodesicField mapped;
  mapped.source = r.source >= 0 ? to_input_vertex(r, r.source) : -1;
  mapped.vertex_distance = std::move(dist);
  mapped.complete = r.field.complete;
  mapped.merge_tolerance = r.field.merge_tolerance;
  // A reused field was timed when the viewer computed it (stage 1 of the job).
  const double geodesic_time = r.field_reused && scene.field ? scene.field->time_s : r.geodesic_time;
  auto field = std::const_pointer_cast<FieldDisplay>(make_field_display(model, mapped, geodesic_time));
  field->windows = r.field.window_count();
  scene.field = field;

  if (r.classes.red.size() == r.mesh.n_edges()) {
    auto c = std::make_shared<ClassesDisplay>();
    const std::vector<uint8_t>* flags[kEdgeClassCount] = {&r.classes.green, &r.classes.blue, &r.classes.red,
                                                          &r.classes.yellow};
    for (int k = 0; k < kEdgeClassCount; ++k) {
      if (flags[k]->size() != r.mesh.n_edges()) continue;
      for (int e = 0; e < static_cast<int>(r.mesh.n_edges()); ++e)
        if ((*flags[k])[e]) push_edge(r.mesh, e, c->segments[k]);
      c->count[k] = static_cast<int>(c->segments[k].size() / 2);
    }
    c->h1_red = r.classes.h1_red;
    c->h1_rho = r.classes.h1_rho;
    scene.classes = c;
  }
  if (r.gu2002) scene.gu2002 = make_method_display(model, r, *r.gu2002);
  if (r.crossing) scene.crossing = make_method_display(model, r, *r.crossing);
  if (r.tree_cotree) scene.tree_cotree = make_method_display(model, r, *r.tree_cotree);
  if (r.greedy_basis) scene.greedy_basis = make_method_display(model, r, *r.greedy_basis);
  scene.genus = r.genus;
  scene.boundary_loops = r.boundary_loops;
  scene.result = std::move(result);
}

}  // namespace hcut::view
