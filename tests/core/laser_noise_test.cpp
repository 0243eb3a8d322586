#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.hpp"
#include "core/laser_noise.hpp"

namespace umbra {
namespace {

constexpr double kRange = 0.03;  // m
constexpr double kBearing = 0.01;  // rad

TEST(LaserNoise, HeadOnIsTheRangeNoiseAlone) {
  EXPECT_DOUBLE_EQ(laser_point_variance({4.0, 0.0}, {1.0, 0.0}, kRange, kBearing), kRange * kRange);
  EXPECT_DOUBLE_EQ(laser_point_variance({4.0, 0.0}, {-1.0, 0.0}, kRange, kBearing), kRange * kRange);  // facing the sensor
  EXPECT_DOUBLE_EQ(laser_point_variance({0.0, -7.0}, {0.0, 1.0}, kRange, kBearing), kRange * kRange);
}

TEST(LaserNoise, GrazingIsTheBearingNoiseTimesTheRangeAlone) {
  // A ray along the wall (incidence 90 deg): r = 5 m, so (5 * 0.01)^2.
  EXPECT_DOUBLE_EQ(laser_point_variance({0.0, 5.0}, {1.0, 0.0}, kRange, kBearing), 25.0 * kBearing * kBearing);
  EXPECT_DOUBLE_EQ(laser_point_variance({-5.0, 0.0}, {0.0, 1.0}, kRange, kBearing), 25.0 * kBearing * kBearing);
}

TEST(LaserNoise, FortyFiveDegreesIsHalfOfEach) {
  // A ray at 45 deg to the wall's normal: r^2 = 18 m^2, cos^2 = sin^2 = 1/2.
  const double expected = 0.5 * kRange * kRange + 0.5 * 18.0 * kBearing * kBearing;
  EXPECT_NEAR(laser_point_variance({3.0, 3.0}, {1.0, 0.0}, kRange, kBearing), expected, 1e-15 * expected);
  EXPECT_NEAR(laser_point_variance({-3.0, 3.0}, {0.0, -1.0}, kRange, kBearing), expected, 1e-15 * expected);
  // The ray along the normal (1, 1) / sqrt(2) instead: head-on.
  const Eigen::Vector2d n = Eigen::Vector2d(1.0, 1.0) / std::sqrt(2.0);
  EXPECT_NEAR(laser_point_variance({3.0, 3.0}, n, kRange, kBearing), kRange * kRange, 1e-15);
}

TEST(LaserNoise, ThirtyDegreesAndNoNoise) {
  // Incidence 30 deg at r = 2 m: cos^2 = 3/4, sin^2 = 1/4.
  const Eigen::Vector2d ray = 2.0 * Eigen::Vector2d(std::cos(deg_to_rad(30.0)), std::sin(deg_to_rad(30.0)));
  const double expected = 0.75 * kRange * kRange + 4.0 * 0.25 * kBearing * kBearing;
  EXPECT_NEAR(laser_point_variance(ray, {1.0, 0.0}, kRange, kBearing), expected, 1e-15);
  EXPECT_EQ(laser_point_variance(ray, {1.0, 0.0}, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(laser_point_variance({0.0, 0.0}, {1.0, 0.0}, kRange, kBearing), kRange * kRange);  // no ray: head-on
}

TEST(LaserNoise, MatchesSampledRangeAndBearingNoise) {
  // A wall x = 10 seen at bearing 35 deg: the returns' spread along its normal.
  std::mt19937 rng(7);
  std::normal_distribution<double> range_noise(0.0, kRange), bearing_noise(0.0, kBearing);
  const double bearing = deg_to_rad(35.0), r = 10.0 / std::cos(bearing);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double b = bearing + bearing_noise(rng), x = (r + range_noise(rng)) * std::cos(b);
    sum += x, sum2 += x * x;
  }
  const double sampled = sum2 / n - (sum / n) * (sum / n);
  const double model = laser_point_variance(r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing)), {1.0, 0.0}, kRange, kBearing);
  EXPECT_NEAR(sampled / model, 1.0, 0.02);
}

}  // namespace
}  // namespace umbra
