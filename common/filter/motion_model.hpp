#pragma once
// Yang et al. 2011, section 4.1, eq. (5): the odometry motion model. Between two time
// steps the vehicle travels ds along an arc and turns by dr; in our heading convention
// (counter-clockwise from east):
//   x' = x + ds cos(r + dr/2),  y' = y + ds sin(r + dr/2),  r' = r + dr.
// The noise model says how uncertain one such increment is; it sizes the ICP
// prediction gates, the odometry constraints of the map and the UKF's process noise.
#include <Eigen/Core>

#include "core/pose2.hpp"

namespace umbra::filter {

/// Odometry between two time steps (eq. (5)'s ds and dr).
struct OdometryIncrement {
  double ds_m = 0.0;   ///< signed: negative when reversing
  double dr_rad = 0.0;
};

/// The increment between two odometry poses (chord length and wrapped turn).
OdometryIncrement increment_between(const Pose2& from, const Pose2& to);

/// eq. (5).
Pose2 predict(const Pose2& pose, const OdometryIncrement& u);

/// Relative motion of eq. (5) expressed in the start pose's frame.
Pose2 relative_motion(const OdometryIncrement& u);

struct MotionNoiseConfig {
  double translation_sigma_per_m = 0.03;    ///< m of error per m travelled (1 sigma)
  double rotation_sigma_per_rad = 0.05;     ///< rad of heading error per rad turned
  double rotation_sigma_per_m = 0.005;      ///< rad of heading error per m travelled
  double min_translation_sigma_m = 0.01;    ///< floor per increment
  double min_rotation_sigma_rad = 0.002;    ///< floor per increment
};

/// 1-sigma of one increment's translation (m) and rotation (rad).
struct IncrementSigma {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};
IncrementSigma increment_sigma(const OdometryIncrement& u, const MotionNoiseConfig& config);

/// Covariance of the relative motion (x, y, heading) in the start pose's frame:
/// along-track from ds, cross-track from the heading error over half the step.
Eigen::Matrix3d increment_covariance(const OdometryIncrement& u, const MotionNoiseConfig& config);

}  // namespace umbra::filter
