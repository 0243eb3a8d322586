#pragma once
// What makes a map plausible (maps/README.md, "Validity"): the same rules for the writer
// (never write a map the reader rejects) and the reader. Private to io/.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/map.hpp"

namespace umbra::io::detail {

namespace map_limits {
inline constexpr double kMaxPoseCoordinate_m = 1e7;     ///< |x|, |y| of a frame pose
inline constexpr double kMaxPointCoordinate_m = 1e4;    ///< |x|, |y| of a robot-frame point
inline constexpr double kMaxMountingOffset_m = 100.0;   ///< |x|, |y| of the laser mounting
inline constexpr double kMaxAltitude_m = 1e5;           ///< |altitude| of the origin
inline constexpr double kNormalLengthTolerance = 1e-3;  ///< | |n| - 1 |
inline constexpr double kSymmetryTolerance = 1e-9;      ///< |C_ij - C_ji|, relative to max |C|
inline constexpr double kEigenvalueTolerance = 1e-9;    ///< smallest eigenvalue >= -tol * largest
inline constexpr std::size_t kMaxProvenanceKeyBytes = 256;
}  // namespace map_limits

struct MapProblem {
  std::string field;   ///< e.g. "covariance", "points[12].x"
  std::string reason;  ///< e.g. "not finite (nan)"
};
using MapCheck = std::optional<MapProblem>;

MapCheck check_origin(const GeodeticPoint& origin);
MapCheck check_mounting(const SensorMounting& mounting);
/// One frame on its own: pose, covariance, points and normals.
MapCheck check_frame(const MapFrame& frame);
MapCheck check_covariance(const Eigen::Matrix3d& covariance);
MapCheck check_provenance(const std::vector<std::pair<std::string, std::string>>& provenance);
bool valid_utf8(const std::string& text);

/// Frames in order: ids unique, each drive's frames together (drives in increasing order),
/// timestamps strictly increasing within a drive.
class FrameSequenceCheck {
 public:
  MapCheck add(const MapFrame& frame, std::size_t index);

 private:
  std::unordered_map<std::uint32_t, std::size_t> index_of_id_;
  double last_timestamp_s_ = 0.0;
  std::uint32_t last_drive_ = 0;
  bool any_ = false;
};

/// "frame 3 (id 17)"
std::string frame_label(std::size_t index, std::uint32_t id);

}  // namespace umbra::io::detail
