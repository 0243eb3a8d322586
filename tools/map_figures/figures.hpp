#pragma once
// The map comparison figure: one panel per pose set, the map's scans placed by it.
#include <vector>

#include "core/map.hpp"
#include "core/timed_pose.hpp"
#include "io/pose_file.hpp"
#include "viz/figure.hpp"

namespace umbra::tools {

struct FigurePoses {
  std::vector<Pose2> truth;           ///< per frame, map frame (NaN x when unknown)
  std::vector<Pose2> dead_reckoning;  ///< per frame, map frame (empty when not given)
  std::size_t with_truth = 0;
};

/// Ground truth (east/north of truth_origin) moved into the map's frame and matched to
/// the frames by timestamp; dead reckoning rows matched by frame order.
FigurePoses figure_poses(const Map& map, const Trajectory& truth, const GeodeticPoint& truth_origin,
                         const io::PoseTable& dead_reckoning);

viz::Figure three_maps(const Map& map, const FigurePoses& poses, const std::string& title, int width_px);

}  // namespace umbra::tools
