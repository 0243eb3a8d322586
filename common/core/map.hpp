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

/// A GPS fix the map was anchored by, kept so that a later `mapper --update` anchors the
/// map's frames again as the first solve did (its fixes are otherwise lost with the log).
struct MapFix {
  std::uint32_t frame = 0;   ///< index (not id) of the map frame nearest in time, same drive
  double timestamp_s = 0.0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();     ///< map frame east, north
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m^2
  Pose2 offset;  ///< the robot at the fix's time, in the robot frame at that map frame (odometry)
};

/// A frame of a drive that only revisited the map's places (no scan kept): a node of the
/// map's stored network (optional GRPH section), so that mapper --update solves the old
/// drives' links again as they were.
struct MapVisitor {
  std::uint32_t drive = 0;
  double timestamp_s = 0.0;
  Pose2 pose;  ///< map frame
};

/// A link of the map's stored network: between nodes `from` and `to`, where a node below
/// the frame count is that map frame (index, not id) and node frames.size() + v is
/// visitor v. As the network had it before the solve weighted it: the registration's own
/// covariance (the solve's variance components scale it again).
struct MapLink {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  std::uint32_t kind = 0;  ///< 0 sequential, 1 odometry, 2 loop closure, 3 dense overlap
  Pose2 measurement;       ///< pose of `to` in `from`
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< m^2, m rad, rad^2
};
inline constexpr std::uint32_t kMapLinkKinds = 4;

/// Where a kept fix (Map::fixes, same order) sits in the stored network: the node nearest
/// in time of its drive (map frame or visitor, numbered as MapLink's) and the robot at the
/// fix's time in that node's robot frame (odometry), so that an update anchors the network
/// as the run that made it did (a fix's map frame may lie far back when visitors follow).
struct MapFixNode {
  std::uint32_t node = 0;
  Pose2 offset;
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
  /// The fixes the map was anchored by (optional FIXS section): written for maps of
  /// several drives and on request (mapper --keep-fixes); empty otherwise.
  std::vector<MapFix> fixes;
  /// The stored network (optional GRPH section): empty in maps that predate it.
  std::vector<MapVisitor> visitors;
  std::vector<MapLink> links;
  std::vector<MapFixNode> fix_nodes;  ///< one per kept fix, with the network
};

}  // namespace umbra
