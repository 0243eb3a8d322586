#pragma once
// Yang et al. 2011, section 3.2: unlike man-made objects, which have a regular
// geometric shape, points from natural objects (tree leaves) are scattered and have a
// high standard deviation. We measure the spread of a cluster about its local line
// fits and the jitter of its ranges from beam to beam (leaves return at random depths;
// a local line fit alone can align itself with the beams and miss that), and, as in
// the paper's standard-deviation analysis, its spread in both principal directions.
// A cluster that is rough, or a compact blob that is scattered both ways, is foliage
// and is removed.
#include <vector>

#include "scan/normals.hpp"

namespace umbra::scan {

struct FoliageConfig {
  bool enabled = true;
  double max_roughness_m = 0.12;     ///< RMS distance of the cluster's points to their local lines
  double max_range_jitter_m = 0.12;  ///< RMS second difference of range along the beams / sqrt(6)
  /// A blob: minor spread above this while minor/major spread exceeds min_blob_ratio ...
  double min_blob_minor_spread_m = 0.15;
  double min_blob_ratio = 0.6;
  /// ... and the roughness is at least this (a clean corner is not foliage).
  double min_blob_roughness_m = 0.03;
};

struct ClusterShape {
  double roughness_m = 0.0;     ///< RMS of the point fit errors
  double range_jitter_m = 0.0;  ///< equals the range noise sigma on a smooth surface
  double major_spread_m = 0.0;  ///< standard deviation along the principal axis
  double minor_spread_m = 0.0;  ///< and across it
};

ClusterShape cluster_shape(const ProjectedScan& scan, const Cluster& cluster, const std::vector<PointNormal>& normals);

bool is_foliage(const ClusterShape& shape, const FoliageConfig& config);

}  // namespace umbra::scan
