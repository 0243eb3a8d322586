#pragma once
// Writes CARMEN 0.7 messages that any CARMEN tool (and CarmenReader) reads.
// Gzip when the path ends in ".gz", "-" = stdout. Throws FileError on any write
// failure, std::invalid_argument for a value that could not be read back (a
// non-finite pose or timestamp, a PARAM name or value with blanks). Precision:
// ranges 1 mm, poses 1e-6, timestamps 1e-6 s, scan geometry and mounting exact;
// invalid (NaN) ranges are written as "nan".
#include <memory>
#include <string>

#include "core/sensor_data.hpp"

namespace umbra::io {

class CarmenWriter {
 public:
  explicit CarmenWriter(const std::string& path);
  ~CarmenWriter();  ///< closes; errors on close are swallowed, call close() to see them
  CarmenWriter(const CarmenWriter&) = delete;
  CarmenWriter& operator=(const CarmenWriter&) = delete;

  void comment(const std::string& text);                 ///< "# text"
  void param(const std::string& name, const std::string& value);
  void mounting(const SensorMounting& m);                ///< the three robot_frontlaser PARAM lines
  void odometry(const OdometryReading& odom);            ///< ODOM
  void robotlaser(const LaserScan& scan);                ///< ROBOTLASER1
  /// FLASER: its geometry is implicit, so only scans of 180, 181, 360 or 361 beams
  /// from -90 degrees at CARMEN's increment are accepted (else std::invalid_argument:
  /// write ROBOTLASER1). The maximum range (80 m or PARAM robot_front_laser_max for
  /// readers) and remissions are not written.
  void flaser(const LaserScan& scan);
  /// NMEAGGA; latitude/longitude minutes written with `minute_decimals` decimals.
  void gps(const GpsFix& fix, int minute_decimals = 4);
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a whole drive, messages merged in timestamp order (GPS, then ODOM, then
/// the laser for equal times), as ROBOTLASER1 scans.
void write_drive(const std::string& path, const Drive& drive, const std::string& header_comment,
                 int gps_minute_decimals = 4);

}  // namespace umbra::io
