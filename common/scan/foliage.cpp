#include "scan/foliage.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace umbra::scan {

ClusterShape cluster_shape(const ProjectedScan& scan, const Cluster& cluster, const std::vector<PointNormal>& normals,
                           const FoliageConfig& config) {
  ClusterShape s;
  const double n = static_cast<double>(cluster.size());
  if (cluster.size() == 0) return s;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double sum_fit2 = 0.0;
  std::size_t fitted = 0;
  for (std::size_t k = cluster.begin; k < cluster.end; ++k) {
    mean += scan.points[k];
    if (normals[k].valid) sum_fit2 += normals[k].fit_error_m * normals[k].fit_error_m, ++fitted;
  }
  mean /= n;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (std::size_t k = cluster.begin; k < cluster.end; ++k) {
    const Eigen::Vector2d d = scan.points[k] - mean;
    cov += d * d.transpose();
  }
  cov /= n;
  const double half_trace = 0.5 * cov.trace();
  const double radius = std::hypot(0.5 * (cov(0, 0) - cov(1, 1)), cov(0, 1));
  s.major_spread_m = std::sqrt(std::max(0.0, half_trace + radius));
  s.minor_spread_m = std::sqrt(std::max(0.0, half_trace - radius));
  // A cluster none of whose points could be fitted is all noise.
  s.roughness_m = fitted ? std::sqrt(sum_fit2 / static_cast<double>(fitted)) : 1e9;
  // Second differences of range over consecutive beams: sqrt(6) sigma on a smooth
  // surface away from grazing incidence.
  double sum_d2 = 0.0;
  std::size_t triples = 0;
  for (std::size_t k = cluster.begin + 1; k + 1 < cluster.end; ++k) {
    if (scan.beams[k] - scan.beams[k - 1] != 1 || scan.beams[k + 1] - scan.beams[k] != 1) continue;
    const double d2 = scan.ranges_m[k - 1] - 2.0 * scan.ranges_m[k] + scan.ranges_m[k + 1];
    sum_d2 += d2 * d2, ++triples;
  }
  s.range_jitter_m = triples ? std::sqrt(sum_d2 / (6.0 * static_cast<double>(triples))) : 0.0;
  // Expected jitter of a smooth surface, from each fitted point's range and incidence.
  const double max_tan = std::tan(deg_to_rad(config.max_incidence_deg));
  const double sphi = deg_to_rad(config.bearing_noise_deg);
  double sum_e2 = 0.0;
  std::size_t counted = 0;
  for (std::size_t k = cluster.begin; k < cluster.end; ++k) {
    if (!normals[k].valid) continue;
    const Eigen::Vector2d ray = (scan.points[k] - scan.sensor_in_robot).normalized();
    const double c = std::abs(ray.dot(normals[k].normal));
    const double tan_psi = std::min(max_tan, std::sqrt(std::max(0.0, 1.0 - c * c)) / std::max(c, 1e-9));
    const double bearing = scan.ranges_m[k] * tan_psi * sphi;
    sum_e2 += config.range_noise_m * config.range_noise_m + bearing * bearing;
    ++counted;
  }
  s.expected_jitter_m = counted ? std::sqrt(sum_e2 / static_cast<double>(counted)) : config.range_noise_m;
  return s;
}

bool is_foliage(const ClusterShape& shape, const FoliageConfig& config) {
  if (!config.enabled) return false;
  const double limit = std::max(config.min_foliage_jitter_m, config.max_noise_ratio * shape.expected_jitter_m);
  if (shape.roughness_m > limit || shape.range_jitter_m > limit) return true;
  const bool blob = shape.minor_spread_m > config.min_blob_minor_spread_m &&
                    shape.minor_spread_m > config.min_blob_ratio * shape.major_spread_m;
  return blob && shape.roughness_m >= config.min_blob_roughness_m;
}

}  // namespace umbra::scan
