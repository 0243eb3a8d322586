// What the map claims in directions its links hardly constrain (mapping/
// covariance_calibration.hpp, part 3): each link's claim covariance in the frames'
// covariances, and the sandwich A^-1 J'WRWJ A^-1 of an estimate that weighs its links by
// other covariances than their errors have.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "core/angles.hpp"
#include "mapping/covariance_calibration.hpp"
#include "optimization/constraints.hpp"
#include "optimization/pose_graph.hpp"

namespace umbra::mapping {
namespace {

using Kind = NetworkEdge::Kind;

Eigen::Matrix3d diagonal(double sx, double sy, double sh) { return Eigen::Vector3d(sx * sx, sy * sy, sh * sh).asDiagonal(); }

optimization::OptimizerConfig with_covariances() {
  optimization::OptimizerConfig oc;
  oc.compute_covariances = true;
  return oc;
}

// Only part 3: no variance level, no covariance intersection.
CovarianceCalibrationConfig claim_only(bool sandwich) {
  CovarianceCalibrationConfig c;
  c.enabled = false;
  c.shared_scan_errors = false;
  c.claim_weak_directions = true;
  c.claim_sandwich = sandwich;
  return c;
}

optimization::PoseGraph graph_of(const std::vector<Pose2>& start, const std::vector<Link>& links) {
  optimization::PoseGraph g;
  for (const auto& p : start) g.add_node(p);
  for (const auto& l : links) g.add_relative(l.from, l.to, l.measurement, l.covariance);
  return g;
}

// A straight corridor along x, 1 m a frame, held at both ends (GPS windows). Registration
// links claim 1 cm along the axis but err by N(-2 cm, 8 cm) there (the slide); their claim
// covariance says 10 cm. Odometry: 4 cm, unbiased noise of 1 cm.
struct Corridor {
  std::vector<Pose2> truth;
  std::vector<Link> links;
  optimization::PoseGraph graph;
};

Corridor corridor(int n, unsigned seed) {
  Corridor c;
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < n; ++k) c.truth.emplace_back(static_cast<double>(k), 0.0, 0.0);
  const Eigen::Matrix3d reg = diagonal(0.01, 0.01, 0.001), odo = diagonal(0.04, 0.02, 0.002);
  for (int k = 1; k < n; ++k) {
    Link r{k - 1, k, Pose2(1.0 - 0.02 + 0.08 * unit(rng), 0.005 * unit(rng), 0.0005 * unit(rng)), reg,
           Kind::kSequential, diagonal(0.10, 0.01, 0.001)};
    Link o{k - 1, k, Pose2(1.0 + 0.01 * unit(rng), 0.005 * unit(rng), 0.0005 * unit(rng)), odo, Kind::kOdometry};
    c.links.push_back(r), c.links.push_back(o);
  }
  c.graph = graph_of(c.truth, c.links);
  c.graph.add_prior(0, c.truth.front(), diagonal(0.01, 0.01, 0.001));
  c.graph.add_prior(n - 1, c.truth.back(), diagonal(0.01, 0.01, 0.001));
  return c;
}

double share_inside_3_sigma_along(const optimization::OptimizationResult& r, const std::vector<Pose2>& truth) {
  int inside = 0;
  for (std::size_t k = 0; k < truth.size(); ++k)
    inside += std::abs(r.poses[k].x - truth[k].x) <= 3.0 * std::sqrt(r.covariances[k](0, 0));
  return static_cast<double>(inside) / static_cast<double>(truth.size());
}

TEST(ClaimCovariance, BiasedCorridorLinksOldClaimExcludesTheTruthNewIncludesIt) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Corridor c = corridor(60, seed);
    const optimization::OptimizationResult estimate = optimization::optimize(c.graph, with_covariances());
    ASSERT_TRUE(estimate.ok());
    optimization::OptimizationResult plain = estimate, sandwich = estimate;
    shared_error_covariances(c.graph, c.links, with_covariances(), claim_only(false), &plain);
    shared_error_covariances(c.graph, c.links, with_covariances(), claim_only(true), &sandwich);
    for (std::size_t k = 0; k < c.truth.size(); ++k) {  // the estimate is what it was
      EXPECT_EQ(plain.poses[k].x, estimate.poses[k].x);
      EXPECT_EQ(sandwich.poses[k].x, estimate.poses[k].x);
    }
    const double before = share_inside_3_sigma_along(estimate, c.truth);
    const double after = share_inside_3_sigma_along(sandwich, c.truth);
    EXPECT_LT(before, 0.5) << "seed " << seed;
    EXPECT_GE(after, 0.95) << "seed " << seed;
    // The plain claim (J'R^-1 J)^-1 counts the odometry as what holds the axis; the
    // estimate follows the links, whose errors are 8 cm: it understates.
    const std::size_t mid = c.truth.size() / 2;
    EXPECT_GT(sandwich.covariances[mid](0, 0), 2.0 * plain.covariances[mid](0, 0)) << "seed " << seed;
    EXPECT_GT(plain.covariances[mid](0, 0), 4.0 * estimate.covariances[mid](0, 0)) << "seed " << seed;
    // Across the corridor nothing changes: the claim is the covariance there.
    EXPECT_NEAR(sandwich.covariances[mid](1, 1), estimate.covariances[mid](1, 1), 1e-3 * estimate.covariances[mid](1, 1));
  }
}

