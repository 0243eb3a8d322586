#include "io/carmen_parse.hpp"

#include <algorithm>
#include <limits>

#include "core/angles.hpp"
#include "geo/nmea.hpp"

namespace umbra::io::detail {
namespace {

constexpr long kMaxBeams = 100000;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Pose2 read_pose(Fields& f, const char* x, const char* y, const char* theta) {
  const double px = f.finite({x});
  const double py = f.finite({y});
  const double ph = f.finite({theta});
  return {px, py, wrap_angle(ph)};
}

/// N ranges into scan->ranges_m; NaN, negative and infinite values become NaN.
void read_ranges(Fields& f, std::size_t n, LaserScan* scan, ParseCounts* counts) {
  scan->ranges_m.resize(n);
  std::uint64_t invalid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = f.number({"range", static_cast<long>(i)});
    if (std::isfinite(r) && r >= 0.0) {
      scan->ranges_m[i] = static_cast<float>(r);
    } else {
      scan->ranges_m[i] = std::numeric_limits<float>::quiet_NaN();
      ++invalid;
    }
  }
  counts->invalid_ranges += invalid;
}

/// ipc_timestamp host [logger_timestamp], then the end of the line. The logger
/// timestamp is optional: some converters of old logs leave it out.
double read_trailer(Fields& f) {
  const double t = f.finite({"timestamp"});
  f.required({"host"});
  const std::string_view logger = f.token();
  double unused = 0.0;
  if (!logger.empty() && !Fields::parse_double(logger, &unused))
    throw FieldError{"logger_timestamp", "expected a number, got " + quoted(logger)};
  if (!f.at_end()) throw FieldError{"end of line", "unexpected extra field " + quoted(f.token())};
  return t;
}

geo::NmeaAngle read_angle(Fields& f, bool is_longitude) {
  const char* value_name = is_longitude ? "longitude" : "latitude";
  const char* orient_name = is_longitude ? "long_orient" : "lat_orient";
  const std::string_view value = f.required({value_name});
  const std::string_view orient = f.required({orient_name});
  const char* hemispheres = is_longitude ? "E or W" : "N or S";
  if (orient.size() != 1 || (is_longitude ? (orient != "E" && orient != "W") : (orient != "N" && orient != "S")))
    throw FieldError{orient_name, std::string("expected ") + hemispheres + ", got " + quoted(orient)};
  const auto angle = geo::decode_nmea_angle(value, orient[0], is_longitude);
  if (!angle)
    throw FieldError{value_name, std::string("expected ") + (is_longitude ? "dddmm.mmmm" : "ddmm.mmmm") +
                                     " with minutes < 60, got " + quoted(value)};
  return *angle;
}

}  // namespace

// CARMEN's own guess for FLASER (src/global/readlog.c: carmen_laser_guess_fov,
// carmen_laser_guess_angle_increment, carmen_string_to_robot_laser_message_orig):
// start angle -pi/2; 181 or 361 beams span 180 degrees including both ends
// (increment pi/180, pi/360); 180 or 360 beams have the same increment with the
// last beam (+90 degrees) left out, i.e. pi/N; any other count is taken as 180
// degrees including both ends, pi/(N-1). (CARMEN's 400/401-beam case, a 100-degree
// field of view that still starts at -90 degrees, is not reproduced.)
ImplicitGeometry flaser_geometry(std::size_t num_beams) {
  ImplicitGeometry g;
  g.angle_min_rad = -kPi / 2.0;
  const double n = static_cast<double>(num_beams);
  if (num_beams == 180 || num_beams == 360)
    g.angle_increment_rad = kPi / n;
  else if (num_beams >= 2)
    g.angle_increment_rad = kPi / (n - 1.0);
  return g;
}

// ODOM x y theta tv rv accel timestamp host logger_timestamp
void parse_odom(Fields& f, OdometryReading* odom) {
  odom->pose = read_pose(f, "x", "y", "theta");
  odom->velocity_mps = f.finite({"tv"});
  odom->turn_rate_radps = f.finite({"rv"});
  f.finite({"accel"});
  odom->timestamp_s = read_trailer(f);
}

