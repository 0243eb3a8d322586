// The Lu-Milios map optimisation of Yang et al. 2011, section 3.4 (linearise every
// constraint, solve V = (G^T C^-1 G)^-1 G^T C^-1 D, update X_i = X^_i + H_i^-1 V_i,
// repeat): exact answers, a dense reference, covariances, robust kernels, wrapping.
#include "optimization/lu_milios.hpp"

#include <gtest/gtest.h>

#include <random>

#include "optimization/graph_fixtures.hpp"

namespace umbra::optimization {
namespace {

using testing::chain_graph;
using testing::dead_reckoning;
using testing::diagonal_covariance;
using testing::expect_pose_near;
using testing::max_translation_error;
using testing::perturb;

// A closed drive of n poses around a circle of radius 10 m, counter-clockwise.
std::vector<Pose2> circle(int n, double start_heading = 0.0) {
  std::vector<Pose2> poses;
  for (int k = 0; k < n; ++k) {
    const double a = start_heading + 2.0 * kPi * k / n;
    poses.emplace_back(10.0 * std::cos(a), 10.0 * std::sin(a), wrap_angle(a + kPi / 2));
  }
  return poses;
}

// A small loop with noisy odometry, two loop closures, a prior and a GPS fix with offset.
PoseGraph noisy_loop(std::mt19937* rng) {
  const std::vector<Pose2> truth = circle(8);
  PoseGraph g = chain_graph(truth, diagonal_covariance(0.1, 0.02));
  for (auto& c : g.relative) c.measurement = perturb(c.measurement, rng, 0.1, 0.02);
  g.add_relative(7, 0, perturb(truth[7].between(truth[0]), rng, 0.1, 0.02), diagonal_covariance(0.2, 0.05),
                 RobustKernel::huber(1.0));
  g.add_relative(2, 6, perturb(truth[2].between(truth[6]), rng, 0.1, 0.02), diagonal_covariance(0.3, 0.05));
  g.add_prior(0, truth[0], diagonal_covariance(0.05, 0.01));
  g.add_position(4, {1.5, -0.3}, truth[4].transform({1.5, -0.3}), Eigen::Matrix2d::Identity() * 0.04);
  g.initial_poses = dead_reckoning(g, perturb(truth[0], rng, 0.3, 0.05));
  return g;
}

TEST(LuMilios, OneRoundEqualsTheDenseReferenceUpdate) {
  std::mt19937 rng(11);
  const PoseGraph g = noisy_loop(&rng);
  OptimizerConfig config;
  config.max_rounds = 1;
  config.compute_covariances = false;
  const OptimizationResult r = optimize(g, config);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.rounds, 1);
  const std::vector<bool> fixed(g.initial_poses.size(), false);
  const Eigen::VectorXd dx = testing::dense_update(g, g.initial_poses, fixed);
  for (int i = 0; i < g.num_nodes(); ++i) {
    EXPECT_NEAR(r.poses[i].x - g.initial_poses[i].x, dx[3 * i], 1e-9);
    EXPECT_NEAR(r.poses[i].y - g.initial_poses[i].y, dx[3 * i + 1], 1e-9);
    EXPECT_NEAR(angle_diff(r.poses[i].heading, g.initial_poses[i].heading), dx[3 * i + 2], 1e-9);
  }
  EXPECT_GT(dx.cwiseAbs().maxCoeff(), 0.01);  // the round did move the poses
}

TEST(LuMilios, ConvergedSolutionAndCovariancesEqualDenseGaussNewton) {
  std::mt19937 rng(12);
  const PoseGraph g = noisy_loop(&rng);
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  const std::vector<bool> fixed(g.initial_poses.size(), false);
  std::vector<Pose2> dense = g.initial_poses;
  for (int k = 0; k < 20; ++k)
    dense = testing::apply_dense_update(dense, fixed, testing::dense_update(g, dense, fixed));
  for (int i = 0; i < g.num_nodes(); ++i) expect_pose_near(r.poses[i], dense[i], 1e-9, 1e-9);
  const Eigen::MatrixXd cov = testing::dense_inverse(testing::dense_system(g, dense, fixed).h);
  ASSERT_EQ(r.covariances.size(), g.initial_poses.size());
  for (int i = 0; i < g.num_nodes(); ++i)
    EXPECT_LT((r.covariances[i] - cov.block<3, 3>(3 * i, 3 * i)).cwiseAbs().maxCoeff(), 1e-10) << "node " << i;
  // chi2 never increases on this mildly nonlinear problem, and the report is per round.
  ASSERT_EQ(r.round_stats.size(), static_cast<std::size_t>(r.rounds));
  for (const RoundStats& s : r.round_stats) EXPECT_LE(s.chi2_after, s.chi2_before * (1 + 1e-12) + 1e-15);
  EXPECT_EQ(r.mahalanobis.relative.size(), g.relative.size());
  EXPECT_EQ(r.mahalanobis.priors.size(), 1u);
  EXPECT_EQ(r.mahalanobis.positions.size(), 1u);
}

TEST(LuMilios, ConsistentChainWithLoopClosureConvergesExactlyWithinFourRounds) {
  const std::vector<Pose2> truth = circle(10);
  PoseGraph g = chain_graph(truth, diagonal_covariance(0.05, 0.01));
  g.add_relative(9, 0, truth[9].between(truth[0]), diagonal_covariance(0.1, 0.02));
  std::mt19937 rng(13);
  for (int i = 1; i < g.num_nodes(); ++i) g.initial_poses[i] = perturb(truth[i], &rng, 0.3, 0.05);
  const OptimizationResult r = optimize(g);  // no absolute constraint: node 0 is held
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.rounds, 4);
  for (int i = 0; i < g.num_nodes(); ++i) expect_pose_near(r.poses[i], truth[i], 1e-9, 1e-9);
  EXPECT_LT(r.round_stats.back().chi2_after, 1e-18);
  EXPECT_GT(r.round_stats.front().chi2_before, 10.0);
}

