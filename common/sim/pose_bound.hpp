#pragma once
// The Cramer-Rao bound of a simulated drive's poses: the smallest covariance any unbiased
// estimator of the poses can reach from the drive's laser ranges, odometry and GPS fixes
// (Yang et al. 2011's data, section 5.1's sensor model). The world's surfaces are unknown
// to the estimator, as in mapping: every wall segment is a line (angle, offset) and every
// trunk a circle (centre, radius), estimated together with the poses and Schur-eliminated.
// What the bound grants the estimator for free (so it stays a lower bound): which surface
// each beam hit, the odometry's systematic errors (scale, turn bias) and the foliage's and
// movers' occlusions. What it does not count: the corners' beam-edge information (which
// beam still hit a wall), which no range-based matcher uses.
//
// A range r at beam direction u (world frame), cast at an angle off by the bearing noise
// and lengthened by the range noise, lies off its surface (normal n) by
//   e = sigma_r (n.u) + r sigma_b (n.u_perp)    (variances add),
// so each return weighs its normal residual by 1 / (sigma_r^2 (n.u)^2 + r^2 sigma_b^2 (n.u_perp)^2).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/pose2.hpp"
#include "sim/odometry_model.hpp"
#include "sim/raycast.hpp"

namespace umbra::sim {

/// One scan: where the robot was (the truth) and its beams.
struct BoundScan {
  Pose2 robot_pose;                ///< world frame
  double angle_min_rad = 0.0;      ///< first beam, laser frame
  double angle_increment_rad = 0.0;
  std::size_t beams = 0;
};

/// A GPS fix of one scan's position.
struct BoundFix {
  std::size_t scan = 0;
  double sigma_m = 0.02;  ///< per axis, noise and rounding together
};

struct PoseBoundConfig {
  double range_sigma_m = 0.04;      ///< laser range noise, one sigma
  double bearing_sigma_rad = 0.0;   ///< laser beam angle noise, one sigma
  double max_range_m = 80.0;        ///< returns at or beyond: none
  double min_range_m = 0.1;         ///< closer returns are not used
  Pose2 laser_in_robot;             ///< mounting
  bool use_scans = true;            ///< false: odometry and fixes only
  bool use_odometry = true;         ///< the odometry's random errors between consecutive scans
  bool anchor_first = false;        ///< hold the first scan's pose exactly (a bound relative to it)
  /// Empty: the scans' returns jointly (every surface shared by every scan that saw it).
  /// Else the scans only in pairs (i, i + gap) for these gaps, each pair's information
  /// its two scans' alone, summed as if independent: a pose graph of ideal pairwise
  /// registrations. It counts each scan once per pair it is in, so it is optimistic and
  /// no bound (the joint one is).
  std::vector<int> pairwise_gaps;
  OdometryConfig odometry;          ///< its variances and integration step
  /// Eigenvalues of a surface's information below this share of its largest are
  /// unobserved directions (a line seen by one return): pseudo-inverse.
  double surface_rank_tolerance = 1e-9;
};

/// The information about the poses (3 per scan: x, y, heading), the surfaces eliminated.
struct PoseInformation {
  Eigen::MatrixXd matrix;          ///< 3N x 3N, dense
  std::size_t returns = 0;         ///< ranges that hit a wall or a trunk and were used
  std::size_t surfaces = 0;        ///< walls and trunks seen
};

struct PoseBoundResult {
  bool ok = false;                          ///< false: the information is singular (no gauge)
  std::vector<Eigen::Matrix3d> covariances; ///< per scan: the bound (x, y, heading)
  std::size_t returns = 0;
  std::size_t surfaces = 0;
  /// sqrt(mean over scans of the bound's trace in x, y): the RMSE of positions no unbiased
  /// estimator beats (per scan; the mean of the variances, so it compares to an RMSE).
  double position_rmse_bound_m = 0.0;
};

/// The information of the scans, odometry and fixes about the poses.
PoseInformation pose_information(const Raycaster& world, const std::vector<BoundScan>& scans,
                                 const std::vector<BoundFix>& fixes, const PoseBoundConfig& config);

/// Inverts pose_information: the bound per scan.
PoseBoundResult pose_bound(const Raycaster& world, const std::vector<BoundScan>& scans,
                           const std::vector<BoundFix>& fixes, const PoseBoundConfig& config);

/// The segments cut into pieces of at most max_length_m each (0: as they are): a bound
/// whose estimator does not know that a wall stays straight beyond a piece.
std::vector<Segment> split_segments(const std::vector<Segment>& segments, double max_length_m);

/// The covariance of the odometry's random errors over the true motion from a to b
/// (eq. (5) integrated in steps of config.step_m, relative pose in a's frame), and its
/// information (pseudo-inverse where a single step leaves no sideways error).
Eigen::Matrix3d odometry_increment_covariance(const Pose2& a, const Pose2& b, const OdometryConfig& config);

}  // namespace umbra::sim
