// Repeated solves of the map optimisation (Yang et al. 2011, section 3.4): PoseOptimizer
// keeps the symbolic analysis between calls whose normal matrix has the same pattern and
// gives optimize()'s answer; the factorisation kinds agree; the parts of a call are timed.
#include <gtest/gtest.h>

#include <random>

#include "optimization/graph_fixtures.hpp"
#include "optimization/lu_milios.hpp"

namespace umbra::optimization {
namespace {

using testing::diagonal_covariance;
using testing::perturb;

// `laps` times round a circle of `per_lap` poses: odometry to the next two poses, a loop
// closure every 5 poses to the pose one lap earlier, a prior on the first pose and GPS
// positions on the last two; noisy measurements, dead-reckoned start.
PoseGraph laps_graph(int per_lap, int laps, unsigned seed) {
  std::mt19937 rng(seed);
  const int n = per_lap * laps;
  std::vector<Pose2> truth;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * kPi * k / per_lap, r = 20.0 + 0.5 * std::sin(0.3 * k);
    truth.emplace_back(r * std::cos(a), r * std::sin(a), wrap_angle(a + kPi / 2));
  }
  PoseGraph g;
  for (const Pose2& p : truth) g.add_node(p);
  for (int i = 0; i < n; ++i)
    for (int d = 1; d <= 2 && i + d < n; ++d)
      g.add_relative(i, i + d, perturb(truth[i].between(truth[i + d]), &rng, 0.02, 0.002),
                     diagonal_covariance(0.02, 0.002));
  for (int j = per_lap; j < n; j += 5)
    g.add_relative(j - per_lap, j, perturb(truth[j - per_lap].between(truth[j]), &rng, 0.03, 0.003),
                   diagonal_covariance(0.03, 0.003), RobustKernel::cauchy(3.0));
  g.add_prior(0, truth[0], diagonal_covariance(0.05, 0.01));
  g.add_position(n - 1, {0.5, 0.0}, truth[n - 1].transform({0.5, 0.0}), Eigen::Matrix2d::Identity() * 0.01);
  g.add_position(n - 2, {0.5, 0.0}, truth[n - 2].transform({0.5, 0.0}), Eigen::Matrix2d::Identity() * 0.01);
  for (auto& p : g.initial_poses) p = perturb(p, &rng, 0.3, 0.02);
  return g;
}

void expect_same_result(const OptimizationResult& a, const OptimizationResult& b, double tol) {
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.rounds, b.rounds);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  double worst_m = 0.0, worst_rad = 0.0, worst_cov = 0.0;
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    worst_m = std::max(worst_m, translation_distance(a.poses[i], b.poses[i]));
    worst_rad = std::max(worst_rad, heading_distance(a.poses[i], b.poses[i]));
  }
  ASSERT_EQ(a.covariances.size(), b.covariances.size());
  for (std::size_t i = 0; i < a.covariances.size(); ++i)
    worst_cov = std::max(worst_cov, (a.covariances[i] - b.covariances[i]).cwiseAbs().maxCoeff() /
                                        std::max(1e-12, b.covariances[i].cwiseAbs().maxCoeff()));
  EXPECT_LT(worst_m, tol);
  EXPECT_LT(worst_rad, tol);
  EXPECT_LT(worst_cov, tol) << "largest relative covariance difference";
}

TEST(PoseOptimizer, SecondCallOnTheSameGraphReusesTheAnalysisAndGivesTheSameAnswer) {
  const PoseGraph g = laps_graph(40, 3, 1);
  const OptimizationResult fresh = optimize(g);
  EXPECT_FALSE(fresh.analysis_reused);
  PoseOptimizer optimizer;
  const OptimizationResult first = optimizer.optimize(g);
  const OptimizationResult second = optimizer.optimize(g);
  EXPECT_FALSE(first.analysis_reused);
  EXPECT_TRUE(second.analysis_reused);
  EXPECT_EQ(optimizer.calls(), 2);
  EXPECT_EQ(optimizer.reused_analyses(), 1);
  EXPECT_LE(second.times.analyze_s, 0.0);  // never measured: no analysis ran
  expect_same_result(first, fresh, 1e-12);
  expect_same_result(second, fresh, 1e-12);
}

