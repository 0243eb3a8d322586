#include "filter/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::filter {

OdometryIncrement increment_between(const Pose2& from, const Pose2& to) {
  const Pose2 d = from.between(to);
  const double chord = std::hypot(d.x, d.y);
  // Reversing: the chord points backwards relative to the mean heading of the step.
  const double mid = 0.5 * d.heading;
  const double along = d.x * std::cos(mid) + d.y * std::sin(mid);
  return {along < 0.0 ? -chord : chord, d.heading};
}

Pose2 relative_motion(const OdometryIncrement& u) {
  const double a = 0.5 * u.dr_rad;
  return {u.ds_m * std::cos(a), u.ds_m * std::sin(a), wrap_angle(u.dr_rad)};
}

Pose2 predict(const Pose2& pose, const OdometryIncrement& u) {
  // eq. (5)
  const double a = pose.heading + 0.5 * u.dr_rad;
  return {pose.x + u.ds_m * std::cos(a), pose.y + u.ds_m * std::sin(a), wrap_angle(pose.heading + u.dr_rad)};
}

IncrementSigma increment_sigma(const OdometryIncrement& u, const MotionNoiseConfig& c) {
  const double ds = std::abs(u.ds_m), dr = std::abs(u.dr_rad);
  return {std::max(c.min_translation_sigma_m, c.translation_sigma_per_m * ds),
          std::max(c.min_rotation_sigma_rad, c.rotation_sigma_per_rad * dr + c.rotation_sigma_per_m * ds)};
}

Eigen::Matrix3d increment_covariance(const OdometryIncrement& u, const MotionNoiseConfig& c) {
  const IncrementSigma s = increment_sigma(u, c);
  // In the frame of the chord direction: along-track sigma_t, cross-track from the
  // heading error acting over the chord (half the turn error displaces the midpoint).
  const double along2 = s.translation_m * s.translation_m;
  const double cross = 0.5 * std::abs(u.ds_m) * s.rotation_rad;
  // Plus an independent floor, so the heading/cross-track correlation is never perfect.
  const double cross2 = cross * cross + c.min_translation_sigma_m * c.min_translation_sigma_m;
  const double a = 0.5 * u.dr_rad;
  const double ca = std::cos(a), sa = std::sin(a);
  Eigen::Matrix2d R;
  R << ca, -sa, sa, ca;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.topLeftCorner<2, 2>() = R * Eigen::Vector2d(along2, cross2).asDiagonal() * R.transpose();
  const double rot2 = s.rotation_rad * s.rotation_rad;
  cov(2, 2) = rot2;
  // Heading error and cross-track error are correlated (the same turn error).
  const Eigen::Vector2d cross_dir(-sa, ca);
  const double corr = 0.5 * u.ds_m * rot2;
  cov(0, 2) = cov(2, 0) = corr * cross_dir.x();
  cov(1, 2) = cov(2, 1) = corr * cross_dir.y();
  return cov;
}

}  // namespace umbra::filter
