#include "mapper/mapper_app.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "app/options.hpp"
#include "app/progress.hpp"
#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "io/map_file.hpp"
#include "io/png.hpp"
#include "io/pose_file.hpp"
#include "mapper/drive_set.hpp"
#include "mapper/frame_collector.hpp"
#include "mapper/log_feed.hpp"
#include "mapper/map_assembly.hpp"
#include "mapper/map_update.hpp"
#include "mapper/mapper_config.hpp"
#include "mapper/summary.hpp"
#include "mapping/self_check.hpp"
#include "pipeline/map_picture.hpp"

namespace umbra::mapper {
namespace {

// The frames that only revisited a map frame's place, at their final poses, for the self-check.
// (The map builder gives them back with their scans, as far as it kept them.)
std::vector<MapFrame> revisit_frames(const DriveSet& drive, mapping::MappingResult& result) {
  if (result.revisit_keyframes.size() != result.revisit_poses.size()) return {};
  return assemble_map(&result.revisit_keyframes, {result.revisit_poses, {}}, drive.has_origin, drive.origin,
                      drive.mounting, {})
      .frames;
}

struct Args {
  std::vector<std::string> logs;
  std::string log;  ///< the logs, ", " between them (one log: its path)
  std::string update;
  std::string out, poses, all_poses, tum, picture, trajectory, trajectory_origin, dead_reckoning;
  io::BagTopics topics;
  std::vector<std::string> configs, sets;
  bool print_config = false, lenient = false, no_picture = false, quiet = false, keep_fixes = false;
};

std::string default_picture_path(const std::string& map_path) {
  const auto slash = map_path.find_last_of('/');
  const auto dot = map_path.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? map_path.substr(0, dot) : map_path) + ".png";
}

// A progress bar per stage, created on first report.
mapping::ProgressCallback progress_bars(std::map<std::string, std::unique_ptr<app::Progress>>* bars, bool enabled) {
  return [bars, enabled](const std::string& stage, std::size_t done, std::size_t total) {
    auto& bar = (*bars)[stage];
    if (!bar) bar = std::make_unique<app::Progress>(stage, total, enabled);
    bar->update(done);
    if (done >= total) bar->finish();
  };
}

std::vector<std::pair<std::string, std::string>> provenance(const Args& a, const config::ParamSet& params,
                                                            const std::string& method) {
  return {{"tool", "umbra mapper"},
          {"version", "0.1.0"},
          {"source_log", a.log},
          {"method", method},
          {"parameters", params.to_yaml("mapper parameters used")}};
}

std::vector<std::pair<std::string, std::string>> provenance_of(const Args& a, const config::ParamSet& params,
                                                               const std::string& method) {
  auto p = provenance(a, params, method);
  if (!a.update.empty()) p.insert(p.begin() + 3, {"updated_from", a.update});
  return p;
}

FramePoses poses_from_trajectory(const std::vector<mapping::KeyFrame>& frames, const Trajectory& traj,
                                 std::vector<mapping::KeyFrame>* kept) {
  FramePoses out;
  for (const auto& f : frames) {
    auto it = std::lower_bound(traj.begin(), traj.end(), f.timestamp_s,
                               [](const TimedPose& p, double t) { return p.timestamp_s < t; });
    if (it == traj.end()) continue;
    Pose2 pose;
    if (std::abs(it->timestamp_s - f.timestamp_s) < 1e-3) {
      pose = it->pose;
    } else if (it == traj.begin()) {
      continue;
    } else {
      const auto prev = it - 1;
      pose = interpolate(prev->pose, it->pose, (f.timestamp_s - prev->timestamp_s) / (it->timestamp_s - prev->timestamp_s));
    }
    kept->push_back(f);
    out.poses.push_back(pose);
    out.covariances.push_back(Eigen::Matrix3d::Zero());
  }
  return out;
}

/// The accepted fixes (east/north about the drive's first fix) moved into the frame about `origin`.
std::vector<mapping::GpsObservation> fixes_about(const DriveSet& drive, const GeodeticPoint& origin) {
  std::vector<mapping::GpsObservation> out = drive.gps;
  if (!drive.has_origin) return out;
  const geo::LocalFrame from(drive.origin), to(origin);
  for (auto& g : out) {
    const Eigen::Vector3d enu = to.to_enu(from.to_geodetic(Eigen::Vector3d(g.position_m.x(), g.position_m.y(), 0.0)));
    g.position_m = enu.head<2>();
  }
  return out;
}

io::LogOptions log_options_of(const Args& a) {
  io::LogOptions log_options;
  log_options.read.lenient = a.lenient;
  log_options.topics = a.topics;
  return log_options;
}

/// The logs are streamed into the map builder (log_feed.hpp) unless one is standard
/// input (read once, into memory) or the map comes from a given trajectory.
bool streamed(const Args& a) {
  return a.trajectory.empty() && std::none_of(a.logs.begin(), a.logs.end(), [](const std::string& l) { return l == "-"; });
}

/// The drives of the map: an earlier map's (--update), then every --log in order; when
/// streamed, only the logs' fixes (their frames come as the map is built).
DriveSet read_drives(const Args& a, const MapperConfig& config) {
  const io::LogOptions log_options = log_options_of(a);
  DriveSet set;
  if (!a.update.empty()) {
    const Map old = io::read_map(a.update);
    if (add_old_map(&set, old, a.update, config.update))
      std::fprintf(stderr, "mapper: %s: %zu map frames and %zu visitors of %d drive%s, held by the %zu links it stored\n",
                   a.update.c_str(), old.frames.size(), old.visitors.size(), set.drives(), set.drives() == 1 ? "" : "s",
                   old.links.size());
    else
      std::fprintf(stderr, "mapper: %s: %zu map frames of %d drive%s, kept and held by their covariances (the map "
                           "stored no network: written without --keep-fixes or by an older mapper)\n",
                   a.update.c_str(), old.frames.size(), set.drives(), set.drives() == 1 ? "" : "s");
    if (!old.georeferenced)
      std::fprintf(stderr, "mapper: WARNING %s is not georeferenced: a new drive's GPS cannot place it in that map\n",
                   a.update.c_str());
  }
  if (streamed(a)) {
    for (const std::string& log : a.logs) {
      add_log_fixes(&set, log, config, log_options);
      const CollectedDrive& d = set.logs.back();
      std::fprintf(stderr, "mapper: %s: %llu of %llu GPS fixes accepted in %llu scans (first pass, %.2f s)\n",
                   log.c_str(), static_cast<unsigned long long>(d.fixes_accepted),
                   static_cast<unsigned long long>(d.fixes), static_cast<unsigned long long>(d.scans), d.seconds);
    }
    return set;
  }
  for (const std::string& log : a.logs) {
    CollectedDrive drive = collect_frames(log, config, log_options);
    report_log_read(log, drive);
    add_log_drive(&set, std::move(drive), log);
  }
  return set;
}

std::string drive_name(const DriveSet& set, int d) {
  return "drive " + std::to_string(d) + " (" + set.labels[static_cast<std::size_t>(d)] + ")";
}

std::string drive_names(const DriveSet& set, const std::vector<int>& drives) {
  std::string s;
  for (std::size_t k = 0; k < drives.size(); ++k)
    s += (k == 0 ? "" : k + 1 == drives.size() ? " and " : ", ") + drive_name(set, drives[k]);
  return s;
}

/// Drives that share no place with the others: an error naming them when GPS cannot hold
/// every part, else a warning (a map in parts).
void report_drive_parts(const DriveSet& set, const mapping::MappingResult& r) {
  const mapping::DriveParts& parts = r.drive_parts;
  if (parts.connected()) return;
  std::vector<int> lonely;
  for (std::size_t p = 1; p < parts.parts.size(); ++p)
    lonely.insert(lonely.end(), parts.parts[p].begin(), parts.parts[p].end());
  std::sort(lonely.begin(), lonely.end());
  const std::string what = drive_names(set, lonely) + (lonely.size() == 1 ? " shares" : " share") +
                           " no place with " + drive_names(set, parts.parts.front()) +
                           ": no registration links them";
  if (!r.ok) throw InputError(set.labels[static_cast<std::size_t>(lonely.front())], 0, "",
                              what + ", and not every part has GPS to hold it in the map frame");
  std::fprintf(stderr, "mapper: WARNING %s; each part is held by its own GPS: the map is in %zu parts\n",
               what.c_str(), parts.parts.size());
}

}  // namespace

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  Args a;
  app::Options opt("mapper", "--log LOG --out MAP [options]",
                   "Builds a precise, geo-referenced map from a logged drive (Yang et al. 2011): scans are clustered\n"
                   "and filtered, normals estimated, map frames chosen along the path, registered pairwise by robust\n"
                   "ICP into a constraint network, and all frame poses solved together by Lu-Milios optimisation\n"
                   "anchored by the GPS fixes at the entry and exit of the blocked area.");
  opt.repeated("log", "LOG",
               "CARMEN log, plain or gzip ('-' for standard input), or ROS 1 bag (required); repeated: one map from "
               "several drives of the same area (the drive column of --poses is the 0-based index of its --log)",
               &a.logs);
  opt.value("update", "MAP",
            "add the --log drives to this existing map (its frames are kept and may move within their "
            "uncertainty); its drives come first",
            &a.update);
  opt.value("out", "MAP", "map file to write (atomically) (required)", &a.out);
  opt.flag("keep-fixes",
           "keep the GPS fixes and the network of links in the map (always with several drives), so that a later "
           "--update solves this run's links again with the new drive's, anchored as this run was (about 0.7 MB "
           "more per drive of 1,300 scans)",
           &a.keep_fixes);
  opt.value("poses", "CSV", "also write one row per map frame: timestamp,x,y,heading,latitude,longitude,...", &a.poses);
  opt.value("all-poses", "CSV",
            "also write one row per frame, map frames and the frames that only revisited one alike, with its "
            "final pose: the columns of --poses (a revisit's sigmas 0), then map_frame (1 or 0); every drive can "
            "be scored by its drive column",
            &a.all_poses);
  opt.value("tum", "FILE", "also write the map frame poses as TUM", &a.tum);
  opt.value("dead-reckoning", "CSV", "also write the frames' dead-reckoned poses (odometry aligned by the entry GPS)",
            &a.dead_reckoning);
  opt.value("picture", "PNG", "where to draw the map (default: MAP with .png)", &a.picture);
  opt.flag("no-picture", "do not draw the map", &a.no_picture);
  opt.value("trajectory", "TUM", "build the map from these robot poses instead of optimising (e.g. a survey INS run)",
            &a.trajectory);
  opt.value("trajectory-origin", "LAT,LON,ALT", "geodetic origin of the --trajectory east/north frame", &a.trajectory_origin);
  opt.value("scan-topic", "TOPIC", "bag topic of the sensor_msgs/LaserScan (default: the only one)", &a.topics.scan);
  opt.value("odom-topic", "TOPIC", "bag topic of the nav_msgs/Odometry (default: the only one)", &a.topics.odometry);
  opt.value("fix-topic", "TOPIC", "bag topic of the sensor_msgs/NavSatFix (default: the only one, if any)",
            &a.topics.fix);
  opt.flag("lenient", "skip and count malformed log lines (bag messages) instead of stopping", &a.lenient);
  opt.flag("quiet", "no progress bars", &a.quiet);
  opt.config_options(&a.configs, &a.sets, &a.print_config);
  opt.epilog("Examples:\n  mapper --log drive.log.gz --out campus.map --poses campus-frames.csv\n"
             "  mapper --log drive.bag --scan-topic /scan --out campus.map\n"
             "A ROS 1 bag is recognised by its header; its LaserScan, Odometry and NavSatFix topics are found by\n"
             "type, the laser mounting in /tf_static (base_link to the scans' frame).");
  if (!opt.parse(argc, argv)) return 0;

  MapperConfig config;
  config::ParamSet params = bind(config);
  params.apply(a.configs, a.sets);
  if (a.print_config) {
    std::cout << params.to_yaml("umbra mapper configuration (build/bin/mapper --print-config)");
    return 0;
  }
  // Checked after --print-config, which needs neither.
  if (a.logs.empty()) throw app::UsageError("missing required option --log (see --help)");
  for (std::size_t k = 0; k < a.logs.size(); ++k) a.log += (k == 0 ? "" : ", ") + a.logs[k];
  if (!a.trajectory.empty() && (a.logs.size() > 1 || !a.update.empty()))
    throw app::UsageError("--trajectory maps one drive: not with several --log or --update");
  if (!a.trajectory.empty() && !a.all_poses.empty())
    throw app::UsageError("--all-poses writes the frames an optimised map revisited: not with --trajectory");
  if (a.out.empty()) throw app::UsageError("missing required option --out (see --help)");
  if (!a.trajectory.empty() && a.trajectory_origin.empty())
    throw app::UsageError("--trajectory needs --trajectory-origin LAT,LON,ALT");

  DriveSet drive = read_drives(a, config);

  Map map;
  std::unique_ptr<mapping::MappingResult> result;
  std::vector<Pose2> dead_reckoning;
  if (!a.trajectory.empty()) {
    const std::vector<double> o = app::parse_number_list("trajectory-origin", a.trajectory_origin, 3);
    const GeodeticPoint origin{o[0], o[1], o[2]};
    std::vector<mapping::KeyFrame> kept;
    const FramePoses poses = poses_from_trajectory(drive.frames, io::read_tum(a.trajectory), &kept);
    if (kept.size() < 2) throw ParseError(a.trajectory, 0, "", "covers fewer than 2 map frames in time");
    map = assemble_map(kept, poses, true, origin, drive.mounting, provenance(a, params, "given trajectory " + a.trajectory));
    map.self_check = mapping::self_check(
        map, mapping::gps_residuals(kept, poses.poses, fixes_about(drive, origin), config.mapping.gps),
        config.self_check);
  } else {
    if (!drive.has_origin)
      std::fprintf(stderr, "mapper: no usable GPS fix: the map is in the odometry frame with the first pose fixed\n");
    std::map<std::string, std::unique_ptr<app::Progress>> bars;
    if (streamed(a)) {
      LogFeed feed(&drive, a.logs, config, log_options_of(a), StreamProgress{!a.quiet});
      result = std::make_unique<mapping::MappingResult>(mapping::build_map(
          feed, drive.gps, drive.priors, stream_layout(drive, config.mapping.gps), config.mapping,
          progress_bars(&bars, !a.quiet)));
    } else {
      result = std::make_unique<mapping::MappingResult>(
          mapping::build_map(drive.frames, drive.gps, drive.priors, config.mapping, progress_bars(&bars, !a.quiet)));
    }
    std::vector<mapping::KeyFrame>().swap(drive.frames);  // the map frames are in the result
    report_drive_parts(drive, *result);
    if (!result->ok) throw std::runtime_error(result->message);
    // The map holds the map frames only (the frame budget's revisits stay out).
    DriveSet kept = drive;
    kept.frames = std::move(result->frames);
    map = assemble_map(&kept.frames, {result->poses, result->covariances}, drive.has_origin, drive.origin,
                       drive.mounting, provenance_of(a, params, "optimised: Lu-Milios over ICP and GPS constraints"));
    dead_reckoning = result->initial_poses;
    if (drive.drives() > 1) map.drives = drive.labels;
    if (drive.drives() > 1 || a.keep_fixes) {  // what a later --update needs
      map.fixes = map_fixes(kept);
      store_network(*result, &map);
    }
    map.self_check = mapping::self_check(map, drive_gps_residuals(kept, result->poses, config.mapping.gps),
                                         config.self_check, revisit_frames(drive, *result));
  }

  io::write_map(a.out, map);
  std::fprintf(stderr, "mapper: wrote %s (%zu frames)\n", a.out.c_str(), map.frames.size());
  if (!a.poses.empty()) io::write_pose_csv(a.poses, frame_pose_table(map)), std::fprintf(stderr, "mapper: wrote %s\n", a.poses.c_str());
  if (!a.all_poses.empty() && result) {
    io::write_pose_csv(a.all_poses, every_frame_table(result->every_frame, map));
    std::fprintf(stderr, "mapper: wrote %s\n", a.all_poses.c_str());
  }
  if (!a.dead_reckoning.empty() && !dead_reckoning.empty()) {
    // The map's own frames with the dead-reckoned poses for a moment (no copy of the scans).
    auto swap_poses = [&] {
      for (std::size_t k = 0; k < map.frames.size() && k < dead_reckoning.size(); ++k)
        std::swap(map.frames[k].pose, dead_reckoning[k]);
    };
    swap_poses();
    const io::PoseTable table = frame_pose_table(map);
    swap_poses();
    io::write_pose_csv(a.dead_reckoning, table);
    std::fprintf(stderr, "mapper: wrote %s\n", a.dead_reckoning.c_str());
  }
  if (!a.tum.empty()) {
    Trajectory t;
    for (const auto& f : map.frames) t.push_back({f.timestamp_s, f.pose});
    io::write_tum(a.tum, t);
    std::fprintf(stderr, "mapper: wrote %s\n", a.tum.c_str());
  }
  if (!a.no_picture && config.picture_width_px > 0) {
    pipeline::MapPictureOptions po;
    po.width_px = config.picture_width_px;
    po.title = "umbra map: " + a.log;
    po.dead_reckoning = dead_reckoning;
    if (result)
      for (const auto& e : result->edges)
        if (e.kind == mapping::NetworkEdge::Kind::kLoop || e.kind == mapping::NetworkEdge::Kind::kDense)
          po.loop_edges.emplace_back(e.from, e.to);
    for (const auto& g : drive.gps) po.gps_fixes.push_back(g.position_m);
    const std::string path = a.picture.empty() ? default_picture_path(a.out) : a.picture;
    io::write_png(path, pipeline::map_figure(map, po).render());
    std::fprintf(stderr, "mapper: wrote %s\n", path.c_str());
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << format_summary(totals(drive), result.get(), *map.self_check, config.self_check, total);
  if (drive.drives() > 1) std::cerr << format_drives(drive, result.get());
  return 0;
}

}  // namespace umbra::mapper
