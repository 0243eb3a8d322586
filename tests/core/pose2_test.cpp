#include <gtest/gtest.h>

#include <random>

#include "core/pose2.hpp"

namespace umbra {
namespace {

void expect_pose_near(const Pose2& a, const Pose2& b, double tol_m = 1e-12, double tol_rad = 1e-12) {
  EXPECT_LT(translation_distance(a, b), tol_m) << a.x << "," << a.y << " vs " << b.x << "," << b.y;
  EXPECT_LT(heading_distance(a, b), tol_rad) << a.heading << " vs " << b.heading;
}

TEST(Angles, WrapIntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);  // across +-pi
  EXPECT_NEAR(angle_diff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
}

TEST(Pose2, ComposeKnownValues) {
  const Pose2 a(1.0, 2.0, kPi / 2);
  const Pose2 b(3.0, 0.0, kPi / 2);
  expect_pose_near(a * b, Pose2(1.0, 5.0, kPi));
  EXPECT_NEAR(a.transform({1.0, 0.0}).x(), 1.0, 1e-12);
  EXPECT_NEAR(a.transform({1.0, 0.0}).y(), 3.0, 1e-12);
}

TEST(Pose2, InverseAndBetweenAreConsistent) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0), h(-kPi, kPi);
  for (int k = 0; k < 100; ++k) {
    const Pose2 a(u(rng), u(rng), h(rng)), b(u(rng), u(rng), h(rng));
    expect_pose_near(a * a.inverse(), Pose2(), 1e-9, 1e-12);
    expect_pose_near(a * a.between(b), b, 1e-9, 1e-12);
  }
}

TEST(Pose2, InterpolateFollowsRelativeMotion) {
  const Pose2 a(0, 0, kPi - 0.1), b(0, 0, -kPi + 0.1);
  const Pose2 mid = interpolate(a, b, 0.5);
  EXPECT_NEAR(std::abs(mid.heading), kPi, 1e-12);  // the short way across +-pi
}

}  // namespace
}  // namespace umbra
