// Sander et al. 2001 stretch, checked against triangles computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "param/disk_fixtures.h"
#include "param/stretch.h"

namespace hcut {
namespace {

const Vec3 q1(0, 0, 0), q2(1, 0, 0), q3(0, 1, 0);

TEST(TriangleStretch, IsometryIsExactlyOne) {
  const TriangleStretch t = triangle_stretch(q1, q2, q3, Vec2(0, 0), Vec2(1, 0), Vec2(0, 1));
  EXPECT_FALSE(t.flipped);
  EXPECT_EQ(t.l2, 1.0);
  EXPECT_EQ(t.linf, 1.0);
  EXPECT_EQ(t.area2d, 0.5);
  EXPECT_EQ(t.area3d, 0.5);
}

TEST(TriangleStretch, IsometryOfARotatedTriangleInSpace) {
  // A 3-4-5 right triangle lying in a tilted plane, mapped to its own 2D shape.
  const Vec3 e1 = Vec3(1, 2, 2) / 3.0, e2 = Vec3(2, 1, -2) / 3.0;  // orthonormal
  const Vec3 o(0.3, -1, 2);
  const TriangleStretch t = triangle_stretch(o, o + e1 * 3, o + e2 * 4, Vec2(5, 5), Vec2(8, 5), Vec2(5, 9));
  EXPECT_NEAR(t.l2, 1.0, 1e-14);
  EXPECT_NEAR(t.linf, 1.0, 1e-14);
}

TEST(TriangleStretch, ShearGivesTheGoldenRatio) {
  // uv = (s + t, t): S_s = (1,0,0), S_t = (-1,1,0) -> a = 1, b = -1, c = 2.
  // L2 = sqrt(3/2); Gamma = sqrt((3 + sqrt(5)) / 2) = (1 + sqrt 5) / 2. (The paper's typo S_t = S_s
  // would give a = b = c = 1 and L2 = 1 instead.)
  const TriangleStretch t = triangle_stretch(q1, q2, q3, Vec2(0, 0), Vec2(1, 0), Vec2(1, 1));
  EXPECT_NEAR(t.l2, std::sqrt(1.5), 1e-15);
  EXPECT_NEAR(t.linf, (1 + std::sqrt(5.0)) / 2, 1e-15);
}

TEST(TriangleStretch, AnisotropicScale) {
  // uv = (2s, t): S_s = (1/2, 0, 0), S_t = (0, 1, 0): L2 = sqrt(0.625), Gamma = 1.
  const TriangleStretch t = triangle_stretch(q1, q2, q3, Vec2(0, 0), Vec2(2, 0), Vec2(0, 1));
  EXPECT_NEAR(t.l2, std::sqrt(0.625), 1e-15);
  EXPECT_NEAR(t.linf, 1.0, 1e-15);
}

TEST(TriangleStretch, FlippedAndZeroAreaAreInfinite) {
  const TriangleStretch f = triangle_stretch(q1, q2, q3, Vec2(0, 0), Vec2(0, 1), Vec2(1, 0));
  EXPECT_TRUE(f.flipped);
  EXPECT_TRUE(std::isinf(f.l2));
  const TriangleStretch z = triangle_stretch(q1, q2, q3, Vec2(0, 0), Vec2(1, 0), Vec2(2, 0));
  EXPECT_TRUE(z.flipped);
  EXPECT_TRUE(std::isinf(z.linf));
}

Mesh one_triangle(const Vec3& a, const Vec3& b, const Vec3& c) { return test::make_disk({a, b, c}, {{0, 1, 2}}).mesh; }

TEST(ComputeStretch, NormalizationMakesUniformScaleIrrelevant) {
  const Mesh m = one_triangle(q1, q2, q3);
  // anisotropic map (2s, t): normalized L2 = sqrt(0.625) * sqrt(A2D / A3D) = sqrt(0.625 * 2)
  const StretchMetrics s1 = compute_stretch(m, {Vec2(0, 0), Vec2(2, 0), Vec2(0, 1)});
  EXPECT_NEAR(s1.l2, std::sqrt(1.25), 1e-15);
  EXPECT_NEAR(s1.linf, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(s1.flipped, 0);
  for (double k : {1e-3, 0.37, 3.7, 1e4}) {
    const StretchMetrics sk = compute_stretch(m, {Vec2(1, 1), Vec2(1 + 2 * k, 1), Vec2(1, 1 + k)});
    EXPECT_NEAR(sk.l2, s1.l2, 1e-13) << "scale " << k;
    EXPECT_NEAR(sk.linf, s1.linf, 1e-13) << "scale " << k;
    ASSERT_EQ(sk.face_l2.size(), 1u);
    EXPECT_NEAR(sk.face_l2[0], s1.l2, 1e-13);
  }
  // scaling the surface instead
  const Mesh big = one_triangle(q1 * 5, q2 * 5, q3 * 5);
  EXPECT_NEAR(compute_stretch(big, {Vec2(0, 0), Vec2(2, 0), Vec2(0, 1)}).l2, s1.l2, 1e-14);
}

TEST(ComputeStretch, AreaWeightedMeshValueByHand) {
  // Two faces of the unit square (3D area 1/2 each); uv: face 0 isometric, face 1 sheared.
  // Face 0: (0,0,0),(1,0,0),(1,1,0) -> uv (0,0),(1,0),(1,1): isometric, L2 = Gamma = 1.
  // Face 1: (0,0,0),(1,1,0),(0,1,0) -> uv (0,0),(1,1),(0,2): A2D = 1.
  //   S_s = (q1(t2-t3) + q2(t3-t1) + q3(t1-t2)) / 2 = (q2*2 + q3*(-1)) / 2 = (1, 1/2, 0)
  //   S_t = (q1(s3-s2) + q2(s1-s3) + q3(s2-s1)) / 2 = (q3*1) / 2 = (0, 1/2, 0)
  //   a = 5/4, b = 1/4, c = 1/4: L2(T)^2 = 3/4; Gamma^2 = (3/2 + sqrt(1 + 1/4)) / 2
  // Mesh: L2^2 = (1 * 1/2 + 3/4 * 1/2) / 1 = 7/8; normalization sqrt(1.5 / 1).
  const Mesh m =
      test::make_disk({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, {{0, 1, 2}, {0, 2, 3}}).mesh;
  const StretchMetrics s = compute_stretch(m, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 2)});
  const double norm = std::sqrt(1.5);
  EXPECT_NEAR(s.l2, std::sqrt(7.0 / 8) * norm, 1e-15);
  const double gamma1 = std::sqrt((1.5 + std::sqrt(1.25)) / 2);
  EXPECT_NEAR(s.linf, gamma1 * norm, 1e-15);
  EXPECT_NEAR(s.face_l2[0], 1.0 * norm, 1e-15);
  EXPECT_NEAR(s.face_l2[1], std::sqrt(0.75) * norm, 1e-15);
  EXPECT_NEAR(s.face_linf[1], gamma1 * norm, 1e-15);
}

TEST(ComputeStretch, FlipsMakeTheMeshValueInfinite) {
  const Mesh m =
      test::make_disk({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, {{0, 1, 2}, {0, 2, 3}}).mesh;
  // vertex 3 pulled across the diagonal: face 1 flips
  const StretchMetrics s = compute_stretch(m, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(1, 0.2)});
  EXPECT_EQ(s.flipped, 1);
  EXPECT_TRUE(std::isinf(s.l2));
  EXPECT_TRUE(std::isinf(s.linf));
  EXPECT_TRUE(std::isinf(s.face_l2[1]));
  EXPECT_TRUE(std::isfinite(s.face_l2[0]));
}

TEST(ComputeStretch, ZeroAreaFacesWeighNothing) {
  // Face 1 is collinear in 3D (vertex 3 on the segment 0-2). It is not flipped in the plane, has
  // weight 0 in L2 and is left out of Linf; its parametric area still counts in the normalization.
  const Mesh m =
      test::make_disk({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0.5, 0.5, 0)}, {{0, 1, 2}, {0, 2, 3}}).mesh;
  const StretchMetrics s = compute_stretch(m, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
  EXPECT_EQ(s.flipped, 0);
  // face 0 isometric (L2 = Gamma = 1); normalization sqrt((1/2 + 1/2) / (1/2))
  EXPECT_NEAR(s.l2, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s.linf, std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(std::isfinite(s.face_l2[1]));
}

TEST(ComputeStretch, RejectsWrongSizes) {
  const Mesh m = one_triangle(q1, q2, q3);
  EXPECT_THROW(compute_stretch(m, {Vec2(0, 0)}), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
