#pragma once
// A measured pose (eq. (6)) whose covariance may leave directions unconstrained: ICP in
// a tunnel reports about 100 m along the axis and keeps the prediction there; an
// untrusted match is given 1000 m in every direction (section 2). Fused as a full
// three-dimensional measurement, such a pose still adds 1 / sigma^2 of information along
// those directions at every scan, and since its value there is the prediction itself,
// hundreds of scans add up to a confidence the geometry never gave. So the measurement
// is reduced to its observed part: the covariance is diagonalised (heading scaled by
// kHeadingLeverM, so one radian counts as one metre), the directions whose 1-sigma
// exceeds a threshold are left out, and the remaining components of the pose residual
// are measured with their own variances. Nothing along the left-out directions is
// fused, and the information along the rest is exactly what the covariance says.
#include <Eigen/Core>

#include "core/pose2.hpp"

namespace umbra::filter {

/// Metres per radian in the scaled (x, y, heading) space where directions are compared.
inline constexpr double kHeadingLeverM = 1.0;

struct ObservedPose {
  bool ok = false;      ///< false: the covariance could not be diagonalised (nothing observed)
  Pose2 pose;           ///< the measured pose
  int dimensions = 0;   ///< observed directions, 0..3
  /// Rows: unit directions in the scaled space (x, y, kHeadingLeverM * heading), the
  /// observed ones first (smallest variance first), then the left-out ones.
  Eigen::Matrix3d directions = Eigen::Matrix3d::Identity();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();  ///< along each row, scaled units
};

/// The observed part of `pose` measured with `covariance` ((x, y, heading): m^2, m rad,
/// rad^2): the directions whose 1-sigma is at most `unobserved_sigma_m`.
ObservedPose observed_part(const Pose2& pose, const Eigen::Matrix3d& covariance, double unobserved_sigma_m);

/// The scaled residual (x, y, kHeadingLeverM * heading) of `predicted` from the measured
/// pose (heading wrapped), in the basis of `observed.directions`: its first
/// `observed.dimensions` components are the measurement function of the update.
Eigen::Vector3d observed_residual(const ObservedPose& observed, const Pose2& predicted);

/// The largest position 1-sigma (m) of `covariance` across the directions `observed`
/// left out: the uncertainty the measurements can still correct. All of it when
/// nothing was left out.
double observed_position_sigma(const Eigen::Matrix3d& covariance, const ObservedPose& observed);

}  // namespace umbra::filter
