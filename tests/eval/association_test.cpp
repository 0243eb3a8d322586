#include <gtest/gtest.h>

#include <algorithm>

#include "eval/association.hpp"

namespace umbra::eval {
namespace {

void expect_pose_near(const Pose2& a, const Pose2& b, double tol = 1e-12) {
  EXPECT_LT(translation_distance(a, b), tol) << a.x << "," << a.y << " vs " << b.x << "," << b.y;
  EXPECT_LT(heading_distance(a, b), tol) << a.heading << " vs " << b.heading;
}

Trajectory three_poses() { return {{0.0, {0, 0, 0}}, {1.0, {1, 0, kPi / 2}}, {2.0, {2, 2, kPi}}}; }

TEST(Association, ExactMatchWithinToleranceUsesThatPose) {
  AssociationConfig c;
  c.max_gap_s = 1.5;
  const auto r = associate(three_poses(), {{0.0005, {9, 9, 0}}, {1.9991, {0, 0, 0}}}, c);
  ASSERT_EQ(r.pairs.size(), 2U);
  EXPECT_EQ(r.exact, 2U);
  EXPECT_EQ(r.interpolated, 0U);
  expect_pose_near(r.pairs[0].reference, Pose2(0, 0, 0));
  expect_pose_near(r.pairs[1].reference, Pose2(2, 2, kPi));
  expect_pose_near(r.pairs[0].estimate, Pose2(9, 9, 0));  // the estimate is carried through
}

TEST(Association, NearestOfTwoCandidatesWithinTolerance) {
  const Trajectory gt = {{1.0, {0, 0, 0}}, {1.0008, {1, 0, 0}}};
  const auto r = associate(gt, {{1.0006, {}}, {1.0001, {}}});
  ASSERT_EQ(r.exact, 2U);
  expect_pose_near(r.pairs[0].reference, Pose2(0, 0, 0));  // 1.0001 -> 1.0
  expect_pose_near(r.pairs[1].reference, Pose2(1, 0, 0));  // 1.0006 -> 1.0008
}

TEST(Association, InterpolatesPositionLinearlyAndHeadingWrapped) {
  AssociationConfig c;
  c.max_gap_s = 1.5;
  const auto r = associate(three_poses(), {{0.5, {}}, {1.75, {}}}, c);
  ASSERT_EQ(r.interpolated, 2U);
  // 0.5 between (0,0,0) and (1,0,pi/2); 1.75 three quarters from (1,0,pi/2) to (2,2,pi).
  expect_pose_near(r.pairs[0].reference, Pose2(0.5, 0.0, kPi / 4));
  expect_pose_near(r.pairs[1].reference, Pose2(1.75, 1.5, kPi / 2 + 0.75 * kPi / 2));
  EXPECT_EQ(r.pairs[0].kind, MatchKind::kInterpolated);
}

TEST(Association, HeadingInterpolationTakesTheShortWayAcrossPi) {
  const Trajectory gt = {{0.0, {0, 0, kPi - 0.1}}, {0.2, {0, 0, -kPi + 0.1}}};
  const auto r = associate(gt, {{0.05, {}}, {0.1, {}}, {0.15, {}}});
  ASSERT_EQ(r.interpolated, 3U);
  EXPECT_NEAR(angle_diff(r.pairs[0].reference.heading, kPi - 0.05), 0.0, 1e-12);
  EXPECT_NEAR(angle_diff(r.pairs[1].reference.heading, kPi), 0.0, 1e-12);
  EXPECT_NEAR(angle_diff(r.pairs[2].reference.heading, -kPi + 0.05), 0.0, 1e-12);
}

TEST(Association, SkipsOutsideTheSpanAndInLongGaps) {
  // Default max gap 0.5 s: 0 -> 0.4 interpolates, 0.4 -> 1.0 (0.6 s) does not.
  const Trajectory gt = {{0.0, {0, 0, 0}}, {0.4, {0.4, 0, 0}}, {1.0, {1, 0, 0}}};
  const Trajectory est = {{-0.5, {}}, {0.2, {}}, {0.7, {}}, {0.9995, {}}, {1.2, {}}, {-0.0009, {}}};
  const auto r = associate(gt, est);
  EXPECT_EQ(r.estimates, 6U);
  EXPECT_EQ(r.skipped_outside_span, 2U);  // -0.5 and 1.2
  EXPECT_EQ(r.skipped_in_gap, 1U);        // 0.7
  EXPECT_EQ(r.interpolated, 1U);          // 0.2
  EXPECT_EQ(r.exact, 2U);                 // 0.9995 -> 1.0, -0.0009 -> 0.0 (within 1 ms)
  EXPECT_EQ(r.matched(), 3U);
  EXPECT_EQ(r.skipped(), 3U);
  std::vector<std::size_t> skipped = r.skipped_indices;
  std::sort(skipped.begin(), skipped.end());
  EXPECT_EQ(skipped, (std::vector<std::size_t>{0, 2, 4}));
  expect_pose_near(r.pairs[1].reference, Pose2(0.2, 0, 0));
}

TEST(Association, UnsortedInputGivesTimeOrderedPairsWithOriginalIndices) {
  Trajectory gt = three_poses();
  std::reverse(gt.begin(), gt.end());
  AssociationConfig c;
  c.max_gap_s = 1.5;
  const auto r = associate(gt, {{1.5, {}}, {0.25, {}}, {1.0, {}}}, c);
  ASSERT_EQ(r.pairs.size(), 3U);
  EXPECT_NEAR(r.pairs[0].timestamp_s, 0.25, 1e-15);
  EXPECT_EQ(r.pairs[0].estimate_index, 1U);
  EXPECT_EQ(r.pairs[1].estimate_index, 2U);
  EXPECT_EQ(r.pairs[2].estimate_index, 0U);
  expect_pose_near(r.pairs[0].reference, Pose2(0.25, 0, kPi / 8));
}

TEST(Association, EmptyReferenceSkipsEverything) {
  const auto r = associate({}, {{0.0, {}}, {1.0, {}}});
  EXPECT_EQ(r.matched(), 0U);
  EXPECT_EQ(r.skipped_outside_span, 2U);
}

}  // namespace
}  // namespace umbra::eval
