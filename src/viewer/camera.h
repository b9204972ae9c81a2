// Orbit camera of the viewer: orbit / pan / zoom around a target, fit to a bounding box, reset,
// perspective or orthographic projection, and the picking ray through a pixel. GL-free (GLM only),
// so its maths is unit-tested without a context.
#pragma once

#include <span>
#include <string>

#include <glm/glm.hpp>

namespace hcut::view {

// Everything that defines a view; what camera save/restore writes as JSON.
struct CameraState {
  glm::dvec3 target{0.0};
  double distance = 3.0;  // eye to target
  double yaw = 0.0;       // radians, around +Y
  double pitch = 0.0;     // radians, clamped to (-pi/2, pi/2)
  bool orthographic = false;
  double fov_y = 0.7853981633974483;  // vertical field of view (perspective), radians
  double scene_radius = 1.0;          // radius of the fitted bounds: sets near/far and zoom limits

  bool operator==(const CameraState&) const = default;
};

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit length
};

class Camera {
 public:
  const CameraState& state() const { return state_; }
  void set_state(const CameraState& s) { state_ = s; }

  // Frames the box [lo, hi] from the default direction and remembers the result for reset().
  void fit(const glm::dvec3& lo, const glm::dvec3& hi);
  void reset() { state_ = home_; }
  // After fit(): moves the target and distance (direction kept) so that `points` fill the fraction
  // `fill` of a viewport of this aspect: of its height, or of its width when that limits; centred.
  // Remembered for reset(). No points: nothing changes.
  void frame(std::span<const glm::vec3> points, double aspect, double fill = 0.8);

  // Mouse motion in pixels; the viewport height sets the rate (a full-height drag = half a turn).
  void orbit(double dx, double dy, double viewport_height);
  // Moves the target so the point under the cursor follows it (exact in orthographic mode and at
  // the target's depth in perspective).
  void pan(double dx, double dy, double viewport_height);
  // Positive steps zoom in; one step = 10 %.
  void zoom(double steps);
  void set_orthographic(bool on) { state_.orthographic = on; }

  glm::dvec3 eye() const;
  glm::dvec3 forward() const;  // unit, eye -> target
  glm::dvec3 up() const;       // unit, orthogonal to forward
  glm::dvec3 right() const;
  double near_plane() const;
  double far_plane() const;
  // Half the height of the visible region at the target's depth (world units).
  double half_height_at_target() const;

  glm::dmat4 view_matrix() const;
  glm::dmat4 projection_matrix(double aspect) const;

  // Ray through pixel (px, py) of a width x height viewport, py measured from the top.
  Ray ray_through_pixel(double px, double py, double width, double height) const;

 private:
  CameraState state_;
  CameraState home_;
};

// JSON (one object, see camera.cpp) for camera save / restore.
std::string camera_to_json(const CameraState& state);
// Throws hcut::InputError naming `what` (e.g. the file) when the text is not a camera.
CameraState camera_from_json(const std::string& text, const std::string& what);

}  // namespace hcut::view
