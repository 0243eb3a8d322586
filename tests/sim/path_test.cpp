// Path geometry (corners, waves, arc length, closed loops) and the speed profile's exact
// timing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

PathSpec square_loop(double radius) {
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}};
  spec.corner_radius_m = radius;
  spec.closed = true;
  return spec;
}

TEST(ClosedPath, SquareLoopLengthStartAndCorners) {
  // Four 80 m sides between the arcs and four quarter circles of 10 m.
  const Path path(square_loop(10.0));
  EXPECT_TRUE(path.closed());
  EXPECT_NEAR(path.length_m(), 320.0 + 20.0 * kPi, 1e-6);
  EXPECT_NEAR(path.lap_base_length_m(), 320.0 + 20.0 * kPi, 1e-9);
  // Waypoint 0 is a left turn from south to east: the loop starts (and ends) in the
  // middle of its arc, centre (10, 10), heading -45 degrees.
  const double c = 10.0 - 10.0 * std::sqrt(0.5);
  for (double s : {0.0, path.length_m()}) {
    const Pose2 p = path.pose_at(s);
    EXPECT_NEAR(p.x, c, 1e-6) << s;
    EXPECT_NEAR(p.y, c, 1e-6) << s;
    EXPECT_NEAR(angle_diff(p.heading, -kPi / 4), 0.0, 1e-6) << s;
  }
  // The rest of that arc, then the south side.
  const Pose2 side = path.pose_at(2.5 * kPi + 40.0);
  EXPECT_NEAR(side.x, 50.0, 1e-6);
  EXPECT_NEAR(side.y, 0.0, 1e-9);
  EXPECT_NEAR(angle_diff(side.heading, 0.0), 0.0, 1e-9);
  // The middle of the corner at (100, 100): centre (90, 90).
  const Pose2 ne = path.pose_at(2.5 * kPi + 80.0 + 5.0 * kPi + 80.0 + 2.5 * kPi);
  EXPECT_NEAR(ne.x, 90.0 + 10.0 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(ne.y, 90.0 + 10.0 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(angle_diff(ne.heading, 3.0 * kPi / 4), 0.0, 1e-6);
  // Repeating the first waypoint at the end makes no difference.
  PathSpec repeated = square_loop(10.0);
  repeated.waypoints.push_back({0.0, 0.0});
  EXPECT_NEAR(Path(repeated).length_m(), path.length_m(), 1e-9);
}

TEST(ClosedPath, StraightThroughWaypointZeroStartsThere) {
  // Waypoint 0 in the middle of the south side: no turn there.
  PathSpec spec;
  spec.waypoints = {{50.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}, {0.0, 0.0}};
  spec.corner_radius_m = 10.0;
  spec.closed = true;
  const Path path(spec);
  EXPECT_NEAR(path.length_m(), 320.0 + 20.0 * kPi, 1e-6);
  EXPECT_LT(translation_distance(path.pose_at(0.0), Pose2(50.0, 0.0, 0.0)), 1e-9);
  EXPECT_LT(translation_distance(path.pose_at(path.length_m()), Pose2(50.0, 0.0, 0.0)), 1e-6);
  EXPECT_NEAR(path.pose_at(30.0).x, 80.0, 1e-9);
}

TEST(ClosedPath, LapsRepeatTheLoop) {
  PathSpec spec = square_loop(10.0);
  spec.lateral_offset_m = -2.0;  // outside of the left turns: arcs of 12 m
  const double lap = Path(spec).length_m();
  EXPECT_NEAR(lap, 320.0 + 24.0 * kPi, 1e-5);
  spec.laps = 2.5;
  const Path path(spec);
  EXPECT_NEAR(path.length_m(), 2.5 * lap, 1e-5);
  EXPECT_NEAR(path.base_length_m(), 2.5 * path.lap_base_length_m(), 1e-9);
  for (double s : {0.0, 17.0, 150.0, 190.0}) {  // s + 2 laps inside the 2.5
    const Pose2 a = path.pose_at(s), b = path.pose_at(s + lap), c = path.pose_at(s + 2.0 * lap);
    EXPECT_LT(translation_distance(a, b), 1e-6) << s;
    EXPECT_LT(translation_distance(a, c), 1e-6) << s;
    EXPECT_LT(heading_distance(a, c), 1e-9) << s;
  }
}

TEST(ClosedPath, PositionAndHeadingContinuousAcrossTheSeam) {
  // An irregular loop with a wave that does not fit a whole number of times into a
  // lap, driven 2.3 times: the wave runs on across the seams.
  PathSpec spec;
  spec.waypoints = {{0.0, 0.0}, {140.0, 0.0}, {160.0, 60.0}, {90.0, 110.0}, {0.0, 90.0}};
  spec.corner_radius_m = 20.0;
  spec.closed = true;
  spec.laps = 2.3;
  spec.lateral_offset_m = -1.5;
  spec.wave_amplitude_m = 1.0;
  spec.wave_length_m = 37.0;
  const Path path(spec);
  // Brute force: every 5 cm the robot moves 5 cm, and without the wave it turns no
  // more than its arcs allow (20 m corners, 1.5 m to their outside: 21.5 m): no
  // corner anywhere, the start included. (With a wave the offset curve kinks slightly
  // where an arc meets a line, by about A k kappa d; the seams are in the middle of an
  // arc, where it does not.)
  const double step = 0.05;
  auto worst = [&](const Path& p, double* gap, double* turn) {
    Pose2 prev = p.pose_at(0.0);
    *gap = *turn = 0.0;
    for (int k = 1; k * step <= p.length_m(); ++k) {
      const Pose2 q = p.pose_at(k * step);
      *gap = std::max(*gap, std::abs(translation_distance(prev, q) - step));
      *turn = std::max(*turn, heading_distance(prev, q));
      prev = q;
    }
  };
  double gap = 0.0, turn = 0.0;
  worst(path, &gap, &turn);
  EXPECT_LT(gap, 2e-4);
  PathSpec flat = spec;
  flat.wave_amplitude_m = 0.0;
  worst(Path(flat), &gap, &turn);
  EXPECT_LT(gap, 2e-4);
  EXPECT_LT(turn, step / 21.5 + 1e-6);
  EXPECT_GT(turn, step / 21.5 - 1e-4);  // it does turn, on the arcs
  // At each seam, approached from both sides: 0.2 mm apart, the same heading.
  const std::vector<double> seams = path.lap_starts_m();
  ASSERT_EQ(seams.size(), 3u);  // laps 0, 1, 2 start inside 2.3 laps
  EXPECT_NEAR(seams[0], 0.0, 1e-12);
  for (std::size_t k = 1; k < seams.size(); ++k) {
    const Pose2 before = path.pose_at(seams[k] - 1e-4), after = path.pose_at(seams[k] + 1e-4);
    EXPECT_NEAR(translation_distance(before, after), 2e-4, 1e-6) << k;
    EXPECT_LT(heading_distance(before, after), 1e-5) << k;
  }
  // The first lap of the 2.3 is a one-lap loop on its own.
  PathSpec once = spec;
  once.laps = 1.0;
  EXPECT_NEAR(Path(once).length_m(), seams[1], 1e-6);
}

TEST(ClosedPath, Rejects) {
  PathSpec spec = square_loop(10.0);
  spec.waypoints = {{0.0, 0.0}, {10.0, 0.0}, {0.0, 0.0}};  // two distinct points
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec = square_loop(60.0);  // 60 + 60 m of tangents on 100 m sides
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec = square_loop(10.0);
  spec.laps = 0.0;
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec.closed = false;
  spec.laps = 2.0;  // laps on an open path
  EXPECT_THROW(Path{spec}, std::invalid_argument);
  spec = square_loop(10.0);
  spec.waypoints = {{0.0, 0.0}, {50.0, 0.0}, {100.0, 0.0}};  // turns back at both ends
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
