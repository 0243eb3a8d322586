// Whole drives: timing, ground truth, odometry and GPS consistency, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/drive.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

// A 200 m street with walls on both sides and a few trunks.
World street() {
  World w;
  w.name = "test";
  w.origin = {48.0, 11.0, 500.0};
  w.polygons.push_back({{{-20.0, 12.0}, {230.0, 12.0}}, false});
  w.polygons.push_back({{{-20.0, -12.0}, {230.0, -12.0}}, false});
  for (int i = 0; i < 10; ++i) w.circles.push_back({{10.0 + 20.0 * i, 8.0}, 0.3});
  FoliagePatch bush;
  bush.circle = {{100.0, -8.0}, 2.0};
  w.foliage.push_back(bush);
  return w;
}

DriveScenario scenario() {
  DriveScenario s;
  s.path.waypoints = {{0.0, 0.0}, {200.0, 0.0}};
  s.path.wave_amplitude_m = 2.0;
  s.path.wave_length_m = 60.0;
  s.speed_profile = {{0.0, 4.0}};
  s.laser_rate_hz = 2.0;
  s.start_time_s = 100.0;
  return s;
}

using test::bits;
bool identical(const SimulatedDrive& a, const SimulatedDrive& b) {
  if (a.drive.scans.size() != b.drive.scans.size() || a.drive.gps.size() != b.drive.gps.size()) return false;
  for (std::size_t i = 0; i < a.drive.scans.size(); ++i) {
    if (a.drive.scans[i].ranges_m != b.drive.scans[i].ranges_m) return false;
    if (bits(a.drive.odometry[i].pose.x) != bits(b.drive.odometry[i].pose.x)) return false;
  }
  for (std::size_t i = 0; i < a.drive.gps.size(); ++i)
    if (bits(a.drive.gps[i].latitude_deg) != bits(b.drive.gps[i].latitude_deg)) return false;
  return true;
}

TEST(Drive, TimingCountsAndGroundTruth) {
  const SimulatedDrive d = simulate_drive(street(), scenario(), 1);
  const double length = d.stats.path_length_m;
  EXPECT_GT(length, 200.0);
  EXPECT_LT(length, 210.0);
  // 4 m/s, 2 Hz: one scan at t = 0 and every 0.5 s while the path lasts.
  const std::size_t expected = static_cast<std::size_t>(std::floor(length / 4.0 * 2.0)) + 1;
  EXPECT_EQ(d.drive.scans.size(), expected);
  EXPECT_EQ(d.drive.odometry.size(), expected);
  EXPECT_EQ(d.ground_truth.size(), expected);
  EXPECT_EQ(d.stats.scans, expected);
  for (std::size_t i = 0; i < expected; ++i) {
    const double t = 100.0 + 0.5 * static_cast<double>(i);
    EXPECT_NEAR(d.drive.scans[i].timestamp_s, t, 1e-9);
    EXPECT_NEAR(d.drive.odometry[i].timestamp_s, t, 1e-9);
    EXPECT_NEAR(d.ground_truth[i].timestamp_s, t, 1e-9);
    EXPECT_TRUE(d.drive.scans[i].has_odometry_pose);
    EXPECT_LT(translation_distance(d.drive.scans[i].odometry_pose, d.drive.odometry[i].pose), 1e-12);
    EXPECT_EQ(d.drive.scans[i].size(), 361u);
  }
  // Ground truth moves 2 m per scan along the waved line.
  EXPECT_NEAR(translation_distance(d.ground_truth[10].pose, d.ground_truth[11].pose), 2.0, 0.05);
  EXPECT_LT(std::abs(d.ground_truth[25].pose.y), 2.0 + 1e-9);
  // Odometry starts at 0 0 0.
  EXPECT_LT(translation_distance(d.drive.odometry.front().pose, Pose2()), 1e-12);
  EXPECT_NEAR(d.stats.duration_s, 0.5 * static_cast<double>(expected - 1), 1e-9);
  EXPECT_GT(d.stats.beams.foliage_returns, 0u);
  EXPECT_EQ(d.stats.beams.beams, 361u * expected);
}

TEST(Drive, GpsWindowsForMappingAndLocalization) {
  DriveScenario map = scenario();
  map.gps_windows = {15.0, 15.0};
  const SimulatedDrive d = simulate_drive(street(), map, 1);
  ASSERT_FALSE(d.drive.gps.empty());
  // 1 Hz at 4 m/s: fixes at s = 0, 4, 8, 12 (entry) and in the last 15 m.
  std::size_t good = 0;
  for (std::size_t k = 0; k < d.drive.gps.size(); ++k) {
    const GpsFix& f = d.drive.gps[k];
    EXPECT_NEAR(f.timestamp_s, 100.0 + static_cast<double>(k), 1e-9);
    const double s = 4.0 * static_cast<double>(k);
    const bool open = s <= 15.0 || s >= d.stats.path_length_m - 15.0;
    EXPECT_EQ(f.quality, open ? 4 : 0) << "fix " << k << " at s = " << s;
    good += open;
  }
  EXPECT_EQ(d.stats.gps_good, good);
  EXPECT_EQ(d.stats.gps_blocked, d.drive.gps.size() - good);
  EXPECT_GE(good, 7u);

  DriveScenario loc = scenario();
  loc.gps_windows = {15.0, 0.0};
  loc.seed_stream = 1;
  const SimulatedDrive l = simulate_drive(street(), loc, 1);
  EXPECT_EQ(l.stats.gps_good, 4u);  // s = 0, 4, 8, 12
  EXPECT_EQ(l.drive.gps.back().quality, 0);
  // Good fixes sit near the truth, converted back with the world's origin.
  const geo::LocalFrame frame(street().origin);
  const GpsFix& first = d.drive.gps.front();
  const Eigen::Vector3d enu = frame.to_enu({first.latitude_deg, first.longitude_deg, first.altitude_m});
  EXPECT_LT(std::hypot(enu.x() - d.ground_truth.front().pose.x, enu.y() - d.ground_truth.front().pose.y), 0.15);
}

