#include "viewer/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <glm/gtc/matrix_transform.hpp>

#include "mesh/errors.h"

namespace hcut::view {
namespace {
constexpr double kMaxPitch = std::numbers::pi / 2 - 1e-3;
}  // namespace

void Camera::fit(const glm::dvec3& lo, const glm::dvec3& hi) {
  CameraState s;
  s.orthographic = state_.orthographic;
  s.fov_y = state_.fov_y;
  s.target = 0.5 * (lo + hi);
  s.scene_radius = std::max(0.5 * glm::length(hi - lo), 1e-9);
  // The bounding sphere fills the smaller field of view with a small margin.
  s.distance = 1.02 * s.scene_radius / std::sin(0.5 * s.fov_y);
  // Look at the broad side: along the box's thinnest axis (a flat model seen face-on, slightly tilted
  // so it still reads as 3D).
  const glm::dvec3 ext = hi - lo;
  s.yaw = 0.0;
  s.pitch = 0.0;
  if (ext.y < ext.x && ext.y < ext.z && ext.y < 0.7 * std::min(ext.x, ext.z)) {
    s.pitch = 1.1;  // from above
  } else if (ext.x < ext.z && ext.x < 0.7 * std::min(ext.y, ext.z)) {
    s.yaw = std::numbers::pi / 2;  // from +X
  }
  state_ = s;
  home_ = s;
}

void Camera::frame(std::span<const glm::vec3> points, double aspect, double fill) {
  if (points.empty()) return;
  aspect = std::max(aspect, 1e-6);
  fill = std::clamp(fill, 0.05, 1.0);
  const glm::dvec3 r = right(), u = up(), f = forward();
  // Centre the points' extent across the view.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const glm::vec3& p : points) {
    const glm::dvec3 d = glm::dvec3(p) - state_.target;
    const double x = glm::dot(d, r), y = glm::dot(d, u);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  state_.target += 0.5 * (x0 + x1) * r + 0.5 * (y0 + y1) * u;
  const double t = std::tan(0.5 * state_.fov_y) * fill;
  // Orthographic: the half height at the target is the visible half height. Perspective: each point
  // at depth distance + z must lie within the frustum shrunk by `fill`; the nearer half of the model
  // looks larger, so the target is then re-centred on the projected extent and the distance found
  // again (a few rounds converge).
  auto fit_distance = [&] {
    double ortho = 0, persp = 0, nearest = 0;
    for (const glm::vec3& p : points) {
      const glm::dvec3 d = glm::dvec3(p) - state_.target;
      const double x = std::abs(glm::dot(d, r)), y = std::abs(glm::dot(d, u)), z = glm::dot(d, f);
      const double need = std::max(y / t, x / (t * aspect));
      ortho = std::max(ortho, need);
      persp = std::max(persp, need - z);
      nearest = std::max(nearest, -z);
    }
    const double dist = state_.orthographic ? ortho : std::max(persp, nearest + 0.05 * state_.scene_radius);
    state_.distance = std::max(dist, 1e-3 * state_.scene_radius);
  };
  fit_distance();
  for (int round = 0; round < 6 && !state_.orthographic; ++round) {
    const glm::dvec3 eye_at = eye();
    double nx0 = 1e300, nx1 = -1e300, ny0 = 1e300, ny1 = -1e300;
    for (const glm::vec3& p : points) {
      const glm::dvec3 d = glm::dvec3(p) - eye_at;
      const double depth = std::max(glm::dot(d, f), 1e-9);
      const double x = glm::dot(d, r) / depth, y = glm::dot(d, u) / depth;  // tangents of the angles
      nx0 = std::min(nx0, x), nx1 = std::max(nx1, x), ny0 = std::min(ny0, y), ny1 = std::max(ny1, y);
    }
    // Turn the view onto the extent's middle by moving the target across (at its depth).
    state_.target += state_.distance * (0.5 * (nx0 + nx1) * r + 0.5 * (ny0 + ny1) * u);
    fit_distance();
  }
  home_ = state_;
}

void Camera::orbit(double dx, double dy, double viewport_height) {
  const double rate = std::numbers::pi / std::max(viewport_height, 1.0);
  state_.yaw -= dx * rate;
  state_.pitch = std::clamp(state_.pitch + dy * rate, -kMaxPitch, kMaxPitch);
  state_.yaw = std::remainder(state_.yaw, 2 * std::numbers::pi);
}

void Camera::pan(double dx, double dy, double viewport_height) {
  const double world_per_pixel = 2.0 * half_height_at_target() / std::max(viewport_height, 1.0);
  state_.target += (-dx * world_per_pixel) * right() + (dy * world_per_pixel) * up();
}

void Camera::zoom(double steps) {
  const double r = state_.scene_radius;
  state_.distance = std::clamp(state_.distance * std::pow(0.9, steps), 1e-3 * r, 1e3 * r);
}

glm::dvec3 Camera::forward() const {
  // yaw = pitch = 0 looks down -Z (eye on +Z), like OpenGL's default view.
  const double cp = std::cos(state_.pitch);
  return glm::dvec3(-std::sin(state_.yaw) * cp, -std::sin(state_.pitch), -std::cos(state_.yaw) * cp);
}

glm::dvec3 Camera::right() const { return glm::dvec3(std::cos(state_.yaw), 0.0, -std::sin(state_.yaw)); }

glm::dvec3 Camera::up() const { return glm::cross(right(), forward()); }

glm::dvec3 Camera::eye() const { return state_.target - state_.distance * forward(); }

double Camera::near_plane() const {
  return std::max(state_.distance - 2.0 * state_.scene_radius, 1e-3 * state_.scene_radius);
}

double Camera::far_plane() const { return state_.distance + 2.0 * state_.scene_radius; }

double Camera::half_height_at_target() const { return state_.distance * std::tan(0.5 * state_.fov_y); }

glm::dmat4 Camera::view_matrix() const { return glm::lookAt(eye(), state_.target, up()); }

glm::dmat4 Camera::projection_matrix(double aspect) const {
  aspect = std::max(aspect, 1e-6);
  if (state_.orthographic) {
    // Same apparent size at the target as the perspective view, so toggling keeps the framing.
    const double h = half_height_at_target();
    return glm::ortho(-h * aspect, h * aspect, -h, h, near_plane(), far_plane());
  }
  return glm::perspective(state_.fov_y, aspect, near_plane(), far_plane());
}

Ray Camera::ray_through_pixel(double px, double py, double width, double height) const {
  // Normalized device coordinates of the pixel centre.
  const double x = 2.0 * px / std::max(width, 1.0) - 1.0;
  const double y = 1.0 - 2.0 * py / std::max(height, 1.0);
  const double aspect = width / std::max(height, 1.0);
  const double h = half_height_at_target();
  const glm::dvec3 offset = (x * h * aspect) * right() + (y * h) * up();
  if (state_.orthographic) {
    return {eye() + offset, forward()};
  }
  return {eye(), glm::normalize(state_.target + offset - eye())};
}

std::string camera_to_json(const CameraState& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"target\":[%.17g,%.17g,%.17g],\"distance\":%.17g,\"yaw\":%.17g,\"pitch\":%.17g,"
                "\"orthographic\":%s,\"fov_y\":%.17g,\"scene_radius\":%.17g}\n",
                s.target.x, s.target.y, s.target.z, s.distance, s.yaw, s.pitch, s.orthographic ? "true" : "false",
                s.fov_y, s.scene_radius);
  return buf;
}

