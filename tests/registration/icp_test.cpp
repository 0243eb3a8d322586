#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "registration/icp.hpp"
#include "registration/icp_steps.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::registration {
namespace {

using umbra::testing::LaserSpec;
using umbra::testing::make_scan;
using umbra::testing::World;

ScanPoints points_at(const umbra::testing::World& w, const Pose2& pose, double noise_m = 0.0, unsigned seed = 1) {
  LaserSpec spec;
  spec.range_noise_m = noise_m;
  return scan::preprocess(make_scan(w, pose, spec, seed), SensorMounting{}, scan::PreprocessConfig{}).points;
}

struct Case {
  IcpMetric metric;
  Pose2 motion;  // pose of the second scan in the first scan's frame
  double tol_m;  // point-to-point is biased by the two scans sampling different points
  double tol_deg;
};

class IcpRecoversKnownMotion : public ::testing::TestWithParam<Case> {};

TEST_P(IcpRecoversKnownMotion, NoiseFree) {
  const auto world = umbra::testing::room_world();
  const Pose2 a(0.5, 0.2, 0.1);
  const Pose2 b = a * GetParam().motion;
  const ReferenceScan ref(points_at(world, a));
  const ScanPoints src = points_at(world, b);
  IcpConfig config;
  config.metric = GetParam().metric;
  config.convergence_translation_m = 1e-7, config.convergence_rotation_rad = 1e-8;
  config.max_iterations = 100;
  IcpPrior prior;
  prior.guess = GetParam().motion * Pose2(0.15, -0.1, 0.03);  // odometry off by 18 cm and 1.7 degrees
  prior.sigma_translation_m = 0.2, prior.sigma_rotation_rad = 0.05;
  const IcpResult r = align(ref, src, prior, config);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(translation_distance(r.pose, GetParam().motion), GetParam().tol_m);
  EXPECT_LT(rad_to_deg(heading_distance(r.pose, GetParam().motion)), GetParam().tol_deg);
  EXPECT_GT(r.correspondences, 200);
  EXPECT_FALSE(r.degenerate);
}

INSTANTIATE_TEST_SUITE_P(Metrics, IcpRecoversKnownMotion,
                         ::testing::Values(Case{IcpMetric::kPointToLine, Pose2(1.0, 0.3, 0.15), 2e-3, 0.02},
                                           Case{IcpMetric::kPointToPoint, Pose2(1.0, 0.3, 0.15), 0.01, 0.3},
                                           Case{IcpMetric::kPointToLine, Pose2(-0.6, 0.8, -0.4), 2e-3, 0.02},
                                           Case{IcpMetric::kPointToPoint, Pose2(0.2, -0.5, 0.25), 0.05, 0.6}));

TEST(Icp, NoisyScansStayWithinTheirCovariance) {
  const auto world = umbra::testing::room_world();
  const Pose2 motion(0.8, -0.2, 0.12);
  int inside = 0;
  const int trials = 30;
  for (int t = 0; t < trials; ++t) {
    const ReferenceScan ref(points_at(world, Pose2(), 0.01, 100 + t));
    const ScanPoints src = points_at(world, motion, 0.01, 200 + t);
    IcpPrior prior;
    prior.guess = motion * Pose2(0.1, 0.1, -0.02);
    const IcpResult r = align(ref, src, prior, IcpConfig{});
    ASSERT_TRUE(r.trusted) << "trial " << t << " failures " << r.trust_failures;
    EXPECT_LT(translation_distance(r.pose, motion), 0.02);
    EXPECT_LT(heading_distance(r.pose, motion), deg_to_rad(0.3));
    const Eigen::Vector3d e(r.pose.x - motion.x, r.pose.y - motion.y, angle_diff(r.pose.heading, motion.heading));
    if (e.dot(r.covariance.ldlt().solve(e)) < 11.34) ++inside;  // chi2(3) 99 %
  }
  EXPECT_GE(inside, trials * 8 / 10);  // the covariance is not wildly overconfident
}

TEST(Icp, CorridorReportsItselfUnconstrainedAlongTheAxis) {
  const auto world = umbra::testing::corridor_world();
  const Pose2 motion(1.0, 0.1, 0.02);
  const ReferenceScan ref(points_at(world, Pose2(), 0.005, 1));
  const ScanPoints src = points_at(world, motion, 0.005, 2);
  IcpPrior prior;
  prior.guess = Pose2(0.7, 0.0, 0.0);
  const IcpResult r = align(ref, src, prior, IcpConfig{});
  EXPECT_TRUE(r.degenerate);
  // Weakest direction is translation along x.
  EXPECT_GT(std::abs(r.degenerate_direction.x()), 0.95);
  EXPECT_GT(r.covariance(0, 0), 100.0);  // sigma along the axis >= 10 m
  // Across it, given the along-axis position, it is well constrained: the conditional
  // variance 1 / (C^-1)_yy (the information the match carries about y) is small.
  const Eigen::Matrix3d info = r.covariance.ldlt().solve(Eigen::Matrix3d::Identity());
  EXPECT_LT(1.0 / info(1, 1), 1e-3);
  EXPECT_LT(1.0 / info(2, 2), 1e-4);
  EXPECT_LT(std::abs(r.pose.y - motion.y), 0.02);
  EXPECT_LT(heading_distance(r.pose, motion), deg_to_rad(0.5));
  EXPECT_LT(std::abs(r.pose.x - prior.guess.x), 0.3);  // no free slide along the axis
}

TEST(Icp, ProbeSaysACorridorGivesNoConstraintAlongItAndARoomDoes) {
  // Corridor: the cost does not rise along the axis, so the axis is unconstrained and the
  // estimate keeps the prediction there exactly, however the Hessian looks.
  {
    const auto world = umbra::testing::corridor_world();
    const ReferenceScan ref(points_at(world, Pose2(), 0.02, 3));
    const ScanPoints src = points_at(world, Pose2(1.0, 0.1, 0.02), 0.02, 4);
    IcpPrior prior;
    prior.guess = Pose2(0.6, 0.0, 0.0);
    const IcpResult r = align(ref, src, prior, IcpConfig{});
    EXPECT_LT(r.probe_ratio, 0.05);
    EXPECT_TRUE(r.degenerate);
    EXPECT_NEAR(r.pose.x, prior.guess.x, 0.02);  // the prediction, not a slide
    EXPECT_GT(r.covariance(0, 0), 100.0);
    EXPECT_LT(std::abs(r.pose.y - 0.1), 0.02);
  }
  // Room: every direction rises; nothing is capped.
  {
    const auto world = umbra::testing::room_world();
    const ReferenceScan ref(points_at(world, Pose2(), 0.01, 5));
    const ScanPoints src = points_at(world, Pose2(0.5, 0.2, 0.1), 0.01, 6);
    IcpPrior prior;
    prior.guess = Pose2(0.6, 0.1, 0.08);
    const IcpResult r = align(ref, src, prior, IcpConfig{});
    EXPECT_GT(r.probe_ratio, 0.2);
    EXPECT_FALSE(r.degenerate);
    EXPECT_LT(translation_distance(r.pose, Pose2(0.5, 0.2, 0.1)), 0.01);
  }
}

TEST(Icp, ClaimProbeWidensTheClaimAlongACorridorNotTheEstimateNorARoom) {
  // The mapper's ICP: no probe for the estimate, the claim probe for what the map claims.
  IcpConfig off;
  off.probe_step_m = 0.0;
  IcpConfig on = off;
  on.claim_probe_step_m = 0.3;
  IcpPrior prior;
  prior.sigma_translation_m = 0.2, prior.sigma_rotation_rad = 0.01;  // lever x 0.01 rad < 0.2 m
  const double max_var = std::pow(on.gate_sigmas * 0.2, 2) * on.covariance_scale;
  int widened = 0;
  for (unsigned seed = 0; seed < 6; ++seed) {
    const auto world = umbra::testing::corridor_world();
    const ReferenceScan ref(points_at(world, Pose2(), 0.03, 30 + seed));
    const ScanPoints src = points_at(world, Pose2(1.0, 0.1, 0.02), 0.03, 40 + seed);
    prior.guess = Pose2(0.8, 0.05, 0.01);
    const IcpResult a = align(ref, src, prior, off), b = align(ref, src, prior, on);
    // The estimate and its covariance are the same to the bit.
    EXPECT_EQ(a.pose.x, b.pose.x);
    EXPECT_EQ(a.pose.y, b.pose.y);
    EXPECT_EQ(a.pose.heading, b.pose.heading);
    EXPECT_TRUE(a.covariance == b.covariance);
    EXPECT_TRUE(a.claim_covariance == a.covariance);  // no claim probe: the claim is the covariance
    if (!b.trusted || b.degenerate) continue;  // a degenerate match claims 100 m along the axis already
    EXPECT_LT(b.claim_probe_ratio, 0.2) << "seed " << seed;
    if (b.claim_covariance == b.covariance) continue;  // the probe found the Hessian's information
    EXPECT_GT(b.claim_covariance(0, 0), b.covariance(0, 0)) << "seed " << seed;
    EXPECT_LE(b.claim_covariance(0, 0), max_var + b.covariance(0, 0)) << "seed " << seed;
    // Widened along one direction only, the corridor's axis.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> added(b.claim_covariance - b.covariance);
    EXPECT_GT(std::abs(added.eigenvectors().col(2).x()), 0.95) << "seed " << seed;
    EXPECT_LT(std::abs(added.eigenvalues()(1)), 1e-9 * added.eigenvalues()(2)) << "seed " << seed;
    ++widened;
  }
  EXPECT_GE(widened, 3);  // the Hessian of noisy normals claims more of the axis than the cost rises, on most
  {
    const auto world = umbra::testing::room_world();
    const ReferenceScan ref(points_at(world, Pose2(), 0.01, 5));
    const ScanPoints src = points_at(world, Pose2(0.5, 0.2, 0.1), 0.01, 6);
    prior.guess = Pose2(0.6, 0.1, 0.08);
    const IcpResult r = align(ref, src, prior, on);
    ASSERT_TRUE(r.trusted);
    EXPECT_GT(r.claim_probe_ratio, 0.2);
    EXPECT_LT(r.claim_covariance.trace(), 3.0 * r.covariance.trace());
  }
}

TEST(Icp, TrustTests) {
  const auto world = umbra::testing::room_world();
  const Pose2 motion(0.5, 0.0, 0.05);
  const ReferenceScan ref(points_at(world, Pose2()));
  ScanPoints src = points_at(world, motion);
  IcpPrior prior;
  prior.guess = motion;
  IcpConfig config;
  EXPECT_TRUE(align(ref, src, prior, config).trusted);

  // 1. Too few correspondences: a 20-point source.
  ScanPoints few;
  few.points.assign(src.points.begin(), src.points.begin() + 20);
  few.normals.assign(src.normals.begin(), src.normals.begin() + 20);
  IcpResult r = align(ref, few, prior, config);
  EXPECT_FALSE(r.trusted);
  EXPECT_TRUE(r.trust_failures & kTooFewCorrespondences);

  // 2. More iterations than allowed.
  IcpConfig one = config;
  one.max_iterations = 1;
  prior.guess = motion * Pose2(0.2, 0.1, 0.03);
  r = align(ref, src, prior, one);
  EXPECT_TRUE(r.trust_failures & kTooManyIterations);

  // 3. Displacement outside the predicted uncertainty: odometry says 0.4 m off, sigma 2 cm.
  prior.guess = motion * Pose2(0.4, 0.0, 0.0);
  prior.sigma_translation_m = 0.3;  // wide gate so ICP finds the true pose ...
  IcpResult wide = align(ref, src, prior, config);
  EXPECT_LT(translation_distance(wide.pose, motion), 0.01);
  prior.sigma_translation_m = 0.02;  // ... but the prediction claimed 2 cm
  prior.sigma_rotation_rad = 0.002;
  config.min_gate_m = 1.0;
  r = align(ref, src, prior, config);
  EXPECT_TRUE(r.trust_failures & kOutsidePrediction);

  // Empty inputs are untrusted, not a crash.
  EXPECT_FALSE(align(ReferenceScan(), src, prior, config).trusted);
  EXPECT_FALSE(align(ref, ScanPoints(), prior, config).trusted);
}

TEST(Icp, MEstimatorWeightsByHand) {
  EXPECT_DOUBLE_EQ(m_estimator_weight(0.5, 1.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(m_estimator_weight(1.5, 1.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(m_estimator_weight(2.0, 1.0, 0.5), 0.75);
  EXPECT_DOUBLE_EQ(m_estimator_weight(2.5, 1.0, 0.5), 0.6);
  EXPECT_DOUBLE_EQ(m_estimator_weight(2.6, 1.0, 0.5), 0.0);
}

TEST(Icp, PointToLineJacobianMatchesNumericalDerivative) {
  const auto world = umbra::testing::room_world();
  const ReferenceScan ref(points_at(world, Pose2()));
  const ScanPoints src = points_at(world, Pose2(0.3, 0.1, 0.05));
  const Pose2 pose(0.28, 0.12, 0.06);
  std::vector<Correspondence> pairs;
  IcpPrior prior;
  prior.guess = pose;
  find_correspondences(ref, src, pose, prior, IcpConfig{}, &pairs);
  ASSERT_GT(pairs.size(), 50u);
  for (auto& p : pairs) p.weight = 1.0;
  // Gradient of 0.5 * sum e^2 must equal g = sum J e (fixed correspondences).
  auto cost = [&](const Eigen::Vector3d& x) {
    double c = 0;
    const Pose2 t(x.x(), x.y(), x.z());
    for (const auto& p : pairs) {
      const Eigen::Vector2d& n = ref.scan().normals[static_cast<std::size_t>(p.reference)];
      const double e = n.dot(t.transform(src.points[static_cast<std::size_t>(p.source)]) -
                             ref.scan().points[static_cast<std::size_t>(p.reference)]);
      c += 0.5 * e * e;
    }
    return c;
  };
  const Information info = accumulate(ref, src, pairs, pose, IcpMetric::kPointToLine);
  const Eigen::Vector3d x0 = pose.vector();
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    h(k) = 1e-6;
    const double numeric = (cost(x0 + h) - cost(x0 - h)) / 2e-6;
    EXPECT_NEAR(numeric, info.g(k), 1e-6 * std::max(1.0, std::abs(numeric)));
  }
}

// A street of the simulator's kind (sim/laser_model.cpp): the laser's bearing noise moves a
// point r * 0.2 deg across its ray, so far points on walls seen at grazing incidence are
// ten times noisier than near ones. Weighed by their own noise (IcpConfig::point_*), the
// registrations' heading spreads less than with every pair alike (by 16 %), and the
// covariance the match reports covers its errors.
World street_world() {
  World w;
  w.segments.push_back({{-40, -8}, {200, -8}});
  w.segments.push_back({{-40, 9}, {200, 9}});
  for (int k = 0; k < 12; ++k) {
    const double x = -20 + 17.0 * k;
    w.add_box(x, -8, x + 2, -6.5 + 0.3 * (k % 3));
    w.add_box(x + 8, 7.5 - 0.4 * (k % 2), x + 9.5, 9);
  }
  return w;
}

ScanPoints street_points(const World& w, const Pose2& pose, unsigned seed) {
  LaserSpec spec;
  spec.range_noise_m = 0.04;
  spec.bearing_noise_rad = deg_to_rad(0.2);
  scan::PreprocessConfig pre;
  pre.clustering.range_noise_m = 0.04, pre.foliage.range_noise_m = 0.04, pre.foliage.bearing_noise_deg = 0.2;
  return scan::preprocess(make_scan(w, pose, spec, seed), SensorMounting{}, pre).points;
}

struct Spread {
  double heading_rms_rad = 0.0;
  int inside = 0;  // errors inside the reported covariance's chi2(3) 99 % ellipsoid
};

Spread street_spread(const IcpConfig& config, int trials) {
  const World world = street_world();
  const Pose2 motion(1.2, 0.05, 0.004);
  Spread out;
  for (int t = 0; t < trials; ++t) {
    const Pose2 a(0.3 * t, 0.1 * (t % 3), 0.002 * (t % 5));
    const ReferenceScan ref(street_points(world, a, 300 + 2 * t));
    const ScanPoints src = street_points(world, a * motion, 301 + 2 * t);
    IcpPrior prior;
    prior.guess = motion * Pose2(0.05, -0.03, 0.004);
    const IcpResult r = align(ref, src, prior, config);
    EXPECT_TRUE(r.trusted) << "trial " << t;
    const Eigen::Vector3d e(r.pose.x - motion.x, r.pose.y - motion.y, angle_diff(r.pose.heading, motion.heading));
    out.heading_rms_rad += e.z() * e.z();
    if (e.dot(r.covariance.ldlt().solve(e)) < 11.34) ++out.inside;
  }
  out.heading_rms_rad = std::sqrt(out.heading_rms_rad / trials);
  return out;
}

TEST(Icp, PointNoiseModelWeighsFarGrazingPointsByTheirBearingNoise) {
  const int trials = 40;
  IcpConfig alike;
  IcpConfig weighed;
  weighed.point_range_noise_m = 0.04, weighed.point_bearing_noise_deg = 0.2;
  const Spread a = street_spread(alike, trials), w = street_spread(weighed, trials);
  EXPECT_LT(w.heading_rms_rad, 0.9 * a.heading_rms_rad) << a.heading_rms_rad << " vs " << w.heading_rms_rad;  // 1.11 -> 0.93 mrad
  EXPECT_GE(w.inside, trials * 8 / 10);
}

TEST(Icp, PointNoiseModelOffIsThePapersWeights) {
  // Both noises 0: every pair weighs alike, the result is that of the plain M-estimator.
  const auto world = umbra::testing::room_world();
  const ReferenceScan ref(points_at(world, Pose2(), 0.01, 7));
  const ScanPoints src = points_at(world, Pose2(0.5, 0.1, 0.05), 0.01, 8);
  IcpPrior prior;
  prior.guess = Pose2(0.4, 0.0, 0.0);
  IcpConfig off;
  const IcpResult r = align(ref, src, prior, off);
  IcpConfig range_only = off;
  range_only.point_range_noise_m = 0.01;  // a range noise alone: between one and two range variances
  const IcpResult q = align(ref, src, prior, range_only);
  EXPECT_LT(translation_distance(r.pose, Pose2(0.5, 0.1, 0.05)), 0.01);
  EXPECT_LT(translation_distance(q.pose, Pose2(0.5, 0.1, 0.05)), 0.01);
  std::vector<Correspondence> pairs;
  find_correspondences(ref, src, r.pose, prior, off, &pairs);
  for (const auto& c : pairs) ASSERT_EQ(c.sigma, 1.0);
  find_correspondences(ref, src, r.pose, prior, range_only, &pairs);
  for (const auto& c : pairs) {
    ASSERT_GE(c.sigma, 0.01);
    ASSERT_LE(c.sigma, std::sqrt(2.0) * 0.01 + 1e-12);
  }
}

}  // namespace
}  // namespace umbra::registration
