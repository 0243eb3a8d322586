#pragma once
// Wheel odometry as the vehicle would measure it (Yang et al. 2011, eq. (5)): a
// distance ds and a turn dr per step, integrated as
//   x += ds cos(r + dr/2),  y += ds sin(r + dr/2),  r += dr
// in the odometer's own frame, which starts at 0 0 0. The measured increments carry
// a fixed scale error, a fixed turn bias per metre and zero-mean noise whose variance
// grows with the distance and the turn of the step (so it does not depend on how
// finely the motion is cut into steps).
#include "core/pose2.hpp"
#include "sim/noise.hpp"

namespace umbra::sim {

struct OdometryConfig {
  double scale_error = 0.01;                ///< measured ds = (1 + scale_error) * true ds
  double turn_bias_rad_per_m = 5e-5;        ///< added to dr per metre driven (+ = counter-clockwise)
  double ds_variance_m2_per_m = 1e-4;       ///< var(ds) per metre driven
  double ds_variance_m2_per_rad = 1e-4;     ///< var(ds) per radian turned
  double dr_variance_rad2_per_m = 1e-6;     ///< var(dr) per metre driven
  double dr_variance_rad2_per_rad = 1e-4;   ///< var(dr) per radian turned
  double step_m = 0.05;                     ///< integration step along the path
};

struct OdometryIncrement {
  double ds_m = 0.0;   ///< signed: negative when reversing
  double dr_rad = 0.0;
};

/// Eq. (5).
Pose2 apply_increment(const Pose2& pose, const OdometryIncrement& inc);
/// The increment of the true motion from a to b: the chord length (negative when b is
/// behind a) and the wrapped heading change.
OdometryIncrement true_increment(const Pose2& a, const Pose2& b);
/// The odometer's reading of a true increment. Draws two normals.
OdometryIncrement measure_increment(const OdometryIncrement& truth, const OdometryConfig& config, NoiseStream& noise);

/// Accumulates measured increments along a sequence of true poses.
class Odometer {
 public:
  Odometer(const OdometryConfig& config, NoiseStream noise, const Pose2& start_truth);

  /// The vehicle has moved to `truth` (map frame) since the previous call.
  void move_to(const Pose2& truth);
  /// Pose in the odometer's frame.
  const Pose2& pose() const { return pose_; }
  /// Measured distance driven, m (sum of |ds|).
  double distance_m() const { return distance_m_; }

 private:
  OdometryConfig config_;
  NoiseStream noise_;
  Pose2 last_truth_;
  Pose2 pose_;
  double distance_m_ = 0.0;
};

}  // namespace umbra::sim
