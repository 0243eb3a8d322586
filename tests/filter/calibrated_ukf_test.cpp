// The localizer's UKF with the odometry's scale and heading bias as states
// (filter/calibrated_ukf.hpp): the corrected motion by hand, equality with the pose-only
// filter, the scale and the bias estimated from drives with known errors and exact
// matches, the along-axis sigma growing linearly where matches constrain only the
// lateral direction, and consistency (NEES) over a seeded Monte Carlo run.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "filter/calibrated_ukf.hpp"
#include "filter/motion_model.hpp"
#include "filter/ukf.hpp"

namespace umbra::filter {
namespace {

OdometryCalibrationConfig calibration(CalibrationStates states) {
  OdometryCalibrationConfig c;
  c.states = states;
  return c;
}

Eigen::Matrix3d diag3(double sx, double sy, double sr) { return Eigen::Vector3d(sx * sx, sy * sy, sr * sr).asDiagonal(); }

// One odometry step of the filter: the reading's relative motion, distance and noise.
struct Step {
  Pose2 motion;
  double distance_m = 0.0;
  Eigen::Matrix3d covariance;
};

Step step_of(const Pose2& odometry_motion, const MotionNoiseConfig& noise) {
  const OdometryIncrement u = increment_between(Pose2(), odometry_motion);
  return {odometry_motion, u.ds_m, increment_covariance(u, noise)};
}

TEST(CorrectedMotion, ScalesAndTurnsTheStep) {
  // 2 m straight ahead, scale +1 %, bias 0.01 rad/m: 2.02 m at half the 0.02 rad turn.
  const Pose2 m = corrected_motion(Pose2(2.0, 0.0, 0.0), 2.0, 0.01, 0.01);
  EXPECT_NEAR(m.x, 2.02 * std::cos(0.01), 1e-12);
  EXPECT_NEAR(m.y, 2.02 * std::sin(0.01), 1e-12);
  EXPECT_NEAR(m.heading, 0.02, 1e-12);
  // For one arc it is eq. (5) with ds (1 + s) and dr + b ds.
  const OdometryIncrement u{1.5, 0.3};
  const Pose2 c = corrected_motion(relative_motion(u), u.ds_m, -0.02, 0.004);
  const Pose2 e = relative_motion({1.5 * 0.98, 0.3 + 0.004 * 1.5});
  EXPECT_LT(translation_distance(c, e), 1e-12);
  EXPECT_LT(heading_distance(c, e), 1e-12);
  // Reversing turns the other way (the bias acts per signed distance).
  EXPECT_NEAR(corrected_motion(Pose2(-1.0, 0.0, 0.0), -1.0, 0.0, 0.01).heading, -0.01, 1e-12);
}

TEST(CalibratedUkf, WithoutCalibrationStatesItIsThePoseFilter) {
  const MotionNoiseConfig noise;
  CalibratedUkf f(UkfConfig{}, calibration(CalibrationStates::kNone), 10.0);
  Ukf g;
  const Eigen::Matrix3d P = diag3(0.3, 0.2, 0.05);
  f.reset(Pose2(1.0, 2.0, 2.8), P);
  g.reset(Pose2(1.0, 2.0, 2.8), P);
  EXPECT_EQ(f.dimension(), 3);
  const Step s = step_of(Pose2(0.9, 0.1, 0.32), noise);
  ASSERT_TRUE(f.predict(s.motion, s.distance_m, s.covariance).ok);
  ASSERT_TRUE(g.predict(s.motion, s.covariance).ok);
  // A measurement constrained in every direction: the projected update is the full one
  // (measured across +-pi from the prediction).
  Eigen::Matrix3d R = diag3(0.1, 0.2, 0.03);
  R(0, 1) = R(1, 0) = 0.004;
  const Pose2 z(g.mean().x + 0.1, g.mean().y - 0.15, wrap_angle(g.mean().heading + 0.05));
  ASSERT_GT(g.mean().heading, kPi - 0.05);
  const CalibratedUpdateResult a = f.update(z, R);
  const UkfUpdateResult b = g.update(z, R);
  ASSERT_TRUE(a.accepted);
  ASSERT_TRUE(b.accepted);
  EXPECT_EQ(a.observed.dimensions, 3);
  EXPECT_NEAR(a.mahalanobis2, b.mahalanobis2, 1e-9);
  EXPECT_LT(translation_distance(f.pose(), g.mean()), 1e-9);
  EXPECT_LT(heading_distance(f.pose(), g.mean()), 1e-9);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.pose_covariance()(r, c), g.covariance()(r, c), 1e-9);
}

TEST(CalibratedUkf, AnUntrustedMeasurementChangesNothing) {
  CalibratedUkf f(UkfConfig{}, OdometryCalibrationConfig{}, 10.0);
  f.reset(Pose2(1.0, 2.0, 0.3), diag3(0.2, 0.2, 0.02));
  const FullState before = f.state();
  const FullCovariance P = f.covariance();
  const CalibratedUpdateResult r = f.update(Pose2(5.0, 5.0, 1.0), diag3(1000.0, 1000.0, 1000.0));
  EXPECT_FALSE(r.accepted);
  EXPECT_FALSE(r.numerical_failure);
  EXPECT_EQ(r.observed.dimensions, 0);
  EXPECT_NEAR((f.state() - before).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.covariance() - P).norm(), 0.0, 1e-15);
}

