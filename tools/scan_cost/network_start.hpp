#pragma once
// scan_cost's test of where the mapper's scan adjustment goes: the map's stored network
// (mapper --keep-fixes: its odometry links and GPS fixes) and its frames' scans adjusted as
// the mapper adjusts them, once from the map's poses and once from the ground truth's. A
// map that ends far from the truth even when started there is limited by what its scans,
// odometry and fixes say (the cost's minimum lies there), not by where the solve started.
#include <string>

#include "core/geodetic.hpp"
#include "core/map.hpp"
#include "core/timed_pose.hpp"
#include "optimization/scan_adjustment.hpp"

namespace umbra::tools {

struct NetworkStartReport {
  bool ok = false;
  std::string message;            ///< why not, when !ok
  int frames_with_truth = 0;
  double map_rmse_m = 0.0;        ///< the map's poses against the truth, no alignment
  double from_map_rmse_m = 0.0;   ///< adjusted from the map's poses
  double from_truth_rmse_m = 0.0; ///< adjusted from the truth's
  optimization::ScanAdjustmentResult from_map, from_truth;
};

/// `truth` is in the east/north frame of `truth_origin`; the odometry links' covariances
/// are divided by `odometry_weight` (the mapper's scan_adjustment.odometry_weight).
NetworkStartReport adjust_from_map_and_truth(const Map& map, const Trajectory& truth, const GeodeticPoint& truth_origin,
                                             const optimization::ScanAdjustmentConfig& config, double odometry_weight);

}  // namespace umbra::tools
