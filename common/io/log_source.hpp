#pragma once
// A drive log, whatever its format: the messages in time order, the reader's counts and
// the laser mounting the log carries. io::CarmenReader (CARMEN 0.7, plain or gzip) and
// io::BagReader (ROS 1 bags, io/rosbag_reader.hpp) implement LogSource; io::open_log
// (io/open_log.hpp) picks one by the file's first bytes, not by its name.
// The message and count types are the CARMEN reader's: every format maps onto them.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "core/sensor_data.hpp"

namespace umbra::io {

struct CarmenParam {
  std::string name;   ///< e.g. "robot_frontlaser_offset"
  std::string value;  ///< as written
  SourceLine source;
};

using CarmenMessage = std::variant<OdometryReading, LaserScan, GpsFix, CarmenParam>;

struct CarmenReadOptions {
  bool lenient = false;                        ///< skip and count malformed lines instead of throwing
  bool drop_non_increasing_timestamps = true;  ///< per message kind
  std::size_t max_warnings = 20;               ///< warnings kept in the stats
  /// Scans get max_range_m = min(the logged maximum range, this). SICK LMS logs say
  /// 81.9 m and write their error codes (81.83 dazzled ... 81.91 no return) just below
  /// it, which must not become returns; the datasets' README: ">= 80 m means no
  /// return". Infinity keeps the logged value.
  double max_range_limit_m = 80.0;
};

struct CarmenReadStats {
  std::uint64_t lines = 0;
  std::uint64_t odometry = 0;
  std::uint64_t flaser = 0;
  std::uint64_t robotlaser = 0;
  std::uint64_t laserscan = 0;         ///< ROS sensor_msgs/LaserScan messages (bags: lines = messages)
  std::uint64_t gps = 0;
  std::uint64_t params = 0;
  std::uint64_t comments = 0;          ///< '#' lines and blank lines
  std::uint64_t unknown = 0;           ///< lines of other message types, skipped
  std::map<std::string, std::uint64_t> unknown_by_type;
  std::uint64_t malformed = 0;         ///< lenient mode: lines skipped
  std::uint64_t invalid_ranges = 0;    ///< range values that were NaN, negative or infinite
  std::uint64_t non_increasing = 0;    ///< messages dropped for a timestamp that did not increase
  std::uint64_t invalid_utc = 0;       ///< NMEAGGA utc not a valid hhmmss: GpsFix.utc_s = NaN
  std::vector<std::string> warnings;   ///< "file:line: reason", at most max_warnings
  std::uint64_t scans() const { return flaser + robotlaser + laserscan; }
};

using LogMessage = CarmenMessage;
using LogStats = CarmenReadStats;

class LogSource {
 public:
  virtual ~LogSource() = default;
  /// Reads the next message. Returns false at the end of the log.
  virtual bool next(LogMessage* out) = 0;
  virtual const LogStats& stats() const = 0;
  /// True once the log has said where the laser sits (PARAM lines, /tf_static).
  virtual bool has_mounting() const = 0;
  virtual SensorMounting mounting() const = 0;
  virtual const std::string& path() const = 0;
  /// Share of the log read so far in [0, 1], or -1 when unknown (standard input, bags).
  virtual double fraction_read() const { return -1.0; }
};

}  // namespace umbra::io
