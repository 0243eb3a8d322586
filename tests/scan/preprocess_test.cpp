#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::scan {
namespace {

using umbra::testing::LaserSpec;
using umbra::testing::make_scan;
using umbra::testing::room_world;

TEST(Preprocess, CleanRoomKeepsNearlyEveryPointWithCorrectNormals) {
  const auto world = room_world();
  LaserSpec spec;
  spec.range_noise_m = 0.01;
  const LaserScan scan = make_scan(world, Pose2(0, 0, 0.3), spec, 7);
  const PreprocessResult r = preprocess(scan, SensorMounting{}, PreprocessConfig{});
  EXPECT_GT(r.points.size(), 300u);
  EXPECT_EQ(r.clusters_foliage, 0u);
  ASSERT_EQ(r.points.points.size(), r.points.normals.size());
  // Points on the south wall y = -4 (robot frame rotated by 0.3) have normals facing north.
  const Pose2 robot(0, 0, 0.3);
  int checked = 0;
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const Eigen::Vector2d pw = robot.transform(r.points.points[k]);
    if (std::abs(pw.y() + 4.0) < 0.03 && pw.x() > -5 && pw.x() < 2.5) {
      const Eigen::Vector2d nw = robot.rotate(r.points.normals[k]);
      EXPECT_GT(nw.y(), 0.98);
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

// The room seen from its centre, a 40-beam sector replaced by a bush: returns scattered 1 m
// in depth around 3 m.
LaserScan scan_with_bush() {
  auto world = room_world();
  LaserSpec spec;
  spec.range_noise_m = 0.01;
  LaserScan scan = make_scan(world, Pose2(), spec, 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> depth(2.5, 3.5);
  for (int i = 150; i < 190; ++i) scan.ranges_m[static_cast<std::size_t>(i)] = static_cast<float>(depth(rng));
  return scan;
}

TEST(Preprocess, FoliageClustersAreRemoved) {
  const LaserScan scan = scan_with_bush();
  const PreprocessResult r = preprocess(scan, SensorMounting{}, PreprocessConfig{});
  // Almost all of the bush goes (a short run of beams whose random depths happen to
  // agree can survive, as it would on a real bush); the wall behind it does not.
  int kept_in_bush = 0;
  for (const auto& p : r.points.points) {
    const double a = std::atan2(p.y(), p.x());
    kept_in_bush += a > deg_to_rad(-90 + 150 * 0.5) && a < deg_to_rad(-90 + 189 * 0.5) && p.norm() < 3.6;
  }
  EXPECT_LE(kept_in_bush, 6) << "of 40 bush returns";
  EXPECT_GT(r.points_foliage + r.clusters_small + r.points_poor_fit, 20u);

  PreprocessConfig off;
  off.foliage.enabled = false;
  const PreprocessResult unfiltered = preprocess(scan, SensorMounting{}, off);
  EXPECT_EQ(unfiltered.points_foliage, 0u);
  EXPECT_GE(unfiltered.points.size(), r.points.size() + r.points_foliage - r.points_foliage / 4);
}

// keep_returns: every return but the foliage clusters' (the bush), the kept points among them.
TEST(Preprocess, ReturnsKeepAllButFoliage) {
  const LaserScan scan = scan_with_bush();
  const PreprocessResult plain = preprocess(scan, SensorMounting{}, PreprocessConfig{});
  EXPECT_TRUE(plain.returns.empty());
  PreprocessConfig config;
  config.keep_returns = true;
  const PreprocessResult r = preprocess(scan, SensorMounting{}, config);
  EXPECT_EQ(r.points.size(), plain.points.size());
  const std::size_t valid = scan.size() - r.invalid_beams - r.no_return_beams;
  EXPECT_EQ(r.returns.size(), valid - r.points_foliage);
  EXPECT_GT(r.returns.size(), r.points.size());
  std::size_t found = 0;
  for (const auto& p : r.points.points)
    found += std::any_of(r.returns.begin(), r.returns.end(), [&](const Eigen::Vector2d& q) { return (p - q).norm() < 1e-12; });
  EXPECT_EQ(found, r.points.size());
}

// A 181-beam, 1 deg laser in a 12 m wide hall: the walls are seen up to 60 m away at
// incidences beyond 80 deg, where the range's own second difference over a flat wall,
// r (1 + 2 tan^2 psi) dphi^2, reaches decimetres. The walls are straight: nothing there
// is foliage, whatever the incidence.
TEST(Preprocess, GrazingWallsOfACoarseLaserAreNotFoliage) {
  umbra::testing::World hall;
  hall.segments.push_back({{-60, -6}, {60, -6}});
  hall.segments.push_back({{-60, 6}, {60, 6}});
  LaserSpec spec;
  spec.beams = 181;
  spec.range_noise_m = 0.01;
  const LaserScan scan = make_scan(hall, Pose2(0, 0, 0.0), spec, 5);
  const PreprocessResult r = preprocess(scan, SensorMounting{}, PreprocessConfig{});
  EXPECT_EQ(r.points_foliage, 0u);
  EXPECT_GT(r.points.size(), 120u) << "of 181 beams";
}

TEST(Preprocess, FoliageShapeRules) {
  FoliageConfig c;
  // {roughness, jitter across the surface, expected jitter, major spread, minor spread}
  EXPECT_TRUE(is_foliage({0.2, 0.01, 0.03, 0.5, 0.4}, c));     // rough
  EXPECT_TRUE(is_foliage({0.2, 0.25, 0.03, 0.6, 0.1}, c));     // rough, and points jump across it from beam to beam
  EXPECT_FALSE(is_foliage({0.02, 0.25, 0.03, 0.1, 0.07}, c));  // jumps between smooth facets: clutter, not leaves
  EXPECT_FALSE(is_foliage({0.1, 0.1, 0.03, 0.6, 0.1}, c));     // rough at a 1 deg laser's point spacing: clutter
  EXPECT_FALSE(is_foliage({0.01, 0.01, 0.03, 2.0, 0.01}, c));  // a wall
  EXPECT_FALSE(is_foliage({0.05, 0.3, 0.2, 3.0, 0.05}, c));    // a far wall at grazing incidence: noisy, expected
  EXPECT_FALSE(is_foliage({0.01, 0.01, 0.03, 1.0, 0.6}, c));   // a clean corner: blob-shaped but smooth
  EXPECT_TRUE(is_foliage({0.04, 0.02, 0.03, 0.5, 0.4}, c));    // a scattered blob
  // Either rule alone, and a limit that grows with the point spacing.
  FoliageConfig either = c;
  either.require_both = false;
  EXPECT_TRUE(is_foliage({0.2, 0.01, 0.03, 2.0, 0.05}, either));
  either.spacing_ratio = 1.0;
  EXPECT_FALSE(is_foliage({0.2, 0.01, 0.03, 2.0, 0.05, 0.3}, either));  // 0.3 m between points
  EXPECT_TRUE(is_foliage({0.2, 0.01, 0.03, 2.0, 0.05, 0.1}, either));
  c.enabled = false;
  EXPECT_FALSE(is_foliage({0.2, 0.2, 0.03, 0.5, 0.4}, c));
}

TEST(Preprocess, MountingMovesPointsIntoTheRobotFrame) {
  const auto world = room_world();
  SensorMounting m;
  m.laser_in_robot = Pose2(0.5, 0.1, 0.2);
  // Laser pose in the world = robot (+) mounting; cast from there.
  const Pose2 robot(1.0, 0.5, -0.4);
  const LaserScan scan = make_scan(world, robot * m.laser_in_robot);
  const PreprocessResult r = preprocess(scan, m, PreprocessConfig{});
  ASSERT_GT(r.points.size(), 100u);
  for (std::size_t k = 0; k < r.points.size(); k += 17) {
    const Eigen::Vector2d pw = robot.transform(r.points.points[k]);
    double best = 1e9;
    for (const auto& s : world.segments) {
      const Eigen::Vector2d e = s.b - s.a;
      const double u = std::clamp((pw - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (s.a + u * e - pw).norm());
    }
    for (const auto& c : world.circles) best = std::min(best, std::abs((pw - c.c).norm() - c.r));
    EXPECT_LT(best, 1e-4);
  }
}

TEST(Preprocess, InvalidRangesAreCountedNotUsed) {
  LaserScan scan = make_scan(room_world(), Pose2());
  scan.ranges_m[10] = std::numeric_limits<float>::quiet_NaN();
  scan.ranges_m[11] = -1.0f;
  scan.ranges_m[12] = std::numeric_limits<float>::infinity();
  const PreprocessResult r = preprocess(scan, SensorMounting{}, PreprocessConfig{});
  EXPECT_EQ(r.invalid_beams, 3u);
  for (const auto& p : r.points.points) EXPECT_TRUE(p.allFinite());
}

}  // namespace
}  // namespace umbra::scan
