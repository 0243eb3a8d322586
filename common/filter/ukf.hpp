#pragma once
// Yang et al. 2011, section 4.3: the UKF that fuses map matching with odometry dead
// reckoning, over the vehicle pose (x, y, heading) alone: the generic filter of
// filter/unscented.hpp with N = 3 and the heading an angle. (The localizer's filter,
// which also estimates the odometry's systematic errors, is filter/calibrated_ukf.hpp.)
//  - Scaled unscented transform (Julier & Uhlmann 2004, the paper's ref. 17): 2n+1
//    sigma points from the Cholesky factor of the covariance, with alpha/beta/kappa.
//  - Process model eq. (7): eq. (5) with the odometry increment; its noise is the
//    increment's covariance (filter/motion_model.hpp), growing with the motion.
//  - Measurement model eq. (8): the pose itself plus noise (the map-matching pose of
//    eq. (6) is the observation), gated by the Mahalanobis distance of the innovation.
// Headings are wrapped in every sigma point, averaged as a circular mean, and every
// residual entering a covariance sum is a wrapped difference.
#include <Eigen/Core>
#include <functional>

#include "core/pose2.hpp"
#include "filter/motion_model.hpp"
#include "filter/unscented.hpp"

namespace umbra::filter {

/// The heading, component 2 of (x, y, heading), is an angle.
inline constexpr AngleMask kPoseAngles = 1u << 2;

/// The 2n+1 = 7 sigma points of a pose distribution and their weights.
using SigmaPoints = SigmaSet<3>;

/// Sigma points of N(mean, covariance) (headings wrapped).
SigmaPoints make_sigma_points(const Pose2& mean, const Eigen::Matrix3d& covariance, const UkfConfig& config);

/// Weighted mean of pose columns: arithmetic in x, y; circular in heading.
Pose2 weighted_pose_mean(const Eigen::Matrix<double, 3, 7>& points, const Eigen::Matrix<double, 7, 1>& weights);

using UkfUpdateResult = UnscentedUpdate<3>;

class Ukf {
 public:
  explicit Ukf(const UkfConfig& config = {});

  void reset(const Pose2& mean, const Eigen::Matrix3d& covariance);
  Pose2 mean() const { return Pose2(filter_.mean().x(), filter_.mean().y(), filter_.mean().z()); }
  const Eigen::Matrix3d& covariance() const { return filter_.covariance(); }
  const UkfConfig& config() const { return filter_.config(); }

  /// Deterministic part of a process model (the noise is additive, in the map frame).
  using ProcessModel = std::function<Pose2(const Pose2&)>;
  /// Propagates the sigma points through `model`; covariance += process_noise.
  UkfPredictResult predict(const ProcessModel& model, const Eigen::Matrix3d& process_noise);
  /// eq. (7): eq. (5) with the odometry increment. The increment's covariance (in the
  /// vehicle frame at the start of the step) is rotated into the map frame.
  UkfPredictResult predict(const OdometryIncrement& u, const MotionNoiseConfig& noise);
  /// eq. (7) with the odometry's own relative motion between two readings: each sigma
  /// point is composed with `motion` (the same as eq. (5) when that motion is an arc,
  /// i.e. one short wheel-odometry step; exact for longer, composite steps). The
  /// covariance is in the vehicle frame at the start of the step.
  UkfPredictResult predict(const Pose2& motion, const Eigen::Matrix3d& motion_covariance);

  /// eq. (8): fuses a measured pose with covariance `measurement_noise`, unless its
  /// innovation is beyond the gate.
  UkfUpdateResult update(const Pose2& measured, const Eigen::Matrix3d& measurement_noise);
  /// The same without fusing: what update() would see (for diagnostics and tests).
  UkfUpdateResult innovation(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const;

 private:
  UnscentedFilter<3> filter_;
};

/// The process noise of one odometry increment in the map frame, for a vehicle at
/// heading `heading_rad`: G C G^T with G = diag(R(heading), 1).
Eigen::Matrix3d process_noise_in_map(const OdometryIncrement& u, const MotionNoiseConfig& noise, double heading_rad);
/// A covariance of (x, y, heading) in a vehicle frame at `heading_rad`, in the map frame.
Eigen::Matrix3d rotate_to_map(const Eigen::Matrix3d& covariance, double heading_rad);

}  // namespace umbra::filter
