#include "localizer/localizer_app.hpp"

#include <time.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/options.hpp"
#include "io/open_log.hpp"
#include "io/error.hpp"
#include "io/map_file.hpp"
#include "localization/comparison.hpp"
#include "localizer/localizer_config.hpp"
#include "localizer/outputs.hpp"
#include "localizer/startup.hpp"
#include "localizer/summary.hpp"
#include "pipeline/drive_stream.hpp"

namespace umbra::localizer {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// CPU time of the calling thread, ms.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Args {
  std::string map, log, initial_pose, initial_pose_xy;
  io::BagTopics topics;
  OutputPaths out;
  std::vector<std::string> configs, sets;
  bool print_config = false, lenient = false, quiet = false;
};

app::Options make_options(Args* a) {
  app::Options o("localizer", "--map MAP --log LOG|- [options]",
                 "Localizes a drive in a map, scan by scan as if online (Yang et al. 2011, section 4): the\n"
                 "odometry predicts (eq. 5), each scan is matched by robust ICP to the map frame whose scan\n"
                 "centre is nearest (eq. 6), and a UKF fuses the two. Every scan gets a pose with a status:\n"
                 "matched, odometry (coasting) or lost (searching the map with a widening window).\n"
                 "The start comes from --initial-pose / --initial-pose-xy, else from the GPS fixes at the\n"
                 "start of the drive (position, and heading from their track against the odometry); scans\n"
                 "before the first accepted fix get no pose. Until the heading is known (no fit ready yet, or a\n"
                 "start given without heading) the status is initializing: the position with a wide heading\n"
                 "sigma, while the scans are matched to the map there over all headings.");
  o.value("map", "MAP", "map file written by the mapper", &a->map, true);
  o.value("log", "LOG", "CARMEN log, plain or gzip ('-' reads standard input as it arrives), or ROS 1 bag", &a->log, true);
  o.value("poses", "CSV", "pose per scan: timestamp,x,y,heading,latitude,longitude,sigma_x,sigma_y,sigma_heading,"
          "status,frame_id,icp_inliers,latency_ms ('-' = stdout, line-buffered)", &a->out.poses);
  o.value("tum", "FILE", "pose per scan as TUM", &a->out.tum);
  o.value("nmea", "FILE", "GGA sentence per scan; fix quality 2 = map-matched, 6 = dead reckoning, 0 = lost "
          "(position empty); HDOP field = horizontal 1-sigma in metres", &a->out.nmea);
  o.value("initial-pose", "LAT,LON[,HEADING_DEG]", "start here (WGS84; heading in degrees counter-clockwise from "
          "east; without it the heading is searched in the map)", &a->initial_pose);
  o.value("initial-pose-xy", "X,Y[,HEADING_RAD]", "start here, map frame (m east, m north, rad counter-clockwise "
          "from east; without it the heading is searched in the map)", &a->initial_pose_xy);
  o.value("compare-dead-reckoning", "CSV", "also write dead reckoning from the same start", &a->out.dead_reckoning);
  o.value("compare-map-matching", "CSV", "also write map matching without the UKF (raw eq. 6 poses, odometry "
          "where the match is untrusted)", &a->out.map_matching);
  o.value("scan-topic", "TOPIC", "bag topic of the sensor_msgs/LaserScan (default: the only one)", &a->topics.scan);
  o.value("odom-topic", "TOPIC", "bag topic of the nav_msgs/Odometry (default: the only one)", &a->topics.odometry);
  o.value("fix-topic", "TOPIC", "bag topic of the sensor_msgs/NavSatFix (default: the only one, if any)",
          &a->topics.fix);
  o.flag("lenient", "skip and count malformed log lines (bag messages) instead of stopping", &a->lenient);
  o.flag("quiet", "no summary on stderr (errors only)", &a->quiet);
  o.config_options(&a->configs, &a->sets, &a->print_config);
  o.epilog("Examples:\n"
           "  localizer --map campus.map --log drive.log.gz --poses poses.csv\n"
           "  zcat drive.log.gz | localizer --map campus.map --log - --poses - --nmea gga.nmea\n"
           "  localizer --map campus.map --log drive.bag --poses poses.csv\n"
           "A map that is missing, truncated, corrupted or of another version stops with exit 2 before any\n"
           "output is opened; a malformed log line stops the run with exit 2 naming the file and line\n"
           "(--lenient skips and counts it); so does a bag message that does not decode (named by topic and\n"
           "index), while a bag that is truncated or has a missing or ambiguous topic stops with exit 2.");
  return o;
}

