#pragma once
// PCL's kd-tree timed against ours on the same scans (PCL headers stay in pcl_nn.cpp).
#include <vector>

#include "core/scan_points.hpp"

namespace umbra::tools {

struct NnTiming {
  double ours_us = 0.0;  ///< per query
  double pcl_us = 0.0;
};

NnTiming time_nearest_neighbours(const std::vector<ScanPoints>& scans);

}  // namespace umbra::tools
