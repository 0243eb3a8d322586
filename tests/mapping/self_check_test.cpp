// The map self-check on synthetic worlds with exact answers: a map from the exact poses
// reads ok, the same map bent by a heading drift reads suspect for its revisits, a map
// shifted off its GPS fixes reads suspect for them, a corridor reads suspect for its
// degenerate registrations, a map unsure of a frame for its uncertainty, and the GPS
// residuals of exact poses are zero.
#include <gtest/gtest.h>

#include <random>

#include "mapping/self_check.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::mapping {
namespace {

using umbra::testing::World;

/// The poses with `degrees` of heading drift spread evenly over the drive (each step
/// kept in the robot frame and turned a little more), as tools/scripts/bend_trajectory.py.
std::vector<Pose2> bend(const std::vector<Pose2>& poses, double degrees) {
  std::vector<Pose2> out = {poses.front()};
  const double per_step = deg_to_rad(degrees) / static_cast<double>(poses.size() - 1);
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const Pose2 step = poses[k - 1].between(poses[k]);
    out.push_back(out.back() * Pose2(step.x, step.y, step.heading + per_step));
  }
  return out;
}

/// Frames at `poses` with the scans seen from `truth` (1 cm range noise, seeded).
Map map_at(const World& world, const std::vector<Pose2>& truth, const std::vector<Pose2>& poses) {
  umbra::testing::LaserSpec laser;
  laser.range_noise_m = 0.01;
  Map map;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(k);
    f.timestamp_s = 100.0 + static_cast<double>(k);
    f.pose = poses[k];
    f.covariance = Eigen::Matrix3d::Zero();  // given as exact
    const LaserScan scan = umbra::testing::make_scan(world, truth[k], laser, static_cast<unsigned>(k + 1));
    f.scan = scan::preprocess(scan, SensorMounting{}, scan::PreprocessConfig{}).points;
    map.frames.push_back(std::move(f));
  }
  return map;
}

/// Fixes at the truth over the first and last 12 poses (2 cm sigma, no noise: exact),
/// with the odometry equal to the truth.
std::vector<KeyFrame> keyframes(const std::vector<Pose2>& truth) {
  std::vector<KeyFrame> frames;
  for (std::size_t k = 0; k < truth.size(); ++k) frames.push_back({100.0 + static_cast<double>(k), truth[k], {}});
  return frames;
}
std::vector<GpsObservation> fixes(const std::vector<Pose2>& truth) {
  std::vector<GpsObservation> gps;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k >= 12 && k + 12 < truth.size()) continue;
    GpsObservation g;
    g.timestamp_s = 100.0 + static_cast<double>(k) + 0.4;  // between frames: moved by the odometry
    g.odometry = truth[k] * Pose2(0.4, 0.0, 0.0);
    g.position_m = g.odometry.translation();
    g.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
    gps.push_back(g);
  }
  return gps;
}

bool mentions(const MapSelfCheck& c, const std::string& word) {
  for (const auto& r : c.reasons)
    if (r.find(word) != std::string::npos) return true;
  return false;
}

TEST(SelfCheck, GpsResidualsOfExactPosesAreZero) {
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  const auto r = gps_residuals(keyframes(truth), truth, fixes(truth), GpsAnchorConfig{});
  ASSERT_EQ(r.size(), 24u);
  for (const auto& g : r) EXPECT_LT(g.residual_m.norm(), 1e-9);
}

TEST(SelfCheck, AMapFromTheExactPosesReadsOk) {
  const World world = umbra::testing::city_block_world();
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  const Map map = map_at(world, truth, truth);
  const MapSelfCheck c = self_check(map, gps_residuals(keyframes(truth), truth, fixes(truth), GpsAnchorConfig{}));
  EXPECT_TRUE(c.ok()) << (c.reasons.empty() ? "" : c.reasons.front());
  EXPECT_GE(c.revisit_pairs, 100.0);  // the second lap sees every place of the first
  EXPECT_GE(c.neighbour_pairs, 2.9 * static_cast<double>(truth.size()));
  EXPECT_LT(c.neighbour_residual_median_m, 0.02);  // the 1 cm range noise
  EXPECT_LT(c.revisit_ratio, 1.5) << "revisits " << c.revisit_residual_median_m << " m, neighbours "
                                 << c.neighbour_residual_median_m << " m";
  EXPECT_LT(c.gps_normalised_rms, 1e-6);
  EXPECT_EQ(c.gps_fixes, 24.0);
  EXPECT_LT(c.degenerate_share, 0.05);
}

TEST(SelfCheck, TheSameMapBentByTwoDegreesReadsSuspectForItsRevisits) {
  const World world = umbra::testing::city_block_world();
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  const std::vector<Pose2> bent = bend(truth, 2.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) worst = std::max(worst, translation_distance(truth[k], bent[k]));
  ASSERT_GT(worst, 1.0);  // the end of the drive is a metre off
  const MapSelfCheck c = self_check(map_at(world, truth, bent), {});
  EXPECT_FALSE(c.ok());
  EXPECT_GT(c.revisit_ratio, 2.0) << "revisits " << c.revisit_residual_median_m << " m, neighbours "
                                  << c.neighbour_residual_median_m << " m";
  EXPECT_TRUE(mentions(c, "revisit")) << (c.reasons.empty() ? "no reason" : c.reasons.front());
  EXPECT_LT(c.neighbour_residual_median_m, 0.02);  // neighbours still agree: the bend is spread out
}

