#include "geo/nmea.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace umbra::geo {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Splits "iii.fff" into integer and fraction digits; false unless the text is
/// digits with at most one '.', and at least one digit before it.
bool split_decimal(std::string_view text, std::string_view* integer, std::string_view* fraction) {
  const std::size_t dot = text.find('.');
  *integer = text.substr(0, dot);
  *fraction = dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
  if (integer->empty()) return false;
  for (char c : *integer)
    if (!is_digit(c)) return false;
  for (char c : *fraction)
    if (!is_digit(c)) return false;
  return true;
}

bool parse_unsigned(std::string_view digits, double* out) {
  if (digits.empty()) {
    *out = 0.0;
    return true;
  }
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), *out);
  return r.ec == std::errc() && r.ptr == digits.data() + digits.size();
}

}  // namespace

// CARMEN writes the GGA angles as C doubles ("%lf"), so leading zeros may be gone
// ("750.010000" for 007 deg 50.01 min): the last two integer digits are always the
// whole minutes and whatever precedes them the degrees.
std::optional<NmeaAngle> decode_nmea_angle(std::string_view text, char hemisphere, bool is_longitude) {
  const int degree_digits = is_longitude ? 3 : 2;
  const double max_degrees = is_longitude ? 180.0 : 90.0;
  const char positive = is_longitude ? 'E' : 'N';
  const char negative = is_longitude ? 'W' : 'S';
  if (hemisphere != positive && hemisphere != negative) return std::nullopt;

  std::string_view integer, fraction;
  if (!split_decimal(text, &integer, &fraction)) return std::nullopt;
  if (integer.size() > static_cast<std::size_t>(degree_digits + 2)) return std::nullopt;

  const std::size_t minute_start = integer.size() > 2 ? integer.size() - 2 : 0;
  double degrees = 0.0, minutes = 0.0;
  if (!parse_unsigned(integer.substr(0, minute_start), &degrees)) return std::nullopt;
  // Minutes with their fraction, e.g. "39.6894", parsed as one number.
  const std::string_view minute_text = text.substr(minute_start);
  const auto r = std::from_chars(minute_text.data(), minute_text.data() + minute_text.size(), minutes);
  if (r.ec != std::errc() || r.ptr != minute_text.data() + minute_text.size()) return std::nullopt;
  if (minutes >= 60.0) return std::nullopt;

  const double value = degrees + minutes / 60.0;
  if (value > max_degrees) return std::nullopt;
  NmeaAngle out;
  out.degrees = hemisphere == negative ? -value : value;
  out.resolution_deg = std::pow(10.0, -static_cast<double>(fraction.size())) / 60.0;
  return out;
}

std::string encode_nmea_angle(double degrees, bool is_longitude, int minute_decimals, char* hemisphere) {
  const double max_degrees = is_longitude ? 180.0 : 90.0;
  if (!std::isfinite(degrees) || std::abs(degrees) > max_degrees)
    throw std::invalid_argument("encode_nmea_angle: angle out of range");
  if (minute_decimals < 0 || minute_decimals > 8)
    throw std::invalid_argument("encode_nmea_angle: minute_decimals must be in [0, 8]");
  if (hemisphere) *hemisphere = degrees < 0.0 ? (is_longitude ? 'W' : 'S') : (is_longitude ? 'E' : 'N');

  // Round once, in units of the last written minute decimal, so that 59.99995 min
  // carries into the next degree instead of printing "60.0000".
  long long scale = 1;
  for (int k = 0; k < minute_decimals; ++k) scale *= 10;
  const long long units_per_degree = 60LL * scale;
  const long long units = std::llround(std::abs(degrees) * static_cast<double>(units_per_degree));
  const long long whole_degrees = units / units_per_degree;
  const long long minute_units = units % units_per_degree;
  const long long whole_minutes = minute_units / scale;
  const long long minute_fraction = minute_units % scale;

  const int degree_digits = is_longitude ? 3 : 2;
  std::string out;
  auto append_padded = [&out](long long v, int width) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    for (int k = static_cast<int>(r.ptr - buf); k < width; ++k) out += '0';
    out.append(buf, r.ptr);
  };
  append_padded(whole_degrees, degree_digits);
  append_padded(whole_minutes, 2);
  if (minute_decimals > 0) {
    out += '.';
    append_padded(minute_fraction, minute_decimals);
  }
  return out;
}

// hhmmss(.ss); as for the angles, CARMEN may have dropped leading zeros ("100.000"
// is 00:01:00). A leap second (ss = 60) is accepted.
std::optional<double> decode_nmea_utc(std::string_view text) {
  std::string_view integer, fraction;
  if (!split_decimal(text, &integer, &fraction) || integer.size() > 6) return std::nullopt;
  double whole = 0.0, seconds_fraction = 0.0;
  if (!parse_unsigned(integer, &whole)) return std::nullopt;
  if (!fraction.empty()) {
    const std::string_view frac_text = text.substr(integer.size());  // ".ss"
    const auto r = std::from_chars(frac_text.data(), frac_text.data() + frac_text.size(), seconds_fraction);
    if (r.ec != std::errc() || r.ptr != frac_text.data() + frac_text.size()) return std::nullopt;
  }
  const long long hhmmss = static_cast<long long>(whole);
  const long long hours = hhmmss / 10000, minutes = (hhmmss / 100) % 100, seconds = hhmmss % 100;
  if (hours > 23 || minutes > 59 || seconds > 60) return std::nullopt;
  return static_cast<double>(hours * 3600 + minutes * 60 + seconds) + seconds_fraction;
}

}  // namespace umbra::geo