// ROBOTLASER1 laser_type start_angle fov angular_resolution max_range accuracy
//   remission_mode N r_1..r_N M rem_1..rem_M laser_x laser_y laser_theta robot_x
//   robot_y robot_theta tv rv forward_safety side_safety turn_axis timestamp host
//   logger_timestamp
void parse_robotlaser(Fields& f, double max_range_limit_m, LaserScan* scan, ParseCounts* counts) {
  f.integer({"laser_type"});
  scan->angle_min_rad = f.finite({"start_angle"});
  f.finite({"fov"});
  scan->angle_increment_rad = f.finite({"angular_resolution"});
  if (scan->angle_increment_rad == 0.0) throw FieldError{"angular_resolution", "must not be zero"};
  const double max_range = f.finite({"max_range"});
  if (max_range <= 0.0) throw FieldError{"max_range", "must be positive"};
  scan->max_range_m = std::min(max_range, max_range_limit_m);
  f.finite({"accuracy"});
  f.integer({"remission_mode"});
  const long n = f.count({"num_ranges"}, 1, kMaxBeams);
  read_ranges(f, static_cast<std::size_t>(n), scan, counts);
  const long m = f.count({"num_remissions"}, 0, kMaxBeams);
  if (m != 0 && m != n)
    throw FieldError{"num_remissions",
                     "expected 0 or num_ranges (" + std::to_string(n) + "), got " + std::to_string(m)};
  scan->remissions.resize(static_cast<std::size_t>(m));
  for (long i = 0; i < m; ++i)
    scan->remissions[static_cast<std::size_t>(i)] = static_cast<float>(f.number({"remission", i}));
  const Pose2 laser = read_pose(f, "laser_x", "laser_y", "laser_theta");
  const Pose2 robot = read_pose(f, "robot_x", "robot_y", "robot_theta");
  for (const char* name : {"tv", "rv", "forward_safety", "side_safety", "turn_axis"}) f.finite({name});
  scan->timestamp_s = read_trailer(f);
  scan->has_odometry_pose = true;
  scan->odometry_pose = robot;
  scan->laser_in_robot = robot.between(laser);  // robot^-1 * laser
}

// FLASER N r_1..r_N x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
// (x y theta: the laser's pose, odom_*: the robot's, both in the odometry frame).
void parse_flaser(Fields& f, double max_range_m, LaserScan* scan, ParseCounts* counts) {
  const long n = f.count({"num_readings"}, 2, kMaxBeams);
  read_ranges(f, static_cast<std::size_t>(n), scan, counts);
  const Pose2 laser = read_pose(f, "x", "y", "theta");
  const Pose2 robot = read_pose(f, "odom_x", "odom_y", "odom_theta");
  scan->timestamp_s = read_trailer(f);
  const ImplicitGeometry g = flaser_geometry(static_cast<std::size_t>(n));
  scan->angle_min_rad = g.angle_min_rad;
  scan->angle_increment_rad = g.angle_increment_rad;
  scan->max_range_m = max_range_m;
  scan->remissions.clear();
  scan->has_odometry_pose = true;
  scan->odometry_pose = robot;
  scan->laser_in_robot = robot.between(laser);
}

// NMEAGGA gpsnr utc latitude lat_orient longitude long_orient quality satellites
//   hdop sea_level altitude geo_sea_level geo_sep data_age timestamp host
//   logger_timestamp
void parse_gga(Fields& f, GpsFix* fix, ParseCounts* counts) {
  f.integer({"gpsnr"});
  const std::string_view utc = f.required({"utc"});
  double utc_number = 0.0;
  if (!Fields::parse_double(utc, &utc_number)) throw FieldError{"utc", "expected hhmmss.ss, got " + quoted(utc)};
  const auto utc_s = geo::decode_nmea_utc(utc);
  fix->utc_s = utc_s ? *utc_s : kNaN;
  if (!utc_s) ++counts->invalid_utc;
  const geo::NmeaAngle lat = read_angle(f, false);
  const geo::NmeaAngle lon = read_angle(f, true);
  fix->latitude_deg = lat.degrees;
  fix->latitude_resolution_deg = lat.resolution_deg;
  fix->longitude_deg = lon.degrees;
  fix->longitude_resolution_deg = lon.resolution_deg;
  fix->quality = static_cast<int>(f.count({"quality"}, 0, 9));
  fix->satellites = static_cast<int>(f.count({"satellites"}, 0, 999));
  fix->hdop = f.number({"hdop"});
  f.finite({"sea_level"});
  fix->altitude_m = f.finite({"altitude"});
  f.finite({"geo_sea_level"});
  f.finite({"geo_sep"});
  f.finite({"data_age"});
  fix->timestamp_s = read_trailer(f);
}

}  // namespace umbra::io::detail
