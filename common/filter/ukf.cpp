// Yang et al. 2011, eqs. (7)-(8); the scaled unscented transform of Julier & Uhlmann 2004.
#include "filter/ukf.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace umbra::filter {
namespace {

constexpr int kN = 3;
constexpr int kPoints = 2 * kN + 1;

using Points = Eigen::Matrix<double, 3, kPoints>;
using Weights = Eigen::Matrix<double, kPoints, 1>;

Eigen::Vector3d pose_residual(const Eigen::Vector3d& a, const Pose2& b) {
  return {a.x() - b.x, a.y() - b.y, angle_diff(a.z(), b.heading)};
}

Eigen::Vector3d pose_residual(const Pose2& a, const Pose2& b) {
  return {a.x - b.x, a.y - b.y, angle_diff(a.heading, b.heading)};
}

Eigen::Matrix3d symmetric(const Eigen::Matrix3d& m) { return 0.5 * (m + m.transpose()); }

// sum_i W_i (X_i - mean)(X_i - mean)^T with wrapped heading residuals.
Eigen::Matrix3d spread(const Points& points, const Weights& weights, const Pose2& mean) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (int i = 0; i < kPoints; ++i) {
    const Eigen::Vector3d d = pose_residual(Eigen::Vector3d(points.col(i)), mean);
    c += weights(i) * d * d.transpose();
  }
  return c;
}

}  // namespace

SigmaPoints make_sigma_points(const Pose2& mean, const Eigen::Matrix3d& covariance, const UkfConfig& config) {
  SigmaPoints s;
  const double n = kN;
  const double lambda = config.alpha * config.alpha * (n + config.kappa) - n;
  const double scale = n + lambda;
  if (!(scale > 0.0)) return s;
  const Eigen::LLT<Eigen::Matrix3d> llt(scale * symmetric(covariance));
  if (llt.info() != Eigen::Success) return s;
  const Eigen::Matrix3d L = llt.matrixL();
  const Eigen::Vector3d m = mean.vector();
  s.points.col(0) = m;
  for (int k = 0; k < kN; ++k) {
    s.points.col(1 + k) = m + L.col(k);
    s.points.col(1 + kN + k) = m - L.col(k);
  }
  for (int i = 0; i < kPoints; ++i) s.points(2, i) = wrap_angle(s.points(2, i));
  s.mean_weights.setConstant(0.5 / scale);
  s.covariance_weights.setConstant(0.5 / scale);
  s.mean_weights(0) = lambda / scale;
  s.covariance_weights(0) = lambda / scale + (1.0 - config.alpha * config.alpha + config.beta);
  s.ok = true;
  return s;
}

Pose2 weighted_pose_mean(const Points& points, const Weights& weights) {
  double x = 0.0, y = 0.0, sin_sum = 0.0, cos_sum = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    x += weights(i) * points(0, i);
    y += weights(i) * points(1, i);
    sin_sum += weights(i) * std::sin(points(2, i));
    cos_sum += weights(i) * std::cos(points(2, i));
  }
  // Circular mean; when the headings cancel out the central point decides.
  const double heading = std::hypot(sin_sum, cos_sum) > 1e-12 ? std::atan2(sin_sum, cos_sum) : points(2, 0);
  return {x, y, wrap_angle(heading)};
}

Ukf::Ukf(const UkfConfig& config) : config_(config) {}

void Ukf::reset(const Pose2& mean, const Eigen::Matrix3d& covariance) {
  mean_ = Pose2(mean.x, mean.y, wrap_angle(mean.heading));
  covariance_ = symmetric(covariance);
}

UkfPredictResult Ukf::predict(const ProcessModel& model, const Eigen::Matrix3d& process_noise) {
  UkfPredictResult r;
  SigmaPoints s = make_sigma_points(mean_, covariance_, config_);
  if (!s.ok) return r;
  for (int i = 0; i < kPoints; ++i) {
    const Pose2 p = model(Pose2(s.points(0, i), s.points(1, i), s.points(2, i)));
    s.points.col(i) = Eigen::Vector3d(p.x, p.y, wrap_angle(p.heading));
  }
  const Pose2 mean = weighted_pose_mean(s.points, s.mean_weights);
  const Eigen::Matrix3d cov = symmetric(spread(s.points, s.covariance_weights, mean) + process_noise);
  mean_ = mean;
  covariance_ = cov;
  r.ok = true;
  return r;
}

