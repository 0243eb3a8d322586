#pragma once
// Reads a drive log once, streaming: preprocesses every scan (Yang et al. 2011,
// section 3.2), keeps those that become map frames (section 3.3) and the GPS fixes
// that pass the quality filter, in the map frame about the first good fix. A raw scan
// and a preprocessed scan that is no map frame are gone before the next scan is read.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "core/geodetic.hpp"
#include "io/open_log.hpp"
#include "mapper/mapper_config.hpp"
#include "mapping/gps_anchor.hpp"
#include "mapping/keyframes.hpp"

namespace umbra::pipeline {
class DriveStream;
}
namespace umbra::geo {
class LocalFrame;
}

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
  double first_s = 0.0, last_s = 0.0;  ///< time of the first and last scan or accepted fix
  double seconds = 0.0;
};

/// One log, one event at a time: next_frame() reads on until the next map frame (the
/// fixes met on the way go into drive().gps). With `preprocess` false, scans are only
/// counted (a pass for the GPS fixes alone: the fixes are those of a full pass).
class DriveReader {
 public:
  /// Throws the reader's FileError / ParseError.
  DriveReader(const std::string& log_path, const MapperConfig& config, const io::LogOptions& log_options,
              bool preprocess = true);
  ~DriveReader();
  /// The next map frame; false at the end of the log (then finish() has run).
  bool next_frame(mapping::KeyFrame* out);
  /// Reads to the end (keeping no frame when preprocess is false).
  void read_all();
  const CollectedDrive& drive() const { return drive_; }
  CollectedDrive& drive() { return drive_; }
  /// Share of the log read, in [0, 1] (-1: unknown).
  double fraction_read() const { return log_->fraction_read(); }

 private:
  void on_fix(const GpsFix& fix, const Pose2& odometry);
  void finish();

  std::string path_;
  const MapperConfig& config_;
  bool preprocess_;
  std::unique_ptr<io::LogSource> log_;
  std::unique_ptr<pipeline::DriveStream> stream_;
  mapping::FrameSelector selector_;
  std::unique_ptr<geo::LocalFrame> frame_;
  CollectedDrive drive_;
  bool any_time_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_;
};

/// Reads a CARMEN log or a ROS 1 bag (io::open_log) into memory. Throws the reader's
/// ParseError / FileError; ParseError when the log has no scans.
CollectedDrive collect_frames(const std::string& log_path, const MapperConfig& config,
                              const io::LogOptions& log_options);

/// Prints the line of a log read in full (its map frames, scans and fixes) and stops with
/// ParseError when it gave fewer than 2 map frames.
void report_log_read(const std::string& log_path, const CollectedDrive& drive);

/// The GPS fixes (and statistics) of a log without preprocessing its scans: the first
/// pass of a streamed mapping, whose GPS windows must be known before the first frame.
CollectedDrive collect_fixes(const std::string& log_path, const MapperConfig& config,
                             const io::LogOptions& log_options);

}  // namespace umbra::mapper
