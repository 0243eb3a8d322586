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
#include <memory>
#include <string>

#include "core/sensor_data.hpp"
#include "io/log_source.hpp"  // CarmenMessage, CarmenReadOptions, CarmenReadStats, LogSource

namespace umbra::io {

class CarmenReader : public LogSource {
 public:
  /// Opens `path` ("-" = stdin). Throws FileError when it cannot be opened.
  explicit CarmenReader(const std::string& path, CarmenReadOptions options = {});
  ~CarmenReader() override;
  CarmenReader(const CarmenReader&) = delete;
  CarmenReader& operator=(const CarmenReader&) = delete;

  /// Reads the next message. Returns false at the end of the log.
  bool next(CarmenMessage* out) override;
  const CarmenReadStats& stats() const override;
  /// True once a PARAM line has been read.
  bool has_mounting() const override { return stats().params > 0; }
  /// Laser mounting from the PARAM lines read so far (zero when none).
  SensorMounting mounting() const override;
  const std::string& path() const override;
  double fraction_read() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a whole log into memory (small logs, tests, tools). Throws ParseError when
/// the log holds no laser scan.
Drive read_drive(const std::string& path, CarmenReadOptions options = {}, CarmenReadStats* stats = nullptr);

}  // namespace umbra::io
