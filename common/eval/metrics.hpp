#pragma once
// Trajectory scores against ground truth: absolute position and heading errors in the
// reference frame with no alignment, the same after the best 2D rigid fit, and the
// relative error of the motion between consecutive poses.
#include <cstddef>
#include <vector>

#include "eval/association.hpp"
#include "eval/rigid_fit.hpp"

namespace umbra::eval {

/// Summary of a set of non-negative errors. Percentiles interpolate linearly between
/// order statistics (rank q (n - 1) of the sorted values), so the median of an even
/// count is the mean of the two middle values. All zero for an empty set.
struct ErrorStats {
  std::size_t count = 0;
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

/// The q-quantile (q in [0, 1]) of `values` by linear interpolation; 0 for none.
double percentile(std::vector<double> values, double q);
ErrorStats error_stats(const std::vector<double>& values);

struct PoseErrors {
  ErrorStats position_m;   ///< |p_est - p_gt|
  ErrorStats heading_deg;  ///< |angle_diff(h_est, h_gt)|
};

struct RelativeErrors {
  std::size_t pairs = 0;          ///< consecutive associated poses
  ErrorStats translation_m;       ///< |(dp_est) - (dp_gt)| of the motion in the earlier pose's frame
  ErrorStats rotation_deg;        ///< |angle_diff(dh_est, dh_gt)|
};

struct TrajectoryScores {
  std::size_t count = 0;     ///< associated poses scored
  PoseErrors absolute;       ///< in the reference frame, no alignment
  RigidFitResult alignment;  ///< estimate -> reference, fitted on positions
  PoseErrors aligned;        ///< after applying alignment.transform (translation only if degenerate)
  RelativeErrors relative;   ///< alignment-invariant

  // Per associated pose, in time order (for plots and exports).
  std::vector<double> timestamps_s;
  std::vector<double> position_error_m;
  std::vector<double> aligned_position_error_m;
  std::vector<double> heading_error_deg;  ///< signed, angle_diff(h_est, h_gt)
  std::vector<double> aligned_heading_error_deg;
};

/// Applies a rigid transform to a pose (position and heading).
Pose2 apply_transform(const Pose2& transform, const Pose2& pose);

/// Scores associated pairs (as associate() returns them, in time order).
TrajectoryScores score_trajectory(const std::vector<AssociatedPose>& pairs, const RigidFitConfig& fit = {});

}  // namespace umbra::eval
