// Gauge, connectivity, bad input and heading wrap in the map optimisation (Yang et al.
// 2011, section 3.4): every connected part of the constraint network needs an anchor.
#include "optimization/gauge.hpp"

#include <gtest/gtest.h>

#include <random>

#include "optimization/graph_fixtures.hpp"
#include "optimization/lu_milios.hpp"

namespace umbra::optimization {
namespace {

using testing::chain_graph;
using testing::diagonal_covariance;
using testing::expect_pose_near;

std::vector<Pose2> line(int n, const Pose2& start) {
  std::vector<Pose2> poses;
  for (int k = 0; k < n; ++k) poses.push_back(start * Pose2(2.0 * k, 0.0, 0.05 * k));
  return poses;
}

// Two chains of 4 nodes with no constraint between them (nodes 0-3 and 4-7).
PoseGraph two_parts() {
  const std::vector<Pose2> a = line(4, Pose2(0, 0, 0)), b = line(4, Pose2(50, 0, 1));
  PoseGraph g = chain_graph(a, diagonal_covariance(0.05, 0.01));
  for (const Pose2& p : b) g.add_node(p);
  for (int i = 4; i < 7; ++i) g.add_relative(i, i + 1, b[i - 4].between(b[i - 3]), diagonal_covariance(0.05, 0.01));
  return g;
}

TEST(Gauge, DisconnectedGraphIsReportedNotSolved) {
  const PoseGraph g = two_parts();
  const OptimizationResult r = optimize(g);
  EXPECT_EQ(r.status, OptimizationStatus::kDisconnected);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.num_components, 2);
  EXPECT_NE(r.message.find("node 4"), std::string::npos) << r.message;
  EXPECT_EQ(r.rounds, 0);
  ASSERT_EQ(r.poses.size(), g.initial_poses.size());  // the initial poses, untouched
  expect_pose_near(r.poses[5], g.initial_poses[5], 1e-15, 1e-15);
}

TEST(Gauge, IsolatedNodeIsReported) {
  PoseGraph g = chain_graph(line(3, Pose2()), diagonal_covariance(0.05, 0.01));
  g.add_node(Pose2(9, 9, 0));
  const OptimizationResult r = optimize(g);
  EXPECT_EQ(r.status, OptimizationStatus::kDisconnected);
  EXPECT_NE(r.message.find("node 3"), std::string::npos) << r.message;
}

TEST(Gauge, PartsAnchoredEachOnTheirOwnAreSolved) {
  PoseGraph g = two_parts();
  g.add_prior(0, g.initial_poses[0], diagonal_covariance(0.1, 0.01));
  g.add_prior(7, g.initial_poses[7], diagonal_covariance(0.1, 0.01));
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.num_components, 2);
  EXPECT_TRUE(r.converged);
}

TEST(Gauge, OneGpsPointLeavesTheRotationFree) {
  PoseGraph g = chain_graph(line(5, Pose2()), diagonal_covariance(0.05, 0.01));
  g.add_position(2, {0.0, 0.0}, {4.0, 0.0}, Eigen::Matrix2d::Identity());
  g.add_position(2, {0.0, 0.0}, {4.0, 0.5}, Eigen::Matrix2d::Identity());  // same point, 0.5 m away: still one
  const OptimizationResult r = optimize(g);
  EXPECT_EQ(r.status, OptimizationStatus::kUnderconstrained);
  EXPECT_NE(r.message.find("one point"), std::string::npos) << r.message;
  // A fix of another node, far enough away, anchors it.
  g.add_position(4, {0.0, 0.0}, {8.0, 0.0}, Eigen::Matrix2d::Identity());
  EXPECT_TRUE(optimize(g).ok());
}

