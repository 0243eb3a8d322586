#include "io/carmen_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/angles.hpp"
#include "geo/nmea.hpp"
#include "io/carmen_parse.hpp"
#include "io/line_reader.hpp"
#include "io/text_format.hpp"

// Precision written (what a reader needs back): ranges 1 mm, poses 1e-6 m / rad,
// timestamps and velocities 1e-6, altitude 1 mm; scan geometry (start angle,
// resolution, maximum range) and mounting exactly (shortest round-trip text).
namespace umbra::io {
namespace {

constexpr const char* kHost = "umbra";
constexpr int kRangeDecimals = 3, kPoseDecimals = 6, kTimeDecimals = 6, kAltitudeDecimals = 3;

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string("CarmenWriter: ") + what + " is not finite");
}

void require_token(const std::string& s, const char* what) {
  if (s.empty() || s.find_first_of(" \t\r\n\v\f") != std::string::npos)
    throw std::invalid_argument(std::string("CarmenWriter: ") + what + " must be one non-empty word, got '" + s + "'");
}

}  // namespace

struct CarmenWriter::Impl {
  LineWriter out;
  std::string line;
  explicit Impl(const std::string& path) : out(path) {}

  void sp() { line += ' '; }
  void fixed(double v, int decimals) {
    sp();
    detail::append_fixed(&line, v, decimals);
  }
  void exact(double v) {
    sp();
    detail::append_exact(&line, v);
  }
  void integer(long long v) {
    sp();
    detail::append_int(&line, v);
  }
  void pose(const Pose2& p) {
    require_finite(p.x, "pose x"), require_finite(p.y, "pose y"), require_finite(p.heading, "pose heading");
    fixed(p.x, kPoseDecimals), fixed(p.y, kPoseDecimals), fixed(p.heading, kPoseDecimals);
  }
  void ranges(const LaserScan& scan) {
    integer(static_cast<long long>(scan.ranges_m.size()));
    for (float r : scan.ranges_m) fixed(static_cast<double>(r), kRangeDecimals);
  }
  /// ipc_timestamp host logger_timestamp, newline, and out it goes.
  void trailer(double timestamp_s) {
    require_finite(timestamp_s, "timestamp");
    fixed(timestamp_s, kTimeDecimals);
    sp(), line += kHost;
    fixed(timestamp_s, kTimeDecimals);
    line += '\n';
    out.write(line);
    line.clear();
  }
};

CarmenWriter::CarmenWriter(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}

CarmenWriter::~CarmenWriter() = default;  // LineWriter closes, swallowing errors

void CarmenWriter::comment(const std::string& text) {
  std::string_view rest(text);
  do {
    const std::size_t nl = rest.find('\n');
    impl_->out.write("# ");
    impl_->out.write(rest.substr(0, nl));
    impl_->out.write("\n");
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  } while (!rest.empty());
}

void CarmenWriter::param(const std::string& name, const std::string& value) {
  require_token(name, "PARAM name");
  require_token(value, "PARAM value");
  impl_->out.write("PARAM " + name + " " + value + " nohost 0\n");
}

void CarmenWriter::mounting(const SensorMounting& m) {
  const Pose2& p = m.laser_in_robot;
  require_finite(p.x, "mounting x"), require_finite(p.y, "mounting y"), require_finite(p.heading, "mounting heading");
  std::string v;
  auto text = [&v](double x) {
    v.clear();
    detail::append_exact(&v, x);
    return v;
  };
  param("robot_frontlaser_offset", text(p.x));
  param("robot_frontlaser_side_offset", text(p.y));
  param("robot_frontlaser_angular_offset", text(p.heading));
}

// ODOM x y theta tv rv accel timestamp host logger_timestamp
void CarmenWriter::odometry(const OdometryReading& odom) {
  Impl& w = *impl_;
  w.line = "ODOM";
  w.pose(odom.pose);
  require_finite(odom.velocity_mps, "tv"), require_finite(odom.turn_rate_radps, "rv");
  w.fixed(odom.velocity_mps, kPoseDecimals), w.fixed(odom.turn_rate_radps, kPoseDecimals);
  w.integer(0);  // acceleration: not kept
  w.trailer(odom.timestamp_s);
}

// ROBOTLASER1 laser_type start_angle fov angular_resolution max_range accuracy
//   remission_mode N ranges M remissions laser_pose robot_pose tv rv
//   forward_safety side_safety turn_axis timestamp host logger_timestamp
// laser_pose = robot_pose * laser_in_robot; without an odometry pose the robot
// pose is written as zero.
void CarmenWriter::robotlaser(const LaserScan& scan) {
  if (scan.ranges_m.empty()) throw std::invalid_argument("CarmenWriter: a scan needs at least one range");
  if (!scan.remissions.empty() && scan.remissions.size() != scan.ranges_m.size())
    throw std::invalid_argument("CarmenWriter: remissions must be empty or one per range");
  require_finite(scan.angle_min_rad, "angle_min"), require_finite(scan.angle_increment_rad, "angle_increment");
  require_finite(scan.max_range_m, "max_range");
  Impl& w = *impl_;
  const Pose2 robot = scan.has_odometry_pose ? scan.odometry_pose : Pose2();
  w.line = "ROBOTLASER1 0";  // laser_type 0: SICK LMS
  w.exact(scan.angle_min_rad);
  w.exact(static_cast<double>(scan.ranges_m.size() - 1) * scan.angle_increment_rad);  // fov, CARMEN's convention
  w.exact(scan.angle_increment_rad);
  w.exact(scan.max_range_m);
  w.line += " 0.01 0";  // accuracy, remission_mode
  w.ranges(scan);
  w.integer(static_cast<long long>(scan.remissions.size()));
  for (float r : scan.remissions) w.exact(static_cast<double>(r));
  w.pose(robot * scan.laser_in_robot);
  w.pose(robot);
  w.line += " 0 0 0 0 0";  // tv rv forward_safety side_safety turn_axis
  w.trailer(scan.timestamp_s);
}

