// Moving objects: their motion, their shapes, exactly where and when the laser sees
// them, and that nothing else does (ground truth, odometry, GPS, the static cast).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/drive.hpp"
#include "sim/laser_model.hpp"
#include "sim/movers.hpp"
#include "sim/raycast.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

Mover walker(Eigen::Vector2d from, Eigen::Vector2d to, double speed_mps, double start_s, MoverRepeat repeat) {
  Mover m;
  m.shape = Mover::Shape::kCircle;
  m.radius_m = 0.3;
  m.path.waypoints = {from, to};
  m.speed_profile = {{0.0, speed_mps}};
  m.start_time_s = start_s;
  m.repeat = repeat;
  return m;
}

TEST(MoverTrack, OnceIsThereOnlyWhileOnItsPath) {
  const MoverTrack m(walker({0.0, 0.0}, {10.0, 0.0}, 1.0, 5.0, MoverRepeat::kOnce));
  EXPECT_FALSE(m.pose_at(4.9).has_value());
  ASSERT_TRUE(m.pose_at(5.0).has_value());
  EXPECT_LT(translation_distance(*m.pose_at(5.0), Pose2(0.0, 0.0, 0.0)), 1e-12);
  EXPECT_LT(translation_distance(*m.pose_at(10.0), Pose2(5.0, 0.0, 0.0)), 1e-9);
  EXPECT_LT(translation_distance(*m.pose_at(15.0), Pose2(10.0, 0.0, 0.0)), 1e-9);
  EXPECT_FALSE(m.pose_at(15.01).has_value());
  EXPECT_NEAR(m.reach_m(), 0.3, 1e-15);
}

TEST(MoverTrack, BackAndForthTurnsRoundAtTheEnds) {
  const MoverTrack m(walker({0.0, 0.0}, {10.0, 0.0}, 1.0, 5.0, MoverRepeat::kBackAndForth));
  // Out in 10 s, back in 10 s, heading east then west.
  const Pose2 back = *m.pose_at(20.0);
  EXPECT_NEAR(back.x, 5.0, 1e-9);
  EXPECT_NEAR(angle_diff(back.heading, kPi), 0.0, 1e-12);
  EXPECT_NEAR(m.pose_at(24.0)->x, 1.0, 1e-9);
  const Pose2 again = *m.pose_at(27.0);  // 22 s after the start: 2 m out on the second trip
  EXPECT_NEAR(again.x, 2.0, 1e-9);
  EXPECT_NEAR(angle_diff(again.heading, 0.0), 0.0, 1e-12);
  EXPECT_TRUE(m.pose_at(1e4).has_value());  // forever
  // A speed profile is retraced on the way back: slow near the start both ways.
  Mover ramp = walker({0.0, 0.0}, {10.0, 0.0}, 1.0, 0.0, MoverRepeat::kBackAndForth);
  ramp.speed_profile = {{0.0, 1.0}, {10.0, 2.0}};
  const MoverTrack r(ramp);
  const double one_way = 10.0 * std::log(2.0);  // v = 1 + s/10: t = 10 ln(v)
  EXPECT_NEAR(r.pose_at(one_way)->x, 10.0, 1e-9);
  EXPECT_NEAR(r.pose_at(2.0 * one_way - 1.0)->x, r.pose_at(1.0)->x, 1e-9);
}

TEST(MoverTrack, LoopGoesRoundAClosedPath) {
  Mover m = walker({0.0, 0.0}, {0.0, 0.0}, 2.0, 0.0, MoverRepeat::kLoop);
  m.path.waypoints = {{0.0, 0.0}, {20.0, 0.0}, {20.0, 10.0}, {0.0, 10.0}};
  m.path.closed = true;
  m.path.corner_radius_m = 2.0;
  const MoverTrack track(m);
  const double lap_s = (60.0 - 16.0 + 4.0 * kPi) / 2.0;  // sides minus the arcs' tangents, four quarter circles; 2 m/s
  for (double t : {0.0, 3.0, 11.7}) {
    const Pose2 a = *track.pose_at(t), b = *track.pose_at(t + lap_s / 2.0), c = *track.pose_at(t + 3.0 * lap_s);
    EXPECT_GT(translation_distance(a, b), 1.0) << t;  // half a lap away
    EXPECT_LT(translation_distance(a, c), 1e-6) << t;  // one more lap: the same place
    EXPECT_LT(heading_distance(a, c), 1e-6) << t;
  }
  // A loop on an open path, a bad size or more than one lap are rejected.
  Mover open = walker({0.0, 0.0}, {10.0, 0.0}, 1.0, 0.0, MoverRepeat::kLoop);
  EXPECT_THROW(MoverTrack{open}, std::invalid_argument);
  Mover flat = walker({0.0, 0.0}, {10.0, 0.0}, 1.0, 0.0, MoverRepeat::kOnce);
  flat.radius_m = 0.0;
  EXPECT_THROW(MoverTrack{flat}, std::invalid_argument);
  m.path.laps = 2.0;
  EXPECT_THROW(MoverTrack{m}, std::invalid_argument);
}

