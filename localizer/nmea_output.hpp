#pragma once
// GGA sentences for equipment that expects a GPS receiver. Fix quality (field 6):
//   matched  -> 2 (differential: a map-matched position, decimetre class or better),
//   odometry -> 6 (estimated / dead reckoning, the NMEA 2.3 mode for coasting),
//   lost     -> 0 (fix not available; the position fields are left empty).
// Satellites: 00 (none are used). HDOP carries the horizontal 1-sigma of the estimate
// in metres (sqrt(sigma_x^2 + sigma_y^2)), clamped to [0.1, 99.9]: equipment that
// scales HDOP by a UERE of 1 m reads it as the accuracy. Altitude: the map origin's,
// with a geoid separation of 0. Time: the log timestamp modulo one day, as UTC.
#include <string>

#include "core/geodetic.hpp"
#include "io/text_output.hpp"
#include "localization/localizer.hpp"

namespace umbra::localizer {

struct GgaFix {
  double timestamp_s = 0.0;
  GeodeticPoint position;
  int quality = 0;
  double horizontal_sigma_m = 0.0;
};

int gga_quality(localization::LocalizationStatus status);
/// XOR of the characters between '$' and '*', two upper-case hex digits.
std::string nmea_checksum(const std::string& body);
/// "$GPGGA,...*CS" (no line ending).
std::string format_gga(const GgaFix& fix);

/// Row-at-a-time GGA writer; "-" = stdout. Throws FileError naming the path.
class NmeaWriter {
 public:
  /// Standard output is always line-buffered: a receiver's stream.
  NmeaWriter(const std::string& path, bool line_buffered) : out_(path, line_buffered || path == "-") {}
  void write(const GgaFix& fix) { out_.write(format_gga(fix) + "\r\n"); }
  void close() { out_.close(); }

 private:
  io::TextOutput out_;
};

}  // namespace umbra::localizer