TEST(Drive, ZeroErrorsReproduceTheTruth) {
  DriveScenario s = scenario();
  s.laser.range_noise_m = 0.0;
  s.laser.angle_noise_deg = 0.0;
  s.odometry = OdometryConfig{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.05};
  s.mounting.laser_in_robot = Pose2(1.2, -0.3, 0.05);
  World w = street();
  w.foliage.clear();
  const SimulatedDrive d = simulate_drive(w, s, 1);
  const LaserSimulator laser(w, s.laser);
  for (std::size_t i = 0; i < d.ground_truth.size(); i += 7) {
    const Pose2& truth = d.ground_truth[i].pose;
    const Pose2 dead_reckoned = d.ground_truth.front().pose.compose(d.drive.odometry[i].pose);
    EXPECT_LT(translation_distance(dead_reckoned, truth), 1e-3) << "scan " << i;
    EXPECT_LT(heading_distance(dead_reckoned, truth), 1e-9) << "scan " << i;
    // Every range equals the exact cast from the mounted laser.
    const Pose2 laser_pose = truth.compose(s.mounting.laser_in_robot);
    const LaserScan& scan = d.drive.scans[i];
    EXPECT_LT(translation_distance(scan.laser_in_robot, s.mounting.laser_in_robot), 1e-12);
    for (std::size_t b = 0; b < scan.size(); b += 10) {
      const RayHit hit = laser.cast(laser_pose.translation(), laser_pose.heading + scan.beam_angle_rad(b));
      if (hit.hit) EXPECT_NEAR(scan.ranges_m[b], hit.range_m, 1e-4) << "scan " << i << " beam " << b;
      else EXPECT_GE(static_cast<double>(scan.ranges_m[b]), scan.max_range_m);
    }
  }
  EXPECT_LT(d.stats.dead_reckoning_end_error_m, 1e-3);
  EXPECT_LT(translation_distance(d.drive.mounting.laser_in_robot, s.mounting.laser_in_robot), 1e-12);
}

TEST(Drive, OdometryDriftsWithTheErrorModel) {
  DriveScenario s = scenario();
  s.odometry.scale_error = 0.02;
  s.odometry.turn_bias_rad_per_m = 0.0;
  const SimulatedDrive d = simulate_drive(street(), s, 1);
  // 2% of the distance driven, plus noise of ~1 cm / sqrt(m).
  EXPECT_NEAR(d.stats.odometry_distance_m, 1.02 * d.stats.path_length_m, 0.5);
  EXPECT_GT(d.stats.dead_reckoning_end_error_m, 2.0);
}

TEST(Drive, DeterministicForASeedDifferentAcrossSeedsAndDrives) {
  const World w = street();
  const SimulatedDrive a = simulate_drive(w, scenario(), 42);
  const SimulatedDrive b = simulate_drive(w, scenario(), 42);
  EXPECT_TRUE(identical(a, b));
  const SimulatedDrive c = simulate_drive(w, scenario(), 43);
  EXPECT_FALSE(identical(a, c));
  DriveScenario other = scenario();
  other.seed_stream = 1;
  EXPECT_FALSE(identical(a, simulate_drive(w, other, 42)));
  // Another seed changes the noise, not the truth.
  ASSERT_EQ(a.ground_truth.size(), c.ground_truth.size());
  EXPECT_LT(translation_distance(a.ground_truth.back().pose, c.ground_truth.back().pose), 1e-12);
  // Changing one noise source leaves the others' draws alone: no range noise, same
  // odometry and GPS.
  DriveScenario quiet = scenario();
  quiet.laser.range_noise_m = 0.0;
  const SimulatedDrive q = simulate_drive(w, quiet, 42);
  EXPECT_EQ(bits(q.drive.odometry.back().pose.x), bits(a.drive.odometry.back().pose.x));
  EXPECT_EQ(bits(q.drive.gps.front().latitude_deg), bits(a.drive.gps.front().latitude_deg));
}

TEST(Drive, RejectsBadScenarios) {
  DriveScenario s = scenario();
  s.laser_rate_hz = 0.0;
  EXPECT_THROW(simulate_drive(street(), s, 1), std::invalid_argument);
  s = scenario();
  s.path.waypoints = {{0.0, 0.0}};
  EXPECT_THROW(simulate_drive(street(), s, 1), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::sim
