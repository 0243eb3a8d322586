// Robust kernels in the map optimisation (Yang et al. 2011, section 3.4; the paper drops
// untrusted registrations before optimising, a kernel also bounds the ones that slip
// through): a gross outlier loop closure pulls the plain solution, not the Cauchy one.
#include <gtest/gtest.h>

#include <random>

#include "optimization/graph_fixtures.hpp"
#include "optimization/lu_milios.hpp"

namespace umbra::optimization {
namespace {

using testing::diagonal_covariance;
using testing::max_translation_error;

struct OutlierCase {
  std::vector<Pose2> truth;
  PoseGraph graph;
  int outlier = -1;  ///< index in graph.relative
};

// A 20-pose figure of a rounded rectangle, slightly noisy odometry (seeded), three good
// loop closures and one closure that is 6 m and 0.5 rad wrong.
OutlierCase outlier_case(const RobustKernel& loop_kernel) {
  OutlierCase c;
  for (int k = 0; k < 20; ++k) {
    const double a = 2.0 * kPi * k / 20;
    c.truth.emplace_back(15.0 * std::cos(a), 8.0 * std::sin(a), wrap_angle(a + kPi / 2));
  }
  c.graph = testing::chain_graph(c.truth, diagonal_covariance(0.05, 0.01));
  std::mt19937 rng(21);
  for (auto& r : c.graph.relative) r.measurement = testing::perturb(r.measurement, &rng, 0.02, 0.004);
  c.graph.initial_poses = testing::dead_reckoning(c.graph, c.truth[0]);
  const Eigen::Matrix3d loop = diagonal_covariance(0.05, 0.01);
  for (auto [i, j] : {std::pair{19, 0}, {15, 5}, {12, 8}})
    c.graph.add_relative(i, j, c.truth[i].between(c.truth[j]), loop, loop_kernel);
  c.outlier = c.graph.add_relative(17, 3, c.truth[17].between(c.truth[3]) * Pose2(6.0, -2.0, 0.5), loop, loop_kernel);
  return c;
}

TEST(RobustKernel, CauchyKeepsTheGoodSolutionThatAnOutlierPullsAway) {
  // Reference: the same graph without the outlier, no kernel.
  OutlierCase clean = outlier_case(RobustKernel::none());
  clean.graph.relative.pop_back();
  const OptimizationResult reference = optimize(clean.graph);
  ASSERT_TRUE(reference.ok()) << reference.message;
  ASSERT_LT(max_translation_error(reference.poses, clean.truth), 0.2);

  const OutlierCase plain = outlier_case(RobustKernel::none());
  const OptimizationResult pulled = optimize(plain.graph);
  ASSERT_TRUE(pulled.ok()) << pulled.message;
  EXPECT_GT(max_translation_error(pulled.poses, reference.poses), 1.0);

  OptimizerConfig config;
  config.max_rounds = 50;
  const OutlierCase robust = outlier_case(RobustKernel::cauchy(3.0));
  const OptimizationResult kept = optimize(robust.graph, config);
  ASSERT_TRUE(kept.ok()) << kept.message;
  EXPECT_TRUE(kept.converged);
  EXPECT_LT(max_translation_error(kept.poses, reference.poses), 0.02);
  // The outlier stands out in the per-constraint report; the good closures do not.
  EXPECT_GT(kept.mahalanobis.relative[robust.outlier], 50.0);
  for (int k = 19; k < robust.outlier; ++k) EXPECT_LT(kept.mahalanobis.relative[k], 3.0) << k;
  // The robust cost is reported next to chi2 and is far smaller with the outlier down-weighted.
  EXPECT_LT(kept.round_stats.back().robust_cost_after, 0.1 * kept.round_stats.back().chi2_after);
}

TEST(RobustKernel, HuberWithAHugeScaleIsThePlainSolution) {
  const OptimizationResult plain = optimize(outlier_case(RobustKernel::none()).graph);
  const OptimizationResult huber = optimize(outlier_case(RobustKernel::huber(1e6)).graph);
  ASSERT_TRUE(plain.ok() && huber.ok());
  EXPECT_LT(max_translation_error(plain.poses, huber.poses), 1e-9);
}

}  // namespace
}  // namespace umbra::optimization
