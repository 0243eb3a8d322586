#include "scan/projection.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::scan {

ProjectedScan project(const LaserScan& scan, const SensorMounting& mounting, const ProjectionConfig& config) {
  ProjectedScan out;
  out.sensor_in_robot = mounting.laser_in_robot.translation();
  out.angle_increment_rad = scan.angle_increment_rad;
  const double max_range = std::min(config.max_range_m, scan.max_range_m > 0 ? scan.max_range_m : config.max_range_m);
  out.points.reserve(scan.size());
  out.ranges_m.reserve(scan.size());
  out.beams.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r < 0.0) {
      ++out.invalid;
      continue;
    }
    if (r >= max_range) {
      ++out.no_return;
      continue;
    }
    if (r < config.min_range_m) {
      ++out.invalid;
      continue;
    }
    const double a = scan.beam_angle_rad(i);
    const Eigen::Vector2d in_laser(r * std::cos(a), r * std::sin(a));
    out.points.push_back(mounting.laser_in_robot.transform(in_laser));  // eq. (1)
    out.ranges_m.push_back(r);
    out.beams.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace umbra::scan
