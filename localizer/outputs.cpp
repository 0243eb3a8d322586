#include "localizer/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/options.hpp"

namespace umbra::localizer {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

double sigma(double variance) { return std::sqrt(std::max(0.0, variance)); }

}  // namespace

Outputs::Outputs(const OutputPaths& p, const Map& map, bool line_buffered) {
  int to_stdout = 0;
  for (const std::string* s : {&p.poses, &p.tum, &p.nmea, &p.dead_reckoning, &p.map_matching}) to_stdout += *s == "-";
  if (to_stdout > 1) throw app::UsageError("only one output can go to standard output ('-')");
  if (map.georeferenced) frame_.emplace(map.origin), altitude_m_ = map.origin.altitude_m;
  if (!p.nmea.empty() && !map.georeferenced)
    throw app::UsageError("--nmea needs a georeferenced map (this map is in an odometry frame)");
  const auto buffered = [&](const std::string& path) { return line_buffered || path == "-"; };
  if (!p.poses.empty())
    poses_ = std::make_unique<io::PoseCsvWriter>(
        p.poses,
        std::vector<std::string>{"sigma_x", "sigma_y", "sigma_heading", "status", "frame_id", "icp_inliers", "latency_ms"},
        buffered(p.poses));
  if (!p.tum.empty()) tum_ = std::make_unique<io::TumWriter>(p.tum, buffered(p.tum));
  if (!p.nmea.empty()) nmea_ = std::make_unique<NmeaWriter>(p.nmea, buffered(p.nmea));
  if (!p.dead_reckoning.empty())
    dead_reckoning_ = std::make_unique<io::PoseCsvWriter>(p.dead_reckoning, std::vector<std::string>{},
                                                          buffered(p.dead_reckoning));
  if (!p.map_matching.empty())
    map_matching_ = std::make_unique<io::PoseCsvWriter>(p.map_matching, std::vector<std::string>{"matched"},
                                                        buffered(p.map_matching));
}

io::PoseRow Outputs::row(double timestamp_s, const Pose2& pose) const {
  io::PoseRow r;
  r.timestamp_s = timestamp_s;
  r.pose = pose;
  if (frame_) {
    const GeodeticPoint g = frame_->to_geodetic(pose.translation());
    r.latitude_deg = g.latitude_deg, r.longitude_deg = g.longitude_deg;
  }
  return r;
}

void Outputs::write(const localization::ScanResult& s, double latency_ms) {
  if (poses_) {
    io::PoseRow r = row(s.timestamp_s, s.pose);
    r.extra = {fixed(sigma(s.covariance(0, 0)), 4), fixed(sigma(s.covariance(1, 1)), 4),
               fixed(sigma(s.covariance(2, 2)), 6), localization::to_string(s.status), std::to_string(s.frame_id),
               std::to_string(s.icp_inliers), fixed(latency_ms, 3)};
    poses_->write(r);
  }
  if (tum_) tum_->write({s.timestamp_s, s.pose});
  if (nmea_) {
    GgaFix f;
    f.timestamp_s = s.timestamp_s;
    f.position = frame_->to_geodetic(s.pose.translation());
    f.position.altitude_m = altitude_m_;
    f.quality = gga_quality(s.status);
    f.horizontal_sigma_m = std::sqrt(std::max(0.0, s.covariance(0, 0) + s.covariance(1, 1)));
    nmea_->write(f);
  }
}

void Outputs::write_dead_reckoning(double timestamp_s, const Pose2& pose) {
  if (dead_reckoning_) dead_reckoning_->write(row(timestamp_s, pose));
}

void Outputs::write_map_matching(double timestamp_s, const Pose2& pose, bool matched) {
  if (!map_matching_) return;
  io::PoseRow r = row(timestamp_s, pose);
  r.extra = {matched ? "1" : "0"};
  map_matching_->write(r);
}

void Outputs::close() {
  if (poses_) poses_->close();
  if (tum_) tum_->close();
  if (nmea_) nmea_->close();
  if (dead_reckoning_) dead_reckoning_->close();
  if (map_matching_) map_matching_->close();
}

}  // namespace umbra::localizer
