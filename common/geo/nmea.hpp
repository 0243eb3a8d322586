#pragma once
// NMEA GGA field decoding: "ddmm.mmmm" / "dddmm.mmmm" with a hemisphere letter, and
// hhmmss.ss UTC. Pure text-to-number functions; the CARMEN reader calls them.
#include <optional>
#include <string>
#include <string_view>

namespace umbra::geo {

struct NmeaAngle {
  double degrees = 0.0;         ///< signed: south and west negative
  double resolution_deg = 0.0;  ///< one unit of the last written decimal of the minutes, in degrees
};

/// Decodes "4521.3718" + 'N' (is_longitude = false: 2 degree digits) or
/// "11834.5527" + 'W' (is_longitude = true: 3 degree digits). Returns nullopt when
/// the text is malformed, the hemisphere is not N/S (E/W), minutes >= 60 or the
/// angle is out of range.
std::optional<NmeaAngle> decode_nmea_angle(std::string_view text, char hemisphere, bool is_longitude);

/// Encodes degrees as NMEA text with `minute_decimals` decimals; sets *hemisphere.
std::string encode_nmea_angle(double degrees, bool is_longitude, int minute_decimals, char* hemisphere);

/// "123519.00" -> 45319.0 s of the day; nullopt when malformed.
std::optional<double> decode_nmea_utc(std::string_view text);

}  // namespace umbra::geo