TEST(Gauge, AnalysisLabelsPartsAndFixedNodes) {
  OptimizerConfig config;
  config.fixed_nodes = {5, 1, 5};
  const GaugeAnalysis a = analyze_gauge(two_parts(), config);
  EXPECT_EQ(a.status, GaugeStatus::kOk);
  EXPECT_EQ(a.num_components, 2);
  EXPECT_EQ(a.fixed_nodes, (std::vector<int>{1, 5}));
  EXPECT_EQ(a.component_of_node, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_TRUE(a.fixed[5]);
  EXPECT_FALSE(a.fixed[0]);  // explicit fixed nodes replace the automatic one
  config.fixed_nodes = {8};
  EXPECT_EQ(analyze_gauge(two_parts(), config).status, GaugeStatus::kInvalidFixedNode);
  EXPECT_EQ(optimize(two_parts(), config).status, OptimizationStatus::kInvalidInput);
}

TEST(Gauge, AllNodesFixedIsTriviallyConverged) {
  OptimizerConfig config;
  config.fixed_nodes = {0, 1, 2};
  const OptimizationResult r = optimize(chain_graph(line(3, Pose2()), diagonal_covariance(0.05, 0.01)), config);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.rounds, 0);
  ASSERT_EQ(r.covariances.size(), 3u);
  EXPECT_LT(r.mahalanobis.relative[0], 1e-12);
}

TEST(Gauge, BadInputIsReportedWithTheElement) {
  PoseGraph g = chain_graph(line(3, Pose2()), diagonal_covariance(0.05, 0.01));
  g.relative[1].to = 7;
  OptimizationResult r = optimize(g);
  EXPECT_EQ(r.status, OptimizationStatus::kInvalidInput);
  EXPECT_NE(r.message.find("relative[1]"), std::string::npos) << r.message;

  g = chain_graph(line(3, Pose2()), diagonal_covariance(0.05, 0.01));
  g.add_prior(1, Pose2(), Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal());
  r = optimize(g);
  EXPECT_EQ(r.status, OptimizationStatus::kInvalidInput);
  EXPECT_NE(r.message.find("prior[0]: covariance"), std::string::npos) << r.message;

  g = chain_graph(line(3, Pose2()), diagonal_covariance(0.05, 0.01));
  g.relative[0].kernel = RobustKernel::cauchy(-1.0);
  EXPECT_EQ(optimize(g).status, OptimizationStatus::kInvalidInput);

  g = chain_graph(line(3, Pose2()), diagonal_covariance(0.05, 0.01));
  g.initial_poses[2].x = std::nan("");
  EXPECT_EQ(optimize(g).status, OptimizationStatus::kInvalidInput);

  EXPECT_TRUE(optimize(PoseGraph{}).ok());  // nothing to do
}

TEST(HeadingWrap, ChainAcrossPlusMinusPiConverges) {
  // Headings around pi; the initial guesses sit on the other side of the cut.
  std::vector<Pose2> truth;
  for (int k = 0; k < 8; ++k) truth.push_back(Pose2(0, 0, kPi - 0.25) * Pose2(2.0 * k, 0.0, 0.1 * k));
  PoseGraph g = chain_graph(truth, diagonal_covariance(0.05, 0.01));
  g.add_relative(7, 1, truth[7].between(truth[1]), diagonal_covariance(0.1, 0.02));
  g.add_prior(0, truth[0], diagonal_covariance(0.05, 0.01));
  std::mt19937 rng(31);
  for (int i = 0; i < 8; ++i) g.initial_poses[i] = testing::perturb(truth[i], &rng, 0.2, 0.04);
  for (const Pose2& p : truth) ASSERT_LT(std::abs(p.heading), kPi + 1e-12);
  ASSERT_GT(truth[2].heading, 3.0);
  ASSERT_LT(truth[3].heading, -3.0);
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.rounds, 5);
  for (int i = 0; i < 8; ++i) {
    expect_pose_near(r.poses[i], truth[i], 1e-8, 1e-9);
    EXPECT_GT(r.poses[i].heading, -kPi);
    EXPECT_LE(r.poses[i].heading, kPi);
  }
}

}  // namespace
}  // namespace umbra::optimization
