#pragma once
// The map another vehicle loads (Yang et al. 2011, section 3.3): map frames
// M_i = {X_i, S_i}, each a robot pose and its preprocessed scan, in a local east/north
// frame about a stored geodetic origin. File format: maps/README.md (io/map_file).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geodetic.hpp"
#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "core/self_check.hpp"
#include "core/sensor_data.hpp"

namespace umbra {

struct MapFrame {
  std::uint32_t id = 0;
  double timestamp_s = 0.0;
  Pose2 pose;                                                 ///< robot pose in the map frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< of (x, y, heading): m^2, m rad, rad^2
  ScanPoints scan;                                            ///< robot frame
  /// The drive the frame came from (0-based, Map::drives); maps of one drive: 0.
  std::uint32_t drive = 0;
};

struct Map {
  bool georeferenced = false;  ///< false: odometry frame, origin meaningless
  GeodeticPoint origin;        ///< of the east/north map frame
  SensorMounting mounting;
  std::vector<MapFrame> frames;
  /// How the map was made: ordered key/value pairs (tool, version, source log,
  /// method, parameters, statistics).
  std::vector<std::pair<std::string, std::string>> provenance;
  /// How good the map is by its own evidence (no ground truth); absent in maps
  /// written before the check existed (the file's optional QUAL section).
  std::optional<MapSelfCheck> self_check;
  /// A label per drive (the mapper's --log files) in a map made from several drives,
  /// the frames of drive d grouped together in time order; empty for one drive.
  std::vector<std::string> drives;
};

}  // namespace umbra
