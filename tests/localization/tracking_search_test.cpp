// The search where tracking ICP fails (localization/tracking_search.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "localization/tracking_search.hpp"
#include "loc_fixture.hpp"

namespace umbra::localization {
namespace {

TEST(TrackingSearch, WindowIsSigmasOfThePredictionWithinItsBounds) {
  const TrackingSearchConfig c;  // 3 sigmas, 0.5..2 m, 0.05..0.2 rad
  registration::SearchWindow w = tracking_window(loctest::start_covariance(0.3, 0.03), c);
  EXPECT_NEAR(w.translation_m, 0.9, 1e-9);
  EXPECT_NEAR(w.rotation_rad, 0.09, 1e-9);
  w = tracking_window(loctest::start_covariance(0.01, 0.001), c);
  EXPECT_NEAR(w.translation_m, 0.5, 1e-12);
  EXPECT_NEAR(w.rotation_rad, 0.05, 1e-12);
  Eigen::Matrix3d wide = loctest::start_covariance(5.0, 1.0);
  wide(0, 0) = std::numeric_limits<double>::quiet_NaN();
  w = tracking_window(wide, c);
  EXPECT_NEAR(w.translation_m, 2.0, 1e-12);
  EXPECT_NEAR(w.rotation_rad, 0.2, 1e-12);
}

// A prediction 0.6 m and 4 deg off with a tight prior: ICP from it converges outside the
// predicted uncertainty (untrusted); the search over the filter's own, wider uncertainty
// finds the pose and ICP from its hit verifies there.
TEST(TrackingSearch, FindsThePoseWhereIcpFromThePredictionFails) {
  const auto world = loctest::loop_world();
  const std::vector<Pose2> frames = {Pose2(4, 0, 0), Pose2(8, 0, 0), Pose2(12, 0, 0), Pose2(16, 0, 0)};
  const Map map = loctest::make_map(world, frames);
  const MapMatcher matcher(map, MapMatcherConfig{});
  const Pose2 truth(10.2, 0.3, 0.05);
  const ScanPoints scan =
      scan::preprocess(loctest::scan_at(world, truth, 1.0, 5, 0.01), SensorMounting{}, scan::PreprocessConfig{}).points;
  const Pose2 predicted(10.7, -0.05, 0.05 + 4.0 * kPi / 180.0);
  const std::vector<FrameCandidate> candidates = matcher.candidates(scan, predicted);
  ASSERT_FALSE(candidates.empty());
  const MapMatch icp = matcher.match(scan, candidates, matcher.prior(predicted, loctest::start_covariance(0.1, 0.02)));
  EXPECT_FALSE(icp.verified && translation_distance(icp.pose, truth) < 0.05);
  const TrackingSearchResult t =
      tracking_search(matcher, scan, candidates, predicted, loctest::start_covariance(0.3, 0.04), TrackingSearchConfig{});
  ASSERT_TRUE(t.searched);
  ASSERT_TRUE(t.found);
  EXPECT_LT(translation_distance(t.search.pose, truth), 0.25);
  ASSERT_TRUE(t.match.verified);
  EXPECT_FALSE(t.match.icp.degenerate);
  EXPECT_TRUE(t.accepted);
  EXPECT_LT(translation_distance(t.match.pose, truth), 0.02);
  EXPECT_LT(heading_distance(t.match.pose, truth), 0.003);
  // The correction is relative to the prediction (eq. (6)).
  EXPECT_LT(translation_distance(predicted.compose(t.match.correction), t.match.pose), 1e-9);
}

TEST(TrackingSearch, NothingToSearchWithoutCandidatesOrPoints) {
  const auto world = loctest::loop_world();
  const Map map = loctest::make_map(world, {Pose2(4, 0, 0)});
  const MapMatcher matcher(map, MapMatcherConfig{});
  const ScanPoints scan =
      scan::preprocess(loctest::scan_at(world, Pose2(4, 0, 0), 1.0, 5, 0.01), SensorMounting{}, scan::PreprocessConfig{})
          .points;
  EXPECT_FALSE(tracking_search(matcher, scan, {}, Pose2(4, 0, 0), loctest::start_covariance(0.3, 0.04), {}).searched);
  EXPECT_FALSE(tracking_search(matcher, ScanPoints{}, matcher.candidates(scan, Pose2(4, 0, 0)), Pose2(4, 0, 0),
                               loctest::start_covariance(0.3, 0.04), {})
                   .searched);
}

}  // namespace
}  // namespace umbra::localization
