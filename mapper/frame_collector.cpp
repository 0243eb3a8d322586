#include "mapper/frame_collector.hpp"

#include <algorithm>
#include <cstdio>
#include <variant>

#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "pipeline/drive_stream.hpp"
#include "scan/preprocess.hpp"

namespace umbra::mapper {
namespace {

pipeline::DriveStreamOptions stream_options(const MapperConfig& config) {
  pipeline::DriveStreamOptions so;
  so.sync = pipeline::DriveStreamOptions::Sync::kInterpolate;
  so.max_odometry_gap_s = config.max_odometry_gap_s;
  return so;
}

}  // namespace

DriveReader::DriveReader(const std::string& log_path, const MapperConfig& config, const io::LogOptions& log_options,
                         bool preprocess)
    : path_(log_path), config_(config), preprocess_(preprocess), log_(io::open_log(log_path, log_options)),
      stream_(std::make_unique<pipeline::DriveStream>(*log_, stream_options(config))), selector_(config.frames),
      start_(std::chrono::steady_clock::now()) {
  drive_.mounting = config.mounting.mounting();
}

DriveReader::~DriveReader() = default;

void DriveReader::on_fix(const GpsFix& fix, const Pose2& odometry) {
  ++drive_.fixes;
  if (!geo::accept_fix(fix, config_.gps_filter)) return;
  ++drive_.fixes_accepted;
  if (!frame_) {
    drive_.origin = {fix.latitude_deg, fix.longitude_deg, fix.altitude_m};
    drive_.has_origin = true;
    frame_ = std::make_unique<geo::LocalFrame>(drive_.origin);
  }
  const Eigen::Vector3d enu = frame_->to_enu({fix.latitude_deg, fix.longitude_deg, fix.altitude_m});
  drive_.gps.push_back({fix.timestamp_s, enu.head<2>(), geo::fix_covariance_en(fix, config_.gps_filter), odometry});
}

bool DriveReader::next_frame(mapping::KeyFrame* out) {
  pipeline::DriveEvent event;
  while (!finished_ && stream_->next(&event)) {
    if (!drive_.mounting_from_log && log_->has_mounting()) {
      drive_.mounting = config_.mounting.with_log(log_->mounting());
      drive_.mounting_from_log = true;
      const std::string note = config_.mounting.log_note(log_->mounting());
      if (!note.empty()) std::fprintf(stderr, "mapper: note: %s: %s\n", path_.c_str(), note.c_str());
    }
    double t = 0.0;
    if (auto* s = std::get_if<pipeline::SyncedScan>(&event)) {
      ++drive_.scans;
      t = s->scan.timestamp_s;
      drive_.first_s = any_time_ ? std::min(drive_.first_s, t) : t;
      drive_.last_s = any_time_ ? std::max(drive_.last_s, t) : t;
      any_time_ = true;
      if (!preprocess_) continue;
      const auto& adjustment = config_.mapping.scan_adjustment;
      scan::PreprocessConfig scan_config = config_.scan;
      scan_config.keep_returns = adjustment.enabled && adjustment.use_returns;
      scan::PreprocessResult pre = scan::preprocess(s->scan, drive_.mounting, scan_config);
      drive_.foliage_points += pre.points_foliage;
      drive_.poor_fit_points += pre.points_poor_fit;
      if (!selector_.accept(s->odometry, pre.points.size())) continue;
      drive_.preprocessed_points += pre.points.size();
      ++drive_.frame_count;
      *out = {s->scan.timestamp_s, s->odometry, pre.points, 0};
      out->returns = std::move(pre.returns);
      return true;
    }
    const auto& f = std::get<pipeline::SyncedFix>(event);
    on_fix(f.fix, f.odometry);
  }
  finish();
  return false;
}

void DriveReader::read_all() {
  mapping::KeyFrame f;
  while (next_frame(&f))
    if (preprocess_) drive_.frames.push_back(std::move(f));
}

void DriveReader::finish() {
  if (finished_) return;
  finished_ = true;
  drive_.log = log_->stats();
  drive_.scans_dropped_no_odometry = stream_->stats().dropped_no_odometry;
  drive_.used_laser_odometry = stream_->stats().used_laser_odometry;
  drive_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (drive_.log.scans() == 0)
    throw ParseError(path_, 0, "", "the log contains no laser scans (FLASER, ROBOTLASER1 or LaserScan)");
}

void report_log_read(const std::string& log_path, const CollectedDrive& drive) {
  std::fprintf(stderr, "mapper: %s: %zu map frames from %llu scans, %llu of %llu GPS fixes accepted (%.2f s)\n",
               log_path.c_str(), drive.frame_count, static_cast<unsigned long long>(drive.scans),
               static_cast<unsigned long long>(drive.fixes_accepted), static_cast<unsigned long long>(drive.fixes),
               drive.seconds);
  if (drive.frame_count < 2)
    throw ParseError(log_path, 0, "", "only " + std::to_string(drive.frame_count) +
                                          " usable map frames (need 2): too few scans with enough points");
}

CollectedDrive collect_frames(const std::string& log_path, const MapperConfig& config,
                              const io::LogOptions& log_options) {
  DriveReader reader(log_path, config, log_options);
  reader.read_all();
  return std::move(reader.drive());
}

CollectedDrive collect_fixes(const std::string& log_path, const MapperConfig& config,
                             const io::LogOptions& log_options) {
  DriveReader reader(log_path, config, log_options, false);
  reader.read_all();
  return std::move(reader.drive());
}

}  // namespace umbra::mapper
