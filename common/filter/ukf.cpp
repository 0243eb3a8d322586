// Yang et al. 2011, eqs. (7)-(8), over the pose alone (filter/unscented.hpp, N = 3).
#include "filter/ukf.hpp"

#include <cmath>

namespace umbra::filter {
namespace {

Eigen::Vector3d wrapped(const Pose2& p) { return {p.x, p.y, wrap_angle(p.heading)}; }
Pose2 pose_of(const Eigen::Vector3d& v) { return {v.x(), v.y(), wrap_angle(v.z())}; }

}  // namespace

SigmaPoints make_sigma_points(const Pose2& mean, const Eigen::Matrix3d& covariance, const UkfConfig& config) {
  return unscented_points<3>(wrapped(mean), covariance, config, kPoseAngles);
}

Pose2 weighted_pose_mean(const Eigen::Matrix<double, 3, 7>& points, const Eigen::Matrix<double, 7, 1>& weights) {
  return pose_of(weighted_mean<3, 7>(points, weights, kPoseAngles));
}

Ukf::Ukf(const UkfConfig& config) : filter_(config, kPoseAngles) {}

void Ukf::reset(const Pose2& mean, const Eigen::Matrix3d& covariance) { filter_.reset(wrapped(mean), covariance); }

UkfPredictResult Ukf::predict(const ProcessModel& model, const Eigen::Matrix3d& process_noise) {
  return filter_.predict([&model](const Eigen::Vector3d& x) { return wrapped(model(pose_of(x))); }, process_noise);
}

Eigen::Matrix3d rotate_to_map(const Eigen::Matrix3d& covariance, double heading_rad) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  G(0, 0) = c, G(0, 1) = -s, G(1, 0) = s, G(1, 1) = c;
  return symmetric<3>(G * covariance * G.transpose());
}

Eigen::Matrix3d process_noise_in_map(const OdometryIncrement& u, const MotionNoiseConfig& noise, double heading_rad) {
  return rotate_to_map(increment_covariance(u, noise), heading_rad);
}

UkfPredictResult Ukf::predict(const OdometryIncrement& u, const MotionNoiseConfig& noise) {
  // eq. (7): each sigma point moves by eq. (5); the noise is taken at the mean heading.
  const Eigen::Matrix3d q = process_noise_in_map(u, noise, mean().heading);
  return predict([&u](const Pose2& p) { return filter::predict(p, u); }, q);
}

UkfPredictResult Ukf::predict(const Pose2& motion, const Eigen::Matrix3d& motion_covariance) {
  const Eigen::Matrix3d q = rotate_to_map(motion_covariance, mean().heading);
  return predict([&motion](const Pose2& p) { return p.compose(motion); }, q);
}

namespace {

// eq. (8): Z_i = X_i.
Eigen::Vector3d identity(const Eigen::Vector3d& x) { return x; }

}  // namespace

UkfUpdateResult Ukf::innovation(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const {
  return filter_.innovation<3>(wrapped(measured), measurement_noise, identity, kPoseAngles);
}

UkfUpdateResult Ukf::update(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) {
  return filter_.update<3>(wrapped(measured), measurement_noise, identity, kPoseAngles);
}

}  // namespace umbra::filter
