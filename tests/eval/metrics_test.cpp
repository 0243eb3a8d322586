#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eval/metrics.hpp"

namespace umbra::eval {
namespace {

/// Pairs at t = 0, 1, ... with the reference on a curve and estimate = f(reference).
template <class F>
std::vector<AssociatedPose> pairs_on_curve(int n, F estimate_of) {
  std::vector<AssociatedPose> out;
  for (int k = 0; k < n; ++k) {
    const double a = 0.3 * k;
    const Pose2 ref(10.0 * std::cos(a) + k, 6.0 * std::sin(a), wrap_angle(a + 1.0));
    out.push_back({static_cast<double>(k), estimate_of(ref), ref, static_cast<std::size_t>(k), MatchKind::kExact});
  }
  return out;
}

TEST(ErrorStats, KnownSmallSets) {
  const ErrorStats s = error_stats({5, 1, 4, 2, 3});
  EXPECT_EQ(s.count, 5U);
  EXPECT_NEAR(s.mean, 3.0, 1e-15);
  EXPECT_NEAR(s.rmse, std::sqrt(11.0), 1e-15);  // (1 + 4 + 9 + 16 + 25) / 5
  EXPECT_NEAR(s.median, 3.0, 1e-15);
  EXPECT_NEAR(s.p95, 4.8, 1e-12);  // rank 0.95 * 4 = 3.8: 4 + 0.8 * (5 - 4)
  EXPECT_NEAR(s.max, 5.0, 1e-15);

  EXPECT_NEAR(error_stats({4, 1, 3, 2}).median, 2.5, 1e-15);
  EXPECT_NEAR(percentile({10, 20}, 0.25), 12.5, 1e-12);
  EXPECT_NEAR(percentile({10, 20}, 1.0), 20.0, 1e-12);
  EXPECT_NEAR(percentile({7}, 0.95), 7.0, 1e-15);

  const ErrorStats empty = error_stats({});
  EXPECT_EQ(empty.count, 0U);
  EXPECT_NEAR(empty.rmse + empty.max + empty.median, 0.0, 1e-15);
}

TEST(Scores, ConstantOffsetIsAllHalfAMetreAndAlignsToZero) {
  const auto pairs = pairs_on_curve(40, [](const Pose2& r) { return Pose2(r.x + 0.3, r.y - 0.4, r.heading); });
  const TrajectoryScores s = score_trajectory(pairs);
  EXPECT_EQ(s.count, 40U);
  for (double e : s.position_error_m) EXPECT_NEAR(e, 0.5, 1e-12);
  EXPECT_NEAR(s.absolute.position_m.rmse, 0.5, 1e-12);
  EXPECT_NEAR(s.absolute.position_m.median, 0.5, 1e-12);
  EXPECT_NEAR(s.absolute.position_m.p95, 0.5, 1e-12);
  EXPECT_NEAR(s.absolute.position_m.max, 0.5, 1e-12);
  EXPECT_NEAR(s.absolute.heading_deg.rmse, 0.0, 1e-12);
  ASSERT_TRUE(s.alignment.ok);
  EXPECT_NEAR(s.alignment.transform.x, -0.3, 1e-9);
  EXPECT_NEAR(s.alignment.transform.y, 0.4, 1e-9);
  EXPECT_NEAR(s.alignment.transform.heading, 0.0, 1e-12);
  EXPECT_NEAR(s.alignment.rms_before_m, 0.5, 1e-12);
  EXPECT_LT(s.aligned.position_m.rmse, 1e-9);
  EXPECT_LT(s.aligned.heading_deg.max, 1e-9);
  EXPECT_LT(s.relative.translation_m.max, 1e-12);
  EXPECT_EQ(s.relative.pairs, 39U);
}

TEST(Scores, RotationAboutAPointByHand) {
  const double theta = deg_to_rad(10.0);
  const Eigen::Vector2d c(5.0, 5.0);
  const Pose2 about_c = Pose2(c.x(), c.y(), 0.0) * Pose2(0, 0, theta) * Pose2(-c.x(), -c.y(), 0.0);
  const auto pairs = pairs_on_curve(30, [&](const Pose2& r) { return about_c * r; });
  const TrajectoryScores s = score_trajectory(pairs);
  // A point at distance d from c moves by the chord 2 d sin(theta / 2).
  double sum_sq = 0.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double chord = 2.0 * (pairs[k].reference.translation() - c).norm() * std::sin(theta / 2);
    EXPECT_NEAR(s.position_error_m[k], chord, 1e-9);
    EXPECT_NEAR(s.heading_error_deg[k], 10.0, 1e-9);
    sum_sq += chord * chord;
  }
  EXPECT_NEAR(s.absolute.position_m.rmse, std::sqrt(sum_sq / pairs.size()), 1e-9);
  EXPECT_NEAR(s.absolute.heading_deg.rmse, 10.0, 1e-9);
  ASSERT_TRUE(s.alignment.ok);
  const Pose2 expected = about_c.inverse();
  EXPECT_LT(translation_distance(s.alignment.transform, expected), 1e-9);
  EXPECT_NEAR(angle_diff(s.alignment.transform.heading, -theta), 0.0, 1e-12);
  EXPECT_LT(s.aligned.position_m.max, 1e-9);
  EXPECT_LT(s.aligned.heading_deg.max, 1e-9);
  EXPECT_LT(s.relative.translation_m.max, 1e-9);  // a rigid motion leaves relative motion unchanged
  EXPECT_LT(s.relative.rotation_deg.max, 1e-9);
}

TEST(Scores, HeadingErrorAcrossPiIsTheShortWay) {
  std::vector<AssociatedPose> pairs = {
      {0.0, Pose2(0, 0, kPi - 0.05), Pose2(0, 0, -kPi + 0.05), 0, MatchKind::kExact},
      {1.0, Pose2(1, 0, -kPi + 0.02), Pose2(1, 0, kPi - 0.02), 1, MatchKind::kExact}};
  const TrajectoryScores s = score_trajectory(pairs);
  EXPECT_NEAR(s.heading_error_deg[0], rad_to_deg(-0.1), 1e-9);
  EXPECT_NEAR(s.heading_error_deg[1], rad_to_deg(0.04), 1e-9);
  EXPECT_NEAR(s.absolute.heading_deg.max, rad_to_deg(0.1), 1e-9);
  EXPECT_NEAR(s.absolute.heading_deg.rmse, rad_to_deg(std::sqrt((0.01 + 0.0016) / 2)), 1e-9);
  // Relative rotation: est turned -kPi + 0.07 + 2 kPi = 0.07, gt turned -0.07: error 0.14.
  EXPECT_NEAR(s.relative.rotation_deg.max, rad_to_deg(0.14), 1e-9);
}

TEST(Scores, RelativeErrorsByHand) {
  std::vector<AssociatedPose> pairs = {
      {0.0, Pose2(0.0, 0.0, 0.0), Pose2(0, 0, 0), 0, MatchKind::kExact},
      {1.0, Pose2(1.1, 0.0, 0.0), Pose2(1, 0, 0), 1, MatchKind::kExact},
      {2.0, Pose2(2.1, 0.2, kPi / 2 + 0.1), Pose2(2, 0, kPi / 2), 2, MatchKind::kExact}};
  const TrajectoryScores s = score_trajectory(pairs);
  // Motions: gt (1, 0, 0) then (1, 0, pi/2); estimate (1.1, 0, 0) then (1.0, 0.2, pi/2 + 0.1).
  EXPECT_EQ(s.relative.pairs, 2U);
  EXPECT_NEAR(s.relative.translation_m.max, 0.2, 1e-12);
  EXPECT_NEAR(s.relative.translation_m.rmse, std::sqrt((0.01 + 0.04) / 2), 1e-12);
  EXPECT_NEAR(s.relative.rotation_deg.max, rad_to_deg(0.1), 1e-9);
  EXPECT_NEAR(s.relative.rotation_deg.rmse, rad_to_deg(std::sqrt(0.01 / 2)), 1e-9);
}

TEST(Scores, DegenerateFitFallsBackToTranslation) {
  std::vector<AssociatedPose> pairs = {{0.0, Pose2(1, 1, 0), Pose2(0, 0, 0.2), 0, MatchKind::kExact}};
  const TrajectoryScores s = score_trajectory(pairs);
  EXPECT_FALSE(s.alignment.ok);
  EXPECT_NEAR(s.absolute.position_m.rmse, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.aligned.position_m.rmse, 0.0, 1e-12);
  EXPECT_NEAR(s.aligned.heading_deg.rmse, rad_to_deg(0.2), 1e-9);
  EXPECT_EQ(s.relative.pairs, 0U);
}

}  // namespace
TEST(Scores, APoseWithoutAHeadingCountsForPositionOnly) {
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  std::vector<AssociatedPose> pairs = {
      {0.0, Pose2(0.3, 0.4, unknown), Pose2(0, 0, 0), 0, MatchKind::kExact},  // 0.5 m off, heading unknown
      {1.0, Pose2(1.0, 0.0, 0.1), Pose2(1, 0, 0), 1, MatchKind::kExact},
      {2.0, Pose2(2.0, 0.0, 0.1), Pose2(2, 0, 0), 2, MatchKind::kExact}};
  const TrajectoryScores s = score_trajectory(pairs);
  EXPECT_EQ(s.absolute.position_m.count, 3U);
  EXPECT_NEAR(s.absolute.position_m.max, 0.5, 1e-12);
  EXPECT_EQ(s.absolute.heading_deg.count, 2U);
  EXPECT_NEAR(s.absolute.heading_deg.rmse, rad_to_deg(0.1), 1e-9);
  EXPECT_TRUE(std::isfinite(s.aligned.heading_deg.rmse));
  EXPECT_EQ(s.relative.pairs, 1U);  // the motion from the pose without a heading is unknown
  EXPECT_NEAR(s.relative.rotation_deg.max, 0.0, 1e-12);
}

}  // namespace umbra::eval
