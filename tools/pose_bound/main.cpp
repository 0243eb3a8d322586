// pose_bound: the Cramer-Rao bound of a simulated drive's poses (sim/pose_bound.hpp): the
// position RMSE below which no estimator using its scans, odometry and fixes can go.
// See --help.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "core/angles.hpp"
#include "core/time_index.hpp"
#include "io/error.hpp"
#include "io/pose_file.hpp"
#include "io/world_file.hpp"
#include "sim/drive.hpp"
#include "sim/pose_bound.hpp"

namespace {

using namespace umbra;

struct Arguments {
  std::string world, seed = "1", drive = "map", poses, out, piece = "0", first = "0", count = "0", stride = "1", range, pairs;
  bool anchor_first = false;
  bool no_scans = false, no_odometry = false;
};

app::Options make_options(Arguments* a) {
  app::Options o("pose_bound", "--world FILE [--seed N] [--drive map|loc] [--poses CSV] [--out CSV]",
                 "The Cramer-Rao bound of a simulated drive's poses: the smallest covariance any\n"
                 "unbiased estimator reaches from the drive's laser ranges (walls and trunks as\n"
                 "unknown lines and circles), its odometry's random errors and its GPS fixes. Prints\n"
                 "the position RMSE bound over every scan and, with --poses, over the scans at the\n"
                 "pose file's timestamps (a map's frames), to set beside that map's RMSE.");
  o.value("world", "FILE", "world file (config/worlds/*.yaml)", &a->world, true);
  o.value("seed", "N", "the simulation's seed (default 1)", &a->seed);
  o.value("drive", "NAME", "map or loc (default map)", &a->drive);
  o.value("poses", "CSV", "a pose file of this drive (e.g. the mapper's --poses): bound at its timestamps", &a->poses);
  o.value("out", "CSV", "per scan: timestamp,sigma_x_m,sigma_y_m,sigma_heading_rad", &a->out);
  o.value("piece-m", "L", "each wall a line per piece of at most L metres (default 0: per wall segment)", &a->piece);
  o.value("first", "K", "use scans K.. only (default 0)", &a->first);
  o.value("count", "N", "... and N of them (default 0: to the end)", &a->count);
  o.value("stride", "S", "... every S-th of them (default 1)", &a->stride);
  o.value("max-range-m", "R", "use returns closer than R only (default: the laser's range)", &a->range);
  o.value("pairwise", "GAPS", "the scans only in pairs at these gaps, e.g. 1,34: a pose graph of ideal pairwise registrations, each scan counted once per pair (optimistic, no bound)", &a->pairs);
  o.flag("anchor-first", "hold the first scan used exactly: the bound relative to it (no GPS needed)", &a->anchor_first);
  o.flag("no-scans", "leave the laser out (odometry and fixes only)", &a->no_scans);
  o.flag("no-odometry", "leave the odometry out", &a->no_odometry);
  o.epilog("Example:\n  pose_bound --world config/worlds/street.yaml --seed 1 --poses street.csv");
  return o;
}

int run(int argc, char** argv) {
  Arguments a;
  app::Options options = make_options(&a);
  if (!options.parse(argc, argv)) return 0;
  if (a.drive != "map" && a.drive != "loc") throw app::UsageError("option --drive: expected map or loc, got '" + a.drive + "'");
  const sim::SimulationSpec spec = io::read_world_file(a.world);
  const sim::DriveScenario& scenario = a.drive == "map" ? spec.map_drive : spec.loc_drive;
  const sim::SimulatedDrive drive = sim::simulate_drive(spec.world, scenario, app::parse_unsigned("seed", a.seed));

  std::vector<sim::BoundScan> scans;
  std::vector<double> times;
  const auto first = static_cast<std::size_t>(app::parse_unsigned("first", a.first));
  const auto count = static_cast<std::size_t>(app::parse_unsigned("count", a.count));
  const int stride = app::parse_int("stride", a.stride);
  if (stride < 1) throw app::UsageError("option --stride: expected a positive integer, got '" + a.stride + "'");
  for (std::size_t i = first; i < drive.drive.scans.size() && i < drive.ground_truth.size();
       i += static_cast<std::size_t>(stride)) {
    if (count > 0 && scans.size() >= count) break;
    const LaserScan& s = drive.drive.scans[i];
    scans.push_back({drive.ground_truth[i].pose, s.angle_min_rad, s.angle_increment_rad, s.size()});
    times.push_back(s.timestamp_s);
  }
  if (scans.empty()) throw InputError(a.world, 0, "", "the drive has no scans");
  constexpr std::size_t kMaxScans = 8000;  // dense: (3 N)^2 doubles, N^3 work
  if (scans.size() > kMaxScans)
    throw InputError(a.world, 0, "", std::to_string(scans.size()) + " scans: the dense bound takes at most " +
                                         std::to_string(kMaxScans) + " (choose a stretch with --first / --count)");
  // GPS: per axis the receiver's sigma and the written value's rounding (the finer,
  // longitude, step: a lower bound stays a lower bound).
  const double minute_step = std::pow(10.0, -scenario.gps.minute_decimals);
  const double lat_rad = deg_to_rad(spec.world.origin.latitude_deg);
  const double rounding_m = minute_step / 60.0 * 111320.0 * std::cos(lat_rad);
  const double fix_sigma = std::sqrt(scenario.gps.sigma_horizontal_m * scenario.gps.sigma_horizontal_m +
                                     rounding_m * rounding_m / 12.0);
  TimeIndex by_time;  // the scans used, by timestamp
  for (std::size_t i = 0; i < times.size(); ++i) by_time.add(0, times[i], i);
  const auto nearest_scan = [&by_time](double t) { return *by_time.nearest(0, t); };
  std::vector<sim::BoundFix> fixes;
  for (const auto& f : drive.drive.gps)
    if (f.quality == 4 && f.timestamp_s >= times.front() - 0.05 && f.timestamp_s <= times.back() + 0.05)
      fixes.push_back({nearest_scan(f.timestamp_s), fix_sigma});

  sim::PoseBoundConfig config;
  config.range_sigma_m = scenario.laser.range_noise_m;
  config.bearing_sigma_rad = deg_to_rad(scenario.laser.angle_noise_deg);
  config.max_range_m = scenario.laser.max_range_m;
  if (!a.range.empty()) config.max_range_m = std::min(config.max_range_m, app::parse_number("max-range-m", a.range));
  config.laser_in_robot = drive.drive.mounting.laser_in_robot;
  config.odometry = scenario.odometry;
  config.use_scans = !a.no_scans;
  config.use_odometry = !a.no_odometry;
  config.anchor_first = a.anchor_first;
  for (const double gap : app::parse_number_list("pairwise", a.pairs)) {
    if (gap < 1 || gap != std::floor(gap) || gap > 1e6)
      throw app::UsageError("option --pairwise: gaps are positive integers, got '" + a.pairs + "'");
    config.pairwise_gaps.push_back(static_cast<int>(gap));
  }
  const double piece = app::parse_number("piece-m", a.piece);
  const sim::Raycaster world(sim::split_segments(sim::world_segments(spec.world), piece), spec.world.circles);
  std::fprintf(stderr, "pose_bound: %s %s drive, seed %s: %zu scans, %zu RTK fixes (sigma %.4f m)\n",
               spec.world.name.c_str(), a.drive.c_str(), a.seed.c_str(), scans.size(), fixes.size(), fix_sigma);
  const sim::PoseBoundResult r = sim::pose_bound(world, scans, fixes, config);
  if (!r.ok) throw InputError(a.world, 0, "", "the information is singular: the data do not fix every pose (no RTK fixes?)");
  std::printf("returns %zu on %zu surfaces\n", r.returns, r.surfaces);
  std::printf("position RMSE bound, every scan: %.4f m (largest sigma %.4f m)\n", r.position_rmse_bound_m,
              std::sqrt(std::max_element(r.covariances.begin(), r.covariances.end(), [](const auto& x, const auto& y) {
                          return x(0, 0) + x(1, 1) < y(0, 0) + y(1, 1);
                        })->topLeftCorner<2, 2>().trace()));
  if (!a.poses.empty()) {
    const io::PoseTable table = io::read_poses(a.poses);
    double sum = 0.0;
    for (const auto& row : table.rows) {
      const Eigen::Matrix3d& c = r.covariances[nearest_scan(row.timestamp_s)];
      sum += c(0, 0) + c(1, 1);
    }
    if (!table.rows.empty())
      std::printf("position RMSE bound, the %zu poses of %s: %.4f m\n", table.rows.size(), a.poses.c_str(),
                  std::sqrt(sum / static_cast<double>(table.rows.size())));
  }
  if (!a.out.empty()) {
    std::FILE* f = std::fopen(a.out.c_str(), "w");
    if (!f) throw FileError(a.out, 0, "", "cannot write");
    std::fprintf(f, "timestamp,sigma_x_m,sigma_y_m,sigma_heading_rad\n");
    for (std::size_t i = 0; i < scans.size(); ++i)
      std::fprintf(f, "%.6f,%.6f,%.6f,%.8f\n", times[i], std::sqrt(r.covariances[i](0, 0)),
                   std::sqrt(r.covariances[i](1, 1)), std::sqrt(r.covariances[i](2, 2)));
    std::fclose(f);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return umbra::app::run_main("pose_bound", [&] { return run(argc, argv); });
}
