// Path geometry (corners, waves, arc length) and the speed profile's exact timing.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/path.hpp"

namespace umbra::sim {
namespace {

TEST(Path, StraightLine) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {30.0, 40.0}};
  const Path path(spec);
  EXPECT_NEAR(path.length_m(), 50.0, 1e-9);
  const Pose2 p = path.pose_at(25.0);
  EXPECT_NEAR(p.x, 15.0, 1e-9);
  EXPECT_NEAR(p.y, 20.0, 1e-9);
  EXPECT_NEAR(angle_diff(p.heading, std::atan2(4.0, 3.0)), 0.0, 1e-12);
  EXPECT_NEAR(path.pose_at(-5.0).x, 0.0, 1e-12);    // clamped
  EXPECT_NEAR(path.pose_at(500.0).y, 40.0, 1e-9);  // clamped
}

TEST(Path, RightAngleCornerIsAnArc) {
  // (0,0) -> (100,0) -> (100,100) with a 10 m corner: 90 + pi*10/2 + 90 metres.
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}};
  spec.corner_radius_m = 10.0;
  const Path path(spec);
  EXPECT_NEAR(path.length_m(), 180.0 + 5.0 * kPi, 1e-6);
  // The middle of the arc: centre (90, 10), at 45 degrees from it towards (100, 0).
  const Pose2 mid = path.pose_at(90.0 + 2.5 * kPi);
  EXPECT_NEAR(mid.x, 90.0 + 10.0 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(mid.y, 10.0 - 10.0 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(angle_diff(mid.heading, kPi / 4), 0.0, 1e-6);
  const Pose2 after = path.pose_at(90.0 + 5.0 * kPi + 20.0);
  EXPECT_NEAR(after.x, 100.0, 1e-6);
  EXPECT_NEAR(after.y, 30.0, 1e-6);
  EXPECT_NEAR(angle_diff(after.heading, kPi / 2), 0.0, 1e-9);
}

TEST(Path, ConstantOffsetIsAParallelLane) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}};
  spec.corner_radius_m = 10.0;
  spec.lateral_offset_m = 2.0;  // left = inside of this left turn: arc radius 8
  const Path path(spec);
  EXPECT_NEAR(path.length_m(), 180.0 + 4.0 * kPi, 1e-5);
  EXPECT_NEAR(path.pose_at(10.0).y, 2.0, 1e-9);
  EXPECT_NEAR(path.pose_at(path.length_m()).x, 98.0, 1e-9);
}

TEST(Path, WaveFollowsTheSinusoid) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {400.0, 0.0}};
  spec.wave_amplitude_m = 3.0;
  spec.wave_length_m = 100.0;
  spec.wave_phase_rad = 0.0;
  const Path path(spec);
  // The arc length of y = 3 sin(2 pi x / 100) over 400 m: 4 periods of the
  // elliptic integral, computed here by brute force on a fine polyline.
  double len = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double x0 = i * 1e-3, x1 = (i + 1) * 1e-3;
    len += std::hypot(x1 - x0, 3.0 * (std::sin(2 * kPi * x1 / 100) - std::sin(2 * kPi * x0 / 100)));
  }
  EXPECT_NEAR(path.length_m(), len, 1e-3);
  for (double s : {0.0, 37.0, 123.4, 250.0, 399.0}) {
    const Pose2 p = path.pose_at(s);
    EXPECT_NEAR(p.y, 3.0 * std::sin(2 * kPi * p.x / 100.0), 1e-9) << s;
    const double slope = 3.0 * 2 * kPi / 100.0 * std::cos(2 * kPi * p.x / 100.0);
    EXPECT_NEAR(angle_diff(p.heading, std::atan(slope)), 0.0, 1e-9) << s;
  }
  // Consecutive samples are their arc-length distance apart (the chord of 0.5 m).
  EXPECT_NEAR(translation_distance(path.pose_at(100.0), path.pose_at(100.5)), 0.5, 1e-3);
}

TEST(Path, RejectsCornersThatDoNotFit) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}};
  spec.corner_radius_m = 20.0;
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec.corner_radius_m = 5.0;
  spec.lateral_offset_m = 6.0;  // past the arc's centre
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec.lateral_offset_m = 0.0;
  spec.waypoints = {{0.0, 0.0}, {10.0, 0.0}, {0.0, 0.0}};  // turns back
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec.waypoints = {{0.0, 0.0}};
  EXPECT_THROW(Path{spec}, std::invalid_argument);
}

TEST(SpeedProfile, ConstantAndLinearRamps) {
  const SpeedProfile constant({{0.0, 4.0}});
  EXPECT_NEAR(constant.time_at(100.0), 25.0, 1e-12);
  EXPECT_NEAR(constant.distance_at(10.0), 40.0, 1e-12);
  // v(s) = 2 + s/50 on [0, 100]: t(s) = 50 ln(v(s)/2); then 4 m/s.
  const SpeedProfile ramp({{0.0, 2.0}, {100.0, 4.0}});
  EXPECT_NEAR(ramp.speed_at(50.0), 3.0, 1e-12);
  EXPECT_NEAR(ramp.time_at(50.0), 50.0 * std::log(1.5), 1e-9);
  EXPECT_NEAR(ramp.time_at(100.0), 50.0 * std::log(2.0), 1e-9);
  EXPECT_NEAR(ramp.time_at(140.0), 50.0 * std::log(2.0) + 10.0, 1e-9);
  for (double s : {0.0, 1.0, 33.0, 99.9, 100.0, 250.0}) EXPECT_NEAR(ramp.distance_at(ramp.time_at(s)), s, 1e-9);
  // A knot after 0 holds its speed from 0.
  const SpeedProfile late({{10.0, 5.0}});
  EXPECT_NEAR(late.time_at(20.0), 4.0, 1e-12);
  EXPECT_THROW(SpeedProfile({}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({{0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile({{10.0, 1.0}, {5.0, 2.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace umbra::sim