namespace {
// Finds "key": in text and returns the position just after the colon.
std::size_t find_key(const std::string& text, const std::string& key, const std::string& what) {
  const std::size_t k = text.find("\"" + key + "\"");
  if (k == std::string::npos) throw InputError(what + ": camera JSON has no \"" + key + "\"");
  const std::size_t colon = text.find(':', k);
  if (colon == std::string::npos) throw InputError(what + ": camera JSON: no value for \"" + key + "\"");
  return colon + 1;
}

double parse_number(const std::string& text, std::size_t& pos, const std::string& key, const std::string& what) {
  while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\n' || text[pos] == '\t' || text[pos] == '\r' ||
                               text[pos] == '[' || text[pos] == ','))
    ++pos;
  const char* begin = text.c_str() + pos;
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v))
    throw InputError(what + ": camera JSON: \"" + key + "\" is not a finite number");
  pos += static_cast<std::size_t>(end - begin);
  return v;
}

double number_at(const std::string& text, const std::string& key, const std::string& what) {
  std::size_t pos = find_key(text, key, what);
  return parse_number(text, pos, key, what);
}
}  // namespace

CameraState camera_from_json(const std::string& text, const std::string& what) {
  CameraState s;
  std::size_t pos = find_key(text, "target", what);
  s.target.x = parse_number(text, pos, "target", what);
  s.target.y = parse_number(text, pos, "target", what);
  s.target.z = parse_number(text, pos, "target", what);
  s.distance = number_at(text, "distance", what);
  s.yaw = number_at(text, "yaw", what);
  s.pitch = number_at(text, "pitch", what);
  s.fov_y = number_at(text, "fov_y", what);
  s.scene_radius = number_at(text, "scene_radius", what);
  std::size_t o = find_key(text, "orthographic", what);
  while (o < text.size() && text[o] == ' ') ++o;
  if (text.compare(o, 4, "true") == 0)
    s.orthographic = true;
  else if (text.compare(o, 5, "false") == 0)
    s.orthographic = false;
  else
    throw InputError(what + ": camera JSON: \"orthographic\" is not true or false");
  if (!(s.distance > 0) || !(s.scene_radius > 0) || !(s.fov_y > 0 && s.fov_y < std::numbers::pi) ||
      std::abs(s.pitch) >= std::numbers::pi / 2)
    throw InputError(what + ": camera JSON: values out of range");
  return s;
}

}  // namespace hcut::view