TEST(SelfCheck, AMapOffItsGpsFixesReadsSuspectForThem) {
  const World world = umbra::testing::city_block_world();
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  std::vector<Pose2> shifted = truth;
  for (auto& p : shifted) p.x += 0.5;  // consistent in itself, 0.5 m east of the fixes (25 sigma)
  const Map map = map_at(world, truth, shifted);
  const MapSelfCheck c = self_check(map, gps_residuals(keyframes(truth), shifted, fixes(truth), GpsAnchorConfig{}));
  EXPECT_FALSE(c.ok());
  EXPECT_NEAR(c.gps_residual_rms_m, 0.5, 1e-9);
  EXPECT_NEAR(c.gps_normalised_rms, 25.0, 1e-6);
  EXPECT_TRUE(mentions(c, "GPS"));
  EXPECT_LT(c.revisit_ratio, 1.5);
}

TEST(SelfCheck, ACorridorReadsSuspectForItsDegenerateRegistrations) {
  const World world = umbra::testing::corridor_world();
  std::vector<Pose2> truth;
  for (int k = 0; k < 60; ++k) truth.emplace_back(static_cast<double>(k), 0.0, 0.0);
  const MapSelfCheck c = self_check(map_at(world, truth, truth), {});
  EXPECT_FALSE(c.ok());
  EXPECT_GT(c.degenerate_share, 0.9);
  EXPECT_EQ(c.revisit_pairs, 0.0);  // one pass: nothing seen twice
  EXPECT_TRUE(mentions(c, "odometry"));
}

TEST(SelfCheck, AMapUnsureOfItsFramesReadsSuspectForItsUncertainty) {
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  Map map = map_at(umbra::testing::city_block_world(), truth, truth);
  EXPECT_TRUE(self_check(map, {}).ok());
  map.frames[100].covariance.diagonal() << 0.36, 0.64, 1e-4;  // sigma x 0.6 m, y 0.8 m: 1.0 m
  const MapSelfCheck c = self_check(map, {});
  EXPECT_FALSE(c.ok());
  EXPECT_NEAR(c.frame_sigma_max_m, 1.0, 1e-12);
  EXPECT_NEAR(c.frame_sigma_median_m, 0.0, 1e-12);
  EXPECT_TRUE(mentions(c, "uncertainty"));
}

TEST(SelfCheck, AnEmptyOrSingleFrameMapHasNoFiguresAndReadsOk) {
  Map map;
  MapSelfCheck c = self_check(map, {});
  EXPECT_TRUE(c.ok());
  EXPECT_EQ(c.neighbour_pairs, 0.0);
  EXPECT_TRUE(std::isnan(c.neighbour_residual_median_m));
  map = map_at(umbra::testing::city_block_world(), {Pose2(10, 10, 0)}, {Pose2(10, 10, 0)});
  c = self_check(map, {});
  EXPECT_TRUE(c.ok());
  EXPECT_TRUE(std::isnan(c.revisit_ratio));
}

}  // namespace
}  // namespace umbra::mapping

namespace umbra::mapping {
namespace {

// The second lap's frames, kept out of the map as the frame budget's revisits.
std::vector<MapFrame> second_lap(Map* map) {
  const std::size_t half = map->frames.size() / 2;
  std::vector<MapFrame> revisits(map->frames.begin() + static_cast<std::ptrdiff_t>(half), map->frames.end());
  map->frames.resize(half);
  return revisits;
}

TEST(SelfCheck, RevisitsKeptOutOfTheMapCountAsIfTheMapHeldThem) {
  const World world = umbra::testing::city_block_world();
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  for (double degrees : {0.0, 2.0}) {
    const Map whole = map_at(world, truth, bend(truth, degrees));
    Map first = whole;
    std::vector<MapFrame> revisits = second_lap(&first);
    std::reverse(revisits.begin(), revisits.end());  // any order: they are put in time order
    const MapSelfCheck all = self_check(whole, {});
    const MapSelfCheck split = self_check(first, {}, SelfCheckConfig{}, revisits);
    EXPECT_EQ(split.neighbour_pairs, all.neighbour_pairs);
    EXPECT_EQ(split.revisit_pairs, all.revisit_pairs);
    EXPECT_NEAR(split.revisit_residual_median_m, all.revisit_residual_median_m, 1e-12);
    EXPECT_NEAR(split.neighbour_residual_median_m, all.neighbour_residual_median_m, 1e-12);
    EXPECT_EQ(split.ok(), degrees == 0.0);
    // Without its revisits the first lap alone shows few places twice (where it closes).
    EXPECT_LT(self_check(first, {}).revisit_pairs, 0.1 * all.revisit_pairs);
  }
}

TEST(SelfCheck, RevisitsAFewCentimetresAboveTheNeighbourLevelReadOk) {
  const World world = umbra::testing::city_block_world();
  const std::vector<Pose2> truth = umbra::testing::two_laps_around_the_block();
  for (double shift_m : {0.02, 0.15}) {
    std::vector<Pose2> poses = truth;  // the second lap moved diagonally: passes disagree
    for (std::size_t k = poses.size() / 2; k < poses.size(); ++k) poses[k].x += shift_m, poses[k].y += shift_m;
    const MapSelfCheck c = self_check(map_at(world, truth, poses), {});
    EXPECT_GT(c.revisit_residual_median_m, 2.0 * c.neighbour_residual_median_m) << shift_m;  // the ratio alone: suspect
    EXPECT_EQ(c.ok(), shift_m < 0.05) << shift_m << ": revisits " << c.revisit_residual_median_m << " m, neighbours "
                                      << c.neighbour_residual_median_m << " m";
    SelfCheckConfig ratio_only;
    ratio_only.min_revisit_excess_m = 0.0;
    EXPECT_FALSE(self_check(map_at(world, truth, poses), {}, ratio_only).ok());
  }
}

}  // namespace
}  // namespace umbra::mapping
