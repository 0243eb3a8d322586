#pragma once
// The simulated planar laser (Yang et al. 2011, section 5.1: 80 m, 180 degrees at
// 0.5 degree, Gaussian noise of 4 cm in range and 0.2 degree in angle; the SICK
// LMS 291 of their vehicle). Beam i points at angle_min + i * increment in the laser
// frame (x forward, y left); 180 degrees at 0.5 degree are 361 beams, both ends
// included. A beam that hits nothing within max_range_m is written as
// max_range_m + no_return_margin_m (readers treat any range >= max_range_m as "no return").
// Moving objects are seen where they are at the scan's timestamp; foliage is drawn
// against the static surface behind them, so movers never shift the foliage noise.
#include <cstddef>
#include <cstdint>

#include "core/pose2.hpp"
#include "core/sensor_data.hpp"
#include "sim/foliage.hpp"
#include "sim/movers.hpp"
#include "sim/noise.hpp"
#include "sim/raycast.hpp"
#include "sim/world.hpp"

namespace umbra::sim {

struct LaserConfig {
  double max_range_m = 80.0;
  double fov_deg = 180.0;
  double resolution_deg = 0.5;
  double range_noise_m = 0.04;      ///< one sigma, added to every return
  double angle_noise_deg = 0.2;     ///< one sigma: the beam is cast off its nominal angle
  double no_return_margin_m = 1.91; ///< no return is written as max_range_m + this
};

struct BeamGeometry {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  std::size_t count = 0;
};

/// Beams centred on the laser's x axis. fov / resolution must be a whole number (to
/// 1e-6); a full circle (360 degrees) does not repeat its first beam. Throws
/// std::invalid_argument otherwise.
BeamGeometry beam_geometry(const LaserConfig& config);

/// The noise streams of one laser.
struct LaserNoise {
  NoiseStream range;
  NoiseStream angle;
  NoiseStream foliage;
  LaserNoise(std::uint64_t seed, std::uint64_t drive_stream)
      : range(seed, drive_stream, NoiseSource::kRange),
        angle(seed, drive_stream, NoiseSource::kBeamAngle),
        foliage(seed, drive_stream, NoiseSource::kFoliage) {}
};

struct ScanStats {
  std::uint64_t beams = 0;
  std::uint64_t surface_returns = 0;  ///< walls, trunks
  std::uint64_t foliage_returns = 0;
  std::uint64_t mover_returns = 0;    ///< pedestrians, cars
  std::uint64_t no_returns = 0;
};

class LaserSimulator {
 public:
  LaserSimulator(const World& world, const LaserConfig& config, GridConfig grid = {});

  const LaserConfig& config() const { return config_; }
  const BeamGeometry& beams() const { return beams_; }

  /// One scan from a laser at `laser_pose` (map frame) at log time timestamp_s (where
  /// the movers are). The message's odometry pose and mounting are left for the
  /// caller. Every beam draws one angle and one range noise value whether or not it
  /// returns; stats (optional) are accumulated.
  LaserScan scan(const Pose2& laser_pose, double timestamp_s, LaserNoise& noise, ScanStats* stats = nullptr) const;

  /// The exact (noise-free, foliage-free) range to the static world along one
  /// map-frame direction, or no return: what a map of the world holds (no movers).
  RayHit cast(const Eigen::Vector2d& origin, double angle_rad) const;
  /// The same with the movers where they are at timestamp_s (surface kMover when one
  /// is nearer than the static world).
  RayHit cast_at(const Eigen::Vector2d& origin, double angle_rad, double timestamp_s) const;

  const std::vector<MoverTrack>& movers() const { return movers_; }

 private:
  struct Echo {
    enum Kind { kNone, kSurface, kFoliage, kMover } kind = kNone;
    double range_m = 0.0;
  };
  /// What one beam meets first: a surface, foliage, a mover or nothing (exact, before
  /// noise).
  Echo trace(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const MoverSnapshot& movers,
             NoiseStream& foliage_noise) const;

  LaserConfig config_;
  BeamGeometry beams_;
  Raycaster raycaster_;
  FoliageField foliage_;
  std::vector<MoverTrack> movers_;
};

}  // namespace umbra::sim
