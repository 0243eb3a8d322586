#include "sim/laser_model.hpp"

#include <cmath>
#include <stdexcept>

namespace umbra::sim {

BeamGeometry beam_geometry(const LaserConfig& config) {
  if (!(config.resolution_deg > 0.0) || !(config.fov_deg > 0.0) || config.fov_deg > 360.0)
    throw std::invalid_argument("laser: need 0 < fov_deg <= 360 and resolution_deg > 0");
  const double steps = config.fov_deg / config.resolution_deg;
  const double whole = std::round(steps);
  if (std::abs(steps - whole) > 1e-6 * std::max(1.0, whole) || whole < 1.0)
    throw std::invalid_argument("laser: fov_deg must be a whole number of resolution_deg");
  const bool full_circle = std::abs(config.fov_deg - 360.0) < 1e-9;
  BeamGeometry g;
  g.angle_increment_rad = deg_to_rad(config.resolution_deg);
  g.angle_min_rad = -0.5 * deg_to_rad(config.fov_deg);
  g.count = static_cast<std::size_t>(whole) + (full_circle ? 0 : 1);
  return g;
}

LaserSimulator::LaserSimulator(const World& world, const LaserConfig& config, GridConfig grid)
    : config_(config), beams_(beam_geometry(config)), raycaster_(world, grid), foliage_(world.foliage, grid) {
  movers_.reserve(world.movers.size());
  for (const Mover& m : world.movers) movers_.emplace_back(m);
}

RayHit LaserSimulator::cast(const Eigen::Vector2d& origin, double angle_rad) const {
  return raycaster_.cast(origin, direction_of(angle_rad), config_.max_range_m);
}

RayHit LaserSimulator::cast_at(const Eigen::Vector2d& origin, double angle_rad, double timestamp_s) const {
  RayHit hit = cast(origin, angle_rad);
  const MoverSnapshot shapes = snapshot_at(movers_, timestamp_s, origin, config_.max_range_m);
  const double t = ray_snapshot_distance(origin, direction_of(angle_rad), shapes);
  if (t <= config_.max_range_m && t < hit.range_m) hit = {true, t, RayHit::Surface::kMover, 0};
  return hit;
}

LaserSimulator::Echo LaserSimulator::trace(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                           const MoverSnapshot& movers, NoiseStream& foliage_noise) const {
  const RayHit hit = raycaster_.cast(origin, dir, config_.max_range_m);
  Echo echo{hit.hit ? Echo::kSurface : Echo::kNone, hit.range_m};
  if (!foliage_.empty()) {  // leaves in front of the surface (or of max range) may answer first
    const auto leaf = foliage_.sample_return(origin, dir, hit.hit ? hit.range_m : config_.max_range_m, foliage_noise);
    if (leaf) echo = {Echo::kFoliage, *leaf};
  }
  // A mover in front of the static echo hides it. Foliage was drawn against the static
  // surface: its first return before the mover is the same draw as in the static world.
  if (!movers.empty()) {
    const double t = ray_snapshot_distance(origin, dir, movers);
    if (t <= config_.max_range_m && (echo.kind == Echo::kNone || t < echo.range_m)) echo = {Echo::kMover, t};
  }
  return echo;
}

LaserScan LaserSimulator::scan(const Pose2& laser_pose, double timestamp_s, LaserNoise& noise,
                               ScanStats* stats) const {
  LaserScan scan;
  scan.timestamp_s = timestamp_s;
  scan.angle_min_rad = beams_.angle_min_rad;
  scan.angle_increment_rad = beams_.angle_increment_rad;
  scan.max_range_m = config_.max_range_m;
  scan.ranges_m.resize(beams_.count);
  const float no_return = static_cast<float>(config_.max_range_m + config_.no_return_margin_m);
  const double angle_sigma_rad = deg_to_rad(config_.angle_noise_deg);
  const MoverSnapshot movers = snapshot_at(movers_, timestamp_s, laser_pose.translation(), config_.max_range_m);
  ScanStats local;
  local.beams = beams_.count;
  for (std::size_t i = 0; i < beams_.count; ++i) {
    // Both noise draws happen for every beam, so the streams stay aligned.
    const double angle = laser_pose.heading + scan.beam_angle_rad(i) + noise.angle.gaussian(angle_sigma_rad);
    const double range_error = noise.range.gaussian(config_.range_noise_m);
    const Echo echo = trace(laser_pose.translation(), direction_of(angle), movers, noise.foliage);
    const double measured = std::max(0.0, echo.range_m + range_error);
    // No echo, or noise pushed it out of range: the sensor reports nothing.
    if (echo.kind == Echo::kNone || measured >= config_.max_range_m) {
      scan.ranges_m[i] = no_return;
      ++local.no_returns;
      continue;
    }
    scan.ranges_m[i] = static_cast<float>(measured);
    if (echo.kind == Echo::kFoliage) ++local.foliage_returns;
    else if (echo.kind == Echo::kMover) ++local.mover_returns;
    else ++local.surface_returns;
  }
  if (stats) {
    stats->beams += local.beams;
    stats->surface_returns += local.surface_returns;
    stats->foliage_returns += local.foliage_returns;
    stats->mover_returns += local.mover_returns;
    stats->no_returns += local.no_returns;
  }
  return scan;
}

}  // namespace umbra::sim
