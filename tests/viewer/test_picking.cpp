// Picking: the BVH ray cast finds the known face, the nearest hit, and the nearest corner.
#include <gtest/gtest.h>

#include <random>

#include "mesh/shapes.h"
#include "viewer/bvh.h"

using namespace hcut::view;

namespace {
// A flat n x n grid of unit cells in z = 0, two triangles per cell: (i,j),(i+1,j),(i+1,j+1) and
// (i,j),(i+1,j+1),(i,j+1). Cell (i, j)'s lower triangle is face 2*(j*n+i).
TriangleBVH make_grid_bvh(int n, double z = 0.0) {
  std::vector<glm::dvec3> p;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) p.emplace_back(i, j, z);
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return TriangleBVH(std::move(p), std::move(t));
}
}  // namespace

TEST(Picking, KnownRayHitsKnownFace) {
  const int n = 40;
  TriangleBVH bvh = make_grid_bvh(n);
  // Straight down onto cell (7, 12), below its diagonal: the lower triangle.
  const Ray ray{{7.8, 12.3, 5.0}, {0, 0, -1}};
  const auto hit = bvh.intersect(ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->face, 2 * (12 * n + 7));
  EXPECT_NEAR(hit->t, 5.0, 1e-12);
  // Nearest corner of that face to (7.8, 12.3) is (8, 12).
  EXPECT_EQ(bvh.nearest_vertex(*hit), 12 * (n + 1) + 8);
  // Above the diagonal: the upper triangle, nearest corner (7, 13).
  const auto hit2 = bvh.intersect(Ray{{7.1, 12.8, -3.0}, {0, 0, 1}});  // from below: two-sided
  ASSERT_TRUE(hit2);
  EXPECT_EQ(hit2->face, 2 * (12 * n + 7) + 1);
  EXPECT_EQ(bvh.nearest_vertex(*hit2), 13 * (n + 1) + 7);
}

TEST(Picking, MissesOutsideAndBehind) {
  TriangleBVH bvh = make_grid_bvh(10);
  EXPECT_FALSE(bvh.intersect(Ray{{-1.0, 5.0, 1.0}, {0, 0, -1}}));  // beside the grid
  EXPECT_FALSE(bvh.intersect(Ray{{5.0, 5.0, 1.0}, {0, 0, 1}}));    // pointing away
  EXPECT_FALSE(bvh.intersect(Ray{{5.0, 5.0, 1.0}, {1, 0, 0}}));    // parallel
}

TEST(Picking, NearestOfSeveralLayersAndAgreesWithBruteForce) {
  // A closed torus: a ray through it crosses the surface several times; the BVH must return the
  // first crossing, exactly what a brute-force loop over all faces finds.
  hcut::Mesh torus = hcut::make_torus({64, 32, 1.0, 0.4});
  std::vector<glm::dvec3> p;
  for (auto v : torus.vertices()) {
    const auto& q = torus.point(v);
    p.emplace_back(q[0], q[1], q[2]);
  }
  std::vector<std::array<int, 3>> t;
  for (auto f : torus.faces()) {
    std::array<int, 3> c{};
    int k = 0;
    for (auto v : torus.fv_range(f)) c[k++] = v.idx();
    t.push_back(c);
  }
  TriangleBVH bvh(p, t);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const glm::dvec3 o(u(rng), u(rng), 3.0);
    const glm::dvec3 target(u(rng) * 0.8, u(rng) * 0.8, u(rng) * 0.2);
    const Ray ray{o, glm::normalize(target - o)};
    // Brute force: smallest t over all faces through one-face BVHs' maths (same intersection rule).
    double best = 1e300;
    int best_face = -1;
    for (std::size_t f = 0; f < t.size(); ++f) {
      TriangleBVH one(p, {t[f]});
      if (auto h = one.intersect(ray); h && h->t < best) {
        best = h->t;
        best_face = static_cast<int>(f);
      }
    }
    const auto h = bvh.intersect(ray);
    ASSERT_EQ(h.has_value(), best_face >= 0) << i;
    if (h) {
      ++hits;
      EXPECT_NEAR(h->t, best, 1e-12) << i;
      EXPECT_EQ(h->face, best_face) << i;
    }
  }
  EXPECT_GT(hits, 100);
}
