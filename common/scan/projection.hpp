#pragma once
// Yang et al. 2011, section 3.1: scan points in the vehicle frame, eq. (1) applied to
// the laser mounting. Beams without a usable return are left out but their order kept.
#include <Eigen/Core>
#include <vector>

#include "core/sensor_data.hpp"

namespace umbra::scan {

struct ProjectionConfig {
  double min_range_m = 0.10;  ///< closer returns are the vehicle itself or noise
  /// Returns at or beyond min(this, the scan's max range) are "no return".
  double max_range_m = 80.0;
};

/// Valid beams of one scan, in beam order.
struct ProjectedScan {
  std::vector<Eigen::Vector2d> points;  ///< robot frame, m
  std::vector<double> ranges_m;         ///< measured range of each point
  std::vector<int> beams;               ///< beam index of each point
  Eigen::Vector2d sensor_in_robot = Eigen::Vector2d::Zero();
  double angle_increment_rad = 0.0;
  std::size_t invalid = 0;    ///< NaN or out-of-range values
  std::size_t no_return = 0;  ///< beams at or beyond max range
};

ProjectedScan project(const LaserScan& scan, const SensorMounting& mounting, const ProjectionConfig& config);

}  // namespace umbra::scan
