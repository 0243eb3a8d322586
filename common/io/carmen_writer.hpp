#pragma once
// Writes CARMEN 0.7 messages that any CARMEN tool (and CarmenReader) reads.
// Gzip when the path ends in ".gz". Throws FileError on any write failure.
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
  void flaser(const LaserScan& scan);                    ///< FLASER (180-degree geometry)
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
