// The odometry model (eq. (5)): exact dead reckoning without errors, the scale error
// and turn bias as configured, noise variance growing with distance.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/odometry_model.hpp"
#include "sim/path.hpp"

namespace umbra::sim {
namespace {

OdometryConfig perfect() {
  OdometryConfig c;
  c.scale_error = 0.0;
  c.turn_bias_rad_per_m = 0.0;
  c.ds_variance_m2_per_m = c.ds_variance_m2_per_rad = 0.0;
  c.dr_variance_rad2_per_m = c.dr_variance_rad2_per_rad = 0.0;
  return c;
}

// Drives the odometer along the path in steps of `step` and returns the dead-reckoned
// pose mapped into the map frame by the start pose.
Pose2 dead_reckon(const Path& path, const OdometryConfig& c, double step, std::uint64_t seed = 1) {
  Odometer odo(c, NoiseStream(seed, 0, NoiseSource::kOdometry), path.pose_at(0.0));
  const int n = static_cast<int>(std::ceil(path.length_m() / step));
  for (int i = 1; i <= n; ++i) odo.move_to(path.pose_at(path.length_m() * i / n));
  return path.pose_at(0.0).compose(odo.pose());
}

TEST(Odometry, Eq5IsExactOnACircle) {
  // Constant curvature: the chord of each step points along r + dr/2, so eq. (5)
  // reproduces the arc exactly even with coarse steps.
  const double radius = 20.0, dtheta = 0.3;
  Pose2 pose(radius, 0.0, kPi / 2);  // on the circle about the origin, heading along it
  for (int i = 0; i < 21; ++i) pose = apply_increment(pose, {2.0 * radius * std::sin(dtheta / 2), dtheta});
  const double theta = 21 * dtheta;
  EXPECT_NEAR(pose.x, radius * std::cos(theta), 1e-9);
  EXPECT_NEAR(pose.y, radius * std::sin(theta), 1e-9);
  EXPECT_NEAR(angle_diff(pose.heading, theta + kPi / 2), 0.0, 1e-12);
}

TEST(Odometry, TrueIncrementInvertsEq5) {
  const Pose2 a(3.0, -2.0, 0.4);
  const Pose2 b = apply_increment(a, {1.7, -0.2});
  const OdometryIncrement inc = true_increment(a, b);
  EXPECT_NEAR(inc.ds_m, 1.7, 1e-12);
  EXPECT_NEAR(inc.dr_rad, -0.2, 1e-12);
  const OdometryIncrement back = true_increment(b, apply_increment(b, {-0.5, 0.1}));
  EXPECT_NEAR(back.ds_m, -0.5, 1e-12);  // reversing
}

TEST(Odometry, ZeroErrorDeadReckoningEqualsTruth) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {300.0, 0.0}, {300.0, 200.0}, {-50.0, 200.0}};
  spec.corner_radius_m = 25.0;
  spec.wave_amplitude_m = 3.0;
  spec.wave_length_m = 80.0;
  const Path path(spec);
  const Pose2 dr = dead_reckon(path, perfect(), 0.05);
  const Pose2 truth = path.pose_at(path.length_m());
  // Only eq. (5)'s midpoint approximation on the wave remains: far below a millimetre.
  EXPECT_LT(translation_distance(dr, truth), 1e-3);
  EXPECT_LT(heading_distance(dr, truth), 1e-9);
}

TEST(Odometry, ScaleErrorStretchesTheDistance) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {0.0, 200.0}};
  const Path path(spec);
  OdometryConfig c = perfect();
  c.scale_error = 0.02;
  Odometer odo(c, NoiseStream(1, 0, NoiseSource::kOdometry), path.pose_at(0.0));
  for (int i = 1; i <= 4000; ++i) odo.move_to(path.pose_at(0.05 * i));
  EXPECT_NEAR(odo.distance_m(), 204.0, 1e-9);
  EXPECT_NEAR(odo.pose().x, 204.0, 1e-9);  // odometer frame: x along the start heading
  EXPECT_NEAR(odo.pose().y, 0.0, 1e-9);
}

TEST(Odometry, TurnBiasTurnsAStraightLineIntoAnArc) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {100.0, 0.0}};
  const Path path(spec);
  OdometryConfig c = perfect();
  c.turn_bias_rad_per_m = 1e-3;
  Odometer odo(c, NoiseStream(1, 0, NoiseSource::kOdometry), path.pose_at(0.0));
  for (int i = 1; i <= 2000; ++i) odo.move_to(path.pose_at(0.05 * i));
  // After 100 m: heading 0.1 rad; position on the arc of radius 1000 m.
  EXPECT_NEAR(odo.pose().heading, 0.1, 1e-12);
  EXPECT_NEAR(odo.pose().x, 1000.0 * std::sin(0.1), 1e-6);
  EXPECT_NEAR(odo.pose().y, 1000.0 * (1.0 - std::cos(0.1)), 1e-6);
}

TEST(Odometry, NoiseVarianceGrowsWithDistanceNotWithStepCount) {
  // Straight 100 m: var(ds) per metre 1e-4 -> var(length) = 1e-2; the same with 10x
  // finer steps. The heading noise 1e-6 rad^2/m gives var(heading) = 1e-4.
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {100.0, 0.0}};
  const Path path(spec);
  OdometryConfig c = perfect();
  c.ds_variance_m2_per_m = 1e-4;
  c.dr_variance_rad2_per_m = 1e-6;
  for (double step : {0.5, 0.05}) {
    double s2 = 0.0, h2 = 0.0;
    const int runs = 400;
    for (int r = 0; r < runs; ++r) {
      Odometer odo(c, NoiseStream(100 + static_cast<std::uint64_t>(r), 0, NoiseSource::kOdometry), path.pose_at(0.0));
      const int n = static_cast<int>(std::lround(100.0 / step));
      for (int i = 1; i <= n; ++i) odo.move_to(path.pose_at(step * i));
      s2 += (odo.distance_m() - 100.0) * (odo.distance_m() - 100.0);
      h2 += odo.pose().heading * odo.pose().heading;
    }
    // 400 runs: the sample variance is within ~7% (1 sigma) of the truth.
    EXPECT_NEAR(s2 / runs, 1e-2, 0.3e-2) << "step " << step;
    EXPECT_NEAR(h2 / runs, 1e-4, 0.3e-4) << "step " << step;
  }
}

}  // namespace
}  // namespace umbra::sim
