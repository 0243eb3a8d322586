#pragma once
// Streaming reader for CARMEN 0.7 logs, plain or gzip (detected from the content),
// or standard input ("-"). Reads one message at a time; memory does not grow with the
// log. Understands ODOM, FLASER, ROBOTLASER1, NMEAGGA and PARAM
// robot_frontlaser_{offset,side_offset,angular_offset}; other message types are skipped
// and counted. Every message keeps its line number.
//
// Laser geometry: ROBOTLASER1 carries it; FLASER's is implicit (CARMEN's guess,
// see flaser_geometry in carmen_parse.cpp), with the maximum range of PARAM robot_front_laser_max,
// else 80 m. Both are capped by CarmenReadOptions::max_range_limit_m.
//
// Errors: a malformed line throws ParseError naming file, line and field; with
// lenient = true it is skipped, counted and the first few are kept as warnings.
// Invalid ranges (NaN, negative, infinite) become NaN in the scan and are counted.
// A message whose timestamp does not increase over the previous one of the same kind
// is dropped and counted (and reported in the warnings).
#include <cstdint>
#include <map>
#include <memory>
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
  std::uint64_t scans() const { return flaser + robotlaser; }
};

class CarmenReader {
 public:
  /// Opens `path` ("-" = stdin). Throws FileError when it cannot be opened.
  explicit CarmenReader(const std::string& path, CarmenReadOptions options = {});
  ~CarmenReader();
  CarmenReader(const CarmenReader&) = delete;
  CarmenReader& operator=(const CarmenReader&) = delete;

  /// Reads the next message. Returns false at the end of the log.
  bool next(CarmenMessage* out);
  const CarmenReadStats& stats() const;
  /// Laser mounting from the PARAM lines read so far (zero when none).
  SensorMounting mounting() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a whole log into memory (small logs, tests, tools). Throws ParseError when
/// the log holds no laser scan.
Drive read_drive(const std::string& path, CarmenReadOptions options = {}, CarmenReadStats* stats = nullptr);

}  // namespace umbra::io
