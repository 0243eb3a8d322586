#pragma once
// From optimised frame poses to the shareable map and the per-frame pose table.
#include <string>
#include <utility>
#include <vector>

#include "core/map.hpp"
#include "io/pose_file.hpp"
#include "mapping/keyframes.hpp"
#include "mapping/map_builder.hpp"

namespace umbra::mapper {

struct FramePoses {
  std::vector<Pose2> poses;
  std::vector<Eigen::Matrix3d> covariances;  ///< may be empty
};

Map assemble_map(const std::vector<mapping::KeyFrame>& frames, const FramePoses& poses, bool georeferenced,
                 const GeodeticPoint& origin, const SensorMounting& mounting,
                 std::vector<std::pair<std::string, std::string>> provenance);

/// The same, the scans moved out of `frames` into the map (no second copy of them).
Map assemble_map(std::vector<mapping::KeyFrame>* frames, const FramePoses& poses, bool georeferenced,
                 const GeodeticPoint& origin, const SensorMounting& mounting,
                 std::vector<std::pair<std::string, std::string>> provenance);

/// The network of the solve (Map::visitors, Map::links: MappingResult::network_links over
/// its map frames and network_visitors), for a later mapper --update.
void store_network(const mapping::MappingResult& result, Map* map);

/// One row per map frame: shared pose columns, then frame_id, sigma_x, sigma_y, sigma_heading, points,
/// drive (the 0-based index of the frame's drive: its --log, after the drives of an --update map).
io::PoseTable frame_pose_table(const Map& map);

/// One row per input frame, map frames and revisits alike (mapping::MappingResult::every_frame;
/// `map` the map assembled from its map frames, in order): the columns of frame_pose_table
/// with frame_id the frame's index in the input and a revisit's sigmas and points 0, then
/// map_frame (1 or 0).
io::PoseTable every_frame_table(const std::vector<mapping::FinalFramePose>& frames, const Map& map);

}  // namespace umbra::mapper
