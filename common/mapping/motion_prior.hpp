#pragma once
// The odometry prediction between two map frames: the initial value that starts ICP
// (Yang et al. 2011, section 2: "odometry data is utilized to give initial values"),
// the uncertainty that gates its correspondences and its third trust test, and the
// odometry constraint that keeps the network connected where registration fails.
#include <Eigen/Core>

#include "filter/motion_model.hpp"
#include "registration/icp.hpp"

namespace umbra::mapping {

/// ICP prior for registering the frame at odometry pose `to` in the frame at `from`.
registration::IcpPrior odometry_prior(const Pose2& from, const Pose2& to, const filter::MotionNoiseConfig& noise);

/// Relative pose and covariance of the odometry between two frames.
struct OdometryConstraint {
  Pose2 measurement;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};
OdometryConstraint odometry_constraint(const Pose2& from, const Pose2& to, const filter::MotionNoiseConfig& noise);

}  // namespace umbra::mapping
