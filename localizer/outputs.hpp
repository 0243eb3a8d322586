#pragma once
// Everything the localizer writes per scan, row by row as each scan is done:
//  --poses: timestamp,x,y,heading,latitude,longitude,sigma_x,sigma_y,sigma_heading,
//           status,frame_id,icp_inliers,latency_ms
//  --tum, --nmea (GGA), and the Fig. 23 comparisons of the same run:
//  --compare-dead-reckoning, --compare-map-matching (shared pose columns; the latter
//  adds `matched`, 1 where the raw eq. (6) pose was used).
// Latitude/longitude: from the map's geodetic origin; NaN when the map is not
// georeferenced (and no GGA can be written).
#include <memory>
#include <optional>
#include <string>

#include "core/map.hpp"
#include "geo/local_frame.hpp"
#include "io/pose_file.hpp"
#include "localization/localizer.hpp"
#include "localizer/nmea_output.hpp"

namespace umbra::localizer {

struct OutputPaths {
  std::string poses, tum, nmea, dead_reckoning, map_matching;
};

class Outputs {
 public:
  /// Opens every requested file (throws FileError); "-" = stdout, at most one of them.
  Outputs(const OutputPaths& paths, const Map& map, bool line_buffered);
  void write(const localization::ScanResult& r, double latency_ms);
  void write_dead_reckoning(double timestamp_s, const Pose2& pose);
  void write_map_matching(double timestamp_s, const Pose2& pose, bool matched);
  bool wants_dead_reckoning() const { return dead_reckoning_ != nullptr; }
  bool wants_map_matching() const { return map_matching_ != nullptr; }
  /// Closes everything, throwing FileError on a failed write.
  void close();

 private:
  io::PoseRow row(double timestamp_s, const Pose2& pose) const;

  std::optional<geo::LocalFrame> frame_;
  double altitude_m_ = 0.0;
  std::unique_ptr<io::PoseCsvWriter> poses_, dead_reckoning_, map_matching_;
  std::unique_ptr<io::TumWriter> tum_;
  std::unique_ptr<NmeaWriter> nmea_;
};

}  // namespace umbra::localizer
