// The UKF of Yang et al. 2011, eqs. (7)-(8): exact against the Kalman filter in the
// linear case, angle wrapping, gating, and covariance health over a long run.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "filter/ukf.hpp"

namespace umbra::filter {
namespace {

Eigen::Matrix3d spd(double sx, double sy, double sr, double rho_xy, double rho_xr) {
  Eigen::Matrix3d c;
  c << sx * sx, rho_xy * sx * sy, rho_xr * sx * sr,  //
      rho_xy * sx * sy, sy * sy, 0.0,               //
      rho_xr * sx * sr, 0.0, sr * sr;
  return c;
}

void expect_matrix_near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a(r, c), b(r, c), tol) << "(" << r << "," << c << ")";
}

TEST(Ukf, SigmaPointsReproduceMeanAndCovariance) {
  const Eigen::Matrix3d P = spd(0.3, 0.2, 0.1, 0.4, -0.3);
  for (const UkfConfig cfg : {UkfConfig{1.0, 2.0, 0.0, 16.27}, UkfConfig{0.5, 2.0, 1.0, 16.27}}) {
    const SigmaPoints s = make_sigma_points(Pose2(1.0, -2.0, 0.4), P, cfg);
    ASSERT_TRUE(s.ok);
    EXPECT_NEAR(s.mean_weights.sum(), 1.0, 1e-12);
    const Pose2 m = weighted_pose_mean(s.points, s.mean_weights);
    EXPECT_NEAR(m.x, 1.0, 1e-12);
    EXPECT_NEAR(m.y, -2.0, 1e-12);
    EXPECT_NEAR(m.heading, 0.4, 1e-12);
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 7; ++i) {
      const Eigen::Vector3d d = s.points.col(i) - Eigen::Vector3d(1.0, -2.0, 0.4);
      c += s.covariance_weights(i) * d * d.transpose();
    }
    // The covariance weights add (1 - alpha^2 + beta) to the centre, whose residual is zero.
    expect_matrix_near(c, P, 1e-12);
  }
}

TEST(Ukf, LinearPredictionEqualsKalmanFilter) {
  // A linear process model injected in place of eq. (5): x' = A x + b.
  Eigen::Matrix3d A;
  A << 1.0, 0.1, -0.2, 0.05, 0.9, 0.3, 0.0, 0.02, 1.0;
  const Eigen::Vector3d b(0.5, -0.25, 0.05);
  const Eigen::Matrix3d P = spd(0.2, 0.3, 0.05, 0.2, 0.1);
  const Eigen::Matrix3d Q = spd(0.05, 0.04, 0.01, -0.1, 0.0);
  const Eigen::Vector3d x0(1.0, 2.0, 0.3);
  Ukf ukf;
  ukf.reset(Pose2::from_vector(x0), P);
  const auto r = ukf.predict([&](const Pose2& p) { return Pose2::from_vector(A * p.vector() + b); }, Q);
  ASSERT_TRUE(r.ok);
  const Eigen::Vector3d x1 = A * x0 + b;
  EXPECT_NEAR(ukf.mean().x, x1.x(), 1e-9);
  EXPECT_NEAR(ukf.mean().y, x1.y(), 1e-9);
  EXPECT_NEAR(ukf.mean().heading, x1.z(), 1e-9);
  expect_matrix_near(ukf.covariance(), A * P * A.transpose() + Q, 1e-9);
}

TEST(Ukf, IdentityMeasurementUpdateEqualsKalmanFilter) {
  const Eigen::Matrix3d P = spd(0.4, 0.3, 0.08, 0.3, -0.2);
  const Eigen::Matrix3d R = spd(0.1, 0.2, 0.03, -0.1, 0.2);
  const Eigen::Vector3d x(2.0, -1.0, 0.2), z(2.3, -0.8, 0.25);
  Ukf ukf;
  ukf.reset(Pose2::from_vector(x), P);
  const UkfUpdateResult r = ukf.update(Pose2::from_vector(z), R);
  ASSERT_TRUE(r.accepted);
  // Closed form: K = P (P + R)^-1, x+ = x + K (z - x), P+ = (I - K) P.
  const Eigen::Matrix3d S = P + R;
  const Eigen::Matrix3d K = S.llt().solve(P).transpose();
  const Eigen::Vector3d xk = x + K * (z - x);
  const Eigen::Matrix3d Pk = (Eigen::Matrix3d::Identity() - K) * P;
  EXPECT_NEAR(ukf.mean().x, xk.x(), 1e-9);
  EXPECT_NEAR(ukf.mean().y, xk.y(), 1e-9);
  EXPECT_NEAR(ukf.mean().heading, xk.z(), 1e-9);
  expect_matrix_near(ukf.covariance(), Pk, 1e-9);
  expect_matrix_near(r.innovation_covariance, S, 1e-9);
  const Eigen::Vector3d y = z - x;
  EXPECT_NEAR(r.mahalanobis2, y.dot(S.llt().solve(y)), 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.innovation(k), y(k), 1e-12);
}

