#include "viewer/camera_pair.h"

namespace hcut::view {

void CameraPair::set_linked(bool on) {
  linked_ = on;
  if (on) changed(last_changed_);
}

void CameraPair::changed(int view) {
  last_changed_ = view & 1;
  if (linked_) cameras_[1 - last_changed_].set_state(cameras_[last_changed_].state());
}

void CameraPair::fit(const glm::dvec3& lo, const glm::dvec3& hi) {
  cameras_[0].fit(lo, hi);
  cameras_[1].fit(lo, hi);
}

void CameraPair::reset() {
  cameras_[0].reset();
  cameras_[1].reset();
}

void CameraPair::fit(const glm::dvec3& lo, const glm::dvec3& hi, std::span<const glm::vec3> points, double aspect,
                     double fill) {
  fit(lo, hi);
  for (Camera& c : cameras_) c.frame(points, aspect, fill);
}

}  // namespace hcut::view
