#pragma once
// The localizer's end-of-run summary on stderr: scans, status shares, latency
// (median / p99 / max of the per-scan work), real-time factor, map load time.
#include <string>
#include <vector>

#include "io/carmen_reader.hpp"
#include "localization/localizer.hpp"
#include "pipeline/drive_stream.hpp"

namespace umbra::localizer {

struct RunReport {
  std::string map_path, log_path;
  std::size_t map_frames = 0, map_points = 0;
  bool georeferenced = false;
  double map_load_s = 0.0;
  std::string start;                    ///< how the localizer started
  std::uint64_t scans_before_start = 0;  ///< scans released before the start (no pose written)
  localization::LocalizerStats stats;
  std::string calibration_states = "none";  ///< filter::to_string of the estimated states
  filter::OdometryCalibration calibration;   ///< at the last scan
  io::CarmenReadStats log;
  pipeline::DriveStreamStats stream;
  std::vector<double> latency_ms;  ///< per processed scan, wall clock
  std::vector<double> cpu_ms;      ///< the same in thread CPU time (without waits for the CPU)
  double log_span_s = 0.0;         ///< last scan time - first scan time
  double wall_s = 0.0;             ///< the replay, reading and writing included
  double work_s = 0.0;             ///< sum of the per-scan work
};

/// q-quantile (0..1) of the values by linear interpolation; 0 for none.
double quantile(std::vector<double> values, double q);

std::string format_summary(const RunReport& report);

}  // namespace umbra::localizer