TEST(Movers, CarBoxFollowsItsHeading) {
  // A car centred at (10, 5) heading north: x in [9.1, 10.9], y in [2.75, 7.25].
  const std::vector<Segment> edges = box_edges(Pose2(10.0, 5.0, kPi / 2), 4.5, 1.8);
  ASSERT_EQ(edges.size(), 4u);
  MoverSnapshot car;
  car.segments = edges;
  EXPECT_NEAR(ray_snapshot_distance({0.0, 5.0}, {1.0, 0.0}, car), 9.1, 1e-12);
  EXPECT_NEAR(ray_snapshot_distance({10.0, -10.0}, {0.0, 1.0}, car), 12.75, 1e-12);
  EXPECT_NEAR(ray_snapshot_distance({20.0, 7.0}, {-1.0, 0.0}, car), 9.1, 1e-12);
  EXPECT_TRUE(std::isinf(ray_snapshot_distance({0.0, 8.0}, {1.0, 0.0}, car)));
  // Its track: the box turns with the path.
  Mover m;
  m.shape = Mover::Shape::kBox;
  m.path.waypoints = {{0.0, 0.0}, {0.0, 100.0}};
  m.speed_profile = {{0.0, 10.0}};
  const MoverTrack track(m);
  EXPECT_NEAR(track.reach_m(), 0.5 * std::hypot(4.5, 1.8), 1e-12);
  const MoverSnapshot at = snapshot_at({track}, 0.5, {0.0, 0.0}, 80.0);
  ASSERT_EQ(at.segments.size(), 4u);
  EXPECT_NEAR(ray_snapshot_distance({-10.0, 5.0}, {1.0, 0.0}, at), 9.1, 1e-9);
  // Out of reach of the beam's range: left out of the snapshot.
  EXPECT_TRUE(snapshot_at({track}, 0.5, {0.0, 200.0}, 80.0).empty());
  EXPECT_TRUE(snapshot_at({track}, -1.0, {0.0, 0.0}, 80.0).empty());  // not started
}

// A 20 x 10 m room; the laser at (-8, 0) looks east along y = 0.
World room_with_walker() {
  World w;
  w.polygons.push_back({{{-10.0, -5.0}, {10.0, -5.0}, {10.0, 5.0}, {-10.0, 5.0}}, true});
  // A pedestrian crosses the room at x = 2 northwards from t = 10 s at 1 m/s: its
  // centre is at (2, -4 + (t - 10)) until t = 18 s.
  w.movers.push_back(walker({2.0, -4.0}, {2.0, 4.0}, 1.0, 10.0, MoverRepeat::kOnce));
  return w;
}

LaserConfig noise_free() {
  LaserConfig c;
  c.range_noise_m = 0.0;
  c.angle_noise_deg = 0.0;
  return c;
}

TEST(Movers, ScansSeeThePedestrianExactlyWhenItIsThere) {
  const World w = room_with_walker();
  const LaserSimulator laser(w, noise_free());
  LaserNoise noise(1, 0);
  const Pose2 pose(-8.0, 0.0, 0.0);
  // Beam 180 (straight ahead) meets the east wall at 18 m unless the walker is within
  // 0.3 m of y = 0, i.e. for t in (13.7, 14.3): then 10 - sqrt(0.09 - y^2).
  for (double t : {9.0, 13.0, 13.6, 13.8, 14.0, 14.2, 14.4, 16.0, 19.0}) {
    const LaserScan scan = laser.scan(pose, t, noise);
    const double y = -4.0 + (t - 10.0);
    const bool hidden = t >= 10.0 && t <= 18.0 && std::abs(y) < 0.3;
    const double expected = hidden ? 10.0 - std::sqrt(0.09 - y * y) : 18.0;
    EXPECT_NEAR(scan.ranges_m[180], expected, 2e-5) << "t = " << t;
  }
  EXPECT_NEAR(laser.scan(pose, 14.0, noise).ranges_m[180], 9.7, 2e-5);
  // Every beam of a scan at t = 13 (walker at (2, -1)) against a hand-made reference:
  // the room's range or the circle's, whichever is nearer.
  ScanStats stats;
  const LaserScan scan = laser.scan(pose, 13.0, noise, &stats);
  std::size_t blocked = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector2d dir = direction_of(scan.beam_angle_rad(i));
    const double wall = cast_brute_force(world_segments(w), {}, pose.translation(), dir, 80.0).range_m;
    const double body = ray_circle_distance(pose.translation(), dir, Circle{{2.0, -1.0}, 0.3});
    blocked += body < wall;
    EXPECT_NEAR(scan.ranges_m[i], std::min(wall, body), 2e-5) << "beam " << i;
  }
  EXPECT_GT(blocked, 2u);
  EXPECT_EQ(stats.mover_returns, blocked);
  EXPECT_EQ(stats.surface_returns + stats.mover_returns, scan.size());
  // The static cast never sees it; cast_at does, at the right time only.
  EXPECT_NEAR(laser.cast(pose.translation(), 0.0).range_m, 18.0, 1e-12);
  const RayHit now = laser.cast_at(pose.translation(), 0.0, 14.0);
  EXPECT_EQ(now.surface, RayHit::Surface::kMover);
  EXPECT_NEAR(now.range_m, 9.7, 1e-12);
  EXPECT_EQ(laser.cast_at(pose.translation(), 0.0, 15.0).surface, RayHit::Surface::kSegment);
}

