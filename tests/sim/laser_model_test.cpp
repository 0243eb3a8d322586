// Beam geometry, noise-free scans against the analytic room, mounting, noise statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/laser_model.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

using test::box_world;

// Range from the centre of the 10 x 6 room along a map-frame angle.
double box_range(double a) {
  const double rx = std::abs(std::cos(a)) > 1e-15 ? 5.0 / std::abs(std::cos(a)) : 1e300;
  const double ry = std::abs(std::sin(a)) > 1e-15 ? 3.0 / std::abs(std::sin(a)) : 1e300;
  return std::min(rx, ry);
}

LaserConfig noise_free() {
  LaserConfig c;
  c.range_noise_m = 0.0;
  c.angle_noise_deg = 0.0;
  return c;
}

TEST(BeamGeometry, SickLms291Defaults) {
  const BeamGeometry g = beam_geometry(LaserConfig{});
  EXPECT_EQ(g.count, 361u);
  EXPECT_NEAR(g.angle_min_rad, -kPi / 2, 1e-15);
  EXPECT_NEAR(g.angle_increment_rad, deg_to_rad(0.5), 1e-15);
  EXPECT_NEAR(g.angle_min_rad + 360 * g.angle_increment_rad, kPi / 2, 1e-12);
}

TEST(BeamGeometry, OtherFieldsOfViewAndRejects) {
  LaserConfig c;
  c.fov_deg = 180.0, c.resolution_deg = 1.0;
  EXPECT_EQ(beam_geometry(c).count, 181u);
  c.fov_deg = 360.0, c.resolution_deg = 0.5;
  EXPECT_EQ(beam_geometry(c).count, 720u);  // a full circle does not repeat its first beam
  EXPECT_NEAR(beam_geometry(c).angle_min_rad, -kPi, 1e-15);
  c.fov_deg = 100.0, c.resolution_deg = 0.3;
  EXPECT_THROW(beam_geometry(c), std::invalid_argument);
  c.fov_deg = 100.0, c.resolution_deg = 0.0;
  EXPECT_THROW(beam_geometry(c), std::invalid_argument);
}

TEST(LaserSimulator, NoiseFreeScanMatchesTheRoom) {
  const LaserSimulator laser(box_world(), noise_free());
  LaserNoise noise(1, 0);
  ScanStats stats;
  const LaserScan scan = laser.scan(Pose2(0.0, 0.0, 0.3), 12.5, noise, &stats);
  ASSERT_EQ(scan.size(), 361u);
  EXPECT_NEAR(scan.timestamp_s, 12.5, 1e-12);
  EXPECT_NEAR(scan.max_range_m, 80.0, 1e-12);
  for (std::size_t i = 0; i < scan.size(); ++i)
    EXPECT_NEAR(scan.ranges_m[i], box_range(0.3 + scan.beam_angle_rad(i)), 2e-5) << "beam " << i;  // float storage
  // The beam straight ahead (i = 180) and the side beams.
  EXPECT_NEAR(scan.ranges_m[180], box_range(0.3), 2e-5);
  EXPECT_EQ(stats.beams, 361u);
  EXPECT_EQ(stats.surface_returns, 361u);
  EXPECT_EQ(stats.no_returns, 0u);
}

TEST(LaserSimulator, NoReturnIsWrittenPastMaxRange) {
  World w;
  w.polygons.push_back({{{10.0, -100.0}, {10.0, 100.0}}, false});  // one wall 10 m ahead
  LaserConfig c = noise_free();
  c.max_range_m = 20.5;
  const LaserSimulator laser(w, c);
  LaserNoise noise(1, 0);
  ScanStats stats;
  const LaserScan scan = laser.scan(Pose2(0.0, 0.0, 0.0), 0.0, noise, &stats);
  EXPECT_NEAR(scan.ranges_m[180], 10.0, 1e-5);
  // At 70 degrees the wall is 10 / cos(70 deg) = 29.2 m away: beyond 20.5 m.
  const std::size_t i70 = 180 + 140;
  EXPECT_NEAR(scan.ranges_m[i70], 20.5 + c.no_return_margin_m, 1e-5);
  EXPECT_GE(static_cast<double>(scan.ranges_m[i70]), scan.max_range_m);
  // Behind the laser (the right end, -90 degrees) the wall is never hit.
  EXPECT_GE(static_cast<double>(scan.ranges_m[0]), scan.max_range_m);
  // Beams within acos(10/20.5) = 60.8 degrees of the axis return: up to 60.5 degrees,
  // 2 * 121 + 1 of them.
  EXPECT_EQ(stats.surface_returns, 243u);
  EXPECT_EQ(stats.no_returns, 118u);
}

TEST(LaserSimulator, MountingOffsetMovesTheRayOrigin) {
  const LaserSimulator laser(box_world(), noise_free());
  LaserNoise noise(1, 0);
  // Robot at (-1, -0.5) heading 0, laser mounted 1 m forward and 0.5 m left: the laser
  // sits at the room's centre. A yaw of 90 degrees turns its beams.
  const Pose2 robot(-1.0, -0.5, 0.0), mounting(1.0, 0.5, kPi / 2);
  const LaserScan scan = laser.scan(robot.compose(mounting), 0.0, noise);
  EXPECT_NEAR(scan.ranges_m[180], 3.0, 1e-5);  // the laser's x axis points north: 3 m
  EXPECT_NEAR(scan.ranges_m[0], 5.0, 1e-5);    // its right points east: 5 m
}

TEST(LaserSimulator, RangeNoiseHasTheConfiguredSigma) {
  World w;
  w.polygons.push_back({{{-50.0, 10.0}, {50.0, 10.0}}, false});
  LaserConfig c;
  c.angle_noise_deg = 0.0;
  c.range_noise_m = 0.04;
  const LaserSimulator laser(w, c);
  LaserNoise noise(7, 0);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 40; ++k) {
    const LaserScan scan = laser.scan(Pose2(0.0, 0.0, kPi / 2), k, noise);
    for (std::size_t i = 150; i <= 210; ++i) {  // +-15 degrees around the normal
      const double e = static_cast<double>(scan.ranges_m[i]) - 10.0 / std::cos(scan.beam_angle_rad(i));
      sum += e, sum2 += e * e, ++n;
    }
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.04 / std::sqrt(n));
  EXPECT_NEAR(sigma, 0.04, 0.004);  // n = 2440: the sample sigma is within ~2% at 1 sigma
}

TEST(LaserSimulator, AngleNoiseShiftsWhereTheBeamLands) {
  // On a wall at 45 degrees incidence an angular error changes the range; with zero
  // range noise the spread comes from the angle alone: dr ~ r tan(45) dtheta.
  World w;
  w.polygons.push_back({{{10.0, -100.0}, {10.0, 100.0}}, false});
  LaserConfig c;
  c.range_noise_m = 0.0;
  c.angle_noise_deg = 0.2;
  const LaserSimulator laser(w, c);
  LaserNoise noise(3, 0);
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    const LaserScan scan = laser.scan(Pose2(0.0, 0.0, 0.0), k, noise);
    const std::size_t i45 = 180 + 90;
    const double expected = 10.0 / std::cos(kPi / 4);
    const double e = static_cast<double>(scan.ranges_m[i45]) - expected;
    sum2 += e * e, ++n;
  }
  const double predicted = 10.0 * std::tan(kPi / 4) / std::cos(kPi / 4) * deg_to_rad(0.2);  // d r / d theta
  EXPECT_NEAR(std::sqrt(sum2 / n), predicted, 0.15 * predicted);
}

}  // namespace
}  // namespace umbra::sim
