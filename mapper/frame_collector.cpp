#include "mapper/frame_collector.hpp"

#include <chrono>
#include <memory>

#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "pipeline/drive_stream.hpp"
#include "scan/preprocess.hpp"

namespace umbra::mapper {

CollectedDrive collect_frames(const std::string& log_path, const MapperConfig& config,
                              const io::LogOptions& log_options) {
  const auto start = std::chrono::steady_clock::now();
  CollectedDrive out;
  const std::unique_ptr<io::LogSource> log = io::open_log(log_path, log_options);
  io::LogSource& reader = *log;
  pipeline::DriveStreamOptions so;
  so.sync = pipeline::DriveStreamOptions::Sync::kInterpolate;
  so.max_odometry_gap_s = config.max_odometry_gap_s;
  pipeline::DriveStream stream(reader, so);
  mapping::FrameSelector selector(config.frames);
  std::unique_ptr<geo::LocalFrame> frame;
  out.mounting = config.mounting.mounting();
  pipeline::DriveEvent event;
  while (stream.next(&event)) {
    if (!out.mounting_from_log && reader.has_mounting()) {
      out.mounting = reader.mounting();
      out.mounting_from_log = true;
    }
    if (auto* s = std::get_if<pipeline::SyncedScan>(&event)) {
      ++out.scans;
      const scan::PreprocessResult pre = scan::preprocess(s->scan, out.mounting, config.scan);
      out.foliage_points += pre.points_foliage;
      out.poor_fit_points += pre.points_poor_fit;
      if (!selector.accept(s->odometry, pre.points.size())) continue;
      out.preprocessed_points += pre.points.size();
      out.frames.push_back({s->scan.timestamp_s, s->odometry, pre.points});
      continue;
    }
    const auto& f = std::get<pipeline::SyncedFix>(event);
    ++out.fixes;
    if (!geo::accept_fix(f.fix, config.gps_filter)) continue;
    ++out.fixes_accepted;
    if (!frame) {
      out.origin = {f.fix.latitude_deg, f.fix.longitude_deg, f.fix.altitude_m};
      out.has_origin = true;
      frame = std::make_unique<geo::LocalFrame>(out.origin);
    }
    const Eigen::Vector3d enu = frame->to_enu({f.fix.latitude_deg, f.fix.longitude_deg, f.fix.altitude_m});
    out.gps.push_back({f.fix.timestamp_s, enu.head<2>(), geo::fix_covariance_en(f.fix, config.gps_filter), f.odometry});
  }
  out.log = reader.stats();
  out.frame_count = out.frames.size();
  out.scans_dropped_no_odometry = stream.stats().dropped_no_odometry;
  out.used_laser_odometry = stream.stats().used_laser_odometry;
  if (out.log.scans() == 0) throw ParseError(log_path, 0, "", "the log contains no laser scans (FLASER, ROBOTLASER1 or LaserScan)");
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace umbra::mapper
