#pragma once
// Scan adjustment internals (scan_adjustment.hpp; not for use outside this stage): the
// frames' points placed in the map frame by the current poses, and a cell's members.
#include <Eigen/Core>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "optimization/scan_adjustment.hpp"

namespace umbra::optimization::scan_detail {

inline Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

/// One point of one frame: scans[frame]->points[point] (after the range limit).
struct Observation {
  int frame = 0;
  int point = 0;
};

/// The points each cell holds, in frame order.
using Cells = std::vector<std::vector<Observation>>;

struct WorldScan {
  std::vector<Eigen::Vector2d> points, normals;
  std::vector<double> variance;  ///< of the point's distance to its line along its normal, m^2
  std::vector<Eigen::Vector2d> local;  ///< the points in the robot frame
  Pose2 pose;
};

/// One cell's points, normals and variances (map frame), in its members' order.
struct CellPoints {
  std::vector<Eigen::Vector2d> q, normals;
  std::vector<double> variance;
};

/// The point-noise variance along the normal `n` (robot frame) of point `p` (robot frame):
/// ScanAdjustmentConfig::point_range_noise_m.
double point_variance(const Eigen::Vector2d& p, const Eigen::Vector2d& n, const ScanAdjustmentConfig& c);

/// Every frame's points within max_range_m, placed by `poses` (a frame without a scan: empty).
std::vector<WorldScan> place_scans(const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                                   const ScanAdjustmentConfig& c);

CellPoints gather(const std::vector<WorldScan>& world, const std::vector<Observation>& obs);

}  // namespace umbra::optimization::scan_detail