// The side-by-side estimates, started with the localizer.
struct Comparisons {
  std::optional<localization::DeadReckoning> dead_reckoning;
  std::optional<localization::MapMatchingOnly> map_matching;
};

class Replay {
 public:
  Replay(const Args& a, const LocalizerProgramConfig& c, const Map& map, const std::optional<ExplicitStart>& start,
         localization::Localizer& loc, Outputs& out, RunReport& report)
      : a_(a), c_(c), loc_(loc), out_(out), report_(report), gps_(map, c.gps_filter, c.gps_init), start_(start) {
    report_.start = start_ ? (a.initial_pose.empty() ? "--initial-pose-xy " + a.initial_pose_xy
                                                     : "--initial-pose " + a.initial_pose)
                           : "no GPS fix was accepted";
    if (start_ && !start_->heading_known) report_.start += " (no heading: searched in the map)";
  }

  void run(io::LogSource& reader) {
    pipeline::DriveStreamOptions so;
    so.sync = pipeline::DriveStreamOptions::Sync::kLatest;
    so.max_odometry_gap_s = c_.max_odometry_gap_s;
    pipeline::DriveStream stream(reader, so);
    bool mounting_from_log = false;
    loc_.set_mounting(c_.mounting.mounting());
    const auto t0 = Clock::now();
    pipeline::DriveEvent event;
    while (stream.next(&event)) {
      if (!mounting_from_log && reader.has_mounting()) {
        loc_.set_mounting(c_.mounting.with_log(reader.mounting()));
        mounting_from_log = true;
        const std::string note = c_.mounting.log_note(reader.mounting());
        if (!note.empty()) std::fprintf(stderr, "localizer: note: %s\n", note.c_str());
      }
      if (auto* s = std::get_if<pipeline::SyncedScan>(&event)) scan(*s);
      else fix(std::get<pipeline::SyncedFix>(event));
    }
    report_.wall_s = seconds_since(t0);
    report_.log = reader.stats();
    report_.stream = stream.stats();
    report_.stats = loc_.stats();
  }

 private:
  void start(const Pose2& pose, const Eigen::Matrix3d& cov, const Pose2& odometry) {
    loc_.initialize(pose, cov, odometry);
    compare_from(pose, odometry);
  }

  // The side-by-side estimates start with the heading known.
  void compare_from(const Pose2& pose, const Pose2& odometry) {
    if (out_.wants_dead_reckoning()) cmp_.dead_reckoning.emplace(pose, odometry);
    if (!out_.wants_map_matching()) return;
    localization::MapMatchingOnlyConfig mm = c_.compare;
    mm.process_model = c_.localizer.process_model;
    cmp_.map_matching.emplace(loc_.matcher(), mm, pose, odometry);
  }

  // Fixes until the heading fit is ready: the first accepted one starts the localizer by
  // position, later ones move it while the heading is searched in the map. A fit that
  // becomes ready starts the localizer from it as it always did, even after a heading
  // from the map (the scans from then on are localized as without the search).
  void fix(const pipeline::SyncedFix& f) {
    if (start_ || fit_started_) return;
    if (!gps_.offer(f.fix, f.odometry)) {
      if (!gps_.accepted()) return;
      if (!loc_.initialized()) {
        loc_.initialize_position(gps_.position(), gps_.sigma_m(), f.odometry);
        report_.start = "GPS position from the first accepted fix, heading not yet known (fit not ready)";
      } else if (loc_.initializing()) {
        loc_.update_position(gps_.position(), gps_.sigma_m(), f.odometry);
      }
      if (gps_.result().fitted) loc_.set_heading_guess(gps_.result().odometry_to_map.heading);
      return;
    }
    fit_started_ = true;
    const bool by_position = loc_.initialized();
    const auto& g = gps_.result();
    start(g.pose, g.covariance, g.odometry);
    char buf[200];
    std::snprintf(buf, sizeof(buf), "GPS: %zu fixes over %.1f m of odometry track, fit RMS %.3f m, %zu left out as outliers%s",
                  g.fixes, g.extent_m, g.rms_m, g.rejected,
                  by_position ? "; the position alone from the first fix until then" : "");
    report_.start = buf;
  }