TEST(LuMilios, NoisyStraightChainWithLoopReachesTheKnownLeastSquaresSolution) {
  // Forward-only noise on a straight drive: odometry 1 m three times, a closure 0 -> 3 of
  // 3.3 m, all with the same isotropic covariance. Headings 0 and y = 0 stay optimal and
  // the 0.3 m misclosure is shared equally by the four constraints: x = 0, 1.075, 2.15, 3.225.
  PoseGraph g;
  for (int k = 0; k < 4; ++k) g.add_node(Pose2(0, 0, 0));
  for (int k = 0; k < 3; ++k) g.add_relative(k, k + 1, Pose2(1.0, 0.0, 0.0), diagonal_covariance(0.1, 0.1));
  g.add_relative(0, 3, Pose2(3.3, 0.0, 0.0), diagonal_covariance(0.1, 0.1));
  g.initial_poses = {Pose2(0, 0, 0), Pose2(1.2, 0.3, 0.2), Pose2(1.8, -0.4, -0.3), Pose2(3.5, 0.5, 0.4)};
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  for (int k = 0; k < 4; ++k) expect_pose_near(r.poses[k], Pose2(1.075 * k, 0.0, 0.0), 1e-9, 1e-9);
  for (double d : r.mahalanobis.relative) EXPECT_NEAR(d, 0.75, 1e-9);  // 0.075 m / 0.1 m
  EXPECT_NEAR(r.round_stats.back().chi2_after, 4 * 0.75 * 0.75, 1e-9);
}

TEST(LuMilios, NoisySquareLoopIsTheDenseSolutionAndStationary) {
  // A square driven counter-clockwise with noisy sides: no closed form once the lateral
  // and heading components trade against the forward ones, so: the dense Gauss-Newton
  // answer, no further Gauss-Newton step, and close to the rectangle of averaged opposite sides.
  const double side[4] = {10.3, 9.9, 9.7, 10.2};
  PoseGraph g;
  for (int k = 0; k < 4; ++k) g.add_node(Pose2(0, 0, 0));
  for (int k = 0; k < 4; ++k)
    g.add_relative(k, (k + 1) % 4, Pose2(side[k], 0.0, kPi / 2), diagonal_covariance(0.1, 0.01));
  g.initial_poses = {Pose2(0, 0, 0), Pose2(10.3, 0.4, 1.4), Pose2(10.1, 9.6, 3.0), Pose2(-0.3, 10.4, -1.7)};
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  std::vector<bool> fixed(4, false);
  fixed[0] = true;
  std::vector<Pose2> dense = g.initial_poses;
  for (int k = 0; k < 20; ++k)
    dense = testing::apply_dense_update(dense, fixed, testing::dense_update(g, dense, fixed));
  for (int k = 0; k < 4; ++k) expect_pose_near(r.poses[k], dense[k], 1e-9, 1e-9);
  EXPECT_LT(testing::dense_update(g, r.poses, fixed).cwiseAbs().maxCoeff(), 1e-9);  // nothing left to move
  const double a = (side[0] + side[2]) / 2, b = (side[1] + side[3]) / 2;
  expect_pose_near(r.poses[2], Pose2(a, b, kPi), 0.3, 0.05);
  EXPECT_GT(std::abs(r.poses[2].heading), 3.0);  // across the +-pi cut
}

