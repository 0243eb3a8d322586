#pragma once
// Yang et al. 2011, section 3.2, first step: split a scan into clusters of neighbouring
// points by the distance between consecutive points, with a range-adaptive breakpoint
// threshold (Borges & Aldon's adaptive breakpoint detector: the largest gap a surface
// seen at the grazing angle lambda can produce, plus three sigma of range noise).
// Clusters of fewer than min_points are dropped (far objects or noise).
#include <vector>

#include "scan/projection.hpp"

namespace umbra::scan {

struct ClusteringConfig {
  double grazing_angle_deg = 10.0;  ///< lambda: shallowest incidence still one surface
  double range_noise_m = 0.03;      ///< sigma of the range measurement
  double min_break_distance_m = 0.10;  ///< never split closer points than this
  int max_missing_beams = 2;        ///< a longer run of missing beams always splits
  int min_points = 5;               ///< paper: clusters smaller than 5 points are removed
};

struct Cluster {
  std::size_t begin = 0;  ///< index into ProjectedScan::points
  std::size_t end = 0;    ///< one past the last
  std::size_t size() const { return end - begin; }
};

struct ClusteringResult {
  std::vector<Cluster> clusters;  ///< kept clusters, in beam order
  std::size_t dropped_small = 0;  ///< clusters below min_points
  std::size_t dropped_points = 0;
};

/// The breakpoint distance between beams that are `beam_gap` increments apart, the
/// previous one at range r_m.
double breakpoint_distance_m(double r_m, double angle_increment_rad, int beam_gap, const ClusteringConfig& config);

ClusteringResult cluster_scan(const ProjectedScan& scan, const ClusteringConfig& config);

}  // namespace umbra::scan
