// Covariance calibration (mapping/covariance_calibration.hpp) on synthetic networks
// whose link noise is known: the calibrated marginals match the true spread, and the
// registrations of one scan count as one when their errors are shared.
#include "mapping/covariance_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optimization/pose_graph.hpp"

namespace umbra::mapping {
namespace {

using Kind = NetworkEdge::Kind;

Eigen::Matrix3d diagonal(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

// A gently curving path, one metre a step.
std::vector<Pose2> path(int n) {
  std::vector<Pose2> truth(1, Pose2());
  for (int k = 1; k < n; ++k) truth.push_back(truth.back() * Pose2(1.0, 0.0, 0.004));
  return truth;
}

Pose2 noisy(const Pose2& p, const Eigen::Matrix3d& covariance, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return p * Pose2(std::sqrt(covariance(0, 0)) * n(*rng), std::sqrt(covariance(1, 1)) * n(*rng),
                   std::sqrt(covariance(2, 2)) * n(*rng));
}

// The graph of `links` over nodes started at `poses`, each link's covariance times `scale`
// (node 0 holds the gauge).
optimization::PoseGraph graph_of(const std::vector<Pose2>& poses, const std::vector<Link>& links, double scale) {
  optimization::PoseGraph g;
  for (const auto& p : poses) g.add_node(p);
  for (const auto& l : links) g.add_relative(l.from, l.to, l.measurement, scale * l.covariance);
  return g;
}

optimization::OptimizerConfig with_covariances(bool on) {
  optimization::OptimizerConfig oc;
  oc.compute_covariances = on;
  return oc;
}

// K independent registrations between consecutive poses, each with noise `truth_cov`,
// claiming `claimed_cov`.
std::vector<Link> parallel_links(const std::vector<Pose2>& truth, int k_links, const Eigen::Matrix3d& truth_cov,
                                 const Eigen::Matrix3d& claimed_cov, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Link> links;
  for (std::size_t i = 1; i < truth.size(); ++i)
    for (int j = 0; j < k_links; ++j) {
      const Pose2 m = noisy(truth[i - 1].between(truth[i]), truth_cov, &rng);
      links.push_back({static_cast<int>(i - 1), static_cast<int>(i), m, claimed_cov, Kind::kSequential});
    }
  return links;
}

TEST(CovarianceCalibration, TheVarianceFactorIsTheResidualsMedianOverChiSquare) {
  std::mt19937 rng(5);
  std::chi_squared_distribution<double> chi2(3.0);
  std::vector<Link> links;
  std::vector<double> mahalanobis;
  for (int i = 0; i < 4000; ++i) {
    links.push_back({i, i + 1, Pose2(), Eigen::Matrix3d::Identity(), Kind::kSequential});
    mahalanobis.push_back(std::sqrt(2.5 * chi2(rng)));
    links.push_back({i, i + 1, Pose2(), Eigen::Matrix3d::Identity(), Kind::kOdometry});
    mahalanobis.push_back(100.0);  // odometry residuals say nothing about registration
  }
  EXPECT_NEAR(registration_variance_factor(links, mahalanobis), 2.5, 0.1);
  EXPECT_NEAR(registration_variance_factor(links, mahalanobis, 0.5), 5.0, 0.2);
  EXPECT_DOUBLE_EQ(registration_variance_factor({}, {}), 1.0);
}

TEST(CovarianceCalibration, CalibratedSigmasMatchTheTrueSpreadOfIndependentLinks) {
  // 4 links between each pair of consecutive poses; their noise is 3x what they claim.
  const std::vector<Pose2> truth = path(300);
  const Eigen::Matrix3d truth_cov = diagonal(0.02, 0.002);
  const std::vector<Link> links = parallel_links(truth, 4, truth_cov, truth_cov / 9.0, 11);

  CovarianceCalibrationConfig config;
  config.shared_scan_errors = false;  // the links' errors are independent here
  double scale = 1.0;
  const int rounds = calibrate_registration(links, config, &scale, [&] {
    return optimization::optimize(graph_of(truth, links, scale), with_covariances(false));
  });
  EXPECT_GE(rounds, 1);
  EXPECT_LE(rounds, config.rounds);

  const optimization::PoseGraph solved_graph = graph_of(truth, links, scale);
  const optimization::OptimizerConfig oc = with_covariances(true);
  optimization::OptimizationResult r = optimization::optimize(solved_graph, oc);
  ASSERT_TRUE(r.ok());
  const optimization::OptimizationResult plain = r;
  shared_error_covariances(solved_graph, links, oc, config, &r);

  // The true spread: the same estimate's covariance under the true noise.
  const optimization::OptimizationResult exact = optimization::optimize(graph_of(r.poses, links, 9.0), oc);
  ASSERT_TRUE(exact.ok());
  for (int node : {50, 150, 299}) {
    const auto k = static_cast<std::size_t>(node);
    const double claimed = r.covariances[k].topLeftCorner<2, 2>().trace();
    const double spread = exact.covariances[k].topLeftCorner<2, 2>().trace();
    EXPECT_NEAR(std::sqrt(claimed / spread), 1.0, 0.04) << "node " << node;
    EXPECT_NEAR(std::sqrt(r.covariances[k](2, 2) / exact.covariances[k](2, 2)), 1.0, 0.04) << "node " << node;
    // The median alone (the solves' weights) understates it by the links' redundancy 3/4.
    EXPECT_NEAR(plain.covariances[k].trace() / r.covariances[k].trace(), 0.75, 0.05) << "node " << node;
  }
}

TEST(CovarianceCalibration, RegistrationsOfOneScanWithASharedErrorHoldItAsOneDoes) {
  // Three registrations of each scan that all make the same error: together they know
  // no more than one of them.
  const std::vector<Pose2> truth = path(60);
  const Eigen::Matrix3d c = diagonal(0.03, 0.003);
  const std::vector<Link> one = parallel_links(truth, 1, c, c, 3);
  std::vector<Link> three;
  for (const auto& l : one)
    for (int j = 0; j < 3; ++j) three.push_back(l);

  CovarianceCalibrationConfig config;
  config.enabled = false;
  const optimization::OptimizerConfig oc = with_covariances(true);
  const optimization::OptimizationResult single = optimization::optimize(graph_of(truth, one, 1.0), oc);
  const optimization::PoseGraph g = graph_of(truth, three, 1.0);
  optimization::OptimizationResult shared = optimization::optimize(g, oc);
  ASSERT_TRUE(single.ok());
  ASSERT_TRUE(shared.ok());
  const optimization::OptimizationResult counted = shared;
  shared_error_covariances(g, three, oc, config, &shared);
  for (std::size_t k = 1; k < truth.size(); ++k) {
    EXPECT_NEAR(shared.covariances[k](0, 0), single.covariances[k](0, 0), 1e-9 + 1e-6 * single.covariances[k](0, 0));
    EXPECT_NEAR(shared.covariances[k](1, 1), single.covariances[k](1, 1), 1e-9 + 1e-6 * single.covariances[k](1, 1));
    EXPECT_NEAR(shared.covariances[k](2, 2), single.covariances[k](2, 2), 1e-12 + 1e-6 * single.covariances[k](2, 2));
    // Counted as independent they would claim three times the information.
    EXPECT_NEAR(counted.covariances[k](1, 1) / single.covariances[k](1, 1), 1.0 / 3.0, 1e-6);
  }
}

TEST(CovarianceCalibration, SharedErrorFactorsCountTheRegistrationsOfEachScan) {
  const Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
  const std::vector<Link> links = {
      {0, 1, Pose2(), c, Kind::kSequential}, {0, 2, Pose2(), c, Kind::kSequential},
      {1, 2, Pose2(), c, Kind::kSequential}, {1, 2, Pose2(), c, Kind::kOdometry},
      {2, 5, Pose2(), c, Kind::kLoop},       {5, 3, Pose2(), c, Kind::kDense},
  };
  EXPECT_EQ(shared_error_factors(links), (std::vector<double>{1.0, 2.0, 2.0, 1.0, 2.0, 2.0}));
}

TEST(CovarianceCalibration, TheRedundancyOfParallelLinksIsOneMinusOneOverTheirNumber) {
  const std::vector<Pose2> truth = path(20);
  const Eigen::Matrix3d c = diagonal(0.02, 0.002);
  const std::vector<Link> links = parallel_links(truth, 4, c, c, 9);
  const optimization::OptimizationResult r =
      optimization::optimize(graph_of(truth, links, 1.0), with_covariances(false));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(registration_redundancy(links, r), 0.75, 1e-12);
}

TEST(CovarianceCalibration, DisabledItLeavesTheScaleAndTheCovariancesAsTheyAre) {
  const std::vector<Pose2> truth = path(20);
  const Eigen::Matrix3d c = diagonal(0.02, 0.002);
  const std::vector<Link> links = parallel_links(truth, 2, c, c / 4.0, 2);
  CovarianceCalibrationConfig config;
  config.enabled = false;
  config.shared_scan_errors = false;
  double scale = 1.0;
  int solves = 0;
  EXPECT_EQ(calibrate_registration(links, config, &scale, [&] { return ++solves, optimization::OptimizationResult(); }), 0);
  EXPECT_EQ(solves, 0);
  EXPECT_DOUBLE_EQ(scale, 1.0);
  const optimization::PoseGraph g = graph_of(truth, links, 1.0);
  optimization::OptimizationResult r = optimization::optimize(g, with_covariances(true));
  const auto before = r.covariances;
  shared_error_covariances(g, links, with_covariances(true), config, &r);
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_TRUE(before[k].isApprox(r.covariances[k]));
}

}  // namespace
}  // namespace umbra::mapping
