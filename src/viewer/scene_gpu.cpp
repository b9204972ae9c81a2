#include "viewer/scene_gpu.h"

#include "viewer/palette.h"

namespace hcut::view {
namespace {
void segment_colours(const std::vector<int>& segment, bool cb, std::vector<glm::vec3>& out) {
  out.clear();
  for (int s : segment) out.push_back(s < 0 ? palette::kUVBoundary : palette::segment_colour(s, cb));
}
}  // namespace

SceneGpu::SceneGpu()
    : surface_(std::make_unique<GpuSurface>()), marker_(std::make_unique<GpuLines>()),
      selected_3d_(std::make_unique<GpuLines>()), candidates_(std::make_unique<GpuLines>()) {
  for (auto& l : selected_uv_) l = std::make_unique<GpuLines>();
  for (auto& l : class_lines_) l = std::make_unique<GpuLines>();
  for (auto& l : cut_lines_) l = std::make_unique<GpuLines>();
  for (auto& l : uv_boundary_) l = std::make_unique<GpuLines>();
}

SceneGpu::~SceneGpu() {
  for (GLuint t : gim_texture_)
    if (t) glDeleteTextures(1, &t);
}

SceneGpu::Changes SceneGpu::sync(const SceneData& scene, const std::array<CutMethod, 2>& slots, bool circle,
                                 bool colour_blind) {
  Changes c;
  if (scene.model.get() != model_) {
    surface_->set_model(*scene.model);
    model_ = scene.model.get();
    field_ = classes_ = search_ = nullptr;
    methods_ = params_ = {nullptr, nullptr};
    c.model = true;
  }
  if (scene.field.get() != field_) {
    surface_->set_distance(scene.field.get());
    field_ = scene.field.get();
    c.field = true;
    std::vector<glm::vec3> p;
    if (scene.field && scene.field->source >= 0 && scene.field->source < scene.model->n_vertices)
      p.push_back(scene.model->vertex_position[scene.field->source]);
    marker_->set(p);
  }
  if (scene.classes.get() != classes_) {
    for (int k = 0; k < kEdgeClassCount; ++k) {
      if (scene.classes)
        class_lines_[k]->set(scene.classes->segments[k]);
      else
        class_lines_[k]->clear();
    }
    classes_ = scene.classes.get();
  }
  if (scene.source_search.get() != search_) {
    if (scene.source_search)
      candidates_->set(scene.source_search->candidate_position);
    else
      candidates_->clear();
    search_ = scene.source_search.get();
  }
  if (scene.geometry_image.get() != gim_) {
    const GeometryImageDisplay* g = scene.geometry_image.get();
    for (int m = 0; m < 2; ++m) {
      if (!g || g->rgb[m].empty()) {
        if (gim_texture_[m]) glDeleteTextures(1, &gim_texture_[m]);
        gim_texture_[m] = 0;
        continue;
      }
      if (!gim_texture_[m]) glGenTextures(1, &gim_texture_[m]);
      glBindTexture(GL_TEXTURE_2D, gim_texture_[m]);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, g->size, g->size, 0, GL_RGB, GL_UNSIGNED_BYTE, g->rgb[m].data());
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      // Nearest: each sample shows as a square, as in the image file.
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    gim_ = g;
  }
  const bool palette_changed = colour_blind != colour_blind_;
  colour_blind_ = colour_blind;
  for (int m = 0; m < 2; ++m) {
    const MethodDisplay* md = scene.method(slots[m]);
    const bool new_method = md != methods_[m];
    c.cuts |= new_method;
    if (new_method) {
      if (md)
        cut_lines_[m]->set(md->cut_segments);
      else
        cut_lines_[m]->clear();
      methods_[m] = md;
    }
    if (md && (new_method || palette_changed)) {
      segment_colours(md->cut_segment, colour_blind, scratch_);
      cut_lines_[m]->set_colours(scratch_);
    }
    const ParamDisplay* p = md ? md->param(circle) : nullptr;
    const bool new_param = p != params_[m] || circle != circle_;
    c.cuts |= new_param;
    if (new_param) {
      surface_->set_param(m, p);
      if (p)
        uv_boundary_[m]->set(p->boundary_segments);
      else
        uv_boundary_[m]->clear();
      params_[m] = p;
    }
    if (p && (new_param || palette_changed)) {
      segment_colours(p->boundary_segment, colour_blind, scratch_);
      uv_boundary_[m]->set_colours(scratch_);
    }
  }
  circle_ = circle;
  slots_ = slots;
  return c;
}

void SceneGpu::set_selection(const SceneData& scene, const std::optional<std::array<int, 2>>& edge) {
  selected_3d_->clear();
  for (auto& l : selected_uv_) l->clear();
  if (!edge || !scene.model) return;
  const auto [a, b] = *edge;
  if (a < 0 || b < 0 || a >= scene.model->n_vertices || b >= scene.model->n_vertices) return;
  selected_3d_->set(std::vector<glm::vec3>{scene.model->vertex_position[a], scene.model->vertex_position[b]});
  for (int m = 0; m < 2; ++m) {
    const MethodDisplay* md = scene.method(slots_[m]);
    const ParamDisplay* p = md ? md->param(circle_) : nullptr;
    if (!p) continue;
    std::vector<glm::vec2> copies;  // the edge's two copies on the disk's boundary
    for (std::size_t i = 0; i < p->boundary_input_edge.size(); ++i) {
      const auto& e = p->boundary_input_edge[i];
      if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) {
        copies.push_back(p->boundary_segments[2 * i]);
        copies.push_back(p->boundary_segments[2 * i + 1]);
      }
    }
    selected_uv_[m]->set(copies);
  }
}

std::size_t SceneGpu::bytes() const {
  std::size_t b = surface_->bytes() + marker_->bytes() + selected_3d_->bytes() + candidates_->bytes();
  for (const auto& l : selected_uv_) b += l->bytes();
  for (const auto& l : class_lines_) b += l->bytes();
  for (int m = 0; m < 2; ++m) b += cut_lines_[m]->bytes() + uv_boundary_[m]->bytes();
  return b;
}

}  // namespace hcut::view