TEST(PoseOptimizer, SamePatternOtherValuesIsReusedAndMatchesAFreshSolve) {
  PoseOptimizer optimizer;
  ASSERT_TRUE(optimizer.optimize(laps_graph(40, 3, 1)).ok());
  PoseGraph other = laps_graph(40, 3, 2);  // same links, other noise and start
  other.relative[7].covariance *= 4.0;
  const OptimizationResult reused = optimizer.optimize(other);
  EXPECT_TRUE(reused.analysis_reused);
  expect_same_result(reused, optimize(other), 1e-9);
}

TEST(PoseOptimizer, AnotherPatternOrOtherSolverOptionsAreAnalysedAfresh) {
  PoseOptimizer optimizer;
  const PoseGraph g = laps_graph(40, 3, 1);
  ASSERT_TRUE(optimizer.optimize(g).ok());
  PoseGraph more = g;  // one more linked pair
  more.add_relative(3, 60, g.initial_poses[3].between(g.initial_poses[60]), diagonal_covariance(1.0, 0.1));
  const OptimizationResult r = optimizer.optimize(more);
  EXPECT_FALSE(r.analysis_reused);
  expect_same_result(r, optimize(more), 1e-12);
  PoseGraph duplicate = more;  // a second link between an already linked pair: same pattern
  duplicate.add_relative(60, 3, more.initial_poses[60].between(more.initial_poses[3]), diagonal_covariance(1.0, 0.1));
  EXPECT_TRUE(optimizer.optimize(duplicate).analysis_reused);
  OptimizerConfig config;
  config.ordering = CholeskyOrdering::kAmd;
  EXPECT_FALSE(optimizer.optimize(duplicate, config).analysis_reused);
  OptimizerConfig held;
  held.fixed_nodes = {5};  // node 5 leaves the variables: another matrix
  EXPECT_FALSE(optimizer.optimize(duplicate, held).analysis_reused);
  EXPECT_EQ(optimizer.reused_analyses(), 1);
}

TEST(PoseOptimizer, AFailedCallLeavesNoAnalysisBehind) {
  PoseOptimizer optimizer;
  const PoseGraph g = laps_graph(40, 3, 1);
  ASSERT_TRUE(optimizer.optimize(g).ok());
  PoseGraph bad = g;
  bad.relative[0].covariance(0, 0) = -1.0;
  EXPECT_EQ(optimizer.optimize(bad).status, OptimizationStatus::kInvalidInput);
  EXPECT_FALSE(optimizer.optimize(g).analysis_reused);
}

TEST(PoseOptimizer, EveryFactorisationKindGivesTheSamePosesAndCovariances) {
  const PoseGraph g = laps_graph(60, 4, 3);
  OptimizerConfig simplicial;
  simplicial.cholesky = CholeskyMethod::kSimplicial;
  const OptimizationResult reference = optimize(g, simplicial);
  for (CholeskyMethod method : {CholeskyMethod::kSupernodal, CholeskyMethod::kAuto}) {
    OptimizerConfig config;
    config.cholesky = method;
    expect_same_result(optimize(g, config), reference, 1e-9);
  }
}

TEST(PoseOptimizer, CovariancesOfSupernodalFactorsMatchTheDenseInverse) {
  const PoseGraph g = laps_graph(30, 3, 4);
  OptimizerConfig config;
  config.cholesky = CholeskyMethod::kSupernodal;
  const OptimizationResult r = optimize(g, config);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<bool> fixed(g.initial_poses.size(), false);
  const Eigen::MatrixXd inverse = testing::dense_inverse(testing::dense_system(g, r.poses, fixed).h);
  for (int i = 0; i < g.num_nodes(); ++i) {
    const Eigen::Matrix3d expected = inverse.block<3, 3>(3 * i, 3 * i);
    EXPECT_LT((r.covariances[i] - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff()) << i;
  }
}

TEST(PoseOptimizer, ThePartsOfACallAreTimedAndAddUpToLessThanTheWhole) {
  const OptimizationResult r = optimize(laps_graph(40, 3, 1));
  ASSERT_TRUE(r.ok());
  const OptimizationTimes& t = r.times;
  for (double part : {t.setup_s, t.analyze_s, t.build_s, t.factorize_s, t.solve_s, t.covariance_s, t.evaluate_s})
    EXPECT_GE(part, 0.0);
  EXPECT_GT(t.build_s, 0.0);
  EXPECT_GT(t.factorize_s, 0.0);
  EXPECT_GT(t.covariance_s, 0.0);
  EXPECT_LE(t.setup_s + t.analyze_s + t.build_s + t.factorize_s + t.solve_s + t.covariance_s + t.evaluate_s,
            t.total_s + 1e-9);
}

}  // namespace
}  // namespace umbra::optimization
