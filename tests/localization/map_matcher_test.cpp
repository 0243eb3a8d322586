// Section 4.2's map matching (eq. (6)) and the combination of matches of one scan.
#include <gtest/gtest.h>

#include "filter/pose_measurement.hpp"
#include "localization/map_matcher.hpp"
#include "loc_fixture.hpp"

namespace umbra::localization {
namespace {

using loctest::loop_world;

TEST(MapMatcher, MeasuredPoseIsThePredictionComposedWithTheCorrection) {
  const auto world = loop_world();
  const std::vector<Pose2> frames = {Pose2(10, 0, 0), Pose2(11, 0, 0), Pose2(12, 0, 0)};
  const Map map = loctest::make_map(world, frames);
  const MapMatcher matcher(map, MapMatcherConfig{});
  const Pose2 truth(11.3, 0.2, 0.05);
  const ScanPoints scan =
      scan::preprocess(loctest::scan_at(world, truth, 1.0, 3, 0.0), SensorMounting{}, scan::PreprocessConfig{}).points;
  const Pose2 predicted(11.45, 0.1, 0.07);
  const MapMatch m = matcher.match(scan, predicted, loctest::start_covariance(0.2, 0.05));
  ASSERT_TRUE(m.verified);
  EXPECT_LT(translation_distance(m.pose, truth), 0.01);
  EXPECT_LT(heading_distance(m.pose, truth), 0.002);
  // eq. (6): X* = X_pred (+) (tx, ty, tr).
  const Pose2 again = predicted.compose(m.correction);
  EXPECT_LT(translation_distance(again, m.pose), 1e-9);
  EXPECT_LT(heading_distance(again, m.pose), 1e-12);
  EXPECT_EQ(m.frame_index, 1);  // the frame whose scan centre is nearest
  EXPECT_GE(m.frames_fused, 2);
}

TEST(MapMatcher, CovarianceInParentRotatesThePositionBlock) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c(0, 0) = 4.0, c(1, 1) = 1.0, c(2, 2) = 0.01, c(0, 2) = c(2, 0) = 0.1;
  const Eigen::Matrix3d p = covariance_in_parent(Pose2(5, 5, kPi / 2), c);
  EXPECT_NEAR(p(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(p(1, 1), 4.0, 1e-12);
  EXPECT_NEAR(p(1, 2), 0.1, 1e-12);
  EXPECT_NEAR(p(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(p(2, 2), 0.01, 1e-15);
}

MapMatch member(const Pose2& pose, double inlier_ratio) {
  MapMatch m;
  m.attempted = m.verified = true;
  m.pose = pose;
  m.icp.inlier_ratio = inlier_ratio;
  m.covariance = Eigen::Vector3d(0.01, 0.04, 0.0001).asDiagonal();
  m.frames_fused = 1;
  return m;
}

TEST(MapMatcher, CombinationAveragesAgreeingMatchesAndDropsTheOddOne) {
  const MapMatcherConfig cfg;  // agree within 0.2 m and 0.035 rad
  const std::vector<MapMatch> v = {member(Pose2(1.00, 2.00, 0.10), 0.9), member(Pose2(1.10, 2.00, 0.12), 0.6),
                                   member(Pose2(3.00, 2.00, 0.10), 0.95)};
  const MapMatch c = combine_matches(v, Pose2(0, 0, 0), cfg);
  EXPECT_EQ(c.frames_fused, 2);
  EXPECT_EQ(c.frames_rejected, 1);
  // Weighted by inlier ratio: x = (0.9 * 1.0 + 0.6 * 1.1) / 1.5 = 1.04, heading 0.108.
  EXPECT_NEAR(c.pose.x, 1.04, 1e-12);
  EXPECT_NEAR(c.pose.y, 2.00, 1e-12);
  EXPECT_NEAR(c.pose.heading, 0.108, 1e-12);
  EXPECT_NEAR(c.covariance(1, 1), 0.04, 1e-15);  // shared scan noise: the mean, not divided
  const Pose2 back = Pose2(0, 0, 0).compose(c.correction);
  EXPECT_LT(translation_distance(back, c.pose), 1e-12);
}

TEST(MapMatcher, CombinationAveragesHeadingsAcrossPi) {
  const std::vector<MapMatch> v = {member(Pose2(0, 0, kPi - 0.01), 0.5), member(Pose2(0, 0, -kPi + 0.01), 0.5)};
  const MapMatch c = combine_matches(v, Pose2(0, 0, 0), MapMatcherConfig{});
  EXPECT_EQ(c.frames_fused, 2);
  EXPECT_NEAR(std::abs(c.pose.heading), kPi, 1e-9);
}

TEST(MapMatcher, TwoDisagreeingMatchesKeepTheOneExplainingMore) {
  const std::vector<MapMatch> v = {member(Pose2(0, 0, 0), 0.5), member(Pose2(1, 0, 0), 0.8)};
  const MapMatch c = combine_matches(v, Pose2(0, 0, 0), MapMatcherConfig{});
  EXPECT_EQ(c.frames_fused, 1);
  EXPECT_NEAR(c.pose.x, 1.0, 1e-15);
}

// A match in a tunnel along x: ICP's 100 m along the axis, the pose kept at the
// prediction there.
MapMatch degenerate_member(const Pose2& pose, double inlier_ratio) {
  MapMatch m = member(pose, inlier_ratio);
  m.covariance = Eigen::Vector3d(1e4, 4e-4, 1e-5).asDiagonal();
  m.icp.degenerate = true;
  return m;
}

TEST(MapMatcher, DegenerateMatchesAreComparedOnlyWhereTheyConstrain) {
  // 0.8 m apart along the tunnel (beyond the 0.2 m tolerance), 1 cm across it: they agree.
  const std::vector<MapMatch> v = {degenerate_member(Pose2(10.0, 2.00, 0.10), 0.9),
                                   degenerate_member(Pose2(10.8, 2.01, 0.10), 0.6)};
  const MapMatch c = combine_matches(v, Pose2(10.0, 2.0, 0.1), MapMatcherConfig{});
  EXPECT_EQ(c.frames_fused, 2);
  EXPECT_NEAR(c.pose.y, (0.9 * 2.00 + 0.6 * 2.01) / 1.5, 1e-12);
  // Across the axis they still disagree beyond the tolerance.
  const std::vector<MapMatch> w = {degenerate_member(Pose2(10.0, 2.0, 0.1), 0.9),
                                   degenerate_member(Pose2(10.0, 2.5, 0.1), 0.6)};
  EXPECT_EQ(combine_matches(w, Pose2(10.0, 2.0, 0.1), MapMatcherConfig{}).frames_fused, 1);
}

TEST(MapMatcher, CombinationNeverShrinksAnUnconstrainedDirection) {
  // One member constrains the axis, one does not: the combination averages the poses
  // and the covariances with the same weights, so the axis stays unconstrained
  // (a single member's barely constrained axis is not trusted over the others).
  const std::vector<MapMatch> v = {member(Pose2(10.0, 2.0, 0.1), 0.6), degenerate_member(Pose2(10.5, 2.0, 0.1), 0.9)};
  const MapMatch c = combine_matches(v, Pose2(10.5, 2.0, 0.1), MapMatcherConfig{});
  EXPECT_EQ(c.frames_fused, 2);
  EXPECT_NEAR(c.covariance(0, 0), (0.6 * 0.01 + 0.9 * 1e4) / 1.5, 1e-9);
  EXPECT_NEAR(c.covariance(1, 1), (0.6 * 0.04 + 0.9 * 4e-4) / 1.5, 1e-12);
  EXPECT_EQ(filter::observed_part(c.pose, c.covariance, MapMatcherConfig{}.unobserved_sigma_m).dimensions, 2);
}

TEST(MapMatcher, NoFrameInReachIsNotAnAttempt) {
  const auto world = loop_world();
  const Map map = loctest::make_map(world, {Pose2(10, 0, 0)});
  const MapMatcher matcher(map, MapMatcherConfig{});
  const ScanPoints scan = scan::preprocess(loctest::scan_at(world, Pose2(-50, 0, 0), 1.0, 3), SensorMounting{},
                                           scan::PreprocessConfig{})
                              .points;
  const MapMatch m = matcher.match(scan, Pose2(-50, 0, 0), loctest::start_covariance(0.2, 0.05));
  EXPECT_FALSE(m.attempted);
  EXPECT_FALSE(m.verified);
  EXPECT_EQ(m.frame_index, -1);
}

TEST(MapMatcher, PriorIsBoundedByTheConfiguredFloorAndCap) {
  const Map map = loctest::make_map(loop_world(), {Pose2(10, 0, 0)});
  const MapMatcherConfig cfg;
  const MapMatcher matcher(map, cfg);
  const auto tight = matcher.prior(Pose2(), loctest::start_covariance(0.001, 0.0001));
  EXPECT_NEAR(tight.sigma_translation_m, cfg.min_prior_sigma_translation_m, 1e-15);
  EXPECT_NEAR(tight.sigma_rotation_rad, cfg.min_prior_sigma_rotation_rad, 1e-15);
  const auto wide = matcher.prior(Pose2(), loctest::start_covariance(50.0, 3.0));
  EXPECT_NEAR(wide.sigma_translation_m, cfg.max_prior_sigma_translation_m, 1e-15);
  EXPECT_NEAR(wide.sigma_rotation_rad, cfg.max_prior_sigma_rotation_rad, 1e-15);
  Eigen::Matrix3d c = loctest::start_covariance(0.3, 0.05);
  c(0, 0) = 0.25;  // major axis 0.5 m
  EXPECT_NEAR(matcher.prior(Pose2(), c).sigma_translation_m, 0.5, 1e-12);
}

}  // namespace
}  // namespace umbra::localization
