#pragma once
// Pose files shared by every tool (DEVELOPERS.md):
//  - CSV, header "timestamp,x,y,heading,latitude,longitude" then extra columns;
//  - TUM "timestamp x y z qx qy qz qw" (heading as a yaw quaternion, z = 0);
//  - origin files "latitude longitude altitude" (the datasets' NAME.origin).
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/timed_pose.hpp"
#include "geo/local_frame.hpp"
#include "io/text_output.hpp"

namespace umbra::io {

struct PoseRow {
  double timestamp_s = 0.0;
  Pose2 pose;  ///< map frame
  double latitude_deg = std::numeric_limits<double>::quiet_NaN();
  double longitude_deg = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> extra;  ///< one per extra column, as text
};

struct PoseTable {
  std::vector<std::string> extra_columns;
  std::vector<PoseRow> rows;
};

/// Reads a pose CSV; throws ParseError naming file, line and column.
PoseTable read_pose_csv(const std::string& path);
/// Reads TUM; throws ParseError.
Trajectory read_tum(const std::string& path);
/// CSV or TUM, sniffed from the first non-comment line.
PoseTable read_poses(const std::string& path);

void write_pose_csv(const std::string& path, const PoseTable& table);
void write_tum(const std::string& path, const Trajectory& trajectory);

/// Row-at-a-time CSV writer; "-" = stdout. Each row is flushed when line_buffered.
/// Destruction closes; errors there are swallowed (call close() to see them).
class PoseCsvWriter {
 public:
  PoseCsvWriter(const std::string& path, const std::vector<std::string>& extra_columns, bool line_buffered = false);
  /// Throws std::invalid_argument for a non-finite timestamp/x/y/heading or a wrong
  /// number of extra values, FileError when the write fails.
  void write(const PoseRow& row);
  void close();

 private:
  std::unique_ptr<TextOutput> out_;  ///< opened once the header is known to be valid
  std::size_t extra_count_ = 0;
};

/// Row-at-a-time TUM writer; closes on destruction like PoseCsvWriter.
class TumWriter {
 public:
  explicit TumWriter(const std::string& path, bool line_buffered = false);
  void write(const TimedPose& pose);
  void close();

 private:
  TextOutput out_;
};

geo::GeodeticPoint read_origin(const std::string& path);
void write_origin(const std::string& path, const geo::GeodeticPoint& origin);

}  // namespace umbra::io
