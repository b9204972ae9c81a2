// The two cameras of the side-by-side view (original method left, crossing method right). When
// linked, moving either one moves both: every change goes through here and is copied across.
#pragma once

#include "viewer/camera.h"

namespace hcut::view {

class CameraPair {
 public:
  Camera& camera(int view) { return cameras_[view & 1]; }
  const Camera& camera(int view) const { return cameras_[view & 1]; }

  bool linked() const { return linked_; }
  // Linking copies the view that was changed last onto the other one.
  void set_linked(bool on);

  // Call after any change to camera(view): when linked, the other camera takes its state.
  void changed(int view);
  // Fits both (the same bounds), whatever the link.
  void fit(const glm::dvec3& lo, const glm::dvec3& hi);
  void reset();
  // Fits both to the box, then frames the points at `fill` of a viewport of this aspect (Camera::frame).
  void fit(const glm::dvec3& lo, const glm::dvec3& hi, std::span<const glm::vec3> points, double aspect,
           double fill = 0.8);

 private:
  Camera cameras_[2];
  bool linked_ = true;
  int last_changed_ = 0;
};

}  // namespace hcut::view