TEST(Ukf, UpdateAcrossPiGoesTheShortWay) {
  // State at +3.10 rad, measurement at -3.10 rad: 0.083 rad apart across +-pi.
  const Eigen::Matrix3d P = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  Ukf ukf;
  ukf.reset(Pose2(0.0, 0.0, 3.10), P);
  const UkfUpdateResult r = ukf.update(Pose2(0.0, 0.0, -3.10), P);
  ASSERT_TRUE(r.accepted);
  EXPECT_NEAR(r.innovation.z(), 2.0 * kPi - 6.20, 1e-9);
  // Equal weights: the estimate is half way, at pi, not at 0.
  EXPECT_NEAR(angle_diff(ukf.mean().heading, kPi), 0.0, 1e-9);
  EXPECT_NEAR(ukf.covariance()(2, 2), 0.005, 1e-9);
}

TEST(Ukf, PredictionAcrossPiKeepsTheHeadingSpreadSmall) {
  const Eigen::Matrix3d P = Eigen::Vector3d(0.01, 0.01, 0.04).asDiagonal();  // 0.2 rad
  Ukf ukf;
  ukf.reset(Pose2(0.0, 0.0, kPi - 0.05), P);
  MotionNoiseConfig noise;
  ASSERT_TRUE(ukf.predict(OdometryIncrement{1.0, 0.1}, noise).ok);
  EXPECT_NEAR(angle_diff(ukf.mean().heading, kPi + 0.05), 0.0, 1e-9);
  // Unwrapped, the sigma points at about +-pi would give a variance of about pi^2.
  const double expected = 0.04 + increment_covariance({1.0, 0.1}, noise)(2, 2);
  EXPECT_NEAR(ukf.covariance()(2, 2), expected, 1e-9);
  // The vehicle moved about 1 m west.
  EXPECT_NEAR(ukf.mean().x, -0.98, 0.03);
}

TEST(Ukf, OdometryPredictionFollowsEquationFive) {
  Ukf ukf;
  const Eigen::Matrix3d tiny = Eigen::Matrix3d::Identity() * 1e-12;
  ukf.reset(Pose2(1.0, 2.0, 0.5), tiny);
  MotionNoiseConfig noise;
  ASSERT_TRUE(ukf.predict(OdometryIncrement{2.0, 0.4}, noise).ok);
  EXPECT_NEAR(ukf.mean().x, 1.0 + 2.0 * 0.7648421872844885, 1e-9);
  EXPECT_NEAR(ukf.mean().y, 2.0 + 2.0 * 0.6442176872376910, 1e-9);
  EXPECT_NEAR(ukf.mean().heading, 0.9, 1e-9);
  // With no prior uncertainty the covariance is the increment's, rotated into the map.
  expect_matrix_near(ukf.covariance(), process_noise_in_map({2.0, 0.4}, noise, 0.5), 1e-9);
}

TEST(Ukf, ProcessNoiseGrowsWithTheMotion) {
  MotionNoiseConfig noise;
  const Eigen::Matrix3d small = process_noise_in_map({0.5, 0.0}, noise, 0.3);
  const Eigen::Matrix3d large = process_noise_in_map({2.0, 0.0}, noise, 0.3);
  EXPECT_GT(large.trace(), 2.0 * small.trace());
  // Along-track error lies along the heading.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(large.topLeftCorner<2, 2>());
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  EXPECT_GT(std::abs(major.dot(Eigen::Vector2d(std::cos(0.3), std::sin(0.3)))), 0.99);
}

