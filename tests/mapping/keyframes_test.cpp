#include <gtest/gtest.h>

#include <Eigen/LU>

#include "mapping/keyframes.hpp"
#include "mapping/loop_candidates.hpp"
#include "mapping/motion_prior.hpp"

namespace umbra::mapping {
namespace {

TEST(FrameSelector, TravelOrTurnStartsAFrame) {
  FrameSelectionConfig c;
  c.min_travel_m = 1.0, c.min_turn_deg = 10.0, c.min_points = 30;
  FrameSelector s(c);
  EXPECT_TRUE(s.accept(Pose2(0, 0, 0), 100));              // the first usable scan
  EXPECT_FALSE(s.accept(Pose2(0.5, 0, 0), 100));           // 0.5 m, no turn
  EXPECT_FALSE(s.accept(Pose2(0.9, 0.2, 0.1), 100));       // 0.92 m, 5.7 deg
  EXPECT_TRUE(s.accept(Pose2(1.0, 0.1, 0.0), 100));        // 1.005 m
  EXPECT_TRUE(s.accept(Pose2(1.0, 0.1, deg_to_rad(11)), 100));  // turned on the spot
  EXPECT_FALSE(s.accept(Pose2(5.0, 0.0, 0.0), 10));        // too few points: never a frame
  EXPECT_TRUE(s.accept(Pose2(5.0, 0.0, 0.0), 30));
}

TEST(MotionPrior, GuessIsTheOdometryDisplacementAndSigmaGrowsWithIt) {
  const Pose2 a(10, 5, 0.5), b = a * Pose2(2.0, 0.1, 0.2);
  const registration::IcpPrior p = odometry_prior(a, b, filter::MotionNoiseConfig{});
  EXPECT_LT(translation_distance(p.guess, Pose2(2.0, 0.1, 0.2)), 1e-12);
  EXPECT_LT(heading_distance(p.guess, Pose2(2.0, 0.1, 0.2)), 1e-12);
  const registration::IcpPrior far = odometry_prior(a, a * Pose2(8.0, 0.0, 0.2), filter::MotionNoiseConfig{});
  EXPECT_GT(far.sigma_translation_m, p.sigma_translation_m);
  EXPECT_GT(far.sigma_rotation_rad, p.sigma_rotation_rad);
  const OdometryConstraint c = odometry_constraint(a, b, filter::MotionNoiseConfig{});
  EXPECT_GT(c.covariance.determinant(), 0.0);  // positive definite, usable in the network
}

TEST(LoopCandidates, NearestScanCentresFirstOnePerVisit) {
  // A path out along x and back 2 m to the side; scan centres 3 m ahead of each frame.
  std::vector<Pose2> poses;
  for (int k = 0; k < 20; ++k) poses.emplace_back(k, 0.0, 0.0);
  for (int k = 19; k >= 0; --k) poses.emplace_back(k, 2.0, kPi);
  std::vector<Eigen::Vector2d> centres(poses.size(), Eigen::Vector2d(3.0, 0.0));
  CandidateQuery q;
  q.frame = 35;  // at x = 4, y = 2, looking west: centre at (1, 2)
  q.last_candidate = 25;
  q.radius_m = 3.0;
  q.visit_gap = 3;
  q.max_candidates = 3;
  const std::vector<int> c = find_candidates(poses, centres, q);
  ASSERT_FALSE(c.empty());
  // Within 3 m of (4, 2): frames 1..7 of the outward pass; their centres (k + 3, 0) are
  // nearest (1, 2) for k = 2 (4.47 m), then 3, 4, ...; one per visit of 3 frames.
  EXPECT_EQ(c, (std::vector<int>{2, 5}));
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_GE(std::abs(c[i] - c[0]), 3);
  for (int i : c) EXPECT_LE((poses[static_cast<std::size_t>(i)].translation() - poses[35].translation()).norm(), 3.0);
  // A per-candidate radius excludes what the fixed one would include.
  q.radius_of = [](int i) { return i < 3 ? 10.0 : 0.5; };
  for (int i : find_candidates(poses, centres, q)) EXPECT_LT(i, 3);
}

}  // namespace
}  // namespace umbra::mapping
