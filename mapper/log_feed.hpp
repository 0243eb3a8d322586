#pragma once
// The mapper's streamed input (issue 11): the frames of a drive set go to the map builder
// one at a time as the logs are read (read -> preprocess -> builder), so that a raw scan
// and a frame the builder does not keep are freed at once and peak memory follows the
// frames kept, not the length of the drive. The GPS fixes (and the drives' time spans)
// come from a first pass over each log that does not preprocess the scans
// (collect_fixes): the builder aligns every drive by its entry window before its first
// frame. The frames of an earlier map (--update) come first, moved out of the set.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "mapper/drive_set.hpp"
#include "mapper/frame_collector.hpp"
#include "mapping/map_builder.hpp"

namespace umbra::mapper {

/// Resident and peak memory of this process, MB (0 where /proc is missing).
struct MemoryUse {
  double resident_mb = 0.0, peak_mb = 0.0;
};
MemoryUse memory_use();

/// Progress lines on stderr while the logs stream: share of the log read, frames so far,
/// memory; at most one line per `interval_s`.
struct StreamProgress {
  bool enabled = true;
  double interval_s = 10.0;
};

class LogFeed : public mapping::FrameFeed {
 public:
  /// `set`: the earlier map's frames and every log's fixes (read_fixes_of); its frame
  /// counts and statistics are completed as each log is streamed.
  LogFeed(DriveSet* set, const std::vector<std::string>& logs, const MapperConfig& config,
          const io::LogOptions& log_options, StreamProgress progress);
  bool next(mapping::KeyFrame* out) override;
  /// Frames handed out so far.
  std::size_t frames() const { return handed_; }

 private:
  bool next_of_log(mapping::KeyFrame* out);
  void end_of_log();
  void report(bool force);

  DriveSet* set_;
  std::vector<std::string> logs_;
  const MapperConfig& config_;
  io::LogOptions log_options_;
  StreamProgress progress_;
  std::size_t old_next_ = 0;  // next frame of an earlier map
  std::size_t log_ = 0;       // the log being read
  std::unique_ptr<DriveReader> reader_;
  std::size_t handed_ = 0;
  std::chrono::steady_clock::time_point start_, last_report_;
};

/// The drive set of a streamed run before its first frame: an earlier map's frames and
/// priors (--update), then per log its fixes and statistics (no frames yet).
void add_log_fixes(DriveSet* set, const std::string& log, const MapperConfig& config,
                   const io::LogOptions& log_options);

/// The layout the builder needs: the drives, and their timeline from each drive's time
/// span (frames of an earlier map, scans and fixes of a log).
mapping::StreamLayout stream_layout(const DriveSet& set, const mapping::GpsAnchorConfig& config);

}  // namespace umbra::mapper