// Dense reference: A = J'WJ and B = J'W R W J over every constraint, A^-1 B A^-1.
std::vector<Eigen::Matrix3d> dense_sandwich(const optimization::PoseGraph& g, const std::vector<Link>& links,
                                            const std::vector<Pose2>& at, int fixed) {
  const int n = g.num_nodes(), dim = 3 * (n - 1);
  auto col = [&](int node) { return 3 * (node < fixed ? node : node - 1); };
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(dim, dim), B = Eigen::MatrixXd::Zero(dim, dim);
  for (std::size_t i = 0; i < g.relative.size(); ++i) {
    const auto& c = g.relative[i];
    const auto lin = optimization::linearize(c, at[static_cast<std::size_t>(c.from)], at[static_cast<std::size_t>(c.to)]);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, dim);
    if (c.from != fixed) J.block<3, 3>(0, col(c.from)) = lin.jacobian_from;
    if (c.to != fixed) J.block<3, 3>(0, col(c.to)) = lin.jacobian_to;
    const Eigen::Matrix3d W = c.covariance.ldlt().solve(Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d R = links[i].claim_covariance.isZero(0.0) ? links[i].covariance : links[i].claim_covariance;
    A += J.transpose() * W * J;
    B += J.transpose() * (W * R * W) * J;
  }
  const Eigen::LDLT<Eigen::MatrixXd> a(A);
  const Eigen::MatrixXd Ainv_B = a.solve(B);
  const Eigen::MatrixXd S = a.solve(Ainv_B.transpose());
  std::vector<Eigen::Matrix3d> out(static_cast<std::size_t>(n), Eigen::Matrix3d::Zero());
  for (int k = 0; k < n; ++k)
    if (k != fixed) out[static_cast<std::size_t>(k)] = S.block<3, 3>(col(k), col(k));
  return out;
}

TEST(ClaimCovariance, SandwichMatchesADenseReferenceOnASmallGraph) {
  // A loop of 8 frames with cross links; some registrations claim wider than they are
  // weighed by, in a general direction. Node 0 holds the gauge.
  std::mt19937 rng(17);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<Pose2> truth;
  for (int k = 0; k < 8; ++k) {
    const double a = 2.0 * kPi * k / 8.0;
    truth.emplace_back(4.0 * std::cos(a), 4.0 * std::sin(a), a + kPi / 2.0);
  }
  std::vector<Link> links;
  auto add = [&](int i, int j, Kind kind, double widen) {
    Link l{i, j, truth[static_cast<std::size_t>(i)].between(truth[static_cast<std::size_t>(j)]) *
                     Pose2(0.02 * unit(rng), 0.02 * unit(rng), 0.002 * unit(rng)),
           diagonal(0.02, 0.03, 0.003), kind};
    if (widen > 0.0) {
      const Eigen::Vector3d u = Eigen::Vector3d(0.8, -0.6, 0.05).normalized();
      l.claim_covariance = l.covariance + widen * u * u.transpose();
    }
    links.push_back(l);
  };
  for (int k = 0; k < 8; ++k) add(k, (k + 1) % 8, Kind::kSequential, k % 3 == 0 ? 0.04 : 0.0);
  for (int k = 0; k < 8; ++k) add(k, (k + 1) % 8, Kind::kOdometry, 0.0);
  add(1, 5, Kind::kLoop, 0.25), add(2, 6, Kind::kDense, 0.01), add(3, 7, Kind::kSequential, 0.0);
  std::vector<Pose2> start = truth;
  for (auto& p : start) p = p * Pose2(0.05, -0.03, 0.01);
  const optimization::PoseGraph g = graph_of(start, links);
  const optimization::OptimizationResult estimate = optimization::optimize(g, with_covariances());
  ASSERT_TRUE(estimate.ok());
  ASSERT_EQ(estimate.fixed_nodes, std::vector<int>{0});
  optimization::OptimizationResult r = estimate;
  shared_error_covariances(g, links, with_covariances(), claim_only(true), &r);
  const std::vector<Eigen::Matrix3d> reference = dense_sandwich(g, links, estimate.poses, 0);
  for (int k = 1; k < 8; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_LT((r.covariances[i] - reference[i]).norm(), 1e-6 * reference[i].norm()) << "node " << k;
    EXPECT_GT(r.covariances[i].trace(), estimate.covariances[i].trace()) << "node " << k;
  }
  // Without claims the sandwich is the plain marginal: nothing changes.
  std::vector<Link> unclaimed = links;
  for (auto& l : unclaimed) l.claim_covariance.setZero();
  optimization::OptimizationResult same = estimate;
  shared_error_covariances(g, unclaimed, with_covariances(), claim_only(true), &same);
  for (std::size_t i = 0; i < same.covariances.size(); ++i)
    EXPECT_TRUE(same.covariances[i].isApprox(estimate.covariances[i], 1e-9) || estimate.covariances[i].isZero(0.0));
}

