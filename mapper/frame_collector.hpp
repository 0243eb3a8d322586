#pragma once
// Reads a drive log once, streaming: preprocesses every scan (Yang et al. 2011,
// section 3.2), keeps those that become map frames (section 3.3) and the GPS fixes
// that pass the quality filter, in the map frame about the first good fix.
#include <string>
#include <vector>

#include "core/geodetic.hpp"
#include "io/open_log.hpp"
#include "mapper/mapper_config.hpp"
#include "mapping/gps_anchor.hpp"
#include "mapping/keyframes.hpp"

namespace umbra::mapper {

struct CollectedDrive {
  std::vector<mapping::KeyFrame> frames;
  std::size_t frame_count = 0;  ///< frames.size() when read (frames may move on)
  std::vector<mapping::GpsObservation> gps;  ///< accepted fixes, map frame
  bool has_origin = false;
  GeodeticPoint origin;  ///< the first accepted fix
  SensorMounting mounting;
  bool mounting_from_log = false;
  io::CarmenReadStats log;
  std::uint64_t scans = 0;
  std::uint64_t scans_dropped_no_odometry = 0;
  std::uint64_t fixes = 0;
  std::uint64_t fixes_accepted = 0;
  std::uint64_t preprocessed_points = 0;
  std::uint64_t foliage_points = 0;
  std::uint64_t poor_fit_points = 0;
  bool used_laser_odometry = false;
  double seconds = 0.0;
};

/// Reads a CARMEN log or a ROS 1 bag (io::open_log). Throws the reader's ParseError /
/// FileError; ParseError when the log has no scans.
CollectedDrive collect_frames(const std::string& log_path, const MapperConfig& config,
                              const io::LogOptions& log_options);

}  // namespace umbra::mapper