using test::bits;
// A street with walls, trunks and a bush; the vehicle drives east at 4 m/s.
World street(bool with_movers) {
  World w;
  w.origin = {48.0, 11.0, 500.0};
  w.polygons.push_back({{{-20.0, 12.0}, {230.0, 12.0}}, false});
  w.polygons.push_back({{{-20.0, -12.0}, {230.0, -12.0}}, false});
  for (int i = 0; i < 10; ++i) w.circles.push_back({{10.0 + 20.0 * i, 8.0}, 0.3});
  FoliagePatch bush;
  bush.circle = {{100.0, -8.0}, 2.0};
  bush.return_rate_per_m = 0.8;
  w.foliage.push_back(bush);
  if (with_movers) {
    // Oncoming car in the other lane, pedestrians on the sidewalk, one behind the bush.
    Mover car;
    car.shape = Mover::Shape::kBox;
    car.path.waypoints = {{250.0, 2.5}, {-50.0, 2.5}};
    car.speed_profile = {{0.0, 9.0}};
    car.start_time_s = 100.0;
    w.movers.push_back(car);
    w.movers.push_back(walker({20.0, -9.5}, {150.0, -9.5}, 1.3, 0.0, MoverRepeat::kBackAndForth));
    w.movers.push_back(walker({60.0, 10.0}, {140.0, 10.0}, 1.1, 50.0, MoverRepeat::kBackAndForth));
  }
  return w;
}

DriveScenario street_drive() {
  DriveScenario s;
  s.path.waypoints = {{0.0, 0.0}, {200.0, 0.0}};
  s.path.lateral_offset_m = -1.5;
  s.path.wave_amplitude_m = 1.0;
  s.path.wave_length_m = 60.0;
  s.speed_profile = {{0.0, 4.0}};
  s.laser_rate_hz = 2.0;
  return s;
}

TEST(Movers, NeverInTheGroundTruthOdometryOrGpsAndOnlyWhereTheyHide) {
  const SimulatedDrive still = simulate_drive(street(false), street_drive(), 5);
  const SimulatedDrive moving = simulate_drive(street(true), street_drive(), 5);
  ASSERT_EQ(still.ground_truth.size(), moving.ground_truth.size());
  for (std::size_t i = 0; i < still.ground_truth.size(); ++i) {
    ASSERT_EQ(bits(still.ground_truth[i].pose.x), bits(moving.ground_truth[i].pose.x));
    ASSERT_EQ(bits(still.ground_truth[i].pose.heading), bits(moving.ground_truth[i].pose.heading));
    ASSERT_EQ(bits(still.drive.odometry[i].pose.x), bits(moving.drive.odometry[i].pose.x));
  }
  ASSERT_EQ(still.drive.gps.size(), moving.drive.gps.size());
  for (std::size_t k = 0; k < still.drive.gps.size(); ++k)
    ASSERT_EQ(bits(still.drive.gps[k].latitude_deg), bits(moving.drive.gps[k].latitude_deg));
  // A beam differs exactly when it returned from a mover: every other beam (foliage
  // included) drew the same noise.
  std::uint64_t differ = 0;
  for (std::size_t i = 0; i < still.drive.scans.size(); ++i)
    for (std::size_t b = 0; b < still.drive.scans[i].size(); ++b)
      differ += bits(still.drive.scans[i].ranges_m[b]) != bits(moving.drive.scans[i].ranges_m[b]);
  EXPECT_GT(moving.stats.beams.mover_returns, 100u);
  EXPECT_EQ(differ, moving.stats.beams.mover_returns);
  EXPECT_EQ(still.stats.beams.mover_returns, 0u);
  EXPECT_EQ(moving.stats.beams.foliage_returns + moving.stats.beams.mover_returns + moving.stats.beams.surface_returns +
                moving.stats.beams.no_returns,
            moving.stats.beams.beams);
  // Deterministic for a seed.
  const SimulatedDrive again = simulate_drive(street(true), street_drive(), 5);
  for (std::size_t i = 0; i < again.drive.scans.size(); ++i)
    ASSERT_EQ(again.drive.scans[i].ranges_m, moving.drive.scans[i].ranges_m) << "scan " << i;
}

}  // namespace
}  // namespace umbra::sim
