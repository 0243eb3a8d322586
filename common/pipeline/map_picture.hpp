#pragma once
// The quick-look picture of a map: every frame's points in the map frame, the frame
// path, and optionally the dead-reckoned path and the GPS fixes it was anchored by.
#include <string>
#include <vector>

#include "core/map.hpp"
#include "viz/figure.hpp"

namespace umbra::pipeline {

struct MapPictureOptions {
  int width_px = 1600;
  std::string title;
  std::vector<Pose2> dead_reckoning;  ///< drawn thin when not empty
  std::vector<Eigen::Vector2d> gps_fixes;
  /// Loop-closure constraints between frames, drawn as thin lines (the paper's Fig. 7).
  std::vector<std::pair<int, int>> loop_edges;
  std::string footer;
};

viz::Figure map_figure(const Map& map, const MapPictureOptions& options);

/// All frame points in the map frame (every `stride`-th point).
std::vector<Eigen::Vector2d> map_points(const Map& map, std::size_t stride = 1);

}  // namespace umbra::pipeline