TEST(CalibratedUkf, ResetPoseKeepsTheCalibration) {
  CalibratedUkf f(UkfConfig{}, OdometryCalibrationConfig{}, 10.0);
  f.reset(Pose2(), diag3(0.1, 0.1, 0.01));
  const MotionNoiseConfig noise;
  for (int k = 0; k < 50; ++k) {  // odometry 5 % long, exact matches
    const Step s = step_of(Pose2(1.05, 0.0, 0.0), noise);
    f.predict(s.motion, s.distance_m, s.covariance);
    f.update(Pose2(k + 1.0, 0.0, 0.0), diag3(0.01, 0.01, 0.001));
  }
  const OdometryCalibration before = f.calibration();
  EXPECT_NEAR(before.scale, 1.0 / 1.05 - 1.0, 0.005);
  f.reset_pose(Pose2(10.0, 5.0, 1.0), diag3(0.5, 0.5, 0.1));
  const OdometryCalibration after = f.calibration();
  EXPECT_NEAR(after.scale, before.scale, 1e-15);
  EXPECT_NEAR(after.scale_sigma, before.scale_sigma, 1e-15);
  EXPECT_NEAR(after.heading_bias_rad_per_m, before.heading_bias_rad_per_m, 1e-15);
  EXPECT_NEAR((f.covariance().block<3, 2>(0, 3)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.pose_covariance()(0, 0), 0.25, 1e-15);
  f.reset(Pose2(), diag3(0.1, 0.1, 0.01));
  EXPECT_NEAR(f.calibration().scale_sigma, 0.03, 1e-15);
}

// A drive of 1 m steps with gentle turns; odometry reads `scale_error` long and turns
// `bias_rad_per_m` too far per metre; every step an exact map match (1 cm, 1 mrad).
OdometryCalibration calibrate_on_drive(double scale_error, double bias_rad_per_m, int steps) {
  const MotionNoiseConfig noise;
  CalibratedUkf f(UkfConfig{}, OdometryCalibrationConfig{}, 10.0);
  Pose2 truth(0.0, 0.0, 0.4);
  f.reset(truth, diag3(0.01, 0.01, 0.001));
  for (int k = 0; k < steps; ++k) {
    const double turn = 0.05 * std::sin(0.05 * k);
    const Pose2 true_motion = relative_motion({1.0, turn});
    truth = truth.compose(true_motion);
    const Pose2 reading(true_motion.x * (1.0 + scale_error), true_motion.y * (1.0 + scale_error),
                        true_motion.heading + bias_rad_per_m * (1.0 + scale_error));
    const Step s = step_of(reading, noise);
    EXPECT_TRUE(f.predict(s.motion, s.distance_m, s.covariance).ok);
    EXPECT_TRUE(f.update(truth, diag3(0.01, 0.01, 0.001)).accepted) << k;
  }
  return f.calibration();
}

TEST(CalibratedUkf, EstimatesTheScaleFromExactMatches) {
  // Odometry 2 % long: s = 1 / 1.02 - 1 = -1.96 %.
  const OdometryCalibration c = calibrate_on_drive(0.02, 0.0, 200);
  EXPECT_NEAR(c.scale, 1.0 / 1.02 - 1.0, 0.001);
  EXPECT_LT(std::abs(c.scale - (1.0 / 1.02 - 1.0)), 3.0 * c.scale_sigma);
  EXPECT_LT(c.scale_sigma, 0.003);  // from 0.03
  EXPECT_NEAR(c.heading_bias_rad_per_m, 0.0, 3.0 * c.heading_bias_sigma_rad_per_m);
}

TEST(CalibratedUkf, EstimatesTheHeadingBiasFromExactMatches) {
  // Odometry turning 0.003 rad too far per metre it reads: b = -0.003 rad/m.
  const OdometryCalibration c = calibrate_on_drive(0.01, 0.003, 300);
  EXPECT_NEAR(c.heading_bias_rad_per_m, -0.003, 0.0003);
  EXPECT_LT(c.heading_bias_sigma_rad_per_m, 0.0005);  // from 0.002
  EXPECT_NEAR(c.scale, 1.0 / 1.01 - 1.0, 0.001);
}

// Along-axis 1-sigma after driving east in 1 m steps, every step fused with a match
// that constrains only the lateral position and the heading (100 m along the axis, as
// ICP reports in a tunnel), or not fused at all.
std::vector<double> along_axis_sigma(int steps, bool fuse, double unobserved_sigma_m) {
  const MotionNoiseConfig noise;
  CalibratedUkf f(UkfConfig{}, OdometryCalibrationConfig{}, unobserved_sigma_m);
  f.reset(Pose2(), diag3(0.01, 0.01, 0.001));
  std::vector<double> sigma = {std::sqrt(f.pose_covariance()(0, 0))};
  for (int k = 0; k < steps; ++k) {
    const Step s = step_of(Pose2(1.0, 0.0, 0.0), noise);
    EXPECT_TRUE(f.predict(s.motion, s.distance_m, s.covariance).ok);
    if (fuse) {
      EXPECT_TRUE(f.update(Pose2(k + 1.0, 0.0, 0.0), diag3(100.0, 0.02, 0.002)).accepted);
    }
    sigma.push_back(std::sqrt(f.pose_covariance()(0, 0)));
  }
  return sigma;
}

// Dead reckoning's along-track sigma after n steps of 1 m straight ahead with the heading
// known: the start, the white noise of each step (motion_model.hpp) and the scale: its
// prior and its random walk, x_n = sum_k (1 + s_k).
double dead_reckoning_along_sigma(int n) {
  const MotionNoiseConfig noise;
  const OdometryCalibrationConfig c;
  const double white = std::max(noise.min_translation_sigma_m, noise.translation_sigma_per_m * 1.0);
  double walk = 0.0;
  for (int m = 1; m < n; ++m) walk += static_cast<double>(m) * m;
  walk *= c.scale_random_walk_per_sqrt_km * c.scale_random_walk_per_sqrt_km / 1000.0;
  return std::sqrt(0.01 * 0.01 + n * white * white + n * n * c.scale_sigma * c.scale_sigma + walk);
}

TEST(CalibratedUkf, AlongAxisSigmaGrowsLinearlyWhereMatchesConstrainOnlyTheLateralPosition) {
  const std::vector<double> matched = along_axis_sigma(400, true, 10.0);
  for (const int d : {25, 100, 200, 300, 400}) {
    // The lateral matches add nothing along the axis: the sigma is dead reckoning's.
    EXPECT_NEAR(matched[d] / dead_reckoning_along_sigma(d), 1.0, 1e-3) << d;
    // The scale's prior (3 %) dominates: 0.03 d.
    EXPECT_GT(matched[d], 0.03 * d) << d;
  }
  EXPECT_NEAR(matched[400] / matched[200], 2.0, 0.01);  // linear, not sqrt(2)
  EXPECT_NEAR(matched[200] / matched[100], 2.0, 0.02);
}

TEST(CalibratedUkf, FusingTheUnconstrainedAxisWouldInventInformation) {
  // The same matches fused as full three-dimensional measurements (nothing left out):
  // 400 fusions of 100 m add up to about 5 m, and the sigma falls far below dead
  // reckoning's although no match ever saw anything along the axis.
  const std::vector<double> full = along_axis_sigma(400, true, 1e9);
  EXPECT_LT(full[400], 0.6 * dead_reckoning_along_sigma(400));
}

// Draws from N(0, C).
template <int N>
Vector<N> draw(const Matrix<N>& C, std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  Vector<N> z;
  for (int k = 0; k < N; ++k) z(k) = n01(rng);
  const Eigen::LLT<Matrix<N>> llt(C);
  return llt.matrixL() * z;
}

struct NeesStats {
  double mean = 0.0;  ///< over runs and checkpoints
  int samples = 0;
};

// Monte Carlo: truth drawn from the filter's own prior and process, measurements of the
// full pose every 5 steps; the NEES of the first `dims` states at every 10th step.
NeesStats monte_carlo_nees(CalibrationStates states, int dims, unsigned seed) {
  std::mt19937 rng(seed);
  const MotionNoiseConfig noise;
  const OdometryCalibrationConfig truth_model;  // the drives' errors come from this prior
  UkfConfig ukf;
  ukf.gate_chi2 = 1e9;  // consistency is measured without gating
  const Eigen::Matrix3d P0 = diag3(0.1, 0.1, 0.01), R = diag3(0.05, 0.05, 0.005);
  NeesStats out;
  double sum = 0.0;
  for (int run = 0; run < 200; ++run) {
    CalibratedUkf f(ukf, calibration(states), 10.0);
    f.reset(Pose2(0.0, 0.0, 0.5), P0);
    const Eigen::Vector3d p0 = Eigen::Vector3d(0.0, 0.0, 0.5) + draw<3>(P0, rng);
    Pose2 truth(p0.x(), p0.y(), wrap_angle(p0.z()));
    double s = truth_model.scale_sigma * draw<1>(Matrix<1>::Identity(), rng)(0);
    double b = truth_model.heading_bias_sigma_rad_per_m * draw<1>(Matrix<1>::Identity(), rng)(0);
    for (int k = 1; k <= 150; ++k) {
      const Step st = step_of(relative_motion({1.0, 0.03 * std::sin(0.1 * k)}), noise);
      // The truth: the reading corrected by the true s, b, plus the process noise.
      const Pose2 moved = truth.compose(corrected_motion(st.motion, st.distance_m, s, b));
      const Eigen::Vector3d w = draw<3>(rotate_to_map(st.covariance, truth.heading), rng);
      truth = Pose2(moved.x + w.x(), moved.y + w.y(), wrap_angle(moved.heading + w.z()));
      const double km = std::abs(st.distance_m) / 1000.0;
      s += truth_model.scale_random_walk_per_sqrt_km * std::sqrt(km) * draw<1>(Matrix<1>::Identity(), rng)(0);
      b += truth_model.heading_bias_random_walk_rad_per_m_per_sqrt_km * std::sqrt(km) *
           draw<1>(Matrix<1>::Identity(), rng)(0);
      EXPECT_TRUE(f.predict(st.motion, st.distance_m, st.covariance).ok);
      if (k % 5 == 0) {
        const Eigen::Vector3d v = draw<3>(R, rng);
        f.update(Pose2(truth.x + v.x(), truth.y + v.y(), wrap_angle(truth.heading + v.z())), R);
      }
      if (k % 10 != 0) continue;
      FullState e = FullState::Zero();
      const FullState x = f.state();
      e << x(0) - truth.x, x(1) - truth.y, angle_diff(x(2), truth.heading), x(3) - s, x(4) - b;
      const Eigen::MatrixXd P = f.covariance().topLeftCorner(dims, dims);
      const Eigen::VectorXd ed = e.head(dims);
      sum += ed.dot(P.llt().solve(ed));
      ++out.samples;
    }
  }
  out.mean = sum / out.samples;
  return out;
}

TEST(CalibratedUkf, IsConsistentOverASeededMonteCarloRun) {
  // 200 runs x 15 checkpoints: the mean NEES of a consistent 5-state filter is 5; its
  // standard error here is about 0.1 (checkpoints of one run are correlated).
  const NeesStats full = monte_carlo_nees(CalibrationStates::kScaleAndHeadingBias, 5, 2024);
  EXPECT_EQ(full.samples, 3000);
  EXPECT_GT(full.mean, 4.5);
  EXPECT_LT(full.mean, 5.5);
  // The pose alone (3 of the 5 states) is consistent too.
  const NeesStats pose = monte_carlo_nees(CalibrationStates::kScaleAndHeadingBias, 3, 2024);
  EXPECT_GT(pose.mean, 2.6);
  EXPECT_LT(pose.mean, 3.4);
  // Without the calibration states the same drives are inconsistent: the scale and
  // bias errors are systematic, which the per-step noise does not describe.
  const NeesStats none = monte_carlo_nees(CalibrationStates::kNone, 3, 2024);
  EXPECT_GT(none.mean, 4.5);
  ::testing::Test::RecordProperty("nees_full_5", std::to_string(full.mean));
  ::testing::Test::RecordProperty("nees_pose_3", std::to_string(pose.mean));
  ::testing::Test::RecordProperty("nees_without_calibration_3", std::to_string(none.mean));
}

}  // namespace
}  // namespace umbra::filter
