#include "mapper/drive_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/time_index.hpp"
#include "geo/local_frame.hpp"

namespace umbra::mapper {
namespace {

bool same_origin(const GeodeticPoint& a, const GeodeticPoint& b) {
  return a.latitude_deg == b.latitude_deg && a.longitude_deg == b.longitude_deg && a.altitude_m == b.altitude_m;
}

}  // namespace

void add_log_drive(DriveSet* set, CollectedDrive&& drive, const std::string& log) {
  if (set->drives() > 0 && drive.mounting.laser_in_robot.translation() != set->mounting.laser_in_robot.translation())
    std::fprintf(stderr, "mapper: note: %s has another laser mounting; the map keeps the first drive's\n", log.c_str());
  add_drive(set, std::move(drive), log);
}

void add_drive(DriveSet* set, CollectedDrive&& drive, const std::string& label) {
  const int d = set->drives();
  if (set->labels.empty() && set->frames.empty()) set->mounting = drive.mounting;
  if (!set->has_origin && drive.has_origin) set->origin = drive.origin, set->has_origin = true;
  const bool moved = drive.has_origin && !same_origin(drive.origin, set->origin);
  const geo::LocalFrame from(drive.has_origin ? drive.origin : set->origin), to(set->origin);
  for (mapping::GpsObservation g : drive.gps) {
    if (moved) {
      const Eigen::Vector3d enu = to.to_enu(from.to_geodetic(Eigen::Vector3d(g.position_m.x(), g.position_m.y(), 0.0)));
      g.position_m = enu.head<2>();
    }
    g.drive = d;
    set->gps.push_back(g);
  }
  set->frames_per_drive.push_back(drive.frames.size());
  set->fixes_per_drive.push_back(drive.gps.size());
  set->frames.reserve(set->frames.size() + drive.frames.size());
  for (mapping::KeyFrame& f : drive.frames) {
    f.drive = d;
    set->frames.push_back(std::move(f));
  }
  drive.frames.clear();
  drive.gps.clear();
  set->labels.push_back(label);
  set->logs.push_back(std::move(drive));
}

CollectedDrive totals(const DriveSet& set) {
  CollectedDrive t;
  if (set.logs.empty()) return t;
  t = set.logs.front();
  for (std::size_t k = 1; k < set.logs.size(); ++k) {
    const CollectedDrive& d = set.logs[k];
    t.log.lines += d.log.lines, t.log.flaser += d.log.flaser, t.log.robotlaser += d.log.robotlaser;
    t.log.laserscan += d.log.laserscan, t.log.odometry += d.log.odometry, t.log.gps += d.log.gps;
    t.log.malformed += d.log.malformed, t.log.unknown += d.log.unknown;
    t.log.non_increasing += d.log.non_increasing, t.log.invalid_ranges += d.log.invalid_ranges;
    t.scans += d.scans, t.scans_dropped_no_odometry += d.scans_dropped_no_odometry;
    t.fixes += d.fixes, t.fixes_accepted += d.fixes_accepted;
    t.preprocessed_points += d.preprocessed_points, t.foliage_points += d.foliage_points;
    t.poor_fit_points += d.poor_fit_points, t.frame_count += d.frame_count, t.seconds += d.seconds;
    t.has_origin = t.has_origin || d.has_origin;
  }
  return t;
}

std::vector<MapFix> map_fixes(const DriveSet& set) {
  std::vector<MapFix> out;
  TimeIndex frames;
  for (std::size_t k = 0; k < set.frames.size(); ++k) frames.add(set.frames[k].drive, set.frames[k].timestamp_s, k);
  for (const mapping::GpsObservation& g : set.gps) {
    const std::optional<std::size_t> best = frames.nearest(g.drive, g.timestamp_s);
    if (!best) continue;
    MapFix m;
    m.frame = static_cast<std::uint32_t>(*best);
    m.timestamp_s = g.timestamp_s;
    m.position_m = g.position_m;
    m.covariance = 0.5 * (g.covariance + g.covariance.transpose());
    m.offset = set.frames[*best].odometry.between(g.odometry);
    out.push_back(m);
  }
  return out;
}

std::vector<mapping::GpsResidual> drive_gps_residuals(const DriveSet& set, const std::vector<Pose2>& poses,
                                                      const mapping::GpsAnchorConfig& config) {
  if (set.drives() <= 1) return mapping::gps_residuals(set.frames, poses, set.gps, config);
  // One timeline (as the map builder has it), frames without their scans.
  const double gap_s = mapping::timeline_gap_s(config);
  const mapping::DriveTimeline timeline = mapping::make_timeline(set.frames, set.gps, set.drives(), gap_s);
  std::vector<mapping::KeyFrame> light;
  light.reserve(set.frames.size());
  for (const auto& f : set.frames) light.push_back({f.timestamp_s + timeline.shift(f.drive), f.odometry, {}, f.drive});
  return mapping::gps_residuals(light, poses, mapping::on_timeline(set.gps, timeline), config);
}

}  // namespace umbra::mapper
