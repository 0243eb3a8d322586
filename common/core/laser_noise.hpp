#pragma once
// The laser's point noise (the sensor model of Yang et al. 2011, section 5.1): a return at
// range r sits range_sigma along its ray and r * bearing_sigma across it. The one formula
// for the variance of a point's distance to a line that ICP's point-to-line residuals
// (registration/correspondences.cpp), the scan adjustment (optimization/scan_world.cpp)
// and the simulated drives' pose bound (sim/pose_bound.cpp) weigh their points by.
#include <Eigen/Core>
#include <cmath>

namespace umbra {

/// Variance [m^2] of the distance, along the unit normal `n`, of a point at `ray` from its
/// sensor to its line: the range and bearing noise split by the ray's incidence i on the
/// line (cos i = n . ray / |ray|),
///   var = range_sigma^2 cos^2 i + (|ray| bearing_sigma)^2 sin^2 i.
/// Head-on the range noise alone, at grazing incidence the bearing noise alone. A zero ray
/// (no incidence) counts as head-on. (sin^2 i as 1 - cos^2 i unclamped: head-on it may be
/// an ulp below 0, against the range term it is nothing.)
inline double laser_point_variance(const Eigen::Vector2d& ray, const Eigen::Vector2d& n, double range_sigma_m,
                                   double bearing_sigma_rad) {
  const double r2 = ray.squaredNorm();
  const double cos2 = r2 > 0.0 ? std::pow(n.dot(ray), 2) / r2 : 1.0;
  return range_sigma_m * range_sigma_m * cos2 + r2 * bearing_sigma_rad * bearing_sigma_rad * (1.0 - cos2);
}

}  // namespace umbra