  void scan(const pipeline::SyncedScan& s) {
    if (!loc_.initialized()) {
      if (!start_) return void(++report_.scans_before_start);
      if (start_->heading_known) start(start_->pose, localization::initial_covariance(c_.initial_pose), s.odometry);
      else loc_.initialize_position(start_->pose.translation(), c_.initial_pose.sigma_translation_m, s.odometry);
    }
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_ms();
    const localization::ScanResult r = loc_.process(s.scan, s.odometry);
    const double cpu = thread_cpu_ms() - c0;
    const double ms = 1e3 * seconds_since(t0);
    if (r.dropped || !r.initialized) return;
    report_.calibration = r.calibration;
    report_.latency_ms.push_back(ms);
    report_.cpu_ms.push_back(cpu);
    report_.work_s += 1e-3 * ms;
    if (!has_first_) first_time_ = r.timestamp_s, has_first_ = true;
    report_.log_span_s = r.timestamp_s - first_time_;
    out_.write(r, ms);
    if (r.status == localization::LocalizationStatus::kInitializing) return;
    if (!heading_known_) {
      heading_known_ = true;
      if (!cmp_.dead_reckoning && !cmp_.map_matching) compare_from(r.pose, s.odometry);
      if (!fit_started_ && !(start_ && start_->heading_known)) {
        char buf[120];
        std::snprintf(buf, sizeof(buf), "; heading from the map after %llu scans",
                      static_cast<unsigned long long>(loc_.stats().initializing));
        report_.start += buf;
      }
    }
    if (cmp_.dead_reckoning) out_.write_dead_reckoning(r.timestamp_s, cmp_.dead_reckoning->at(s.odometry));
    if (cmp_.map_matching) {
      const auto m = cmp_.map_matching->process(s.odometry, loc_.last_points(), loc_.last_points_usable());
      out_.write_map_matching(r.timestamp_s, m.pose, m.matched);
    }
  }

  const Args& a_;
  const LocalizerProgramConfig& c_;
  localization::Localizer& loc_;
  Outputs& out_;
  RunReport& report_;
  GpsStart gps_;
  std::optional<ExplicitStart> start_;
  bool fit_started_ = false;   ///< started from the GPS heading fit
  bool heading_known_ = false;  ///< a scan was past initializing
  Comparisons cmp_;
  bool has_first_ = false;
  double first_time_ = 0.0;
};

// The map, validated, and the localizer's load-time work; only the header is kept.
std::unique_ptr<localization::Localizer> load(const std::string& path, const LocalizerProgramConfig& c, Map* header,
                                              RunReport* report) {
  const auto t0 = Clock::now();
  Map map = io::read_map(path);
  if (map.frames.empty()) throw MapFormatError(path, 0, "frames", "the map has no frames");
  auto loc = std::make_unique<localization::Localizer>(map, c.localizer);
  report->map_load_s = seconds_since(t0);
  report->map_frames = map.frames.size();
  report->map_points = loc->matcher().point_count();
  report->georeferenced = map.georeferenced;
  map.frames.clear();
  map.frames.shrink_to_fit();
  *header = std::move(map);
  return loc;
}

}  // namespace

int run(int argc, char** argv) {
  Args a;
  app::Options opt = make_options(&a);
  if (!opt.parse(argc, argv)) return 0;
  LocalizerProgramConfig config;
  config::ParamSet params = bind(config);
  params.apply(a.configs, a.sets);
  if (a.print_config) {
    std::cout << params.to_yaml("umbra localizer configuration (build/bin/localizer --print-config)");
    return 0;
  }
  RunReport report;
  report.calibration_states = filter::to_string(config.localizer.calibration.states);
  report.map_path = a.map;
  report.log_path = a.log;
  // Everything that can be wrong with the input is found before any output is opened.
  Map header;
  std::unique_ptr<localization::Localizer> loc = load(a.map, config, &header, &report);
  const std::optional<ExplicitStart> start = explicit_start(a.initial_pose, a.initial_pose_xy, header);
  if (!start && !header.georeferenced)
    throw app::UsageError("the map is not georeferenced, so GPS fixes cannot start the localizer: give "
                          "--initial-pose-xy X,Y,HEADING_RAD");
  io::LogOptions lo;
  lo.read.lenient = a.lenient;
  lo.topics = a.topics;
  const std::unique_ptr<io::LogSource> reader = io::open_log(a.log, lo);
  Outputs out(a.out, header, a.log == "-");
  Replay(a, config, header, start, *loc, out, report).run(*reader);
  out.close();
  if (!a.quiet) std::cerr << format_summary(report);
  return 0;
}

}  // namespace umbra::localizer
