#include "scan/clustering.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace umbra::scan {

double breakpoint_distance_m(double r_m, double angle_increment_rad, int beam_gap, const ClusteringConfig& config) {
  const double dphi = std::abs(angle_increment_rad) * std::max(1, beam_gap);
  const double lambda = deg_to_rad(config.grazing_angle_deg);
  // A surface at incidence lambda seen from range r spans r sin(dphi) / sin(lambda - dphi).
  const double geometric = lambda > dphi ? r_m * std::sin(dphi) / std::sin(lambda - dphi) : r_m;
  return std::max(config.min_break_distance_m, geometric + 3.0 * config.range_noise_m);
}

ClusteringResult cluster_scan(const ProjectedScan& scan, const ClusteringConfig& config) {
  ClusteringResult out;
  const std::size_t n = scan.points.size();
  if (n == 0) return out;
  auto close_cluster = [&](std::size_t begin, std::size_t end) {
    if (static_cast<int>(end - begin) >= config.min_points) {
      out.clusters.push_back({begin, end});
    } else {
      ++out.dropped_small;
      out.dropped_points += end - begin;
    }
  };
  std::size_t begin = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const int gap = scan.beams[k] - scan.beams[k - 1];
    bool split = gap - 1 > config.max_missing_beams;
    if (!split) {
      const double d = (scan.points[k] - scan.points[k - 1]).norm();
      split = d > breakpoint_distance_m(scan.ranges_m[k - 1], scan.angle_increment_rad, gap, config);
    }
    if (split) {
      close_cluster(begin, k);
      begin = k;
    }
  }
  close_cluster(begin, n);
  return out;
}

}  // namespace umbra::scan
