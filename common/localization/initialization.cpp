#include "localization/initialization.hpp"

#include <algorithm>
#include <cmath>

#include "eval/rigid_fit.hpp"

namespace umbra::localization {

void GpsInitializer::add(const Eigen::Vector2d& fix_m, const Eigen::Matrix2d& fix_covariance, const Pose2& odometry) {
  if (static_cast<int>(target_.size()) >= config_.max_fixes) return;
  source_.push_back(odometry.transform(config_.antenna_in_robot_m));
  target_.push_back(fix_m);
  odometry_.push_back(odometry);
  variance_sum_ += 0.5 * fix_covariance.trace();
}

GpsInitResult GpsInitializer::result() const {
  GpsInitResult r;
  r.fixes = target_.size();
  if (target_.empty()) return r;
  for (const auto& s : source_) r.extent_m = std::max(r.extent_m, (s - source_.front()).norm());
  if (static_cast<int>(r.fixes) < config_.min_fixes || r.extent_m < config_.min_extent_m) return r;
  const eval::RigidFitResult fit = eval::fit_rigid_2d(source_, target_);
  if (!fit.ok) return r;
  r.rms_m = fit.rms_after_m;
  r.odometry_to_map = fit.transform;
  r.odometry = odometry_.back();
  r.pose = fit.transform.compose(r.odometry);
  // Uncertainty of the fit: per-axis position variance sigma_p^2 (the fixes' own, or
  // the residual when larger), heading variance sigma_p^2 / sum |s_i - centroid|^2
  // (least-squares rotation), and the heading error acting over the lever arm from
  // the centroid to the last fix.
  const double n = static_cast<double>(r.fixes);
  const double var_p = std::max(variance_sum_ / n, r.rms_m * r.rms_m);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& s : source_) centroid += s;
  centroid /= n;
  double spread = 0.0;
  for (const auto& s : source_) spread += (s - centroid).squaredNorm();
  const double var_h = var_p / std::max(spread, 1e-12);
  const double lever2 = (source_.back() - centroid).squaredNorm();
  const double k = config_.covariance_scale;
  const double st2 = std::max(k * (var_p / n + lever2 * var_h), config_.min_sigma_translation_m * config_.min_sigma_translation_m);
  const double sr2 = std::max(k * var_h, config_.min_sigma_rotation_rad * config_.min_sigma_rotation_rad);
  r.covariance = Eigen::Vector3d(st2, st2, sr2).asDiagonal();
  r.ready = r.rms_m <= config_.max_rms_m;
  return r;
}

Eigen::Matrix3d initial_covariance(const InitialPoseConfig& c) {
  const double t2 = c.sigma_translation_m * c.sigma_translation_m;
  return Eigen::Vector3d(t2, t2, c.sigma_rotation_rad * c.sigma_rotation_rad).asDiagonal();
}

}  // namespace umbra::localization
