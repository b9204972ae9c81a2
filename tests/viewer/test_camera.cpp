// Camera maths: fit, orbit, pan, zoom, projections, picking rays, JSON round trip, linked cameras.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "mesh/errors.h"
#include "viewer/camera.h"
#include "viewer/camera_pair.h"

using namespace hcut::view;

namespace {
glm::dvec3 project(const Camera& c, const glm::dvec3& p, double aspect) {
  const glm::dvec4 clip = c.projection_matrix(aspect) * c.view_matrix() * glm::dvec4(p, 1.0);
  return glm::dvec3(clip) / clip.w;
}
}  // namespace

TEST(Camera, FitCentresTheBoxAndSeesAllOfIt) {
  Camera c;
  c.fit({-1, -2, -3}, {3, 2, 1});
  EXPECT_NEAR(c.state().target.x, 1.0, 1e-12);
  EXPECT_NEAR(c.state().target.y, 0.0, 1e-12);
  EXPECT_NEAR(c.state().target.z, -1.0, 1e-12);
  // The centre projects to the middle; every corner lands inside the view volume.
  const glm::dvec3 mid = project(c, c.state().target, 1.0);
  EXPECT_NEAR(mid.x, 0.0, 1e-9);
  EXPECT_NEAR(mid.y, 0.0, 1e-9);
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p(i & 1 ? 3 : -1, i & 2 ? 2 : -2, i & 4 ? 1 : -3);
    const glm::dvec3 ndc = project(c, p, 1.0);
    EXPECT_LT(std::abs(ndc.x), 1.0) << i;
    EXPECT_LT(std::abs(ndc.y), 1.0) << i;
    EXPECT_GT(ndc.z, -1.0) << i;
    EXPECT_LT(ndc.z, 1.0) << i;
  }
}

TEST(Camera, FitLooksAtTheBroadSideOfAFlatModel) {
  Camera c;
  c.fit({-1, -0.1, -1}, {1, 0.1, 1});  // flat in y: seen from above
  EXPECT_GT(c.eye().y, 0.5 * c.state().distance);
}

TEST(Camera, OrbitKeepsDistanceAndTargetAndClampsPitch) {
  Camera c;
  c.fit({-1, -1, -1}, {1, 1, 1});
  const glm::dvec3 target = c.state().target;
  const double d = glm::length(c.eye() - target);
  c.orbit(123, 45, 800);
  EXPECT_NEAR(glm::length(c.eye() - target), d, 1e-9);
  EXPECT_EQ(c.state().target, target);
  c.orbit(0, 1e6, 800);  // far past the pole
  EXPECT_LT(c.state().pitch, 3.14159265 / 2);
  EXPECT_NEAR(glm::length(c.up()), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(c.up(), c.forward()), 0.0, 1e-12);
  // Half the viewport height of horizontal motion is a quarter turn.
  Camera q;
  q.fit({-1, -1, -1}, {1, 1, 1});
  q.orbit(400, 0, 800);
  EXPECT_NEAR(std::abs(q.state().yaw), 3.14159265358979 / 2, 1e-9);
}

TEST(Camera, PanMovesTheTargetWithThePointer) {
  Camera c;
  c.fit({-1, -1, -1}, {1, 1, 1});
  c.set_orthographic(true);
  const glm::dvec3 p = c.state().target;
  const glm::dvec3 before = project(c, p, 1.0);
  c.pan(100, 0, 800);  // drag right by 100 px: the scene follows the pointer
  const glm::dvec3 after = project(c, p, 1.0);
  EXPECT_NEAR((after.x - before.x) * 400.0, 100.0, 1e-6);  // NDC -> pixels (800 / 2)
  EXPECT_NEAR(after.y, before.y, 1e-12);
}

TEST(Camera, ZoomScalesTheDistanceWithinLimits) {
  Camera c;
  c.fit({-1, -1, -1}, {1, 1, 1});
  const double d = c.state().distance;
  c.zoom(1);
  EXPECT_NEAR(c.state().distance, 0.9 * d, 1e-12);
  c.zoom(-2);
  EXPECT_NEAR(c.state().distance, d / 0.9, 1e-12);
  c.zoom(1e4);
  EXPECT_GT(c.state().distance, 0.0);
  EXPECT_GE(c.state().distance, 1e-3 * c.state().scene_radius * (1 - 1e-12));
}

