#include "sim/drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace umbra::sim {
namespace {

void check_scenario(const DriveScenario& s) {
  if (!(s.laser_rate_hz > 0.0)) throw std::invalid_argument(s.name + ": laser_rate_hz must be positive");
  if (!(s.gps.rate_hz > 0.0)) throw std::invalid_argument(s.name + ": gps rate_hz must be positive");
  if (!(s.odometry.step_m > 0.0)) throw std::invalid_argument(s.name + ": odometry step_m must be positive");
  if (!std::isfinite(s.start_time_s) || s.start_time_s < 0.0)
    throw std::invalid_argument(s.name + ": start_time_s must be a finite time >= 0");
}

/// Number of events at rate_hz in [0, duration], the first at 0.
std::size_t event_count(double duration_s, double rate_hz) {
  return static_cast<std::size_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
}

struct DriveContext {
  const DriveScenario& scenario;
  Path path;
  SpeedProfile speed;
  LaserSimulator laser;
  double length_m;
  double duration_s;  ///< time to drive the whole path
};

void simulate_scans(DriveContext& ctx, std::uint64_t seed, SimulatedDrive* out) {
  const DriveScenario& sc = ctx.scenario;
  LaserNoise laser_noise(seed, sc.seed_stream);
  Odometer odometer(sc.odometry, NoiseStream(seed, sc.seed_stream, NoiseSource::kOdometry), ctx.path.pose_at(0.0));
  const std::size_t n = event_count(ctx.duration_s, sc.laser_rate_hz);
  double s_prev = 0.0, distance_prev = 0.0;
  Pose2 odometry_prev;
  for (std::size_t k = 0; k < n; ++k) {
    const double t_rel = static_cast<double>(k) / sc.laser_rate_hz;
    const double t = sc.start_time_s + t_rel;
    const double s = std::min(ctx.speed.distance_at(t_rel), ctx.length_m);
    if (k > 0) {  // integrate the odometer along the path in steps of at most step_m
      const std::size_t steps =
          std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((s - s_prev) / sc.odometry.step_m)));
      for (std::size_t j = 1; j <= steps; ++j)
        odometer.move_to(ctx.path.pose_at(s_prev + (s - s_prev) * static_cast<double>(j) / static_cast<double>(steps)));
    }
    const Pose2 truth = ctx.path.pose_at(s);
    OdometryReading odom;
    odom.timestamp_s = t;
    odom.pose = odometer.pose();
    if (k > 0) {
      const double dt = 1.0 / sc.laser_rate_hz;
      odom.velocity_mps = (odometer.distance_m() - distance_prev) / dt;
      odom.turn_rate_radps = angle_diff(odom.pose.heading, odometry_prev.heading) / dt;
    }
    LaserScan scan = ctx.laser.scan(truth.compose(sc.mounting.laser_in_robot), t, laser_noise, &out->stats.beams);
    scan.has_odometry_pose = true;
    scan.odometry_pose = odom.pose;
    scan.laser_in_robot = sc.mounting.laser_in_robot;
    out->drive.scans.push_back(std::move(scan));
    out->drive.odometry.push_back(odom);
    out->ground_truth.push_back({t, truth});
    s_prev = s;
    distance_prev = odometer.distance_m();
    odometry_prev = odom.pose;
  }
  out->stats.odometry_distance_m = odometer.distance_m();
}

void count_fix(GpsCondition::State state, DriveStats* st) {
  switch (state) {
    case GpsCondition::State::kFix: ++st->gps_good; break;
    case GpsCondition::State::kBlocked: ++st->gps_blocked; break;
    case GpsCondition::State::kFloat: ++st->gps_float; break;
    case GpsCondition::State::kMultipath: ++st->gps_multipath; break;
    case GpsCondition::State::kDropout: ++st->gps_dropout; break;
  }
}

void simulate_gps(const World& world, DriveContext& ctx, std::uint64_t seed, SimulatedDrive* out) {
  const DriveScenario& sc = ctx.scenario;
  NoiseStream noise(seed, sc.seed_stream, NoiseSource::kGps);
  NoiseStream fault_noise(seed, sc.seed_stream, NoiseSource::kGpsFault);
  const GpsFaultPlan faults(sc.gps_faults, fault_noise);
  const geo::LocalFrame frame(world.origin);
  const std::size_t n = event_count(ctx.duration_s, sc.gps.rate_hz);
  for (std::size_t k = 0; k < n; ++k) {
    const double t_rel = static_cast<double>(k) / sc.gps.rate_hz;
    const double s = std::min(ctx.speed.distance_at(t_rel), ctx.length_m);
    const bool open = gps_window_open(s, ctx.length_m, sc.gps_windows);
    const GpsCondition c = faults.condition({k, n, s, ctx.length_m, t_rel, ctx.duration_s, open});
    out->drive.gps.push_back(
        make_gps_fix(sc.start_time_s + t_rel, ctx.path.pose_at(s).translation(), c, sc.gps, frame, noise, &fault_noise));
    count_fix(c.state, &out->stats);
  }
  out->stats.gps_fixes = n;
}

}  // namespace

SimulatedDrive simulate_drive(const World& world, const DriveScenario& scenario, std::uint64_t seed) {
  check_scenario(scenario);
  DriveContext ctx{scenario, Path(scenario.path), SpeedProfile(scenario.speed_profile),
                   LaserSimulator(world, scenario.laser), 0.0, 0.0};
  ctx.length_m = ctx.path.length_m();
  ctx.duration_s = ctx.speed.time_at(ctx.length_m);

  SimulatedDrive out;
  out.drive.mounting = scenario.mounting;
  simulate_scans(ctx, seed, &out);
  simulate_gps(world, ctx, seed, &out);

  DriveStats& st = out.stats;
  st.scans = out.drive.scans.size();
  st.path_length_m = ctx.length_m;
  st.duration_s = out.ground_truth.back().timestamp_s - out.ground_truth.front().timestamp_s;
  const Pose2 dead_reckoning = out.ground_truth.front().pose.compose(out.drive.odometry.back().pose);
  st.dead_reckoning_end_error_m = translation_distance(dead_reckoning, out.ground_truth.back().pose);
  st.dead_reckoning_end_heading_error_rad = heading_distance(dead_reckoning, out.ground_truth.back().pose);
  return out;
}

}  // namespace umbra::sim
