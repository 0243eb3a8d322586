#include "io/carmen_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/angles.hpp"
#include "io/carmen_parse.hpp"
#include "io/error.hpp"
#include "io/line_reader.hpp"

namespace umbra::io {
namespace {

using detail::FieldError;
using detail::Fields;

constexpr std::size_t kMaxUnknownTypes = 256;      // distinct names kept in unknown_by_type
constexpr double kDefaultFlaserMaxRange_m = 80.0;  // CARMEN's own default for FLASER

/// Last accepted timestamp of one message kind.
struct KindClock {
  const char* kind;
  double last_s = -std::numeric_limits<double>::infinity();
  std::uint64_t last_line = 0;
};

std::string format_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6f", t);
  return buf;
}

}  // namespace

struct CarmenReader::Impl {
  std::string path;
  LineReader lines;
  CarmenReadOptions options;
  CarmenReadStats stats;
  double frontlaser_offset_m = 0.0, frontlaser_side_offset_m = 0.0, frontlaser_angular_offset_rad = 0.0;
  double flaser_max_range_m = kDefaultFlaserMaxRange_m;
  KindClock odometry_clock{"odometry"}, laser_clock{"laser"}, gps_clock{"gps"};
  LaserScan scratch;  // buffers recycled between scans

  Impl(const std::string& p, CarmenReadOptions o) : path(p), lines(p), options(o) {}

  void warn(const std::string& text) {
    if (stats.warnings.size() < options.max_warnings) stats.warnings.push_back(text);
  }
  std::string where() const { return lines.name() + ":" + std::to_string(lines.line_number()); }

  /// False (and counted) when the message must be dropped for its timestamp.
  bool accept_time(const char* type, double t, KindClock* clock) {
    if (options.drop_non_increasing_timestamps && !(t > clock->last_s)) {
      ++stats.non_increasing;
      warn(where() + ": " + type + " timestamp " + format_time(t) + " does not increase over the previous " +
           clock->kind + " message's " + format_time(clock->last_s) + " (line " + std::to_string(clock->last_line) +
           "); dropped");
      return false;
    }
    clock->last_s = t, clock->last_line = lines.line_number();
    return true;
  }

  /// Gives a scan held by *out back to scratch so its buffers are reused.
  void recycle(CarmenMessage* out) {
    if (auto* s = std::get_if<LaserScan>(out)) std::swap(*s, scratch);
  }

  bool scan(const char* type, Fields& f, bool robotlaser, CarmenMessage* out) {
    detail::ParseCounts counts;
    if (robotlaser)
      detail::parse_robotlaser(f, options.max_range_limit_m, &scratch, &counts);
    else
      detail::parse_flaser(f, std::min(flaser_max_range_m, options.max_range_limit_m), &scratch, &counts);
    scratch.source.line = lines.line_number();
    if (!accept_time(type, scratch.timestamp_s, &laser_clock)) return false;
    stats.invalid_ranges += counts.invalid_ranges;
    ++(robotlaser ? stats.robotlaser : stats.flaser);
    if (auto* s = std::get_if<LaserScan>(out))
      std::swap(*s, scratch);
    else
      *out = std::move(scratch);
    return true;
  }

  bool odometry(Fields& f, CarmenMessage* out) {
    OdometryReading odom;
    detail::parse_odom(f, &odom);
    odom.source.line = lines.line_number();
    if (!accept_time("ODOM", odom.timestamp_s, &odometry_clock)) return false;
    ++stats.odometry;
    recycle(out);
    *out = odom;
    return true;
  }

  bool gps(Fields& f, CarmenMessage* out) {
    GpsFix fix;
    detail::ParseCounts counts;
    detail::parse_gga(f, &fix, &counts);
    fix.source.line = lines.line_number();
    if (!accept_time("NMEAGGA", fix.timestamp_s, &gps_clock)) return false;
    stats.invalid_utc += counts.invalid_utc;
    ++stats.gps;
    recycle(out);
    *out = fix;
    return true;
  }

