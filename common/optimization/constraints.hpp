#pragma once
// The constraint kinds of the map optimisation of Yang et al. 2011, section 3.4 (after
// Lu & Milios 1997, "Globally consistent range scan alignment"), each with its residual
// and its exact Jacobian with respect to additive pose updates (dx, dy, dheading):
//   - relative pose constraints: pairwise scan registration (eq. (2), linearised) and
//     the GPS pose relation between the entry and exit poses X_0, X_n (eq. (3)-(4));
//   - absolute pose priors (GPS-derived entry / exit poses, heading included);
//   - absolute position constraints (one GPS fix seen from a frame's pose).
// A pose update is X <- (x + dx, y + dy, wrap(heading + dheading)): the paper's
// X_i = X^_i + dX_i with dX_i = H_i^-1 V_i.
#include <Eigen/Core>

#include "core/pose2.hpp"
#include "optimization/robust_kernel.hpp"

namespace umbra::optimization {

/// Relative pose constraint between node `from` (i) and node `to` (j).
/// Residual, the form of eq. (3)-(4), component by component in the frame of i:
///   r = g(X_i, X_j) - Z_ij,  g = (R(heading_i)^T (t_j - t_i), heading_j - heading_i),
/// the heading component wrapped with angle_diff(). g is the pose of j seen from i,
/// X_i^-1 (+) X_j, so Z_ij is what pairwise ICP returns for scan j registered in frame i.
struct RelativePoseConstraint {
  int from = 0;
  int to = 0;
  Pose2 measurement;  ///< Z_ij: pose of `to` in the frame of `from`, m / rad
  /// Covariance of (x, y, heading) of Z_ij: m^2, m rad, rad^2.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  RobustKernel kernel;
};

/// Absolute pose prior: r = (x - x_z, y - y_z, angle_diff(heading, heading_z)).
struct PosePrior {
  int node = 0;
  Pose2 measurement;                                         ///< map frame, m / rad
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< m^2, m rad, rad^2
  RobustKernel kernel;
};

/// Absolute position constraint (one GPS fix): the antenna (or the vehicle at the fix's
/// time) sits at `offset_in_robot_m` in the robot frame of the node, so
///   r = R(heading_i) offset + t_i - position.
struct PositionConstraint {
  int node = 0;
  Eigen::Vector2d offset_in_robot_m = Eigen::Vector2d::Zero();  ///< x forward, y left
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();         ///< map frame east, north
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();     ///< m^2
  RobustKernel kernel;
};

struct RelativeLinearization {
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  Eigen::Matrix3d jacobian_from = Eigen::Matrix3d::Zero();  ///< d r / d (x_i, y_i, heading_i)
  Eigen::Matrix3d jacobian_to = Eigen::Matrix3d::Zero();    ///< d r / d (x_j, y_j, heading_j)
};

struct PriorLinearization {
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Identity();
};

struct PositionLinearization {
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, 3> jacobian = Eigen::Matrix<double, 2, 3>::Zero();
};

/// The additive pose update of one Gauss-Newton round, heading wrapped.
Pose2 apply_update(const Pose2& pose, const Eigen::Vector3d& update);

Eigen::Vector3d residual(const RelativePoseConstraint& c, const Pose2& from, const Pose2& to);
Eigen::Vector3d residual(const PosePrior& c, const Pose2& pose);
Eigen::Vector2d residual(const PositionConstraint& c, const Pose2& pose);

RelativeLinearization linearize(const RelativePoseConstraint& c, const Pose2& from, const Pose2& to);
PriorLinearization linearize(const PosePrior& c, const Pose2& pose);
PositionLinearization linearize(const PositionConstraint& c, const Pose2& pose);

}  // namespace umbra::optimization
