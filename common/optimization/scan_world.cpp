// Scan adjustment internals: the scans placed in the map frame (scan_world.hpp).
#include "optimization/scan_world.hpp"

#include "core/angles.hpp"
#include "core/laser_noise.hpp"

namespace umbra::optimization::scan_detail {

double point_variance(const Eigen::Vector2d& p, const Eigen::Vector2d& n, const ScanAdjustmentConfig& c) {
  const double base = c.point_sigma_m * c.point_sigma_m;  // the wall's own roughness
  if (!(p.squaredNorm() > 0.0) || (c.point_range_noise_m <= 0.0 && c.point_bearing_noise_deg <= 0.0)) return base;
  return base + laser_point_variance(p, n, c.point_range_noise_m, deg_to_rad(c.point_bearing_noise_deg));
}

std::vector<WorldScan> place_scans(const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                                   const ScanAdjustmentConfig& c) {
  std::vector<WorldScan> out(poses.size());
  for (std::size_t k = 0; k < poses.size() && k < scans.size(); ++k) {
    if (!scans[k]) continue;
    const ScanPoints& s = *scans[k];
    out[k].points.reserve(s.size()), out[k].normals.reserve(s.size());
    out[k].pose = poses[k];
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.points[i].squaredNorm() > c.max_range_m * c.max_range_m) continue;
      out[k].points.push_back(poses[k].transform(s.points[i]));
      out[k].normals.push_back(poses[k].rotate(s.normals[i]));
      out[k].variance.push_back(point_variance(s.points[i], s.normals[i], c));
      out[k].local.push_back(s.points[i]);
    }
  }
  return out;
}

CellPoints gather(const std::vector<WorldScan>& world, const std::vector<Observation>& obs) {
  CellPoints p;
  for (const auto& o : obs) {
    const WorldScan& ws = world[static_cast<std::size_t>(o.frame)];
    p.q.push_back(ws.points[static_cast<std::size_t>(o.point)]);
    p.normals.push_back(ws.normals[static_cast<std::size_t>(o.point)]);
    p.variance.push_back(ws.variance[static_cast<std::size_t>(o.point)]);
  }
  return p;
}

}  // namespace umbra::optimization::scan_detail
