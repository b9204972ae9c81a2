// The GPU side of the scene: the surface and the line sets of what the worker produced (SceneData),
// uploaded only when a part changes (a new model, field, classes, a slot's method, the boundary
// shape or the palette), never per frame. Identity of each uploaded part is its address: SceneData
// parts are immutable and shared. GL thread only.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "pipeline/pipeline.h"
#include "viewer/gpu_buffers.h"
#include "viewer/scene_data.h"

namespace hcut::view {

class SceneGpu {
 public:
  SceneGpu();
  ~SceneGpu();
  SceneGpu(const SceneGpu&) = delete;
  SceneGpu& operator=(const SceneGpu&) = delete;
  struct Changes {
    bool model = false;  // a new model (cameras refit)
    bool field = false;  // a new field (or none)
    bool cuts = false;   // a slot's cut or parameterization changed (or the shape)
  };
  // Uploads the parts of `scene` that differ from what is on the GPU, for the two slots' methods,
  // the boundary shape (square or circle) and the palette.
  Changes sync(const SceneData& scene, const std::array<CutMethod, 2>& slots, bool circle, bool colour_blind);

  const GpuSurface& surface() const { return *surface_; }
  const GpuLines& class_lines(int k) const { return *class_lines_[k]; }
  const GpuLines& cut_lines(int slot) const { return *cut_lines_[slot]; }
  const GpuLines& uv_boundary(int slot) const { return *uv_boundary_[slot]; }  // coloured by cut segment
  const GpuLines& marker() const { return *marker_; }
  const GpuLines& candidates() const { return *candidates_; }  // the suggest-v_s candidates (points)
  // The slot's geometry image as a 2D texture (0: none); row j of the texture is v = j / (N - 1).
  GLuint geometry_image(int slot) const { return gim_texture_[slot]; }
  // The selected cut edge (input vertex indices) on the surface and its copies on both slots' UV
  // boundaries; none: cleared. Call after sync() (the shape and slots of the last sync).
  void set_selection(const SceneData& scene, const std::optional<std::array<int, 2>>& edge);
  const GpuLines& selected_3d() const { return *selected_3d_; }
  const GpuLines& selected_uv(int slot) const { return *selected_uv_[slot]; }
  // GPU memory of every buffer: surface, both slots' UV and stretch, lines.
  std::size_t bytes() const;

 private:
  std::unique_ptr<GpuSurface> surface_;
  std::array<std::unique_ptr<GpuLines>, 4> class_lines_;
  std::array<std::unique_ptr<GpuLines>, 2> cut_lines_, uv_boundary_;
  std::unique_ptr<GpuLines> marker_, selected_3d_, candidates_;
  std::array<std::unique_ptr<GpuLines>, 2> selected_uv_;
  std::array<CutMethod, 2> slots_{CutMethod::Gu2002, CutMethod::Crossing};
  const void* model_ = nullptr;
  const void* field_ = nullptr;
  const void* classes_ = nullptr;
  const void* search_ = nullptr;
  const void* gim_ = nullptr;
  std::array<GLuint, 2> gim_texture_{0, 0};
  std::array<const void*, 2> methods_{nullptr, nullptr}, params_{nullptr, nullptr};
  bool circle_ = false, colour_blind_ = false;
  std::vector<glm::vec3> scratch_;
};

}  // namespace hcut::view