TEST(Ukf, GateRejectsAFarOutlierAndAcceptsANearMeasurement) {
  const Eigen::Matrix3d P = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  const Eigen::Matrix3d R = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  Ukf ukf;
  ukf.reset(Pose2(5.0, 5.0, 1.0), P);
  // 2 m off with sigma(S) = 0.14 m: about 14 sigma.
  const UkfUpdateResult far = ukf.update(Pose2(7.0, 5.0, 1.0), R);
  EXPECT_FALSE(far.accepted);
  EXPECT_TRUE(far.gated);
  EXPECT_NEAR(far.mahalanobis2, 4.0 / 0.02, 1e-9);
  EXPECT_NEAR(ukf.mean().x, 5.0, 1e-15);
  EXPECT_NEAR(ukf.covariance()(0, 0), 0.01, 1e-15);
  // 0.1 m off: 0.7 sigma.
  const UkfUpdateResult near = ukf.update(Pose2(5.1, 5.0, 1.0), R);
  EXPECT_TRUE(near.accepted);
  EXPECT_FALSE(near.gated);
  EXPECT_NEAR(ukf.mean().x, 5.05, 1e-9);
}

TEST(Ukf, GateThresholdIsConfigurable) {
  UkfConfig cfg;
  cfg.gate_chi2 = 1e9;
  Ukf ukf(cfg);
  const Eigen::Matrix3d P = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  ukf.reset(Pose2(5.0, 5.0, 1.0), P);
  EXPECT_TRUE(ukf.update(Pose2(7.0, 5.0, 1.0), P).accepted);
}

TEST(Ukf, VeryLargeMeasurementNoiseLeavesTheStateAlmostUnchanged) {
  const Eigen::Matrix3d P = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  Ukf ukf;
  ukf.reset(Pose2(0.0, 0.0, 0.0), P);
  const UkfUpdateResult r = ukf.update(Pose2(0.3, 0.0, 0.0), Eigen::Matrix3d::Identity() * 1e8);
  EXPECT_TRUE(r.accepted);
  EXPECT_LT(std::abs(ukf.mean().x), 1e-9);
  EXPECT_NEAR(ukf.covariance()(0, 0), 0.01, 1e-9);
}

TEST(Ukf, NonPositiveCovarianceIsReportedAndLeavesTheStateAlone) {
  Ukf ukf;
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(2, 2) = -1.0;
  ukf.reset(Pose2(1.0, 2.0, 0.3), bad);
  EXPECT_FALSE(ukf.predict(OdometryIncrement{1.0, 0.0}, MotionNoiseConfig{}).ok);
  EXPECT_NEAR(ukf.mean().x, 1.0, 1e-15);
  const UkfUpdateResult r = ukf.update(Pose2(1.0, 2.0, 0.3), Eigen::Matrix3d::Identity());
  EXPECT_TRUE(r.numerical_failure);
  EXPECT_FALSE(r.accepted);
}

TEST(Ukf, CovarianceStaysSymmetricPositiveOverALongRun) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> ds(0.0, 2.0), dr(-0.6, 0.6);
  MotionNoiseConfig noise;
  Ukf ukf;
  ukf.reset(Pose2(0.0, 0.0, 3.0), Eigen::Vector3d(0.1, 0.1, 0.01).asDiagonal());
  Pose2 truth(0.0, 0.0, 3.0);
  int accepted = 0;
  for (int k = 0; k < 20000; ++k) {
    const OdometryIncrement u{ds(rng), dr(rng)};
    truth = predict(truth, u);
    ASSERT_TRUE(ukf.predict(u, noise).ok) << k;
    if (k % 3 == 0) {
      const Eigen::Matrix3d R = spd(0.05, 0.08, 0.01, 0.5, 0.3);
      const Pose2 z(truth.x + 0.05 * n01(rng), truth.y + 0.08 * n01(rng), wrap_angle(truth.heading + 0.01 * n01(rng)));
      accepted += ukf.update(z, R).accepted;
    }
    const Eigen::Matrix3d& P = ukf.covariance();
    ASSERT_NEAR((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-15) << k;
    ASSERT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(P).eigenvalues().minCoeff(), 0.0) << k;
    ASSERT_GE(ukf.mean().heading, -kPi);
    ASSERT_LE(ukf.mean().heading, kPi);
  }
  EXPECT_GT(accepted, 6000);
  // The filter tracks: the last estimate is near the truth (the measurements are unbiased).
  EXPECT_LT(std::hypot(ukf.mean().x - truth.x, ukf.mean().y - truth.y), 0.5);
  EXPECT_LT(std::abs(angle_diff(ukf.mean().heading, truth.heading)), 0.05);
}

}  // namespace
}  // namespace umbra::filter