TEST(Camera, OrthographicKeepsTheFramingAtTheTarget) {
  Camera c;
  c.fit({-1, -1, -1}, {1, 1, 1});
  const glm::dvec3 p = c.state().target + 0.5 * c.up();
  const double y_persp = project(c, p, 1.5).y;
  c.set_orthographic(true);
  EXPECT_NEAR(project(c, p, 1.5).y, y_persp, 1e-9);
}

TEST(Camera, ResetRestoresTheFittedView) {
  Camera c;
  c.fit({0, 0, 0}, {1, 1, 1});
  const CameraState home = c.state();
  c.orbit(10, 20, 500);
  c.pan(5, 5, 500);
  c.zoom(3);
  c.reset();
  EXPECT_EQ(c.state(), home);
}

TEST(Camera, RayThroughAPixelHitsWhatProjectsThere) {
  for (bool ortho : {false, true}) {
    Camera c;
    c.fit({-1, -1, -1}, {1, 1, 1});
    c.orbit(77, -33, 600);
    c.set_orthographic(ortho);
    const double w = 640, h = 480;
    const glm::dvec3 p(0.3, -0.2, 0.4);
    const glm::dvec3 ndc = project(c, p, w / h);
    const double px = (ndc.x + 1) * 0.5 * w, py = (1 - ndc.y) * 0.5 * h;
    const Ray r = c.ray_through_pixel(px, py, w, h);
    EXPECT_NEAR(glm::length(r.direction), 1.0, 1e-12);
    // Distance from p to the ray line.
    const glm::dvec3 v = p - r.origin;
    const double off = glm::length(v - glm::dot(v, r.direction) * r.direction);
    EXPECT_LT(off, 1e-9) << (ortho ? "ortho" : "persp");
    EXPECT_GT(glm::dot(v, r.direction), 0.0);
  }
}

TEST(Camera, JsonRoundTripIsExact) {
  Camera c;
  c.fit({-1, 2, -3}, {4, 5, 6});
  c.orbit(12.5, -7.25, 333);
  c.pan(3, 4, 333);
  c.set_orthographic(true);
  const CameraState back = camera_from_json(camera_to_json(c.state()), "cam.json");
  EXPECT_EQ(back, c.state());
}

TEST(Camera, BadJsonNamesTheFile) {
  try {
    camera_from_json("{\"target\":[1,2]}", "broken.json");
    FAIL() << "no error";
  } catch (const hcut::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(camera_from_json("not json at all", "x.json"), hcut::InputError);
}

TEST(CameraPair, LinkedCamerasStayInSync) {
  CameraPair pair;
  pair.fit({-1, -1, -1}, {1, 1, 1});
  ASSERT_TRUE(pair.linked());
  // Alternate moves on either view: after each change both show the same view.
  for (int i = 0; i < 50; ++i) {
    const int v = i % 2;
    Camera& c = pair.camera(v);
    if (i % 3 == 0)
      c.orbit(13.0 * i, -5.0, 700);
    else if (i % 3 == 1)
      c.pan(4.0, -2.0 * i, 700);
    else
      c.zoom(i % 5 == 0 ? -1 : 1);
    pair.changed(v);
    EXPECT_EQ(pair.camera(0).state(), pair.camera(1).state()) << "step " << i;
  }
  // Unlinked: independent; relinking copies the last moved view onto the other.
  pair.set_linked(false);
  pair.camera(1).orbit(100, 0, 700);
  pair.changed(1);
  EXPECT_FALSE(pair.camera(0).state() == pair.camera(1).state());
  const CameraState moved = pair.camera(1).state();
  pair.set_linked(true);
  EXPECT_EQ(pair.camera(0).state(), moved);
  EXPECT_EQ(pair.camera(1).state(), moved);
}