TEST(LuMilios, PosePriorsGeoReferenceAChainDrivenInAnotherFrame) {
  std::vector<Pose2> truth;
  for (int k = 0; k < 6; ++k) truth.push_back(Pose2(500.0, -200.0, 2.5) * Pose2(4.0 * k, 0.3 * k * k, 0.1 * k));
  PoseGraph g = chain_graph(truth, diagonal_covariance(0.05, 0.01));
  g.initial_poses = dead_reckoning(g, Pose2(0, 0, 0));  // odometry frame, far from the map frame
  g.add_prior(0, truth[0], diagonal_covariance(0.1, 0.02));
  g.add_prior(5, truth[5], diagonal_covariance(0.1, 0.02));
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.fixed_nodes.empty());
  for (int i = 0; i < g.num_nodes(); ++i) expect_pose_near(r.poses[i], truth[i], 1e-8, 1e-9);
}

TEST(LuMilios, GpsPositionFixesWithRobotFrameOffsetsAnchorTheChain) {
  std::vector<Pose2> truth;
  for (int k = 0; k < 7; ++k) truth.push_back(Pose2(100.0, 50.0, -2.0) * Pose2(3.0 * k, 0.0, 0.15 * k));
  PoseGraph g = chain_graph(truth, diagonal_covariance(0.05, 0.01));
  g.initial_poses = dead_reckoning(g, Pose2(0, 0, 0));
  // The vehicle moved 1.2 m forward and 0.4 m left between a frame and its fix.
  const Eigen::Vector2d offset(1.2, 0.4);
  for (int node : {0, 3, 6})
    g.add_position(node, offset, truth[node].transform(offset), Eigen::Matrix2d::Identity() * 0.01);
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  for (int i = 0; i < g.num_nodes(); ++i) expect_pose_near(r.poses[i], truth[i], 1e-8, 1e-9);
  for (double d : r.mahalanobis.positions) EXPECT_LT(d, 1e-8);
  // Without the offset the same fixes would pull the chain off the truth.
  PoseGraph wrong = g;
  for (auto& p : wrong.positions) p.offset_in_robot_m.setZero();
  EXPECT_GT(max_translation_error(optimize(wrong).poses, truth), 0.5);
}

TEST(LuMilios, WithoutAbsoluteConstraintsTheFirstNodeIsHeld) {
  std::vector<Pose2> truth;
  for (int k = 0; k < 5; ++k) truth.push_back(Pose2(7.0, 3.0, 1.0) * Pose2(2.0 * k, 0.5 * k, 0.2 * k));
  PoseGraph g = chain_graph(truth, diagonal_covariance(0.05, 0.01));
  std::mt19937 rng(14);
  for (int i = 1; i < 5; ++i) g.initial_poses[i] = perturb(truth[i], &rng, 0.2, 0.05);
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.fixed_nodes, std::vector<int>{0});
  expect_pose_near(r.poses[0], truth[0], 1e-15, 1e-15);
  for (int i = 1; i < 5; ++i) expect_pose_near(r.poses[i], truth[i], 1e-9, 1e-9);
  EXPECT_LT(r.covariances[0].cwiseAbs().maxCoeff(), 1e-300);
  EXPECT_GT(r.covariances[1].trace(), 0.0);

  OptimizerConfig config;
  config.fixed_nodes = {3};
  g.initial_poses[3] = Pose2(-4.0, 1.0, 0.5);  // held here; the rest follows rigidly
  const OptimizationResult held = optimize(g, config);
  ASSERT_TRUE(held.ok()) << held.message;
  ASSERT_EQ(held.fixed_nodes, std::vector<int>{3});
  expect_pose_near(held.poses[3], Pose2(-4.0, 1.0, 0.5), 1e-15, 1e-15);
  for (int i = 0; i < 5; ++i) expect_pose_near(held.poses[3] * truth[3].between(truth[i]), held.poses[i], 1e-9, 1e-9);
}

}  // namespace
}  // namespace umbra::optimization