// FLASER N ranges laser_pose robot_pose timestamp host logger_timestamp. The
// geometry is implicit (see flaser_geometry): only 180, 181, 360 or 361 beams from
// -90 degrees at CARMEN's increment, within 1e-4 rad over the scan, are accepted;
// anything else throws std::invalid_argument (write it with robotlaser()). The
// maximum range is not written (readers assume 80 m or PARAM robot_front_laser_max)
// and remissions are dropped.
void CarmenWriter::flaser(const LaserScan& scan) {
  const std::size_t n = scan.ranges_m.size();
  if (n != 180 && n != 181 && n != 360 && n != 361)
    throw std::invalid_argument("CarmenWriter::flaser: FLASER needs 180, 181, 360 or 361 beams, got " +
                                std::to_string(n) + "; use robotlaser()");
  const detail::ImplicitGeometry g = detail::flaser_geometry(n);
  constexpr double kTolerance_rad = 1e-4;
  if (!(std::abs(scan.angle_min_rad - g.angle_min_rad) < kTolerance_rad) ||
      !(std::abs(scan.angle_increment_rad - g.angle_increment_rad) * static_cast<double>(n) < kTolerance_rad))
    throw std::invalid_argument(
        "CarmenWriter::flaser: the scan's angles are not FLASER's implicit 180-degree "
        "geometry; use robotlaser()");
  Impl& w = *impl_;
  const Pose2 robot = scan.has_odometry_pose ? scan.odometry_pose : Pose2();
  w.line = "FLASER";
  w.ranges(scan);
  w.pose(robot * scan.laser_in_robot);
  w.pose(robot);
  w.trailer(scan.timestamp_s);
}

namespace {
/// Seconds of the day as hhmmss.sss ("nan" when not a time of day).
void append_utc(std::string* line, double utc_s) {
  if (!(utc_s >= 0.0 && utc_s < 86400.0)) {
    *line += " nan";
    return;
  }
  const long long ms = std::llround(utc_s * 1000.0);
  const long long hh = ms / 3600000, mm = (ms / 60000) % 60, ss = (ms / 1000) % 60, frac = ms % 1000;
  char buf[32];
  std::snprintf(buf, sizeof(buf), " %02lld%02lld%02lld.%03lld", hh, mm, ss, frac);
  *line += buf;
}
}  // namespace

// NMEAGGA gpsnr utc latitude lat_orient longitude long_orient quality satellites
//   hdop sea_level altitude geo_sea_level geo_sep data_age timestamp host
//   logger_timestamp. Both sea_level and altitude get GpsFix.altitude_m.
void CarmenWriter::gps(const GpsFix& fix, int minute_decimals) {
  Impl& w = *impl_;
  require_finite(fix.altitude_m, "altitude");
  char lat_hemisphere = 'N', lon_hemisphere = 'E';
  const std::string lat = geo::encode_nmea_angle(fix.latitude_deg, false, minute_decimals, &lat_hemisphere);
  const std::string lon = geo::encode_nmea_angle(fix.longitude_deg, true, minute_decimals, &lon_hemisphere);
  w.line = "NMEAGGA 0";
  append_utc(&w.line, fix.utc_s);
  w.line += ' ' + lat + ' ' + lat_hemisphere + ' ' + lon + ' ' + lon_hemisphere;
  w.integer(fix.quality), w.integer(fix.satellites);
  w.exact(fix.hdop);
  w.fixed(fix.altitude_m, kAltitudeDecimals), w.fixed(fix.altitude_m, kAltitudeDecimals);
  w.line += " 0 0 0";  // geo_sea_level geo_sep data_age
  w.trailer(fix.timestamp_s);
}

void CarmenWriter::close() { impl_->out.close(); }

void write_drive(const std::string& path, const Drive& drive, const std::string& header_comment,
                 int gps_minute_decimals) {
  // (time, kind, index); kinds ordered GPS, ODOM, laser for equal times.
  struct Entry {
    double t;
    int kind;
    std::size_t index;
  };
  auto finite_time = [](double t) {
    if (!std::isfinite(t)) throw std::invalid_argument("write_drive: a message has a non-finite timestamp");
    return t;
  };
  std::vector<Entry> order;
  order.reserve(drive.gps.size() + drive.odometry.size() + drive.scans.size());
  for (std::size_t i = 0; i < drive.gps.size(); ++i) order.push_back({finite_time(drive.gps[i].timestamp_s), 0, i});
  for (std::size_t i = 0; i < drive.odometry.size(); ++i)
    order.push_back({finite_time(drive.odometry[i].timestamp_s), 1, i});
  for (std::size_t i = 0; i < drive.scans.size(); ++i) order.push_back({finite_time(drive.scans[i].timestamp_s), 2, i});
  std::stable_sort(order.begin(), order.end(),
                   [](const Entry& a, const Entry& b) { return a.t < b.t || (a.t == b.t && a.kind < b.kind); });

  CarmenWriter w(path);
  if (!header_comment.empty()) w.comment(header_comment);
  w.mounting(drive.mounting);
  for (const Entry& e : order) {
    if (e.kind == 0)
      w.gps(drive.gps[e.index], gps_minute_decimals);
    else if (e.kind == 1)
      w.odometry(drive.odometry[e.index]);
    else
      w.robotlaser(drive.scans[e.index]);
  }
  w.close();
}

}  // namespace umbra::io