TEST(ClaimCovariance, SandwichTermsAreOneSolvePerClaimedDirection) {
  const Corridor c = corridor(12, 4);
  const optimization::OptimizationResult estimate = optimization::optimize(c.graph, with_covariances());
  ASSERT_TRUE(estimate.ok());
  std::vector<Eigen::Matrix3d> extra(c.graph.relative.size(), Eigen::Matrix3d::Zero());
  extra[2] = diagonal(0.1, 0.0, 0.0);                              // rank 1
  extra[4] = diagonal(0.1, 0.05, 0.0);                             // rank 2
  std::vector<Eigen::Matrix3d> covariances = estimate.covariances;
  EXPECT_EQ(claim_sandwich_terms(c.graph, extra, with_covariances(), estimate, &covariances), 3);
  for (std::size_t k = 0; k < covariances.size(); ++k)
    EXPECT_GE(covariances[k](0, 0), estimate.covariances[k](0, 0));
}

// The default path (the derivative of the Takahashi recurrence) against the reference
// (one solve per direction) on networks with claims of rank 1 to 3: a corridor held by
// priors, and a street of 40 frames with loop closures and dense pairs back to earlier
// frames, gauge at node 0.
TEST(ClaimCovariance, SandwichByTakahashiEqualsOneSolvePerDirection) {
  std::mt19937 rng(29);
  std::normal_distribution<double> unit(0.0, 1.0);
  auto claims = [&](std::size_t constraints) {
    std::vector<Eigen::Matrix3d> extra(constraints, Eigen::Matrix3d::Zero());
    for (std::size_t i = 0; i < constraints; i += 2) {
      Eigen::Matrix<double, 3, 3> g;
      for (int k = 0; k < 9; ++k) g(k / 3, k % 3) = 0.05 * unit(rng);
      const int rank = 1 + static_cast<int>(i / 2) % 3;
      extra[i] = g.leftCols(rank) * g.leftCols(rank).transpose();
    }
    return extra;
  };
  auto compare = [&](const optimization::PoseGraph& g, const char* what) {
    const optimization::OptimizationResult estimate = optimization::optimize(g, with_covariances());
    ASSERT_TRUE(estimate.ok()) << what;
    const std::vector<Eigen::Matrix3d> extra = claims(g.relative.size());
    std::vector<Eigen::Matrix3d> fast = estimate.covariances, slow = estimate.covariances;
    const int directions = claim_sandwich_terms(g, extra, with_covariances(), estimate, &fast);
    EXPECT_GT(directions, static_cast<int>(g.relative.size() / 2)) << what;
    EXPECT_EQ(claim_sandwich_terms(g, extra, with_covariances(), estimate, &slow, SandwichMethod::kSolves), directions)
        << what;
    int widened = 0;
    for (std::size_t k = 0; k < fast.size(); ++k) {
      EXPECT_LE((fast[k] - slow[k]).norm(), 1e-10 * slow[k].norm()) << what << " node " << k;
      widened += (slow[k] - estimate.covariances[k]).trace() > 1e-3 * estimate.covariances[k].trace();
    }
    EXPECT_GT(widened, static_cast<int>(fast.size()) / 2) << what;  // the claims matter
  };
  compare(corridor(30, 5).graph, "corridor");
  std::vector<Pose2> truth;
  for (int k = 0; k < 40; ++k) truth.emplace_back(static_cast<double>(k % 20), k < 20 ? 0.0 : 0.5, 0.0);
  std::vector<Link> links;
  const Eigen::Matrix3d reg = diagonal(0.02, 0.02, 0.002), odo = diagonal(0.05, 0.03, 0.004);
  auto noisy = [&](int i, int j) {
    return truth[static_cast<std::size_t>(i)].between(truth[static_cast<std::size_t>(j)]) *
           Pose2(0.02 * unit(rng), 0.02 * unit(rng), 0.002 * unit(rng));
  };
  for (int k = 1; k < 40; ++k) {
    links.push_back({k - 1, k, noisy(k - 1, k), reg, Kind::kSequential});
    links.push_back({k - 1, k, noisy(k - 1, k), odo, Kind::kOdometry});
  }
  for (int k = 20; k < 40; k += 3) links.push_back({k - 20, k, noisy(k - 20, k), reg, Kind::kLoop});
  for (int k = 22; k < 40; k += 5) links.push_back({k - 21, k, noisy(k - 21, k), reg, Kind::kDense});
  compare(graph_of(truth, links), "street");
}

}  // namespace
}  // namespace umbra::mapping