Eigen::Matrix3d rotate_to_map(const Eigen::Matrix3d& covariance, double heading_rad) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  G(0, 0) = c, G(0, 1) = -s, G(1, 0) = s, G(1, 1) = c;
  return symmetric(G * covariance * G.transpose());
}

Eigen::Matrix3d process_noise_in_map(const OdometryIncrement& u, const MotionNoiseConfig& noise, double heading_rad) {
  return rotate_to_map(increment_covariance(u, noise), heading_rad);
}

UkfPredictResult Ukf::predict(const OdometryIncrement& u, const MotionNoiseConfig& noise) {
  // eq. (7): each sigma point moves by eq. (5); the noise is taken at the mean heading.
  const Eigen::Matrix3d q = process_noise_in_map(u, noise, mean_.heading);
  return predict([&u](const Pose2& p) { return filter::predict(p, u); }, q);
}

UkfPredictResult Ukf::predict(const Pose2& motion, const Eigen::Matrix3d& motion_covariance) {
  const Eigen::Matrix3d q = rotate_to_map(motion_covariance, mean_.heading);
  return predict([&motion](const Pose2& p) { return p.compose(motion); }, q);
}

struct Ukf::Moments {
  Pose2 predicted;                         ///< predicted measurement (eq. (8): the pose)
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();   ///< innovation covariance
  Eigen::Matrix3d Pxz = Eigen::Matrix3d::Zero();  ///< state-measurement cross covariance
};

bool Ukf::measurement_moments(const Eigen::Matrix3d& measurement_noise, Moments* out) const {
  const SigmaPoints s = make_sigma_points(mean_, covariance_, config_);
  if (!s.ok) return false;
  // eq. (8): Z_i = X_i.
  const Points& z = s.points;
  out->predicted = weighted_pose_mean(z, s.mean_weights);
  out->S = symmetric(spread(z, s.covariance_weights, out->predicted) + measurement_noise);
  out->Pxz.setZero();
  for (int i = 0; i < kPoints; ++i) {
    const Eigen::Vector3d dx = pose_residual(Eigen::Vector3d(s.points.col(i)), mean_);
    const Eigen::Vector3d dz = pose_residual(Eigen::Vector3d(z.col(i)), out->predicted);
    out->Pxz += s.covariance_weights(i) * dx * dz.transpose();
  }
  return true;
}

namespace {

// The innovation, its covariance and the gate decision from the measurement moments.
UkfUpdateResult gate(const Pose2& measured, const Pose2& predicted, const Eigen::Matrix3d& S,
                     const Eigen::LLT<Eigen::Matrix3d>& llt, double gate_chi2) {
  UkfUpdateResult r;
  r.innovation = pose_residual(measured, predicted);
  r.innovation_covariance = S;
  if (llt.info() != Eigen::Success) return r.numerical_failure = true, r;
  r.mahalanobis2 = r.innovation.dot(llt.solve(r.innovation));
  r.gated = !(r.mahalanobis2 <= gate_chi2);
  return r;
}

}  // namespace

UkfUpdateResult Ukf::innovation(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const {
  Moments m;
  if (!measurement_moments(measurement_noise, &m)) {
    UkfUpdateResult r;
    r.numerical_failure = true;
    return r;
  }
  return gate(measured, m.predicted, m.S, Eigen::LLT<Eigen::Matrix3d>(m.S), config_.gate_chi2);
}

UkfUpdateResult Ukf::update(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) {
  Moments m;
  if (!measurement_moments(measurement_noise, &m)) {
    UkfUpdateResult r;
    r.numerical_failure = true;
    return r;
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(m.S);
  UkfUpdateResult r = gate(measured, m.predicted, m.S, llt, config_.gate_chi2);
  if (r.numerical_failure || r.gated) return r;
  // K = Pxz S^-1, solved: S K^T = Pxz^T (S symmetric).
  const Eigen::Matrix3d K = llt.solve(m.Pxz.transpose()).transpose();
  const Eigen::Vector3d dx = K * r.innovation;
  const Eigen::Matrix3d cov = symmetric(covariance_ - K * m.S * K.transpose());
  if (Eigen::LLT<Eigen::Matrix3d>(cov).info() != Eigen::Success) return r.numerical_failure = true, r;
  mean_ = Pose2(mean_.x + dx.x(), mean_.y + dx.y(), wrap_angle(mean_.heading + dx.z()));
  covariance_ = cov;
  r.accepted = true;
  return r;
}

}  // namespace umbra::filter