  // PARAM name value [host logger_timestamp]
  bool param(Fields& f, CarmenMessage* out) {
    CarmenParam p;
    p.name = std::string(f.required({"name"}));
    const std::string_view value = f.required({"value"});
    p.value = std::string(value);
    p.source.line = lines.line_number();
    double v = 0.0;
    const bool numeric = Fields::parse_double(value, &v) && std::isfinite(v);
    auto number = [&]() {
      if (!numeric) throw FieldError{"value", "expected a number for " + p.name + ", got " + detail::quoted(value)};
      return v;
    };
    if (p.name == "robot_frontlaser_offset")
      frontlaser_offset_m = number();
    else if (p.name == "robot_frontlaser_side_offset")
      frontlaser_side_offset_m = number();
    else if (p.name == "robot_frontlaser_angular_offset")
      frontlaser_angular_offset_rad = number();
    else if (p.name == "robot_front_laser_max") {
      if (number() <= 0.0) throw FieldError{"value", "robot_front_laser_max must be positive"};
      flaser_max_range_m = v;
    }
    ++stats.params;
    recycle(out);
    *out = std::move(p);
    return true;
  }

  void unknown(std::string_view type) {
    ++stats.unknown;
    auto it = stats.unknown_by_type.find(std::string(type));
    if (it != stats.unknown_by_type.end())
      ++it->second;
    else if (stats.unknown_by_type.size() < kMaxUnknownTypes)
      stats.unknown_by_type.emplace(std::string(type), 1);
    else
      ++stats.unknown_by_type["(other types)"];
  }

  /// True when the line gave a message in *out.
  bool parse_line(std::string_view line, CarmenMessage* out) {
    Fields f(line);
    const std::string_view type = f.token();
    if (type.empty() || type[0] == '#') {
      ++stats.comments;
      return false;
    }
    try {
      if (type == "ROBOTLASER1") return scan("ROBOTLASER1", f, true, out);
      if (type == "FLASER") return scan("FLASER", f, false, out);
      if (type == "ODOM") return odometry(f, out);
      if (type == "NMEAGGA") return gps(f, out);
      if (type == "PARAM") return param(f, out);
      unknown(type);
      return false;
    } catch (const FieldError& e) {
      ParseError error(lines.name(), lines.line_number(), std::string(type) + " field '" + e.field + "'", e.reason);
      if (!options.lenient) throw error;
      ++stats.malformed;
      warn(error.what());
      return false;
    }
  }
};

CarmenReader::CarmenReader(const std::string& path, CarmenReadOptions options)
    : impl_(std::make_unique<Impl>(path, options)) {}

CarmenReader::~CarmenReader() = default;

bool CarmenReader::next(CarmenMessage* out) {
  if (!out) throw std::invalid_argument("CarmenReader::next: out must not be null");
  std::string_view line;
  while (impl_->lines.next(&line)) {
    ++impl_->stats.lines;
    if (impl_->parse_line(line, out)) return true;
  }
  return false;
}

const CarmenReadStats& CarmenReader::stats() const { return impl_->stats; }

SensorMounting CarmenReader::mounting() const {
  SensorMounting m;
  m.laser_in_robot = Pose2(impl_->frontlaser_offset_m, impl_->frontlaser_side_offset_m,
                           wrap_angle(impl_->frontlaser_angular_offset_rad));
  return m;
}

const std::string& CarmenReader::path() const { return impl_->path; }
double CarmenReader::fraction_read() const { return impl_->lines.fraction_read(); }

Drive read_drive(const std::string& path, CarmenReadOptions options, CarmenReadStats* stats) {
  CarmenReader reader(path, options);
  Drive drive;
  CarmenMessage message;
  while (reader.next(&message)) {
    if (auto* s = std::get_if<LaserScan>(&message))
      drive.scans.push_back(std::move(*s));
    else if (auto* o = std::get_if<OdometryReading>(&message))
      drive.odometry.push_back(*o);
    else if (auto* g = std::get_if<GpsFix>(&message))
      drive.gps.push_back(*g);
  }
  drive.mounting = reader.mounting();
  if (stats) *stats = reader.stats();
  if (drive.scans.empty()) throw ParseError(path == "-" ? "<stdin>" : path, 0, "", "contains no laser scans");
  return drive;
}

}  // namespace umbra::io
