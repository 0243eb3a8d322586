#include "scan/preprocess.hpp"

#include <algorithm>
#include <cstddef>

namespace umbra::scan {

PreprocessResult preprocess(const LaserScan& scan, const SensorMounting& mounting, const PreprocessConfig& config) {
  PreprocessResult out;
  out.beams = scan.size();
  const ProjectedScan projected = project(scan, mounting, config.projection);
  out.invalid_beams = projected.invalid;
  out.no_return_beams = projected.no_return;

  const ClusteringResult clustering = cluster_scan(projected, config.clustering);
  out.clusters_small = clustering.dropped_small;
  const std::vector<PointNormal> normals = estimate_normals(projected, clustering.clusters, config.normals);

  const double min_spacing2 = config.min_point_spacing_m * config.min_point_spacing_m;
  out.points.points.reserve(projected.points.size());
  out.points.normals.reserve(projected.points.size());
  std::vector<char> foliage(config.keep_returns ? projected.points.size() : 0, 0);
  for (const Cluster& c : clustering.clusters) {
    if (is_foliage(cluster_shape(projected, c, normals, config.foliage), config.foliage)) {
      if (config.keep_returns) std::fill(foliage.begin() + static_cast<std::ptrdiff_t>(c.begin), foliage.begin() + static_cast<std::ptrdiff_t>(c.end), 1);
      ++out.clusters_foliage;
      out.points_foliage += c.size();
      continue;
    }
    const std::size_t first = out.points.size();
    const Eigen::Vector2d* last_kept = nullptr;
    for (std::size_t k = c.begin; k < c.end; ++k) {
      const PointNormal& pn = normals[k];
      if (!pn.valid || pn.fit_error_m > config.normals.max_fit_error_m) {
        ++out.points_poor_fit;
        continue;
      }
      if (last_kept && min_spacing2 > 0.0 && (projected.points[k] - *last_kept).squaredNorm() < min_spacing2) {
        ++out.points_thinned;
        continue;
      }
      out.points.points.push_back(projected.points[k]);
      out.points.normals.push_back(pn.normal);
      last_kept = &projected.points[k];
    }
    if (out.points.size() > first) {
      out.clusters.push_back({first, out.points.size()});
      ++out.clusters_kept;
    }
  }
  if (config.keep_returns)
    for (std::size_t k = 0; k < projected.points.size(); ++k)
      if (!foliage[k]) out.returns.push_back(projected.points[k]);
  return out;
}

}  // namespace umbra::scan
