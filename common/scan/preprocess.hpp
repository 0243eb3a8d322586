#pragma once
// Yang et al. 2011, section 3.2 "Scan data preprocessing": the whole chain from a raw
// scan to the points with normals that registration and map frames use:
// projection (eq. (1)), clustering, small-cluster and foliage removal, normals, and
// removal of points with a poor line fit.
#include <vector>

#include "core/scan_points.hpp"
#include "core/sensor_data.hpp"
#include "scan/clustering.hpp"
#include "scan/foliage.hpp"
#include "scan/normals.hpp"
#include "scan/projection.hpp"

namespace umbra::scan {

struct PreprocessConfig {
  ProjectionConfig projection;
  ClusteringConfig clustering;
  NormalConfig normals;
  FoliageConfig foliage;
  /// Thin each cluster so consecutive kept points are at least this far apart (0 = keep all).
  double min_point_spacing_m = 0.0;
  /// Fill PreprocessResult::returns (not a configuration key: set by the programs that need it).
  bool keep_returns = false;
};

struct PreprocessResult {
  ScanPoints points;  ///< robot frame, with unit normals
  std::size_t beams = 0;
  std::size_t invalid_beams = 0;
  std::size_t no_return_beams = 0;
  std::size_t clusters_kept = 0;
  std::size_t clusters_small = 0;
  std::size_t clusters_foliage = 0;
  std::size_t points_foliage = 0;
  std::size_t points_poor_fit = 0;
  std::size_t points_thinned = 0;
  /// Per kept cluster: [first, last) index range into points.
  std::vector<Cluster> clusters;
  /// With PreprocessConfig::keep_returns: every return (robot frame) but those of foliage
  /// clusters, with the small clusters' and the poorly fitted points (no normals).
  std::vector<Eigen::Vector2d> returns = {};
};

PreprocessResult preprocess(const LaserScan& scan, const SensorMounting& mounting, const PreprocessConfig& config);

}  // namespace umbra::scan
