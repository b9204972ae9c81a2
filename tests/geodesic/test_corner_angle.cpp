// approx_corner_angle against std::atan2: the error bound the saddle test relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geodesic/corner_angle.h"

namespace hcut {
namespace {

TEST(CornerAngle, WithinBoundOfAtan2) {
  double worst = 0;
  // Every direction of the upper half-plane, densely, at several magnitudes.
  const int n = 200000;
  for (int i = 0; i <= n; ++i) {
    const double a = 3.14159265358979323846 * i / n;
    for (const double r : {1e-9, 1.0, 3.7e5}) {
      const double s = std::fabs(r * std::sin(a)), c = r * std::cos(a);
      worst = std::max(worst, std::fabs(approx_corner_angle(s, c) - std::atan2(s, c)));
    }
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200000; ++i) {
    const double s = std::fabs(u(rng)), c = u(rng) * std::pow(10.0, 6 * u(rng));
    worst = std::max(worst, std::fabs(approx_corner_angle(s, c) - std::atan2(s, c)));
  }
  EXPECT_LE(worst, kCornerAngleError);
  EXPECT_GT(worst, 0);  // it is an approximation: the exact fallback is needed near the threshold
}

TEST(CornerAngle, SpecialValues) {
  EXPECT_EQ(approx_corner_angle(0, 0), 0);
  EXPECT_EQ(approx_corner_angle(0, 2), 0);
  EXPECT_NEAR(approx_corner_angle(0, -2), 3.14159265358979323846, 1e-15);
  EXPECT_NEAR(approx_corner_angle(1, 0), 1.57079632679489661923, 1e-15);
  EXPECT_NEAR(approx_corner_angle(1, 1), 0.78539816339744830962, kCornerAngleError);  // the worst case: x = tan(π/12)
}

}  // namespace
}  // namespace hcut
