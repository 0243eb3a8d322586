// Marginal covariances of the map optimisation (Yang et al. 2011, section 3.4): the 3x3
// diagonal blocks of (G^T C^-1 G)^-1 at the final poses, from CHOLMOD solves.
#include <gtest/gtest.h>

#include "optimization/graph_fixtures.hpp"
#include "optimization/lu_milios.hpp"

namespace umbra::optimization {
namespace {

using testing::diagonal_covariance;

TEST(Covariance, StraightChainGrowsLinearlyInXAndHeading) {
  // A straight chain along x from a held node 0: x_k and heading_k are sums of k
  // independent increments, so var(x_k) = k sx^2 and var(heading_k) = k sh^2 exactly;
  // the lateral variance grows faster (heading errors swing the chain).
  const double sx = 0.05, sy = 0.02, sh = 0.01;
  Eigen::Matrix3d odometry = Eigen::Vector3d(sx * sx, sy * sy, sh * sh).asDiagonal();
  std::vector<Pose2> truth;
  for (int k = 0; k < 12; ++k) truth.emplace_back(1.5 * k, 0.0, 0.0);
  const PoseGraph g = testing::chain_graph(truth, odometry);
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.covariances.size(), truth.size());
  EXPECT_LT(r.covariances[0].norm(), 1e-300);  // the gauge node
  for (int k = 1; k < 12; ++k) {
    const Eigen::Matrix3d& c = r.covariances[k];
    EXPECT_NEAR(c(0, 0), k * sx * sx, 1e-12) << k;
    EXPECT_NEAR(c(2, 2), k * sh * sh, 1e-12) << k;
    EXPECT_GT(c(1, 1), r.covariances[k - 1](1, 1));
    EXPECT_GT(c.trace(), r.covariances[k - 1].trace());
    EXPECT_LT((c - c.transpose()).norm(), 1e-15);
  }
  // Lateral variance by hand: y_k = sum_m (e_y,m + (k - m) * 1.5 e_h,m), m = 1..k.
  const int k = 11;
  double var_y = 0.0;
  for (int m = 1; m <= k; ++m) var_y += sy * sy + (1.5 * (k - m)) * (1.5 * (k - m)) * sh * sh;
  EXPECT_NEAR(r.covariances[k](1, 1), var_y, 1e-12);
}

TEST(Covariance, MatchesDenseInverseBlocksOnACurvedChainWithLoop) {
  std::vector<Pose2> truth;
  for (int k = 0; k < 15; ++k) truth.push_back(Pose2(3.0, -1.0, 0.4) * Pose2(2.0 * k, 0.1 * k * k, 0.2 * k));
  PoseGraph g = testing::chain_graph(truth, diagonal_covariance(0.05, 0.01));
  g.add_relative(14, 2, truth[14].between(truth[2]), diagonal_covariance(0.2, 0.03));
  g.add_prior(0, truth[0], diagonal_covariance(0.3, 0.05));
  const OptimizationResult r = optimize(g);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<bool> fixed(truth.size(), false);
  const Eigen::MatrixXd inv = testing::dense_inverse(testing::dense_system(g, r.poses, fixed).h);
  for (int i = 0; i < 15; ++i) {
    const Eigen::Matrix3d reference = inv.block<3, 3>(3 * i, 3 * i);
    EXPECT_LT((r.covariances[i] - reference).norm(), 1e-10 * reference.norm()) << i;
  }
  EXPECT_GT(r.covariances[14].trace(), r.covariances[1].trace());
  EXPECT_GT(r.covariance_time_s, 0.0);
}

TEST(Covariance, NotComputedWhenNotRequested) {
  const std::vector<Pose2> truth = {Pose2(0, 0, 0), Pose2(1, 0, 0)};
  OptimizerConfig config;
  config.compute_covariances = false;
  const OptimizationResult r = optimize(testing::chain_graph(truth, diagonal_covariance(0.1, 0.1)), config);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.covariances.empty());
}

}  // namespace
}  // namespace umbra::optimization
