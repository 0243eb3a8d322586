#pragma once
// Scan adjustment internals (scan_adjustment.hpp; not for use outside this stage): the
// cost the Levenberg-Marquardt steps of adjust_scans must lower. The public scan_cost()
// (scan_adjustment.hpp) is defined with them in scan_cost.cpp.
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "optimization/pose_graph.hpp"
#include "optimization/scan_adjustment.hpp"
#include "optimization/scan_world.hpp"

namespace umbra::optimization::scan_detail {

/// The graph's cost at `poses`: sum of squared Mahalanobis distances.
double graph_cost(const PoseGraph& graph, const std::vector<Pose2>& poses);

/// The whole cost in chi-square units, the points going to the cells that `cells_by` makes.
double total_cost(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                  const ScanAdjustmentConfig& c, const Cells& cells_by);

}  // namespace umbra::optimization::scan_detail
